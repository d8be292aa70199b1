//! The arm's dynamics, eqs. (6) and (19): the inertia matrix J_ij(θ), the coupling terms
//! D_ijk(θ) θ̇_j θ̇_k and gravity g_i(θ), inverse and forward dynamics, energies, and the small
//! Cholesky solver on the n × n block.

// Index loops mirror the equations' subscripts i, j, k, l; iterators would hide them.
#![allow(clippy::needless_range_loop)]

use nalgebra::{SMatrix, Vector2};

use super::{Arm, JointMatrix, JointVector, MassScales, MAX_LINKS};

/// The rigid-body terms of eq. (6) at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dynamics {
    /// J_ij(θ), the inertia matrix.
    pub mass_matrix: JointMatrix,
    /// Σ_jk D_ijk θ̇_j θ̇_k, the Coriolis and centrifugal torques.
    pub coriolis: JointVector,
    /// g_i(θ).
    pub gravity: JointVector,
}

impl Arm {
    /// Eq. (19) evaluated: J_ij(θ), Σ D_ijk θ̇_j θ̇_k and g_i(θ), from the Lagrangian of the
    /// links (kinetic energy Σ ½ m v_c² + ½ I ω², potential Σ m g y_c).
    pub fn dynamics(&self, q: &JointVector, qd: &JointVector) -> Dynamics {
        self.dynamics_scaled(q, qd, &MassScales::ONE)
    }

    /// The terms of eq. (19) for an arm of this shape whose link masses (and inertias) are this
    /// arm's scaled per link, as a virtual arm's are (Sec. 3.2, eq. 18): `scales.inertial[l]`
    /// scales link l's part of the inertia and coupling terms, `scales.gravity[l]` its part of
    /// gravity. The Christoffel form, term by term, for the page, the CLI and the tests that
    /// show or check the individual terms; the loop uses the recursive algorithms.
    pub fn dynamics_scaled(
        &self,
        q: &JointVector,
        qd: &JointVector,
        scales: &MassScales,
    ) -> Dynamics {
        let n = self.n;
        let phi = self.absolute(q);
        let g = self.params.gravity_m_s2;
        let mut m = JointMatrix::zeros();
        let mut grav = JointVector::zeros();
        // Christoffel form of the coupling torques, accumulated without storing ∂M/∂θ:
        // c_i = Σ_jk D_ijk θ̇_j θ̇_k = Σ_jk ∂M_ij/∂θ_k θ̇_j θ̇_k − ½ Σ_jk ∂M_jk/∂θ_i θ̇_j θ̇_k,
        // D_ijk = ½(∂M_ij/∂θ_k + ∂M_ik/∂θ_j − ∂M_jk/∂θ_i).
        let mut cor = JointVector::zeros();
        let perp = self.perps(&phi);
        for (l, link) in self.params.links.iter().enumerate() {
            let a = self.jacobian_cols_from(&perp, l, link.com_m);
            // ∂a_i/∂θ_k = −Σ_{j=max(i,k)..l} r_j u(φ_j): the same sums as the Jacobian's
            // columns with u⊥ turned back by 90° (u = (u⊥.y, −u⊥.x)), so a's columns turned.
            let radial = a.map(|c| Vector2::new(c.y, -c.x));
            let (inertial, gravity) = (scales.inertial[l], scales.gravity[l]);
            for i in 0..=l {
                grav[i] += gravity * (link.mass_kg * g * a[i].y);
                for j in 0..=l {
                    // Eq. (19)'s J_ij: Σ_l m_l a_iᵀ a_j + I_l (the angular part is 1 for i, j ≤ l).
                    m[(i, j)] += inertial * (link.mass_kg * a[i].dot(&a[j]) + link.inertia_kg_m2);
                    for k in 0..=l {
                        let dai = -radial[i.max(k)];
                        let daj = -radial[j.max(k)];
                        // d = this link's ∂M_ij/∂θ_k.
                        let d = link.mass_kg * (dai.dot(&a[j]) + a[i].dot(&daj));
                        cor[i] += inertial * (d * qd[k] * qd[j]);
                        cor[k] -= inertial * (0.5 * d * qd[i] * qd[j]);
                    }
                }
            }
        }
        for i in n..MAX_LINKS {
            m[(i, i)] = 1.0;
        }
        Dynamics {
            mass_matrix: m,
            coriolis: cor,
            gravity: grav,
        }
    }

    /// The Coriolis matrix C(θ, θ̇) with C θ̇ = the Coriolis vector, and Ṁ (for Ṁ − 2C skew).
    pub fn coriolis_matrix(&self, q: &JointVector, qd: &JointVector) -> (JointMatrix, JointMatrix) {
        let n = self.n;
        let h = 1e-6;
        // ∂M/∂θ_k by central differences of the exact M (for checks, not the hot path).
        let mut dm = [JointMatrix::zeros(); MAX_LINKS];
        for (k, dmk) in dm.iter_mut().enumerate().take(n) {
            let mut qp = *q;
            let mut qm = *q;
            qp[k] += h;
            qm[k] -= h;
            *dmk = (self.dynamics(&qp, qd).mass_matrix - self.dynamics(&qm, qd).mass_matrix)
                / (2.0 * h);
        }
        let mut c = JointMatrix::zeros();
        let mut mdot = JointMatrix::zeros();
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    c[(i, j)] += 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * qd[k];
                    mdot[(i, j)] += dm[k][(i, j)] * qd[k];
                }
            }
        }
        (c, mdot)
    }

    /// Forward dynamics through the Christoffel form (eq. 19's J, D and g), the reference the
    /// recursive form is checked and benchmarked against: O(n⁴).
    pub fn forward_dynamics_christoffel(
        &self,
        q: &JointVector,
        qd: &JointVector,
        tau: &JointVector,
    ) -> JointVector {
        let d = self.dynamics(q, qd);
        Factor::new(&d.mass_matrix, self.n).map_or(JointVector::zeros(), |f| {
            f.solve(&(tau - d.coriolis - d.gravity))
        })
    }

    /// Kinetic energy ½ θ̇ᵀ J θ̇.
    pub fn kinetic_energy(&self, q: &JointVector, qd: &JointVector) -> f64 {
        0.5 * qd.dot(&(self.dynamics(q, qd).mass_matrix * qd))
    }

    /// Potential energy Σ m g y_c.
    pub fn potential_energy(&self, q: &JointVector) -> f64 {
        self.params
            .links
            .iter()
            .enumerate()
            .map(|(l, link)| {
                link.mass_kg * self.params.gravity_m_s2 * self.point(q, l, link.com_m).y
            })
            .sum()
    }
}

/// The Cholesky factor L (A = L Lᵀ) of the leading n × n block of a symmetric matrix, or
/// `None` if that block is not positive definite. Only the block is touched: the padding of
/// joints beyond n costs nothing.
#[derive(Debug, Clone, Copy)]
pub struct Factor {
    l: [[f64; MAX_LINKS]; MAX_LINKS],
    n: usize,
}

impl Factor {
    /// Factors the leading `n` × `n` block of `a`.
    pub fn new(a: &JointMatrix, n: usize) -> Option<Self> {
        let mut l = [[0.0; MAX_LINKS]; MAX_LINKS];
        for i in 0..n {
            for j in 0..=i {
                let mut sum = a[(i, j)];
                for k in 0..j {
                    sum -= l[i][k] * l[j][k];
                }
                if i == j {
                    if sum.is_nan() || sum <= 0.0 || !sum.is_finite() {
                        return None;
                    }
                    l[i][i] = sum.sqrt();
                } else {
                    l[i][j] = sum / l[j][j];
                }
            }
        }
        Some(Self { l, n })
    }

    /// Solves A x = b (entries beyond n are zero).
    pub fn solve(&self, b: &JointVector) -> JointVector {
        let (l, n) = (&self.l, self.n);
        let mut y = JointVector::zeros();
        for i in 0..n {
            let mut s = b[i];
            for k in 0..i {
                s -= l[i][k] * y[k];
            }
            y[i] = s / l[i][i];
        }
        let mut x = JointVector::zeros();
        for i in (0..n).rev() {
            let mut s = y[i];
            for k in i + 1..n {
                s -= l[k][i] * x[k];
            }
            x[i] = s / l[i][i];
        }
        x
    }
}

pub(super) fn solve_many(
    a: &JointMatrix,
    b: &SMatrix<f64, MAX_LINKS, 2>,
) -> SMatrix<f64, MAX_LINKS, 2> {
    match a.cholesky() {
        Some(c) => c.solve(b),
        None => SMatrix::zeros(),
    }
}
