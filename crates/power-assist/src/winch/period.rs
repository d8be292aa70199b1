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
//!
//! Under a spring hand ([`SpringPeriodMap`]) each sub-step is still affine, with the hand's
//! force evaluated at its start (a zero-order hold, as the sub-steps do): the anchor is held
//! over the period, and the spring couples θ into θ̇∞, so the map is a 3 × 3 matrix rather than
//! scalars. Its rows at every sub-step let the period check what the sub-steps would meet: a
//! reversal (θ̇ changes sign), the hand's force limit, a travel limit.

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

/// A whole period of sliding under a spring hand of one stiffness and damping, made once per
/// loop and hand (`crate::winch::period`).
///
/// With the spring's force f = K (a − r θ) + B (v_a − r θ̇) held over each sub-step, the
/// sub-step's θ̇∞ = (u − r² K θ − r² B θ̇) / F_b, where u = T_m + T_aux + r (K a + B v_a) − g −
/// F_c sgn θ̇ is constant over the period. Each sub-step is then linear in (θ, θ̇, e, u), e the
/// differentiator's input less its lag; the map keeps (θₖ, θ̇ₖ) for every k as rows over
/// (θ₀, θ̇₀, u), and eₙ.
#[derive(Debug, Clone, PartialEq)]
pub struct SpringPeriodMap {
    stiffness_n_per_m: f64,
    damping_n_s_per_m: f64,
    /// (θₖ, θ̇ₖ) for k = 0..=n, each a row over (θ₀, θ̇₀, u).
    rows: Vec<[[f64; 3]; 2]>,
    /// eₙ = `lag_decay` e₀ + `lag_row` · (θ₀, θ̇₀, u).
    lag_decay: f64,
    lag_row: [f64; 3],
}

/// The three-element dot product of a map's row with (θ₀, θ̇₀, u).
fn dot(row: &[f64; 3], x: &[f64; 3]) -> f64 {
    row[0] * x[0] + row[1] * x[1] + row[2] * x[2]
}

impl SpringPeriodMap {
    /// The map of `substeps` sub-steps of `h_s` for `winch`, a differentiator of time constant
    /// `tau_d_s`, and a spring of this stiffness and damping (at the weight).
    pub fn new(
        winch: &Winch,
        tau_d_s: f64,
        h_s: f64,
        substeps: u32,
        stiffness_n_per_m: f64,
        damping_n_s_per_m: f64,
    ) -> Self {
        let tau = winch.tau_s;
        let r = winch.params.drum_radius_m;
        let inv_fb = winch.inv_viscous;
        let d = (-h_s / tau).exp();
        let dd = (-h_s / tau_d_s).exp();
        // θ̇∞ = inv_fb u − cθ θ − cω θ̇; θ̇' = θ̇∞ (1 − d) + d θ̇; θ' = θ + θ̇∞ (h − τ (1 − d))
        // + θ̇ τ (1 − d); e' = d_D e + (1 − d_D) (τ_D / h) (θ̇' − θ̇).
        let (c_theta, c_omega) = (
            r * r * stiffness_n_per_m * inv_fb,
            r * r * damping_n_s_per_m * inv_fb,
        );
        let (g_inf, g_omega) = (h_s - tau * (1.0 - d), tau * (1.0 - d));
        let k_lag = (1.0 - dd) * tau_d_s / h_s;
        let mut theta = [1.0, 0.0, 0.0];
        let mut omega = [0.0, 1.0, 0.0];
        let mut lag = [0.0; 3];
        let mut lag_decay = 1.0;
        let mut rows = vec![[theta, omega]];
        for _ in 0..substeps {
            let w_inf: [f64; 3] = std::array::from_fn(|i| {
                -c_theta * theta[i] - c_omega * omega[i] + if i == 2 { inv_fb } else { 0.0 }
            });
            let omega_next: [f64; 3] = std::array::from_fn(|i| w_inf[i] * (1.0 - d) + d * omega[i]);
            theta = std::array::from_fn(|i| theta[i] + w_inf[i] * g_inf + omega[i] * g_omega);
            lag = std::array::from_fn(|i| dd * lag[i] + k_lag * (omega_next[i] - omega[i]));
            lag_decay *= dd;
            omega = omega_next;
            rows.push([theta, omega]);
        }
        Self {
            stiffness_n_per_m,
            damping_n_s_per_m,
            rows,
            lag_decay,
            lag_row: lag,
        }
    }

    /// Whether this map is for a spring of this stiffness and damping.
    pub fn is_for(&self, stiffness_n_per_m: f64, damping_n_s_per_m: f64) -> bool {
        self.stiffness_n_per_m == stiffness_n_per_m && self.damping_n_s_per_m == damping_n_s_per_m
    }

    /// d_Dⁿ, the differentiator's decay over the period.
    pub fn lag_decay(&self) -> f64 {
        self.lag_decay
    }
}

/// The spring hand's anchor over a period, and the largest force it may exert unclamped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anchor {
    /// Depth below the top stop (positive down).
    pub depth_m: f64,
    /// Velocity (positive down).
    pub velocity_m_s: f64,
    /// The hand's force limit, N.
    pub force_limit_n: f64,
}

impl Winch {
    /// The whole period under the motor torque `motor_nm`, the auxiliary weight's `aux_nm` and
    /// a spring hand from `anchor`, by `map`, if the weight slides through it without an event
    /// and the hand's force stays within its limit; returns eₙ − d_Dⁿ e₀, the differentiator's
    /// part from the period's motion. `None` (nothing changed) where the sub-steps must run.
    pub fn advance_spring_period(
        &mut self,
        motor_nm: f64,
        aux_nm: f64,
        anchor: Anchor,
        map: &SpringPeriodMap,
    ) -> Option<f64> {
        let Contact::Sliding { direction } = self.state.contact else {
            return None;
        };
        let dir = f64::from(direction);
        let (k, b, r) = (
            map.stiffness_n_per_m,
            map.damping_n_s_per_m,
            self.params.drum_radius_m,
        );
        let pull = k * anchor.depth_m + b * anchor.velocity_m_s;
        let u =
            motor_nm + aux_nm + r * pull - self.gravity_nm - dir * self.params.coulomb_dynamic_nm;
        let x = [self.state.theta_rad, self.state.omega_rad_s, u];
        if !u.is_finite() || x[1] * dir < 0.0 {
            return None;
        }
        // The force at each sub-step's start (k = 0 is the state itself), and no reversal at
        // any sub-step's end: θ̇ is monotonic within a sub-step, θ within the period.
        let n = map.rows.len() - 1;
        let mut force = 0.0;
        let (mut theta_end, mut omega_end) = (x[0], x[1]);
        for (i, [theta_row, omega_row]) in map.rows.iter().enumerate() {
            (theta_end, omega_end) = (dot(theta_row, &x), dot(omega_row, &x));
            if i > 0 && omega_end * dir <= 0.0 {
                return None;
            }
            if i < n {
                force = pull - r * (k * theta_end + b * omega_end);
                if force.abs() > anchor.force_limit_n || force.is_nan() {
                    return None;
                }
            }
        }
        // The loop ended at the last row: (θₙ, θ̇ₙ).
        if !(0.0..=self.floor_rad).contains(&theta_end) {
            return None;
        }
        self.state.theta_rad = theta_end;
        self.state.omega_rad_s = omega_end;
        // The last sub-step's drive, with the force at its start, as the sub-steps leave it.
        let drive = motor_nm + (aux_nm + force * r) - self.gravity_nm;
        self.last_accel = self.derivatives(omega_end, drive, dir);
        Some(dot(&map.lag_row, &x))
    }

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
                db.advance_period(b.state().omega_rad_s, delta, map.lag_decay, map.lag_gain);
                assert_same_to_rounding((&a, &da), (&b, &db), s.differentiator_time_constant_s);
            }
        }
    }

    /// The sub-steps under a spring hand as the loop runs them: the force from each
    /// sub-step's start, clamped to the limit, then the plant and the differentiator.
    fn spring_substeps(
        w: &mut Winch,
        d: &mut Differentiator,
        (motor, aux): (f64, f64),
        (anchor, k, b): (Anchor, f64, f64),
        h: f64,
        n: u32,
    ) {
        let r = w.params().drum_radius_m;
        for _ in 0..n {
            let st = w.state();
            let f = k * (anchor.depth_m - st.theta_rad * r)
                + b * (anchor.velocity_m_s - st.omega_rad_s * r);
            let limit = anchor.force_limit_n;
            let input = PlantInput {
                motor_torque_nm: motor,
                manual_torque_nm: aux + f.clamp(-limit, limit) * r,
            };
            w.step(input, h);
            d.step(w.state().omega_rad_s, h);
        }
    }

    /// Two plants and differentiators agree to rounding: the states and accelerations to
    /// 1e-12. The differentiators' outputs differ by the rounding of θ̇ itself, amplified: the
    /// sub-steps take differences of rounded θ̇ (times τ_D / h) over τ_D.
    fn assert_same_to_rounding(
        (a, da): (&Winch, &Differentiator),
        (b, db): (&Winch, &Differentiator),
        tau_d: f64,
    ) {
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * x.abs().max(1.0);
        let (sa, sb) = (a.state(), b.state());
        assert!(close(sa.theta_rad, sb.theta_rad), "θ {sa:?} {sb:?}");
        assert!(close(sa.omega_rad_s, sb.omega_rad_s), "θ̇ {sa:?} {sb:?}");
        assert!(close(a.acceleration_rad_s2(), b.acceleration_rad_s2()));
        let w = sb.omega_rad_s;
        let (xa, xb) = (da.output(sa.omega_rad_s), db.output(w));
        let rounding = 64.0 * f64::EPSILON * w.abs() / tau_d;
        assert!(
            (xa - xb).abs() <= 1e-12 * xa.abs().max(1.0) + rounding,
            "differentiator {xa} {xb}"
        );
    }

    #[test]
    fn the_spring_map_is_the_substeps_to_rounding() {
        let s = SensorParams::default();
        let n = s.substeps;
        let h = s.control_period_s / f64::from(n);
        let tau_d = s.differentiator_time_constant_s;
        // The handling task's hands (Sec. 4.5's default and two corners of the stated ranges)
        // pulling the weight down, up, and hard enough to reach the force limit.
        for (mass, k, b, omega0, lead_m) in [
            (1.0, 300.0, 20.0, 5.0, 0.01),
            (0.5, 800.0, 10.0, -8.0, -0.02),
            (2.0, 200.0, 30.0, 20.0, 0.004),
        ] {
            let params = WinchParams {
                hand_mass_kg: mass,
                ..WinchParams::default()
            };
            let mut a = Winch::new(params, 10.0).unwrap();
            let r = params.drum_radius_m;
            a.set_initial(10.0, omega0).unwrap();
            a.reset();
            let mut b_plant = a.clone();
            let mut da = Differentiator::new(&s);
            da.reset_to(omega0);
            let mut db = da;
            let motor = params.gravity_torque_nm() + 0.002;
            let aux = params.aux_weight_torque_nm();
            let map = SpringPeriodMap::new(&a, tau_d, h, n, k, b);
            let (mut mapped, mut left) = (0, 0);
            for i in 0..400 {
                // The anchor leads the weight by `lead_m` and moves with it.
                let st = b_plant.state();
                let anchor = Anchor {
                    depth_m: st.theta_rad * r + lead_m,
                    velocity_m_s: st.omega_rad_s * r,
                    force_limit_n: if i < 200 { 50.0 } else { 0.5 },
                };
                let by_map = b_plant.advance_spring_period(motor, aux, anchor, &map);
                let Some(lag) = by_map else {
                    // The limit or an event: the map must leave the state as it was.
                    assert_eq!(b_plant.state(), st, "{k}: untouched when refused");
                    left += 1;
                    spring_substeps(&mut b_plant, &mut db, (motor, aux), (anchor, k, b), h, n);
                    spring_substeps(&mut a, &mut da, (motor, aux), (anchor, k, b), h, n);
                    (a, da) = (b_plant.clone(), db);
                    continue;
                };
                mapped += 1;
                spring_substeps(&mut a, &mut da, (motor, aux), (anchor, k, b), h, n);
                db.advance_period(b_plant.state().omega_rad_s, lag, map.lag_decay(), 1.0);
                assert_same_to_rounding((&a, &da), (&b_plant, &db), tau_d);
                // Both follow the same weight from here (the map is checked period by period).
                (a, da) = (b_plant.clone(), db);
            }
            // The map carried the periods within the limit, and refused those beyond it.
            assert!(mapped >= 150, "{k}: {mapped} mapped");
            assert!(left >= 150, "{k}: {left} left to the sub-steps");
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
