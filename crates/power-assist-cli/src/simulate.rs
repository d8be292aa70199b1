//! `power-assist simulate`: one configuration from flags, CSV on standard output.
//!
//! Sign convention: θ and θ̇ are positive when the weight goes down; a positive torque drives
//! it down; the motor holds the weight with a negative torque (g(θ) = −M g r).

use power_assist::assist::{
    AssistLaw, Compensation, ALPHA_RANGE, BETA_RANGE, GAIN_RANGE, GAMMA_DELTA_RANGE,
};
use power_assist::closed_loop::{Hand, LoopParams, CSV_HEADER};
use power_assist::detector::{HatErrors, TorqueSource};
use power_assist::error::echo;
use power_assist::experiments::{self, START_THETA_RAD};
use power_assist::paper;
use power_assist::plant::WinchParams;
use power_assist::sensors::SensorParams;

const HELP: &str = "power-assist simulate: one run, CSV on stdout
  --law off|gain-current|gain-voltage|variable   (default variable)
  --alpha A --beta B          eq. (16), each in [0, 1.2]   (default 0, 0)
  --gamma C --delta D         eq. (16), each in [0, 1.5]   (default 1, 1)
  --gain G                    eqs. (7)/(13), in [1, 50]    (default 2)
  --aux-mass-kg M             in [0, 10], 0 removes it; hung at t = 0 (default 0.1)
  --initial-velocity-rad-s W  in [-200, 200]               (default 0)
  --duration-s T              in (0, 60]                   (default 5)
  --hand-torque-nm T          constant hand torque from t = 0, in [-0.5, 0.5] (default 0)
  --ideal-sensors             no filter, no quantisation or saturation, exact derivative
  --hat-error NAME=REL        NAME in J, Fb, Fc, g, Kt, Ka; REL in [-0.5, 0.5]; repeatable
  --torque-source current|voltage   detector's motor torque (default current)
Columns: t_s,theta_rad,omega_rad_s,omega_meas_rad_s,accel_meas_rad_s2,motor_torque_nm,manual_torque_nm,detected_manual_torque_nm
Signs: theta and torques positive downwards (the weight falling); the motor holds the weight with a negative torque.";

fn value(flag: &str, v: Option<&String>, lo: f64, hi: f64) -> Result<f64, String> {
    let range = format!("a number in [{lo}, {hi}]");
    let s = v.ok_or_else(|| format!("{flag} needs a value: {range}"))?;
    let x: f64 = s
        .parse()
        .map_err(|_| format!("{flag} must be {range}, got '{}'", echo(s)))?;
    if !x.is_finite() || x < lo || x > hi {
        return Err(format!("{flag} must be {range}, got {}", echo(s)));
    }
    Ok(x)
}

/// Parses the flags, runs, prints. Everything is validated before anything is printed.
pub fn main(args: &[String]) -> Result<String, String> {
    let mut law = "variable".to_string();
    let mut g = Compensation::new(0.0, 0.0, 1.0, 1.0);
    let mut gain = 2.0;
    let mut aux = paper::AUX_MASS_KG;
    let mut omega0 = 0.0;
    let mut duration = 5.0;
    let mut hand = 0.0;
    let mut sensors = SensorParams::default();
    let mut hats = HatErrors::default();
    let mut source = TorqueSource::Current;
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        match flag.as_str() {
            "--help" | "-h" => return Ok(format!("{HELP}\n")),
            "--law" => {
                let v = it
                    .next()
                    .ok_or("--law needs one of off, gain-current, gain-voltage, variable")?;
                if !["off", "gain-current", "gain-voltage", "variable"].contains(&v.as_str()) {
                    return Err(format!(
                        "--law must be one of off, gain-current, gain-voltage, variable, got '{}'",
                        echo(v)
                    ));
                }
                law = v.clone();
            }
            "--alpha" => g.alpha = value(flag, it.next(), ALPHA_RANGE.0, ALPHA_RANGE.1)?,
            "--beta" => g.beta = value(flag, it.next(), BETA_RANGE.0, BETA_RANGE.1)?,
            "--gamma" => {
                g.gamma = value(flag, it.next(), GAMMA_DELTA_RANGE.0, GAMMA_DELTA_RANGE.1)?
            }
            "--delta" => {
                g.delta = value(flag, it.next(), GAMMA_DELTA_RANGE.0, GAMMA_DELTA_RANGE.1)?
            }
            "--gain" => gain = value(flag, it.next(), GAIN_RANGE.0, GAIN_RANGE.1)?,
            "--aux-mass-kg" => aux = value(flag, it.next(), 0.0, 10.0)?,
            "--initial-velocity-rad-s" => omega0 = value(flag, it.next(), -200.0, 200.0)?,
            "--duration-s" => {
                duration = value(flag, it.next(), 0.0, 60.0)?;
                if duration == 0.0 {
                    return Err("--duration-s must be a number in (0, 60], got 0".into());
                }
            }
            "--hand-torque-nm" => hand = value(flag, it.next(), -0.5, 0.5)?,
            "--ideal-sensors" => sensors.ideal = true,
            "--hat-error" => {
                let v = it.next().ok_or(
                    "--hat-error needs NAME=REL, NAME in J, Fb, Fc, g, Kt, Ka, REL in [-0.5, 0.5]",
                )?;
                let (name, rel) = v.split_once('=').ok_or_else(|| {
                    format!(
                        "--hat-error must be NAME=REL (e.g. J=0.05), got '{}'",
                        echo(v)
                    )
                })?;
                let rel = value("--hat-error", Some(&rel.to_string()), -0.5, 0.5)?;
                hats.set(name, rel)
                    .map_err(|e| format!("--hat-error: {e}"))?;
            }
            "--torque-source" => {
                source = match it.next().map(String::as_str) {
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
    }
    let law = match law.as_str() {
        "off" => AssistLaw::Off,
        "gain-current" => AssistLaw::GainCurrent { gain },
        "gain-voltage" => AssistLaw::GainVoltage { gain },
        _ => AssistLaw::Variable(g),
    };
    let params = LoopParams {
        winch: WinchParams {
            aux_mass_kg: aux,
            ..WinchParams::default()
        },
        sensors,
        law,
        hat_errors: hats,
        torque_source: source,
        initial_theta_rad: START_THETA_RAD,
        initial_omega_rad_s: omega0,
        ..LoopParams::default()
    };
    let samples = experiments::run(params, Hand::Torque { torque_nm: hand }, duration)
        .map_err(|e| e.to_string())?;
    let mut out = String::with_capacity(samples.len() * 100);
    out.push_str(CSV_HEADER);
    out.push('\n');
    for s in &samples {
        out.push_str(&s.csv_row());
    }
    Ok(out)
}
