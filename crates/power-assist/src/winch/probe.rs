//! The wires of the loop's block diagram (Fig. 5, and Figs. 3, 4 for the gain laws), each a
//! signal a probe can show: read from the recorded [`Sample`], never recomputed elsewhere. A
//! wire that is a field of the sample is that field; a wire inside the detector or the law
//! (the model's share of eq. 5, a term of eq. 16) is the same expression the controller
//! evaluated, of the sample's filtered signals and the hats ([`Sample::measurement`]).

use crate::assist::{AssistLaw, TorqueCommand};
use crate::detector::{Identified, Measurement};
use crate::winch::closed_loop::Sample;

/// One wire of the block diagram.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Probe {
    /// The hand's true torque at the drum T_o (with the auxiliary weight): [`Sample::manual_torque_nm`].
    Hand,
    /// The motor's true torque K_t I: [`Sample::motor_torque_nm`].
    Motor,
    /// The drum's true velocity θ̇: [`Sample::omega_rad_s`].
    Velocity,
    /// The tacho-generator through its A/D: [`Sample::omega_meas_rad_s`].
    Tacho,
    /// The differentiator through its A/D: [`Sample::accel_meas_rad_s2`].
    Differentiator,
    /// The velocity after the low-pass: [`Sample::omega_filtered_rad_s`].
    VelocityFiltered,
    /// The acceleration after the low-pass: [`Sample::accel_filtered_rad_s2`].
    AccelFiltered,
    /// The motor current I: [`Sample::current_a`].
    Current,
    /// K̂_t times the current monitor's A/D reading, before the low-pass:
    /// [`Sample::motor_torque_reading_nm`].
    TorqueReading,
    /// T̂_m after the low-pass, as the detector subtracts it: [`Sample::measured_motor_torque_nm`].
    MeasuredTorque,
    /// The detector's model, Ĵ θ̈ + F̂_b θ̇ + F̂_c + ĝ (eq. 5 without T̂_m; F̂_c only while moving).
    Model,
    /// The detector's output T̂_o: [`Sample::detected_manual_torque_nm`].
    Detected,
    /// eq. (16)'s inertia term α Ĵ θ̈.
    InertiaTerm,
    /// eq. (16)'s viscous term β F̂_b θ̇.
    ViscousTerm,
    /// eq. (16)'s Coulomb term γ F̂_c.
    CoulombTerm,
    /// What the computer sends through the D/A (every term but gravity's).
    Digital,
    /// The gravity term, an analogue offset at the amplifier's input (δ ĝ, or ĝ).
    GravityOffset,
    /// The whole command, D/A part plus offset, before the amplifier's limit:
    /// [`Sample::command_nm`].
    Command,
}

/// Every probe, in the diagram's order (the hand round the loop to the command).
pub const PROBES: [Probe; 18] = [
    Probe::Hand,
    Probe::Motor,
    Probe::Velocity,
    Probe::Tacho,
    Probe::Differentiator,
    Probe::VelocityFiltered,
    Probe::AccelFiltered,
    Probe::Current,
    Probe::TorqueReading,
    Probe::MeasuredTorque,
    Probe::Model,
    Probe::Detected,
    Probe::InertiaTerm,
    Probe::ViscousTerm,
    Probe::CoulombTerm,
    Probe::Digital,
    Probe::GravityOffset,
    Probe::Command,
];

/// What a probe's number is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A torque at the drum, N·m.
    Torque,
    /// An angular velocity, rad/s.
    Velocity,
    /// An angular acceleration, rad/s².
    Acceleration,
    /// A current, A.
    Current,
}

impl Quantity {
    /// Its SI unit, as a chart's axis writes it.
    pub fn unit(self) -> &'static str {
        match self {
            Self::Torque => "N·m",
            Self::Velocity => "rad/s",
            Self::Acceleration => "rad/s²",
            Self::Current => "A",
        }
    }
}

impl Probe {
    /// Its stable name (the page's `data-probe`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Hand => "hand",
            Self::Motor => "motor",
            Self::Velocity => "velocity",
            Self::Tacho => "tacho",
            Self::Differentiator => "differentiator",
            Self::VelocityFiltered => "velocity-filtered",
            Self::AccelFiltered => "accel-filtered",
            Self::Current => "current",
            Self::TorqueReading => "torque-reading",
            Self::MeasuredTorque => "measured-torque",
            Self::Model => "model",
            Self::Detected => "detected",
            Self::InertiaTerm => "inertia-term",
            Self::ViscousTerm => "viscous-term",
            Self::CoulombTerm => "coulomb-term",
            Self::Digital => "digital",
            Self::GravityOffset => "gravity-offset",
            Self::Command => "command",
        }
    }

    /// The probe of this name; an error naming the valid ones otherwise.
    pub fn parse(name: &str) -> Result<Self, String> {
        PROBES
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = PROBES.iter().map(|p| p.name()).collect();
                format!(
                    "probe must be one of {}, got '{}'",
                    names.join(", "),
                    crate::error::echo(name)
                )
            })
    }

    /// What it measures.
    pub fn quantity(self) -> Quantity {
        match self {
            Self::Velocity | Self::Tacho | Self::VelocityFiltered => Quantity::Velocity,
            Self::Differentiator | Self::AccelFiltered => Quantity::Acceleration,
            Self::Current => Quantity::Current,
            _ => Quantity::Torque,
        }
    }

    /// Whether the wire exists under `law`: eq. (16)'s terms only with eq. (16).
    pub fn applies(self, law: &AssistLaw) -> bool {
        match self {
            Self::InertiaTerm | Self::ViscousTerm | Self::CoulombTerm => {
                matches!(law, AssistLaw::Variable(_))
            }
            _ => true,
        }
    }

    /// Its value in the sample `s` of a loop with hats `h` and law `law` (0 for a term the law
    /// does not have).
    pub fn value(self, s: &Sample, h: &Identified, law: &AssistLaw) -> f64 {
        let m = s.measurement();
        let c = |f: fn(&TorqueCommand) -> f64| {
            f(&law.torque_command(&m, h, s.detected_manual_torque_nm))
        };
        let terms = match law {
            AssistLaw::Variable(g) => g.terms(&m, h),
            _ => [0.0; 3],
        };
        match self {
            Self::Hand => s.manual_torque_nm,
            Self::Motor => s.motor_torque_nm,
            Self::Velocity => s.omega_rad_s,
            Self::Tacho => s.omega_meas_rad_s,
            Self::Differentiator => s.accel_meas_rad_s2,
            Self::VelocityFiltered => s.omega_filtered_rad_s,
            Self::AccelFiltered => s.accel_filtered_rad_s2,
            Self::Current => s.current_a,
            Self::TorqueReading => s.motor_torque_reading_nm,
            Self::MeasuredTorque => s.measured_motor_torque_nm,
            Self::Model => model_share(&m, h),
            Self::Detected => s.detected_manual_torque_nm,
            Self::InertiaTerm => terms[0],
            Self::ViscousTerm => terms[1],
            Self::CoulombTerm => terms[2],
            Self::Digital => c(|t| t.digital_nm),
            Self::GravityOffset => c(|t| t.gravity_offset_nm),
            Self::Command => s.command_nm,
        }
    }
}

/// Eq. (5)'s model, what moving the weight takes by the hats: Ĵ θ̈ + F̂_b θ̇ + ĝ, with F̂_c in
/// the direction of motion while it moves (at rest the detector reads the static band
/// instead, so there T̂_o is not this minus T̂_m).
pub fn model_share(m: &Measurement, h: &Identified) -> f64 {
    let coulomb = if m.at_rest {
        0.0
    } else {
        m.direction * h.coulomb_dynamic_nm
    };
    h.rigid_model_nm(m) + coulomb
}

impl Sample {
    /// What the detector and the law were given at this sample: the encoder's θ, the filtered
    /// θ̇ and θ̈, the filtered T̂_m, the Coulomb direction and the rest flag.
    pub fn measurement(&self) -> Measurement {
        Measurement {
            theta_rad: self.theta_rad,
            omega_rad_s: self.omega_filtered_rad_s,
            accel_rad_s2: self.accel_filtered_rad_s2,
            motor_torque_nm: self.measured_motor_torque_nm,
            direction: self.direction,
            at_rest: self.at_rest,
        }
    }
}
