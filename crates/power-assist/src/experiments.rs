//! The experiments of Sec. 4 as named, reusable scenarios, each following the paper's
//! protocol and returning its traces and its metrics, measured from the recorded (A/D)
//! velocity by the methods stated on each metric function.

use crate::assist::{AssistLaw, Compensation};
use crate::closed_loop::{ClosedLoop, Hand, LoopParams, Sample};
use crate::error::ParamError;
use crate::paper;
use crate::plant::WinchParams;
use crate::sensors::SensorParams;
use crate::theory::AssistedWinch;

/// How a run starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Protocol {
    /// Sec. 4.2: at rest, the 0.1 kg auxiliary weight hung at t = 0 (the step manual force).
    Step,
    /// Sec. 4.3: no auxiliary weight, the weight first falling at 60 rad/s, assistance from t = 0.
    Damping,
}

/// A named scenario: the loop's parameters, how long it runs, and its protocol.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scenario {
    /// Stable identifier (`fig7a`, …), as the CLI's and the page's presets use.
    pub id: &'static str,
    /// What the paper calls it.
    pub title: &'static str,
    /// The protocol.
    pub protocol: Protocol,
    /// Everything else.
    pub params: LoopParams,
    /// Record length.
    pub duration_s: f64,
}

/// Where the weight starts: 0.5 m below the top stop, leaving 5.5 m of cord below it.
pub const START_THETA_RAD: f64 = 50.0;

impl Scenario {
    /// A scenario for `gains` under eq. (16) with the given protocol and sensors.
    pub fn variable(
        id: &'static str,
        title: &'static str,
        protocol: Protocol,
        gains: Compensation,
        duration_s: f64,
    ) -> Self {
        let (winch, omega0) = match protocol {
            Protocol::Step => (WinchParams::with_aux_weight(), 0.0),
            Protocol::Damping => (WinchParams::default(), paper::FIG8_INITIAL_VELOCITY_RAD_S),
        };
        Self {
            id,
            title,
            protocol,
            params: LoopParams {
                winch,
                law: AssistLaw::Variable(gains),
                initial_theta_rad: START_THETA_RAD,
                initial_omega_rad_s: omega0,
                ..LoopParams::default()
            },
            duration_s,
        }
    }

    /// The same scenario with other sensors.
    pub fn with_sensors(mut self, sensors: SensorParams) -> Self {
        self.params.sensors = sensors;
        self
    }

    /// The compensation gains of this scenario (eq. 16), or the equivalent of eq. (13).
    pub fn gains(&self) -> Option<Compensation> {
        match self.params.law {
            AssistLaw::Variable(c) => Some(c),
            AssistLaw::GainVoltage { gain } => Some(AssistLaw::equivalent_compensation(gain)),
            _ => None,
        }
    }

    /// The theory of eqs. (23)-(26) for this scenario, where its law has gains.
    pub fn theory(&self) -> Option<AssistedWinch> {
        self.gains()
            .map(|g| AssistedWinch::new(&self.params.winch, g))
    }

    /// The theory curve: eq. (23) for a step, eq. (26) for damping.
    pub fn theory_velocity(&self, t_s: f64) -> Option<f64> {
        let th = self.theory()?;
        Some(match self.protocol {
            Protocol::Step => th.step_velocity(self.params.winch.aux_weight_torque_nm(), t_s),
            Protocol::Damping => th.damping_velocity(self.params.initial_omega_rad_s, t_s),
        })
    }

    /// Runs the scenario with no hand on the weight.
    pub fn run(&self) -> Result<Vec<Sample>, ParamError> {
        run(self.params, Hand::Free, self.duration_s)
    }

    /// The quantisation band of a metric: its range over the nominal run and the runs with the
    /// D/A offset at each of [`BAND_OFFSETS_LSB`]. `None` where a run has no value.
    pub fn quantisation_band(
        &self,
        metric: impl Fn(&[Sample]) -> Option<f64>,
    ) -> Result<Option<(f64, f64)>, ParamError> {
        let mut range: Option<(f64, f64)> = None;
        for offset in std::iter::once(0.0).chain(BAND_OFFSETS_LSB) {
            let mut sc = *self;
            sc.params.sensors.dac_offset_lsb = offset;
            let Some(v) = metric(&sc.run()?) else {
                return Ok(None);
            };
            range = Some(range.map_or((v, v), |(lo, hi)| (lo.min(v), hi.max(v))));
        }
        Ok(range)
    }
}

/// The D/A offsets (in LSB) over which a quantisation band is taken, besides the nominal 0: a
/// trimmed converter's offset lies within ±½ LSB, which shifts every D/A level by as much, so a
/// steady state that sits on one D/A level moves across its whole band.
pub const BAND_OFFSETS_LSB: [f64; 4] = [-0.5, -0.25, 0.25, 0.5];

/// Longest record [`run`] makes (a minute of samples is 230,000 rows).
pub const MAX_RUN_S: f64 = 600.0;

/// Runs a loop for `duration_s` (in [0, [`MAX_RUN_S`]]), recording every control period: one
/// sample per period, the first at t = 0.
pub fn run(params: LoopParams, hand: Hand, duration_s: f64) -> Result<Vec<Sample>, ParamError> {
    crate::error::check_range("duration_s", duration_s, 0.0, MAX_RUN_S)?;
    let mut lp = ClosedLoop::new(params)?;
    let n = (duration_s / params.sensors.control_period_s).ceil() as usize;
    let mut out = Vec::with_capacity(n + 1);
    // `step` advances at most MAX_STEP_S a call (a stalled page must not freeze): go in chunks.
    let mut left = duration_s;
    while left > 0.0 {
        let dt = left.min(crate::closed_loop::MAX_STEP_S);
        lp.step_recording(hand, dt, |s| out.push(*s));
        left -= dt;
    }
    Ok(out)
}

/// Sec. 4.2's first case: only gravity compensated (α = β = γ = 0, δ = 1).
pub fn gravity_only() -> Scenario {
    Scenario::variable(
        "gravity-only",
        "Gravity compensation only (α = β = γ = 0, δ = 1)",
        Protocol::Step,
        Compensation::new(0.0, 0.0, 0.0, 1.0),
        3.0,
    )
}

/// Fig. 7 (a)-(d): step response. `letter` is 'a'..='d'.
pub fn fig7(letter: char) -> Option<Scenario> {
    let (id, title, g, d) = match letter {
        'a' => ("fig7a", "Fig. 7(a): α = β = 0, γ = δ = 1", (0.0, 0.0), 4.0),
        'b' => (
            "fig7b",
            "Fig. 7(b): α = 0, β = 0.5, γ = δ = 1",
            (0.0, 0.5),
            7.0,
        ),
        'c' => ("fig7c", "Fig. 7(c): α = 0, β = γ = δ = 1", (0.0, 1.0), 3.0),
        'd' => (
            "fig7d",
            "Fig. 7(d): α = 0.5, β = γ = δ = 1",
            (0.5, 1.0),
            2.0,
        ),
        _ => return None,
    };
    Some(Scenario::variable(
        id,
        title,
        Protocol::Step,
        Compensation::new(g.0, g.1, 1.0, 1.0),
        d,
    ))
}

/// Fig. 8 (a)-(c): damping from 60 rad/s. `letter` is 'a'..='c'.
pub fn fig8(letter: char) -> Option<Scenario> {
    let (id, title, g) = match letter {
        'a' => ("fig8a", "Fig. 8(a): α = β = 0, γ = δ = 1", (0.0, 0.0)),
        'b' => ("fig8b", "Fig. 8(b): α = 0, β = 0.5, γ = δ = 1", (0.0, 0.5)),
        'c' => ("fig8c", "Fig. 8(c): α = β = 0.5, γ = δ = 1", (0.5, 0.5)),
        _ => return None,
    };
    Some(Scenario::variable(
        id,
        title,
        Protocol::Damping,
        Compensation::new(g.0, g.1, 1.0, 1.0),
        4.0,
    ))
}

/// Sec. 4.4: damping with β = 1 ("the main weight continues to fall at the initial speed").
pub fn fig8_beta1(alpha: f64) -> Scenario {
    Scenario::variable(
        "fig8-beta1",
        "Sec. 4.4: β = 1 damping (γ = δ = 1)",
        Protocol::Damping,
        Compensation::new(alpha, 1.0, 1.0, 1.0),
        5.0,
    )
}

/// Fig. 9 (a)-(d): overshoot and hunting, β = 0, γ = δ = 1. `letter` is 'a'..='d'.
pub fn fig9(letter: char) -> Option<Scenario> {
    let (id, title, alpha, protocol) = match letter {
        'a' => (
            "fig9a",
            "Fig. 9(a): step, α = 0.85",
            paper::FIG9_ALPHA_OVERSHOOT,
            Protocol::Step,
        ),
        'b' => (
            "fig9b",
            "Fig. 9(b): damping, α = 0.85",
            paper::FIG9_ALPHA_OVERSHOOT,
            Protocol::Damping,
        ),
        'c' => (
            "fig9c",
            "Fig. 9(c): step, α = 0.92",
            paper::FIG9_ALPHA_HUNTING,
            Protocol::Step,
        ),
        'd' => (
            "fig9d",
            "Fig. 9(d): damping, α = 0.92",
            paper::FIG9_ALPHA_HUNTING,
            Protocol::Damping,
        ),
        _ => return None,
    };
    Some(Scenario::variable(
        id,
        title,
        protocol,
        Compensation::new(alpha, 0.0, 1.0, 1.0),
        4.0,
    ))
}

/// Every preset scenario, in the paper's order.
pub fn presets() -> Vec<Scenario> {
    let mut v = vec![gravity_only()];
    v.extend("abcd".chars().filter_map(fig7));
    v.extend("abc".chars().filter_map(fig8));
    v.push(fig8_beta1(0.0));
    v.extend("abcd".chars().filter_map(fig9));
    v
}

/// Looks a preset up by id.
pub fn preset(id: &str) -> Option<Scenario> {
    presets().into_iter().find(|s| s.id == id)
}

fn velocities(samples: &[Sample]) -> impl Iterator<Item = (f64, f64)> + '_ {
    samples.iter().map(|s| (s.t_s, s.omega_meas_rad_s))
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
    let (lo, hi) = velocities(samples)
        .filter(|(t, _)| *t >= t0 && *t < t1)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, v)| {
            (lo.min(v), hi.max(v))
        });
    if hi >= lo {
        0.5 * (hi - lo)
    } else {
        0.0
    }
}

/// Frequency of the oscillation about its mean within `[t0, t1)`: (n − 1) periods between
/// the first and the last of n upward mean crossings, each interpolated linearly. 0 if fewer
/// than two crossings.
pub fn oscillation_frequency(samples: &[Sample], t0: f64, t1: f64) -> f64 {
    let pts: Vec<(f64, f64)> = velocities(samples)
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

/// Times of the velocity reversals of a record: the turning points of the recorded velocity
/// that differ from the previous turning point (or the start) by more than `hysteresis_rad_s`.
pub fn reversals(samples: &[Sample], hysteresis_rad_s: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let Some(first) = samples.first() else {
        return out;
    };
    // dir: +1 rising (tracking a maximum), −1 falling (tracking a minimum), 0 not yet known.
    let (mut dir, mut ext, mut t_ext) = (0.0, first.omega_meas_rad_s, first.t_s);
    let (mut lo, mut hi) = (ext, ext);
    for (t, v) in velocities(samples) {
        if dir == 0.0 {
            lo = lo.min(v);
            hi = hi.max(v);
            if v - lo > hysteresis_rad_s {
                (dir, ext, t_ext) = (1.0, v, t);
            } else if hi - v > hysteresis_rad_s {
                (dir, ext, t_ext) = (-1.0, v, t);
            }
        } else if (v - ext) * dir > 0.0 {
            (ext, t_ext) = (v, t);
        } else if (ext - v) * dir > hysteresis_rad_s {
            out.push(t_ext);
            (dir, ext, t_ext) = (-dir, v, t);
        }
    }
    out
}

/// Frequency of a train of reversals: two reversals a period.
pub fn reversal_frequency(times: &[f64]) -> f64 {
    match (times.first(), times.last()) {
        (Some(a), Some(b)) if times.len() >= 2 && b > a => {
            (times.len() - 1) as f64 / (2.0 * (b - a))
        }
        _ => 0.0,
    }
}

/// Visible ringing (what the paper's records show as hunting): at least
/// [`RINGING_MIN_REVERSALS`] velocity reversals larger than [`RINGING_MIN_SWING_RAD_S`] within
/// the record. Returns the ringing frequency.
pub fn ringing(samples: &[Sample]) -> Option<f64> {
    let r = reversals(samples, RINGING_MIN_SWING_RAD_S);
    (r.len() >= RINGING_MIN_REVERSALS).then(|| reversal_frequency(&r))
}

/// Visible ringing needs this many reversals: two whole cycles, more than one overshoot and
/// its rebound.
pub const RINGING_MIN_REVERSALS: usize = 4;
/// A reversal counts when the swing exceeds 2 rad/s (7 % of Fig. 7(a)'s 28 rad/s, 124 A/D
/// steps: a line width and more on a record of the paper's scale).
pub const RINGING_MIN_SWING_RAD_S: f64 = 2.0;

/// Sustained instability: in the last 4 s of an 8 s record, an oscillation of more than
/// [`HUNTING_MIN_AMPLITUDE_RAD_S`] that does not decay by more than 20 % from one 2 s window
/// to the next. Returns its frequency.
pub fn hunting(samples: &[Sample]) -> Option<f64> {
    let a1 = oscillation_amplitude(samples, 4.0, 6.0);
    let a2 = oscillation_amplitude(samples, 6.0, 8.0);
    (a2 > HUNTING_MIN_AMPLITUDE_RAD_S && a2 >= 0.8 * a1)
        .then(|| oscillation_frequency(samples, 4.0, 8.0))
}

/// Hunting must exceed 1 rad/s amplitude (3.5 % of Fig. 7(a)'s 28 rad/s, 30 A/D steps).
pub const HUNTING_MIN_AMPLITUDE_RAD_S: f64 = 1.0;
/// Length of each run of the α sweep.
pub const SWEEP_RUN_S: f64 = 8.0;
/// The α sweep's grid: from 0.60 to 1.20 in steps of 0.02; an onset is then refined between
/// its grid point and the one below by bisection to [`SWEEP_RESOLUTION`].
pub const SWEEP_GRID: (f64, f64, f64) = (0.60, 1.20, 0.02);
/// Resolution of a refined onset.
pub const SWEEP_RESOLUTION: f64 = 1e-3;

/// The onset of one criterion found by the sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Onset {
    /// Smallest α (to [`SWEEP_RESOLUTION`]) that meets the criterion.
    pub alpha: f64,
    /// Frequency of the oscillation there.
    pub frequency_hz: f64,
}

/// Both onsets of one sweep; `None` where the grid's largest α does not meet the criterion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Onsets {
    /// Visible ringing ([`ringing`]).
    pub ringing: Option<Onset>,
    /// Sustained instability ([`hunting`]).
    pub hunting: Option<Onset>,
}

/// Which criterion a sweep refines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Criterion {
    Ringing,
    Hunting,
}

/// The α sweep of Sec. 4.4 for one protocol (Fig. 9's step or damping), this β (γ = δ = 1)
/// and these base parameters (sensors, hats, torque source). The sweep is not monotonic (the
/// weight can reverse and stick between hunting bands), so each onset is found by a scan on
/// [`SWEEP_GRID`] and refined only between the first grid point that meets it and the one below.
pub fn alpha_sweep(protocol: Protocol, beta: f64, base: &LoopParams) -> Result<Onsets, ParamError> {
    let run_at = |alpha: f64| -> Result<Vec<Sample>, ParamError> {
        let sc = Scenario::variable(
            "sweep",
            "α sweep",
            protocol,
            Compensation::new(alpha, beta, 1.0, 1.0),
            SWEEP_RUN_S,
        );
        let params = LoopParams {
            sensors: base.sensors,
            hat_errors: base.hat_errors,
            torque_source: base.torque_source,
            ..sc.params
        };
        run(params, Hand::Free, SWEEP_RUN_S)
    };
    let test = |c: Criterion, s: &[Sample]| match c {
        Criterion::Ringing => ringing(s),
        Criterion::Hunting => hunting(s),
    };
    let (lo, hi, step) = SWEEP_GRID;
    let n = ((hi - lo) / step).round() as usize;
    let mut first: [Option<(f64, f64)>; 2] = [None, None];
    for k in 0..=n {
        let alpha = (lo + step * k as f64).min(hi);
        let s = run_at(alpha)?;
        for (slot, c) in first
            .iter_mut()
            .zip([Criterion::Ringing, Criterion::Hunting])
        {
            if slot.is_none() {
                if let Some(f) = test(c, &s) {
                    *slot = Some((alpha, f));
                }
            }
        }
        if first.iter().all(Option::is_some) {
            break;
        }
    }
    let refine = |c: Criterion, found: Option<(f64, f64)>| -> Result<Option<Onset>, ParamError> {
        let Some((mut top, mut f_top)) = found else {
            return Ok(None);
        };
        if top <= lo {
            return Ok(Some(Onset {
                alpha: top,
                frequency_hz: f_top,
            }));
        }
        let mut bottom = top - step;
        while top - bottom > SWEEP_RESOLUTION {
            let mid = 0.5 * (bottom + top);
            match test(c, &run_at(mid)?) {
                Some(f) => (top, f_top) = (mid, f),
                None => bottom = mid,
            }
        }
        Ok(Some(Onset {
            alpha: top,
            frequency_hz: f_top,
        }))
    };
    Ok(Onsets {
        ringing: refine(Criterion::Ringing, first[0])?,
        hunting: refine(Criterion::Hunting, first[1])?,
    })
}

/// The operator's hand in Sec. 4.5's manual handling: a mass carried with the weight and a
/// spring-damper pulling it towards a target motion. The controller does not know the hand:
/// its Ĵ is the rig's identified inertia, so the hand's mass lowers the effective α.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandModel {
    /// Hand and forearm mass moving with the weight (assumption: 1.0 kg; human hand
    /// impedance studies, e.g. Tsuji et al. 1995, report endpoint inertia of 0.5-2 kg).
    pub mass_kg: f64,
    /// Arm endpoint stiffness (assumption: 300 N/m, mid-range of the 200-800 N/m reported for
    /// maintained posture in the same studies).
    pub stiffness_n_per_m: f64,
    /// Arm endpoint damping (assumption: 20 N s/m, mid-range of the 10-30 N s/m reported).
    pub damping_n_s_per_m: f64,
    /// Stroke of each move (0.2 m, keeping the speed under the A/D's 66 rad/s).
    pub stroke_m: f64,
    /// Duration of each move (1 s, minimum jerk).
    pub move_s: f64,
    /// Pause after each move: the operator holds the weight still at the end (2 s, long
    /// enough to see ringing on stopping at the filter mode's 1-1.5 Hz).
    pub hold_s: f64,
    /// Down-and-up cycles.
    pub cycles: u32,
}

/// The stated range of human hand impedance the handling results are shown over (the same
/// studies): mass, stiffness and damping, low and high.
pub const HAND_MASS_RANGE_KG: (f64, f64) = (0.5, 2.0);
/// Endpoint stiffness range.
pub const HAND_STIFFNESS_RANGE_N_PER_M: (f64, f64) = (200.0, 800.0);
/// Endpoint damping range.
pub const HAND_DAMPING_RANGE_N_S_PER_M: (f64, f64) = (10.0, 30.0);

impl Default for HandModel {
    fn default() -> Self {
        Self {
            mass_kg: 1.0,
            stiffness_n_per_m: 300.0,
            damping_n_s_per_m: 20.0,
            stroke_m: 0.2,
            move_s: 1.0,
            hold_s: 2.0,
            cycles: 2,
        }
    }
}

impl HandModel {
    /// Target depth offset and velocity at `t_s`: minimum-jerk moves down, hold, up, hold.
    pub fn target(&self, t_s: f64) -> (f64, f64) {
        let cycle = 2.0 * (self.move_s + self.hold_s);
        let tc = t_s.rem_euclid(cycle);
        let mj = |u: f64| {
            let u = u.clamp(0.0, 1.0);
            (
                10.0 * u.powi(3) - 15.0 * u.powi(4) + 6.0 * u.powi(5),
                (30.0 * u.powi(2) - 60.0 * u.powi(3) + 30.0 * u.powi(4)) / self.move_s,
            )
        };
        let half = self.move_s + self.hold_s;
        let (p, v) = if tc < half {
            mj(tc / self.move_s)
        } else {
            let (p, v) = mj((tc - half) / self.move_s);
            (1.0 - p, -v)
        };
        (p * self.stroke_m, v * self.stroke_m)
    }

    /// Whether the target is moving at `t_s` (inside a move, not a hold).
    pub fn moving(&self, t_s: f64) -> bool {
        t_s.rem_euclid(self.move_s + self.hold_s) < self.move_s
    }

    /// Total duration of the handling task.
    pub fn duration_s(&self) -> f64 {
        f64::from(self.cycles) * 2.0 * (self.move_s + self.hold_s)
    }
}

/// The operator's effort in a handling run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Effort {
    /// Largest hand force while the target moves.
    pub peak_n: f64,
    /// Root-mean-square hand force while the target moves (the holds are not effort of moving).
    pub rms_n: f64,
    /// Largest distance between the weight and the hand's target.
    pub max_tracking_error_m: f64,
    /// RMS distance between the weight and the target during the holds: how well it stops.
    pub hold_error_rms_m: f64,
    /// Most velocity reversals in one hold by the visible-ringing criterion of Fig. 9
    /// ([`RINGING_MIN_SWING_RAD_S`]): ringing on stopping when ≥ [`RINGING_MIN_REVERSALS`].
    pub stop_reversals: usize,
}

impl Effort {
    /// The weight rings when the operator stops it (Sec. 4.5 on α = 0.9).
    pub fn rings_on_stopping(&self) -> bool {
        self.stop_reversals >= RINGING_MIN_REVERSALS
    }
}

/// Sec. 4.5: the hand moves the weight up and down with these gains (no auxiliary weight).
pub fn manual_handling(
    gains: Compensation,
    hand: &HandModel,
) -> Result<(Effort, Vec<Sample>), ParamError> {
    let params = LoopParams {
        winch: WinchParams {
            hand_mass_kg: hand.mass_kg,
            ..WinchParams::default()
        },
        law: AssistLaw::Variable(gains),
        initial_theta_rad: START_THETA_RAD,
        ..LoopParams::default()
    };
    let r = params.winch.drum_radius_m;
    let start_depth = START_THETA_RAD * r;
    let mut lp = ClosedLoop::new(params)?;
    let period = params.sensors.control_period_s;
    let steps = (hand.duration_s() / period).round() as usize;
    let mut samples = Vec::with_capacity(steps);
    let (mut peak, mut sum_sq, mut n_move, mut err) = (0.0f64, 0.0, 0usize, 0.0f64);
    let (mut hold_sq, mut n_hold) = (0.0, 0usize);
    for k in 0..steps {
        let t = k as f64 * period;
        let (p, v) = hand.target(t);
        let h = Hand::Spring {
            anchor_depth_m: start_depth + p,
            anchor_velocity_m_s: v,
            stiffness_n_per_m: hand.stiffness_n_per_m,
            damping_n_s_per_m: hand.damping_n_s_per_m,
        };
        lp.step(h, period);
        let s = *lp.sample();
        let force = s.manual_torque_nm / r;
        let e = s.theta_rad * r - start_depth - p;
        if hand.moving(t) {
            peak = peak.max(force.abs());
            sum_sq += force * force;
            n_move += 1;
        } else {
            hold_sq += e * e;
            n_hold += 1;
        }
        err = err.max(e.abs());
        samples.push(s);
    }
    let stop_reversals = (0..2 * hand.cycles as usize)
        .map(|i| {
            let t0 = i as f64 * (hand.move_s + hand.hold_s) + hand.move_s;
            let hold: Vec<Sample> = samples
                .iter()
                .filter(|s| s.t_s >= t0 && s.t_s < t0 + hand.hold_s)
                .copied()
                .collect();
            reversals(&hold, RINGING_MIN_SWING_RAD_S).len()
        })
        .max()
        .unwrap_or(0);
    Ok((
        Effort {
            peak_n: peak,
            rms_n: (sum_sq / n_move.max(1) as f64).sqrt(),
            max_tracking_error_m: err,
            hold_error_rms_m: (hold_sq / n_hold.max(1) as f64).sqrt(),
            stop_reversals,
        },
        samples,
    ))
}

/// The handling cases of Sec. 4.5, from gravity only to every term compensated.
pub fn handling_cases() -> [(&'static str, &'static str, Compensation); 5] {
    [
        (
            "gravity",
            "gravity only",
            Compensation::new(0.0, 0.0, 0.0, 1.0),
        ),
        (
            "coulomb",
            "+ Coulomb (γ = 1)",
            Compensation::new(0.0, 0.0, 1.0, 1.0),
        ),
        (
            "viscous",
            "+ viscous (β = 0.8)",
            Compensation::new(0.0, paper::HANDLING_BETA, 1.0, 1.0),
        ),
        (
            "inertia",
            "+ inertia (α = 0.85)",
            Compensation::new(paper::HANDLING_ALPHA, paper::HANDLING_BETA, 1.0, 1.0),
        ),
        (
            "alpha090",
            "α = 0.9, β = 0.8 (Sec. 4.5 felt it oscillate on stopping)",
            Compensation::new(0.9, paper::HANDLING_BETA, 1.0, 1.0),
        ),
    ]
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

/// The metrics the paper reports for a preset scenario, measured on `samples` (its record).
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
    match sc.id {
        "gravity-only" => vec![m("final_velocity", "final velocity", "", "rad/s",
            Some(paper::GRAVITY_ONLY_FINAL_VELOCITY_RAD_S), Some(final_velocity(samples, 0.5)),
            fin.map(|v| v.max(0.0)), "").input("calibration: zero by construction (the static friction 1.2 m g r exceeds the auxiliary weight's m g r)")],
        "fig7a" => vec![
            m("initial_rate", "initial rate", "eq. 24", "rad/s^2", Some(paper::FIG7A_INITIAL_RATE_RAD_S2),
                first_order_initial_rate(samples), rate, "").input("calibration: J = m g r / 61 (WinchParams::rotor_inertia_kg_m2)"),
            m("final_velocity", "final velocity", "eq. 25", "rad/s", Some(paper::FIG7A_FINAL_VELOCITY_RAD_S),
                Some(final_velocity(samples, 0.5)), fin, "").input("calibration: F_b = m g r / 28 (WinchParams::viscous_nm_s_per_rad)"),
        ],
        "fig7b" => vec![
            m("initial_rate", "initial rate", "eq. 24", "rad/s^2", Some(paper::FIG7B_INITIAL_RATE_RAD_S2),
                first_order_initial_rate(samples), rate,
                "the 10 Hz filter delays the viscous compensation: an added inertia F_b*sqrt(2)/w_c"),
            m("final_velocity", "final velocity", "eq. 25", "rad/s", Some(paper::FIG7B_FINAL_VELOCITY_RAD_S),
                Some(final_velocity(samples, 0.5)), fin,
                "a linear viscous model doubles 28 to 56 exactly; the steady state sits on one D/A level (0.55 mN m, 3.2 rad/s apart here): the band over D/A offsets of +-1/2 LSB holds 56 and stops 0.9 % below 58"),
        ],
        "fig7c" => vec![
            m("rate", "constant acceleration", "eq. 24", "rad/s^2", Some(paper::FIG7C_RATE_RAD_S2),
                ramp_rate(samples, fs), rate, ""),
            m("saturation_velocity", "recorded velocity limit", "A/D", "rad/s",
                Some(paper::FIG7C_SATURATION_VELOCITY_RAD_S), Some(peak_velocity(samples)), None, "")
                .input("calibration: the A/D range is set to the reported 66 rad/s"),
        ],
        "fig7d" => vec![m("initial_rate", "initial rate", "eq. 24", "rad/s^2", Some(paper::FIG7D_INITIAL_RATE_RAD_S2),
            ramp_rate(samples, fs), rate, "filter lag of the viscous and inertia terms lowers the theory's 122")],
        "fig8a" | "fig8b" | "fig8c" => vec![m("time_constant", "decay to 1/e of 60 rad/s", "eq. 26", "s", None,
            decay_time_constant(samples), th.map(|t| t.time_constant_s()), "")],
        "fig8-beta1" => vec![m("velocity_change", "velocity change over 5 s", "beta = 1", "rad/s",
            Some(paper::FIG8_BETA1_VELOCITY_CHANGE_RAD_S), velocity_change(samples), Some(0.0), "")],
        _ if sc.id.starts_with("fig9") && sc.protocol == Protocol::Step => vec![m("overshoot",
            "overshoot of the step response", "", "1", None, Some(overshoot(samples)), None, "")],
        _ if sc.id.starts_with("fig9") => vec![m("undershoot", "swing below zero after release", "", "rad/s",
            None, Some(undershoot(samples)), None, "")],
        _ => Vec::new(),
    }
}

/// The grid of the eq. (7) gain scan: G from 1.5 to 50 in steps of 0.5.
pub const GAIN_GRID: (f64, f64, f64) = (1.5, 50.0, 0.5);

/// The largest constant gain G of eq. (7) (current detection, Fig. 3) that runs without
/// visible ringing: the damping protocol of Sec. 4.3 (60 rad/s, no auxiliary weight) at each G
/// of [`GAIN_GRID`], judged by [`ringing`]; the G just below the first that rings. `None` if
/// the grid's first G rings; the grid's end if none does.
pub fn max_stable_gain(base: &LoopParams) -> Result<Option<f64>, ParamError> {
    let (lo, hi, step) = GAIN_GRID;
    let n = ((hi - lo) / step).round() as usize;
    let mut last_quiet = None;
    for k in 0..=n {
        let gain = (lo + step * k as f64).min(hi);
        let params = LoopParams {
            winch: WinchParams::default(),
            law: AssistLaw::GainCurrent { gain },
            initial_theta_rad: START_THETA_RAD,
            initial_omega_rad_s: paper::FIG8_INITIAL_VELOCITY_RAD_S,
            ..*base
        };
        if ringing(&run(params, Hand::Free, 3.0)?).is_some() {
            return Ok(last_quiet);
        }
        last_quiet = Some(gain);
    }
    Ok(last_quiet)
}

/// α grid on which [`stop_ringing_alpha`] looks for ringing on stopping.
pub const HANDLING_ALPHA_GRID: (f64, f64, f64) = (0.80, 1.20, 0.05);

/// The smallest α of [`HANDLING_ALPHA_GRID`] (β = 0.8, γ = δ = 1) at which this hand, moving
/// the weight as [`HandModel`] does, makes it ring on stopping; `None` if none does.
pub fn stop_ringing_alpha(hand: &HandModel) -> Result<Option<f64>, ParamError> {
    let (lo, hi, step) = HANDLING_ALPHA_GRID;
    let n = ((hi - lo) / step).round() as usize;
    for k in 0..=n {
        let alpha = (lo + step * k as f64).min(hi);
        let gains = Compensation::new(alpha, paper::HANDLING_BETA, 1.0, 1.0);
        if manual_handling(gains, hand)?.0.rings_on_stopping() {
            return Ok(Some(alpha));
        }
    }
    Ok(None)
}

/// The hands the handling results are shown over: the default, then every corner of the stated
/// ranges of mass, stiffness and damping.
pub fn hand_range() -> Vec<HandModel> {
    let d = HandModel::default();
    let mut v = vec![d];
    for m in [HAND_MASS_RANGE_KG.0, HAND_MASS_RANGE_KG.1] {
        for k in [
            HAND_STIFFNESS_RANGE_N_PER_M.0,
            HAND_STIFFNESS_RANGE_N_PER_M.1,
        ] {
            for b in [
                HAND_DAMPING_RANGE_N_S_PER_M.0,
                HAND_DAMPING_RANGE_N_S_PER_M.1,
            ] {
                v.push(HandModel {
                    mass_kg: m,
                    stiffness_n_per_m: k,
                    damping_n_s_per_m: b,
                    ..d
                });
            }
        }
    }
    v
}
