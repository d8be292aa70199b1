//! `power-assist simulate`: one configuration from flags, CSV on standard output.
//!
//! Sign convention: θ and θ̇ are positive when the weight goes down; a positive torque drives
//! it down; the motor holds the weight with a negative torque (g(θ) = −M g r).

use power_assist::assist::{AssistLaw, Compensation};
use power_assist::closed_loop::{Hand, LoopParams, CSV_HEADER};
use power_assist::detector::{HatErrors, TorqueSource};
use power_assist::error::{echo, number};
use power_assist::experiments::{self, START_THETA_RAD};
use power_assist::params::{self, Spec};
use power_assist::plant::WinchParams;
use power_assist::sensors::SensorParams;

/// The number flags: each with the one definition of its range and default.
pub(crate) const NUMBER_FLAGS: [(&str, &Spec); 10] = [
    ("--alpha", &params::ALPHA),
    ("--beta", &params::BETA),
    ("--gamma", &params::GAMMA),
    ("--delta", &params::DELTA),
    ("--gain", &params::GAIN),
    ("--aux-mass-kg", &params::AUX_MASS),
    ("--initial-velocity-rad-s", &params::INITIAL_VELOCITY),
    ("--duration-s", &params::DURATION),
    ("--hand-torque-nm", &params::HAND_TORQUE),
    ("--home-stiffness-nm-per-rad", &params::HOME_STIFFNESS),
];

const LAWS: [&str; 4] = ["off", "gain-current", "gain-voltage", "variable"];

/// The help text, its ranges and defaults read from the one table.
pub fn help() -> String {
    let mut out = String::from("power-assist simulate: one run, CSV on stdout\n");
    out.push_str("  --law off|gain-current|gain-voltage|variable   (default variable)\n");
    for (flag, s) in NUMBER_FLAGS {
        let unit = if s.unit == "1" {
            String::new()
        } else {
            format!(" {}", s.unit)
        };
        out.push_str(&format!(
            "  {flag:<28} {}, in [{}, {}]{unit} (default {})\n",
            s.doc,
            number(s.min),
            number(s.max),
            number(s.default)
        ));
    }
    out.push_str(&format!(
        "  --ideal-sensors              no filter, no quantisation or saturation, exact derivative\n  --hat-error NAME=REL         NAME in J, Fb, Fc, g, Kt, Ka; REL in [{}, {}]; repeatable\n  --torque-source current|voltage   detector's motor torque (default current)\nColumns: {CSV_HEADER}\nSigns: theta and torques positive downwards (the weight falling); the motor holds the weight with a negative torque.\n",
        number(params::HAT_J.min),
        number(params::HAT_J.max)
    ));
    out
}

/// The value a command's number flags gave `spec` (`numbers` in the order of `flags`), or its
/// default when no flag of the table is that setting.
pub(crate) fn flag_number(flags: &[(&str, &Spec)], numbers: &[f64], spec: &Spec) -> f64 {
    flags
        .iter()
        .position(|(_, s)| std::ptr::eq(*s, spec))
        .map_or(spec.default, |i| numbers[i])
}

/// A flag's number, refused with the flag and its range unless valid.
pub(crate) fn value(flag: &str, v: Option<&String>, spec: &Spec) -> Result<f64, String> {
    let range = format!("a number in [{}, {}]", number(spec.min), number(spec.max));
    let s = v.ok_or_else(|| format!("{flag} needs a value: {range}"))?;
    let x: f64 = s
        .parse()
        .map_err(|_| format!("{flag} must be {range}, got '{}'", echo(s)))?;
    if !spec.contains(x) {
        return Err(format!("{flag} must be {range}, got {}", echo(s)));
    }
    Ok(x)
}

/// What the flags ask for.
struct Request {
    law: &'static str,
    numbers: [f64; NUMBER_FLAGS.len()],
    ideal: bool,
    hats: HatErrors,
    source: TorqueSource,
}

impl Request {
    fn number(&self, spec: &Spec) -> f64 {
        flag_number(&NUMBER_FLAGS, &self.numbers, spec)
    }

    /// The loop's parameters.
    fn loop_params(&self) -> LoopParams {
        let n = |s| self.number(s);
        let gain = n(&params::GAIN);
        let gains = Compensation {
            home_stiffness_nm_per_rad: n(&params::HOME_STIFFNESS),
            home_theta_rad: START_THETA_RAD,
            ..Compensation::new(
                n(&params::ALPHA),
                n(&params::BETA),
                n(&params::GAMMA),
                n(&params::DELTA),
            )
        };
        LoopParams {
            winch: WinchParams {
                aux_mass_kg: n(&params::AUX_MASS),
                ..WinchParams::default()
            },
            sensors: SensorParams {
                ideal: self.ideal,
                ..SensorParams::default()
            },
            law: match self.law {
                "off" => AssistLaw::Off,
                "gain-current" => AssistLaw::GainCurrent { gain },
                "gain-voltage" => AssistLaw::GainVoltage { gain },
                _ => AssistLaw::Variable(gains),
            },
            hat_errors: self.hats,
            torque_source: self.source,
            initial_theta_rad: START_THETA_RAD,
            initial_omega_rad_s: n(&params::INITIAL_VELOCITY),
            ..LoopParams::default()
        }
    }
}

/// Parses the flags; `Ok(None)` asks for the help text.
fn parse(args: &[String]) -> Result<Option<Request>, String> {
    let mut r = Request {
        law: "variable",
        numbers: NUMBER_FLAGS.map(|(_, s)| s.default),
        ideal: false,
        hats: HatErrors::default(),
        source: TorqueSource::Current,
    };
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        if let Some(i) = NUMBER_FLAGS.iter().position(|(f, _)| f == flag) {
            r.numbers[i] = value(flag, it.next(), NUMBER_FLAGS[i].1)?;
            continue;
        }
        if !other_flag(flag, &mut it, &mut r)? {
            return Ok(None);
        }
    }
    // The range starts at one control period (params::DURATION): a shorter record would have
    // no sample, and the CSV would be its header alone.
    Ok(Some(r))
}

/// A flag that is not a number; `Ok(false)` asks for the help text.
fn other_flag<'a>(
    flag: &str,
    it: &mut impl Iterator<Item = &'a String>,
    r: &mut Request,
) -> Result<bool, String> {
    match flag {
        "--help" | "-h" => return Ok(false),
        "--law" => {
            let v = it.next().map(String::as_str).unwrap_or("");
            r.law = LAWS.into_iter().find(|l| *l == v).ok_or_else(|| {
                format!(
                    "--law must be one of {}, got '{}'",
                    LAWS.join(", "),
                    echo(v)
                )
            })?;
        }
        "--ideal-sensors" => r.ideal = true,
        "--hat-error" => hat_error(it.next(), &mut r.hats)?,
        "--torque-source" => {
            r.source = match it.next().map(String::as_str) {
                Some("current") => TorqueSource::Current,
                Some("voltage") => TorqueSource::Voltage,
                other => {
                    return Err(format!(
                        "--torque-source must be current or voltage, got '{}'",
                        echo(other.unwrap_or(""))
                    ))
                }
            }
        }
        other => {
            return Err(format!(
                "simulate: unknown flag '{}' (see --help)",
                echo(other)
            ))
        }
    }
    Ok(true)
}

/// `--hat-error NAME=REL`: sets one identification error, refused by name with its range.
pub(crate) fn hat_error(v: Option<&String>, hats: &mut HatErrors) -> Result<(), String> {
    let v =
        v.ok_or("--hat-error needs NAME=REL, NAME in J, Fb, Fc, g, Kt, Ka, REL in [-0.5, 0.5]")?;
    let (name, rel) = v.split_once('=').ok_or_else(|| {
        format!(
            "--hat-error must be NAME=REL (e.g. J=0.05), got '{}'",
            echo(v)
        )
    })?;
    let rel = value("--hat-error", Some(&rel.to_string()), &params::HAT_J)?;
    hats.set(name, rel).map_err(|e| format!("--hat-error: {e}"))
}

/// Parses the flags, runs, and returns the CSV. Everything is validated before anything runs.
pub fn main(args: &[String]) -> Result<String, String> {
    let Some(r) = parse(args)? else {
        return Ok(help());
    };
    let hand = Hand::Torque {
        torque_nm: r.number(&params::HAND_TORQUE),
    };
    let samples = experiments::run(r.loop_params(), hand, r.number(&params::DURATION))
        .map_err(|e| e.to_string())?;
    let mut out = String::with_capacity(samples.len() * 100);
    out.push_str(CSV_HEADER);
    out.push('\n');
    for s in &samples {
        out.push_str(&s.csv_row());
    }
    Ok(out)
}
