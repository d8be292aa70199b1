//! The generalised-momentum observer on the arm, beside eq. (6).

use crate::arm::{Arm, JointVector};
use crate::arm_loop::ArmSample;
use crate::error::{check_positive, ParamError};
use crate::params;

/// De Luca's momentum observer for the n-link arm: with p = M(θ)θ̇,
/// r = K (p − p(0) − ∫(T̂_m + C(θ, θ̇)ᵀθ̇ − ĝ(θ) − F̂(θ̇) + r) dt), so ṙ = K(T_o − r) joint by
/// joint: each residual is its joint's external torque through a first-order lag, with no
/// acceleration and no coupling between the joints' estimates. Cᵀθ̇ = Ṁθ̇ − D(θ, θ̇), D the
/// coupling torques of eq. (6); Ṁθ̇ is M's derivative along θ̇ by a central difference.
#[derive(Debug, Clone)]
pub struct ArmMomentumObserver {
    arm: Arm,
    gain_per_s: f64,
    period_s: f64,
    integral: JointVector,
    residual: JointVector,
    started: bool,
}

impl ArmMomentumObserver {
    /// The observer on the identified arm `arm` with gain `gain_per_s`
    /// ([`params::MOMENTUM_GAIN`]), sampled every `period_s`.
    pub fn new(arm: Arm, gain_per_s: f64, period_s: f64) -> Result<Self, ParamError> {
        params::MOMENTUM_GAIN.check(gain_per_s)?;
        check_positive("control_period_s", period_s)?;
        Ok(Self {
            arm,
            gain_per_s,
            period_s,
            integral: JointVector::zeros(),
            residual: JointVector::zeros(),
            started: false,
        })
    }

    /// One sample, from the encoder angles, the tachos' and current monitors' A/D readings
    /// and the Coulomb directions of `s`. The first after a reset starts at r = 0.
    pub fn step(&mut self, s: &ArmSample) -> JointVector {
        let (q, qd) = (&s.q, &s.qd_meas);
        let d = self.arm.dynamics(q, qd);
        let p = d.mass_matrix * qd;
        if !self.started {
            self.integral = p;
            self.residual = JointVector::zeros();
            self.started = true;
            return self.residual;
        }
        let ct_qd = self.mass_matrix_rate(q, qd) - d.coriolis;
        let mut friction = JointVector::zeros();
        for (i, l) in self.arm.params().links.iter().enumerate() {
            friction[i] = l.viscous_nm_s_per_rad * qd[i] + s.coulomb_direction[i] * l.coulomb_nm;
        }
        let beta = d.gravity + friction - ct_qd;
        self.integral += (s.motor_reading - beta + self.residual) * self.period_s;
        self.residual = (p - self.integral) * self.gain_per_s;
        for i in self.arm.joints()..self.residual.len() {
            self.residual[i] = 0.0;
        }
        // At rest the smallest torque consistent with static friction, as eq. (6) reports.
        let mut out = self.residual;
        for (i, l) in self.arm.params().links.iter().enumerate() {
            if s.coulomb_direction[i] == 0.0 {
                out[i] = super::rest_deadband(out[i], l.static_friction_nm());
            }
        }
        out
    }

    /// Ṁ θ̇: M's derivative along θ̇ (central difference over ±1e-6 rad of travel, exact to
    /// about 1e-12 of M) times θ̇.
    fn mass_matrix_rate(&self, q: &JointVector, qd: &JointVector) -> JointVector {
        let speed = qd.norm();
        if speed == 0.0 {
            return JointVector::zeros();
        }
        let h = 1e-6 / speed;
        let plus = self.arm.dynamics(&(q + qd * h), qd).mass_matrix;
        let minus = self.arm.dynamics(&(q - qd * h), qd).mass_matrix;
        (plus - minus) * qd / (2.0 * h)
    }

    /// Forgets the state.
    pub fn reset(&mut self) {
        self.integral = JointVector::zeros();
        self.residual = JointVector::zeros();
        self.started = false;
    }
}
