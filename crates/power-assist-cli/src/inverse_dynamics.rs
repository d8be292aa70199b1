//! `power-assist inverse-dynamics`: τ = J(θ)θ̈ + D(θ)θ̇θ̇ + g(θ) of the arm of eq. (6), as JSON.
//!
//! Conventions: SI units, angles in rad; joint i's angle relative to link i−1; θ = 0 along +x;
//! gravity along −y; positive torques counter-clockwise. Friction is not included.

use power_assist::arm::{Arm, ArmParams, JointVector};
use power_assist::error::echo;
use serde_json::{json, Value};

fn numbers(flag: &str, v: Option<&String>, n: usize) -> Result<JointVector, String> {
    let what = format!("{n} comma-separated finite numbers (one per joint)");
    let s = v.ok_or_else(|| format!("{flag} needs {what}"))?;
    let xs: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("{flag} must be {what}, got '{}'", echo(s)))?;
    if xs.len() != n || xs.iter().any(|x| !x.is_finite() || x.abs() > 1e6) {
        return Err(format!(
            "{flag} must be {what} within ±1e6, got '{}'",
            echo(s)
        ));
    }
    let mut out = JointVector::zeros();
    for (i, x) in xs.into_iter().enumerate() {
        out[i] = x;
    }
    Ok(out)
}

/// The longest arm description read: six links of JSON are under 2 KB, so 1 MiB is generous;
/// an endless file (`/dev/zero`) is refused instead of read until memory runs out.
pub const MAX_ARM_BYTES: u64 = 1 << 20;

/// Reads and validates an arm description.
pub fn read_arm(path: &str) -> Result<Arm, String> {
    use std::io::Read;
    let file = std::fs::File::open(path).map_err(|e| format!("--arm: cannot read {path}: {e}"))?;
    let mut bytes = Vec::new();
    file.take(MAX_ARM_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("--arm: cannot read {path}: {e}"))?;
    if bytes.len() as u64 > MAX_ARM_BYTES {
        return Err(format!(
            "--arm {path}: an arm description must be at most {MAX_ARM_BYTES} bytes"
        ));
    }
    let text = String::from_utf8(bytes).map_err(|_| format!("--arm {path}: not UTF-8 text"))?;
    let params: ArmParams =
        serde_json::from_str(&text).map_err(|e| format!("--arm {path}: {e}"))?;
    Arm::new(params).map_err(|e| format!("--arm {path}: {e}"))
}

const HELP: &str = "usage: power-assist inverse-dynamics --arm ARM.json --q Q1,Q2,... --qd ... --qdd ...\n  the n-link arm's rigid-body terms of eq. (6) at one state, as JSON (rad, rad/s, rad/s^2)\n";

/// Parses the flags and returns the JSON.
pub fn main(args: &[String]) -> Result<String, String> {
    let mut arm_path = None;
    let (mut q, mut qd, mut qdd) = (None, None, None);
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let slot = match flag.as_str() {
            "--help" | "-h" => return Ok(HELP.to_string()),
            "--arm" => &mut arm_path,
            "--q" => &mut q,
            "--qd" => &mut qd,
            "--qdd" => &mut qdd,
            other => {
                return Err(format!(
                    "inverse-dynamics: unknown flag '{}'; valid: --arm, --q, --qd, --qdd",
                    echo(other)
                ))
            }
        };
        *slot = Some(
            it.next()
                .ok_or_else(|| format!("{flag} needs a value"))?
                .clone(),
        );
    }
    let arm = read_arm(&arm_path.ok_or("--arm needs the path of an arm description (JSON)")?)?;
    let n = arm.joints();
    let q = numbers("--q", q.as_ref(), n)?;
    let qd = numbers("--qd", qd.as_ref(), n)?;
    let qdd = numbers("--qdd", qdd.as_ref(), n)?;
    let d = arm.dynamics(&q, &qd);
    let tau = arm.inverse_dynamics(&q, &qd, &qdd);
    let vecn = |v: &JointVector| Value::from((0..n).map(|i| v[i]).collect::<Vec<f64>>());
    let m: Vec<Value> = (0..n)
        .map(|i| Value::from((0..n).map(|j| d.mass_matrix[(i, j)]).collect::<Vec<f64>>()))
        .collect();
    let out = json!({
        "tau": vecn(&tau),
        "mass_matrix": m,
        "coriolis": vecn(&d.coriolis),
        "gravity": vecn(&d.gravity),
    });
    Ok(format!("{out}\n"))
}
