//! The model's calibration: J and F_b from Fig. 7(a), read through the model's own sensor
//! chain.
//!
//! Eqs. (24) and (25) give J = m g r / 61 and F_b = m g r / 28 for a rig whose motor supplies
//! exactly γF̂_c. The model's D/A cannot: it puts γF̂_c on its nearest level, 0.22 LSB
//! (0.12 mN m) above it at the nominal offset, so a rig calibrated by the closed forms reads
//! 61.8 rad/s² and 28.3 rad/s in its own Fig. 7(a) record. [`calibrate`] solves instead for
//! the J and F_b whose simulated Fig. 7(a) record, read as the paper read its figure, gives 61
//! and 28: a fixed-point iteration J ← J · rate/61, F_b ← F_b · θ̇(∞)/28 from the closed
//! forms (the rate is m g r / J and the velocity m g r / F_b up to the D/A's constant
//! rounding, so each factor corrects its own parameter), stopped once both readings are within
//! the record's resolution ([`RATE_TOLERANCE_RAD_S2`], [`VELOCITY_TOLERANCE_RAD_S`]).
//!
//! [`ROTOR_INERTIA_KG_M2`] and [`VISCOUS_NM_S_PER_RAD`] are that solve's result with the
//! default sensors (D/A offset 0), written down so that every run does not redo it; a test
//! solves again and requires the same numbers. A D/A band is taken with the calibration redone
//! at each offset ([`crate::experiments::Scenario::recalibrated`]), so it is an uncertainty of
//! the calibrated model, not a range of differently calibrated rigs.

use crate::closed_loop::LoopParams;
use crate::error::ParamError;
use crate::experiments::{self as ex, Scenario};
use crate::paper;
use crate::plant::WinchParams;
use crate::sensors::SensorParams;

/// Rotor and drum inertia of the calibrated model (kg m²): [`calibrate`] with the default
/// sensors. The total step-test inertia, with M and m at the drum, is 1.627177e-4 kg m²,
/// 1.18 % above the closed form's m g r / 61 = 1.608197e-4.
pub const ROTOR_INERTIA_KG_M2: f64 = 5.271772042688322e-5;

/// Viscous coefficient F_b of the calibrated model (N m s/rad): [`calibrate`] with the default
/// sensors, 1.19 % above the closed form's m g r / 28 = 3.503571e-4.
pub const VISCOUS_NM_S_PER_RAD: f64 = 3.54512482429298e-4;

/// The rate is read as θ̇(∞)/t₆₃ with t₆₃ on the 0.26 ms sample grid: one sample of t₆₃
/// (about 0.46 s) moves the reading by 61 · 0.26/460 = 0.034 rad/s², so the solve cannot get
/// closer than that; it stops within 0.05.
pub const RATE_TOLERANCE_RAD_S2: f64 = 0.05;

/// The final velocity is a 0.5 s mean of the velocity A/D, whose step is 132/4096 =
/// 0.032 rad/s; the solve stops within a third of one step.
pub const VELOCITY_TOLERANCE_RAD_S: f64 = 0.01;

/// The fixed point lands inside both tolerances in 1-3 steps from the closed forms; more than
/// this means the chain has changed so much that Fig. 7(a) no longer calibrates it.
pub const MAX_ITERATIONS: usize = 10;

/// The result of [`calibrate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Calibration {
    /// Rotor and drum inertia (the total less (M + m) r²).
    pub rotor_inertia_kg_m2: f64,
    /// Viscous coefficient F_b.
    pub viscous_nm_s_per_rad: f64,
    /// The model's Fig. 7(a) initial rate with these values.
    pub initial_rate_rad_s2: f64,
    /// The model's Fig. 7(a) final velocity with these values.
    pub final_velocity_rad_s: f64,
    /// Fixed-point steps taken.
    pub iterations: usize,
}

impl Calibration {
    /// These values put into a rig (its weights and friction kept).
    pub fn apply(&self, winch: &mut WinchParams) {
        winch.rotor_inertia_kg_m2 = self.rotor_inertia_kg_m2;
        winch.viscous_nm_s_per_rad = self.viscous_nm_s_per_rad;
    }
}

/// Solves for J and F_b so that the model's own Fig. 7(a) record, through these sensors (their
/// D/A offset included), reads the paper's 61 rad/s² and 28 rad/s (see the module's doc).
/// Fails by name if the readings do not land within the tolerances in [`MAX_ITERATIONS`].
pub fn calibrate(sensors: &SensorParams) -> Result<Calibration, ParamError> {
    let mut sc: Scenario = ex::fig7('a').expect("the registry has Fig. 7(a)");
    sc.params = LoopParams {
        sensors: *sensors,
        winch: WinchParams {
            aux_mass_kg: paper::AUX_MASS_KG,
            ..WinchParams::closed_form()
        },
        ..sc.params
    };
    let w = sc.params.winch;
    let weights = (w.main_mass_kg + w.aux_mass_kg) * w.drum_radius_m * w.drum_radius_m;
    let (mut total, mut viscous) = (w.inertia_kg_m2(), w.viscous_nm_s_per_rad);
    for iterations in 0..=MAX_ITERATIONS {
        sc.params.winch.rotor_inertia_kg_m2 = total - weights;
        sc.params.winch.viscous_nm_s_per_rad = viscous;
        let record = sc.run()?;
        let rate = ex::first_order_initial_rate(&record).unwrap_or(f64::NAN);
        let velocity = ex::final_velocity(&record, 0.5);
        if (rate - paper::FIG7A_INITIAL_RATE_RAD_S2).abs() <= RATE_TOLERANCE_RAD_S2
            && (velocity - paper::FIG7A_FINAL_VELOCITY_RAD_S).abs() <= VELOCITY_TOLERANCE_RAD_S
        {
            return Ok(Calibration {
                rotor_inertia_kg_m2: total - weights,
                viscous_nm_s_per_rad: viscous,
                initial_rate_rad_s2: rate,
                final_velocity_rad_s: velocity,
                iterations,
            });
        }
        if !(rate > 0.0 && velocity > 0.0) {
            break;
        }
        total *= rate / paper::FIG7A_INITIAL_RATE_RAD_S2;
        viscous *= velocity / paper::FIG7A_FINAL_VELOCITY_RAD_S;
    }
    Err(ParamError::Inconsistent {
        rule: "Fig. 7(a) must calibrate J and F_b (its record does not read 61 rad/s^2 and 28 rad/s within 10 steps)",
    })
}

/// The calibration through each of [`ex::BAND_OFFSETS_LSB`] of these sensors' D/A: what a
/// quantisation band's runs are calibrated with.
pub fn band_calibrations(sensors: &SensorParams) -> Result<Vec<(f64, Calibration)>, ParamError> {
    ex::BAND_OFFSETS_LSB
        .iter()
        .map(|&offset| {
            let at = SensorParams {
                dac_offset_lsb: offset,
                ..*sensors
            };
            Ok((offset, calibrate(&at)?))
        })
        .collect()
}
