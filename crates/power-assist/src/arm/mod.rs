//! The n-link planar direct-drive arm of Sec. 2.2 and 3.2 in a vertical plane: its inertia
//! matrix J_ij(θ), coupling coefficients D_ijk(θ) and gravity g_i(θ) of eqs. (6) and (19),
//! inverse and forward dynamics, per-joint friction with stick, external forces through the
//! Jacobian transpose, and the apparent mass at the tip.
//!
//! Conventions (also those of `power-assist inverse-dynamics`): joint i's angle is relative to
//! link i−1; θ = 0 points along +x; gravity acts along −y; angles in rad, SI units; positive
//! torques turn counter-clockwise. Matrices are fixed 6 × 6 (the supported maximum); joints
//! beyond n are padded with an identity so that the same small solvers serve every n. The
//! plant and the loop run the recursive algorithms of `recursive` (Newton-Euler, composite
//! rigid body), whose loops run over the n links only; the Christoffel form of `dynamics`
//! gives the individual terms of eq. (19) to the page, the CLI and the tests.

// Index loops mirror the equations' subscripts i, j, k, l; iterators would hide them.
#![allow(clippy::needless_range_loop)]

mod apparent;
pub mod closed_loop;
mod dynamics;
mod kinematics;
mod plant;
mod recursive;

pub use apparent::{ApparentMass, SINGULAR_CONDITION};
pub use dynamics::{Dynamics, Factor};
pub use plant::{ArmInput, ArmPlant, ArmState};
pub use recursive::MassScales;

use nalgebra::{SMatrix, SVector, Vector2};

use crate::error::{check_positive, check_range, ParamError};

/// Most links supported.
pub const MAX_LINKS: usize = 6;
/// A joint-space matrix (padded to [`MAX_LINKS`]).
pub type JointMatrix = SMatrix<f64, MAX_LINKS, MAX_LINKS>;
/// A joint-space vector (padded to [`MAX_LINKS`], zero beyond n).
pub type JointVector = SVector<f64, MAX_LINKS>;

/// One link and its joint (the joint at the link's base).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Link {
    /// Length from this joint to the next.
    pub length_m: f64,
    /// Mass.
    pub mass_kg: f64,
    /// Centre of mass, measured from the joint along the link (0 to length).
    pub com_m: f64,
    /// Inertia about the centre of mass, perpendicular to the plane.
    pub inertia_kg_m2: f64,
    /// Joint viscous friction F_bi.
    pub viscous_nm_s_per_rad: f64,
    /// Joint dynamic Coulomb friction F_ci.
    pub coulomb_nm: f64,
    /// Joint static friction; default 1.2 × `coulomb_nm`, as the winch (a stated assumption).
    #[cfg_attr(feature = "serde", serde(default))]
    pub static_coulomb_nm: Option<f64>,
    /// Motor torque constant; default 2.0 N m/A (a direct-drive motor sized for the arm).
    #[cfg_attr(feature = "serde", serde(default = "default_kt"))]
    pub torque_constant_nm_per_a: f64,
    /// Servo amplifier current limit; default 10 A.
    #[cfg_attr(feature = "serde", serde(default = "default_current"))]
    pub current_limit_a: f64,
}

#[cfg(feature = "serde")]
fn default_kt() -> f64 {
    DEFAULT_TORQUE_CONSTANT_NM_PER_A
}
#[cfg(feature = "serde")]
fn default_current() -> f64 {
    DEFAULT_CURRENT_LIMIT_A
}

/// Default motor torque constant of an arm joint.
pub const DEFAULT_TORQUE_CONSTANT_NM_PER_A: f64 = 2.0;
/// Default current limit of an arm joint.
pub const DEFAULT_CURRENT_LIMIT_A: f64 = 10.0;

impl Link {
    /// Static friction level (the default when not given).
    pub fn static_friction_nm(&self) -> f64 {
        self.static_coulomb_nm.unwrap_or(1.2 * self.coulomb_nm)
    }

    fn validate(&self) -> Result<(), ParamError> {
        check_range("length_m", self.length_m, 1e-3, 10.0)?;
        check_positive("length_m", self.length_m)?;
        check_positive("mass_kg", self.mass_kg)?;
        check_range("mass_kg", self.mass_kg, 0.0, 1000.0)?;
        check_range("com_m", self.com_m, 0.0, self.length_m)?;
        check_range("inertia_kg_m2", self.inertia_kg_m2, 0.0, 1000.0)?;
        check_range(
            "viscous_nm_s_per_rad",
            self.viscous_nm_s_per_rad,
            0.0,
            100.0,
        )?;
        check_range("coulomb_nm", self.coulomb_nm, 0.0, 100.0)?;
        if let Some(s) = self.static_coulomb_nm {
            check_range("static_coulomb_nm", s, self.coulomb_nm, 100.0)?;
        }
        check_range(
            "torque_constant_nm_per_a",
            self.torque_constant_nm_per_a,
            1e-3,
            100.0,
        )?;
        check_range("current_limit_a", self.current_limit_a, 1e-3, 1000.0)?;
        Ok(())
    }

    /// The same link with its mass and inertia scaled by `k` (a virtual link of the same
    /// shape and a uniformly scaled density, Sec. 3.2).
    pub fn scaled(&self, k: f64) -> Self {
        Self {
            mass_kg: self.mass_kg * k,
            inertia_kg_m2: self.inertia_kg_m2 * k,
            ..*self
        }
    }
}

/// An arm description: plain data, validated by [`Arm::new`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct ArmParams {
    /// Gravitational acceleration, acting along −y.
    pub gravity_m_s2: f64,
    /// Links from the base outwards.
    pub links: Vec<Link>,
}

impl ArmParams {
    /// Validates every link, naming the link (from 1) and the field.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_range("gravity_m_s2", self.gravity_m_s2, 0.0, 100.0)?;
        if self.links.is_empty() || self.links.len() > MAX_LINKS {
            return Err(ParamError::OutOfRange {
                name: "number of links",
                min: 1.0,
                max: MAX_LINKS as f64,
                got: self.links.len() as f64,
            });
        }
        for (i, l) in self.links.iter().enumerate() {
            l.validate().map_err(|e| ParamError::Link {
                link: i + 1,
                error: Box::new(e),
            })?;
        }
        Ok(())
    }

    /// The page's 2-link arm (also shipped as `arms/two-link.json`): hypothetical
    /// direct-drive links of aluminium tube, 0.4 m / 2 kg and 0.3 m / 1 kg, uniform
    /// (I = m L²/12), with the winch's friction scaled to a larger motor.
    pub fn two_link() -> Self {
        let link = |l: f64, m: f64, fb: f64, fc: f64| Link {
            length_m: l,
            mass_kg: m,
            com_m: 0.5 * l,
            inertia_kg_m2: m * l * l / 12.0,
            viscous_nm_s_per_rad: fb,
            coulomb_nm: fc,
            static_coulomb_nm: None,
            torque_constant_nm_per_a: DEFAULT_TORQUE_CONSTANT_NM_PER_A,
            current_limit_a: DEFAULT_CURRENT_LIMIT_A,
        };
        Self {
            gravity_m_s2: crate::paper::STANDARD_GRAVITY_M_S2,
            links: vec![link(0.4, 2.0, 0.02, 0.05), link(0.3, 1.0, 0.01, 0.03)],
        }
    }
}

/// An arm: validated parameters and the kinematics and dynamics they imply.
#[derive(Debug, Clone, PartialEq)]
pub struct Arm {
    params: ArmParams,
    n: usize,
}

/// The unit vector perpendicular to a link at angle φ.
pub(crate) fn u_perp(phi: f64) -> Vector2<f64> {
    Vector2::new(-phi.sin(), phi.cos())
}

impl Arm {
    /// Validates `params`.
    pub fn new(params: ArmParams) -> Result<Self, ParamError> {
        params.validate()?;
        let n = params.links.len();
        Ok(Self { params, n })
    }

    /// Number of joints.
    pub fn joints(&self) -> usize {
        self.n
    }

    /// The description.
    pub fn params(&self) -> &ArmParams {
        &self.params
    }

    /// The same arm with link l's mass and inertia scaled by `k[l]` (eqs. 18-20's virtual arm).
    pub fn with_scaled_links(&self, k: &[f64]) -> Self {
        let mut p = self.params.clone();
        for (l, link) in p.links.iter_mut().enumerate() {
            *link = link.scaled(k.get(l).copied().unwrap_or(1.0));
        }
        Self {
            params: p,
            n: self.n,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mass_matrix_is_symmetric_positive_definite() {
        let arm = Arm::new(ArmParams::two_link()).unwrap();
        let q = JointVector::from_row_slice(&[0.3, -1.1, 0.0, 0.0, 0.0, 0.0]);
        let m = arm.dynamics(&q, &JointVector::zeros()).mass_matrix;
        assert!((m - m.transpose()).abs().max() < 1e-15);
        assert!(m.cholesky().is_some());
    }

    /// The points, Jacobians and load torques the loop takes from the plant's kept directions
    /// are, to the bit, those of the angles' own sines and cosines: p = Σ L_j u(φ_j) + s u(φ_l)
    /// and ∂p/∂θ_i = Σ_{j ≥ i} r_j u⊥(φ_j), with u⊥(φ) = (−sin φ, cos φ).
    #[test]
    fn kinematics_from_the_kept_directions_are_the_angles_own() {
        let mut p = ArmParams::two_link();
        p.links.push(p.links[1]);
        let arm = Arm::new(p).unwrap();
        for k in 0..50 {
            let x = f64::from(k);
            let q = JointVector::from_row_slice(&[
                0.7 * x,
                -1.3 + 0.11 * x,
                2.9 - 0.4 * x,
                0.0,
                0.0,
                0.0,
            ]);
            let phi = arm.absolute(&q);
            let u = arm.directions(&q);
            for l in 0..3 {
                let s = 0.1 + 0.01 * x;
                let mut direct = Vector2::zeros();
                for j in 0..l {
                    direct +=
                        arm.params.links[j].length_m * Vector2::new(phi[j].cos(), phi[j].sin());
                }
                direct += s * Vector2::new(phi[l].cos(), phi[l].sin());
                assert_eq!(arm.point_along(&u, l, s), direct, "q {q:?} link {l}");
                let cols = arm.jacobian_cols_from(&arm.perps(&phi), l, s);
                let j = arm.point_jacobian_along(&u, l, s);
                for i in 0..3 {
                    assert_eq!(
                        j.column(i).into_owned(),
                        cols[i],
                        "q {q:?} link {l} column {i}"
                    );
                }
                let f = Vector2::new(3.0 - x, 0.5 * x);
                assert_eq!(
                    arm.external_torques_along(&u, l, s, f),
                    arm.external_torques(&q, l, s, f)
                );
            }
            assert_eq!(arm.joint_positions_along(&u), arm.joint_positions(&q));
        }
    }

    #[test]
    fn bad_links_are_named() {
        let mut p = ArmParams::two_link();
        p.links[1].mass_kg = -1.0;
        assert_eq!(
            Arm::new(p).unwrap_err().to_string(),
            "link 2: mass_kg must be > 0, got -1"
        );
        let mut p = ArmParams::two_link();
        p.links[0].com_m = 0.9;
        assert_eq!(
            Arm::new(p).unwrap_err().to_string(),
            "link 1: com_m must be in [0, 0.4], got 0.9"
        );
        let p = ArmParams {
            links: vec![],
            ..ArmParams::two_link()
        };
        assert!(Arm::new(p)
            .unwrap_err()
            .to_string()
            .starts_with("number of links must be in [1, 6]"));
    }
}
