//! A steady-state Kalman filter on (θ, θ̇, T_o), the manual torque a random walk.

use nalgebra::{DMatrix, Matrix2, Matrix2x3, Matrix3, Matrix3x2, Vector2, Vector3};

use super::{model_torque_nm, Signals};
use crate::detector::{Identified, TorqueSource};
use crate::error::ParamError;
use crate::params;
use crate::sensors::{Converter, SensorParams, CURRENT_AD_RANGE};
use crate::shared::math::expm;

/// The filter's encoder noise: the model's encoder is exact, but the filter is designed for a
/// real one, a 2^16-count encoder (hardware assumption), whose rounding has σ = LSB/√12 =
/// 2π/65536/√12 = 2.77e-5 rad.
pub const ENCODER_SIGMA_RAD: f64 = std::f64::consts::TAU / 65536.0 / 3.464_101_615_137_754_6;

/// Least velocity noise the filter assumes (0.001 rad/s, a thirtieth of the A/D's step): with
/// ideal sensors the tacho is exact, and a zero would make the gain infinite.
pub const MIN_VELOCITY_SIGMA_RAD_S: f64 = 1.0e-3;

/// Least noise the filter assumes on T̂_m (1e-5 N m, a thousandth of the auxiliary weight's
/// torque): with V_in or ideal sensors T̂_m carries none.
pub const MIN_TORQUE_SIGMA_NM: f64 = 1.0e-5;

/// Most Riccati iterations before the design gives up.
const MAX_ITERATIONS: usize = 200_000;

/// The filter's model, noise levels and steady-state solution.
///
/// Model, eq. (1) with T_o a state: θ̇ = ω; Ĵω̇ = −F̂_bω + u + T_o; Ṫ_o = w, with the known
/// input u = T̂_m − F̂_c sgn θ̇ − ĝ (no Coulomb term inside the rest band) held over each
/// period, w white of density q² (q = [`params::KALMAN_DRIFT`]), and the noise of T̂_m
/// entering through u. Measured:
/// θ (encoder, [`ENCODER_SIGMA_RAD`]) and θ̇ (tacho through the A/D: its LSB/√12 and its
/// electrical noise). Discretised exactly (Van Loan); the gain is the Riccati equation's
/// fixed point.
#[derive(Debug, Clone, PartialEq)]
pub struct KalmanDesign {
    /// Φ = e^(A T).
    pub transition: Matrix3<f64>,
    /// The input's column, ∫ e^(A τ) dτ B.
    pub input: Vector3<f64>,
    /// H: θ and θ̇ are measured.
    pub observation: Matrix2x3<f64>,
    /// Q: the random walk's and T̂_m's noise per period.
    pub process_noise: Matrix3<f64>,
    /// R: encoder and tacho noise.
    pub measurement_noise: Matrix2<f64>,
    /// P, the predicted error covariance at the Riccati equation's fixed point.
    pub prior_covariance: Matrix3<f64>,
    /// K = P Hᵀ (H P Hᵀ + R)⁻¹.
    pub gain: Matrix3x2<f64>,
    /// The velocity noise assumed (σ, rad/s).
    pub velocity_sigma_rad_s: f64,
    /// The T̂_m noise assumed (σ, N m).
    pub torque_sigma_nm: f64,
    /// Riccati iterations taken.
    pub iterations: usize,
}

impl KalmanDesign {
    /// Designs the filter for a loop's hats and sensors, `drift_nm_per_sqrt_s` the random
    /// walk's rate ([`params::KALMAN_DRIFT`]).
    pub fn new(
        hats: &Identified,
        sensors: &SensorParams,
        source: TorqueSource,
        drift_nm_per_sqrt_s: f64,
    ) -> Result<Self, ParamError> {
        params::KALMAN_DRIFT.check(drift_nm_per_sqrt_s)?;
        let (velocity_sigma_rad_s, torque_sigma_nm) = noise_levels(hats, sensors, source);
        let t = sensors.control_period_s;
        let j = hats.inertia_kg_m2;
        let mut a = DMatrix::<f64>::zeros(3, 3);
        a[(0, 1)] = 1.0;
        a[(1, 1)] = -hats.viscous_nm_s_per_rad / j;
        a[(1, 2)] = 1.0 / j;
        // Van Loan: e^([−A, G q² Gᵀ; 0, Aᵀ] T) holds Φ and Q_walk; a fourth column gives ∫e^(Aτ)B.
        let mut m = DMatrix::<f64>::zeros(6, 6);
        m.view_mut((0, 0), (3, 3)).copy_from(&(-&a * t));
        m.view_mut((3, 3), (3, 3)).copy_from(&(a.transpose() * t));
        m[(2, 5)] = drift_nm_per_sqrt_s.powi(2) * t;
        let f = expm(&m);
        let phi_t = f.view((3, 3), (3, 3)).clone_owned();
        let walk = phi_t.transpose() * f.view((0, 3), (3, 3));
        let mut aug = DMatrix::<f64>::zeros(4, 4);
        aug.view_mut((0, 0), (3, 3)).copy_from(&(&a * t));
        aug[(1, 3)] = t / j;
        let e = expm(&aug);
        let transition = Matrix3::from_fn(|r, c| e[(r, c)]);
        let input = Vector3::from_fn(|r, _| e[(r, 3)]);
        let walk = Matrix3::from_fn(|r, c| 0.5 * (walk[(r, c)] + walk[(c, r)]));
        let process_noise = walk + input * input.transpose() * torque_sigma_nm.powi(2);
        let observation = Matrix2x3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        let measurement_noise = Matrix2::from_diagonal(&Vector2::new(
            ENCODER_SIGMA_RAD.powi(2),
            velocity_sigma_rad_s.powi(2),
        ));
        let mut d = Self {
            transition,
            input,
            observation,
            process_noise,
            measurement_noise,
            prior_covariance: process_noise,
            gain: Matrix3x2::zeros(),
            velocity_sigma_rad_s,
            torque_sigma_nm,
            iterations: 0,
        };
        d.solve_riccati()?;
        Ok(d)
    }

    /// One step of the Riccati recursion for the predicted covariance:
    /// P ← Φ P Φᵀ + Q − Φ P Hᵀ (H P Hᵀ + R)⁻¹ H P Φᵀ. `None` if H P Hᵀ + R is singular.
    pub fn riccati_step(&self, p: &Matrix3<f64>) -> Option<Matrix3<f64>> {
        let (phi, h) = (&self.transition, &self.observation);
        let s = h * p * h.transpose() + self.measurement_noise;
        let s_inv = s.try_inverse()?;
        let next = phi * p * phi.transpose() + self.process_noise
            - phi * p * h.transpose() * s_inv * h * p * phi.transpose();
        Some(0.5 * (next + next.transpose()))
    }

    /// How far the design's P is from solving the Riccati equation, relative to ‖P‖.
    pub fn riccati_residual(&self) -> f64 {
        let p = &self.prior_covariance;
        self.riccati_step(p)
            .map_or(f64::INFINITY, |next| (next - p).norm() / p.norm())
    }

    /// Iterates the recursion to its fixed point, then sets the gain.
    fn solve_riccati(&mut self) -> Result<(), ParamError> {
        let refused = ParamError::Inconsistent {
            rule: "the Kalman filter's Riccati equation has no solution for these noise levels",
        };
        let mut p = self.prior_covariance;
        for k in 1..=MAX_ITERATIONS {
            let next = self.riccati_step(&p).ok_or(refused.clone())?;
            let change = (next - p).norm();
            p = next;
            if change <= 1e-13 * p.norm() {
                self.iterations = k;
                let h = &self.observation;
                let s = h * p * h.transpose() + self.measurement_noise;
                let s_inv = s.try_inverse().ok_or(refused)?;
                self.prior_covariance = p;
                self.gain = p * h.transpose() * s_inv;
                return Ok(());
            }
        }
        Err(refused)
    }
}

/// The velocity and T̂_m noise of a sensor chain (σ), with the filter's floors.
fn noise_levels(hats: &Identified, s: &SensorParams, source: TorqueSource) -> (f64, f64) {
    if s.ideal {
        return (MIN_VELOCITY_SIGMA_RAD_S, MIN_TORQUE_SIGMA_NM);
    }
    let rounding = |limit: f64| Converter::new(limit, s.converter_bits).lsb().powi(2) / 12.0;
    let velocity = (rounding(s.velocity_limit_rad_s) + s.velocity_noise_rad_s.powi(2)).sqrt();
    let torque = match source {
        // The monitor: switching noise, the PWM ripple seen at random phases (a sine's mean
        // square is half its peak squared) and the converter's rounding.
        TorqueSource::Current => {
            hats.torque_constant_nm_per_a
                * (s.current_noise_a.powi(2)
                    + 0.5 * s.pwm_ripple_a.powi(2)
                    + rounding(s.current_limit_a * CURRENT_AD_RANGE))
                .sqrt()
        }
        // V_in is the computer's own number: exact.
        TorqueSource::Voltage => 0.0,
    };
    (
        velocity.max(MIN_VELOCITY_SIGMA_RAD_S),
        torque.max(MIN_TORQUE_SIGMA_NM),
    )
}

/// The steady-state Kalman filter: x⁻ = Φx + Γu, x = x⁻ + K(y − Hx⁻), T̂_o = x₃.
#[derive(Debug, Clone, PartialEq)]
pub struct Kalman {
    design: KalmanDesign,
    hats: Identified,
    x: Option<Vector3<f64>>,
}

impl Kalman {
    /// The filter of a design, with the hats it was designed for.
    pub fn new(design: KalmanDesign, hats: Identified) -> Self {
        Self {
            design,
            hats,
            x: None,
        }
    }

    /// The design.
    pub fn design(&self) -> &KalmanDesign {
        &self.design
    }

    /// One sample. The first after a reset starts at the measured θ, θ̇ and T̂_o = 0.
    pub fn step(&mut self, s: &Signals) -> f64 {
        let y = Vector2::new(s.theta_rad, s.omega_rad_s);
        let Some(x) = self.x else {
            self.x = Some(Vector3::new(y.x, y.y, 0.0));
            return 0.0;
        };
        // u = T̂_m − n̂ without its viscous term, which is in the model's A.
        let u = s.motor_torque_nm - model_torque_nm(&self.hats, 0.0, s.coulomb_direction);
        let d = &self.design;
        let prior = d.transition * x + d.input * u;
        let next = prior + d.gain * (y - d.observation * prior);
        self.x = Some(next);
        next.z
    }

    /// Forgets the state.
    pub fn reset(&mut self) {
        self.x = None;
    }
}
