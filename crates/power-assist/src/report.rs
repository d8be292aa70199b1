//! The paper-versus-model table of Sec. 4: every reported number beside the model's value
//! (measured from the simulated A/D record), its quantisation band, and the theory's (eqs.
//! 23-26 or the linear loop). Each row says whether the paper's number is a calibration input
//! of the model or an output of it.

use crate::assist::Compensation;
use crate::closed_loop::{LoopParams, Sample};
use crate::detector::HatErrors;
use crate::error::ParamError;
use crate::experiments::{self as ex, Protocol, Role, Scenario};
use crate::paper;
use crate::plant::WinchParams;
use crate::sensors::SensorParams;
use crate::theory::{self, LinearMismatch};

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Stable id, `experiment.quantity`.
    pub id: String,
    /// What is measured.
    pub quantity: String,
    /// SI unit.
    pub unit: &'static str,
    /// Calibration input or output of the model.
    pub role: Role,
    /// The paper's value, where it reports one number.
    pub paper: Option<f64>,
    /// The paper's range, where it reports a range ("0.9-0.95") instead of one number.
    pub paper_range: Option<(f64, f64)>,
    /// The model's value, with the nominal D/A (offset 0).
    pub model: Option<f64>,
    /// Lowest model value over the quantisation band (D/A offsets of ±½ LSB), where computed.
    pub model_min: Option<f64>,
    /// Highest model value over the quantisation band.
    pub model_max: Option<f64>,
    /// The theory's value.
    pub theory: Option<f64>,
    /// Why model and paper differ, or what the row is.
    pub note: &'static str,
}

impl Row {
    fn new(id: &str, quantity: &str, unit: &'static str) -> Self {
        Self {
            id: id.to_string(),
            quantity: quantity.to_string(),
            unit,
            role: Role::Output,
            paper: None,
            paper_range: None,
            model: None,
            model_min: None,
            model_max: None,
            theory: None,
            note: "",
        }
    }

    /// The relative deviation of the model from the paper: (model − paper) / paper for a
    /// number, 0 inside a reported range and the distance to its nearer end outside. `None`
    /// for a calibration input (agreement there is by construction) or where either is missing.
    pub fn relative_deviation(&self) -> Option<f64> {
        if self.role == Role::Input {
            return None;
        }
        let m = self.model?;
        if let Some((lo, hi)) = self.paper_range {
            return Some(if m < lo {
                (m - lo) / lo
            } else if m > hi {
                (m - hi) / hi
            } else {
                0.0
            });
        }
        match self.paper {
            Some(p) if p != 0.0 => Some((m - p) / p),
            _ => None,
        }
    }
}

/// One recorded scenario with its theory curve, for the figures.
#[derive(Debug, Clone)]
pub struct Record {
    /// The scenario.
    pub scenario: Scenario,
    /// Its samples.
    pub samples: Vec<Sample>,
}

/// The full reproduction: the table and the records behind Figs. 7-9.
#[derive(Debug, Clone)]
pub struct Reproduction {
    /// The table's rows.
    pub rows: Vec<Row>,
    /// Records of every preset, in the paper's order.
    pub records: Vec<Record>,
    /// Each α sweep's bands of one regime.
    pub alpha_bands: Vec<AlphaBands>,
    /// The ringing onset under other criteria.
    pub ringing_sensitivity: Vec<Sensitivity>,
}

/// The reading tolerance applied to the paper's numbers: about a line width on a figure.
pub const READING_TOLERANCE: f64 = 0.05;

/// Note for the sustained-instability rows.
pub const HUNTING_NOTE: &str = "sustained oscillation by the criterion (> 1 rad/s, decaying < 20 % per 2 s): in the step protocol it starts just below the linear loop's limit (theory), where the filter mode decays more slowly than the criterion; in the damping protocol, where nothing drives the weight, it starts above the limit, once the growth outlasts the weight's coming to rest. With exact hats the linear loop cannot go unstable below alpha = J/J_hat = 1 (small gain: the filter's gain is <= 1). The paper's 0.9-0.95 is visible ringing, see fig9.ringing_alpha";

/// The table's id of a preset's metric, `experiment.quantity` (`fig7a.initial_rate`): the same
/// on the page's table as in `reproduce --json`.
pub fn metric_row_id(preset_id: &str, key: &str) -> String {
    format!("{}.{key}", preset_id.replace('-', "_"))
}

/// Runs every experiment and builds the table (about 4 s natively on 2 threads).
///
/// ```no_run
/// let rep = power_assist::report::reproduce().unwrap();
/// let row = rep.rows.iter().find(|r| r.id == "fig7b.final_velocity").unwrap();
/// // The paper's 58 rad/s lies just above the model's quantisation band.
/// assert!(row.model_max.unwrap() < 58.0);
/// ```
pub fn reproduce() -> Result<Reproduction, ParamError> {
    let threads = crate::parallel::available();
    // The five parts are independent: they run at once, each on every core, so that no core
    // idles while one part's last runs (or a bisection's few) finish. Their results do not
    // depend on the thread count, so neither does the report.
    let (presets, sweeps, gains, handling, ringing) = std::thread::scope(|s| {
        let presets = s.spawn(|| preset_rows(threads));
        let sweeps = s.spawn(|| sweep_rows(threads));
        let gains = s.spawn(|| gain_rows(threads));
        let handling = s.spawn(|| handling_rows(threads));
        let ringing = ringing_sensitivity(threads);
        (
            joined(presets),
            joined(sweeps),
            joined(gains),
            joined(handling),
            ringing,
        )
    });
    let (mut rows, records) = presets?;
    let (sweeps, alpha_bands) = sweeps?;
    rows.extend(sweeps);
    rows.extend(gains?);
    rows.extend(handling?);
    Ok(Reproduction {
        rows,
        records,
        alpha_bands,
        ringing_sensitivity: ringing?,
    })
}

/// A part's result. The model's runs do not panic; were one to, the panic is the bug to see.
fn joined<T>(h: std::thread::ScopedJoinHandle<'_, T>) -> T {
    h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))
}

/// The presets' metrics, each with its quantisation band, and Fig. 9's linear damping ratios.
fn preset_rows(threads: usize) -> Result<(Vec<Row>, Vec<Record>), ParamError> {
    let mut rows = Vec::new();
    let mut records = Vec::new();
    // Every preset runs on the default sensors: each offset's calibration is solved once.
    let calibrations = crate::calibration::band_calibrations(&SensorParams::default())?;
    // Each preset's run and its band's runs are independent of every other's: on every core.
    let presets = ex::presets();
    let runs = crate::parallel::map(&presets, threads, |sc| {
        let samples = sc.run()?;
        let band = sc.band_scenarios_with(&calibrations)[1..]
            .iter()
            .map(|shifted| Ok(ex::metrics(shifted, &shifted.run()?)))
            .collect::<Result<Vec<Vec<ex::Metric>>, ParamError>>()?;
        Ok::<_, ParamError>((samples, band))
    });
    for (sc, run) in presets.into_iter().zip(runs) {
        let (samples, band) = run?;
        for (i, m) in ex::metrics(&sc, &samples).into_iter().enumerate() {
            let values = band.iter().filter_map(|b| b.get(i).and_then(|x| x.model));
            let all: Vec<f64> = values.chain(m.model).collect();
            let quantity = if m.source.is_empty() {
                m.label.to_string()
            } else {
                format!("{} ({})", m.label, m.source)
            };
            rows.push(Row {
                role: m.role,
                paper: m.paper,
                model: m.model,
                model_min: all.iter().copied().reduce(f64::min),
                model_max: all.iter().copied().reduce(f64::max),
                theory: m.theory,
                note: m.note,
                ..Row::new(&metric_row_id(sc.id, m.key), &quantity, m.unit)
            });
        }
        if let Some(g) = sc.gains().filter(|_| sc.figure == Some(ex::Figure::Fig9)) {
            let mode = theory::dominant_mode(
                &sc.params.winch,
                &sc.params.sensors,
                g.alpha,
                0.0,
                &LinearMismatch::default(),
            );
            rows.push(Row {
                theory: Some(mode.damping_ratio),
                ..Row::new(
                    &metric_row_id(sc.id, "damping_ratio"),
                    "damping ratio of the filter mode (linear loop)",
                    "1",
                )
            });
        }
        if sc.readout == ex::Readout::Fig7b {
            rows.push(from_above_row(&sc, &calibrations)?);
        }
        records.push(Record {
            scenario: sc,
            samples,
        });
    }
    Ok((rows, records))
}

/// Fig. 7(b)'s other equilibrium: the same law entered from 60 rad/s, 8 s, read over the last
/// 0.5 s, with its band over the recalibrated D/A offsets. The D/A's levels give the
/// nonlinear loop two equilibria 1.6 rad/s apart; the paper's protocol (Sec. 4.2, the weight
/// hung at rest) reaches the lower.
fn from_above_row(
    sc: &Scenario,
    calibrations: &[(f64, crate::calibration::Calibration)],
) -> Result<Row, ParamError> {
    let mut above = *sc;
    above.params.initial_omega_rad_s = paper::FIG8_INITIAL_VELOCITY_RAD_S;
    above.duration_s = FROM_ABOVE_RUN_S;
    let read = |s: &Scenario| s.run().map(|r| ex::final_velocity(&r, 0.5));
    let model = read(&above)?;
    let (mut lo, mut hi) = (model, model);
    for shifted in &above.band_scenarios_with(calibrations)[1..] {
        let v = read(shifted)?;
        (lo, hi) = (lo.min(v), hi.max(v));
    }
    Ok(Row {
        paper: Some(paper::FIG7B_FINAL_VELOCITY_RAD_S),
        model: Some(model),
        model_min: Some(lo),
        model_max: Some(hi),
        theory: sc.theory().map(|t| t.final_velocity(sc.params.winch.aux_weight_torque_nm())),
        note: "not the paper's protocol (it hung the weight at rest): the D/A's levels give two equilibria 1.6 rad/s apart, and entered from 60 rad/s the loop stays on the upper one",
        ..Row::new(
            "fig7b.final_velocity_from_above",
            "final velocity entered from 60 rad/s (8 s)",
            "rad/s",
        )
    })
}

/// How long the from-above run of Fig. 7(b) lasts: 8 s, ten of its 0.87 s time constants.
pub const FROM_ABOVE_RUN_S: f64 = 8.0;

/// Rows of one α sweep: the ringing onset, the first hunting band, the stick band after it and
/// the hunting band after that, each with its frequency where it has one.
#[expect(
    clippy::too_many_lines,
    reason = "a table: the seven rows of one sweep, one struct literal each"
)]
fn onset_rows(
    suffix: &str,
    what: &str,
    onsets: &ex::Onsets,
    linear: Option<(f64, f64)>,
    paper_frequency: bool,
) -> Vec<Row> {
    let alpha_range = Some(paper::HUNTING_ALPHA_RANGE);
    let f_range = paper_frequency.then_some(paper::HUNTING_FREQUENCY_RANGE_HZ);
    let f_note = if paper_frequency {
        "Fig. 9 (beta = 0): the filter mode lies near 1.5*sqrt(1-beta) Hz with the assumed 1 ms differentiator; the paper saw 0.7-1.3 Hz"
    } else {
        "the paper reports its frequency for Fig. 9's beta = 0 only"
    };
    let ringing_note =
        "visible ringing: >= 4 velocity reversals larger than 2 rad/s in the 8 s record; the criterion decides the digit (see ringing_sensitivity)";
    let (r, h, again) = (onsets.ringing, onsets.hunting, onsets.hunting_again);
    let stick = onsets.stick_band;
    let row = |key: &str, quantity: &str, unit: &'static str| {
        Row::new(
            &format!("fig9.{key}{suffix}"),
            &format!("{quantity}, {what}"),
            unit,
        )
    };
    vec![
        Row {
            paper_range: alpha_range,
            model: r.map(|o| o.alpha),
            note: ringing_note,
            ..row("ringing_alpha", "onset of visible ringing", "1")
        },
        Row {
            paper_range: f_range,
            model: r.map(|o| o.frequency_hz),
            note: f_note,
            ..row("ringing_frequency", "ringing frequency at onset", "Hz")
        },
        Row {
            paper_range: alpha_range,
            model: h.map(|o| o.alpha),
            theory: linear.map(|l| l.0),
            note: HUNTING_NOTE,
            ..row("hunting_alpha", "onset of sustained oscillation (first hunting band)", "1")
        },
        Row {
            paper_range: f_range,
            model: h.map(|o| o.frequency_hz),
            theory: linear.map(|l| l.1),
            note: f_note,
            ..row("hunting_frequency", "frequency at the onset of sustained oscillation", "Hz")
        },
        Row {
            model: stick.map(|b| b.0),
            model_min: stick.map(|b| b.0),
            model_max: stick.map(|b| b.1),
            note: STICK_NOTE,
            ..row(
                "stick_band_alpha",
                "band where the first swing back stops the weight and it sticks (model_min..model_max)",
                "1",
            )
        },
        Row {
            model: again.map(|o| o.alpha),
            note: "the linearly unstable weight no longer stays stopped after its first swing back: it hunts again",
            ..row("hunting_again_alpha", "onset of the hunting band above the stick band", "1")
        },
        Row {
            model: again.map(|o| o.frequency_hz),
            ..row("hunting_again_frequency", "frequency at the onset of the hunting band above the stick band", "Hz")
        },
    ]
}

/// Note for the stick-band rows.
pub const STICK_NOTE: &str = "the step's first swing back takes the weight to a stop (about 0.65 s in); by then the Coulomb compensation's direction has turned to raising (the 10 Hz-filtered velocity undershoots past the 0.1 rad/s rest band, or, towards the band's top, the weight really swings up first), and at rest -F_c_hat cancels the auxiliary weight's pull: nothing is left to overcome static friction, for good";

/// One α sweep of the report: its id in `alpha_bands`, the row suffix, its description, the
/// protocol, β, the base parameters and the linear loop's limit (α, Hz).
struct SweepCase {
    id: &'static str,
    suffix: &'static str,
    what: &'static str,
    protocol: Protocol,
    beta: f64,
    base: LoopParams,
    linear: Option<(f64, f64)>,
}

/// Sec. 4.4's α sweeps: the step protocol at β = 0 and 0.5 with exact hats, and the damping
/// protocol (no auxiliary weight) with Ĵ identified with the auxiliary weight on.
fn sweep_cases() -> Vec<SweepCase> {
    let base = LoopParams::default();
    let s = SensorParams::default();
    let w = WinchParams::with_aux_weight();
    let exact = LinearMismatch::default();
    // Where the mismatch is physical: Sec. 4.2's step tests identify J with the auxiliary weight
    // hanging; the damping tests of Sec. 4.3 run without it: Ĵ/J = 1.627e-4/1.527e-4.
    let jerr = w.inertia_kg_m2() / WinchParams::default().inertia_kg_m2() - 1.0;
    let mismatched = LoopParams {
        hat_errors: HatErrors {
            inertia: jerr,
            ..HatErrors::default()
        },
        ..base
    };
    let step = |id, suffix, what, beta| SweepCase {
        id,
        suffix,
        what,
        protocol: Protocol::Step,
        beta,
        base,
        linear: theory::stability_limit(&w, &s, beta, &exact),
    };
    vec![
        step("step_beta0", "", "step, beta = 0", 0.0),
        step("step_beta05", "_beta05", "step, beta = 0.5", 0.5),
        SweepCase {
            id: "damping_jhat_with_aux",
            suffix: "_jhat_with_aux",
            what: "damping, beta = 0, J_hat identified with the auxiliary weight (6.6 % high)",
            protocol: Protocol::Damping,
            beta: 0.0,
            base: mismatched,
            linear: theory::stability_limit(
                &WinchParams::default(),
                &s,
                0.0,
                &LinearMismatch {
                    inertia: jerr,
                    ..exact
                },
            ),
        },
    ]
}

/// The sweeps' rows and bands.
fn sweep_rows(threads: usize) -> Result<(Vec<Row>, Vec<AlphaBands>), ParamError> {
    let mut rows = Vec::new();
    let mut bands = Vec::new();
    for c in sweep_cases() {
        let onsets = ex::alpha_sweep(c.protocol, c.beta, &c.base, c.linear.map(|l| l.0), threads)?;
        rows.extend(onset_rows(
            c.suffix,
            c.what,
            &onsets,
            c.linear,
            c.suffix != "_beta05",
        ));
        bands.push(AlphaBands {
            id: c.id,
            what: c.what,
            bands: onsets.bands,
        });
    }
    Ok((rows, bands))
}

/// One sweep's bands, as `reproduce --json` lists them under `alpha_bands`.
#[derive(Debug, Clone, PartialEq)]
pub struct AlphaBands {
    /// `step_beta0`, `step_beta05`, `damping_jhat_with_aux`.
    pub id: &'static str,
    /// What the sweep runs.
    pub what: &'static str,
    /// Its bands in order of α.
    pub bands: Vec<ex::Band>,
}

/// One entry of `ringing_sensitivity`: the visible-ringing onset (step, β = 0) with another
/// swing threshold and count of reversals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sensitivity {
    /// The swing a reversal must exceed.
    pub swing_rad_s: f64,
    /// How many reversals make ringing.
    pub reversals: usize,
    /// The onset, to 0.001; `None` if none by α = 1.2.
    pub alpha: Option<f64>,
}

/// The ringing onset of the step at β = 0 for swings of 1, 2, 3 rad/s and 3, 4, 5 reversals:
/// how much the reported digit owes to the criterion.
pub fn ringing_sensitivity(threads: usize) -> Result<Vec<Sensitivity>, ParamError> {
    let cases: Vec<(f64, usize)> = [1.0, 2.0, 3.0]
        .iter()
        .flat_map(|&s| [3, 4, 5].map(|n| (s, n)))
        .collect();
    // The nine criteria judge the same records: each α runs once for all of them.
    let onsets =
        ex::ringing_onsets_by(Protocol::Step, 0.0, &LoopParams::default(), &cases, threads)?;
    Ok(cases
        .iter()
        .zip(onsets)
        .map(|(&(swing, n), alpha)| Sensitivity {
            swing_rad_s: swing,
            reversals: n,
            alpha,
        })
        .collect())
}

/// Noise seeds of the eq. (7) gain scan: the nominal seed 1 and nine more.
pub const GAIN_SEEDS: std::ops::RangeInclusive<u64> = 1..=10;

/// Eq. (7) with the real sensor chain: the largest gain without visible ringing over
/// [`GAIN_SEEDS`] of the current monitor's noise, the ringing frequency at the first ringing
/// gain, and eq. (13) beside it on the same grid.
fn gain_rows(threads: usize) -> Result<Vec<Row>, ParamError> {
    let seeds: Vec<u64> = GAIN_SEEDS.collect();
    let scans: Vec<ex::GainScan> = crate::parallel::map(&seeds, threads, |&seed| {
        let mut base = LoopParams::default();
        base.sensors.noise_seed = seed;
        ex::gain_scan(&base, ex::GainForm::Current)
    })
    .into_iter()
    .collect::<Result<_, _>>()?;
    let spread = |f: &dyn Fn(&ex::GainScan) -> Option<f64>| {
        let v: Vec<f64> = scans.iter().filter_map(f).collect();
        (
            v.iter().copied().reduce(f64::min),
            v.iter().copied().reduce(f64::max),
        )
    };
    let (g_lo, g_hi) = spread(&|s| s.max_quiet_gain);
    let (f_lo, f_hi) = spread(&|s| s.ringing_frequency_hz);
    let voltage = ex::gain_scan(&LoopParams::default(), ex::GainForm::Voltage)?;
    Ok(vec![
        Row {
            model: scans[0].max_quiet_gain,
            model_min: g_lo,
            model_max: g_hi,
            note: GAIN_NOTE,
            ..Row::new(
                "gain_current.max_stable_gain",
                "largest eq. (7) gain G without visible ringing (damping from 60 rad/s; nominal noise seed, min..max over 10 seeds)",
                "1",
            )
        },
        Row {
            model: scans[0].ringing_frequency_hz,
            model_min: f_lo,
            model_max: f_hi,
            note: "the kicked weight rings at 2-9 Hz, not at Fig. 9's 1.5 Hz filter mode",
            ..Row::new(
                "gain_current.ringing_frequency",
                "ringing frequency at the first ringing eq. (7) gain (nominal seed, min..max over 10 seeds)",
                "Hz",
            )
        },
        Row {
            model: voltage.max_quiet_gain,
            note: "eq. (13) uses no detected force and no measured current: no stop kick, nothing amplified; no gain of the grid (up to 50) rings",
            ..Row::new(
                "gain_voltage.max_stable_gain",
                "largest eq. (13) gain G without visible ringing on the same grid (50: none rings)",
                "1",
            )
        },
    ])
}

/// Note for eq. (7)'s limit.
pub const GAIN_NOTE: &str = "the stop's kick, amplified: when the weight sticks, the lagged filtered signals still report motion and (G - 1) T_o_hat kicks it; without any current noise that rings from G = 4.5 (3.4 Hz), and the monitor's noise (0.05 A RMS) and the ripple's dither decide seed by seed whether a kick starts ringing, so the first ringing G spreads over seeds. Not Fig. 9's inertia ringing: eq. (13) at the same alpha = beta = gamma = 1 - 1/G never rings";

/// Sec. 4.5's manual handling with the default hand, then the stop-ringing onset over the
/// stated range of hands.
fn handling_rows(threads: usize) -> Result<Vec<Row>, ParamError> {
    // One list of runs on every core: each hand's α scan, and the default hand's cases that
    // no scan runs. A case the default hand's scan ran (α = 0.85 and 0.9: the same gains and
    // hand, so the same run) is read from it, as is each hand's α = 0.9 where its scan
    // reached it.
    let hands = ex::hand_range();
    let default = ex::HandModel::default();
    let cases = ex::handling_cases();
    let on_grid = |g: &Compensation| ex::hand_scan_gains().any(|s| s == *g);
    let jobs: Vec<HandlingJob> = hands
        .iter()
        .map(|h| HandlingJob::Scan(*h))
        .chain(
            cases
                .iter()
                .filter(|c| !on_grid(&c.2))
                .map(|c| HandlingJob::Case(c.2)),
        )
        .collect();
    let done = crate::parallel::map(&jobs, threads, |job| match job {
        HandlingJob::Scan(h) => ex::hand_scan(h),
        HandlingJob::Case(g) => Ok((
            ex::HandOnsets::default(),
            vec![(*g, ex::handling_effort(*g, &default)?)],
        )),
    })
    .into_iter()
    .collect::<Result<Vec<_>, ParamError>>()?;
    // The effort of a run made, by its hand and gains; a run not made is made here.
    let effort = |hand: &ex::HandModel, gains: Compensation| {
        let made = jobs
            .iter()
            .zip(&done)
            .filter(|(j, _)| j.hand(&default) == hand);
        match made
            .flat_map(|(_, (_, runs))| runs)
            .find(|(g, _)| *g == gains)
        {
            Some((_, e)) => Ok(*e),
            None => ex::handling_effort(gains, hand),
        }
    };
    let mut rows = Vec::new();
    for (id, name, gains) in cases {
        rows.extend(effort_rows(id, name, &effort(&default, gains)?));
    }
    let mut sec45 = 0.0;
    for (h, (onsets, _)) in hands.iter().zip(&done) {
        let e = effort(h, Compensation::new(0.9, paper::HANDLING_BETA, 1.0, 1.0))?;
        if e.rings_on_stopping() && !e.rings_while_moving() {
            sec45 += 1.0;
        }
        rows.extend(hand_rows(h, onsets, &e));
    }
    rows.push(Row {
        model: Some(sec45),
        note: "Sec. 4.5's report at alpha = 0.9 (stable while moving, oscillating on stopping), counted over the default hand and the 8 corners of the stated ranges",
        ..Row::new(
            "handling.hands_stable_moving_ringing_on_stopping",
            "hands that at alpha = 0.9 move the weight without oscillation and ring on stopping (of 9)",
            "1",
        )
    });
    Ok(rows)
}

/// A run of [`handling_rows`]: a hand's α scan, or one of the default hand's cases.
enum HandlingJob {
    Scan(ex::HandModel),
    Case(Compensation),
}

impl HandlingJob {
    /// The hand it runs (`default` for a case).
    fn hand<'a>(&'a self, default: &'a ex::HandModel) -> &'a ex::HandModel {
        match self {
            Self::Scan(h) => h,
            Self::Case(_) => default,
        }
    }
}

/// Sec. 4.5's manual handling with the default hand: force and holding error of one case.
fn effort_rows(id: &str, name: &str, e: &ex::Effort) -> Vec<Row> {
    [
        ("peak_force", "peak hand force while moving", e.peak_n, "N"),
        ("rms_force", "RMS hand force while moving", e.rms_n, "N"),
        (
            "hold_error",
            "RMS position error while holding",
            e.hold_error_rms_m,
            "m",
        ),
    ]
    .into_iter()
    .map(|(key, what, value, unit)| Row {
        model: Some(value),
        ..Row::new(
            &format!("handling.{id}.{key}"),
            &format!("{what}, {name}"),
            unit,
        )
    })
    .collect()
}

/// One hand's rows: where it rings on stopping and while moving, and its peak force at α = 0.9.
fn hand_rows(h: &ex::HandModel, onsets: &ex::HandOnsets, at_090: &ex::Effort) -> [Row; 3] {
    let limit = ex::hand_linear_limit(h).map(|l| l.0);
    let name = format!(
        "hand {} kg, {} N/m, {} N s/m",
        h.mass_kg, h.stiffness_n_per_m, h.damping_n_s_per_m
    );
    let key = format!(
        "handling.hand_{}kg_{}n_per_m_{}n_s_per_m",
        h.mass_kg, h.stiffness_n_per_m, h.damping_n_s_per_m
    );
    [
        Row {
            paper: Some(0.9),
            model: onsets.stop_ringing_alpha,
            theory: limit,
            note: "Sec. 4.5 felt oscillation on stopping at alpha = 0.9; null: none on the grid up to 1.2; theory: the linearised loop's limit with this hand",
            ..Row::new(
                &format!("{key}.stop_ringing_alpha"),
                &format!("smallest alpha (grid 0.30-1.20 by 0.05, beta = 0.8) ringing on stopping, {name}"),
                "1",
            )
        },
        Row {
            model: onsets.move_ringing_alpha,
            theory: limit,
            note: "Sec. 4.5 found handling stable while the weight moved; null: no oscillation while moving up to 1.2",
            ..Row::new(
                &format!("{key}.move_ringing_alpha"),
                &format!("smallest alpha (same grid) oscillating while moving, {name}"),
                "1",
            )
        },
        Row {
            model: Some(at_090.peak_n),
            ..Row::new(
                &format!("{key}.alpha090_peak_force"),
                &format!("peak hand force while moving at alpha = 0.9, beta = 0.8, {name}"),
                "N",
            )
        },
    ]
}
