//! The arm plant: rigid body plus per-joint friction with stick (eq. 3 at each joint).

// Index loops mirror the equations' subscripts i, j, k, l; iterators would hide them.
#![allow(clippy::needless_range_loop)]

use std::borrow::Cow;

use super::recursive::Directions;
use super::{Arm, Factor, JointMatrix, JointVector, Link, MAX_LINKS};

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
    /// The links' directions at the configuration whose angles' bits are kept beside them:
    /// a held arm's sub-steps, and the loop's Newton-Euler at the period's start, reuse them.
    directions: ([u64; MAX_LINKS], Directions),
    /// The inertia matrix and the bias torques at the state whose angles' and velocities'
    /// bits are kept beside them: a held arm's sub-steps reuse them.
    dynamics: ([u64; 2 * MAX_LINKS], JointMatrix, JointVector),
}

/// Whether two keys of bits differ, by a fold (`!=` on arrays calls memcmp).
fn differ(a: &[u64], b: &[u64]) -> bool {
    a.iter().zip(b).fold(false, |d, (x, y)| d | (x != y))
}

/// The bits of a state's angles and velocities.
fn state_key(st: &ArmState) -> [u64; 2 * MAX_LINKS] {
    std::array::from_fn(|k| {
        if k < MAX_LINKS {
            st.q[k].to_bits()
        } else {
            st.qd[k - MAX_LINKS].to_bits()
        }
    })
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
        let directions = (q.map(f64::to_bits).into(), arm.directions(&q));
        let (mass, bias) = arm.mass_matrix_and_bias_along(&directions.1, &initial.qd);
        let dynamics = (state_key(&initial), mass, bias);
        Self {
            arm,
            initial,
            state: initial,
            last_qdd: JointVector::zeros(),
            directions,
            dynamics,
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

    /// The links' directions u(φ_l) at the present configuration, computed when it changed.
    /// The same bits as `Arm::directions` (the key is the angles' bits: −0 and +0 differ in
    /// their sines).
    pub(crate) fn directions(&mut self) -> Directions {
        let key: [u64; MAX_LINKS] = self.state.q.map(f64::to_bits).into();
        if differ(&key, &self.directions.0) {
            self.directions = (key, self.arm.directions(&self.state.q));
        }
        self.directions.1
    }

    /// The composite-rigid-body inertia and the Newton-Euler bias D θ̇θ̇ + g at the present
    /// state into `self.dynamics`, computed when it changed (the same bits: the same
    /// computation on the same bits). The step reads them there: returning the padded 6 × 6
    /// matrix copied it every sub-step.
    fn refresh_mass_and_bias(&mut self) {
        let key = state_key(&self.state);
        if differ(&key, &self.dynamics.0) {
            let u = self.directions();
            let (mass, bias) = self.arm.mass_matrix_and_bias_along(&u, &self.state.qd);
            self.dynamics = (key, mass, bias);
        }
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
        // The checks fold over every element without stopping early, which the compiler
        // vectorises: stopping at the first failure made them a sixth of the arm loop.
        let zeros;
        let a_motor = if input.motor_per_accel.fold(true, |ok, x| ok & x.is_finite()) {
            &input.motor_per_accel
        } else {
            zeros = JointMatrix::zeros();
            &zeros
        };
        self.refresh_mass_and_bias();
        let (_, mass, bias) = &self.dynamics;
        let Some((m_eff, chol)) = effective_mass(self.arm.joints(), mass, a_motor) else {
            return;
        };
        let st = &self.state;
        // Torques other than Coulomb friction: motor, external, viscous, rigid-body bias.
        let links = &self.arm.params.links;
        let mut b = motor + external - bias;
        for i in 0..self.arm.joints() {
            b[i] -= links[i].viscous_nm_s_per_rad * st.qd[i];
        }
        let qdd = accelerations(&self.arm, &mut self.state, &m_eff, &chol, &b);
        self.integrate(&qdd, h);
    }
}

/// The inertia the step solves with, M − ∂T_motor/∂θ̈, and its factor; the rigid body's
/// own M where α ≥ 1 leaves the instantaneous loop without a solution (the motor then acts
/// as held). `None` if even M is singular.
fn effective_mass<'m>(
    n: usize,
    m: &'m JointMatrix,
    a_motor: &JointMatrix,
) -> Option<(Cow<'m, JointMatrix>, Factor)> {
    if a_motor.fold(true, |zero, x| zero & (x == 0.0)) {
        // Real sensors: no torque follows θ̈ within the step, and M − 0 is M bit for bit
        // (already padded with an identity), so the subtraction (and a copy) is skipped.
        return Factor::new(m, n).map(|c| (Cow::Borrowed(m), c));
    }
    let mut m_eff = m - a_motor;
    for i in n..MAX_LINKS {
        m_eff[(i, i)] = 1.0;
    }
    match Factor::new(&m_eff, n) {
        Some(c) => Some((Cow::Owned(m_eff), c)),
        None => Factor::new(m, n).map(|c| (Cow::Borrowed(m), c)),
    }
}

/// θ̈ with eq. (3) at every joint: one solve if all slide; otherwise the stuck set
/// consistent with static friction, releasing the worst-loaded stuck joint at a time.
fn accelerations(
    arm: &Arm,
    st: &mut ArmState,
    m_eff: &JointMatrix,
    chol: &Factor,
    b: &JointVector,
) -> JointVector {
    let n = arm.joints();
    let links = &arm.params.links;
    let mut qdd;
    if st.stuck[..n].iter().all(|s| !s) {
        // Every joint sliding: one solve with the factor already at hand.
        let mut rhs = *b;
        for i in 0..n {
            rhs[i] -= st.direction[i] * links[i].coulomb_nm;
        }
        qdd = chol.solve(&rhs);
    } else {
        qdd = JointVector::zeros();
        for _ in 0..=n {
            qdd = if st.stuck[..n].iter().all(|&s| s) {
                // Every joint held: the system below is the identity with a zero
                // right-hand side, whose factor and solve give +0 exactly; skipped (with
                // the matrix's copy), as the arm at rest makes it most sub-steps.
                JointVector::zeros()
            } else {
                held_solve(m_eff, b, st, links, n)
            };
            if !release_worst_stuck(st, links, n, &(m_eff * qdd - b)) {
                break;
            }
        }
    }
    for i in n..MAX_LINKS {
        qdd[i] = 0.0;
    }
    qdd
}

/// q̈ with the stuck joints held (q̈ = 0 there) and the free ones sliding against Coulomb
/// friction in their directions.
fn held_solve(
    m_eff: &JointMatrix,
    b: &JointVector,
    st: &ArmState,
    links: &[Link],
    n: usize,
) -> JointVector {
    let mut a = *m_eff;
    let mut rhs = *b;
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
    Factor::new(&a, n).map_or(JointVector::zeros(), |f| f.solve(&rhs))
}

impl ArmPlant {
    /// Semi-implicit Euler: velocities first (a reversal stops and sticks the joint), then
    /// angles with the new velocities.
    fn integrate(&mut self, qdd: &JointVector, h: f64) {
        let n = self.arm.joints();
        let links = &self.arm.params.links;
        let st = &mut self.state;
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
        self.last_qdd = *qdd;
    }
}

/// Releases the stuck joint whose static friction is exceeded most, given what friction must
/// supply at each stuck joint, λ = (M q̈ − b)_i; it slides the way the unbalanced torque pushes
/// (against λ). `false` if every stuck joint holds.
fn release_worst_stuck(st: &mut ArmState, links: &[Link], n: usize, need: &JointVector) -> bool {
    let mut worst: Option<(usize, f64)> = None;
    for i in 0..n {
        if st.stuck[i] {
            let excess = need[i].abs() - links[i].static_friction_nm();
            if excess > 0.0 && worst.is_none_or(|(_, e)| excess > e) {
                worst = Some((i, excess));
            }
        }
    }
    let Some((i, _)) = worst else {
        return false;
    };
    st.stuck[i] = false;
    st.direction[i] = -need[i].signum();
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What the all-held shortcut of `accelerations` stands for: every joint's row and column
    /// of the effective mass replaced by the identity's, the right-hand side zero; its factor
    /// and solve give +0 in every joint, the bits of `JointVector::zeros()`.
    #[test]
    fn a_fully_held_arm_solves_to_positive_zeros() {
        for n in 1..=MAX_LINKS {
            let mut a = JointMatrix::from_fn(|i, k| 0.3 + 0.1 * (i + k) as f64);
            for i in 0..n {
                for k in 0..MAX_LINKS {
                    a[(i, k)] = 0.0;
                    a[(k, i)] = 0.0;
                }
                a[(i, i)] = 1.0;
            }
            let x = Factor::new(&a, n)
                .expect("the identity factors")
                .solve(&JointVector::zeros());
            let bits: Vec<u64> = x.iter().map(|v| v.to_bits()).collect();
            assert_eq!(bits, vec![0; MAX_LINKS], "{n} joints");
        }
    }
}
