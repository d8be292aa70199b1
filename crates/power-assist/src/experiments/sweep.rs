//! Sec. 4.4's stability sweeps: velocity reversals, the visible-ringing and the
//! sustained-instability criteria, the α sweep (scan, then refine) and eq. (7)'s gain scan.

use super::metrics::{oscillation_amplitude, oscillation_frequency, velocities};
use super::{run, Protocol, Scenario, START_THETA_RAD};
use crate::assist::{AssistLaw, Compensation};
use crate::closed_loop::{Hand, LoopParams, Sample};
use crate::error::ParamError;
use crate::paper;
use crate::plant::WinchParams;

/// Times of the velocity reversals of a record: the turning points of the recorded velocity,
/// each counted once the velocity has come back from it by more than `hysteresis_rad_s` (the
/// first move away from the start only sets the direction). So a reversal is a turning point
/// followed by a swing back of at least the hysteresis.
pub fn reversals(samples: &[Sample], hysteresis_rad_s: f64) -> Vec<f64> {
    reversals_of(velocities(samples), hysteresis_rad_s)
}

/// [`reversals`] of any (time, velocity) record: the linear model's step response counts its
/// reversals by the same rule.
pub fn reversals_of(
    record: impl IntoIterator<Item = (f64, f64)>,
    hysteresis_rad_s: f64,
) -> Vec<f64> {
    let mut out = Vec::new();
    let mut points = record.into_iter().peekable();
    let Some(&(t0, v0)) = points.peek() else {
        return out;
    };
    // dir: +1 rising (tracking a maximum), −1 falling (tracking a minimum), 0 not yet known.
    let (mut dir, mut ext, mut t_ext) = (0.0, v0, t0);
    let (mut lo, mut hi) = (ext, ext);
    for (t, v) in points {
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
/// [`RINGING_MIN_REVERSALS`] velocity reversals (see [`reversals`]) with swings back of more
/// than [`RINGING_MIN_SWING_RAD_S`] within the record. Returns the ringing frequency.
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
    let sweep = Sweep {
        protocol,
        beta,
        base,
    };
    let first = sweep.scan()?;
    Ok(Onsets {
        ringing: sweep.refine(Criterion::Ringing, first[0])?,
        hunting: sweep.refine(Criterion::Hunting, first[1])?,
    })
}

/// One α sweep's set-up: the protocol, β and the base parameters every run shares.
struct Sweep<'a> {
    protocol: Protocol,
    beta: f64,
    base: &'a LoopParams,
}

impl Criterion {
    const BOTH: [Self; 2] = [Self::Ringing, Self::Hunting];

    /// The criterion's frequency if the record meets it.
    fn test(self, s: &[Sample]) -> Option<f64> {
        match self {
            Self::Ringing => ringing(s),
            Self::Hunting => hunting(s),
        }
    }
}

impl Sweep<'_> {
    /// The record at this α (γ = δ = 1).
    fn run_at(&self, alpha: f64) -> Result<Vec<Sample>, ParamError> {
        let sc = Scenario::variable(
            "sweep",
            "α sweep",
            self.protocol,
            Compensation::new(alpha, self.beta, 1.0, 1.0),
            SWEEP_RUN_S,
        );
        let params = LoopParams {
            sensors: self.base.sensors,
            hat_errors: self.base.hat_errors,
            torque_source: self.base.torque_source,
            ..sc.params
        };
        run(params, Hand::Free, SWEEP_RUN_S)
    }

    /// The first grid point (and its frequency) that meets each criterion, scanning up.
    fn scan(&self) -> Result<[Option<(f64, f64)>; 2], ParamError> {
        let (lo, hi, step) = SWEEP_GRID;
        let n = ((hi - lo) / step).round() as usize;
        let mut first: [Option<(f64, f64)>; 2] = [None, None];
        for k in 0..=n {
            let alpha = (lo + step * k as f64).min(hi);
            let s = self.run_at(alpha)?;
            for (slot, c) in first.iter_mut().zip(Criterion::BOTH) {
                if slot.is_none() {
                    *slot = c.test(&s).map(|f| (alpha, f));
                }
            }
            if first.iter().all(Option::is_some) {
                break;
            }
        }
        Ok(first)
    }

    /// Bisection between a grid point that meets the criterion and the one below, to
    /// [`SWEEP_RESOLUTION`].
    fn refine(&self, c: Criterion, found: Option<(f64, f64)>) -> Result<Option<Onset>, ParamError> {
        let Some((mut top, mut f_top)) = found else {
            return Ok(None);
        };
        let (lo, _, step) = SWEEP_GRID;
        if top > lo {
            let mut bottom = top - step;
            while top - bottom > SWEEP_RESOLUTION {
                let mid = 0.5 * (bottom + top);
                match c.test(&self.run_at(mid)?) {
                    Some(f) => (top, f_top) = (mid, f),
                    None => bottom = mid,
                }
            }
        }
        Ok(Some(Onset {
            alpha: top,
            frequency_hz: f_top,
        }))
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
