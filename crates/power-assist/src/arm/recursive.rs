//! Recursive dynamics of the planar chain, sized to its n links: the recursive Newton-Euler
//! algorithm (inverse dynamics, and the bias torques D θ̇θ̇ + g) in O(n), the composite-rigid-
//! body algorithm (the inertia matrix J_ij) in O(n²), and forward dynamics as the two plus a
//! Cholesky solve of the n × n block. These are what the plant and the loop run; the
//! Christoffel form of [`Arm::dynamics`] stays for the individual terms (the page, the CLI,
//! the tests that check one against the other).
//!
//! Everything is in the base frame: a link's pose is its joint position p_l and its absolute
//! angle φ_l, with u = (cos φ, sin φ) along the link and u⊥ = (−sin φ, cos φ). Gravity enters
//! as an upward acceleration g of the base, which is exact and costs nothing.

// Index loops mirror the equations' subscripts; iterators would hide them.
#![allow(clippy::needless_range_loop)]

use nalgebra::Vector2;

use super::{Arm, Factor, JointMatrix, JointVector, MAX_LINKS};

/// The 2-D cross product a × b (its z component).
fn cross(a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Per-link mass scales of a virtual arm (Sec. 3.2): `inertial[l]` scales link l's mass and
/// inertia in the inertial and coupling terms, `gravity[l]` its mass in gravity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassScales {
    /// Scale of the inertial and coupling terms per link.
    pub inertial: [f64; MAX_LINKS],
    /// Scale of gravity per link.
    pub gravity: [f64; MAX_LINKS],
}

impl MassScales {
    /// The arm itself.
    pub const ONE: Self = Self {
        inertial: [1.0; MAX_LINKS],
        gravity: [1.0; MAX_LINKS],
    };
    /// Gravity only (the inertial terms scaled to zero).
    pub const GRAVITY: Self = Self {
        inertial: [0.0; MAX_LINKS],
        gravity: [1.0; MAX_LINKS],
    };
    /// The rigid body without gravity.
    pub const NO_GRAVITY: Self = Self {
        inertial: [1.0; MAX_LINKS],
        gravity: [0.0; MAX_LINKS],
    };
}

/// The unit vectors u(φ_l) of every link at one configuration.
pub(crate) type Directions = [Vector2<f64>; MAX_LINKS];

impl Arm {
    /// Unit vectors u(φ_l) of every link (one sine and cosine per link).
    pub(crate) fn directions(&self, q: &JointVector) -> Directions {
        let mut out = [Vector2::zeros(); MAX_LINKS];
        let mut phi = 0.0;
        for l in 0..self.n {
            phi += q[l];
            let (s, c) = phi.sin_cos();
            out[l] = Vector2::new(c, s);
        }
        out
    }

    /// Recursive Newton-Euler: the joint torques that give θ̈ = `qdd` at (θ, θ̇), with link l's
    /// inertial terms scaled by `scales.inertial[l]` and its gravity by `scales.gravity[l]`:
    /// τ = J θ̈ + D θ̇θ̇ + g for [`MassScales::ONE`]. O(n): one pass out for the links'
    /// accelerations, one pass in for the forces and moments they need. Entries beyond n are 0.
    pub fn rnea(
        &self,
        q: &JointVector,
        qd: &JointVector,
        qdd: &JointVector,
        scales: &MassScales,
    ) -> JointVector {
        self.rnea_along(&self.directions(q), qd, qdd, scales)
    }

    /// [`Arm::rnea`] with the links' directions u(φ_l) given.
    pub(crate) fn rnea_along(
        &self,
        u: &[Vector2<f64>; MAX_LINKS],
        qd: &JointVector,
        qdd: &JointVector,
        scales: &MassScales,
    ) -> JointVector {
        let n = self.n;
        let links = &self.params.links;
        let g = self.params.gravity_m_s2;
        // Outwards: ω_l, ω̇_l and the acceleration of each centre of mass (without gravity).
        let mut omega_dot = [0.0; MAX_LINKS];
        let mut a_com = [Vector2::zeros(); MAX_LINKS];
        let (mut w, mut wd) = (0.0, 0.0);
        let mut a_joint = Vector2::zeros();
        for l in 0..n {
            w += qd[l];
            wd += qdd[l];
            // d²/dt² of r u(φ): r (φ̈ u⊥ − φ̇² u); u⊥ = (−u.y, u.x).
            let along = Vector2::new(-wd * u[l].y - w * w * u[l].x, wd * u[l].x - w * w * u[l].y);
            a_com[l] = a_joint + links[l].com_m * along;
            a_joint += links[l].length_m * along;
            omega_dot[l] = wd;
        }
        // Inwards: f = force the link receives from its inner joint, n = moment about it.
        let mut tau = JointVector::zeros();
        let mut f_out = Vector2::zeros();
        let mut n_out = 0.0;
        for l in (0..n).rev() {
            let link = &links[l];
            let (ki, kg) = (scales.inertial[l], scales.gravity[l]);
            // Net force on the link: m a_c, plus m g up for gravity (the base's acceleration).
            let force = link.mass_kg * (ki * a_com[l] + Vector2::new(0.0, kg * g));
            let moment = ki * link.inertia_kg_m2 * omega_dot[l]
                + n_out
                + cross(link.com_m * u[l], force)
                + cross(link.length_m * u[l], f_out);
            f_out += force;
            n_out = moment;
            tau[l] = moment;
        }
        tau
    }

    /// Inverse dynamics of the rigid body (no friction): τ = J θ̈ + D θ̇θ̇ + g, by
    /// [`Arm::rnea`].
    pub fn inverse_dynamics(
        &self,
        q: &JointVector,
        qd: &JointVector,
        qdd: &JointVector,
    ) -> JointVector {
        self.rnea(q, qd, qdd, &MassScales::ONE)
    }

    /// The bias torques D θ̇θ̇ + g of eq. (6) (θ̈ = 0), by [`Arm::rnea`].
    pub fn bias(&self, q: &JointVector, qd: &JointVector) -> JointVector {
        self.rnea(q, qd, &JointVector::zeros(), &MassScales::ONE)
    }

    /// The composite-rigid-body algorithm: J_ij(θ) of eq. (19), padded with an identity beyond
    /// n. With the links l ≥ j lumped about joint j (mass S_j, first moment h_j, second moment
    /// K_j), J_ij = K_j + (p_j − p_i)·h_j for i ≤ j: O(n) for the composites, O(1) an entry.
    pub fn mass_matrix(&self, q: &JointVector) -> JointMatrix {
        self.mass_matrix_along(&self.directions(q))
    }

    /// The inertia matrix and the bias torques at one state, sharing the links' directions:
    /// what a step of the plant needs.
    pub fn mass_matrix_and_bias(
        &self,
        q: &JointVector,
        qd: &JointVector,
    ) -> (JointMatrix, JointVector) {
        self.mass_matrix_and_bias_along(&self.directions(q), qd)
    }

    /// [`Arm::mass_matrix_and_bias`] with the links' directions given (the plant keeps them
    /// while the arm is at rest).
    pub(crate) fn mass_matrix_and_bias_along(
        &self,
        u: &Directions,
        qd: &JointVector,
    ) -> (JointMatrix, JointVector) {
        let zero = JointVector::zeros();
        (
            self.mass_matrix_along(u),
            self.rnea_along(u, qd, &zero, &MassScales::ONE),
        )
    }

    /// [`Arm::mass_matrix`] with the links' directions given.
    fn mass_matrix_along(&self, u: &[Vector2<f64>; MAX_LINKS]) -> JointMatrix {
        let n = self.n;
        let links = &self.params.links;
        let mut p = [Vector2::zeros(); MAX_LINKS];
        for l in 1..n {
            p[l] = p[l - 1] + links[l - 1].length_m * u[l - 1];
        }
        let mut h = [Vector2::zeros(); MAX_LINKS];
        let mut k = [0.0; MAX_LINKS];
        let (mut s_out, mut h_out, mut k_out) = (0.0, Vector2::zeros(), 0.0);
        for j in (0..n).rev() {
            let link = &links[j];
            // The outer composite, moved from joint j + 1 to joint j by d = L_j u_j.
            let d = link.length_m * u[j];
            let hj = h_out + s_out * d + link.mass_kg * link.com_m * u[j];
            let kj = k_out
                + 2.0 * d.dot(&h_out)
                + s_out * d.norm_squared()
                + link.mass_kg * link.com_m * link.com_m
                + link.inertia_kg_m2;
            s_out += link.mass_kg;
            (h[j], k[j], h_out, k_out) = (hj, kj, hj, kj);
        }
        let mut m = JointMatrix::identity();
        for j in 0..n {
            for i in 0..=j {
                let mij = k[j] + (p[j] - p[i]).dot(&h[j]);
                m[(i, j)] = mij;
                m[(j, i)] = mij;
            }
        }
        m
    }

    /// Forward dynamics of the rigid body, θ̈ = J⁻¹(τ − D θ̇θ̇ − g): the composite-rigid-body
    /// inertia, the Newton-Euler bias and a Cholesky solve of the n × n block (zero if the
    /// block were singular, which a valid arm's is not).
    pub fn forward_dynamics(
        &self,
        q: &JointVector,
        qd: &JointVector,
        tau: &JointVector,
    ) -> JointVector {
        let (m, b) = self.mass_matrix_and_bias(q, qd);
        Factor::new(&m, self.n).map_or(JointVector::zeros(), |f| f.solve(&(tau - b)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arm::{ArmParams, Link};

    fn arm(n: usize) -> Arm {
        let links = (0..n)
            .map(|i| {
                let l = 0.4 - 0.05 * i as f64;
                let m = 2.0 - 0.3 * i as f64;
                Link {
                    length_m: l,
                    mass_kg: m,
                    com_m: 0.45 * l,
                    inertia_kg_m2: m * l * l / 12.0,
                    ..ArmParams::two_link().links[0]
                }
            })
            .collect();
        Arm::new(ArmParams {
            links,
            ..ArmParams::two_link()
        })
        .unwrap()
    }

    fn state(n: usize, xs: [f64; 6]) -> JointVector {
        let mut v = JointVector::zeros();
        for i in 0..n {
            v[i] = xs[i];
        }
        v
    }

    /// The recursive terms equal the Christoffel form's (eq. 19) at every n: the inertia
    /// matrix, the bias, inverse and forward dynamics, and a virtual arm's scaled terms.
    /// Tolerance 1e-13 relative to the largest term: both are exact, and differ only in the
    /// order of some twenty roundings of 1e-16 each.
    #[test]
    fn recursive_terms_equal_the_christoffel_form() {
        for n in 1..=MAX_LINKS {
            let a = arm(n);
            let q = state(n, [0.3, -1.1, 0.7, 0.2, -0.4, 1.3]);
            let qd = state(n, [1.5, -0.4, 2.0, 0.9, -1.2, 0.6]);
            let qdd = state(n, [-3.0, 2.0, 0.5, -1.0, 4.0, 0.3]);
            let d = a.dynamics(&q, &qd);
            let scale = d.mass_matrix.abs().max().max(d.gravity.abs().max());
            let close = |what: &str, x: f64, y: f64| {
                assert!(
                    (x - y).abs() <= 1e-13 * scale,
                    "n = {n}, {what}: {x} vs {y}"
                );
            };
            let m = a.mass_matrix(&q);
            for i in 0..MAX_LINKS {
                for j in 0..MAX_LINKS {
                    close("J", m[(i, j)], d.mass_matrix[(i, j)]);
                }
            }
            let bias = a.bias(&q, &qd);
            let tau = a.rnea(&q, &qd, &qdd, &MassScales::ONE);
            let tau_c = d.mass_matrix * qdd + d.coriolis + d.gravity;
            let coriolis = a.rnea(&q, &qd, &JointVector::zeros(), &MassScales::NO_GRAVITY);
            let gravity = a.rnea(&q, &JointVector::zeros(), &qdd, &MassScales::GRAVITY);
            for i in 0..n {
                close("bias", bias[i], d.coriolis[i] + d.gravity[i]);
                close("tau", tau[i], tau_c[i]);
                close("coriolis", coriolis[i], d.coriolis[i]);
                close("gravity", gravity[i], d.gravity[i]);
            }
            let qdd_back = a.forward_dynamics(&q, &qd, &tau);
            for i in 0..n {
                close("forward", qdd_back[i], qdd[i]);
            }
            // A virtual arm (eq. 18): inertial and gravity scales differ per link.
            let scales = MassScales {
                inertial: [0.7, 0.2, 0.5, 0.9, 0.1, 0.4],
                gravity: [1.0, 0.6, 0.3, 0.8, 0.0, 1.2],
            };
            let dv = a.dynamics_scaled(&q, &qd, &scales);
            let tv = a.rnea(&q, &qd, &qdd, &scales);
            let tv_c = dv.mass_matrix * qdd + dv.coriolis + dv.gravity;
            for i in 0..n {
                close("virtual", tv[i], tv_c[i]);
            }
            for i in n..MAX_LINKS {
                assert_eq!((tau[i], bias[i], qdd_back[i]), (0.0, 0.0, 0.0));
            }
        }
    }

    /// A single link as a pendulum: J = I + m r², g = m g r cos θ, and the centripetal term
    /// of a spinning link is zero (no coupling with one joint).
    #[test]
    fn one_link_is_a_pendulum() {
        let a = arm(1);
        let link = a.params().links[0];
        let q = state(1, [0.6, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let qd = state(1, [3.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let j = link.inertia_kg_m2 + link.mass_kg * link.com_m * link.com_m;
        assert!((a.mass_matrix(&q)[(0, 0)] - j).abs() < 1e-15);
        let g = link.mass_kg * a.params().gravity_m_s2 * link.com_m * 0.6f64.cos();
        assert!((a.bias(&q, &qd)[0] - g).abs() < 1e-14);
    }
}
