//! The assist laws of Sec. 3: what motor torque the computer asks for (Figs. 3, 4 and 5).
//!
//! Every law produces a torque command T_cmd; the closed loop turns it into the amplifier
//! input V_in = T_cmd / (K̂_t K̂_a) (eq. 11), so the laws read as the paper's torque equations.

use crate::detector::{Identified, Measurement};
use crate::error::{check_range, ParamError};
use crate::params;

/// The independent compensation gains of eq. (16), with the weak "home" potential of Sec. 3.2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compensation {
    /// Inertia compensation α.
    pub alpha: f64,
    /// Viscous friction compensation β.
    pub beta: f64,
    /// Coulomb friction compensation γ.
    pub gamma: f64,
    /// Gravity compensation δ.
    pub delta: f64,
    /// Stiffness of the weak home potential, 0 for none (Sec. 3.2).
    pub home_stiffness_nm_per_rad: f64,
    /// Angle the home potential pulls towards.
    pub home_theta_rad: f64,
}

impl Compensation {
    /// Gains α, β, γ, δ with no home potential.
    pub fn new(alpha: f64, beta: f64, gamma: f64, delta: f64) -> Self {
        Self {
            alpha,
            beta,
            gamma,
            delta,
            home_stiffness_nm_per_rad: 0.0,
            home_theta_rad: 0.0,
        }
    }

    /// Eq. (16)'s three computed terms, α Ĵ θ̈, β F̂_b θ̇ and γ F̂_c, of measurement `m` with
    /// hats `h` (the law sends their sum, less the home potential, through the D/A; the block
    /// diagram probes each).
    pub fn terms(&self, m: &Measurement, h: &Identified) -> [f64; 3] {
        [
            self.alpha * h.inertia_kg_m2 * m.accel_rad_s2,
            self.beta * h.viscous_nm_s_per_rad * m.omega_rad_s,
            self.gamma * h.coulomb_dynamic_nm * m.direction,
        ]
    }

    /// Validates each gain against its range.
    pub fn validate(&self) -> Result<(), ParamError> {
        params::ALPHA.check(self.alpha)?;
        params::BETA.check(self.beta)?;
        params::GAMMA.check(self.gamma)?;
        params::DELTA.check(self.delta)?;
        params::HOME_STIFFNESS.check(self.home_stiffness_nm_per_rad)?;
        check_range("home_theta_rad", self.home_theta_rad, 0.0, 1.0e4)?;
        Ok(())
    }
}

/// One sample's torque command, as the computer and the analogue offset deliver it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TorqueCommand {
    /// What the computer computes and sends through the D/A converter.
    pub digital_nm: f64,
    /// The gravity term, fed as an analogue offset at the amplifier input (Sec. 4.1: "gravity
    /// compensated by an offset"). Stated assumption: a trimmed offset, continuous (no
    /// quantisation) and without drift over the few seconds of a record.
    pub gravity_offset_nm: f64,
}

impl TorqueCommand {
    /// The whole command, digital plus offset.
    pub fn total_nm(&self) -> f64 {
        self.digital_nm + self.gravity_offset_nm
    }
}

/// Which assist law runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AssistLaw {
    /// No assistance: the motor is unpowered (the weight falls to the floor).
    Off,
    /// Constant gain with current detection, eqs. (7) and (11), Fig. 3.
    GainCurrent {
        /// G.
        gain: f64,
    },
    /// Constant gain without current detection, eq. (13), Fig. 4.
    GainVoltage {
        /// G.
        gain: f64,
    },
    /// Independent compensation of each term, eq. (16), Fig. 5.
    Variable(Compensation),
}

impl AssistLaw {
    /// Validates the law's gains.
    pub fn validate(&self) -> Result<(), ParamError> {
        match self {
            Self::Off => Ok(()),
            Self::GainCurrent { gain } | Self::GainVoltage { gain } => params::GAIN.check(*gain),
            Self::Variable(c) => c.validate(),
        }
    }

    /// The short name used by the CLI and the page.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Off => "off",
            Self::GainCurrent { .. } => "gain-current",
            Self::GainVoltage { .. } => "gain-voltage",
            Self::Variable(_) => "variable",
        }
    }

    /// The torque command for one sample, from the measurement, the hats and the detector's
    /// T̂_o (used only by [`AssistLaw::GainCurrent`]), split into the part the computer sends
    /// through the D/A and the gravity term, which Sec. 4.1 feeds as an analogue offset at the
    /// amplifier input.
    pub fn torque_command(
        &self,
        m: &Measurement,
        h: &Identified,
        detected_nm: f64,
    ) -> TorqueCommand {
        let (digital_nm, gravity_offset_nm) = match *self {
            Self::Off => (0.0, 0.0),
            // Eq. (7): T_m = (G − 1) T̂_o + ĝ(θ)
            Self::GainCurrent { gain } => ((gain - 1.0) * detected_nm, h.gravity_torque_nm),
            // Eq. (13): T_m = (1 − 1/G)(Ĵ θ̈ + F̂_b θ̇ + F̂_c) + ĝ(θ)
            Self::GainVoltage { gain } => (
                (1.0 - 1.0 / gain)
                    * (h.inertia_kg_m2 * m.accel_rad_s2
                        + h.viscous_nm_s_per_rad * m.omega_rad_s
                        + h.coulomb_dynamic_nm * m.direction),
                h.gravity_torque_nm,
            ),
            // Eq. (16): T_m = α Ĵ θ̈ + β F̂_b θ̇ + γ F̂_c + δ ĝ(θ), plus the home potential.
            Self::Variable(c) => {
                let [inertia, viscous, coulomb] = c.terms(m, h);
                (
                    inertia + viscous + coulomb
                        - c.home_stiffness_nm_per_rad * (m.theta_rad - c.home_theta_rad),
                    c.delta * h.gravity_torque_nm,
                )
            }
        };
        TorqueCommand {
            digital_nm,
            gravity_offset_nm,
        }
    }

    /// The home potential's stiffness and angle, where the law has one.
    pub fn home(&self) -> Option<(f64, f64)> {
        match self {
            Self::Variable(c) if c.home_stiffness_nm_per_rad > 0.0 => {
                Some((c.home_stiffness_nm_per_rad, c.home_theta_rad))
            }
            _ => None,
        }
    }

    /// The eq. (16) gains that eq. (13) with gain G equals: α = β = γ = 1 − 1/G, δ = 1.
    pub fn equivalent_compensation(gain: f64) -> Compensation {
        let k = 1.0 - 1.0 / gain;
        Compensation::new(k, k, k, 1.0)
    }
}
