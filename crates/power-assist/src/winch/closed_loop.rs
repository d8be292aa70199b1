//! The closed loop of Fig. 5 (and Figs. 3, 4 with the constant-gain laws): plant, internal
//! sensors, A/D, low-pass, detector, assist law, D/A, servo amplifier, motor.
//!
//! One control period, as the arrows of the block diagram run:
//! tacho and differentiator → A/D → low-pass → detector (eq. 5) → assist law (eqs. 7/13/16)
//! → V_in (eq. 11) → D/A → servo amplifier → K_t I (eq. 2) → winch (eq. 1), the last held for
//! the period while the plant is integrated in `substeps` finer steps.

use crate::assist::{AssistLaw, TorqueCommand};
use crate::detector::{Detector, HatErrors, Identified, Measurement, TorqueSource};
use crate::error::{check_range, ParamError};
use crate::plant::{Contact, PlantInput, Winch, WinchParams};
use crate::sensors::{Actuator, Readings, SensorChain, SensorParams};
use crate::winch::period::{Anchor, PeriodMap, SpringPeriodMap};

/// Largest hand force the spring coupling passes on (a strong pull, N).
pub const HAND_FORCE_LIMIT_N: f64 = 50.0;
/// Longest time one `step` call advances; more is clamped (a stalled page must not freeze).
pub const MAX_STEP_S: f64 = 10.0;

/// Everything that defines a run. `Default`: Sec. 4.1's rig, no auxiliary weight, law off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopParams {
    /// The plant.
    pub winch: WinchParams,
    /// The sensor and actuator chain.
    pub sensors: SensorParams,
    /// The assist law.
    pub law: AssistLaw,
    /// Identification errors of the hats.
    pub hat_errors: HatErrors,
    /// Where the detector's T̂_m comes from.
    pub torque_source: TorqueSource,
    /// Filtered speeds below this count as rest for the Coulomb terms (3 A/D steps).
    pub rest_band_rad_s: f64,
    /// Coulomb compensation direction before any motion: +1 lowering, −1 raising.
    ///
    /// A deliberate choice (docs/modelling.md): the controller keeps the sign of the last
    /// motion, and starts with +1, as a C test `omega >= 0` would. With γ = 1 this is what lets
    /// the weight start in Fig. 7; alone (no auxiliary weight) it stays below the static level.
    pub rest_direction: f64,
    /// Initial angle (from the top stop).
    pub initial_theta_rad: f64,
    /// Initial velocity; the loop starts in the steady state that holds it (Sec. 4.3).
    pub initial_omega_rad_s: f64,
}

impl Default for LoopParams {
    fn default() -> Self {
        Self {
            winch: WinchParams::default(),
            sensors: SensorParams::default(),
            law: AssistLaw::Off,
            hat_errors: HatErrors::default(),
            torque_source: TorqueSource::Current,
            rest_band_rad_s: 0.1,
            rest_direction: 1.0,
            initial_theta_rad: 5.0,
            initial_omega_rad_s: 0.0,
        }
    }
}

impl LoopParams {
    /// Validates every part.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.winch.validate()?;
        self.sensors.validate()?;
        self.law.validate()?;
        self.hat_errors.validate()?;
        check_range("rest_band_rad_s", self.rest_band_rad_s, 0.0, 5.0)?;
        if self.rest_direction != 1.0 && self.rest_direction != -1.0 {
            return Err(ParamError::OutOfRange {
                name: "rest_direction",
                min: -1.0,
                max: 1.0,
                got: self.rest_direction,
            });
        }
        check_range(
            "initial_theta_rad",
            self.initial_theta_rad,
            0.0,
            self.winch.floor_angle_rad(),
        )?;
        crate::params::INITIAL_VELOCITY.check(self.initial_omega_rad_s)?;
        self.check_ideal_inertia()
    }

    /// With ideal sensors the inertia term closes an algebraic loop within the sample: the
    /// weight moves as if its inertia were J − αĴ (eq. 22's (1 − α)J with exact hats). At
    /// αĴ = J that vanishes and the solve divides by zero; beyond it the inertia is negative
    /// and nothing (no filter, no lag) bounds the runaway. So ideal sensors take α below
    /// J/Ĵ only (1 with exact hats); α is eq. (16)'s, or eqs. (7)/(13)'s 1 − 1/G.
    fn check_ideal_inertia(&self) -> Result<(), ParamError> {
        let alpha = match self.law {
            AssistLaw::Variable(c) => c.alpha,
            AssistLaw::GainCurrent { gain } | AssistLaw::GainVoltage { gain } => 1.0 - 1.0 / gain,
            AssistLaw::Off => 0.0,
        };
        if !self.sensors.ideal || alpha <= 0.0 {
            return Ok(());
        }
        let j_hat = self.winch.rig_inertia_kg_m2() * (1.0 + self.hat_errors.inertia);
        let limit = self.winch.inertia_kg_m2() / j_hat;
        // Below the limit by a margin, so that the solve never divides by an inertia of
        // nothing; the amplifier's current limit, which ideal sensors keep, bounds the torque.
        if alpha <= limit - IDEAL_ALPHA_MARGIN {
            return Ok(());
        }
        Err(ParamError::OutOfRange {
            name: "alpha (with ideal sensors: below J/J_hat, where the loop's inertia J - alpha J_hat vanishes)",
            min: 0.0,
            max: limit - IDEAL_ALPHA_MARGIN,
            got: alpha,
        })
    }
}

/// How far below J/Ĵ ideal sensors take α (see `LoopParams::validate`).
pub const IDEAL_ALPHA_MARGIN: f64 = 1e-3;

/// The operator's hand: the manual force besides the auxiliary weight.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Hand {
    /// No hand on the weight.
    #[default]
    Free,
    /// A constant torque on the drum (positive pulls the weight down).
    Torque {
        /// The torque.
        torque_nm: f64,
    },
    /// A spring and damper from an anchor (the pointer, or the hand's target) to the weight.
    Spring {
        /// Anchor depth below the top stop (positive down, like the weight).
        anchor_depth_m: f64,
        /// Anchor velocity (positive down).
        anchor_velocity_m_s: f64,
        /// Spring stiffness.
        stiffness_n_per_m: f64,
        /// Damping.
        damping_n_s_per_m: f64,
    },
}

impl Hand {
    /// The hand's torque on the drum for a weight at `depth_m` moving at `velocity_m_s`.
    /// Non-finite settings give zero; the force is limited to ±[`HAND_FORCE_LIMIT_N`].
    pub fn torque_nm(&self, depth_m: f64, velocity_m_s: f64, drum_radius_m: f64) -> f64 {
        let t = match *self {
            Self::Free => 0.0,
            Self::Torque { torque_nm } => torque_nm.clamp(
                -HAND_FORCE_LIMIT_N * drum_radius_m,
                HAND_FORCE_LIMIT_N * drum_radius_m,
            ),
            Self::Spring {
                anchor_depth_m,
                anchor_velocity_m_s,
                stiffness_n_per_m,
                damping_n_s_per_m,
            } => {
                let f = stiffness_n_per_m * (anchor_depth_m - depth_m)
                    + damping_n_s_per_m * (anchor_velocity_m_s - velocity_m_s);
                f.clamp(-HAND_FORCE_LIMIT_N, HAND_FORCE_LIMIT_N) * drum_radius_m
            }
        };
        if t.is_finite() {
            t
        } else {
            0.0
        }
    }
}

/// Counts the whole control periods in a stream of time steps; a remainder carries over to
/// the next call, so that any frame rate gives the same physics.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PeriodClock {
    pending_s: f64,
}

impl PeriodClock {
    /// Adds `dt_s` (clamped to [0, `max_s`]; non-finite counts as 0) and returns how many
    /// periods of `period_s` are now due. Half a nanosecond of slack makes `dt = period` one.
    pub fn due(&mut self, dt_s: f64, period_s: f64, max_s: f64) -> u64 {
        let dt = if dt_s.is_finite() {
            dt_s.clamp(0.0, max_s)
        } else {
            0.0
        };
        self.pending_s += dt;
        let mut n = 0;
        while self.pending_s >= period_s - 5e-10 {
            self.pending_s -= period_s;
            n += 1;
        }
        self.pending_s = self.pending_s.max(0.0);
        n
    }

    /// Forgets the remainder.
    pub fn reset(&mut self) {
        self.pending_s = 0.0;
    }
}

/// Header of the run CSV (`power-assist simulate`, the page's export): SI units, positive down.
pub const CSV_HEADER: &str = "t_s,theta_rad,omega_rad_s,omega_meas_rad_s,accel_meas_rad_s2,motor_torque_nm,manual_torque_nm,detected_manual_torque_nm";

/// One recorded control sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time of the sample.
    pub t_s: f64,
    /// True angle θ.
    pub theta_rad: f64,
    /// True velocity θ̇.
    pub omega_rad_s: f64,
    /// Recorded velocity: the tacho through the A/D converter (saturates at 66 rad/s).
    pub omega_meas_rad_s: f64,
    /// Recorded acceleration: the differentiator through the A/D converter.
    pub accel_meas_rad_s2: f64,
    /// Velocity after the low-pass, as the law uses it.
    pub omega_filtered_rad_s: f64,
    /// Acceleration after the low-pass, as the law uses it.
    pub accel_filtered_rad_s2: f64,
    /// True motor torque K_t I applied from this sample on.
    pub motor_torque_nm: f64,
    /// True manual torque T_o at the sample (hand plus auxiliary weight).
    pub manual_torque_nm: f64,
    /// The detector's T̂_o (eq. 5).
    pub detected_manual_torque_nm: f64,
    /// The motor torque T̂_m the detector used: K̂_t I from the current monitor, or
    /// K̂_t K̂_a V_in, through the low-pass.
    pub measured_motor_torque_nm: f64,
    /// The same T̂_m before the low-pass: K̂_t times the current monitor's A/D reading, or
    /// K̂_t K̂_a V_in, of the torque held over the period that ends at this sample (what the
    /// observers of [`crate::estimators`] integrate).
    pub motor_torque_reading_nm: f64,
    /// The torque the law commanded (D/A part plus the analogue gravity offset), before the D/A
    /// step and the amplifier's limit.
    pub command_nm: f64,
    /// Direction the Coulomb terms used, ±1 (+1 lowering).
    pub direction: f64,
    /// The controller took the weight to be at rest (static friction, the detector's band).
    pub at_rest: bool,
    /// Motor current.
    pub current_a: f64,
    /// The servo amplifier is at its current limit.
    pub current_saturated: bool,
    /// The velocity A/D channel is saturated.
    pub velocity_saturated: bool,
}

/// What one sample's computation outputs.
#[derive(Debug, Clone, Copy)]
struct Command {
    detected_nm: f64,
    command: TorqueCommand,
    v_in: f64,
    current_a: f64,
}

impl Sample {
    /// The sample as one line of the run CSV (columns of [`CSV_HEADER`]), with a newline.
    pub fn csv_row(&self) -> String {
        format!(
            "{:.6},{:.6},{:.6},{:.6},{:.6},{:.8},{:.8},{:.8}\n",
            self.t_s,
            self.theta_rad,
            self.omega_rad_s,
            self.omega_meas_rad_s,
            self.accel_meas_rad_s2,
            self.motor_torque_nm,
            self.manual_torque_nm,
            self.detected_manual_torque_nm
        )
    }
}

/// The closed loop. Build with [`ClosedLoop::new`], advance with [`ClosedLoop::step`].
#[derive(Debug, Clone)]
pub struct ClosedLoop {
    params: LoopParams,
    plant: Winch,
    chain: SensorChain,
    detector: Detector,
    direction: f64,
    current_a: f64,
    v_in: f64,
    periods: u64,
    clock: PeriodClock,
    sample: Sample,
    /// The computation delay's line of (V_in, current) commands, oldest first (empty without
    /// a delay).
    delayed: std::collections::VecDeque<(f64, f64)>,
    /// The period's sub-steps as one map, where the chain allows it (`crate::winch::period`).
    period_map: Option<PeriodMap>,
    /// The same under the last spring hand's stiffness and damping, made when first needed.
    spring_map: Option<SpringPeriodMap>,
}

impl ClosedLoop {
    /// Validates `params` and builds the loop in its initial steady state.
    ///
    /// ```
    /// use power_assist::assist::{AssistLaw, Compensation};
    /// use power_assist::closed_loop::{ClosedLoop, Hand, LoopParams};
    /// // Eq. (16) with β = 0.5: a steady 1 N pull on the cord (0.01 N m at the drum).
    /// let mut lp = ClosedLoop::new(LoopParams {
    ///     law: AssistLaw::Variable(Compensation::new(0.0, 0.5, 1.0, 1.0)),
    ///     ..LoopParams::default()
    /// })?;
    /// lp.step(Hand::Torque { torque_nm: 0.01 }, 6.0); // seven time constants of 0.86 s
    /// // Eq. (25): T_o / ((1 − β) F_b) = 0.01 / 1.773e-4 = 56.4 rad/s, within the D/A's band.
    /// assert!((lp.sample().omega_rad_s - 56.4).abs() < 0.03 * 56.4);
    /// // A bad parameter is refused by name with its range.
    /// let bad = LoopParams { law: AssistLaw::Variable(Compensation::new(3.0, 0.0, 1.0, 1.0)), ..LoopParams::default() };
    /// assert_eq!(ClosedLoop::new(bad).unwrap_err().to_string(), "alpha must be in [0, 1.2], got 3");
    /// # Ok::<(), power_assist::error::ParamError>(())
    /// ```
    pub fn new(params: LoopParams) -> Result<Self, ParamError> {
        params.validate()?;
        let s = &params.sensors;
        let mut plant = Winch::new(params.winch, params.initial_theta_rad)?;
        plant.set_initial(params.initial_theta_rad, params.initial_omega_rad_s)?;
        plant.reset();
        let hats = Identified::from_truth(&params.winch, s, &params.hat_errors);
        let chain = SensorChain::new(s, Actuator::of(s), 0);
        let period_map = chain.follows_by_period().then(|| {
            let h = s.control_period_s / f64::from(s.substeps);
            let tau_d = s.differentiator_time_constant_s;
            PeriodMap::new(plant.time_constant_s(), tau_d, h, s.substeps)
        });
        let mut lp = Self {
            plant,
            chain,
            period_map,
            spring_map: None,
            detector: Detector::new(hats),
            direction: params.rest_direction,
            current_a: 0.0,
            v_in: 0.0,
            periods: 0,
            clock: PeriodClock::default(),
            sample: Sample::default(),
            delayed: std::collections::VecDeque::new(),
            params,
        };
        lp.reset();
        Ok(lp)
    }

    /// Restores the initial state: the weight at its initial angle and velocity, held there in
    /// steady state by the motor (gravity, friction and viscous drag balanced), filters settled.
    pub fn reset(&mut self) {
        self.plant.reset();
        let st = self.plant.state();
        let w = &self.params.winch;
        let dir = if st.omega_rad_s == 0.0 {
            0.0
        } else {
            st.omega_rad_s.signum()
        };
        self.direction = if dir == 0.0 {
            self.params.rest_direction
        } else {
            dir
        };
        // Eq. (1) in steady state without manual force: T_m = F_b θ̇ + F_c + g(θ).
        let hold_nm = w.viscous_nm_s_per_rad * st.omega_rad_s
            + dir * w.coulomb_dynamic_nm
            + w.gravity_torque_nm();
        let s = &self.params.sensors;
        self.current_a =
            (hold_nm / s.torque_constant_nm_per_a).clamp(-s.current_limit_a, s.current_limit_a);
        self.v_in = self.current_a / s.amplifier_gain_a_per_v;
        self.delayed.clear();
        if !s.ideal {
            self.delayed.extend(std::iter::repeat_n(
                (self.v_in, self.current_a),
                s.delay_samples as usize,
            ));
        }
        let hats = self.detector.hats();
        let measured_torque = match self.params.torque_source {
            TorqueSource::Current => hats.torque_constant_nm_per_a * self.current_a,
            TorqueSource::Voltage => hats.torque_per_volt() * self.v_in,
        };
        let v = self
            .chain
            .reset(st.theta_rad, st.omega_rad_s, measured_torque);
        self.periods = 0;
        self.clock.reset();
        self.sample = Sample {
            theta_rad: st.theta_rad,
            omega_rad_s: st.omega_rad_s,
            omega_meas_rad_s: self.chain.converts_velocity(v),
            omega_filtered_rad_s: v,
            motor_torque_nm: s.torque_constant_nm_per_a * self.current_a,
            manual_torque_nm: w.aux_weight_torque_nm(),
            measured_motor_torque_nm: measured_torque,
            motor_torque_reading_nm: measured_torque,
            command_nm: hold_nm,
            direction: self.direction,
            at_rest: st.omega_rad_s.abs() < self.params.rest_band_rad_s,
            current_a: self.current_a,
            ..Sample::default()
        };
    }

    /// The parameters of this run.
    pub fn params(&self) -> &LoopParams {
        &self.params
    }

    /// Replaces the parameters without resetting the run: the weight keeps its angle and
    /// velocity, the filters restart settled at the present readings. On error nothing changes.
    pub fn reconfigure(&mut self, params: LoopParams) -> Result<(), ParamError> {
        params.validate()?;
        let st = self.plant.state();
        let keep = LoopParams {
            initial_theta_rad: st.theta_rad.clamp(0.0, params.winch.floor_angle_rad()),
            initial_omega_rad_s: st.omega_rad_s.clamp(-200.0, 200.0),
            ..params
        };
        let mut next = Self::new(keep)?;
        next.params.initial_theta_rad = params.initial_theta_rad;
        next.params.initial_omega_rad_s = params.initial_omega_rad_s;
        next.plant
            .set_initial(params.initial_theta_rad, params.initial_omega_rad_s)?;
        next.periods = self.periods;
        next.sample.t_s = self.sample.t_s;
        *self = next;
        Ok(())
    }

    /// The latest sample.
    pub fn sample(&self) -> &Sample {
        &self.sample
    }

    /// The identified parameters the detector and the law use.
    pub fn hats(&self) -> &Identified {
        self.detector.hats()
    }

    /// The plant (for energy and contact queries).
    pub fn plant(&self) -> &Winch {
        &self.plant
    }

    /// Simulated time.
    pub fn time_s(&self) -> f64 {
        self.periods as f64 * self.params.sensors.control_period_s
    }

    /// The weight's contact state.
    pub fn contact(&self) -> Contact {
        self.plant.state().contact
    }

    /// Advances by `dt_s` (clamped to [0, [`MAX_STEP_S`]]; non-finite counts as 0), running
    /// every control period that falls in it; a remainder carries to the next call. Calls
    /// `record` once per control period with that period's sample. Never fails or panics.
    pub fn step_recording(&mut self, hand: Hand, dt_s: f64, mut record: impl FnMut(&Sample)) {
        let period = self.params.sensors.control_period_s;
        for _ in 0..self.clock.due(dt_s, period, MAX_STEP_S) {
            self.control_period(hand);
            record(&self.sample);
        }
    }

    /// Advances by `dt_s`, as [`ClosedLoop::step_recording`] without the recording.
    pub fn step(&mut self, hand: Hand, dt_s: f64) {
        self.step_recording(hand, dt_s, |_| {});
    }

    /// Detector, eq. (5), then the assist law, then eq. (11): V_in = T_cmd / (K̂_t K̂_a),
    /// the digital part through the D/A and the gravity term as an analogue offset (Sec. 4.1),
    /// then the servo amplifier (eqs. 2, 10). No state changes.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn command(&self, m: &Measurement) -> Command {
        let hats = self.detector.hats();
        let detected_nm = self.detector.detect(m);
        let command = self.params.law.torque_command(m, hats, detected_nm);
        let per_volt = hats.torque_per_volt();
        let (v_in, current_a) = self.chain.output(
            command.digital_nm / per_volt,
            command.gravity_offset_nm / per_volt,
        );
        Command {
            detected_nm,
            command,
            v_in,
            current_a,
        }
    }

    /// The manual torque T_o on the drum: the auxiliary weight and the hand.
    fn manual_torque(&self, hand: Hand) -> f64 {
        let w = &self.params.winch;
        let st = self.plant.state();
        let r = w.drum_radius_m;
        w.aux_weight_torque_nm() + hand.torque_nm(st.theta_rad * r, st.omega_rad_s * r, r)
    }

    /// Internal sensors and A/D (Sec. 4.1), through the chain.
    fn sample_sensors(&mut self) -> Readings {
        let st = self.plant.state();
        let exact_accel = self.plant.acceleration_rad_s2();
        let t = self.time_s();
        self.chain
            .sample(st.theta_rad, st.omega_rad_s, exact_accel, self.current_a, t)
    }

    /// The 10 Hz low-pass on every channel the computer uses, and the Coulomb direction.
    fn measure(&mut self, r: &Readings) -> (Measurement, f64) {
        let hats = self.detector.hats();
        let torque_raw = match self.params.torque_source {
            TorqueSource::Current => hats.torque_constant_nm_per_a * r.current_ad,
            TorqueSource::Voltage => hats.torque_per_volt() * self.v_in,
        };
        let f = self.chain.filter(r, torque_raw);
        let (omega_f, accel_f, torque_f) = (f.omega_rad_s, f.accel_rad_s2, f.motor_torque_nm);
        let theta = self.plant.state().theta_rad;
        let at_rest = omega_f.abs() < self.params.rest_band_rad_s;
        if !at_rest {
            self.direction = omega_f.signum();
        } else if let Some((_, home)) = self.params.law.home() {
            // At rest a home potential decides the direction: the Coulomb compensation then
            // helps the weak spring break away towards home instead of fighting it (Sec. 3.2).
            if theta != home {
                self.direction = (home - theta).signum();
            }
        }
        let m = Measurement {
            theta_rad: theta,
            omega_rad_s: omega_f,
            accel_rad_s2: accel_f,
            motor_torque_nm: torque_f,
            direction: self.direction,
            at_rest,
        };
        (m, torque_raw)
    }

    /// Ideal sensors: an exact, instantaneous derivative and an exact, undelayed current (or
    /// V_in) close two algebraic loops within the sample: α Ĵ θ̈ (θ̈ depends on this sample's
    /// torque) and eq. (7)'s T̂_m (the current being commanded is the one measured).
    fn solve_ideal(&self, m: &mut Measurement, manual_nm: f64) -> Command {
        let s = self.params.sensors;
        // Outer loop: θ̈ = plant(T_m(θ̈)), affine away from the current limit: secant method.
        let residual = |a: f64, m: &mut Measurement| {
            m.accel_rad_s2 = a;
            let o = self.solve_measured_torque(m);
            let motor = PlantInput {
                motor_torque_nm: s.torque_constant_nm_per_a * o.current_a,
                manual_torque_nm: manual_nm,
            };
            (self.plant.acceleration_with(motor) - a, o)
        };
        let (mut a0, mut a1) = (m.accel_rad_s2, m.accel_rad_s2 + 1.0);
        let (mut f0, mut out) = residual(a0, m);
        for _ in 0..8 {
            let (f1, o) = residual(a1, m);
            out = o;
            if f1 == 0.0 || f1 == f0 {
                break;
            }
            let a2 = a1 - f1 * (a1 - a0) / (f1 - f0);
            (a0, f0, a1) = (a1, f1, a2);
        }
        out
    }

    /// The motor torque T̂_m the ideal detector measures is the one this sample commands:
    /// T̂_m = measured(command(T̂_m)). Only eq. (7) feeds T̂_m back into the command; there
    /// measured − T̂_m is strictly decreasing (slope −G), so bisection over a bracket that holds
    /// every reachable torque finds the one fixed point, through the current limit and the
    /// detector's static band alike.
    fn solve_measured_torque(&self, m: &mut Measurement) -> Command {
        let hats = *self.detector.hats();
        let measured = |c: &Command| match self.params.torque_source {
            TorqueSource::Current => hats.torque_constant_nm_per_a * c.current_a,
            TorqueSource::Voltage => hats.torque_per_volt() * c.v_in,
        };
        if !matches!(self.params.law, AssistLaw::GainCurrent { .. }) {
            m.motor_torque_nm = measured(&self.command(m));
            return self.command(m);
        }
        let s = &self.params.sensors;
        let bound = 2.0
            * (hats.torque_constant_nm_per_a * s.current_limit_a
                + hats.torque_per_volt() * s.dac_limit_v)
            + hats.gravity_torque_nm.abs();
        let (mut lo, mut hi) = (-bound, bound);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            m.motor_torque_nm = mid;
            if measured(&self.command(m)) > mid {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        m.motor_torque_nm = 0.5 * (lo + hi);
        self.command(m)
    }

    /// One control period, in the order of Fig. 5's arrows: sample the sensors, filter,
    /// detect and command, actuate, record, then integrate the plant under the held torque.
    fn control_period(&mut self, hand: Hand) {
        // The three settings used after the chain has been mutably borrowed (copying the whole
        // `SensorParams` each period cost a 200-byte copy).
        let s = &self.params.sensors;
        let (ideal, kt, limit) = (s.ideal, s.torque_constant_nm_per_a, s.current_limit_a);
        let st = self.plant.state();
        let manual_nm = self.manual_torque(hand);
        let readings = self.sample_sensors();
        let (mut m, torque_reading) = self.measure(&readings);
        let out = if ideal {
            self.solve_ideal(&mut m, manual_nm)
        } else {
            self.command(&m)
        };
        (self.v_in, self.current_a) = match self.delayed.pop_front() {
            // A computation delay: this period applies the command of `delay_samples` ago.
            Some(old) => {
                self.delayed.push_back((out.v_in, out.current_a));
                old
            }
            None => (out.v_in, out.current_a),
        };
        let motor_nm = kt * self.current_a;
        self.sample = Sample {
            t_s: self.time_s(),
            theta_rad: st.theta_rad,
            omega_rad_s: st.omega_rad_s,
            omega_meas_rad_s: readings.omega_ad,
            accel_meas_rad_s2: if ideal {
                m.accel_rad_s2
            } else {
                readings.accel_ad
            },
            omega_filtered_rad_s: m.omega_rad_s,
            accel_filtered_rad_s2: m.accel_rad_s2,
            motor_torque_nm: motor_nm,
            manual_torque_nm: manual_nm,
            detected_manual_torque_nm: out.detected_nm,
            measured_motor_torque_nm: m.motor_torque_nm,
            motor_torque_reading_nm: torque_reading,
            command_nm: out.command.total_nm(),
            direction: m.direction,
            at_rest: m.at_rest,
            current_a: self.current_a,
            current_saturated: self.current_a.abs() >= limit,
            velocity_saturated: self.chain.velocity_saturated(readings.tacho_v),
        };
        self.integrate(hand, manual_nm, motor_nm);
        self.periods += 1;
    }

    /// The whole period at once by the period's map, where it may (`crate::winch::period`):
    /// whether it did.
    fn advance_period(&mut self, hand: Hand, input: PlantInput) -> bool {
        let Some(map) = &self.period_map else {
            return false;
        };
        let Hand::Spring {
            anchor_depth_m,
            anchor_velocity_m_s,
            stiffness_n_per_m,
            damping_n_s_per_m,
        } = hand
        else {
            // A hand that is not a spring gives the same torque at every sub-step.
            let Some(delta0) = self.plant.advance_period(input, map) else {
                return false;
            };
            let omega = self.plant.state().omega_rad_s;
            self.chain
                .follow_period(omega, delta0, map.lag_decay, map.lag_gain);
            return true;
        };
        if !self
            .spring_map
            .as_ref()
            .is_some_and(|m| m.is_for(stiffness_n_per_m, damping_n_s_per_m))
        {
            let s = &self.params.sensors;
            self.spring_map = Some(SpringPeriodMap::new(
                &self.plant,
                s.differentiator_time_constant_s,
                s.control_period_s / f64::from(s.substeps),
                s.substeps,
                stiffness_n_per_m,
                damping_n_s_per_m,
            ));
        }
        let Some(spring) = &self.spring_map else {
            return false;
        };
        let anchor = Anchor {
            depth_m: anchor_depth_m,
            velocity_m_s: anchor_velocity_m_s,
            force_limit_n: HAND_FORCE_LIMIT_N,
        };
        let aux = self.params.winch.aux_weight_torque_nm();
        let Some(lag) =
            self.plant
                .advance_spring_period(input.motor_torque_nm, aux, anchor, spring)
        else {
            return false;
        };
        let omega = self.plant.state().omega_rad_s;
        self.chain
            .follow_period(omega, lag, spring.lag_decay(), 1.0);
        true
    }

    /// The plant under the held motor torque, in finer steps (eq. 1), with the analogue
    /// differentiator following the tacho; the hand is re-evaluated at each sub-step (the
    /// first uses the sample's).
    fn integrate(&mut self, hand: Hand, manual_nm: f64, motor_nm: f64) {
        let input = PlantInput {
            motor_torque_nm: motor_nm,
            manual_torque_nm: manual_nm,
        };
        if self.advance_period(hand, input) {
            return;
        }
        let substeps = self.params.sensors.substeps;
        let h = self.params.sensors.control_period_s / f64::from(substeps);
        // At rest under a drive that does not break it free, the weight stays put for the whole
        // period, so every sub-step sees the same hand torque (a spring's too: the state and
        // the anchor are held) and nothing but the differentiator moves: the same steps as
        // below, without re-evaluating what cannot change.
        if self.plant.holds(input) {
            self.plant.step(input, h);
            let st = self.plant.state();
            self.chain.hold(st.theta_rad, st.omega_rad_s, h, substeps);
            return;
        }
        let mut manual = manual_nm;
        for k in 0..substeps {
            if k > 0 {
                manual = self.manual_torque(hand);
            }
            self.plant.step(
                PlantInput {
                    motor_torque_nm: motor_nm,
                    manual_torque_nm: manual,
                },
                h,
            );
            let st = self.plant.state();
            self.chain.follow(st.theta_rad, st.omega_rad_s, h);
        }
    }
}
