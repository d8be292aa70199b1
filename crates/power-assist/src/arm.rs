//! The n-link planar direct-drive arm of Sec. 2.2 and 3.2 in a vertical plane: its inertia
//! matrix J_ij(θ), coupling coefficients D_ijk(θ) and gravity g_i(θ) of eqs. (6) and (19),
//! inverse and forward dynamics, per-joint friction with stick, external forces through the
//! Jacobian transpose, and the apparent mass at the tip.
//!
//! Conventions (also those of `power-assist inverse-dynamics`): joint i's angle is relative to
//! link i−1; θ = 0 points along +x; gravity acts along −y; angles in rad, SI units; positive
//! torques turn counter-clockwise. Matrices are fixed 6 × 6 (the supported maximum); joints
//! beyond n are padded with an identity so that the same small solvers serve every n.

// Index loops mirror the equations' subscripts i, j, k, l; iterators would hide them.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Matrix2, SMatrix, SVector, Vector2};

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

/// An arm: validated parameters and the kinematics and dynamics they imply.
#[derive(Debug, Clone, PartialEq)]
pub struct Arm {
    params: ArmParams,
    n: usize,
}

/// Unit vector at angle φ and its perpendicular.
fn u(phi: f64) -> Vector2<f64> {
    Vector2::new(phi.cos(), phi.sin())
}
fn u_perp(phi: f64) -> Vector2<f64> {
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

    /// Absolute link angles φ_j = Σ_{i≤j} θ_i.
    fn absolute(&self, q: &JointVector) -> [f64; MAX_LINKS] {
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
        let phi = self.absolute(q);
        let mut p = Vector2::zeros();
        for j in 0..l {
            p += self.params.links[j].length_m * u(phi[j]);
        }
        p + s * u(phi[l])
    }

    /// Joint positions from the base to the tip (n + 1 points).
    pub fn joint_positions(&self, q: &JointVector) -> Vec<Vector2<f64>> {
        let phi = self.absolute(q);
        let mut out = vec![Vector2::zeros()];
        let mut p = Vector2::zeros();
        for j in 0..self.n {
            p += self.params.links[j].length_m * u(phi[j]);
            out.push(p);
        }
        out
    }

    /// The tip (end of the last link).
    pub fn tip(&self, q: &JointVector) -> Vector2<f64> {
        self.point(q, self.n - 1, self.params.links[self.n - 1].length_m)
    }

    /// Perpendicular unit vectors u⊥(φ_j) of every link.
    fn perps(&self, phi: &[f64; MAX_LINKS]) -> [Vector2<f64>; MAX_LINKS] {
        let mut out = [Vector2::zeros(); MAX_LINKS];
        for j in 0..self.n {
            out[j] = u_perp(phi[j]);
        }
        out
    }

    /// Jacobian column i of the point `s` along link l: ∂p/∂θ_i (zero for i > l).
    fn point_jacobian_cols(
        &self,
        phi: &[f64; MAX_LINKS],
        l: usize,
        s: f64,
    ) -> [Vector2<f64>; MAX_LINKS] {
        self.jacobian_cols_from(&self.perps(phi), l, s)
    }

    fn jacobian_cols_from(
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
        let cols = self.point_jacobian_cols(&self.absolute(q), l, s);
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
        self.point_jacobian(q, l, s).transpose() * force_n
    }

    /// Eq. (19) evaluated: J_ij(θ), Σ D_ijk θ̇_j θ̇_k and g_i(θ), from the Lagrangian of the
    /// links (kinetic energy Σ ½ m v_c² + ½ I ω², potential Σ m g y_c).
    pub fn dynamics(&self, q: &JointVector, qd: &JointVector) -> Dynamics {
        let ones = [1.0; MAX_LINKS];
        self.dynamics_weighted(q, qd, [(ones, ones)])[0]
    }

    /// The terms of eq. (19) for K arms of this shape whose link masses (and inertias) are
    /// this arm's scaled per link: set k scales the inertia and coupling terms by `sets[k].0`
    /// and gravity by `sets[k].1`. The terms are linear in the link masses (Sec. 3.2), so one
    /// pass over the geometry serves the identified arm, α's and δ's virtual arms at once.
    pub fn dynamics_weighted<const K: usize>(
        &self,
        q: &JointVector,
        qd: &JointVector,
        sets: [([f64; MAX_LINKS], [f64; MAX_LINKS]); K],
    ) -> [Dynamics; K] {
        let n = self.n;
        let phi = self.absolute(q);
        let g = self.params.gravity_m_s2;
        let mut m = [JointMatrix::zeros(); K];
        let mut grav = [JointVector::zeros(); K];
        // Christoffel form of the coupling torques, accumulated without storing ∂M/∂θ:
        // c_i = Σ_jk D_ijk θ̇_j θ̇_k = Σ_jk ∂M_ij/∂θ_k θ̇_j θ̇_k − ½ Σ_jk ∂M_jk/∂θ_i θ̇_j θ̇_k,
        // D_ijk = ½(∂M_ij/∂θ_k + ∂M_ik/∂θ_j − ∂M_jk/∂θ_i).
        let mut cor = [JointVector::zeros(); K];
        let perp = self.perps(&phi);
        for (l, link) in self.params.links.iter().enumerate() {
            let a = self.jacobian_cols_from(&perp, l, link.com_m);
            // ∂a_i/∂θ_k = −Σ_{j=max(i,k)..l} r_j u(φ_j): the radial sums from each joint out
            // (u(φ) is u⊥(φ) turned back by 90°).
            let mut radial = [Vector2::zeros(); MAX_LINKS];
            let mut acc = link.com_m * Vector2::new(perp[l].y, -perp[l].x);
            radial[l] = acc;
            for j in (0..l).rev() {
                acc += self.params.links[j].length_m * Vector2::new(perp[j].y, -perp[j].x);
                radial[j] = acc;
            }
            for i in 0..=l {
                let gi = link.mass_kg * g * a[i].y;
                for (s, set) in sets.iter().enumerate() {
                    grav[s][i] += set.1[l] * gi;
                }
                for j in 0..=l {
                    // Eq. (19)'s J_ij: Σ_l m_l a_iᵀ a_j + I_l (the angular part is 1 for i, j ≤ l).
                    let mij = link.mass_kg * a[i].dot(&a[j]) + link.inertia_kg_m2;
                    for (s, set) in sets.iter().enumerate() {
                        m[s][(i, j)] += set.0[l] * mij;
                    }
                    for k in 0..=l {
                        let dai = -radial[i.max(k)];
                        let daj = -radial[j.max(k)];
                        // d = this link's ∂M_ij/∂θ_k.
                        let d = link.mass_kg * (dai.dot(&a[j]) + a[i].dot(&daj));
                        let (to_i, to_k) = (d * qd[k] * qd[j], 0.5 * d * qd[i] * qd[j]);
                        for (s, set) in sets.iter().enumerate() {
                            cor[s][i] += set.0[l] * to_i;
                            cor[s][k] -= set.0[l] * to_k;
                        }
                    }
                }
            }
        }
        std::array::from_fn(|s| {
            let mut mass_matrix = m[s];
            for i in n..MAX_LINKS {
                mass_matrix[(i, i)] = 1.0;
            }
            Dynamics {
                mass_matrix,
                coriolis: cor[s],
                gravity: grav[s],
            }
        })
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

    /// Inverse dynamics of the rigid body (no friction): τ = J θ̈ + D θ̇θ̇ + g.
    pub fn inverse_dynamics(
        &self,
        q: &JointVector,
        qd: &JointVector,
        qdd: &JointVector,
    ) -> JointVector {
        let d = self.dynamics(q, qd);
        let mut tau = d.mass_matrix * qdd + d.coriolis + d.gravity;
        for i in self.n..MAX_LINKS {
            tau[i] = 0.0;
        }
        tau
    }

    /// Forward dynamics of the rigid body (no friction): θ̈ = J⁻¹(τ − D θ̇θ̇ − g).
    pub fn forward_dynamics(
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

/// Solves A x = b for symmetric positive definite A (padded identities included); returns
/// zero where A is not positive definite (never NaN).
pub fn solve(a: &JointMatrix, b: &JointVector) -> JointVector {
    match Factor::new(a, MAX_LINKS) {
        Some(c) => c.solve(b),
        None => JointVector::zeros(),
    }
}

fn solve_many(a: &JointMatrix, b: &SMatrix<f64, MAX_LINKS, 2>) -> SMatrix<f64, MAX_LINKS, 2> {
    match a.cholesky() {
        Some(c) => c.solve(b),
        None => SMatrix::zeros(),
    }
}

/// Joint-space state of the arm plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmState {
    /// Joint angles.
    pub q: JointVector,
    /// Joint velocities.
    pub qd: JointVector,
    /// Joints held by static friction.
    pub stuck: [bool; MAX_LINKS],
    /// Sliding direction of each joint's dynamic friction (±1).
    pub direction: [f64; MAX_LINKS],
}

/// The arm plant: rigid body plus per-joint friction with stick (eq. 3 at each joint),
/// integrated by semi-implicit Euler at the step it is given.
#[derive(Debug, Clone)]
pub struct ArmPlant {
    arm: Arm,
    initial: ArmState,
    state: ArmState,
    last_qdd: JointVector,
}

/// Torques on the joints over one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmInput {
    /// Motor torques held over the step.
    pub motor: JointVector,
    /// A motor torque that follows the acceleration instantly, T = `motor_per_accel` θ̈ +
    /// `motor` (ideal sensors: the algebraic loop of α Ĵ θ̈ solved exactly), or zero.
    pub motor_per_accel: JointMatrix,
    /// External torques (hand, obstacle) through Jᵀ F.
    pub external: JointVector,
}

impl ArmPlant {
    /// A plant at rest at `q0` (all joints stuck).
    pub fn new(arm: Arm, q0: JointVector) -> Self {
        let mut q = q0;
        for i in arm.joints()..MAX_LINKS {
            q[i] = 0.0;
        }
        let initial = ArmState {
            q,
            qd: JointVector::zeros(),
            stuck: [true; MAX_LINKS],
            direction: [1.0; MAX_LINKS],
        };
        Self {
            arm,
            initial,
            state: initial,
            last_qdd: JointVector::zeros(),
        }
    }

    /// Restores the initial state.
    pub fn reset(&mut self) {
        self.state = self.initial;
        self.last_qdd = JointVector::zeros();
    }

    /// Sets the initial velocities (the next `reset` uses them) and resets.
    pub fn set_initial_velocity(&mut self, qd0: JointVector) {
        for i in 0..self.arm.joints() {
            let v = if qd0[i].is_finite() {
                qd0[i].clamp(-100.0, 100.0)
            } else {
                0.0
            };
            self.initial.qd[i] = v;
            self.initial.stuck[i] = v == 0.0;
            self.initial.direction[i] = if v < 0.0 { -1.0 } else { 1.0 };
        }
        self.reset();
    }

    /// The arm.
    pub fn arm(&self) -> &Arm {
        &self.arm
    }

    /// The state.
    pub fn state(&self) -> &ArmState {
        &self.state
    }

    /// θ̈ of the last step.
    pub fn acceleration(&self) -> JointVector {
        self.last_qdd
    }

    /// Total mechanical energy (kinetic + potential).
    pub fn energy(&self) -> f64 {
        self.arm.kinetic_energy(&self.state.q, &self.state.qd)
            + self.arm.potential_energy(&self.state.q)
    }

    /// Advances by `dt_s`. Stuck joints stay stuck while the torque static friction must supply
    /// stays within its level; a sliding joint whose velocity would change sign stops and sticks
    /// (the event is resolved to the step). Non-finite inputs count as zero; never panics.
    pub fn step(&mut self, input: &ArmInput, dt_s: f64) {
        let n = self.arm.joints();
        let h = if dt_s.is_finite() {
            dt_s.clamp(0.0, 0.1)
        } else {
            0.0
        };
        if h == 0.0 {
            return;
        }
        let clean = |v: &JointVector| v.map(|x| if x.is_finite() { x } else { 0.0 });
        let (motor, external) = (clean(&input.motor), clean(&input.external));
        let a_motor = if input.motor_per_accel.iter().all(|x| x.is_finite()) {
            input.motor_per_accel
        } else {
            JointMatrix::zeros()
        };
        let st = &mut self.state;
        let d = self.arm.dynamics(&st.q, &st.qd);
        let mut m_eff = d.mass_matrix - a_motor;
        for i in n..MAX_LINKS {
            m_eff[(i, i)] = 1.0;
        }
        let chol = match Factor::new(&m_eff, n) {
            Some(c) => c,
            None => {
                // α ≥ 1: the instantaneous loop has no solution; the motor then acts as held.
                m_eff = d.mass_matrix;
                match Factor::new(&m_eff, n) {
                    Some(c) => c,
                    None => return,
                }
            }
        };
        let links = &self.arm.params.links;
        // Torques other than Coulomb friction: motor, external, viscous, rigid-body bias.
        let mut b = motor + external - d.coriolis - d.gravity;
        for i in 0..n {
            b[i] -= links[i].viscous_nm_s_per_rad * st.qd[i];
        }
        let mut qdd;
        if st.stuck[..n].iter().all(|s| !s) {
            // Every joint sliding: one solve with the factor already at hand.
            let mut rhs = b;
            for i in 0..n {
                rhs[i] -= st.direction[i] * links[i].coulomb_nm;
            }
            qdd = chol.solve(&rhs);
        } else {
            qdd = JointVector::zeros();
            // Find the stuck set consistent with static friction (release the worst one at a time).
            for _ in 0..=n {
                let mut a = m_eff;
                let mut rhs = b;
                for i in 0..n {
                    if st.stuck[i] {
                        for k in 0..MAX_LINKS {
                            a[(i, k)] = 0.0;
                            a[(k, i)] = 0.0;
                        }
                        a[(i, i)] = 1.0;
                        rhs[i] = 0.0;
                    } else {
                        rhs[i] -= st.direction[i] * links[i].coulomb_nm;
                    }
                }
                // Free rows see the stuck joints' q̈ = 0, so the coupling columns drop out.
                qdd = Factor::new(&a, n).map_or(JointVector::zeros(), |f| f.solve(&rhs));
                // What static friction must supply at each stuck joint: λ = (M q̈ − b)_i.
                let need = m_eff * qdd - b;
                let mut worst: Option<(usize, f64)> = None;
                for i in 0..n {
                    if st.stuck[i] {
                        let excess = need[i].abs() - links[i].static_friction_nm();
                        if excess > 0.0 && worst.is_none_or(|(_, e)| excess > e) {
                            worst = Some((i, excess));
                        }
                    }
                }
                match worst {
                    Some((i, _)) => {
                        st.stuck[i] = false;
                        // It moves the way the unbalanced torque pushes: against λ.
                        st.direction[i] = -need[i].signum();
                    }
                    None => break,
                }
            }
        }
        for i in n..MAX_LINKS {
            qdd[i] = 0.0;
        }
        // Semi-implicit Euler: velocities first, then angles with the new velocities.
        for i in 0..n {
            if st.stuck[i] {
                st.qd[i] = 0.0;
                continue;
            }
            let v = st.qd[i] + h * qdd[i];
            let sticky = links[i].coulomb_nm > 0.0 || links[i].static_friction_nm() > 0.0;
            if sticky && (v * st.direction[i] < 0.0 || (v == 0.0 && st.qd[i] != 0.0)) {
                // Velocity reversal: stop here; the next step decides stick or slip.
                st.qd[i] = 0.0;
                st.stuck[i] = true;
            } else {
                st.qd[i] = v;
            }
        }
        for i in 0..n {
            st.q[i] += h * st.qd[i];
        }
        self.last_qdd = qdd;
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
