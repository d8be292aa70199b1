//! A whole control period of sliding at once: the plant's `substeps` exact sub-steps and the
//! analogue differentiator's ramp updates after each, composed into one affine map.
//!
//! Between two samples the motor torque is held. While the weight slides without an event
//! (no velocity reversal, no travel limit) under a manual torque that does not depend on the
//! weight's position (no hand, or a constant one), each sub-step of length h is affine in
//! the state, with the same coefficients: with Δ = θ̇ − θ̇∞ and d = e^(−h/τ),
//!
//! - the plant (eq. 1): θ̇ₖ₊₁ = θ̇∞ + Δₖ d, θₖ₊₁ = θₖ + θ̇∞ h + Δₖ τ (1 − d);
//! - the differentiator (its exact ramp update, e = u − x its input less its lag, decay
//!   d_D = e^(−h/τ_D)): eₖ₊₁ = d_D eₖ + (1 − d_D) sₖ, with the ramp's sₖ = (uₖ₊₁ − uₖ) τ_D / h
//!   = c Δ₀ dᵏ, c = (d − 1) τ_D / h.
//!
//! So n sub-steps are θ̇ₙ = θ̇∞ + Δ₀ dⁿ, θₙ = θ₀ + n h θ̇∞ + Δ₀ τ (1 − dⁿ) and
//! eₙ = d_Dⁿ e₀ + Δ₀ c (1 − d_D) Σₖ dᵏ d_D^(n−1−k): the same discrete model as the sub-steps,
//! in about a tenth of their operations (issue 26), differing from them by rounding only (a
//! test). Any period that may hold an event, a spring hand, the tacho's ripple (the
//! differentiator's input then depends on θ) or the differentiator's roll-off takes the
//! sub-steps.

use crate::plant::{Contact, PlantInput, Winch};

/// The coefficients of one period's map, made once per loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeriodMap {
    /// n h, the period.
    pub duration_s: f64,
    /// dⁿ.
    pub omega_decay: f64,
    /// τ (1 − dⁿ).
    pub theta_gain_s: f64,
    /// d_Dⁿ.
    pub lag_decay: f64,
    /// c (1 − d_D) Σₖ dᵏ d_D^(n−1−k).
    pub lag_gain: f64,
}

impl PeriodMap {
    /// The map of `substeps` sub-steps of `h_s` for a plant of time constant `tau_s` = J / F_b
    /// and a differentiator of time constant `tau_d_s`.
    pub fn new(tau_s: f64, tau_d_s: f64, h_s: f64, substeps: u32) -> Self {
        let d = (-h_s / tau_s).exp();
        let dd = (-h_s / tau_d_s).exp();
        let n = i32::try_from(substeps).unwrap_or(i32::MAX);
        let sum: f64 = (0..n).map(|k| d.powi(k) * dd.powi(n - 1 - k)).sum();
        let c = (d - 1.0) * tau_d_s / h_s;
        Self {
            duration_s: f64::from(substeps) * h_s,
            omega_decay: d.powi(n),
            theta_gain_s: tau_s * (1.0 - d.powi(n)),
            lag_decay: dd.powi(n),
            lag_gain: c * (1.0 - dd) * sum,
        }
    }
}

impl Winch {
    /// The whole period under `input` by `map`, if the weight slides through it without an
    /// event; returns Δ₀ = θ̇₀ − θ̇∞ (the differentiator's map needs it). `None` (nothing
    /// changed) where the sub-steps must run: at rest, at a stop, a reversal or a travel limit
    /// within the period, or a non-finite torque.
    pub fn advance_period(&mut self, input: PlantInput, map: &PeriodMap) -> Option<f64> {
        let Contact::Sliding { direction } = self.state.contact else {
            return None;
        };
        let dir = f64::from(direction);
        let drive = input.motor_torque_nm + input.manual_torque_nm - self.gravity_nm;
        let w0 = self.state.omega_rad_s;
        let w_inf = self.terminal_velocity(drive, dir);
        let delta = w0 - w_inf;
        let w_end = w_inf + delta * map.omega_decay;
        let theta_end = self.state.theta_rad + w_inf * map.duration_s + delta * map.theta_gain_s;
        // θ̇ is monotonic within the period, so a reversal shows at its end; θ moves one way.
        let smooth = w0 * dir >= 0.0
            && w_end * dir > 0.0
            && (0.0..=self.floor_rad).contains(&theta_end)
            && drive.is_finite();
        if !smooth {
            return None;
        }
        self.state.theta_rad = theta_end;
        self.state.omega_rad_s = w_end;
        self.last_accel = self.derivatives(w_end, drive, dir);
        Some(delta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::WinchParams;
    use crate::sensors::{Differentiator, SensorParams};

    /// The sub-steps as the loop runs them without the map: the plant, then the
    /// differentiator following the velocity.
    fn substeps(w: &mut Winch, d: &mut Differentiator, input: PlantInput, h: f64, n: u32) {
        for _ in 0..n {
            w.step(input, h);
            d.step(w.state().omega_rad_s, h);
        }
    }

    #[test]
    fn the_map_is_the_substeps_to_rounding() {
        let s = SensorParams::default();
        let n = s.substeps;
        let h = s.control_period_s / f64::from(n);
        // The motor's torque beyond holding the weight: the velocity stays of one sign.
        for (omega0, extra) in [(10.0, 0.02), (-3.0, -0.04), (40.0, 0.005), (0.5, 0.011)] {
            let mut a = Winch::new(WinchParams::with_aux_weight(), 10.0).unwrap();
            let motor = a.params().gravity_torque_nm() + extra;
            a.set_initial(10.0, omega0).unwrap();
            a.reset();
            let mut b = a.clone();
            let mut da = Differentiator::new(&s);
            da.reset_to(omega0);
            let mut db = da;
            let input = PlantInput {
                motor_torque_nm: motor,
                manual_torque_nm: 0.01,
            };
            let map = PeriodMap::new(a.time_constant_s(), s.differentiator_time_constant_s, h, n);
            for _ in 0..200 {
                substeps(&mut a, &mut da, input, h, n);
                let delta = b.advance_period(input, &map).expect("slides through");
                let w = b.state().omega_rad_s;
                db.advance_period(w, delta, map.lag_decay, map.lag_gain);
                let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * x.abs().max(1.0);
                let (sa, sb) = (a.state(), b.state());
                assert!(close(sa.theta_rad, sb.theta_rad), "{omega0}: θ");
                assert!(close(sa.omega_rad_s, sb.omega_rad_s), "{omega0}: θ̇");
                assert!(close(a.acceleration_rad_s2(), b.acceleration_rad_s2()));
                // The differentiator's output differs by the rounding of θ̇ itself, amplified:
                // the sub-steps take differences of rounded θ̇ (times τ_D / h) over τ_D.
                let (xa, xb) = (da.output(sa.omega_rad_s), db.output(w));
                let tau_d = s.differentiator_time_constant_s;
                let rounding = 64.0 * f64::EPSILON * w.abs() / tau_d;
                assert!(
                    (xa - xb).abs() <= 1e-12 * xa.abs().max(1.0) + rounding,
                    "{omega0}: differentiator {xa} {xb}"
                );
            }
        }
    }

    #[test]
    fn a_period_with_an_event_is_left_to_the_substeps() {
        let s = SensorParams::default();
        let h = s.control_period_s / f64::from(s.substeps);
        let mut w = Winch::new(WinchParams::default(), 1.0).unwrap();
        let map = PeriodMap::new(w.time_constant_s(), 1e-3, h, s.substeps);
        let brake = PlantInput {
            motor_torque_nm: 2.0,
            manual_torque_nm: 0.0,
        };
        // At rest (stuck), and sliding up into a reversal within the period.
        assert_eq!(w.advance_period(brake, &map), None);
        w.set_initial(1.0, -0.01).unwrap();
        w.reset();
        let before = w.state();
        assert_eq!(w.advance_period(brake, &map), None);
        assert_eq!(w.state(), before, "nothing changed");
        // Sliding up past the top stop within the period.
        w.set_initial(1e-4, -5.0).unwrap();
        w.reset();
        let lift = PlantInput {
            motor_torque_nm: -2.0,
            manual_torque_nm: 0.0,
        };
        assert_eq!(w.advance_period(lift, &map), None);
    }
}
