//! Reading a record as the paper read its figures: rates, final velocities, decay times,
//! overshoot, and each preset's metrics beside the paper's and the theory's values.

use super::{Readout, Scenario};
use crate::closed_loop::Sample;
use crate::paper;

pub(crate) fn velocities(samples: &[Sample]) -> impl Iterator<Item = (f64, f64)> + Clone + '_ {
    samples.iter().map(|s| (s.t_s, s.omega_meas_rad_s))
}

/// What the stability criteria read of a record: its (time, recorded velocity) points, in
/// order. A record of whole [`Sample`]s has them, and so has the compact record of those
/// two alone that the sweeps and the map keep (16 bytes a period instead of 160: issue 26).
pub trait VelocityRecord {
    /// The (t, recorded θ̇) points in time order.
    fn points(&self) -> impl Iterator<Item = (f64, f64)> + Clone + '_;
    /// The time of the last point.
    fn end_s(&self) -> Option<f64>;
}

impl VelocityRecord for [Sample] {
    fn points(&self) -> impl Iterator<Item = (f64, f64)> + Clone + '_ {
        velocities(self)
    }
    fn end_s(&self) -> Option<f64> {
        self.last().map(|s| s.t_s)
    }
}

impl VelocityRecord for [(f64, f64)] {
    fn points(&self) -> impl Iterator<Item = (f64, f64)> + Clone + '_ {
        self.iter().copied()
    }
    fn end_s(&self) -> Option<f64> {
        self.last().map(|p| p.0)
    }
}

/// Mean recorded velocity over the last `window_s` of the record.
pub fn final_velocity(samples: &[Sample], window_s: f64) -> f64 {
    let end = samples.last().map_or(0.0, |s| s.t_s);
    mean(
        velocities(samples)
            .filter(|(t, _)| *t >= end - window_s)
            .map(|(_, v)| v),
    )
}

fn mean(xs: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = xs.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 {
        0.0
    } else {
        sum / n as f64
    }
}

/// First time the recorded velocity reaches `level` (rising), if it does.
pub fn first_time_at_or_above(samples: &[Sample], level: f64) -> Option<f64> {
    velocities(samples)
        .find(|(_, v)| *v >= level)
        .map(|(t, _)| t)
}

/// First time the recorded velocity falls to `level` or below, if it does.
pub fn first_time_at_or_below(samples: &[Sample], level: f64) -> Option<f64> {
    velocities(samples)
        .find(|(_, v)| *v <= level)
        .map(|(t, _)| t)
}

/// Initial rate of a first-order rise, read as a first-order record is read by hand:
/// θ̇(∞) / t₆₃, with θ̇(∞) the mean of the last 0.5 s and t₆₃ the time the recorded velocity
/// first reaches 63.2 % of it (for eq. 23, θ̇(∞)/τ is exactly eq. 24).
pub fn first_order_initial_rate(samples: &[Sample]) -> Option<f64> {
    let w_inf = final_velocity(samples, 0.5);
    let t63 = first_time_at_or_above(samples, (1.0 - (-1.0f64).exp()) * w_inf)?;
    (t63 > 0.0).then(|| w_inf / t63)
}

/// Rate of a rise that does not settle (β = 1): least-squares slope of the recorded velocity
/// between its first passages of 10 % and 90 % of the A/D range, the "nearly linear increase"
/// up to the saturation that Sec. 4.2 describes.
pub fn ramp_rate(samples: &[Sample], full_scale_rad_s: f64) -> Option<f64> {
    let t_lo = first_time_at_or_above(samples, 0.1 * full_scale_rad_s)?;
    let t_hi = first_time_at_or_above(samples, 0.9 * full_scale_rad_s)?;
    let pts: Vec<(f64, f64)> = velocities(samples)
        .filter(|(t, _)| *t >= t_lo && *t <= t_hi)
        .collect();
    slope(&pts)
}

/// Least-squares slope of (x, y) points.
pub fn slope(pts: &[(f64, f64)]) -> Option<f64> {
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// Largest recorded velocity.
pub fn peak_velocity(samples: &[Sample]) -> f64 {
    velocities(samples)
        .map(|(_, v)| v)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Decay time constant: the time the recorded velocity first falls to 1/e of its start.
pub fn decay_time_constant(samples: &[Sample]) -> Option<f64> {
    let w0 = samples.first()?.omega_meas_rad_s;
    first_time_at_or_below(samples, w0 * (-1.0f64).exp())
}

/// Change of the recorded velocity over the record: mean of the last 0.1 s minus the start.
pub fn velocity_change(samples: &[Sample]) -> Option<f64> {
    let w0 = samples.first()?.omega_meas_rad_s;
    Some(final_velocity(samples, 0.1) - w0)
}

/// Overshoot of a step response: (peak − final) / final, final over the last 0.5 s.
pub fn overshoot(samples: &[Sample]) -> f64 {
    let f = final_velocity(samples, 0.5);
    if f.abs() < 1e-9 {
        0.0
    } else {
        (peak_velocity(samples) - f) / f
    }
}

/// Undershoot of a damping record: how far the velocity swings below zero, in rad/s.
pub fn undershoot(samples: &[Sample]) -> f64 {
    -velocities(samples).map(|(_, v)| v).fold(0.0, f64::min)
}

/// Half the peak-to-peak recorded velocity within `[t0, t1)`.
pub fn oscillation_amplitude(samples: &[Sample], t0: f64, t1: f64) -> f64 {
    oscillation_amplitude_of(samples, t0, t1)
}

/// [`oscillation_amplitude`] of any [`VelocityRecord`].
pub fn oscillation_amplitude_of<R: VelocityRecord + ?Sized>(record: &R, t0: f64, t1: f64) -> f64 {
    let mut swing = Swing::new(t0, t1);
    record.points().for_each(|p| swing.next(p));
    swing.amplitude()
}

/// [`oscillation_amplitude_of`] one point at a time, for a record that is not kept: the
/// lowest and highest recorded velocity within `[t0, t1)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Swing {
    t0: f64,
    t1: f64,
    lo: f64,
    hi: f64,
}

impl Swing {
    /// No point yet within `[t0, t1)`.
    pub fn new(t0: f64, t1: f64) -> Self {
        Self {
            t0,
            t1,
            lo: f64::INFINITY,
            hi: f64::NEG_INFINITY,
        }
    }

    /// The next (t, θ̇) of the record.
    pub fn next(&mut self, (t, v): (f64, f64)) {
        if t >= self.t0 && t < self.t1 {
            (self.lo, self.hi) = (self.lo.min(v), self.hi.max(v));
        }
    }

    /// Half the peak-to-peak velocity of the points so far within the window; 0 for none.
    pub fn amplitude(&self) -> f64 {
        if self.hi >= self.lo {
            0.5 * (self.hi - self.lo)
        } else {
            0.0
        }
    }
}

/// Frequency of the oscillation about its mean within `[t0, t1)`: (n − 1) periods between
/// the first and the last of n upward mean crossings, each interpolated linearly. 0 if fewer
/// than two crossings.
pub fn oscillation_frequency(samples: &[Sample], t0: f64, t1: f64) -> f64 {
    oscillation_frequency_of(samples, t0, t1)
}

/// [`oscillation_frequency`] of any [`VelocityRecord`].
pub fn oscillation_frequency_of<R: VelocityRecord + ?Sized>(record: &R, t0: f64, t1: f64) -> f64 {
    let pts: Vec<(f64, f64)> = record
        .points()
        .filter(|(t, _)| *t >= t0 && *t < t1)
        .collect();
    let m = mean(pts.iter().map(|p| p.1));
    let ups: Vec<f64> = pts
        .windows(2)
        .filter(|w| w[0].1 < m && w[1].1 >= m)
        .map(|w| w[0].0 + (m - w[0].1) / (w[1].1 - w[0].1) * (w[1].0 - w[0].0))
        .collect();
    match (ups.first(), ups.last()) {
        (Some(a), Some(b)) if ups.len() >= 2 && b > a => (ups.len() - 1) as f64 / (b - a),
        _ => 0.0,
    }
}

/// One metric of a scenario: the paper's value, the model's (measured from the record by the
/// method its function states) and the theory's (eqs. 23-26), where each exists.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metric {
    /// Stable key, `initial_rate`, …
    pub key: &'static str,
    /// What is measured, in words.
    pub label: &'static str,
    /// Where the theory's value comes from (`eq. 24`), or empty.
    pub source: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// The paper's value.
    pub paper: Option<f64>,
    /// The model's value, from the recorded samples.
    pub model: Option<f64>,
    /// The theory's value.
    pub theory: Option<f64>,
    /// Why model and paper differ, where they do beyond the reading tolerance.
    pub note: &'static str,
    /// Whether the paper's number is a calibration input of the model or an output.
    pub role: Role,
}

/// What a paper number is to the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// The model's parameters were derived from it (or it holds by construction): agreement
    /// is no evidence.
    Input,
    /// The model computes it from physics: agreement is a test.
    Output,
}

impl Role {
    /// `input` or `output`, as the JSON report writes it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Input => "input",
            Self::Output => "output",
        }
    }
}

impl Metric {
    fn input(self, why: &'static str) -> Self {
        Self {
            role: Role::Input,
            note: why,
            ..self
        }
    }
}

/// The metrics the paper reports for a preset scenario (by its typed [`Readout`]), measured on `samples` (its record).
/// Empty for a scenario the paper reports nothing on.
pub fn metrics(sc: &Scenario, samples: &[Sample]) -> Vec<Metric> {
    let th = sc.theory();
    let to = sc.params.winch.aux_weight_torque_nm();
    let fs = paper::AD_VELOCITY_LIMIT_RAD_S;
    let m = |key, label, source, unit, paper, model, theory: Option<f64>, note| Metric {
        key,
        label,
        source,
        unit,
        paper,
        model,
        theory,
        note,
        role: Role::Output,
    };
    let rate = th.map(|t| t.initial_rate(to));
    let fin = th.map(|t| t.final_velocity(to));
    match sc.readout {
        Readout::GravityOnly => vec![m("final_velocity", "final velocity", "", "rad/s",
            Some(paper::GRAVITY_ONLY_FINAL_VELOCITY_RAD_S), Some(final_velocity(samples, 0.5)),
            fin.map(|v| v.max(0.0)), "").input("calibration: zero by construction (the static friction 1.2 m g r exceeds the auxiliary weight's m g r)")],
        Readout::Fig7a => vec![
            m("initial_rate", "initial rate", "eq. 24", "rad/s^2", Some(paper::FIG7A_INITIAL_RATE_RAD_S2),
                first_order_initial_rate(samples), rate, "").input("calibration: J solved so that this record, through the model's D/A, reads 61 (calibration::calibrate; band: the calibration redone at each D/A offset); theory: eq. 24 with that J, which leaves out the D/A's 0.12 mN m"),
            m("final_velocity", "final velocity", "eq. 25", "rad/s", Some(paper::FIG7A_FINAL_VELOCITY_RAD_S),
                Some(final_velocity(samples, 0.5)), fin, "").input("calibration: F_b solved so that this record, through the model's D/A, reads 28 (calibration::calibrate); theory: eq. 25 with that F_b"),
        ],
        Readout::Fig7b => vec![
            m("initial_rate", "initial rate", "eq. 24", "rad/s^2", Some(paper::FIG7B_INITIAL_RATE_RAD_S2),
                first_order_initial_rate(samples), rate,
                "the 10 Hz filter delays the viscous compensation: an added inertia F_b*sqrt(2)/w_c"),
            m("final_velocity", "final velocity", "eq. 25", "rad/s", Some(paper::FIG7B_FINAL_VELOCITY_RAD_S),
                Some(final_velocity(samples, 0.5)), fin,
                "named deviation, unexplained: eq. 25 doubles 7(a); the calibrated model reads 1.92-1.98 times its 28 at every D/A offset (the D/A's rounding of the held torque does not double), band 54.1-55.2; from above it holds a second equilibrium 1.6 rad/s higher (fig7b.final_velocity_from_above). An F_b_hat error cannot close the gap: +6 % would be needed, and the flat beta = 1 record bounds it to 1-2 %"),
        ],
        Readout::Fig7c => vec![
            m("rate", "constant acceleration", "eq. 24", "rad/s^2", Some(paper::FIG7C_RATE_RAD_S2),
                ramp_rate(samples, fs), rate, ""),
            m("saturation_velocity", "recorded velocity limit", "A/D", "rad/s",
                Some(paper::FIG7C_SATURATION_VELOCITY_RAD_S), Some(peak_velocity(samples)), None, "")
                .input("calibration: the A/D range is set to the reported 66 rad/s"),
        ],
        Readout::Fig7d => vec![m("initial_rate", "initial rate", "eq. 24", "rad/s^2", Some(paper::FIG7D_INITIAL_RATE_RAD_S2),
            ramp_rate(samples, fs), rate, "filter lag of the viscous and inertia terms lowers the theory's 2 x 7(a)")],
        Readout::Fig8 => vec![m("time_constant", "decay to 1/e of 60 rad/s", "eq. 26", "s", None,
            decay_time_constant(samples), th.map(|t| t.time_constant_s()), "")],
        Readout::Fig8Beta1 => vec![m("velocity_change", "velocity change over 5 s", "beta = 1", "rad/s",
            Some(paper::FIG8_BETA1_VELOCITY_CHANGE_RAD_S), velocity_change(samples), Some(0.0), "")],
        Readout::Fig9Step => vec![m("overshoot",
            "overshoot of the step response", "", "1", None, Some(overshoot(samples)), None, "")],
        Readout::Fig9Damping => vec![m("undershoot", "swing below zero after release", "", "rad/s",
            None, Some(undershoot(samples)), None, "")],
        Readout::None => Vec::new(),
    }
}

/// The hand's pull over a record, as the page's lessons report it: the force at the cord
/// (the manual torque less the auxiliary weight's, over r) while the weight moves
/// (|θ̇| > 0.5 rad/s), and what the detector saw meanwhile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandPull {
    /// Mean force at the hand while moving.
    pub mean_n: f64,
    /// Largest force at the hand while moving.
    pub peak_n: f64,
    /// Mean detected force (T̂_o / r) while moving.
    pub detected_n: f64,
    /// How far the weight went down while the hand was on it (more than 0.05 N at the cord,
    /// pulling or holding back), metres: a weight that runs down by itself, with no hand on
    /// it, adds nothing.
    pub pulled_m: f64,
}

/// The [`HandPull`] of a record.
pub fn hand_pull(samples: &[Sample], drum_radius_m: f64, aux_torque_nm: f64) -> HandPull {
    let moving: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.omega_rad_s.abs() > 0.5)
        .collect();
    let n = moving.len().max(1) as f64;
    let hand = |s: &Sample| (s.manual_torque_nm - aux_torque_nm) / drum_radius_m;
    HandPull {
        mean_n: moving.iter().map(|s| hand(s)).sum::<f64>() / n,
        peak_n: moving.iter().map(|s| hand(s).abs()).fold(0.0, f64::max),
        detected_n: moving
            .iter()
            .map(|s| s.detected_manual_torque_nm / drum_radius_m)
            .sum::<f64>()
            / n,
        pulled_m: samples
            .windows(2)
            .filter(|w| hand(&w[1]).abs() > 0.05)
            .map(|w| (w[1].theta_rad - w[0].theta_rad).max(0.0) * drum_radius_m)
            .sum(),
    }
}

/// A push on a weight that does not move: how hard, how long, and what the detector read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RestPush {
    /// Mean force at the hand while it pushed and the weight stayed put.
    pub push_n: f64,
    /// How long it pushed so.
    pub held_s: f64,
    /// Mean detected force meanwhile.
    pub detected_n: f64,
}

/// The [`RestPush`] of a record: samples at rest (θ̇ = 0) with more than 0.05 N at the hand.
pub fn rest_push(
    samples: &[Sample],
    drum_radius_m: f64,
    aux_torque_nm: f64,
    period_s: f64,
) -> RestPush {
    let hand = |s: &Sample| (s.manual_torque_nm - aux_torque_nm) / drum_radius_m;
    let pushing: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.omega_rad_s == 0.0 && hand(s).abs() > 0.05)
        .collect();
    let n = pushing.len().max(1) as f64;
    RestPush {
        push_n: pushing.iter().map(|s| hand(s)).sum::<f64>() / n,
        held_s: pushing.len() as f64 * period_s,
        detected_n: pushing
            .iter()
            .map(|s| s.detected_manual_torque_nm / drum_radius_m)
            .sum::<f64>()
            / n,
    }
}

/// The weight with nobody's hand on it, over a window of a record: how fast it moved by
/// itself and what the detector read (a model error reads as a hand, eq. 15).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Untouched {
    /// Mean velocity at the cord, m/s (positive down).
    pub velocity_m_s: f64,
    /// Mean detected force T̂_o / r, N (positive down).
    pub detected_n: f64,
}

/// The [`Untouched`] of a record's samples from `from_s` to `to_s` (the caller knows no hand
/// was on the weight then).
pub fn untouched(samples: &[Sample], drum_radius_m: f64, from_s: f64, to_s: f64) -> Untouched {
    let window: Vec<&Sample> = samples
        .iter()
        .filter(|s| (from_s..=to_s).contains(&s.t_s))
        .collect();
    let n = window.len().max(1) as f64;
    Untouched {
        velocity_m_s: window.iter().map(|s| s.omega_rad_s).sum::<f64>() * drum_radius_m / n,
        detected_n: window
            .iter()
            .map(|s| s.detected_manual_torque_nm)
            .sum::<f64>()
            / drum_radius_m
            / n,
    }
}

/// How the detected manual torque followed the true one over a record (the lesson "Follow
/// your hand through the detector").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Follow {
    /// The delay that brings the detected force closest to the true one (RMS), s.
    pub lag_s: f64,
    /// The RMS of detected minus true force at the cord, as they are, N.
    pub rms_n: f64,
    /// The same with the detected force moved back by `lag_s`, N.
    pub rms_at_lag_n: f64,
    /// The RMS of the true force's changes about its mean: how much the hand varied it, N.
    pub swing_n: f64,
    /// The largest share of the detector's model, |Ĵ θ̈ + F̂_b θ̇ + F̂_c + ĝ|, N at the cord.
    pub model_peak_n: f64,
    /// The largest measured motor torque |T̂_m|, N at the cord.
    pub motor_peak_n: f64,
    /// Seconds of the record compared (samples moving, outside the rest band).
    pub seconds: f64,
}

/// The longest delay [`follow`] looks for, s (four times the 10 Hz filter's 22.5 ms).
pub const FOLLOW_MAX_LAG_S: f64 = 0.1;

/// Every this many control periods one pair is compared: 1 ms steps of the delay at 3.84 kHz.
pub const FOLLOW_STRIDE: usize = 4;

/// How many samples [`follow`] compares in a record: those outside the rest band, after the
/// first [`FOLLOW_MAX_LAG_S`], every [`FOLLOW_STRIDE`]-th.
fn follow_compared(samples: &[Sample], period_s: f64) -> usize {
    let max_k = (FOLLOW_MAX_LAG_S / period_s).round() as usize;
    samples
        .iter()
        .skip(max_k)
        .step_by(FOLLOW_STRIDE)
        .filter(|s| !s.at_rest)
        .count()
}

/// The seconds of motion [`follow`] compares in a record (its [`Follow::seconds`]), without
/// the search for the delay.
pub fn follow_seconds(samples: &[Sample], period_s: f64) -> f64 {
    (follow_compared(samples, period_s) * FOLLOW_STRIDE) as f64 * period_s
}

/// The [`Follow`] of a record with the hats `h`: over its samples where the weight moves (a
/// sample at rest reads the static band, not a lag), the delay in steps of
/// [`FOLLOW_STRIDE`] periods up to [`FOLLOW_MAX_LAG_S`] that makes detected(t) closest to
/// true(t − delay); `None` with under 0.2 s of motion.
pub fn follow(
    samples: &[Sample],
    h: &crate::detector::Identified,
    drum_radius_m: f64,
    period_s: f64,
) -> Option<Follow> {
    let r = drum_radius_m;
    let max_k = (FOLLOW_MAX_LAG_S / period_s).round() as usize;
    let pairs = |k: usize| {
        samples
            .iter()
            .enumerate()
            .skip(max_k)
            .step_by(FOLLOW_STRIDE)
            .filter(|(_, s)| !s.at_rest)
            .map(move |(i, s)| {
                (
                    s.detected_manual_torque_nm / r,
                    samples[i - k].manual_torque_nm / r,
                )
            })
    };
    let n = follow_compared(samples, period_s);
    let seconds = follow_seconds(samples, period_s);
    if seconds < 0.2 {
        return None;
    }
    let rms = |k: usize| (pairs(k).map(|(d, t)| (d - t).powi(2)).sum::<f64>() / n as f64).sqrt();
    let best = (0..=max_k)
        .step_by(FOLLOW_STRIDE)
        .map(|k| (k, rms(k)))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    let mean = pairs(0).map(|(_, t)| t).sum::<f64>() / n as f64;
    let swing = (pairs(0).map(|(_, t)| (t - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    let moving = || samples.iter().filter(|s| !s.at_rest);
    let peak = |f: &dyn Fn(&Sample) -> f64| moving().map(|s| f(s).abs()).fold(0.0, f64::max) / r;
    Some(Follow {
        lag_s: best.0 as f64 * period_s,
        rms_n: rms(0),
        rms_at_lag_n: best.1,
        swing_n: swing,
        model_peak_n: peak(&|s| crate::probe::model_share(&s.measurement(), h)),
        motor_peak_n: peak(&|s| s.measured_motor_torque_nm),
        seconds,
    })
}
