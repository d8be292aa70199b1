//! The control periods' signals, as the main module hands them to the on-demand module: a
//! flat list of numbers, [`WIDTH`] per period, so that one typed array crosses JavaScript
//! per frame. Encoding and decoding are exact (f64 throughout), so the on-demand module's
//! estimators see what [`Signals::of`] would give them inside the main module.

use power_assist::arm::{JointVector, MAX_LINKS};
use power_assist::arm_loop::ArmSample;
use power_assist::closed_loop::Sample;
use power_assist::detector::Measurement;
use power_assist::estimators::{coulomb_direction, Signals};
use power_assist::identification::Record;

/// Numbers per control period.
pub const WIDTH: usize = 10;
/// The most periods kept untaken (10 s at the 0.26 ms period); older ones are dropped, so a
/// feed nobody reads cannot grow without bound.
pub const MAX_PERIODS: usize = 40_000;

/// One period's row: t, θ, the tacho's reading, T̂_m's reading, the filtered θ̇, θ̈ and T̂_m,
/// the Coulomb direction, the rest flag and the true hand torque T_o.
pub fn row(s: &Sample) -> [f64; WIDTH] {
    [
        s.t_s,
        s.theta_rad,
        s.omega_meas_rad_s,
        s.motor_torque_reading_nm,
        s.omega_filtered_rad_s,
        s.accel_filtered_rad_s2,
        s.measured_motor_torque_nm,
        s.direction,
        f64::from(u8::from(s.at_rest)),
        s.manual_torque_nm,
    ]
}

/// Refused, naming the rule, unless `rows` holds whole rows of `width` finite numbers and
/// `from_s` is finite: what a module checks before it reads a feed.
pub fn check_rows(rows: &[f64], width: usize, from_s: f64) -> Result<(), String> {
    if rows.len().is_multiple_of(width) && rows.iter().all(|x| x.is_finite()) && from_s.is_finite()
    {
        Ok(())
    } else {
        Err(format!(
            "rows must be finite numbers, {width} per control period, and from_s finite"
        ))
    }
}

/// An identification record as one module hands it to the other: a (tacho reading, current
/// reading) pair per control period.
pub fn record_pairs(rec: &Record) -> Vec<f64> {
    rec.omega_rad_s
        .iter()
        .zip(&rec.current_a)
        .flat_map(|(w, i)| [*w, *i])
        .collect()
}

/// The record of [`record_pairs`]'s numbers, sampled every `period_s`; refused unless whole
/// pairs.
pub fn record_of_pairs(pairs: &[f64], period_s: f64) -> Result<Record, String> {
    if !pairs.len().is_multiple_of(2) {
        return Err("record must hold a (velocity, current) pair per control period".into());
    }
    Ok(Record {
        period_s,
        omega_rad_s: pairs.iter().step_by(2).copied().collect(),
        current_a: pairs.iter().skip(1).step_by(2).copied().collect(),
        note: None,
    })
}

/// Appends a period to a feed that is on (`Some`).
pub fn push(feed: &mut Option<Vec<f64>>, s: &Sample) {
    if let Some(v) = feed {
        if v.len() >= MAX_PERIODS * WIDTH {
            v.drain(..v.len() / 2);
        }
        v.extend_from_slice(&row(s));
    }
}

/// A decoded row: its time, the true hand torque, and the estimators' signals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Period {
    /// The run's time, s.
    pub t_s: f64,
    /// The true T_o, N·m.
    pub manual_torque_nm: f64,
    /// What the estimators read.
    pub signals: Signals,
}

/// Decodes one row (`WIDTH` numbers) with the loop's rest band.
pub fn period(r: &[f64; WIDTH], rest_band_rad_s: f64) -> Period {
    Period {
        t_s: r[0],
        manual_torque_nm: r[9],
        signals: Signals {
            theta_rad: r[1],
            omega_rad_s: r[2],
            motor_torque_nm: r[3],
            coulomb_direction: coulomb_direction(r[2], rest_band_rad_s),
            filtered: Measurement {
                theta_rad: r[1],
                omega_rad_s: r[4],
                accel_rad_s2: r[5],
                motor_torque_nm: r[6],
                direction: r[7],
                at_rest: r[8] != 0.0,
            },
        },
    }
}

/// Numbers per arm control period: t, then per joint (all [`MAX_LINKS`] of them) θ, the
/// tacho's reading, T̂_m's reading, the Coulomb direction, the true external torque and
/// eq. (6)'s T̂_o.
pub const ARM_WIDTH: usize = 1 + 6 * MAX_LINKS;

/// One arm period's row.
pub fn arm_row(s: &ArmSample) -> [f64; ARM_WIDTH] {
    let mut r = [0.0; ARM_WIDTH];
    r[0] = s.t_s;
    for (k, v) in [
        &s.q,
        &s.qd_meas,
        &s.motor_reading,
        &s.coulomb_direction,
        &s.external,
        &s.detected,
    ]
    .into_iter()
    .enumerate()
    {
        r[1 + k * MAX_LINKS..1 + (k + 1) * MAX_LINKS].copy_from_slice(v.as_slice());
    }
    r
}

/// Appends an arm period to a feed that is on (`Some`), bounded as [`push`] is.
pub fn push_arm(feed: &mut Option<Vec<f64>>, s: &ArmSample) {
    if let Some(v) = feed {
        if v.len() >= MAX_PERIODS * ARM_WIDTH {
            v.drain(..v.len() / 2);
        }
        v.extend_from_slice(&arm_row(s));
    }
}

/// A decoded arm row: what the momentum observer reads, the truth and eq. (6). The fields a
/// row does not carry (the true velocities, the motor torques, the tip sensor) are zero.
pub fn arm_sample(r: &[f64; ARM_WIDTH]) -> ArmSample {
    let v =
        |k: usize| JointVector::from_column_slice(&r[1 + k * MAX_LINKS..1 + (k + 1) * MAX_LINKS]);
    ArmSample {
        t_s: r[0],
        q: v(0),
        qd: JointVector::zeros(),
        motor: JointVector::zeros(),
        external: v(4),
        detected: v(5),
        tip_sensor_n: nalgebra::Vector2::zeros(),
        qd_meas: v(1),
        motor_reading: v(2),
        coulomb_direction: v(3),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use power_assist::closed_loop::{ClosedLoop, Hand, LoopParams};

    #[test]
    fn a_decoded_row_is_what_the_estimators_read_from_the_sample() {
        let mut lp = ClosedLoop::new(LoopParams::default()).unwrap();
        let rest = lp.params().rest_band_rad_s;
        let mut n = 0;
        lp.step_recording(Hand::Free, 0.2, |s| {
            let p = period(&row(s), rest);
            assert_eq!(p.signals, Signals::of(s, rest));
            assert_eq!((p.t_s, p.manual_torque_nm), (s.t_s, s.manual_torque_nm));
            n += 1;
        });
        assert!(n > 700, "{n} periods");
    }

    #[test]
    fn a_record_crosses_as_pairs_unchanged_and_half_a_pair_is_refused() {
        let rec = Record {
            period_s: 0.001,
            omega_rad_s: vec![0.5, -1.25, 3.0],
            current_a: vec![0.1, 0.2, -0.3],
            note: None,
        };
        let pairs = record_pairs(&rec);
        assert_eq!(pairs, [0.5, 0.1, -1.25, 0.2, 3.0, -0.3]);
        assert_eq!(record_of_pairs(&pairs, 0.001).unwrap(), rec);
        assert!(record_of_pairs(&pairs[1..], 0.001)
            .unwrap_err()
            .contains("pair"));
        assert!(check_rows(&[0.0; 6], 3, 0.0).is_ok());
        for (rows, from) in [
            (&[0.0; 5][..], 0.0),
            (&[f64::NAN; 3][..], 0.0),
            (&[0.0; 3][..], f64::INFINITY),
        ] {
            assert!(check_rows(rows, 3, from)
                .unwrap_err()
                .contains("3 per control period"));
        }
    }

    #[test]
    fn a_feed_that_is_off_keeps_nothing_and_one_nobody_reads_stays_bounded() {
        let mut lp = ClosedLoop::new(LoopParams::default()).unwrap();
        let (mut off, mut on) = (None, Some(Vec::new()));
        lp.step_recording(Hand::Free, 12.0, |s| {
            push(&mut off, s);
            push(&mut on, s);
        });
        assert!(off.is_none());
        let v = on.unwrap();
        assert!(v.len() <= MAX_PERIODS * WIDTH && v.len() % WIDTH == 0);
        assert!(v.len() > MAX_PERIODS * WIDTH / 2);
    }

    #[test]
    fn a_decoded_arm_row_carries_what_the_momentum_observer_reads() {
        let mut lp =
            power_assist::arm_loop::ArmLoop::new(power_assist::arm_loop::ArmLoopParams::two_link(
                power_assist::arm_loop::ArmLaw::GravityOnly,
            ))
            .unwrap();
        let mut n = 0;
        lp.step_recording(&[], 0.05, |s| {
            let d = arm_sample(&arm_row(s));
            assert_eq!((d.t_s, d.q, d.qd_meas), (s.t_s, s.q, s.qd_meas));
            assert_eq!(
                (d.motor_reading, d.coulomb_direction),
                (s.motor_reading, s.coulomb_direction)
            );
            assert_eq!((d.external, d.detected), (s.external, s.detected));
            n += 1;
        });
        assert!(n > 10, "{n} periods");
    }
}
