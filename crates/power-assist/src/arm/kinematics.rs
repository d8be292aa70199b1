//! The arm's kinematics: link points, Jacobians, and external forces through Jᵀ F.

// Index loops mirror the equations' subscripts i, j, k, l; iterators would hide them.
#![allow(clippy::needless_range_loop)]

use nalgebra::{SMatrix, Vector2};

use super::recursive::Directions;
use super::{u_perp, Arm, JointVector, MAX_LINKS};

impl Arm {
    /// Absolute link angles φ_j = Σ_{i≤j} θ_i.
    pub(super) fn absolute(&self, q: &JointVector) -> [f64; MAX_LINKS] {
        let mut phi = [0.0; MAX_LINKS];
        let mut acc = 0.0;
        for j in 0..self.n {
            acc += q[j];
            phi[j] = acc;
        }
        phi
    }

    /// Position of the point `s` metres along link `l` (0-based) from its joint.
    pub fn point(&self, q: &JointVector, l: usize, s: f64) -> Vector2<f64> {
        self.point_along(&self.directions(q), l, s)
    }

    /// [`Arm::point`] with the links' directions u(φ_j) given (the plant keeps its state's).
    pub(crate) fn point_along(&self, u: &Directions, l: usize, s: f64) -> Vector2<f64> {
        let mut p = Vector2::zeros();
        for j in 0..l {
            p += self.params.links[j].length_m * u[j];
        }
        p + s * u[l]
    }

    /// Joint positions from the base to the tip (n + 1 points).
    pub fn joint_positions(&self, q: &JointVector) -> Vec<Vector2<f64>> {
        self.joint_positions_along(&self.directions(q))
    }

    /// [`Arm::joint_positions`] with the links' directions given.
    pub(crate) fn joint_positions_along(&self, u: &Directions) -> Vec<Vector2<f64>> {
        let mut out = vec![Vector2::zeros()];
        let mut p = Vector2::zeros();
        for j in 0..self.n {
            p += self.params.links[j].length_m * u[j];
            out.push(p);
        }
        out
    }

    /// The tip (end of the last link).
    pub fn tip(&self, q: &JointVector) -> Vector2<f64> {
        self.point(q, self.n - 1, self.params.links[self.n - 1].length_m)
    }

    /// Perpendicular unit vectors u⊥(φ_j) of every link.
    pub(super) fn perps(&self, phi: &[f64; MAX_LINKS]) -> [Vector2<f64>; MAX_LINKS] {
        let mut out = [Vector2::zeros(); MAX_LINKS];
        for j in 0..self.n {
            out[j] = u_perp(phi[j]);
        }
        out
    }

    /// Jacobian column i of the point `s` along link l, ∂p/∂θ_i (zero for i > l), from the
    /// links' perpendiculars u⊥(φ_j).
    pub(super) fn jacobian_cols_from(
        &self,
        perp: &[Vector2<f64>; MAX_LINKS],
        l: usize,
        s: f64,
    ) -> [Vector2<f64>; MAX_LINKS] {
        let mut cols = [Vector2::zeros(); MAX_LINKS];
        // a_i = Σ_{j=i..l} r_j u⊥(φ_j), r_j = L_j (j < l), s (j = l); accumulated from the tip.
        let mut acc = s * perp[l];
        cols[l] = acc;
        for i in (0..l).rev() {
            acc += self.params.links[i].length_m * perp[i];
            cols[i] = acc;
        }
        cols
    }

    /// The 2 × n Jacobian of the point `s` along link `l` (padded to 6 columns).
    pub fn point_jacobian(&self, q: &JointVector, l: usize, s: f64) -> SMatrix<f64, 2, MAX_LINKS> {
        self.point_jacobian_along(&self.directions(q), l, s)
    }

    /// [`Arm::point_jacobian`] with the links' directions given: u⊥(φ) = (−sin φ, cos φ)
    /// is u(φ) turned by 90°, exactly.
    pub(crate) fn point_jacobian_along(
        &self,
        u: &Directions,
        l: usize,
        s: f64,
    ) -> SMatrix<f64, 2, MAX_LINKS> {
        let perp = u.map(|d| Vector2::new(-d.y, d.x));
        let cols = self.jacobian_cols_from(&perp, l, s);
        let mut j = SMatrix::<f64, 2, MAX_LINKS>::zeros();
        for (i, c) in cols.iter().enumerate().take(self.n) {
            j.set_column(i, c);
        }
        j
    }

    /// The tip's Jacobian.
    pub fn tip_jacobian(&self, q: &JointVector) -> SMatrix<f64, 2, MAX_LINKS> {
        self.point_jacobian(q, self.n - 1, self.params.links[self.n - 1].length_m)
    }

    /// Joint torques of a force `force_n` applied at the point `s` along link `l`: Jᵀ F.
    pub fn external_torques(
        &self,
        q: &JointVector,
        l: usize,
        s: f64,
        force_n: Vector2<f64>,
    ) -> JointVector {
        self.external_torques_along(&self.directions(q), l, s, force_n)
    }

    /// [`Arm::external_torques`] with the links' directions given.
    pub(crate) fn external_torques_along(
        &self,
        u: &Directions,
        l: usize,
        s: f64,
        force_n: Vector2<f64>,
    ) -> JointVector {
        self.point_jacobian_along(u, l, s).transpose() * force_n
    }
}
