//! Sec. 4.5's manual handling: a hand model moving the weight, the effort it takes, and how
//! the outcome depends on the hand over a stated range of human hands.

use super::sweep::{reversals_of, RINGING_MIN_REVERSALS, RINGING_MIN_SWING_RAD_S};
use super::START_THETA_RAD;
use crate::assist::{AssistLaw, Compensation};
use crate::closed_loop::{ClosedLoop, Hand, LoopParams, Sample};
use crate::error::ParamError;
use crate::paper;
use crate::plant::WinchParams;

pub use crate::blocks::hand::{
    HandModel, HAND_DAMPING_RANGE_N_S_PER_M, HAND_MASS_RANGE_KG, HAND_STIFFNESS_RANGE_N_PER_M,
};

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
    /// Most velocity reversals in one move by the same criterion: a minimum-jerk move has one
    /// of its own (its peak speed), so [`RINGING_MIN_REVERSALS`] or more are an oscillation
    /// while the hand moves the weight.
    pub move_reversals: usize,
}

impl Effort {
    /// The weight rings when the operator stops it (Sec. 4.5 on α = 0.9).
    pub fn rings_on_stopping(&self) -> bool {
        self.stop_reversals >= RINGING_MIN_REVERSALS
    }

    /// The weight oscillates while the hand moves it (Sec. 4.5 found handling stable then).
    pub fn rings_while_moving(&self) -> bool {
        self.move_reversals >= RINGING_MIN_REVERSALS
    }
}

/// The most velocity reversals in any one hold (after each move, `after_move`) or in any one
/// move, by Fig. 9's criterion, in a (t, recorded θ̇) record.
fn phase_reversals(hand: &HandModel, record: &[(f64, f64)], after_move: bool) -> usize {
    let (offset, length) = if after_move {
        (hand.move_s, hand.hold_s)
    } else {
        (0.0, hand.move_s)
    };
    (0..2 * hand.cycles as usize)
        .map(|i| {
            let t0 = i as f64 * (hand.move_s + hand.hold_s) + offset;
            // The record is in time order: the phase is one slice of it (found by bisection;
            // a copy of it for each phase, scanning the whole record, was a tenth of
            // `reproduce`).
            let from = record.partition_point(|p| p.0 < t0);
            let to = record.partition_point(|p| p.0 < t0 + length).max(from);
            reversals_of(record[from..to].iter().copied(), RINGING_MIN_SWING_RAD_S).len()
        })
        .max()
        .unwrap_or(0)
}

/// Sec. 4.5: the hand moves the weight up and down with these gains (no auxiliary weight).
pub fn manual_handling(
    gains: Compensation,
    hand: &HandModel,
) -> Result<(Effort, Vec<Sample>), ParamError> {
    let mut samples = Vec::new();
    let effort = handling_run(gains, hand, |s| samples.push(*s))?;
    Ok((effort, samples))
}

/// [`manual_handling`]'s effort alone, without keeping the record (what the scans need).
pub fn handling_effort(gains: Compensation, hand: &HandModel) -> Result<Effort, ParamError> {
    handling_run(gains, hand, |_| {})
}

/// The handling run, handing each sample to `keep`.
fn handling_run(
    gains: Compensation,
    hand: &HandModel,
    mut keep: impl FnMut(&Sample),
) -> Result<Effort, ParamError> {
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
    // Only (t, recorded θ̇) for the reversals: 16 bytes a period, not the sample's 160.
    let mut record = Vec::with_capacity(steps);
    let (mut peak, mut sum_sq, mut n_move, mut err) = (0.0f64, 0.0, 0usize, 0.0f64);
    let (mut hold_sq, mut n_hold) = (0.0, 0usize);
    for k in 0..steps {
        let t = k as f64 * period;
        let (p, v, moving) = hand.target_moving(t);
        let h = Hand::Spring {
            anchor_depth_m: start_depth + p,
            anchor_velocity_m_s: v,
            stiffness_n_per_m: hand.stiffness_n_per_m,
            damping_n_s_per_m: hand.damping_n_s_per_m,
        };
        lp.step(h, period);
        let s = lp.sample();
        let force = s.manual_torque_nm / r;
        let e = s.theta_rad * r - start_depth - p;
        if moving {
            peak = peak.max(force.abs());
            sum_sq += force * force;
            n_move += 1;
        } else {
            hold_sq += e * e;
            n_hold += 1;
        }
        err = err.max(e.abs());
        record.push((s.t_s, s.omega_meas_rad_s));
        keep(s);
    }
    Ok(Effort {
        peak_n: peak,
        rms_n: (sum_sq / n_move.max(1) as f64).sqrt(),
        max_tracking_error_m: err,
        hold_error_rms_m: (hold_sq / n_hold.max(1) as f64).sqrt(),
        stop_reversals: phase_reversals(hand, &record, true),
        move_reversals: phase_reversals(hand, &record, false),
    })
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

/// α grid on which [`hand_onsets`] looks for ringing on stopping and while moving: from 0.30,
/// below the linearised limit of the stiffest, lightest, least damped hand of the stated
/// ranges (0.56), so that no hand's onset is clipped by the grid's start.
pub const HANDLING_ALPHA_GRID: (f64, f64, f64) = (0.30, 1.20, 0.05);

/// Where one hand's handling starts to oscillate, on [`HANDLING_ALPHA_GRID`] (β = 0.8,
/// γ = δ = 1); `None` where no α of the grid does.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HandOnsets {
    /// The smallest α at which the weight rings on stopping ([`Effort::rings_on_stopping`]).
    pub stop_ringing_alpha: Option<f64>,
    /// The smallest α at which it oscillates while moving ([`Effort::rings_while_moving`]).
    pub move_ringing_alpha: Option<f64>,
}

/// The gains [`hand_onsets`] scans, in order: each α of [`HANDLING_ALPHA_GRID`] (to 1e-9, so
/// that 0.9 is 0.9) with β = 0.8, γ = δ = 1.
pub fn hand_scan_gains() -> impl Iterator<Item = Compensation> {
    let (lo, hi, step) = HANDLING_ALPHA_GRID;
    let n = ((hi - lo) / step).round() as usize;
    (0..=n).map(move |k| {
        let alpha = ((lo + step * k as f64).min(hi) * 1e9).round() / 1e9;
        Compensation::new(alpha, paper::HANDLING_BETA, 1.0, 1.0)
    })
}

/// Both onsets of one hand, scanning up the grid until both are found.
pub fn hand_onsets(hand: &HandModel) -> Result<HandOnsets, ParamError> {
    Ok(hand_scan(hand)?.0)
}

/// [`hand_onsets`], with the effort of every α the scan ran, in its order (the report reads
/// its α = 0.85 and 0.9 there instead of running them again).
pub fn hand_scan(
    hand: &HandModel,
) -> Result<(HandOnsets, Vec<(Compensation, Effort)>), ParamError> {
    let mut found = HandOnsets {
        stop_ringing_alpha: None,
        move_ringing_alpha: None,
    };
    let mut ran = Vec::new();
    for gains in hand_scan_gains() {
        let alpha = gains.alpha;
        let e = handling_effort(gains, hand)?;
        ran.push((gains, e));
        if found.stop_ringing_alpha.is_none() && e.rings_on_stopping() {
            found.stop_ringing_alpha = Some(alpha);
        }
        if found.move_ringing_alpha.is_none() && e.rings_while_moving() {
            found.move_ringing_alpha = Some(alpha);
        }
        if found.stop_ringing_alpha.is_some() && found.move_ringing_alpha.is_some() {
            break;
        }
    }
    Ok((found, ran))
}

/// The smallest α of [`HANDLING_ALPHA_GRID`] at which this hand makes the weight ring on
/// stopping ([`hand_onsets`]).
pub fn stop_ringing_alpha(hand: &HandModel) -> Result<Option<f64>, ParamError> {
    Ok(hand_onsets(hand)?.stop_ringing_alpha)
}

/// The linearised loop's α limit (β = 0.8) with this hand holding the weight, and the
/// frequency of the mode that crosses: where the hand-spring mode goes unstable.
pub fn hand_linear_limit(hand: &HandModel) -> Option<(f64, f64)> {
    let params = LoopParams::default();
    let l = crate::stability::LinearLoop {
        hand: Some(crate::stability::HandImpedance {
            mass_kg: hand.mass_kg,
            stiffness_n_per_m: hand.stiffness_n_per_m,
            damping_n_s_per_m: hand.damping_n_s_per_m,
        }),
        ..crate::stability::LinearLoop::of(&params, 0.0, paper::HANDLING_BETA)
    };
    let c = crate::stability::alpha_limit(&l).ok()??;
    Some((c.alpha, c.frequency_hz))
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
