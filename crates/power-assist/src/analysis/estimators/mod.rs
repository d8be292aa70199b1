//! The estimator arena: eq. (5) beside three detectors the field adopted after it, all fed by
//! the same measured signals of the same run.
//!
//! - [`Eq5`]: the paper's detector, eq. (5), on the low-passed signals (needs θ̈).
//! - [`Dob`]: the disturbance observer: a first-order low-pass of bandwidth g on
//!   Ĵθ̈ + n̂(θ̇) − T̂_m, arranged so that no derivative is taken.
//! - [`MomentumObserver`]: the generalised-momentum residual of De Luca et al.: r = K(p −
//!   ∫(T̂_m − n̂ + r)), p = Ĵθ̇; no acceleration at all.
//! - [`Kalman`]: a steady-state Kalman filter on (θ, θ̇, T_o) with T_o a random walk.
//!
//! Here n̂(θ̇) = F̂_b θ̇ + F̂_c sgn θ̇ + ĝ is the identified model of everything but inertia;
//! inside the rest band the Coulomb term is left out, because static friction is unknown
//! within ±F̂_s, and every estimator reports, as eq. (5) does, the smallest torque consistent
//! with it. The observers take θ̇ (and
//! the Coulomb direction) from the tacho through its A/D and T̂_m from the current monitor's
//! reading (or V_in), both before the 10 Hz low-pass: their own filter is their bandwidth.
//! On the arm, [`ArmMomentumObserver`] runs beside eq. (6).

mod arena;
mod arm;
mod kalman;
mod observers;

pub use arena::{
    arm_arena, arm_collision_run, metrics, run_scenario, table, ArenaRow, ArenaRun, ArenaScenario,
    ArenaTable, Metrics, ARENA_SCENARIOS, COLLISION_THRESHOLD_NM,
};
pub use arm::ArmMomentumObserver;
pub use kalman::{Kalman, KalmanDesign, ENCODER_SIGMA_RAD, MIN_VELOCITY_SIGMA_RAD_S};
pub use observers::{Dob, Eq5, MomentumObserver};

use crate::closed_loop::Sample;
use crate::detector::{Identified, Measurement, TorqueSource};
use crate::error::ParamError;
use crate::params;
use crate::sensors::SensorParams;

/// What every estimator is given at one control sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Signals {
    /// θ from the encoder.
    pub theta_rad: f64,
    /// θ̇: the tacho through its A/D converter, before the low-pass.
    pub omega_rad_s: f64,
    /// T̂_m before the low-pass, of the torque held over the period that ends now.
    pub motor_torque_nm: f64,
    /// The observers' Coulomb direction: the sign of the tacho's reading, 0 inside the rest
    /// band (static friction, unknown within ±F̂_s).
    pub coulomb_direction: f64,
    /// What eq. (5) uses: the low-passed signals, the Coulomb direction and the rest flag.
    pub filtered: Measurement,
}

impl Signals {
    /// The signals a recorded sample holds; `rest_band_rad_s` is the loop's rest band.
    pub fn of(s: &Sample, rest_band_rad_s: f64) -> Self {
        Self {
            theta_rad: s.theta_rad,
            omega_rad_s: s.omega_meas_rad_s,
            motor_torque_nm: s.motor_torque_reading_nm,
            coulomb_direction: coulomb_direction(s.omega_meas_rad_s, rest_band_rad_s),
            filtered: Measurement {
                theta_rad: s.theta_rad,
                omega_rad_s: s.omega_filtered_rad_s,
                accel_rad_s2: s.accel_filtered_rad_s2,
                motor_torque_nm: s.measured_motor_torque_nm,
                direction: s.direction,
                at_rest: s.at_rest,
            },
        }
    }
}

pub use crate::shared::friction::coulomb_direction;

/// At rest, the smallest manual torque consistent with an estimate `x` when static friction
/// may hold anything within ±`static_nm`: x less ±static_nm, zero inside (eq. 5's rule).
pub fn rest_deadband(x: f64, static_nm: f64) -> f64 {
    x.signum() * (x.abs() - static_nm).max(0.0)
}

/// n̂(θ̇) = F̂_b θ̇ + F̂_c sgn θ̇ + ĝ: the identified torques besides inertia; `direction` is
/// sgn θ̇, or 0 at rest, where static friction is unknown and left out.
pub fn model_torque_nm(hats: &Identified, omega_rad_s: f64, direction: f64) -> f64 {
    hats.viscous_nm_s_per_rad * omega_rad_s
        + direction * hats.coulomb_dynamic_nm
        + hats.gravity_torque_nm
}

/// The four estimators, in the order of the arena's tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EstimatorKind {
    /// Eq. (5).
    Eq5,
    /// The disturbance observer.
    Dob,
    /// The generalised-momentum observer.
    Momentum,
    /// The steady-state Kalman filter.
    Kalman,
}

impl EstimatorKind {
    /// Every estimator, in table order.
    pub const ALL: [Self; 4] = [Self::Eq5, Self::Dob, Self::Momentum, Self::Kalman];

    /// Stable identifier (CLI, JSON, the page).
    pub fn id(self) -> &'static str {
        match self {
            Self::Eq5 => "eq5",
            Self::Dob => "dob",
            Self::Momentum => "momentum",
            Self::Kalman => "kalman",
        }
    }

    /// Name in a table.
    pub fn name(self) -> &'static str {
        match self {
            Self::Eq5 => "eq. (5)",
            Self::Dob => "disturbance observer",
            Self::Momentum => "momentum observer",
            Self::Kalman => "Kalman filter",
        }
    }
}

/// The estimators' design parameters (ranges in [`params`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EstimatorSettings {
    /// The disturbance observer's bandwidth g.
    pub dob_bandwidth_rad_s: f64,
    /// The momentum observer's gain K.
    pub momentum_gain_per_s: f64,
    /// The Kalman filter's random-walk rate of T_o.
    pub kalman_drift_nm_per_sqrt_s: f64,
}

impl Default for EstimatorSettings {
    fn default() -> Self {
        Self {
            dob_bandwidth_rad_s: params::DOB_BANDWIDTH.default,
            momentum_gain_per_s: params::MOMENTUM_GAIN.default,
            kalman_drift_nm_per_sqrt_s: params::KALMAN_DRIFT.default,
        }
    }
}

impl EstimatorSettings {
    /// Validates each setting against its range.
    pub fn validate(&self) -> Result<(), ParamError> {
        params::DOB_BANDWIDTH.check(self.dob_bandwidth_rad_s)?;
        params::MOMENTUM_GAIN.check(self.momentum_gain_per_s)?;
        params::KALMAN_DRIFT.check(self.kalman_drift_nm_per_sqrt_s)
    }
}

/// The four estimators side by side, fed the same signals.
#[derive(Debug, Clone)]
pub struct Bank {
    static_nm: f64,
    eq5: Eq5,
    dob: Dob,
    momentum: MomentumObserver,
    kalman: Kalman,
}

impl Bank {
    /// The bank for a loop's hats and sensors; `source` says where T̂_m comes from (the
    /// Kalman filter's input noise depends on it).
    pub fn new(
        hats: &Identified,
        sensors: &SensorParams,
        source: TorqueSource,
        settings: &EstimatorSettings,
    ) -> Result<Self, ParamError> {
        settings.validate()?;
        let period = sensors.control_period_s;
        Ok(Self {
            static_nm: hats.coulomb_static_nm,
            eq5: Eq5::new(*hats),
            dob: Dob::new(*hats, settings.dob_bandwidth_rad_s, period)?,
            momentum: MomentumObserver::new(*hats, settings.momentum_gain_per_s, period)?,
            kalman: Kalman::new(
                KalmanDesign::new(hats, sensors, source, settings.kalman_drift_nm_per_sqrt_s)?,
                *hats,
            ),
        })
    }

    /// Each estimator's T̂_o for this sample, in [`EstimatorKind::ALL`]'s order. Inside the
    /// rest band the observers report, as eq. (5) does, the smallest torque consistent with
    /// static friction ([`rest_deadband`]); their states run on undisturbed.
    pub fn step(&mut self, s: &Signals) -> [f64; 4] {
        self.step_both(s).0
    }

    /// [`Bank::step`], and beside it each estimate before the rest rule (eq. 5's is
    /// Ĵθ̈ + F̂_bθ̇ + ĝ − T̂_m without its Coulomb term there): the noise an estimator makes.
    pub fn step_both(&mut self, s: &Signals) -> ([f64; 4], [f64; 4]) {
        let mut raw = [
            self.eq5.step(s),
            self.dob.step(s),
            self.momentum.step(s),
            self.kalman.step(s),
        ];
        let mut out = raw;
        if s.coulomb_direction == 0.0 {
            for x in &mut out[1..] {
                *x = rest_deadband(*x, self.static_nm);
            }
        }
        if s.filtered.at_rest {
            raw[0] = self.eq5.residual(s);
        }
        (out, raw)
    }

    /// Forgets every estimator's state; the next sample starts each at T̂_o = 0.
    pub fn reset(&mut self) {
        self.dob.reset();
        self.momentum.reset();
        self.kalman.reset();
    }
}
