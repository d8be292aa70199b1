//! Eq. (5), the disturbance observer and the momentum observer for the winch.

use super::{model_torque_nm, Signals};
use crate::detector::{Detector, Identified};
use crate::error::{check_positive, ParamError};
use crate::params;

/// Eq. (5) as the loop runs it: T̂_o = Ĵθ̈ + F̂_bθ̇ + F̂_c + ĝ − T̂_m on the low-passed signals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eq5 {
    detector: Detector,
}

impl Eq5 {
    /// Eq. (5) with these hats.
    pub fn new(hats: Identified) -> Self {
        Self {
            detector: Detector::new(hats),
        }
    }

    /// Eq. (5) on this sample's filtered signals (memoryless).
    pub fn step(&mut self, s: &Signals) -> f64 {
        self.detector.detect(&s.filtered)
    }

    /// Eq. (5) without its Coulomb term and its rest rule: Ĵθ̈ + F̂_bθ̇ + ĝ − T̂_m.
    pub fn residual(&self, s: &Signals) -> f64 {
        let m = crate::detector::Measurement {
            at_rest: false,
            direction: 0.0,
            ..s.filtered
        };
        self.detector.detect(&m)
    }
}

/// The disturbance observer: T̂_o = g/(s + g) · (Ĵ s θ̇ + n̂(θ̇) − T̂_m).
///
/// No derivative is taken: with z the low-passed Ĵgθ̇ + T̂_m − n̂, T̂_o = Ĵgθ̇ − z. Discretised
/// exactly for a torque constant over each period: a = e^(−gT), and the gain on θ̇ is
/// Ĵ(1 − a)/T (→ Ĵg as T → 0), so that a torque step gives 1 − a^k, a time constant of 1/g.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dob {
    hats: Identified,
    decay: f64,
    velocity_gain: f64,
    z: f64,
    last_omega: Option<f64>,
}

impl Dob {
    /// The observer of bandwidth `bandwidth_rad_s` ([`params::DOB_BANDWIDTH`]) sampled every
    /// `period_s`.
    pub fn new(hats: Identified, bandwidth_rad_s: f64, period_s: f64) -> Result<Self, ParamError> {
        params::DOB_BANDWIDTH.check(bandwidth_rad_s)?;
        check_positive("control_period_s", period_s)?;
        let decay = (-bandwidth_rad_s * period_s).exp();
        Ok(Self {
            hats,
            decay,
            velocity_gain: hats.inertia_kg_m2 * (1.0 - decay) / period_s,
            z: 0.0,
            last_omega: None,
        })
    }

    /// One sample: z ← a z + (1 − a)(Ĵg′θ̇_{k−1} + T̂_m − n̂), T̂_o = Ĵg′θ̇_k − z. The first
    /// sample after a reset starts the estimate at zero.
    pub fn step(&mut self, s: &Signals) -> f64 {
        let n = model_torque_nm(&self.hats, s.omega_rad_s, s.coulomb_direction);
        match self.last_omega {
            None => self.z = self.velocity_gain * s.omega_rad_s,
            Some(prev) => {
                let u = self.velocity_gain * prev + s.motor_torque_nm - n;
                self.z = self.decay * self.z + (1.0 - self.decay) * u;
            }
        }
        self.last_omega = Some(s.omega_rad_s);
        self.velocity_gain * s.omega_rad_s - self.z
    }

    /// Forgets the state.
    pub fn reset(&mut self) {
        self.z = 0.0;
        self.last_omega = None;
    }
}

/// The generalised-momentum observer (De Luca and Mattone, 2003) for one joint:
/// r = K (p − p(0) − ∫(T̂_m − n̂(θ̇) + r) dt), p = Ĵθ̇, so that ṙ = K(T_o − r): the residual is
/// the manual torque through a first-order lag of time constant 1/K, with no acceleration
/// signal. The integral is the rectangle rule at the control period (as on a controller).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MomentumObserver {
    hats: Identified,
    gain_per_s: f64,
    period_s: f64,
    integral: f64,
    residual: f64,
    started: bool,
}

impl MomentumObserver {
    /// The observer of gain `gain_per_s` ([`params::MOMENTUM_GAIN`]) sampled every `period_s`.
    pub fn new(hats: Identified, gain_per_s: f64, period_s: f64) -> Result<Self, ParamError> {
        params::MOMENTUM_GAIN.check(gain_per_s)?;
        check_positive("control_period_s", period_s)?;
        Ok(Self {
            hats,
            gain_per_s,
            period_s,
            integral: 0.0,
            residual: 0.0,
            started: false,
        })
    }

    /// One sample: ∫ ← ∫ + T(T̂_m − n̂ + r), r = K(Ĵθ̇ − ∫), the integral starting at p(0).
    pub fn step(&mut self, s: &Signals) -> f64 {
        let p = self.hats.inertia_kg_m2 * s.omega_rad_s;
        if !self.started {
            self.integral = p;
            self.residual = 0.0;
            self.started = true;
            return 0.0;
        }
        let n = model_torque_nm(&self.hats, s.omega_rad_s, s.coulomb_direction);
        self.integral += self.period_s * (s.motor_torque_nm - n + self.residual);
        self.residual = self.gain_per_s * (p - self.integral);
        self.residual
    }

    /// Forgets the state.
    pub fn reset(&mut self) {
        self.integral = 0.0;
        self.residual = 0.0;
        self.started = false;
    }
}
