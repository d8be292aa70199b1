//! The paper's theory: the closed forms (21)-(26) for the assisted winch with ideal sensors,
//! and the linearised closed loop including the sensor filters, whose eigenvalues give each
//! mode's frequency and damping (the lightly damped mode behind Fig. 9's hunting).

use nalgebra::SMatrix;

use crate::assist::Compensation;
use crate::plant::WinchParams;
use crate::sensors::SensorParams;

/// The assisted motion equation (21): T_o = (1−α)J θ̈ + (1−β)F_b θ̇ + (1−γ)F_c + (1−δ)g(θ),
/// with exact hats. Its closed forms are eqs. (22)-(26).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AssistedWinch {
    /// J.
    pub inertia_kg_m2: f64,
    /// F_b.
    pub viscous_nm_s_per_rad: f64,
    /// F_c = F_dyn for θ̇ > 0 (eq. 3).
    pub coulomb_nm: f64,
    /// g(θ) (negative in this crate's convention).
    pub gravity_nm: f64,
    /// α, β, γ, δ.
    pub gains: Compensation,
}

/// (1 − e^(−k t)) / k, smooth through k = 0 (where it is t).
fn one_minus_exp_over(k: f64, t: f64) -> f64 {
    if (k * t).abs() < 1e-9 {
        t
    } else {
        -(-k * t).exp_m1() / k
    }
}

impl AssistedWinch {
    /// The assisted winch for a plant and gains.
    pub fn new(w: &WinchParams, gains: Compensation) -> Self {
        Self {
            inertia_kg_m2: w.inertia_kg_m2(),
            viscous_nm_s_per_rad: w.viscous_nm_s_per_rad,
            coulomb_nm: w.coulomb_dynamic_nm,
            gravity_nm: w.gravity_torque_nm(),
            gains,
        }
    }

    fn apparent_inertia(&self) -> f64 {
        (1.0 - self.gains.alpha) * self.inertia_kg_m2
    }

    fn apparent_viscous(&self) -> f64 {
        (1.0 - self.gains.beta) * self.viscous_nm_s_per_rad
    }

    /// Numerator of eq. (22): T_o − (1−γ)F_c − (1−δ)g(θ), for motion with θ̇ > 0.
    pub fn net_drive_nm(&self, manual_nm: f64) -> f64 {
        manual_nm
            - (1.0 - self.gains.gamma) * self.coulomb_nm
            - (1.0 - self.gains.delta) * self.gravity_nm
    }

    /// Time constant (1−α)J / ((1−β)F_b) of eqs. (23) and (26) (infinite for β = 1).
    pub fn time_constant_s(&self) -> f64 {
        self.apparent_inertia() / self.apparent_viscous()
    }

    /// Eq. (23): θ̇(t) from rest under a step manual torque.
    pub fn step_velocity(&self, manual_nm: f64, t_s: f64) -> f64 {
        let k = self.apparent_viscous() / self.apparent_inertia();
        // Eq. (23), written as N/((1−α)J) · (1 − e^(−k t))/k so that β = 1 is its limit.
        self.net_drive_nm(manual_nm) / self.apparent_inertia() * one_minus_exp_over(k, t_s)
    }

    /// Eq. (24): θ̈ at t = 0.
    pub fn initial_rate(&self, manual_nm: f64) -> f64 {
        self.net_drive_nm(manual_nm) / self.apparent_inertia()
    }

    /// Eq. (25): θ̇ for t → ∞ (infinite when β = 1).
    pub fn final_velocity(&self, manual_nm: f64) -> f64 {
        self.net_drive_nm(manual_nm) / self.apparent_viscous()
    }

    /// Eq. (26): θ̇(t) from θ̇(0) = ω0 > 0 without manual torque.
    pub fn damping_velocity(&self, omega0_rad_s: f64, t_s: f64) -> f64 {
        let k = self.apparent_viscous() / self.apparent_inertia();
        let n = self.net_drive_nm(0.0);
        // Eq. (26): ω0 + (ω0 − N/((1−β)F_b))(e^(−kt) − 1), N = −(1−γ)F_c − (1−δ)g.
        omega0_rad_s - (k * omega0_rad_s - n / self.apparent_inertia()) * one_minus_exp_over(k, t_s)
    }
}

/// One mode of the linearised loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Real part of the eigenvalue (1/s); positive is unstable.
    pub real_per_s: f64,
    /// Damped frequency |Im λ| / 2π (0 for a real mode).
    pub frequency_hz: f64,
    /// Damping ratio −Re λ / |λ|.
    pub damping_ratio: f64,
}

/// The mismatches the linear model can carry (relative, like [`crate::detector::HatErrors`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LinearMismatch {
    /// Error of Ĵ.
    pub inertia: f64,
    /// Error of F̂_b.
    pub viscous: f64,
    /// K_t K_a / (K̂_t K̂_a) − 1: the actuator's real gain against the believed one.
    pub actuator_gain: f64,
}

/// Number of states of the linear loop: ω, differentiator lag, 2 velocity-filter and 2
/// acceleration-filter states.
pub const LINEAR_STATES: usize = 6;

/// The linearised closed loop of eq. (16) with the sensor chain, moving in one direction
/// (so Coulomb friction and its compensation are constants and drop out). The 10 Hz filters
/// are taken continuous, the differentiator as s/(τs + 1); sampling, quantisation and
/// saturation are left out.
pub fn linear_system(
    w: &WinchParams,
    s: &SensorParams,
    alpha: f64,
    beta: f64,
    mismatch: &LinearMismatch,
) -> SMatrix<f64, LINEAR_STATES, LINEAR_STATES> {
    let j = w.inertia_kg_m2();
    let fb = w.viscous_nm_s_per_rad;
    let kappa = 1.0 + mismatch.actuator_gain;
    let j_hat = j * (1.0 + mismatch.inertia);
    let fb_hat = fb * (1.0 + mismatch.viscous);
    let wc = std::f64::consts::TAU * s.cutoff_hz;
    let (tau_d, k_d) = (s.differentiator_time_constant_s, s.differentiator_gain);
    let mut a = SMatrix::<f64, LINEAR_STATES, LINEAR_STATES>::zeros();
    // x = [ω, y (differentiator lag), v1, v2 (velocity filter), a1, a2 (acceleration filter)]
    // Eq. (1) with eq. (16): J ω' = κ(α Ĵ a1 + β F̂_b v1) − F_b ω
    a[(0, 0)] = -fb / j;
    a[(0, 2)] = kappa * beta * fb_hat / j;
    a[(0, 4)] = kappa * alpha * j_hat / j;
    // Differentiator: y' = (ω − y)/τ, output k (ω − y)/τ.
    a[(1, 0)] = 1.0 / tau_d;
    a[(1, 1)] = -1.0 / tau_d;
    // Butterworth on velocity: v1' = v2, v2' = −ωc² v1 − √2 ωc v2 + ωc² ω.
    a[(2, 3)] = 1.0;
    a[(3, 2)] = -wc * wc;
    a[(3, 3)] = -std::f64::consts::SQRT_2 * wc;
    a[(3, 0)] = wc * wc;
    // Butterworth on acceleration, fed by the differentiator.
    a[(4, 5)] = 1.0;
    a[(5, 4)] = -wc * wc;
    a[(5, 5)] = -std::f64::consts::SQRT_2 * wc;
    a[(5, 0)] = wc * wc * k_d / tau_d;
    a[(5, 1)] = -wc * wc * k_d / tau_d;
    a
}

/// The modes of [`linear_system`], slowest first, one entry per complex pair.
pub fn modes(
    w: &WinchParams,
    s: &SensorParams,
    alpha: f64,
    beta: f64,
    mismatch: &LinearMismatch,
) -> Vec<Mode> {
    // Through a dynamic matrix, as the stability lab's larger loops go: one eigenvalue
    // routine in the page's wasm instead of two (the same algorithm, the same numbers).
    let a = linear_system(w, s, alpha, beta, mismatch);
    let eig = nalgebra::DMatrix::from_column_slice(LINEAR_STATES, LINEAR_STATES, a.as_slice())
        .complex_eigenvalues();
    let mut out: Vec<Mode> = eig
        .iter()
        .filter(|l| l.im >= 0.0)
        .map(|l| {
            let norm = l.norm();
            Mode {
                real_per_s: l.re,
                frequency_hz: l.im / std::f64::consts::TAU,
                damping_ratio: if norm > 0.0 { -l.re / norm } else { 1.0 },
            }
        })
        .collect();
    out.sort_by(|a, b| b.real_per_s.total_cmp(&a.real_per_s));
    out
}

/// The least stable mode (largest real part).
pub fn dominant_mode(
    w: &WinchParams,
    s: &SensorParams,
    alpha: f64,
    beta: f64,
    mismatch: &LinearMismatch,
) -> Mode {
    modes(w, s, alpha, beta, mismatch)[0]
}

/// The α at which the linear loop loses stability for this β, found by bisection in [0, 2],
/// with the frequency of the mode that crosses. `None` if it is stable throughout.
pub fn stability_limit(
    w: &WinchParams,
    s: &SensorParams,
    beta: f64,
    mismatch: &LinearMismatch,
) -> Option<(f64, f64)> {
    let unstable = |a: f64| dominant_mode(w, s, a, beta, mismatch).real_per_s > 0.0;
    let (mut lo, mut hi) = (0.0, 2.0);
    if unstable(lo) || !unstable(hi) {
        return None;
    }
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if unstable(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some((hi, dominant_mode(w, s, hi, beta, mismatch).frequency_hz))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_forms_agree_with_each_other() {
        let w = WinchParams::with_aux_weight();
        let t = AssistedWinch::new(&w, Compensation::new(0.3, 0.4, 1.0, 1.0));
        let to = w.aux_weight_torque_nm();
        let h = 1e-6;
        // Eq. (24) is the slope of eq. (23) at 0; eq. (25) its limit.
        assert!(((t.step_velocity(to, h) / h) - t.initial_rate(to)).abs() < 1e-3);
        assert!((t.step_velocity(to, 1e3) - t.final_velocity(to)).abs() < 1e-9);
        // Eq. (26) starts at ω0 and decays to the same limit with no manual torque.
        assert!((t.damping_velocity(60.0, 0.0) - 60.0).abs() < 1e-12);
        assert!(t.damping_velocity(60.0, 1e3).abs() < 1e-9);
    }

    #[test]
    fn beta_one_is_the_limit_of_a_ramp() {
        let w = WinchParams::with_aux_weight();
        let t = AssistedWinch::new(&w, Compensation::new(0.0, 1.0, 1.0, 1.0));
        let to = w.aux_weight_torque_nm();
        assert!((t.step_velocity(to, 1.0) - t.initial_rate(to)).abs() < 1e-9);
        assert!((t.damping_velocity(60.0, 3.0) - 60.0).abs() < 1e-12);
    }

    #[test]
    fn filter_lag_gives_a_mode_near_one_and_a_half_hertz() {
        let w = WinchParams::with_aux_weight();
        let s = SensorParams::default();
        let m = dominant_mode(&w, &s, 0.9, 0.0, &LinearMismatch::default());
        assert!(m.frequency_hz > 1.0 && m.frequency_hz < 2.0, "{m:?}");
        assert!(m.damping_ratio > 0.0);
    }
}
