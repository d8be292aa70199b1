//! The multi-link arm under power assistance: each joint has the 1-DOF rig's sensor chain
//! (tacho, differentiator, A/D, 10 Hz low-pass, current monitor), the detector of eq. (6)
//! estimates each joint's manual torque, and the motors apply a constant gain per joint
//! (eq. 14) or the difference to a virtual manipulator with other link masses (eqs. 18-20).

// Index loops mirror the equations' subscripts i, j, k, l; iterators would hide them.
#![allow(clippy::needless_range_loop)]

use nalgebra::Vector2;

use crate::arm::recursive::Directions;
use crate::arm::{
    Arm, ArmInput, ArmParams, ArmPlant, ArmState, JointMatrix, JointVector, MassScales, MAX_LINKS,
};
use crate::closed_loop::PeriodClock;
use crate::error::{check_range, ParamError};
use crate::params;
use crate::sensors::{Actuator, SensorChain, SensorParams};

/// The virtual manipulator of Sec. 3.2: per link, the fraction of its mass the motors take
/// away for inertia (α_l = (M_l − M'_l)/M_l) and for gravity (δ_l); per joint, β_i and γ_i.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VirtualArm {
    /// α_l per link.
    pub alpha: [f64; MAX_LINKS],
    /// δ_l per link.
    pub delta: [f64; MAX_LINKS],
    /// β_i per joint.
    pub beta: [f64; MAX_LINKS],
    /// γ_i per joint.
    pub gamma: [f64; MAX_LINKS],
    /// Compensate the coupling (Coriolis, centrifugal) terms; Sec. 3.2 allows omitting them
    /// for slow handling.
    pub coupling: bool,
}

impl VirtualArm {
    /// The same α, β, γ, δ for every link and joint, coupling compensated.
    pub fn uniform(alpha: f64, beta: f64, gamma: f64, delta: f64) -> Self {
        Self {
            alpha: [alpha; MAX_LINKS],
            delta: [delta; MAX_LINKS],
            beta: [beta; MAX_LINKS],
            gamma: [gamma; MAX_LINKS],
            coupling: true,
        }
    }
}

/// The arm's assist law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ArmLaw {
    /// Motors unpowered.
    Off,
    /// Gravity compensation only, T_mi = ĝ_i(θ).
    GravityOnly,
    /// Eq. (14): T_mi = (G_i − 1) T̂_oi + ĝ_i(θ).
    Gain {
        /// G_i per joint.
        gains: [f64; MAX_LINKS],
    },
    /// Eq. (18): the motors supply the identified arm minus the virtual one.
    Virtual(VirtualArm),
}

/// Relative identification errors of the hat arm (every link alike).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ArmHatErrors {
    /// Error of every link's mass and inertia.
    pub mass: f64,
    /// Error of every joint's F̂_b.
    pub viscous: f64,
    /// Error of every joint's F̂_c.
    pub coulomb: f64,
}

/// Everything that defines an arm run.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmLoopParams {
    /// The arm.
    pub arm: ArmParams,
    /// Each joint's sensor chain (as the winch's; velocity range 66 rad/s, etc.).
    pub sensors: SensorParams,
    /// The law.
    pub law: ArmLaw,
    /// Identification errors.
    pub hat_errors: ArmHatErrors,
    /// Initial joint angles.
    pub q0: [f64; MAX_LINKS],
    /// Initial joint velocities.
    pub qd0: [f64; MAX_LINKS],
    /// Filtered joint speeds below this count as rest for the Coulomb terms.
    pub rest_band_rad_s: f64,
}

impl ArmLoopParams {
    /// The page's 2-link arm, link 1 69° below the horizontal, elbow bent 92°, with `law`.
    pub fn two_link(law: ArmLaw) -> Self {
        Self {
            arm: ArmParams::two_link(),
            sensors: SensorParams::default(),
            law,
            hat_errors: ArmHatErrors::default(),
            q0: [-1.2, 1.6, 0.0, 0.0, 0.0, 0.0],
            qd0: [0.0; MAX_LINKS],
            rest_band_rad_s: 0.01,
        }
    }

    /// Validates every part.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.arm.validate()?;
        self.sensors.validate()?;
        let chain = SensorParams::default();
        if self.sensors.torque_constant_nm_per_a != chain.torque_constant_nm_per_a
            || self.sensors.current_limit_a != chain.current_limit_a
        {
            return Err(ParamError::Inconsistent {
                rule: "an arm's torque constants and current limits are set per link (ArmParams); leave the sensor chain's torque_constant_nm_per_a and current_limit_a at their defaults",
            });
        }
        if self.sensors.delay_samples != 0 {
            return Err(ParamError::Inconsistent {
                rule: "delay_samples is the winch's stability-lab option; the arm's loop applies each command at once: leave it at 0",
            });
        }
        check_range("hat error mass", self.hat_errors.mass, -0.5, 0.5)?;
        check_range("hat error viscous", self.hat_errors.viscous, -0.5, 0.5)?;
        check_range("hat error coulomb", self.hat_errors.coulomb, -0.5, 0.5)?;
        check_range("rest_band_rad_s", self.rest_band_rad_s, 0.0, 5.0)?;
        let n = self.arm.links.len();
        for i in 0..n {
            check_range("q0", self.q0[i], -10.0, 10.0)?;
            check_range("qd0", self.qd0[i], -50.0, 50.0)?;
            match &self.law {
                ArmLaw::Gain { gains } => params::GAIN.check(gains[i])?,
                ArmLaw::Virtual(v) => {
                    params::ALPHA.check(v.alpha[i])?;
                    params::BETA.check(v.beta[i])?;
                    params::GAMMA.check(v.gamma[i])?;
                    params::DELTA.check(v.delta[i])?;
                }
                ArmLaw::Off | ArmLaw::GravityOnly => {}
            }
        }
        Ok(())
    }
}

/// A force on the arm from outside, evaluated at every plant step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Load {
    /// A spring-damper from an anchor to the point `s` along link `link` (the hand).
    Spring {
        /// Link (0-based).
        link: usize,
        /// Distance along the link from its joint.
        s_m: f64,
        /// Anchor position.
        anchor: Vector2<f64>,
        /// Anchor velocity.
        anchor_velocity: Vector2<f64>,
        /// Stiffness.
        stiffness_n_per_m: f64,
        /// Damping.
        damping_n_s_per_m: f64,
    },
    /// A constant force on the point `s` along link `link` (the keyboard's push).
    Force {
        /// Link (0-based).
        link: usize,
        /// Distance along the link from its joint.
        s_m: f64,
        /// The force.
        force_n: Vector2<f64>,
    },
    /// A round obstacle (a post seen end-on): any link that enters it is pushed out with a
    /// stiff spring and a damper along the contact normal (pushing only, never pulling).
    Obstacle {
        /// Centre.
        centre: Vector2<f64>,
        /// Radius.
        radius_m: f64,
        /// Contact stiffness.
        stiffness_n_per_m: f64,
        /// Contact damping.
        damping_n_s_per_m: f64,
    },
}

/// Largest force one load passes on.
pub const LOAD_FORCE_LIMIT_N: f64 = 200.0;

/// One load's force and where it acts: (link, s, force).
fn load_forces(
    arm: &Arm,
    u: &Directions,
    qd: &JointVector,
    load: &Load,
    out: &mut Vec<(usize, f64, Vector2<f64>)>,
) {
    let n = arm.joints();
    match *load {
        Load::Spring {
            link,
            s_m,
            anchor,
            anchor_velocity,
            stiffness_n_per_m,
            damping_n_s_per_m,
        } => {
            if link >= n {
                return;
            }
            let s = s_m.clamp(0.0, arm.params().links[link].length_m);
            let p = arm.point_along(u, link, s);
            let v = arm.point_jacobian_along(u, link, s) * qd;
            // The limit is the hand's pull, its muscles' (the spring); its viscosity is not
            // cut by it (a cap on the sum took the damping away from a hand pulling at the
            // limit, and the arm pulled out straight swayed twice as far).
            let pull = clamp_force(stiffness_n_per_m * (anchor - p));
            let damper = clamp_force(damping_n_s_per_m * (anchor_velocity - v));
            out.push((link, s, pull + damper));
        }
        Load::Force { link, s_m, force_n } => {
            if link < n {
                out.push((
                    link,
                    s_m.clamp(0.0, arm.params().links[link].length_m),
                    clamp_force(force_n),
                ));
            }
        }
        Load::Obstacle {
            centre,
            radius_m,
            stiffness_n_per_m,
            damping_n_s_per_m,
        } => obstacle_forces(
            arm,
            u,
            qd,
            (centre, radius_m),
            (stiffness_n_per_m, damping_n_s_per_m),
            out,
        ),
    }
}

/// A round obstacle's push on every link that penetrates it: a spring-damper along the normal
/// at the link's closest point to the centre, pushing only.
fn obstacle_forces(
    arm: &Arm,
    u: &Directions,
    qd: &JointVector,
    (centre, radius_m): (Vector2<f64>, f64),
    (stiffness_n_per_m, damping_n_s_per_m): (f64, f64),
    out: &mut Vec<(usize, f64, Vector2<f64>)>,
) {
    let pts = arm.joint_positions_along(u);
    for l in 0..arm.joints() {
        let (a, b) = (pts[l], pts[l + 1]);
        let ab = b - a;
        let len2 = ab.norm_squared();
        let t = if len2 > 0.0 {
            ((centre - a).dot(&ab) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let closest = a + t * ab;
        let d = closest - centre;
        let dist = d.norm();
        if dist < radius_m && dist > 1e-12 {
            let normal = d / dist;
            let s = t * ab.norm();
            let v = (arm.point_jacobian_along(u, l, s) * qd).dot(&normal);
            let push = (stiffness_n_per_m * (radius_m - dist) - damping_n_s_per_m * v).max(0.0);
            out.push((l, s, clamp_force(push * normal)));
        }
    }
}

fn clamp_force(f: Vector2<f64>) -> Vector2<f64> {
    let n = f.norm();
    if !n.is_finite() {
        Vector2::zeros()
    } else if n > LOAD_FORCE_LIMIT_N {
        f * (LOAD_FORCE_LIMIT_N / n)
    } else {
        f
    }
}

/// One recorded control sample of the arm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmSample {
    /// Time.
    pub t_s: f64,
    /// Joint angles.
    pub q: JointVector,
    /// Joint velocities.
    pub qd: JointVector,
    /// Motor torques.
    pub motor: JointVector,
    /// True external torque at each joint (Jᵀ F of every load).
    pub external: JointVector,
    /// The detector's T̂_oi (eq. 6).
    pub detected: JointVector,
    /// What a force sensor at the tip would read (the loads applied at the tip only).
    pub tip_sensor_n: Vector2<f64>,
    /// Joint velocities as the tachos give them through their A/D (not low-passed).
    pub qd_meas: JointVector,
    /// Motor torques K̂_t I as the current monitors give them through their A/D (not
    /// low-passed), of the currents held over the period that ends at this sample.
    pub motor_reading: JointVector,
    /// Each joint's Coulomb direction for the observers: the sign of its tacho's A/D reading,
    /// 0 inside the rest band.
    pub coulomb_direction: JointVector,
}

/// One joint's chain (the winch's, block for block) and the direction its Coulomb terms use.
#[derive(Debug, Clone)]
struct Channel {
    chain: SensorChain,
    direction: f64,
}

/// The arm's closed loop.
#[derive(Debug, Clone)]
pub struct ArmLoop {
    params: ArmLoopParams,
    plant: ArmPlant,
    hat: Arm,
    channels: Vec<Channel>,
    current: JointVector,
    periods: u64,
    clock: PeriodClock,
    sample: ArmSample,
}

impl ArmLoop {
    /// Validates and builds the loop at rest (or at `qd0`) with gravity held.
    pub fn new(params: ArmLoopParams) -> Result<Self, ParamError> {
        params.validate()?;
        let arm = Arm::new(params.arm.clone())?;
        let e = params.hat_errors;
        let mut hat_params = params.arm.clone();
        for l in &mut hat_params.links {
            *l = l.scaled(1.0 + e.mass);
            l.viscous_nm_s_per_rad *= 1.0 + e.viscous;
            l.coulomb_nm *= 1.0 + e.coulomb;
            l.static_coulomb_nm = l.static_coulomb_nm.map(|s| s * (1.0 + e.coulomb));
        }
        let hat = Arm::new(hat_params)?;
        let channels = params.arm.links[..arm.joints()]
            .iter()
            .enumerate()
            .map(|(i, l)| Channel {
                chain: SensorChain::new(
                    &params.sensors,
                    Actuator {
                        torque_constant_nm_per_a: l.torque_constant_nm_per_a,
                        // With ideal sensors the arm solves its θ̈ loop as one affine map
                        // through the amplifier, which a limit would break: unlimited there,
                        // as before the winch kept its limit.
                        current_limit_a: if params.sensors.ideal {
                            f64::INFINITY
                        } else {
                            l.current_limit_a
                        },
                    },
                    i as u64,
                ),
                direction: 1.0,
            })
            .collect();
        let plant = ArmPlant::new(arm, JointVector::from_row_slice(&params.q0));
        let mut lp = Self {
            params,
            plant,
            hat,
            channels,
            current: JointVector::zeros(),
            periods: 0,
            clock: PeriodClock::default(),
            sample: ArmSample {
                t_s: 0.0,
                q: JointVector::zeros(),
                qd: JointVector::zeros(),
                motor: JointVector::zeros(),
                external: JointVector::zeros(),
                detected: JointVector::zeros(),
                tip_sensor_n: Vector2::zeros(),
                qd_meas: JointVector::zeros(),
                motor_reading: JointVector::zeros(),
                coulomb_direction: JointVector::zeros(),
            },
        };
        lp.reset();
        Ok(lp)
    }

    /// Replaces the law (and its gains) without resetting the run. On error nothing changes.
    pub fn set_law(&mut self, law: ArmLaw) -> Result<(), ParamError> {
        let next = ArmLoopParams {
            law,
            ..self.params.clone()
        };
        next.validate()?;
        self.params = next;
        Ok(())
    }

    /// Back to the initial state, gravity held by the motors, filters settled.
    pub fn reset(&mut self) {
        self.plant
            .set_initial_velocity(JointVector::from_row_slice(&self.params.qd0));
        let st = *self.plant.state();
        let bias = self.plant.arm().bias(&st.q, &st.qd);
        let links = &self.params.arm.links;
        for (i, ch) in self.channels.iter_mut().enumerate() {
            let v = st.qd[i];
            let hold = bias[i] + links[i].viscous_nm_s_per_rad * v;
            self.current[i] = (hold / links[i].torque_constant_nm_per_a)
                .clamp(-links[i].current_limit_a, links[i].current_limit_a);
            let measured = self.hat.params().links[i].torque_constant_nm_per_a * self.current[i];
            ch.chain.reset(st.q[i], v, measured);
            ch.direction = if v < 0.0 { -1.0 } else { 1.0 };
            self.sample.motor_reading[i] = measured;
            self.sample.coulomb_direction[i] =
                crate::estimators::coulomb_direction(v, self.params.rest_band_rad_s);
        }
        self.sample.qd_meas = st.qd;
        self.periods = 0;
        self.clock.reset();
        self.sample.t_s = 0.0;
        self.sample.q = st.q;
        self.sample.qd = st.qd;
    }

    /// The parameters.
    pub fn params(&self) -> &ArmLoopParams {
        &self.params
    }

    /// The identified arm the detector uses (the hats of eq. 6).
    pub fn hat_arm(&self) -> &Arm {
        &self.hat
    }

    /// The plant.
    pub fn plant(&self) -> &ArmPlant {
        &self.plant
    }

    /// The latest sample.
    pub fn sample(&self) -> &ArmSample {
        &self.sample
    }

    /// Simulated time.
    pub fn time_s(&self) -> f64 {
        self.periods as f64 * self.params.sensors.control_period_s
    }

    /// Advances by `dt_s` (clamped to [0, 10] s) under `loads`, one control period at a time;
    /// `record` sees each period's sample. Never fails.
    pub fn step_recording(
        &mut self,
        loads: &[Load],
        dt_s: f64,
        mut record: impl FnMut(&ArmSample),
    ) {
        let period = self.params.sensors.control_period_s;
        for _ in 0..self.clock.due(dt_s, period, 10.0) {
            self.control_period(loads);
            record(&self.sample);
        }
    }

    /// Advances by `dt_s`, as [`ArmLoop::step_recording`] without recording.
    pub fn step(&mut self, loads: &[Load], dt_s: f64) {
        self.step_recording(loads, dt_s, |_| {});
    }

    /// The torque command for a measured state: (detected T̂_o, command). Eq. (6) for the
    /// detector; eq. (14) or (18) for the command.
    fn command(
        &self,
        u: &Directions,
        qd: &JointVector,
        qdd: &JointVector,
        tm: &JointVector,
        at_rest: &[bool],
    ) -> (JointVector, JointVector) {
        let n = self.plant.arm().joints();
        let hat = self.hat.params();
        // Newton-Euler on the identified arm: Ĵ θ̈ + D̂ θ̇θ̇ + ĝ for eq. (6); gravity alone for
        // the gravity terms of eq. (14).
        let arm = &self.hat;
        let rigid = arm.rnea_along(u, qd, qdd, &MassScales::ONE);
        let detected = self.detect(&rigid, qd, tm, at_rest);
        let zero = JointVector::zeros();
        let gravity = || arm.rnea_along(u, &zero, &zero, &MassScales::GRAVITY);
        let mut cmd = JointVector::zeros();
        match &self.params.law {
            ArmLaw::Off => {}
            ArmLaw::GravityOnly => cmd = gravity(),
            // Eq. (14): T_mi = (G_i − 1) T̂_oi + ĝ_i(θ)
            ArmLaw::Gain { gains } => {
                let g = gravity();
                for i in 0..n {
                    cmd[i] = (gains[i] - 1.0) * detected[i] + g[i];
                }
            }
            // Eq. (18): T_m = (Ĵ − J')θ̈ + (D̂ − D')θ̇θ̇ + (ĝ − g') + β F̂_b θ̇ + γ F̂_c, with
            // Ĵ − J' etc. the identified terms with M_l replaced by M_l − M'_l = α_l M_l (δ_l M_l):
            // Newton-Euler on that arm (with θ̇ = 0 where the coupling is not compensated).
            ArmLaw::Virtual(v) => {
                let scales = MassScales {
                    inertial: v.alpha,
                    gravity: v.delta,
                };
                cmd = arm.rnea_along(u, if v.coupling { qd } else { &zero }, qdd, &scales);
                for i in 0..n {
                    let l = &hat.links[i];
                    cmd[i] += v.beta[i] * l.viscous_nm_s_per_rad * qd[i]
                        + v.gamma[i] * l.coulomb_nm * self.channels[i].direction;
                }
            }
        }
        for i in n..MAX_LINKS {
            cmd[i] = 0.0;
        }
        (detected, cmd)
    }

    /// Eq. (6): T̂_oi = Σ Ĵ_ij θ̈_j + Σ D̂_ijk θ̇_j θ̇_k + F̂_bi θ̇_i + F̂_ci + ĝ_i − T̂_mi, with
    /// `rigid` the identified arm's first three terms; at rest the smallest T̂_oi consistent
    /// with static friction.
    fn detect(
        &self,
        rigid: &JointVector,
        qd: &JointVector,
        tm: &JointVector,
        at_rest: &[bool],
    ) -> JointVector {
        let n = self.plant.arm().joints();
        let hat = self.hat.params();
        let mut detected = rigid - tm;
        for i in n..MAX_LINKS {
            detected[i] = 0.0;
        }
        for i in 0..n {
            let l = &hat.links[i];
            detected[i] += l.viscous_nm_s_per_rad * qd[i];
            if at_rest[i] {
                // Static friction unknown within ±F̂_s: the smallest consistent T̂_oi.
                let x = detected[i];
                detected[i] = x.signum() * (x.abs() - l.static_friction_nm()).max(0.0);
            } else {
                detected[i] += self.channels[i].direction * l.coulomb_nm;
            }
        }
        detected
    }

    /// The joint torques Jᵀ F of every load at the plant's present state, and what a tip force
    /// sensor reads (the loads applied at the tip only). The links' directions are the
    /// plant's: it keeps those of its state, which its own step then reads again.
    fn load_torques(&mut self, loads: &[Load]) -> (JointVector, Vector2<f64>) {
        if loads.is_empty() {
            return (JointVector::zeros(), Vector2::zeros());
        }
        let u = self.plant.directions();
        let qd = self.plant.state().qd;
        let arm = self.plant.arm();
        let mut forces = Vec::new();
        for load in loads {
            load_forces(arm, &u, &qd, load, &mut forces);
        }
        let last = arm.joints() - 1;
        let tip_s = arm.params().links[last].length_m;
        let mut external = JointVector::zeros();
        let mut tip = Vector2::zeros();
        for (l, sp, f) in &forces {
            external += arm.external_torques_along(&u, *l, *sp, *f);
            if *l == last && (*sp - tip_s).abs() < 1e-9 {
                tip += f;
            }
        }
        (external, tip)
    }

    /// One control period, in the order of Fig. 5's arrows for every joint: sample and filter,
    /// detect and command (eq. 6, eq. 14 or 18), actuate, record, integrate.
    fn control_period(&mut self, loads: &[Load]) {
        let st = *self.plant.state();
        let m = self.measure(&st);
        // The identified arm's Newton-Euler at the plant's own angles: their directions are
        // the plant's (they depend on the angles only).
        let u = self.plant.directions();
        let (detected, cmd) = self.command(&u, &m.qd, &m.qdd, &m.tm, &m.at_rest);
        let (bias, per_accel) = if self.params.sensors.ideal {
            self.ideal_affine(&u, &m)
        } else {
            (cmd, JointMatrix::zeros())
        };
        let motor = self.actuate(&bias);
        let (external, tip) = self.load_torques(loads);
        self.sample = ArmSample {
            t_s: self.time_s(),
            q: st.q,
            qd: st.qd,
            motor: motor + per_accel * self.plant.acceleration(),
            external,
            detected,
            tip_sensor_n: tip,
            qd_meas: m.qd_ad,
            motor_reading: m.tm_ad,
            coulomb_direction: m
                .qd_ad
                .map(|v| crate::estimators::coulomb_direction(v, self.params.rest_band_rad_s)),
        };
        self.integrate(loads, motor, &per_accel, external);
        self.periods += 1;
    }

    /// Each joint's sensors, A/D and filters (the encoder angle is exact), and the Coulomb
    /// directions.
    fn measure(&mut self, st: &ArmState) -> Measured {
        let n = self.plant.arm().joints();
        let hat_links = &self.hat.params().links;
        let exact_qdd = self.plant.acceleration();
        let t = self.time_s();
        let mut m = Measured {
            qd: JointVector::zeros(),
            qdd: JointVector::zeros(),
            tm: JointVector::zeros(),
            qd_ad: JointVector::zeros(),
            tm_ad: JointVector::zeros(),
            at_rest: [false; MAX_LINKS],
        };
        for i in 0..n {
            let ch = &mut self.channels[i];
            let r = ch
                .chain
                .sample(st.q[i], st.qd[i], exact_qdd[i], self.current[i], t);
            m.tm_ad[i] = hat_links[i].torque_constant_nm_per_a * r.current_ad;
            m.qd_ad[i] = r.omega_ad;
            let f = ch.chain.filter(&r, m.tm_ad[i]);
            (m.qd[i], m.qdd[i], m.tm[i]) = (f.omega_rad_s, f.accel_rad_s2, f.motor_torque_nm);
            m.at_rest[i] = m.qd[i].abs() < self.params.rest_band_rad_s;
            if !m.at_rest[i] {
                ch.direction = m.qd[i].signum();
            }
        }
        m
    }

    /// Ideal sensors: the command's θ̈ part acts instantly, T = A θ̈ + b; returns (b, A), for
    /// the plant to solve the algebraic loop exactly.
    fn ideal_affine(&self, u: &Directions, m: &Measured) -> (JointVector, JointMatrix) {
        let zero = JointVector::zeros();
        let (_, c0) = self.command(u, &m.qd, &zero, &m.tm, &m.at_rest);
        let mut per_accel = JointMatrix::zeros();
        for j in 0..self.plant.arm().joints() {
            let mut e = JointVector::zeros();
            e[j] = 1.0;
            let (_, cj) = self.command(u, &m.qd, &e, &m.tm, &m.at_rest);
            per_accel.set_column(j, &(cj - c0));
        }
        (c0, per_accel)
    }

    /// D/A, servo amplifiers (current limits), motors: V_in = T_cmd / (K̂_t K̂_a) (eq. 11).
    fn actuate(&mut self, command: &JointVector) -> JointVector {
        let ka = self.params.sensors.amplifier_gain_a_per_v;
        let mut motor = JointVector::zeros();
        for i in 0..self.plant.arm().joints() {
            let per_volt = self.hat.params().links[i].torque_constant_nm_per_a * ka;
            (_, self.current[i]) = self.channels[i].chain.output(command[i] / per_volt, 0.0);
            motor[i] = self.params.arm.links[i].torque_constant_nm_per_a * self.current[i];
        }
        motor
    }

    /// The plant in finer steps under the held motor torques; loads re-evaluated at each
    /// sub-step (the first uses the sample's), the differentiators following the tachos.
    fn integrate(
        &mut self,
        loads: &[Load],
        motor: JointVector,
        per_accel: &JointMatrix,
        external: JointVector,
    ) {
        // One input for the period, its loads updated in place: building it each sub-step
        // copied the 6 × 6 matrix, as copying the sensors' settings and the state did.
        let (substeps, period) = (
            self.params.sensors.substeps,
            self.params.sensors.control_period_s,
        );
        let h = period / f64::from(substeps);
        let mut input = ArmInput {
            motor,
            motor_per_accel: *per_accel,
            external,
        };
        for k in 0..substeps {
            if k > 0 {
                input.external = self.load_torques(loads).0;
            }
            self.plant.step(&input, h);
            let st = self.plant.state();
            for i in 0..self.plant.arm().joints() {
                self.channels[i].chain.follow(st.q[i], st.qd[i], h);
            }
        }
    }
}

/// What the computer sees of every joint at one sample.
struct Measured {
    qd: JointVector,
    qdd: JointVector,
    tm: JointVector,
    /// The tachos and the current monitors through their A/D, before the low-pass.
    qd_ad: JointVector,
    tm_ad: JointVector,
    at_rest: [bool; MAX_LINKS],
}

/// Runs an arm loop for `duration_s` with loads from `loads_at(t, sample)`, recording every
/// control period.
pub fn run_arm(
    params: ArmLoopParams,
    duration_s: f64,
    mut loads_at: impl FnMut(f64) -> Vec<Load>,
) -> Result<Vec<ArmSample>, ParamError> {
    let mut lp = ArmLoop::new(params)?;
    let period = lp.params().sensors.control_period_s;
    let steps = (duration_s / period).round() as usize;
    let mut out = Vec::with_capacity(steps + 1);
    out.push(*lp.sample());
    for k in 0..steps {
        let loads = loads_at(k as f64 * period);
        lp.step(&loads, period);
        out.push(*lp.sample());
    }
    Ok(out)
}

/// Scenario (a): the hand guides the 2-link arm's tip 0.2 m towards the base and back along a
/// minimum-jerk path (1 s each way, 0.5 s pauses), through the winch's hand model
/// (300 N/m, 20 N s/m). Returns the peak and RMS hand force and the record.
pub fn hand_guiding(law: ArmLaw) -> Result<(f64, f64, Vec<ArmSample>), ParamError> {
    let params = ArmLoopParams::two_link(law);
    let arm = Arm::new(params.arm.clone())?;
    let start = arm.tip(&JointVector::from_row_slice(&params.q0));
    let hand = crate::experiments::HandModel {
        stroke_m: 0.2,
        ..crate::experiments::HandModel::default()
    };
    let n = arm.joints();
    let tip_s = params.arm.links[n - 1].length_m;
    let (mut peak, mut sum, mut count) = (0.0f64, 0.0, 0usize);
    let samples = run_arm(params, hand.duration_s(), |t| {
        let (p, v) = hand.target(t);
        vec![Load::Spring {
            link: n - 1,
            s_m: tip_s,
            anchor: start - Vector2::new(p, 0.0),
            anchor_velocity: -Vector2::new(v, 0.0),
            stiffness_n_per_m: hand.stiffness_n_per_m,
            damping_n_s_per_m: hand.damping_n_s_per_m,
        }]
    })?;
    for s in &samples {
        let f = s.tip_sensor_n.norm();
        peak = peak.max(f);
        sum += f * f;
        count += 1;
    }
    Ok((peak, (sum / count.max(1) as f64).sqrt(), samples))
}

/// Scenario (b)'s virtual manipulator: link 1 keeps half its weight (δ₁ = 0.5), everything
/// else compensated (δ₂ = 1, γ = 1), so that released, link 1 swings down onto the post.
pub fn collision_law() -> ArmLaw {
    let mut v = VirtualArm::uniform(0.0, 0.0, 1.0, 1.0);
    v.delta[0] = 0.5;
    ArmLaw::Virtual(v)
}

/// Where scenario (b)'s post stands: just below the middle of link 1, 0.15 rad down its swing
/// (a post of 2 cm radius).
pub fn collision_post(params: &ArmLoopParams) -> Result<(Vector2<f64>, f64), ParamError> {
    let arm = Arm::new(params.arm.clone())?;
    let mut q = JointVector::from_row_slice(&params.q0);
    q[0] -= 0.15;
    let mid = arm.point(&q, 0, 0.5 * params.arm.links[0].length_m);
    let radius = 0.02;
    // Below the link: the side a clockwise swing moves towards.
    let normal = Vector2::new(q[0].sin(), -q[0].cos());
    Ok((mid + normal * radius, radius))
}

/// Scenario (b)'s post as a load: a stiff, damped obstacle at [`collision_post`].
pub fn collision_load(params: &ArmLoopParams) -> Result<Load, ParamError> {
    let (centre, radius) = collision_post(params)?;
    Ok(Load::Obstacle {
        centre,
        radius_m: radius,
        stiffness_n_per_m: 2.0e4,
        damping_n_s_per_m: 100.0,
    })
}

/// Scenario (b): released from rest, link 1 falls onto a post at its middle and bounces on
/// it (five contacts of about 55 ms in 2 s: a stiff contact spring with little damping).
/// Nothing touches the tip.
pub fn collision() -> Result<Vec<ArmSample>, ParamError> {
    let params = ArmLoopParams::two_link(collision_law());
    let post = collision_load(&params)?;
    run_arm(params, 2.0, |_| vec![post])
}
