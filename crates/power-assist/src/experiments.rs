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
}

/// Runs a loop for `duration_s`, recording every control period.
pub fn run(params: LoopParams, hand: Hand, duration_s: f64) -> Result<Vec<Sample>, ParamError> {
    let mut lp = ClosedLoop::new(params)?;
    let n = (duration_s / params.sensors.control_period_s).ceil() as usize;
    let mut out = Vec::with_capacity(n + 1);
    out.push(*lp.sample());
    lp.step_recording(hand, duration_s, |s| out.push(*s));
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

/// The hunting criterion: in the last 4 s of an 8 s step record, an oscillation of more than
/// [`HUNTING_MIN_AMPLITUDE_RAD_S`] that does not decay by more than 20 % from one 2 s window
/// to the next. Returns its frequency when hunting.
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

/// The onset of hunting found by a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HuntingOnset {
    /// Smallest α (to 0.001) whose step response hunts.
    pub alpha: f64,
    /// Frequency of the hunting there.
    pub frequency_hz: f64,
}

/// The α sweep of Sec. 4.4: bisection over α ∈ [0.5, 1.2] on the [`hunting`] criterion, for the
/// Fig. 9 step protocol with this β (γ = δ = 1) and these base parameters (sensors, hats).
/// `None` when α = 1.2 does not hunt.
pub fn hunting_onset(beta: f64, base: &LoopParams) -> Result<Option<HuntingOnset>, ParamError> {
    let run_at = |alpha: f64| -> Result<Option<f64>, ParamError> {
        let sc = Scenario::variable(
            "sweep",
            "α sweep",
            Protocol::Step,
            Compensation::new(alpha, beta, 1.0, 1.0),
            SWEEP_RUN_S,
        );
        let params = LoopParams {
            sensors: base.sensors,
            hat_errors: base.hat_errors,
            torque_source: base.torque_source,
            ..sc.params
        };
        Ok(hunting(&run(params, Hand::Free, SWEEP_RUN_S)?))
    };
    let (mut lo, mut hi) = (0.5, 1.2);
    let Some(mut f_hi) = run_at(hi)? else {
        return Ok(None);
    };
    if run_at(lo)?.is_some() {
        return Ok(Some(HuntingOnset {
            alpha: lo,
            frequency_hz: f_hi,
        }));
    }
    while hi - lo > 1e-3 {
        let mid = 0.5 * (lo + hi);
        match run_at(mid)? {
            Some(f) => {
                hi = mid;
                f_hi = f;
            }
            None => lo = mid,
        }
    }
    Ok(Some(HuntingOnset {
        alpha: hi,
        frequency_hz: f_hi,
    }))
}

/// The operator's hand in Sec. 4.5's manual handling: a mass carried with the weight and a
/// spring-damper pulling it towards a target motion.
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
    /// Pause after each move.
    pub hold_s: f64,
    /// Down-and-up cycles.
    pub cycles: u32,
}

impl Default for HandModel {
    fn default() -> Self {
        Self {
            mass_kg: 1.0,
            stiffness_n_per_m: 300.0,
            damping_n_s_per_m: 20.0,
            stroke_m: 0.2,
            move_s: 1.0,
            hold_s: 0.5,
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

    /// Total duration of the handling task.
    pub fn duration_s(&self) -> f64 {
        f64::from(self.cycles) * 2.0 * (self.move_s + self.hold_s)
    }
}

/// The operator's effort in a handling run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Effort {
    /// Largest hand force.
    pub peak_n: f64,
    /// Root-mean-square hand force.
    pub rms_n: f64,
    /// Largest distance between the weight and the hand's target.
    pub max_tracking_error_m: f64,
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
    let (mut peak, mut sum_sq, mut err) = (0.0f64, 0.0, 0.0f64);
    for k in 0..steps {
        let (p, v) = hand.target(k as f64 * period);
        let h = Hand::Spring {
            anchor_depth_m: start_depth + p,
            anchor_velocity_m_s: v,
            stiffness_n_per_m: hand.stiffness_n_per_m,
            damping_n_s_per_m: hand.damping_n_s_per_m,
        };
        lp.step(h, period);
        let s = *lp.sample();
        let force = s.manual_torque_nm / r;
        peak = peak.max(force.abs());
        sum_sq += force * force;
        err = err.max((s.theta_rad * r - start_depth - p).abs());
        samples.push(s);
    }
    Ok((
        Effort {
            peak_n: peak,
            rms_n: (sum_sq / steps.max(1) as f64).sqrt(),
            max_tracking_error_m: err,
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
            "α = 0.9, β = 0.8 (Sec. 4.5: oscillates on stopping)",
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
    };
    let rate = th.map(|t| t.initial_rate(to));
    let fin = th.map(|t| t.final_velocity(to));
    match sc.id {
        "gravity-only" => vec![m("final_velocity", "final velocity", "", "rad/s",
            Some(paper::GRAVITY_ONLY_FINAL_VELOCITY_RAD_S), Some(final_velocity(samples, 0.5)),
            fin.map(|v| v.max(0.0)), "")],
        "fig7a" => vec![
            m("initial_rate", "initial rate", "eq. 24", "rad/s^2", Some(paper::FIG7A_INITIAL_RATE_RAD_S2),
                first_order_initial_rate(samples), rate, ""),
            m("final_velocity", "final velocity", "eq. 25", "rad/s", Some(paper::FIG7A_FINAL_VELOCITY_RAD_S),
                Some(final_velocity(samples, 0.5)), fin, ""),
        ],
        "fig7b" => vec![
            m("initial_rate", "initial rate", "eq. 24", "rad/s^2", Some(paper::FIG7B_INITIAL_RATE_RAD_S2),
                first_order_initial_rate(samples), rate,
                "the 10 Hz filter delays the viscous compensation: an added inertia F_b*sqrt(2)/w_c"),
            m("final_velocity", "final velocity", "eq. 25", "rad/s", Some(paper::FIG7B_FINAL_VELOCITY_RAD_S),
                Some(final_velocity(samples, 0.5)), fin,
                "a linear viscous model doubles 28 to 56 exactly (58 is beyond it); the model's D/A step (4.9 mV, 0.55 mN m) lowers it further"),
        ],
        "fig7c" => vec![
            m("rate", "constant acceleration", "eq. 24", "rad/s^2", Some(paper::FIG7C_RATE_RAD_S2),
                ramp_rate(samples, fs), rate, ""),
            m("saturation_velocity", "recorded velocity limit", "A/D", "rad/s",
                Some(paper::FIG7C_SATURATION_VELOCITY_RAD_S), Some(peak_velocity(samples)), None, ""),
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
