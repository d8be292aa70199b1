//! The arena's named test inputs and the metrics read from each run.

use super::{ArmMomentumObserver, Bank, EstimatorKind, EstimatorSettings, Signals};
use crate::arm::JointVector;
use crate::arm_loop::{self, ArmLoop, ArmLoopParams, ArmSample};
use crate::assist::{AssistLaw, Compensation};
use crate::closed_loop::{ClosedLoop, Hand, LoopParams, Sample};
use crate::error::ParamError;
use crate::experiments::{self as ex, HandModel};
use crate::plant::WinchParams;
use crate::sensors::SensorParams;

/// The detection threshold of the collision metric: 0.5 N m, the post's reaction torque at
/// joint 1 once link 1 rests on it (0.51 N m), a twentieth of the impact's 10 N m peak, and
/// above the largest excursion of any estimator without contact in the default run (0.36 N m,
/// the momentum observer at joint 1, from the tacho's 0.032 rad/s steps times K M₁₁).
pub const COLLISION_THRESHOLD_NM: f64 = 0.5;

/// The arena's test inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArenaScenario {
    /// Fig. 7(a): the 0.1 kg auxiliary weight hung at rest under Coulomb and gravity
    /// compensation (α = β = 0, γ = δ = 1): a torque step of m g r at t = 0. 1.5 s.
    Fig7aStep,
    /// The standard drag: 0.5 s of rest, then Sec. 4.5's hand (300 N/m, 20 N s/m, no hand
    /// mass, so that T_o is what a force sensor in the cord would read) moves the weight
    /// 0.2 m down and back, minimum jerk, 1 s each way with 2 s holds, under α = 0,
    /// β = 0.5, γ = δ = 1. 6.5 s.
    Drag,
    /// A push below static friction at rest: gravity compensation only, 1 s without a hand,
    /// then a steady torque of half the static friction (5.9 mN m): the weight never moves.
    /// 3 s.
    BelowStatic,
    /// The arm's collision (scenario b): link 1 released onto a post at its middle, eq. (6)
    /// and the momentum observer per joint. 2 s.
    ArmCollision,
}

/// Every scenario, in table order.
pub static ARENA_SCENARIOS: [ArenaScenario; 4] = [
    ArenaScenario::Fig7aStep,
    ArenaScenario::Drag,
    ArenaScenario::BelowStatic,
    ArenaScenario::ArmCollision,
];

/// When [`ArenaScenario::Drag`]'s hand starts moving.
const DRAG_REST_S: f64 = 0.5;
/// When [`ArenaScenario::BelowStatic`]'s push starts.
const PUSH_AT_S: f64 = 1.0;
/// The push, as a fraction of the static friction.
const PUSH_FRACTION: f64 = 0.5;

impl ArenaScenario {
    /// Stable identifier (CLI `--scenario`, JSON, the page).
    pub fn id(self) -> &'static str {
        match self {
            Self::Fig7aStep => "fig7a",
            Self::Drag => "drag",
            Self::BelowStatic => "below-static",
            Self::ArmCollision => "arm-collision",
        }
    }

    /// The scenario of an id.
    pub fn from_id(id: &str) -> Option<Self> {
        ARENA_SCENARIOS.into_iter().find(|s| s.id() == id)
    }

    /// One line on what happens.
    pub fn title(self) -> &'static str {
        match self {
            Self::Fig7aStep => "Fig. 7(a): the 0.1 kg weight hung at t = 0 (a 9.81 mN m step)",
            Self::Drag => "a hand drags the weight 0.2 m down and back (from t = 0.5 s)",
            Self::BelowStatic => "a push of half the static friction at rest (from t = 1 s)",
            Self::ArmCollision => "the arm: link 1 falls onto a post at its middle",
        }
    }

    /// Record length.
    pub fn duration_s(self) -> f64 {
        match self {
            Self::Fig7aStep => 1.5,
            Self::Drag => DRAG_REST_S + HandModel::default().duration_s() / 2.0,
            Self::BelowStatic => 3.0,
            Self::ArmCollision => 2.0,
        }
    }

    /// The loop's parameters (the winch scenarios), with these sensors.
    pub fn loop_params(self, sensors: SensorParams) -> LoopParams {
        let law = |a, b, c, d| AssistLaw::Variable(Compensation::new(a, b, c, d));
        let (winch, law) = match self {
            Self::Fig7aStep => (WinchParams::with_aux_weight(), law(0.0, 0.0, 1.0, 1.0)),
            Self::Drag => (WinchParams::default(), law(0.0, 0.5, 1.0, 1.0)),
            _ => (WinchParams::default(), law(0.0, 0.0, 0.0, 1.0)),
        };
        LoopParams {
            winch,
            sensors,
            law,
            initial_theta_rad: ex::START_THETA_RAD,
            ..LoopParams::default()
        }
    }

    /// The hand at `t_s` (the winch scenarios).
    pub fn hand(self, w: &WinchParams, t_s: f64) -> Hand {
        match self {
            Self::Drag => {
                let h = HandModel::default();
                let start = ex::START_THETA_RAD * w.drum_radius_m;
                let (p, v) = h.target((t_s - DRAG_REST_S).max(0.0));
                Hand::Spring {
                    anchor_depth_m: start + p,
                    anchor_velocity_m_s: if t_s < DRAG_REST_S { 0.0 } else { v },
                    stiffness_n_per_m: h.stiffness_n_per_m,
                    damping_n_s_per_m: h.damping_n_s_per_m,
                }
            }
            Self::BelowStatic if t_s >= PUSH_AT_S - 1e-9 => Hand::Torque {
                torque_nm: PUSH_FRACTION * w.coulomb_static_nm,
            },
            _ => Hand::Free,
        }
    }
}

/// One winch run with every estimator beside it.
#[derive(Debug, Clone)]
pub struct ArenaRun {
    /// The scenario.
    pub scenario: ArenaScenario,
    /// The loop's record.
    pub samples: Vec<Sample>,
    /// Each sample's estimates, in [`EstimatorKind::ALL`]'s order.
    pub estimates: Vec<[f64; 4]>,
    /// The same before the rest rule ([`Bank::step_both`]), for the noise metric.
    pub raw: Vec<[f64; 4]>,
}

/// Runs a winch scenario with the estimators fed from its record.
pub fn run_scenario(
    scenario: ArenaScenario,
    settings: &EstimatorSettings,
    sensors: SensorParams,
) -> Result<ArenaRun, ParamError> {
    if scenario == ArenaScenario::ArmCollision {
        return Err(ParamError::Inconsistent {
            rule: "arm-collision runs the arm: use arm_collision_run",
        });
    }
    let params = scenario.loop_params(sensors);
    let mut lp = ClosedLoop::new(params)?;
    let mut bank = Bank::new(lp.hats(), &params.sensors, params.torque_source, settings)?;
    let period = params.sensors.control_period_s;
    let n = (scenario.duration_s() / period).round() as usize;
    let (mut samples, mut estimates) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let mut raw = Vec::with_capacity(n);
    for k in 0..n {
        let hand = scenario.hand(&params.winch, k as f64 * period);
        lp.step_recording(hand, period, |s| {
            samples.push(*s);
            let (e, r) = bank.step_both(&Signals::of(s, params.rest_band_rad_s));
            estimates.push(e);
            raw.push(r);
        });
    }
    Ok(ArenaRun {
        scenario,
        samples,
        estimates,
        raw,
    })
}

/// What the arena reads from one estimator's run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Metrics {
    /// RMS of T̂_o − T_o over the whole record.
    pub rms_error_nm: f64,
    /// From the step until T̂_o first covers 63 % of it; `None`: never (where there is a step).
    pub lag_63_s: Option<f64>,
    /// Standard deviation of T̂_o at rest with T_o constant, before the rest rule hides it
    /// (where the scenario has such a window).
    pub noise_rms_nm: Option<f64>,
    /// Mean T̂_o − T_o under the push below static friction.
    pub bias_nm: Option<f64>,
    /// From first contact until |T̂_o| first exceeds [`COLLISION_THRESHOLD_NM`]; `None`: never.
    pub detection_delay_s: Option<f64>,
    /// Largest |T̂_o| before contact (a false alarm if above the threshold).
    pub peak_before_contact_nm: Option<f64>,
}

/// One row of an arena table.
#[derive(Debug, Clone, PartialEq)]
pub struct ArenaRow {
    /// Estimator id, with the joint on the arm (`momentum-joint1`).
    pub id: String,
    /// Its name in the table.
    pub name: String,
    /// Its metrics.
    pub metrics: Metrics,
}

/// The arena's table for one scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct ArenaTable {
    /// The scenario.
    pub scenario: ArenaScenario,
    /// Which metrics apply: lag (a step), noise (a rest window), bias, detection.
    pub applies: [bool; 4],
    /// A row per estimator (per joint on the arm).
    pub rows: Vec<ArenaRow>,
}

/// The windows a winch scenario's metrics read: the step (time, size), the rest window and
/// the bias window.
type Windows = (Option<(f64, f64)>, Option<(f64, f64)>, Option<(f64, f64)>);

fn windows(run: &ArenaRun) -> Windows {
    match run.scenario {
        ArenaScenario::Fig7aStep => {
            let step = run.samples.first().map_or(0.0, |s| s.manual_torque_nm);
            (Some((0.0, step)), None, None)
        }
        ArenaScenario::Drag => (None, Some((0.25, DRAG_REST_S)), None),
        // No lag: the push is never seen, and 63 % of it is within reach of the noise.
        ArenaScenario::BelowStatic => (
            None,
            Some((0.5, PUSH_AT_S)),
            Some((PUSH_AT_S + 1.0, run.scenario.duration_s())),
        ),
        ArenaScenario::ArmCollision => (None, None, None),
    }
}

/// The table of a winch run.
pub fn metrics(run: &ArenaRun) -> ArenaTable {
    let (step, rest, bias) = windows(run);
    let rows = EstimatorKind::ALL
        .iter()
        .enumerate()
        .map(|(k, kind)| {
            let triples = |values: &[[f64; 4]]| -> Vec<(f64, f64, f64)> {
                run.samples
                    .iter()
                    .zip(values)
                    .map(|(s, e)| (s.t_s, e[k], s.manual_torque_nm))
                    .collect()
            };
            let (est, raw) = (triples(&run.estimates), triples(&run.raw));
            ArenaRow {
                id: kind.id().to_string(),
                name: kind.name().to_string(),
                metrics: Metrics {
                    rms_error_nm: rms_error(&est),
                    lag_63_s: step.and_then(|(t0, size)| lag_63(&est, t0, size)),
                    noise_rms_nm: rest.map(|w| spread(&raw, w)),
                    bias_nm: bias.map(|w| mean_error(&est, w)),
                    ..Metrics::default()
                },
            }
        })
        .collect();
    ArenaTable {
        scenario: run.scenario,
        applies: [step.is_some(), rest.is_some(), bias.is_some(), false],
        rows,
    }
}

/// RMS of estimate − truth over (t, estimate, truth) triples.
fn rms_error(est: &[(f64, f64, f64)]) -> f64 {
    let n = est.len().max(1) as f64;
    (est.iter().map(|(_, e, t)| (e - t).powi(2)).sum::<f64>() / n).sqrt()
}

/// Time from `t0` until the estimate first covers 63 % of a step of `size` from its value
/// before the step (0 when the step is at the start).
fn lag_63(est: &[(f64, f64, f64)], t0: f64, size: f64) -> Option<f64> {
    let base = est
        .iter()
        .take_while(|(t, _, _)| *t < t0 - 1e-9)
        .last()
        .map_or(0.0, |(_, _, truth)| *truth);
    est.iter()
        .filter(|(t, _, _)| *t >= t0 - 1e-9)
        .find(|(_, e, _)| (e - base) * size.signum() >= 0.63 * size.abs())
        .map(|(t, _, _)| t - t0)
}

/// Standard deviation of the estimate over a window [from, to).
fn spread(est: &[(f64, f64, f64)], (from, to): (f64, f64)) -> f64 {
    let w: Vec<f64> = est
        .iter()
        .filter(|(t, _, _)| *t >= from && *t < to)
        .map(|(_, e, _)| *e)
        .collect();
    let n = w.len().max(1) as f64;
    let mean = w.iter().sum::<f64>() / n;
    (w.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / n).sqrt()
}

/// Mean estimate − truth over a window [from, to].
fn mean_error(est: &[(f64, f64, f64)], (from, to): (f64, f64)) -> f64 {
    let w: Vec<f64> = est
        .iter()
        .filter(|(t, _, _)| *t >= from && *t <= to)
        .map(|(_, e, truth)| e - truth)
        .collect();
    w.iter().sum::<f64>() / w.len().max(1) as f64
}

/// The arm's collision with the momentum observer beside eq. (6): the record and each
/// sample's residuals.
pub fn arm_collision_run(
    momentum_gain_per_s: f64,
    sensors: SensorParams,
) -> Result<(Vec<ArmSample>, Vec<JointVector>), ParamError> {
    let params = ArmLoopParams {
        sensors,
        ..ArmLoopParams::two_link(arm_loop::collision_law())
    };
    let post = [arm_loop::collision_load(&params)?];
    let mut lp = ArmLoop::new(params)?;
    let period = lp.params().sensors.control_period_s;
    let mut observer = ArmMomentumObserver::new(lp.hat_arm().clone(), momentum_gain_per_s, period)?;
    let n = (ArenaScenario::ArmCollision.duration_s() / period).round() as usize;
    let (mut samples, mut residuals) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for _ in 0..n {
        lp.step_recording(&post, period, |s| {
            samples.push(*s);
            residuals.push(observer.step(s));
        });
    }
    Ok((samples, residuals))
}

/// The arm's table: eq. (6) and the momentum observer at each joint.
pub fn arm_arena(
    settings: &EstimatorSettings,
    sensors: SensorParams,
) -> Result<ArenaTable, ParamError> {
    settings.validate()?;
    let (samples, residuals) = arm_collision_run(settings.momentum_gain_per_s, sensors)?;
    let contact = samples
        .iter()
        .find(|s| s.external.iter().any(|x| *x != 0.0))
        .map(|s| s.t_s);
    let joints = arm_joints();
    let mut rows = Vec::new();
    for (id, name) in [("eq6", "eq. (6)"), ("momentum", "momentum observer")] {
        for j in 0..joints {
            let est: Vec<(f64, f64, f64)> = samples
                .iter()
                .zip(&residuals)
                .map(|(s, r)| {
                    let e = if id == "eq6" { s.detected[j] } else { r[j] };
                    (s.t_s, e, s.external[j])
                })
                .collect();
            rows.push(ArenaRow {
                id: format!("{id}-joint{}", j + 1),
                name: format!("{name}, joint {}", j + 1),
                metrics: collision_metrics(&est, contact),
            });
        }
    }
    Ok(ArenaTable {
        scenario: ArenaScenario::ArmCollision,
        applies: [false, false, false, true],
        rows,
    })
}

/// Joints of the collision's arm (the page's two-link arm).
fn arm_joints() -> usize {
    ArmLoopParams::two_link(arm_loop::collision_law())
        .arm
        .links
        .len()
}

/// RMS error, detection delay and the largest estimate before contact.
fn collision_metrics(est: &[(f64, f64, f64)], contact: Option<f64>) -> Metrics {
    let tc = contact.unwrap_or(f64::INFINITY);
    let before = est
        .iter()
        .filter(|(t, _, _)| *t < tc)
        .map(|(_, e, _)| e.abs())
        .fold(0.0, f64::max);
    Metrics {
        rms_error_nm: rms_error(est),
        detection_delay_s: est
            .iter()
            .find(|(t, e, _)| *t >= tc && e.abs() > COLLISION_THRESHOLD_NM)
            .map(|(t, _, _)| t - tc),
        peak_before_contact_nm: Some(before),
        ..Metrics::default()
    }
}

/// The table of any scenario with these settings and sensors.
pub fn table(
    scenario: ArenaScenario,
    settings: &EstimatorSettings,
    sensors: SensorParams,
) -> Result<ArenaTable, ParamError> {
    match scenario {
        ArenaScenario::ArmCollision => arm_arena(settings, sensors),
        _ => Ok(metrics(&run_scenario(scenario, settings, sensors)?)),
    }
}
