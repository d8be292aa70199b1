//! `power-assist stability` and `power-assist stability-map`: the linearised loop's modes and
//! α limit for one configuration, and the α-β map (linear boundaries, and with `--nonlinear`
//! the simulation of every cell on every core).

use std::fmt::Write as _;
use std::time::Instant;

use power_assist::detector::HatErrors;
use power_assist::error::{echo, number};
use power_assist::experiments::Protocol;
use power_assist::params::{self, Spec};
use power_assist::plant::WinchParams;
use power_assist::sensors::SensorParams;
use power_assist::stability::{
    alpha_limit, map_cells, mode_of, ringing_alpha, Behaviour, Complex, Crossing, HandImpedance,
    LinearLoop, StabilityMap, MAP_STEPS,
};
use power_assist_plot::stability::{draw_map, map_plot};

use crate::simulate::{flag_number, hat_error, value};

/// The number flags of both commands, each with the one definition of its range.
pub(crate) const NUMBER_FLAGS: [(&str, &Spec); 13] = [
    ("--alpha", &params::ALPHA),
    ("--beta", &params::BETA),
    ("--gamma", &params::GAMMA),
    ("--delta", &params::DELTA),
    ("--gain", &params::GAIN),
    ("--aux-mass-kg", &params::AUX_MASS),
    ("--cutoff-hz", &params::CUTOFF_HZ),
    ("--filter-order", &params::FILTER_ORDER),
    ("--differentiator-rolloff-hz", &params::DIFF_ROLLOFF_HZ),
    ("--delay-samples", &params::DELAY_SAMPLES),
    ("--hand-mass-kg", &params::HAND_MASS),
    ("--hand-stiffness-n-per-m", &params::HAND_STIFFNESS),
    ("--hand-damping-n-s-per-m", &params::HAND_DAMPING),
];

/// What the flags ask for.
struct Request {
    law: &'static str,
    numbers: [f64; NUMBER_FLAGS.len()],
    hats: HatErrors,
    json: bool,
    svg: Option<String>,
    nonlinear: bool,
    steps: (usize, usize),
}

impl Request {
    fn n(&self, spec: &Spec) -> f64 {
        flag_number(&NUMBER_FLAGS, &self.numbers, spec)
    }

    /// The linear loop: eq. (16)'s α and β, or eq. (13)'s gain G as α = β = 1 − 1/G.
    fn linear(&self) -> LinearLoop {
        let (alpha, beta) = if self.law == "gain-voltage" {
            let g = self.n(&params::GAIN);
            (1.0 - 1.0 / g, 1.0 - 1.0 / g)
        } else {
            (self.n(&params::ALPHA), self.n(&params::BETA))
        };
        let hand = (self.n(&params::HAND_MASS) > 0.0).then(|| HandImpedance {
            mass_kg: self.n(&params::HAND_MASS),
            stiffness_n_per_m: self.n(&params::HAND_STIFFNESS),
            damping_n_s_per_m: self.n(&params::HAND_DAMPING),
        });
        let base = power_assist::closed_loop::LoopParams {
            winch: WinchParams {
                aux_mass_kg: self.n(&params::AUX_MASS),
                ..WinchParams::default()
            },
            sensors: SensorParams {
                cutoff_hz: self.n(&params::CUTOFF_HZ),
                filter_order: self.n(&params::FILTER_ORDER) as u32,
                differentiator_rolloff_hz: self.n(&params::DIFF_ROLLOFF_HZ),
                delay_samples: self.n(&params::DELAY_SAMPLES) as u32,
                ..SensorParams::default()
            },
            hat_errors: self.hats,
            ..Default::default()
        };
        LinearLoop {
            hand,
            ..LinearLoop::of(&base, alpha, beta)
        }
    }
}

const COMMON_HELP: &str = "  --law variable|gain-voltage   eq. (16), or eq. (13) as α = β = 1 − 1/G (default variable;\n                                eq. (7)'s measured-current loop is not linearised)\n  --hat-error NAME=REL          NAME in J, Fb, Kt, Ka (Fc, g drop out of the linear loop); repeatable\n";

fn help(command: &str) -> String {
    let mut out = format!("power-assist {command}\n{COMMON_HELP}");
    for (flag, s) in NUMBER_FLAGS {
        let _ = writeln!(
            out,
            "  {flag:<30} {}, in [{}, {}] (default {})",
            s.doc,
            number(s.min),
            number(s.max),
            number(s.default)
        );
    }
    out.push_str("  γ and δ are accepted and drop out: Coulomb friction and gravity are constants in a loop moving one way.\n");
    if command == "stability" {
        out.push_str(
            "  --json                         the modes, the α limit and the ringing α as JSON\n",
        );
    } else if command == "bode" {
        out.push_str("  --json | --svg FILE            the frequency responses and margins as JSON, or drawn\n  The felt admittance θ̇/T_o (dB re 1 rad/(s·N·m)), the rig's own and eq. (16)'s ideal one, and the loop\n  gain L cut at the motor's torque with its margins (positive feedback: the critical point is L = +1).\n");
    } else {
        let _ = writeln!(
            out,
            "  --alpha-steps N, --beta-steps M  grid points in α [0, 1.1] and β [0, 1.2], N, M in [{}, {}] (default 23, 13)\n  --nonlinear                    simulate every cell (Fig. 9(b)'s release, 8 s) on every core\n  --json | --svg FILE            the map as JSON, or drawn",
            MAP_STEPS.0, MAP_STEPS.1
        );
    }
    out
}

fn steps(flag: &str, v: Option<&String>) -> Result<usize, String> {
    let range = format!("a whole number in [{}, {}]", MAP_STEPS.0, MAP_STEPS.1);
    let s = v.ok_or_else(|| format!("{flag} needs {range}"))?;
    s.parse::<usize>()
        .ok()
        .filter(|n| (MAP_STEPS.0..=MAP_STEPS.1).contains(n))
        .ok_or_else(|| format!("{flag} must be {range}, got '{}'", echo(s)))
}

/// The filter order (2 or 4) and the delay (periods) must be whole numbers.
fn whole_numbers(r: &Request) -> Result<(), String> {
    for (flag, spec) in [
        ("--filter-order", &params::FILTER_ORDER),
        ("--delay-samples", &params::DELAY_SAMPLES),
    ] {
        let v = r.n(spec);
        if v.fract() != 0.0 || (spec.name == "filter_order" && v != 2.0 && v != 4.0) {
            return Err(format!(
                "{flag} must be a whole number ({}), got {}",
                if spec.name == "filter_order" {
                    "2 or 4"
                } else {
                    "0 to 40"
                },
                number(v)
            ));
        }
    }
    Ok(())
}

/// Parses the flags; `Ok(None)` asks for the help text.
fn parse(args: &[String], map: bool) -> Result<Option<Request>, String> {
    let mut r = Request {
        law: "variable",
        numbers: NUMBER_FLAGS.map(|(_, s)| s.default),
        hats: HatErrors::default(),
        json: false,
        svg: None,
        nonlinear: false,
        steps: (23, 13),
    };
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        if let Some(i) = NUMBER_FLAGS.iter().position(|(f, _)| f == flag) {
            r.numbers[i] = value(flag, it.next(), NUMBER_FLAGS[i].1)?;
            continue;
        }
        match flag.as_str() {
            "--help" | "-h" => return Ok(None),
            "--law" => {
                let v = it.next().map(String::as_str).unwrap_or("");
                r.law = ["variable", "gain-voltage"]
                    .into_iter()
                    .find(|l| *l == v)
                    .ok_or_else(|| {
                        format!(
                            "--law must be variable or gain-voltage (eq. 7's loop is not linearised), got '{}'",
                            echo(v)
                        )
                    })?;
            }
            "--hat-error" => hat_error(it.next(), &mut r.hats)?,
            "--json" => r.json = true,
            "--svg" => {
                r.svg = Some(it.next().ok_or("--svg needs a file name")?.clone());
            }
            "--nonlinear" if map => r.nonlinear = true,
            "--alpha-steps" if map => r.steps.0 = steps(flag, it.next())?,
            "--beta-steps" if map => r.steps.1 = steps(flag, it.next())?,
            other => return Err(format!("unknown flag '{}' (see --help)", echo(other))),
        }
    }
    whole_numbers(&r)?;
    if r.json && r.svg.is_some() {
        return Err("--json and --svg: choose one".into());
    }
    Ok(Some(r))
}

/// What a command on the linear loop (`bode`) was asked for.
pub(crate) enum LinearRequest {
    /// The help text of the command.
    Help(String),
    /// The loop the flags set, `--json`, and `--svg FILE`.
    Loop(Box<LinearLoop>, bool, Option<String>),
}

/// The loop the flags of `command` set, or its help text.
pub(crate) fn linear_request(args: &[String], command: &str) -> Result<LinearRequest, String> {
    Ok(match parse(args, false)? {
        None => LinearRequest::Help(help(command)),
        Some(r) => LinearRequest::Loop(Box::new(r.linear()), r.json, r.svg.clone()),
    })
}

/// `power-assist stability`.
pub fn stability(args: &[String]) -> Result<String, String> {
    let Some(r) = parse(args, false)? else {
        return Ok(help("stability"));
    };
    let l = r.linear();
    let e = |e: power_assist::stability::StabilityError| e.to_string();
    if let Some(file) = &r.svg {
        let plot = power_assist_plot::stability::pole_plot(&l).map_err(e)?;
        write_svg(file, |area| {
            power_assist_plot::stability::draw_poles(area, &plot, 16)
                .map_err(|e| format!("drawing the poles: {e}"))
        })?;
        return Ok(format!("wrote {file}\n"));
    }
    let poles = l.poles().map_err(e)?;
    let limit = alpha_limit(&l).map_err(e)?;
    let ringing = ringing_alpha(&l, Protocol::Step).map_err(e)?;
    Ok(if r.json {
        modes_json(&l, &poles, limit, ringing)
    } else {
        modes_text(&l, &poles, limit, ringing)
    })
}

/// `null` or the number, as JSON.
pub(crate) fn opt(v: Option<f64>) -> String {
    v.map_or("null".to_string(), |x| format!("{x}"))
}

/// Draws one SVG of 900 × 620 px with `draw` and writes it to `file`.
pub(crate) fn write_svg(
    file: &str,
    draw: impl for<'a> FnOnce(
        &plotters::drawing::DrawingArea<plotters::prelude::SVGBackend<'a>, plotters::coord::Shift>,
    ) -> Result<(), String>,
) -> Result<(), String> {
    use plotters::prelude::*;
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (900, 620)).into_drawing_area();
        draw(&area)?;
    }
    std::fs::write(file, svg).map_err(|e| format!("cannot write {file}: {e}"))
}

/// `stability --json`: every eigenvalue, the limits, the states and the matrix.
fn modes_json(
    l: &LinearLoop,
    poles: &[Complex<f64>],
    limit: Option<Crossing>,
    ringing: Option<Crossing>,
) -> String {
    let modes: Vec<String> = poles
        .iter()
        .map(|z| {
            let m = mode_of(*z);
            format!(
                "{{\"re\":{},\"im\":{},\"frequency_hz\":{},\"damping_ratio\":{}}}",
                z.re, z.im, m.frequency_hz, m.damping_ratio
            )
        })
        .collect();
    let a = l.state_matrix();
    let rows: Vec<String> = a
        .row_iter()
        .map(|row| {
            let v: Vec<String> = row.iter().map(|x| format!("{x}")).collect();
            format!("[{}]", v.join(","))
        })
        .collect();
    let names: Vec<String> = l.state_names().iter().map(|n| format!("\"{n}\"")).collect();
    format!(
        "{{\"alpha\":{},\"beta\":{},\"modes\":[{}],\"alpha_limit\":{},\"limit_frequency_hz\":{},\"ringing_alpha\":{},\"ringing_frequency_hz\":{},\"states\":[{}],\"state_matrix\":[{}]}}\n",
        l.alpha,
        l.beta,
        modes.join(","),
        opt(limit.map(|c| c.alpha)),
        opt(limit.map(|c| c.frequency_hz)),
        opt(ringing.map(|c| c.alpha)),
        opt(ringing.map(|c| c.frequency_hz)),
        names.join(","),
        rows.join(",")
    )
}

/// `stability`'s text: the modes (one per pair), the α limit and the ringing α.
fn modes_text(
    l: &LinearLoop,
    poles: &[Complex<f64>],
    limit: Option<Crossing>,
    ringing: Option<Crossing>,
) -> String {
    let mut out = format!(
        "Linearised loop at α = {}, β = {} ({} states: {})\n  mode                     frequency   damping ratio\n",
        number(l.alpha),
        number(l.beta),
        poles.len(),
        l.state_names().join(", ")
    );
    for z in poles.iter().filter(|z| z.im >= 0.0) {
        let m = mode_of(*z);
        let _ = writeln!(
            out,
            "  {:>9.3} {:+9.3}j   {:>7.3} Hz   {:>8.4}",
            z.re, z.im, m.frequency_hz, m.damping_ratio
        );
    }
    match limit {
        Some(c) => {
            let _ = writeln!(
                out,
                "α limit: {:.4} (a pole crosses into the right half-plane at {:.3} Hz)",
                c.alpha, c.frequency_hz
            );
        }
        None => out.push_str("α limit: none up to α = 2\n"),
    }
    match ringing {
        Some(c) => {
            let _ = writeln!(out, "visible ringing from α = {:.4} at {:.3} Hz (the step response, by the report's reversal rule)", c.alpha, c.frequency_hz);
        }
        None => out.push_str("no visible ringing up to α = 2\n"),
    }
    out
}

/// Fills every cell of `map` with its nonlinear run, on every core
/// ([`map_cells`]). Returns the thread count.
fn fill_nonlinear(
    map: &mut StabilityMap,
    base: &power_assist::closed_loop::LoopParams,
) -> Result<usize, String> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let points: Vec<(f64, f64)> = (0..map.cells.len())
        .filter_map(|k| map.cell_point(k))
        .collect();
    let cells = map_cells(base, &points, threads).map_err(|e| e.to_string())?;
    for (cell, b) in map.cells.iter_mut().zip(cells) {
        *cell = Some(b);
    }
    Ok(threads)
}

/// `power-assist stability-map`.
pub fn stability_map(args: &[String]) -> Result<String, String> {
    let Some(r) = parse(args, true)? else {
        return Ok(help("stability-map"));
    };
    let l = r.linear();
    // The map's cells are simulated without a hand, so its lines are drawn without one too.
    let plain = LinearLoop { hand: None, ..l };
    let mut map = StabilityMap::linear(&plain, r.steps.0, r.steps.1).map_err(|e| e.to_string())?;
    let base = power_assist::closed_loop::LoopParams {
        sensors: l.sensors,
        hat_errors: r.hats,
        ..Default::default()
    };
    let t0 = Instant::now();
    let threads = if r.nonlinear {
        fill_nonlinear(&mut map, &base)?
    } else {
        0
    };
    let run = MapRun {
        nonlinear: r.nonlinear,
        wall_s: t0.elapsed().as_secs_f64(),
        threads,
    };
    if let Some(file) = &r.svg {
        write_svg(file, |area| {
            draw_map(area, &map_plot(&map, Some((l.alpha, l.beta)), false), 16)
                .map(|_| ())
                .map_err(|e| format!("drawing the map: {e}"))
        })?;
        let how = if r.nonlinear {
            format!(", nonlinear in {:.2} s on {threads} threads", run.wall_s)
        } else {
            String::new()
        };
        return Ok(format!(
            "wrote {file} ({} × {} points{how})\n",
            map.alphas.len(),
            map.betas.len()
        ));
    }
    Ok(if r.json {
        map_json(&map, &run)
    } else {
        map_text(&map, &run)
    })
}

/// How a map's cells were computed.
struct MapRun {
    nonlinear: bool,
    wall_s: f64,
    threads: usize,
}

/// `stability-map --json`.
fn map_json(map: &StabilityMap, run: &MapRun) -> String {
    let (wall, threads) = (run.wall_s, run.threads);
    let list = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x}"))
            .collect::<Vec<_>>()
            .join(",")
    };
    let cells: Vec<String> = map
        .cells
        .iter()
        .map(|c| c.map_or("null".to_string(), |b| format!("\"{}\"", b.name())))
        .collect();
    format!(
        "{{\"alphas\":[{}],\"betas\":[{}],\"linear_limit\":[{}],\"linear_ringing\":[{}],\"cells\":[{}],\"nonlinear\":{},\"wall_time_s\":{},\"threads\":{}}}\n",
        list(&map.alphas),
        list(&map.betas),
        map.limit.iter().map(|v| opt(*v)).collect::<Vec<_>>().join(","),
        map.ringing.iter().map(|v| opt(*v)).collect::<Vec<_>>().join(","),
        cells.join(","),
        run.nonlinear,
        if run.nonlinear { format!("{wall}") } else { "null".into() },
        threads
    )
}

/// `stability-map`'s text: a character per cell, the linear lines per β.
fn map_text(map: &StabilityMap, run: &MapRun) -> String {
    let (wall, threads) = (run.wall_s, run.threads);
    let mut out =
        String::from("β \\ α  (. stable, r rings, H hunts, X runs away; | linear limit)\n");
    let na = map.alphas.len();
    for (j, beta) in map.betas.iter().enumerate().rev() {
        let _ = write!(out, "{beta:5.2}  ");
        for (i, alpha) in map.alphas.iter().enumerate() {
            let c = match map.cells[j * na + i] {
                Some(Behaviour::Stable) => '.',
                Some(Behaviour::Rings) => 'r',
                Some(Behaviour::Hunts) => 'H',
                Some(Behaviour::RunsAway) => 'X',
                None => {
                    if map.limit[j].is_some_and(|a| *alpha >= a) {
                        '|'
                    } else {
                        ' '
                    }
                }
            };
            out.push(c);
        }
        let _ = writeln!(
            out,
            "   limit {}, ringing {}",
            opt(map.limit[j]),
            opt(map.ringing[j])
        );
    }
    if run.nonlinear {
        let _ = writeln!(
            out,
            "{} cells of 8 s simulated in {wall:.2} s on {threads} threads",
            map.cells.len()
        );
    }
    out
}
