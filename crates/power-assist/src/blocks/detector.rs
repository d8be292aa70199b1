//! The torque detection system of Fig. 2, eq. (5):
//! T̂_o = Ĵ θ̈ + F̂_b θ̇ + F̂_c + ĝ(θ) − T̂_m(I).
//!
//! The "hat" parameters are the identified ones; they may differ from the plant's
//! ([`HatErrors`]), which is eq. (15)'s mismatch. The motor torque is taken from the measured
//! current (Fig. 3) or from the amplifier input V_in (Sec. 2.4, eq. 12).

use crate::error::ParamError;
use crate::params;
use crate::plant::WinchParams;
use crate::sensors::SensorParams;

/// Relative errors of the identified parameters: hat = true × (1 + error).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HatErrors {
    /// Error of Ĵ.
    pub inertia: f64,
    /// Error of F̂_b.
    pub viscous: f64,
    /// Error of F̂_c (dynamic and static level alike).
    pub coulomb: f64,
    /// Error of ĝ.
    pub gravity: f64,
    /// Error of K̂_t.
    pub torque_constant: f64,
    /// Error of K̂_a.
    pub amplifier_gain: f64,
}

impl HatErrors {
    /// Validates each error (each within ±50 %).
    pub fn validate(&self) -> Result<(), ParamError> {
        params::HAT_J.check(self.inertia)?;
        params::HAT_FB.check(self.viscous)?;
        params::HAT_FC.check(self.coulomb)?;
        params::HAT_G.check(self.gravity)?;
        params::HAT_KT.check(self.torque_constant)?;
        params::HAT_KA.check(self.amplifier_gain)?;
        Ok(())
    }

    /// Sets one error by its short name (`J`, `Fb`, `Fc`, `g`, `Kt`, `Ka`); on error nothing changes.
    pub fn set(&mut self, name: &str, relative: f64) -> Result<(), ParamError> {
        let mut next = *self;
        let slot = match name {
            "J" => &mut next.inertia,
            "Fb" => &mut next.viscous,
            "Fc" => &mut next.coulomb,
            "g" => &mut next.gravity,
            "Kt" => &mut next.torque_constant,
            "Ka" => &mut next.amplifier_gain,
            _ => {
                return Err(ParamError::Inconsistent {
                    rule: "hat error name must be one of J, Fb, Fc, g, Kt, Ka",
                })
            }
        };
        *slot = relative;
        next.validate()?;
        *self = next;
        Ok(())
    }
}

/// The identified ("hat") parameters used by the detector and the assist laws.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Identified {
    /// Ĵ.
    pub inertia_kg_m2: f64,
    /// F̂_b.
    pub viscous_nm_s_per_rad: f64,
    /// F̂_c while moving (F̂_dyn).
    pub coulomb_dynamic_nm: f64,
    /// F̂_c's static level, used only at rest.
    pub coulomb_static_nm: f64,
    /// ĝ(θ) of the main weight (negative: it pulls θ positive).
    pub gravity_torque_nm: f64,
    /// K̂_t.
    pub torque_constant_nm_per_a: f64,
    /// K̂_a.
    pub amplifier_gain_a_per_v: f64,
}

impl Identified {
    /// Eq. (5)'s model without its Coulomb term, Ĵ θ̈ + F̂_b θ̇ + ĝ(θ), of measurement `m`.
    pub fn rigid_model_nm(&self, m: &Measurement) -> f64 {
        self.inertia_kg_m2 * m.accel_rad_s2
            + self.viscous_nm_s_per_rad * m.omega_rad_s
            + self.gravity_torque_nm
    }

    /// Hats from the true plant and chain, with relative `errors`. Ĵ is the rig's identified
    /// inertia: an operator's hand on the weight is not part of it.
    pub fn from_truth(w: &WinchParams, s: &SensorParams, errors: &HatErrors) -> Self {
        Self {
            inertia_kg_m2: w.rig_inertia_kg_m2() * (1.0 + errors.inertia),
            viscous_nm_s_per_rad: w.viscous_nm_s_per_rad * (1.0 + errors.viscous),
            coulomb_dynamic_nm: w.coulomb_dynamic_nm * (1.0 + errors.coulomb),
            coulomb_static_nm: w.coulomb_static_nm * (1.0 + errors.coulomb),
            gravity_torque_nm: w.gravity_torque_nm() * (1.0 + errors.gravity),
            torque_constant_nm_per_a: s.torque_constant_nm_per_a * (1.0 + errors.torque_constant),
            amplifier_gain_a_per_v: s.amplifier_gain_a_per_v * (1.0 + errors.amplifier_gain),
        }
    }

    /// K̂_t K̂_a: the torque per volt the controller believes in (eqs. 11-13).
    pub fn torque_per_volt(&self) -> f64 {
        self.torque_constant_nm_per_a * self.amplifier_gain_a_per_v
    }
}

/// Where the detector takes the motor torque from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TorqueSource {
    /// T̂_m = K̂_t I from the current monitor (Fig. 3).
    #[default]
    Current,
    /// T̂_m = K̂_t K̂_a V_in from the amplifier input (Sec. 2.4, eq. 12).
    Voltage,
}

/// What the computer sees at one sample, after the A/D converters and the low-pass.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measurement {
    /// θ from the encoder (exact, Sec. 2.4).
    pub theta_rad: f64,
    /// Filtered θ̇.
    pub omega_rad_s: f64,
    /// Filtered θ̈.
    pub accel_rad_s2: f64,
    /// Filtered motor torque, from current or voltage as the detector's source says.
    pub motor_torque_nm: f64,
    /// Direction for the Coulomb terms, ±1: the sign of the filtered velocity outside the
    /// rest band, else the last such sign (the closed loop keeps it; see `rest_direction`).
    pub direction: f64,
    /// The filtered velocity is inside the rest band: the friction may be static.
    pub at_rest: bool,
}

/// Eq. (5)'s detector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Detector {
    hats: Identified,
}

impl Detector {
    /// A detector with these identified parameters.
    pub fn new(hats: Identified) -> Self {
        Self { hats }
    }

    /// The identified parameters.
    pub fn hats(&self) -> &Identified {
        &self.hats
    }

    /// Eq. (5) for one measurement (memoryless, so no `step`).
    ///
    /// Moving, F̂_c = ±F̂_dyn. At rest (`at_rest`) the friction is static and unknown
    /// within ±F̂_static (the exception the paper notes after eq. 4): the detector then reports
    /// the smallest manual torque consistent with the measurement, zero inside that band.
    pub fn detect(&self, m: &Measurement) -> f64 {
        let h = &self.hats;
        // Eq. (5): T̂_o = Ĵ θ̈ + F̂_b θ̇ + F̂_c + ĝ(θ) − T̂_m(I)
        let without_coulomb = h.rigid_model_nm(m) - m.motor_torque_nm;
        if m.at_rest {
            let excess = without_coulomb.abs() - h.coulomb_static_nm;
            if excess > 0.0 {
                excess * without_coulomb.signum()
            } else {
                0.0
            }
        } else {
            without_coulomb + m.direction * h.coulomb_dynamic_nm
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detection_is_exact_with_exact_hats_and_signals() {
        let w = WinchParams::default();
        let s = SensorParams::default();
        let h = Identified::from_truth(&w, &s, &HatErrors::default());
        let d = Detector::new(h);
        // A weight accelerating at 10 rad/s² through 5 rad/s with motor torque −0.05 N m:
        let (a, v, tm) = (10.0, 5.0, -0.05);
        let t_o = w.inertia_kg_m2() * a
            + w.viscous_nm_s_per_rad * v
            + w.coulomb_dynamic_nm
            + w.gravity_torque_nm()
            - tm;
        let m = Measurement {
            theta_rad: 0.0,
            omega_rad_s: v,
            accel_rad_s2: a,
            motor_torque_nm: tm,
            direction: 1.0,
            at_rest: false,
        };
        assert!((d.detect(&m) - t_o).abs() < 1e-15);
    }

    #[test]
    fn hat_error_names_are_checked() {
        let mut e = HatErrors::default();
        assert!(e.set("J", 0.05).is_ok());
        assert!(e.set("X", 0.05).unwrap_err().to_string().contains("J, Fb"));
        assert!(e.set("Fb", 0.9).unwrap_err().to_string().contains("Fb"));
        assert_eq!(e.viscous, 0.0);
        assert_eq!(e.inertia, 0.05);
    }
}
