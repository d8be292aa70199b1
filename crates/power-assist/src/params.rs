//! One definition per user-settable parameter: its name, unit, valid range, default and what
//! it is. The model's validation, the CLI's parser and help, the page's settings and the HTML
//! sliders' bounds all read these (power-assist-web-common's tests check the sliders against them), so
//! they cannot drift apart.

use crate::error::{check_range, ParamError};

/// A user-settable number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spec {
    /// The name a message uses: the model's field name, or for a setting only the page has,
    /// its settings key.
    pub name: &'static str,
    /// SI unit, `1` for a plain ratio.
    pub unit: &'static str,
    /// Lowest valid value.
    pub min: f64,
    /// Highest valid value.
    pub max: f64,
    /// The value when none is given.
    pub default: f64,
    /// What it is, in a phrase (CLI help, page tooltips).
    pub doc: &'static str,
}

impl Spec {
    /// Refuses `value` unless finite and within `[min, max]`, naming the parameter.
    pub fn check(&self, value: f64) -> Result<(), ParamError> {
        check_range(self.name, value, self.min, self.max)
    }

    /// Whether `value` is valid.
    pub fn contains(&self, value: f64) -> bool {
        self.check(value).is_ok()
    }
}

/// Eq. (16)'s inertia compensation: up to 1.2 so that students can pass the stability limit
/// (Sec. 4.4).
pub const ALPHA: Spec = Spec {
    name: "alpha",
    unit: "1",
    min: 0.0,
    max: 1.2,
    default: 0.0,
    doc: "inertia compensation α (eq. 16)",
};
/// Eq. (16)'s viscous compensation: β > 1 is negative damping, bounded by the travel.
pub const BETA: Spec = Spec {
    name: "beta",
    unit: "1",
    min: 0.0,
    max: 1.2,
    default: 0.0,
    doc: "viscous friction compensation β (eq. 16)",
};
/// Eq. (16)'s Coulomb compensation.
pub const GAMMA: Spec = Spec {
    name: "gamma",
    unit: "1",
    min: 0.0,
    max: 1.5,
    default: 1.0,
    doc: "Coulomb friction compensation γ (eq. 16)",
};
/// Eq. (16)'s gravity compensation.
pub const DELTA: Spec = Spec {
    name: "delta",
    unit: "1",
    min: 0.0,
    max: 1.5,
    default: 1.0,
    doc: "gravity compensation δ (eq. 16)",
};
/// The constant gain of eqs. (7) and (13); G = 1 is no assistance.
pub const GAIN: Spec = Spec {
    name: "gain",
    unit: "1",
    min: 1.0,
    max: 50.0,
    default: 2.0,
    doc: "constant gain G (eqs. 7, 13)",
};
/// Stiffness of Sec. 3.2's weak home potential.
pub const HOME_STIFFNESS: Spec = Spec {
    name: "home_stiffness_nm_per_rad",
    unit: "N m/rad",
    min: 0.0,
    max: 1.0e-3,
    default: 0.0,
    doc: "stiffness of the weak home potential (Sec. 3.2)",
};

const fn hat(name: &'static str, doc: &'static str) -> Spec {
    Spec {
        name,
        unit: "1",
        min: -0.5,
        max: 0.5,
        default: 0.0,
        doc,
    }
}

/// Relative error of Ĵ.
pub const HAT_J: Spec = hat("hat error J", "relative error of the identified inertia Ĵ");
/// Relative error of F̂_b.
pub const HAT_FB: Spec = hat(
    "hat error Fb",
    "relative error of the identified viscous F̂_b",
);
/// Relative error of F̂_c.
pub const HAT_FC: Spec = hat(
    "hat error Fc",
    "relative error of the identified Coulomb F̂_c",
);
/// Relative error of ĝ.
pub const HAT_G: Spec = hat("hat error g", "relative error of the identified gravity ĝ");
/// Relative error of K̂_t.
pub const HAT_KT: Spec = hat(
    "hat error Kt",
    "relative error of the identified torque constant K̂_t",
);
/// Relative error of K̂_a.
pub const HAT_KA: Spec = hat(
    "hat error Ka",
    "relative error of the identified amplifier gain K̂_a",
);

/// The low-pass cut-off (Sec. 4.1: 10 Hz).
pub const CUTOFF_HZ: Spec = Spec {
    name: "cutoff_hz",
    unit: "Hz",
    min: 1.0,
    max: 100.0,
    default: crate::paper::FILTER_CUTOFF_HZ,
    doc: "cut-off of the 2nd-order Butterworth low-pass (Sec. 4.1: 10 Hz)",
};
/// The low-pass filter's order: 2 (the paper's 2nd-order Butterworth) or 4 (two sections of
/// a 4th-order Butterworth at the same cut-off: steeper, with more phase lag at 1-2 Hz).
pub const FILTER_ORDER: Spec = Spec {
    name: "filter_order",
    unit: "1",
    min: 2.0,
    max: 4.0,
    default: 2.0,
    doc: "order of the Butterworth low-pass, 2 (Sec. 4.1) or 4",
};
/// A second roll-off of the analogue differentiator, 0 for none (the default, whose only
/// roll-off is its 1 ms time constant). A real op-amp differentiator is rolled off hard to
/// keep tacho ripple out; at 10-20 Hz it adds the phase lag that moves the hunting frequency
/// down into the paper's 0.7-1.3 Hz.
pub const DIFF_ROLLOFF_HZ: Spec = Spec {
    name: "differentiator_rolloff_hz",
    unit: "Hz",
    min: 0.0,
    max: 50.0,
    default: 0.0,
    doc: "extra first-order roll-off of the differentiator, 0 for none",
};
/// Computation delay: the command computed at one sample is applied this many control
/// periods later (0: applied at once, as the paper's 0.26 ms loop does).
pub const DELAY_SAMPLES: Spec = Spec {
    name: "delay_samples",
    unit: "1",
    min: 0.0,
    max: 40.0,
    default: 0.0,
    doc: "computation delay in control periods (0.26 ms each)",
};
/// The operator's hand in the stability explorer: mass moving with the weight.
pub const HAND_MASS: Spec = Spec {
    name: "hand_mass_kg",
    unit: "kg",
    min: 0.0,
    max: 3.0,
    default: 0.0,
    doc: "mass of the hand holding the weight, 0 for no hand (human: 0.5-2 kg)",
};
/// The hand's endpoint stiffness towards where it holds the weight.
pub const HAND_STIFFNESS: Spec = Spec {
    name: "hand_stiffness_n_per_m",
    unit: "N/m",
    min: 0.0,
    max: 1000.0,
    default: 300.0,
    doc: "stiffness of the holding hand (human: 200-800 N/m)",
};
/// The hand's endpoint damping.
pub const HAND_DAMPING: Spec = Spec {
    name: "hand_damping_n_s_per_m",
    unit: "N s/m",
    min: 0.0,
    max: 50.0,
    default: 20.0,
    doc: "damping of the holding hand (human: 10-30 N s/m)",
};
/// Tacho ripple as a fraction of the velocity.
pub const TACHO_RIPPLE: Spec = Spec {
    name: "tacho_ripple_fraction",
    unit: "1",
    min: 0.0,
    max: 0.2,
    default: 0.0,
    doc: "tacho-generator ripple, a fraction of the velocity",
};
/// Electrical noise on the velocity A/D channel.
pub const VELOCITY_NOISE: Spec = Spec {
    name: "velocity_noise_rad_s",
    unit: "rad/s",
    min: 0.0,
    max: 2.0,
    default: 0.0,
    doc: "noise on the velocity A/D channel (standard deviation)",
};
/// Electrical noise on the acceleration A/D channel.
pub const ACCEL_NOISE: Spec = Spec {
    name: "accel_noise_rad_s2",
    unit: "rad/s^2",
    min: 0.0,
    max: 20.0,
    default: 0.0,
    doc: "noise on the acceleration A/D channel (standard deviation)",
};
/// The auxiliary weight of Sec. 4.2 (0 removes it).
pub const AUX_MASS: Spec = Spec {
    name: "aux_mass_kg",
    unit: "kg",
    min: 0.0,
    max: 10.0,
    default: crate::paper::AUX_MASS_KG,
    doc: "auxiliary weight hung at t = 0 (Sec. 4.2: 0.1 kg), 0 removes it",
};
/// Initial velocity of a run (the loop starts in the steady state that holds it).
pub const INITIAL_VELOCITY: Spec = Spec {
    name: "initial_omega_rad_s",
    unit: "rad/s",
    min: -200.0,
    max: 200.0,
    default: 0.0,
    doc: "initial velocity, held by the motor until t = 0 (Sec. 4.3 uses 60)",
};
/// Length of one CLI run.
pub const DURATION: Spec = Spec {
    name: "duration_s",
    unit: "s",
    // One control period at least: a shorter record has no sample.
    min: crate::paper::CONTROL_PERIOD_S,
    max: 60.0,
    default: 5.0,
    doc: "record length",
};
/// A constant hand torque from t = 0 (CLI).
pub const HAND_TORQUE: Spec = Spec {
    name: "hand_torque_nm",
    unit: "N m",
    min: -0.5,
    max: 0.5,
    default: 0.0,
    doc: "constant hand torque from t = 0, positive down",
};
/// The force the page's arrow keys push with.
pub const KEY_FORCE: Spec = Spec {
    name: "key_force_n",
    unit: "N",
    min: 0.1,
    max: 10.0,
    default: 1.0,
    doc: "force of the arrow keys on the weight",
};

/// The force the arm scene's arrow keys push the tip with.
pub const ARM_KEY_FORCE: Spec = Spec {
    name: "arm key force",
    unit: "N",
    min: 0.1,
    max: 20.0,
    default: 2.0,
    doc: "force of the arrow keys on the arm's tip",
};

/// The disturbance observer's bandwidth g: its estimate follows a torque step with time
/// constant 1/g. The default, 63 rad/s, is the paper's 10 Hz filter; above 1000 rad/s
/// (160 Hz) one 0.26 ms period is a sixth of the time constant.
pub const DOB_BANDWIDTH: Spec = Spec {
    name: "dob_bandwidth_rad_s",
    unit: "rad/s",
    min: 1.0,
    max: 1000.0,
    default: 62.8,
    doc: "disturbance observer bandwidth g",
};
/// The momentum observer's gain K: its residual follows the torque with time constant 1/K.
/// Its rectangle-rule update is stable for K T < 2; the range keeps K T ≤ 0.26.
pub const MOMENTUM_GAIN: Spec = Spec {
    name: "momentum_gain_per_s",
    unit: "1/s",
    min: 1.0,
    max: 1000.0,
    default: 62.8,
    doc: "momentum observer gain K",
};
/// How fast the Kalman filter assumes the manual torque may wander: the spectral density of
/// its random walk, as N m per √s. A design choice, not a property of the rig: larger follows
/// faster and passes more noise.
pub const KALMAN_DRIFT: Spec = Spec {
    name: "kalman_drift_nm_per_sqrt_s",
    unit: "N m/√s",
    min: 0.001,
    max: 0.5,
    default: 0.05,
    doc: "Kalman filter: random-walk rate of the manual torque",
};

/// Every spec, for this module's own checks of every range and default.
pub const ALL: [&Spec; 31] = [
    &ALPHA,
    &BETA,
    &GAMMA,
    &DELTA,
    &GAIN,
    &HOME_STIFFNESS,
    &HAT_J,
    &HAT_FB,
    &HAT_FC,
    &HAT_G,
    &HAT_KT,
    &HAT_KA,
    &CUTOFF_HZ,
    &FILTER_ORDER,
    &DIFF_ROLLOFF_HZ,
    &DELAY_SAMPLES,
    &HAND_MASS,
    &HAND_STIFFNESS,
    &HAND_DAMPING,
    &TACHO_RIPPLE,
    &VELOCITY_NOISE,
    &ACCEL_NOISE,
    &AUX_MASS,
    &INITIAL_VELOCITY,
    &DURATION,
    &HAND_TORQUE,
    &KEY_FORCE,
    &ARM_KEY_FORCE,
    &DOB_BANDWIDTH,
    &MOMENTUM_GAIN,
    &KALMAN_DRIFT,
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_default_lies_in_its_range() {
        for s in ALL {
            assert!(
                s.contains(s.default),
                "{}: {} outside [{}, {}]",
                s.name,
                s.default,
                s.min,
                s.max
            );
        }
    }
}
