//! The plant of Fig. 1: the 1-DOF direct-drive winch of Sec. 4.1, eqs. (1)-(3).
//!
//! Sign convention (used everywhere in this crate): θ is the drum angle, positive when the
//! weight goes **down** (the cord pays out); θ = 0 is the top stop; a positive torque drives
//! the weight down. Gravity therefore enters eq. (1) as the constant g(θ) = −M g r, and the
//! motor holds the weight with a negative torque.
//!
//! Between control samples the motor torque is held (zero-order hold), so the plant is linear
//! with a constant input and is advanced by its exact exponential solution. The Coulomb
//! friction of eq. (3) is an event: the exact time of a velocity zero crossing is found, and
//! there the weight sticks while the net torque stays within the static level, or breaks
//! away in the direction of the net torque. The cord's travel ends at the top stop and at the
//! floor: the weight stops there (an inelastic stop) and leaves only when pulled away.

use crate::error::{check_positive, check_range, ParamError};
use crate::paper;

/// Physical parameters of the winch. `Default` is Sec. 4.1's rig; see each field for its source.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WinchParams {
    /// Drum radius r (Sec. 4.1).
    pub drum_radius_m: f64,
    /// Main weight M (Sec. 4.1).
    pub main_mass_kg: f64,
    /// Auxiliary weight m riding on the cord; 0 removes it (Sec. 4.2 hangs 0.1 kg).
    pub aux_mass_kg: f64,
    /// Mass carried by the operator's hand: inertia only, its weight is the operator's.
    pub hand_mass_kg: f64,
    /// Rotor, drum and tacho inertia, everything but the weights.
    ///
    /// Not given by the paper. Fig. 7(a) reports θ̈(0) = 61 rad/s² with α = 0, γ = δ = 1, so
    /// eq. (24) gives the total step-test inertia J = m g r / 61 = 9.81e-3 / 61 = 1.608e-4 kg m².
    /// Subtracting the weights, (M + m) r² = 1.1e-4, leaves 5.08e-5 kg m² for rotor and drum.
    pub rotor_inertia_kg_m2: f64,
    /// Viscous coefficient F_b.
    ///
    /// Not given by the paper. Fig. 7(a)'s θ̇(∞) = 28 rad/s with β = 0 gives, by eq. (25),
    /// F_b = m g r / 28 = 9.81e-3 / 28 = 3.50e-4 N m s/rad.
    pub viscous_nm_s_per_rad: f64,
    /// Dynamic Coulomb friction F_dyn of eq. (3).
    ///
    /// Sec. 4.2: with only gravity compensated "the auxiliary weight is balanced by the Coulomb
    /// friction", so F_dyn ≈ m g r = 9.81e-3 N m (7-8 % of a ~0.13 N m rated torque, Sec. 2.4).
    pub coulomb_dynamic_nm: f64,
    /// Static (breakaway) friction; must be at least `coulomb_dynamic_nm`.
    ///
    /// Hardware assumption: 1.2 × F_dyn, a typical breakaway-to-running ratio of brush
    /// friction. Any value above m g r keeps the gravity-only weight still, as Sec. 4.2 saw.
    pub coulomb_static_nm: f64,
    /// Gravitational acceleration (the paper does not state it; standard gravity).
    pub gravity_m_s2: f64,
    /// Cord travel from the top stop to the floor.
    ///
    /// Hardware assumption: 6 m, so that every Sec. 4 experiment (60 rad/s for 5 s is 3 m;
    /// Fig. 7(c) runs to about 4 m in 5 s) runs its whole record without reaching the floor.
    pub travel_m: f64,
}

impl Default for WinchParams {
    /// The rig of Sec. 4.1 with J and F_b calibrated through the model's own D/A
    /// ([`crate::calibration`]): its Fig. 7(a) record reads 61 rad/s² and 28 rad/s.
    fn default() -> Self {
        Self {
            rotor_inertia_kg_m2: crate::calibration::ROTOR_INERTIA_KG_M2,
            viscous_nm_s_per_rad: crate::calibration::VISCOUS_NM_S_PER_RAD,
            ..Self::closed_form()
        }
    }
}

impl WinchParams {
    /// The rig with J and F_b from eqs. (24), (25) read without the D/A: J = m g r / 61,
    /// F_b = m g r / 28. The starting point of [`crate::calibration::calibrate`]; the model's
    /// D/A rounds γF̂_c up by 0.22 LSB, so this rig's own Fig. 7(a) reads 61.8 and 28.3.
    pub fn closed_form() -> Self {
        let r = paper::DRUM_RADIUS_M;
        let g = paper::STANDARD_GRAVITY_M_S2;
        let aux_torque = paper::AUX_MASS_KG * g * r;
        let step_inertia = aux_torque / paper::FIG7A_INITIAL_RATE_RAD_S2;
        let weights_inertia = (paper::MAIN_MASS_KG + paper::AUX_MASS_KG) * r * r;
        Self {
            drum_radius_m: r,
            main_mass_kg: paper::MAIN_MASS_KG,
            aux_mass_kg: 0.0,
            hand_mass_kg: 0.0,
            rotor_inertia_kg_m2: step_inertia - weights_inertia,
            viscous_nm_s_per_rad: aux_torque / paper::FIG7A_FINAL_VELOCITY_RAD_S,
            coulomb_dynamic_nm: aux_torque,
            coulomb_static_nm: 1.2 * aux_torque,
            gravity_m_s2: g,
            travel_m: 6.0,
        }
    }

    /// The rig with the 0.1 kg auxiliary weight hung, as in the step tests of Sec. 4.2.
    pub fn with_aux_weight() -> Self {
        Self {
            aux_mass_kg: paper::AUX_MASS_KG,
            ..Self::default()
        }
    }

    /// Validates every field once; the plant's `step` never checks again.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_range("drum_radius_m", self.drum_radius_m, 1e-4, 1.0)?;
        check_range("main_mass_kg", self.main_mass_kg, 0.0, 100.0)?;
        crate::params::AUX_MASS.check(self.aux_mass_kg)?;
        check_range("hand_mass_kg", self.hand_mass_kg, 0.0, 10.0)?;
        check_range("rotor_inertia_kg_m2", self.rotor_inertia_kg_m2, 0.0, 1.0)?;
        check_positive("viscous_nm_s_per_rad", self.viscous_nm_s_per_rad)?;
        check_range("viscous_nm_s_per_rad", self.viscous_nm_s_per_rad, 0.0, 1.0)?;
        check_range("coulomb_dynamic_nm", self.coulomb_dynamic_nm, 0.0, 1.0)?;
        check_range("coulomb_static_nm", self.coulomb_static_nm, 0.0, 1.0)?;
        if self.coulomb_static_nm < self.coulomb_dynamic_nm {
            return Err(ParamError::Inconsistent {
                rule: "coulomb_static_nm must be >= coulomb_dynamic_nm",
            });
        }
        check_range("gravity_m_s2", self.gravity_m_s2, 0.0, 100.0)?;
        check_range("travel_m", self.travel_m, 0.1, 100.0)?;
        if self.inertia_kg_m2() <= 0.0 {
            return Err(ParamError::Inconsistent {
                rule: "total inertia (rotor + masses r^2) must be > 0",
            });
        }
        Ok(())
    }

    /// J of eq. (1): rotor and drum plus every mass on the cord times r².
    pub fn inertia_kg_m2(&self) -> f64 {
        let r = self.drum_radius_m;
        self.rotor_inertia_kg_m2
            + (self.main_mass_kg + self.aux_mass_kg + self.hand_mass_kg) * r * r
    }

    /// The inertia the rig's identification measures: J without the operator's hand, which no
    /// identification run sees (Sec. 4.5: the hand's mass lowers the effective α).
    pub fn rig_inertia_kg_m2(&self) -> f64 {
        let r = self.drum_radius_m;
        self.rotor_inertia_kg_m2 + (self.main_mass_kg + self.aux_mass_kg) * r * r
    }

    /// g(θ) of eq. (1) for the main weight: −M g r (the weight pulls θ positive).
    pub fn gravity_torque_nm(&self) -> f64 {
        -self.main_mass_kg * self.gravity_m_s2 * self.drum_radius_m
    }

    /// The auxiliary weight's gravity, which Sec. 4.2 treats as the manual torque T_o = m g r.
    pub fn aux_weight_torque_nm(&self) -> f64 {
        self.aux_mass_kg * self.gravity_m_s2 * self.drum_radius_m
    }

    /// Angle at the floor, where the cord ends.
    pub fn floor_angle_rad(&self) -> f64 {
        self.travel_m / self.drum_radius_m
    }
}

/// Where the weight is with respect to friction and the travel limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Contact {
    /// Moving (or just broken away) with dynamic friction opposing `direction`.
    Sliding {
        /// +1.0 down, −1.0 up: the sign of the velocity, or of the breakaway.
        direction: i8,
    },
    /// Held by static friction.
    Stuck,
    /// Resting against the top stop (θ = 0).
    AtTop,
    /// Resting on the floor (θ = travel / r).
    AtFloor,
}

/// The plant's state: angle, velocity, contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WinchState {
    /// Drum angle θ (positive down).
    pub theta_rad: f64,
    /// Angular velocity θ̇.
    pub omega_rad_s: f64,
    /// Friction and limit contact.
    pub contact: Contact,
}

/// The torques on the drum over one step, held constant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlantInput {
    /// Motor torque T_m(I) = K_t I (eq. 2).
    pub motor_torque_nm: f64,
    /// Manual torque T_o (hand, plus the auxiliary weight's gravity where it hangs).
    pub manual_torque_nm: f64,
}

/// The winch plant: eq. (1) with eq. (3)'s friction, integrated exactly between events.
#[derive(Debug, Clone)]
pub struct Winch {
    pub(super) params: WinchParams,
    inertia: f64,
    pub(super) tau_s: f64,
    pub(super) inv_viscous: f64,
    inv_inertia: f64,
    /// g(θ) and the floor's angle, computed once (the same operations as their methods).
    pub(super) gravity_nm: f64,
    pub(super) floor_rad: f64,
    /// (h, e^(−h/τ)) of the last full step: the fine step is constant, so this is cached.
    decay_cache: (f64, f64),
    initial: WinchState,
    pub(super) state: WinchState,
    pub(super) last_accel: f64,
}

/// How many friction or limit events one step may contain before the rest of it is spent at rest.
const MAX_EVENTS_PER_STEP: usize = 8;

impl Winch {
    /// A winch at rest at `theta0_rad` (stuck), after validating `params`.
    pub fn new(params: WinchParams, theta0_rad: f64) -> Result<Self, ParamError> {
        params.validate()?;
        check_range(
            "initial theta_rad",
            theta0_rad,
            0.0,
            params.floor_angle_rad(),
        )?;
        let initial = WinchState {
            theta_rad: theta0_rad,
            omega_rad_s: 0.0,
            contact: Contact::Stuck,
        };
        Ok(Self {
            params,
            inertia: params.inertia_kg_m2(),
            tau_s: params.inertia_kg_m2() / params.viscous_nm_s_per_rad,
            inv_viscous: 1.0 / params.viscous_nm_s_per_rad,
            inv_inertia: 1.0 / params.inertia_kg_m2(),
            gravity_nm: params.gravity_torque_nm(),
            floor_rad: params.floor_angle_rad(),
            decay_cache: (0.0, 1.0),
            initial,
            state: initial,
            last_accel: 0.0,
        })
    }

    /// Sets the state the next `reset` returns to: angle and velocity (velocity within ±1000 rad/s).
    pub fn set_initial(&mut self, theta_rad: f64, omega_rad_s: f64) -> Result<(), ParamError> {
        check_range(
            "initial theta_rad",
            theta_rad,
            0.0,
            self.params.floor_angle_rad(),
        )?;
        check_range("initial omega_rad_s", omega_rad_s, -1000.0, 1000.0)?;
        self.initial = WinchState {
            theta_rad,
            omega_rad_s,
            contact: if omega_rad_s == 0.0 {
                Contact::Stuck
            } else {
                Contact::Sliding {
                    direction: if omega_rad_s > 0.0 { 1 } else { -1 },
                }
            },
        };
        Ok(())
    }

    /// Restores the initial state.
    pub fn reset(&mut self) {
        self.state = self.initial;
        self.last_accel = 0.0;
    }

    /// The parameters this plant was built with.
    pub fn params(&self) -> &WinchParams {
        &self.params
    }

    /// The current state.
    pub fn state(&self) -> WinchState {
        self.state
    }

    /// θ̇∞ of eq. (1) under a constant `drive` while sliding in `direction`: where the exact
    /// solution between events tends.
    pub(super) fn terminal_velocity(&self, drive: f64, direction: f64) -> f64 {
        (drive - direction * self.params.coulomb_dynamic_nm) * self.inv_viscous
    }

    /// τ = J / F_b, the plant's time constant.
    pub fn time_constant_s(&self) -> f64 {
        self.tau_s
    }

    /// θ̈ at the end of the last step (the derivative the analogue differentiator approximates).
    pub fn acceleration_rad_s2(&self) -> f64 {
        self.last_accel
    }

    /// The weight's depth below the top stop, r θ.
    pub fn depth_m(&self) -> f64 {
        self.state.theta_rad * self.params.drum_radius_m
    }

    /// Kinetic energy ½ J θ̇².
    pub fn kinetic_energy_j(&self) -> f64 {
        0.5 * self.inertia * self.state.omega_rad_s * self.state.omega_rad_s
    }

    /// Potential energy of the hanging weights, zero at the top stop.
    pub fn potential_energy_j(&self) -> f64 {
        let p = &self.params;
        -(p.main_mass_kg + p.aux_mass_kg) * p.gravity_m_s2 * p.drum_radius_m * self.state.theta_rad
    }

    /// Eq. (1) solved for θ̈ while sliding in `direction`, with `drive` = T_m + T_o − g(θ).
    pub fn derivatives(&self, omega_rad_s: f64, drive_nm: f64, direction: f64) -> f64 {
        let p = &self.params;
        // Eq. (1): J θ̈ = T_m + T_o − F_b θ̇ − F_c − g(θ), with F_c from eq. (3).
        (drive_nm - p.viscous_nm_s_per_rad * omega_rad_s - direction * p.coulomb_dynamic_nm)
            * self.inv_inertia
    }

    /// θ̈ at this instant if `input` were applied now (no time passes): eq. (1) while sliding,
    /// 0 while static friction or a travel limit holds, the breakaway acceleration otherwise.
    pub fn acceleration_with(&self, input: PlantInput) -> f64 {
        let p = &self.params;
        let drive = input.motor_torque_nm + input.manual_torque_nm - p.gravity_torque_nm();
        if !drive.is_finite() {
            return 0.0;
        }
        let direction = match self.state.contact {
            Contact::Sliding { direction } if self.state.omega_rad_s != 0.0 => f64::from(direction),
            Contact::AtTop if drive <= p.coulomb_static_nm => return 0.0,
            Contact::AtFloor if drive >= -p.coulomb_static_nm => return 0.0,
            _ if drive.abs() <= p.coulomb_static_nm => return 0.0,
            _ => drive.signum(),
        };
        self.derivatives(self.state.omega_rad_s, drive, direction)
    }

    /// Advances the plant by `dt_s` with the torques held. Never fails: non-finite torques are
    /// treated as zero, and the travel limits stop the weight.
    pub fn step(&mut self, input: PlantInput, dt_s: f64) {
        let mut drive = input.motor_torque_nm + input.manual_torque_nm - self.gravity_nm;
        if !drive.is_finite() {
            drive = 0.0;
        }
        let mut left = if dt_s.is_finite() { dt_s.max(0.0) } else { 0.0 };
        self.last_accel = 0.0;
        for _ in 0..MAX_EVENTS_PER_STEP {
            if left <= 0.0 {
                return;
            }
            let Some(direction) = self.breakaway(drive) else {
                return;
            };
            left -= self.slide(drive, direction, left);
        }
        // Too many events in one step (a chattering reversal): spend the rest at rest.
        if self.state.contact != Contact::AtFloor && self.state.contact != Contact::AtTop {
            self.state.omega_rad_s = 0.0;
            self.state.contact = Contact::Stuck;
        }
    }

    /// Whether friction or a travel limit holds the weight through a step under `input`: then
    /// [`Winch::step`] changes nothing but the acceleration, which it sets to 0.
    pub fn holds(&self, input: PlantInput) -> bool {
        let drive = input.motor_torque_nm + input.manual_torque_nm - self.gravity_nm;
        let drive = if drive.is_finite() { drive } else { 0.0 };
        !matches!(self.state.contact, Contact::Sliding { .. }) && self.breakaway(drive).is_none()
    }

    /// The direction the weight slides in under `drive`, or `None` while friction or a travel
    /// limit holds it (eq. 3's static friction, the stops at the top and the floor).
    fn breakaway(&self, drive: f64) -> Option<f64> {
        let fs = self.params.coulomb_static_nm;
        match self.state.contact {
            Contact::Stuck => (drive.abs() > fs).then(|| drive.signum()),
            Contact::AtTop => (drive > fs).then_some(1.0),
            Contact::AtFloor => (drive < -fs).then_some(-1.0),
            Contact::Sliding { direction } => Some(f64::from(direction)),
        }
    }

    /// One exact segment of sliding in `direction` under constant `drive`, for at most
    /// `left` seconds: up to the step's end, a velocity reversal, or a travel limit, whichever
    /// comes first. Returns the time it took.
    fn slide(&mut self, drive: f64, direction: f64, left: f64) -> f64 {
        let tau = self.tau_s;
        self.state.contact = Contact::Sliding {
            direction: direction as i8,
        };
        let w0 = self.state.omega_rad_s;
        let w_inf = self.terminal_velocity(drive, direction);
        // Exact solution of eq. (1) with constant torque: ω(t) = ω∞ + (ω0 − ω∞) e^(−t/τ).
        let mut t = left;
        let mut reversal = false;
        if self.decay_cache.0 != t {
            self.cache_decay(t);
        }
        let mut decay = self.decay_cache.1;
        let w_end = w_inf + (w0 - w_inf) * decay;
        if w_end * direction <= 0.0 {
            // The velocity reaches zero within the step: find when.
            let ratio = (w0 - w_inf) / (-w_inf);
            t = if ratio > 1.0 { tau * ratio.ln() } else { 0.0 }.min(left);
            reversal = true;
            decay = (-t / tau).exp();
        }
        let floor = self.floor_rad;
        let theta_end = self.state.theta_rad + w_inf * t + (w0 - w_inf) * tau * (1.0 - decay);
        if theta_end > floor || theta_end < 0.0 {
            let limit = if theta_end > floor { floor } else { 0.0 };
            let t_hit = self.time_to_reach(limit, w0, w_inf, tau, t);
            self.state.theta_rad = limit;
            self.state.omega_rad_s = 0.0;
            self.state.contact = if limit > 0.0 {
                Contact::AtFloor
            } else {
                Contact::AtTop
            };
            return t_hit;
        }
        self.state.theta_rad = theta_end;
        self.state.omega_rad_s = if reversal {
            0.0
        } else {
            w_inf + (w0 - w_inf) * decay
        };
        self.last_accel = self.derivatives(self.state.omega_rad_s, drive, direction);
        if reversal {
            // Eq. (3)'s exception: at θ̇ = 0 static friction holds up to its maximum.
            let fs = self.params.coulomb_static_nm;
            self.state.contact = if drive.abs() <= fs {
                self.last_accel = 0.0;
                Contact::Stuck
            } else {
                Contact::Sliding {
                    direction: drive.signum() as i8,
                }
            };
        }
        t
    }

    /// e^(−t/τ) for a new step length. Out of line and cold, so that no build computes the
    /// exponential on every step to keep it only on a change (`Differentiator`'s the same).
    #[cold]
    #[inline(never)]
    fn cache_decay(&mut self, t: f64) {
        self.decay_cache = (t, (-t / self.tau_s).exp());
    }

    /// Time within `[0, t_max]` when θ(t) first reaches `limit`, by bisection on the exact θ(t).
    fn time_to_reach(&self, limit: f64, w0: f64, w_inf: f64, tau: f64, t_max: f64) -> f64 {
        let theta0 = self.state.theta_rad;
        let theta_at = |t: f64| theta0 + w_inf * t + (w0 - w_inf) * tau * (1.0 - (-t / tau).exp());
        let before = theta0 - limit;
        let (mut lo, mut hi) = (0.0, t_max);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if (theta_at(mid) - limit) * before > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        hi
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn winch(aux: bool) -> Winch {
        let p = if aux {
            WinchParams::with_aux_weight()
        } else {
            WinchParams::default()
        };
        Winch::new(p, 1.0).unwrap()
    }

    #[test]
    fn derived_parameters_follow_the_papers_arithmetic() {
        let p = WinchParams {
            aux_mass_kg: paper::AUX_MASS_KG,
            ..WinchParams::closed_form()
        };
        // J = m g r / 61 for the step tests (eq. 24); F_b = m g r / 28 (eq. 25).
        assert!((p.inertia_kg_m2() - 9.81e-3 / 61.0).abs() < 1e-12);
        assert!((p.viscous_nm_s_per_rad - 9.81e-3 / 28.0).abs() < 1e-12);
        assert!((p.rotor_inertia_kg_m2 - 5.082e-5).abs() < 1e-8);
        // The default is the calibration through the D/A (crate::calibration), 1.2 % above
        // both: the D/A puts γF̂_c 0.12 mN m above F_c, 1.2 % of m g r.
        let d = WinchParams::with_aux_weight();
        let up = |x: f64, y: f64| x / y - 1.0;
        assert!((up(d.inertia_kg_m2(), p.inertia_kg_m2()) - 0.0118).abs() < 5e-4);
        assert!((up(d.viscous_nm_s_per_rad, p.viscous_nm_s_per_rad) - 0.0119).abs() < 5e-4);
    }

    #[test]
    fn held_weight_stays_put_when_gravity_is_cancelled() {
        let mut w = winch(false);
        let hold = PlantInput {
            motor_torque_nm: w.params().gravity_torque_nm(),
            manual_torque_nm: 0.0,
        };
        for _ in 0..1000 {
            w.step(hold, 1e-3);
        }
        assert_eq!(w.state().omega_rad_s, 0.0);
        assert_eq!(w.state().theta_rad, 1.0);
    }

    #[test]
    fn a_held_weight_is_one_the_step_leaves_as_it_was() {
        // The loop skips the sub-steps' re-evaluation where `holds` says so: stuck, at the top
        // and at the floor, under drives below and beyond static friction.
        let g = winch(false).params().gravity_torque_nm();
        let fs = winch(false).params().coulomb_static_nm;
        for (theta, omega) in [(1.0, 0.0), (1.0, 3.0), (0.0, 0.0), (f64::INFINITY, 0.0)] {
            for extra in [0.0, 0.5 * fs, -0.9 * fs, 1.5 * fs, -1.5 * fs, f64::NAN] {
                let mut w = winch(false);
                let theta = theta.min(w.params().floor_angle_rad());
                w.set_initial(theta, omega).unwrap();
                w.reset();
                let input = PlantInput {
                    motor_torque_nm: g + extra,
                    manual_torque_nm: 0.0,
                };
                let (before, holds) = (w.state(), w.holds(input));
                w.step(input, 6.5e-5);
                let unchanged = w.state() == before && w.acceleration_rad_s2() == 0.0;
                assert_eq!(holds, unchanged, "θ {theta} θ̇ {omega} {extra}");
            }
        }
    }

    #[test]
    fn sliding_weight_stops_exactly_and_sticks() {
        let mut w = winch(false);
        w.set_initial(1.0, 5.0).unwrap();
        w.reset();
        let hold = PlantInput {
            motor_torque_nm: w.params().gravity_torque_nm(),
            manual_torque_nm: 0.0,
        };
        for _ in 0..5000 {
            w.step(hold, 1e-3);
        }
        assert_eq!(w.state().contact, Contact::Stuck);
        assert_eq!(w.state().omega_rad_s, 0.0);
    }

    #[test]
    fn unpowered_weight_falls_to_the_floor_and_stays() {
        let mut w = winch(false);
        for _ in 0..200_000 {
            w.step(PlantInput::default(), 1e-3);
        }
        assert_eq!(w.state().contact, Contact::AtFloor);
        assert!((w.depth_m() - w.params().travel_m).abs() < 1e-12);
    }

    #[test]
    fn bad_parameters_are_named() {
        let p = WinchParams {
            coulomb_static_nm: 0.0,
            ..WinchParams::default()
        };
        assert!(Winch::new(p, 0.0)
            .unwrap_err()
            .to_string()
            .contains("coulomb_static_nm"));
        let p = WinchParams {
            drum_radius_m: f64::NAN,
            ..WinchParams::default()
        };
        assert!(Winch::new(p, 0.0)
            .unwrap_err()
            .to_string()
            .contains("drum_radius_m"));
    }
}
