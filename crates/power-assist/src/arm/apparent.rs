//! The apparent mass at the arm's tip, (J M⁻¹ Jᵀ)⁻¹, as an ellipse or singular.

use nalgebra::Matrix2;

use super::dynamics::solve_many;
use super::{Arm, JointMatrix, JointVector};

impl Arm {
    /// Apparent mass at the tip, (J M⁻¹ Jᵀ)⁻¹ for this inertia matrix, as an ellipse.
    pub fn apparent_mass(&self, q: &JointVector, mass_matrix: &JointMatrix) -> ApparentMass {
        let j = self.tip_jacobian(q);
        let minv_jt = solve_many(mass_matrix, &j.transpose());
        let mobility: Matrix2<f64> = j * minv_jt;
        ApparentMass::from_mobility(&mobility)
    }
}

/// The apparent mass at a point: an ellipse, or singular where the arm cannot move the point
/// in some direction (a stretched or folded arm, or a single link).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ApparentMass {
    /// Principal masses (kg, largest first) and the angle of the first axis (rad from +x).
    Ellipse {
        /// Apparent mass along the major axis.
        major_kg: f64,
        /// Apparent mass along the minor axis.
        minor_kg: f64,
        /// Direction of the major axis.
        angle_rad: f64,
    },
    /// The mobility matrix is rank-deficient: the mass along one direction is unbounded.
    Singular,
}

/// Condition limit beyond which the apparent mass is reported singular.
pub const SINGULAR_CONDITION: f64 = 1e6;

impl ApparentMass {
    fn from_mobility(w: &Matrix2<f64>) -> Self {
        // Symmetric 2 × 2 eigen-decomposition in closed form.
        let (a, b, d) = (w[(0, 0)], 0.5 * (w[(0, 1)] + w[(1, 0)]), w[(1, 1)]);
        let mean = 0.5 * (a + d);
        let r = (0.25 * (a - d) * (a - d) + b * b).sqrt();
        let (hi, lo) = (mean + r, mean - r);
        if !(hi.is_finite() && lo.is_finite()) || hi <= 0.0 || lo <= hi / SINGULAR_CONDITION {
            return Self::Singular;
        }
        // The smallest mobility is the largest mass; its eigenvector is the major axis.
        let angle = 0.5 * (2.0 * b).atan2(a - d) + std::f64::consts::FRAC_PI_2;
        Self::Ellipse {
            major_kg: 1.0 / lo,
            minor_kg: 1.0 / hi,
            angle_rad: angle,
        }
    }
}
