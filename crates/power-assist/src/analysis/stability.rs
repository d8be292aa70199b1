//! Sec. 4.4's stability, made explorable: the linearised assisted winch with every option the
//! stability lab offers (identification errors, filter cut-off and order, a second roll-off of
//! the differentiator, a computation delay, the operator's hand), its poles, its root locus
//! over α, its α limit and its visible-ringing α; and the nonlinear simulation's behaviour at
//! one (α, β) for the α-β map.
//!
//! The loop moves in one direction, so Coulomb friction and its compensation are constants
//! and drop out; the 10 Hz filters are taken continuous, the differentiator as k s/(τs + 1);
//! sampling and quantisation are left out; a delay of N control periods is its first-order
//! Padé approximant. With the paper's options the state matrix is exactly
//! [`crate::theory::linear_system`]'s.

pub use nalgebra::Complex;
use nalgebra::{DMatrix, DVector};

use crate::assist::Compensation;
use crate::closed_loop::{ClosedLoop, Hand, LoopParams, Sample};
use crate::error::{check_range, ParamError};
use crate::experiments::{self as ex, Protocol, Scenario};
use crate::params;
use crate::plant::WinchParams;
use crate::sensors::{SensorParams, BUTTERWORTH4_DAMPING};
use crate::shared::math::expm;
use crate::theory::{LinearMismatch, Mode};

/// The operator's hand holding the weight: a mass moving with it and a spring-damper towards
/// where it holds it (the controller's Ĵ does not know the hand).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandImpedance {
    /// Mass moving with the weight.
    pub mass_kg: f64,
    /// Endpoint stiffness.
    pub stiffness_n_per_m: f64,
    /// Endpoint damping.
    pub damping_n_s_per_m: f64,
}

impl HandImpedance {
    /// Refuses values outside the explorer's ranges, by name.
    pub fn validate(&self) -> Result<(), ParamError> {
        params::HAND_MASS.check(self.mass_kg)?;
        params::HAND_STIFFNESS.check(self.stiffness_n_per_m)?;
        params::HAND_DAMPING.check(self.damping_n_s_per_m)
    }
}

/// The linearised loop of eq. (16) and its options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearLoop {
    /// The plant (with the auxiliary weight for Fig. 9's step).
    pub winch: WinchParams,
    /// The sensor chain: cut-off, filter order, the differentiator's time constant, gain and
    /// roll-off, the delay and the control period are used.
    pub sensors: SensorParams,
    /// Inertia compensation α.
    pub alpha: f64,
    /// Viscous compensation β.
    pub beta: f64,
    /// Identification errors.
    pub mismatch: LinearMismatch,
    /// The operator's hand, if one holds the weight.
    pub hand: Option<HandImpedance>,
}

/// The linear loop cut at the motor's torque ([`LinearLoop::open_loop`]).
#[derive(Debug, Clone, PartialEq)]
pub struct OpenLoop {
    /// A_o: the plant and the sensor chain, not coupled back.
    pub state_matrix: DMatrix<f64>,
    /// b: a torque on the drum accelerates ω by 1/J.
    pub input: DVector<f64>,
    /// c: the motor's torque from the states.
    pub output: DVector<f64>,
}

/// Why there are no modes to report.
#[derive(Debug, Clone, PartialEq)]
pub enum StabilityError {
    /// A parameter out of its range.
    Param(ParamError),
    /// The linearisation has no finite eigenvalues (reported, never printed as NaN).
    Singular,
}

impl std::fmt::Display for StabilityError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Param(e) => e.fmt(f),
            Self::Singular => f.write_str("the linearised loop is singular: no finite eigenvalues"),
        }
    }
}

impl std::error::Error for StabilityError {}

impl From<ParamError> for StabilityError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}

/// The largest α the map and the locus cover.
pub const MAP_ALPHA_MAX: f64 = 1.1;
/// The largest β the map covers.
pub const MAP_BETA_MAX: f64 = 1.2;
/// The α scan of [`alpha_limit`] and [`ringing_alpha`]: 0 to this, in [`ALPHA_SCAN_STEP`].
pub const ALPHA_SCAN_MAX: f64 = 2.0;
/// Step of the α scans; a crossing is then refined by bisection to [`ALPHA_RESOLUTION`].
pub const ALPHA_SCAN_STEP: f64 = 0.005;
/// Resolution of a refined α.
pub const ALPHA_RESOLUTION: f64 = 1e-6;
/// A pole counts as unstable when its real part exceeds this (1/s): β = 1 leaves a pole at
/// the origin (no viscous drag), which rounding must not make unstable.
pub const UNSTABLE_REAL_PER_S: f64 = 1e-6;
/// Time step of the linear step response (exact discretisation).
pub const STEP_RESPONSE_DT_S: f64 = 1e-3;

/// Where the states sit in the state vector.
#[derive(Debug, Clone, Copy)]
struct Layout {
    theta: Option<usize>,
    lag: usize,
    rolloff: Option<usize>,
    velocity: usize,
    accel: usize,
    delay: Option<usize>,
    sections: usize,
    n: usize,
}

impl LinearLoop {
    /// The loop of `params` (winch, sensors, hats) at this α and β, without a hand.
    pub fn of(params: &LoopParams, alpha: f64, beta: f64) -> Self {
        let h = &params.hat_errors;
        Self {
            winch: params.winch,
            sensors: params.sensors,
            alpha,
            beta,
            mismatch: LinearMismatch {
                inertia: h.inertia,
                viscous: h.viscous,
                actuator_gain: 1.0 / ((1.0 + h.torque_constant) * (1.0 + h.amplifier_gain)) - 1.0,
            },
            hand: None,
        }
    }

    /// The same loop at another α.
    pub fn at_alpha(&self, alpha: f64) -> Self {
        Self { alpha, ..*self }
    }

    /// Refuses α or β beyond the map, and any other parameter out of its range, by name.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_range("alpha", self.alpha, 0.0, ALPHA_SCAN_MAX)?;
        check_range("beta", self.beta, 0.0, MAP_BETA_MAX)?;
        self.winch.validate()?;
        self.sensors.validate()?;
        check_range("hat error J", self.mismatch.inertia, -0.5, 0.5)?;
        check_range("hat error Fb", self.mismatch.viscous, -0.5, 0.5)?;
        check_range(
            "the hat errors Kt and Ka together (--hat-error Kt=, Ka=), 1/((1 + Kt)(1 + Ka)) - 1",
            self.mismatch.actuator_gain,
            -0.5,
            1.0,
        )?;
        if let Some(h) = self.hand {
            h.validate()?;
        }
        Ok(())
    }

    fn layout(&self) -> Layout {
        let mut n = 1;
        let mut next = || {
            n += 1;
            n - 1
        };
        let theta = self
            .hand
            .filter(|h| h.stiffness_n_per_m > 0.0)
            .map(|_| next());
        let lag = next();
        let rolloff = (self.sensors.differentiator_rolloff_hz > 0.0).then(&mut next);
        let sections = if self.sensors.filter_order == 4 { 2 } else { 1 };
        let velocity = next();
        for _ in 1..2 * sections {
            next();
        }
        let accel = next();
        for _ in 1..2 * sections {
            next();
        }
        let delay = (self.sensors.delay_samples > 0).then(&mut next);
        Layout {
            theta,
            lag,
            rolloff,
            velocity,
            accel,
            delay,
            sections,
            n,
        }
    }

    /// Names of the states, in order (for a reader of the matrix).
    pub fn state_names(&self) -> Vec<String> {
        let l = self.layout();
        let mut names = vec![String::new(); l.n];
        names[0] = "omega".into();
        if let Some(i) = l.theta {
            names[i] = "theta".into();
        }
        names[l.lag] = "differentiator lag".into();
        if let Some(i) = l.rolloff {
            names[i] = "differentiator roll-off".into();
        }
        for k in 0..2 * l.sections {
            names[l.velocity + k] = format!("velocity filter {}", k + 1);
            names[l.accel + k] = format!("acceleration filter {}", k + 1);
        }
        if let Some(i) = l.delay {
            names[i] = "delay (Pade)".into();
        }
        names
    }

    /// The drum's inertia with the hand, and the rig's (what Ĵ identifies).
    fn inertias(&self) -> (f64, f64) {
        let j = self.winch.inertia_kg_m2();
        let r = self.winch.drum_radius_m;
        let hand = self.hand.map_or(0.0, |h| h.mass_kg * r * r);
        (j + hand, j)
    }

    /// The state matrix A of ẋ = A x + b T_o (T_o: a manual torque on the drum).
    pub fn state_matrix(&self) -> DMatrix<f64> {
        let l = self.layout();
        let mut a = DMatrix::<f64>::zeros(l.n, l.n);
        let (j, _) = self.inertias();
        let fb = self.winch.viscous_nm_s_per_rad;
        let r = self.winch.drum_radius_m;
        let s = &self.sensors;
        let (u, v_out, a_out) = self.law_row(&l);
        // Eq. (1) with the hand: J ω' = u − F_b ω − c r² ω − k r² θ.
        let (c_hand, k_hand) = self.hand.map_or((0.0, 0.0), |h| {
            (h.damping_n_s_per_m * r * r, h.stiffness_n_per_m * r * r)
        });
        a[(0, 0)] = if c_hand > 0.0 {
            -(fb + c_hand) / j
        } else {
            -fb / j
        };
        if let Some(t) = l.theta {
            a[(t, 0)] = 1.0;
            a[(0, t)] = -k_hand / j;
        }
        match l.delay {
            None => {
                a[(0, v_out)] = u[v_out] / j;
                a[(0, a_out)] = u[a_out] / j;
            }
            Some(d) => {
                // Padé (1,1) of e^(−sT): q' = (2/T)(u − q), the applied torque is 2q − u.
                let t = f64::from(s.delay_samples) * s.control_period_s;
                for (k, uk) in u.iter().enumerate() {
                    a[(d, k)] += 2.0 / t * uk;
                    a[(0, k)] -= uk / j;
                }
                a[(d, d)] = -2.0 / t;
                a[(0, d)] = 2.0 / j;
            }
        }
        self.sensing_rows(&mut a, &l);
        a
    }

    /// The law's torque u = κ(α Ĵ a + β F̂_b v) as a row over the states (a and v the
    /// filters' outputs, their last sections' first states), and where v and a sit.
    fn law_row(&self, l: &Layout) -> (DVector<f64>, usize, usize) {
        let (_, j_rig) = self.inertias();
        let kappa = 1.0 + self.mismatch.actuator_gain;
        let j_hat = j_rig * (1.0 + self.mismatch.inertia);
        let fb_hat = self.winch.viscous_nm_s_per_rad * (1.0 + self.mismatch.viscous);
        let (v_out, a_out) = (
            l.velocity + 2 * (l.sections - 1),
            l.accel + 2 * (l.sections - 1),
        );
        let mut u = DVector::<f64>::zeros(l.n);
        u[v_out] = kappa * self.beta * fb_hat;
        u[a_out] = kappa * self.alpha * j_hat;
        (u, v_out, a_out)
    }

    /// The loop cut where the motor's torque enters the drum: ẋ = A_o x + b τ with τ a torque
    /// on the drum (the hand's, or the motor's fed back), and the motor's torque the law
    /// applies, y = c x (after the delay, if there is one). The closed loop is
    /// A = A_o + b c: positive feedback, the assist adds to the hand. A_o is the plant
    /// (with the hand, if one holds the weight) beside the sensor chain and the law, which
    /// do not act on it.
    pub fn open_loop(&self) -> OpenLoop {
        let l = self.layout();
        let mut a = self.state_matrix();
        // Row 0 keeps the plant's own terms (its drag, the hand's spring); the rest of it is
        // the motor's torque, which the cut removes.
        for k in 1..l.n {
            if Some(k) != l.theta {
                a[(0, k)] = 0.0;
            }
        }
        let (u, _, _) = self.law_row(&l);
        let output = match l.delay {
            None => u,
            Some(d) => {
                // The Padé delay's output 2q − u.
                let mut c = -u;
                c[d] = 2.0;
                c
            }
        };
        OpenLoop {
            state_matrix: a,
            input: self.input_vector(),
            output,
        }
    }

    /// The sensing rows of the state matrix: the differentiator, its optional roll-off and the
    /// two filters (2nd-order sections in cascade, the velocity filter fed by ω, the
    /// acceleration filter by the differentiator or its roll-off).
    fn sensing_rows(&self, a: &mut DMatrix<f64>, l: &Layout) {
        let s = &self.sensors;
        let wc = std::f64::consts::TAU * s.cutoff_hz;
        let (tau_d, k_d) = (s.differentiator_time_constant_s, s.differentiator_gain);
        // Differentiator: y' = (ω − y)/τ, output k (ω − y)/τ.
        a[(l.lag, 0)] = 1.0 / tau_d;
        a[(l.lag, l.lag)] = -1.0 / tau_d;
        let diff_out = |a: &mut DMatrix<f64>, row: usize, gain: f64| {
            a[(row, 0)] = gain * k_d / tau_d;
            a[(row, l.lag)] = -gain * k_d / tau_d;
        };
        // The filters: each 2nd-order section x1' = x2, x2' = −ωc² x1 − d ωc x2 + ωc² input.
        let damping: &[f64] = if l.sections == 2 {
            &BUTTERWORTH4_DAMPING
        } else {
            &[std::f64::consts::SQRT_2]
        };
        let section = |a: &mut DMatrix<f64>, first: usize, k: usize| {
            let (x1, x2) = (first + 2 * k, first + 2 * k + 1);
            a[(x1, x2)] = 1.0;
            a[(x2, x1)] = -wc * wc;
            a[(x2, x2)] = -damping[k] * wc;
            if k > 0 {
                a[(x2, x1 - 2)] = wc * wc;
            }
        };
        for k in 0..l.sections {
            section(a, l.velocity, k);
            section(a, l.accel, k);
        }
        a[(l.velocity + 1, 0)] = wc * wc;
        match l.rolloff {
            None => diff_out(a, l.accel + 1, wc * wc),
            Some(z) => {
                let wd = std::f64::consts::TAU * s.differentiator_rolloff_hz;
                diff_out(a, z, wd);
                a[(z, z)] = -wd;
                a[(l.accel + 1, z)] = wc * wc;
            }
        }
    }

    /// The input vector b: a manual torque on the drum accelerates ω by 1/J.
    pub fn input_vector(&self) -> DVector<f64> {
        let l = self.layout();
        let mut b = DVector::<f64>::zeros(l.n);
        b[0] = 1.0 / self.inertias().0;
        b
    }

    /// Every eigenvalue of the state matrix, least stable first. Refuses bad parameters by
    /// name; a linearisation without finite eigenvalues is [`StabilityError::Singular`].
    pub fn poles(&self) -> Result<Vec<Complex<f64>>, StabilityError> {
        self.validate()?;
        let mut p: Vec<Complex<f64>> = self
            .state_matrix()
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect();
        if p.iter().any(|z| !z.re.is_finite() || !z.im.is_finite()) {
            return Err(StabilityError::Singular);
        }
        p.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
        Ok(p)
    }

    /// One mode per real pole or complex pair, least stable first.
    pub fn modes(&self) -> Result<Vec<Mode>, StabilityError> {
        Ok(self
            .poles()?
            .iter()
            .filter(|z| z.im >= 0.0)
            .map(|z| mode_of(*z))
            .collect())
    }

    /// The least stable mode, oscillating or not (ζ = 1 for a real pole): the slowest to die
    /// out. At low α it is the plant's real pole; from about α = 0.6 (β = 0) the slow pair that
    /// hunts. (A filter whose output the law does not use, the velocity filter at β = 0, keeps
    /// its own poles at −44 ± 44j: never the least stable.)
    pub fn dominant(&self) -> Result<Mode, StabilityError> {
        Ok(self.modes()?[0])
    }

    /// The least stable oscillatory mode (the one that hunts), if there is one.
    pub fn dominant_oscillation(&self) -> Result<Option<Mode>, StabilityError> {
        Ok(self.modes()?.into_iter().find(|m| m.frequency_hz > 1e-9))
    }

    fn unstable(&self) -> Result<bool, StabilityError> {
        Ok(self.poles()?[0].re > UNSTABLE_REAL_PER_S)
    }

    /// What the loop does, in the page's words: `runs away` (a real pole in the right
    /// half-plane), `hunts` (a growing swing), `rings` (the report's visible ringing after
    /// Fig. 9(a)'s step) or `settles`.
    pub fn state(&self) -> Result<&'static str, StabilityError> {
        let p = self.poles()?[0];
        Ok(if p.re > UNSTABLE_REAL_PER_S {
            if mode_of(p).frequency_hz > 0.0 {
                "hunts"
            } else {
                "runs away"
            }
        } else if self.rings(Protocol::Step)? {
            "rings"
        } else {
            "settles"
        })
    }

    /// The state settled at velocity `omega_rad_s` (filters and differentiator at rest on it):
    /// where Sec. 4.3's damping runs release the weight.
    fn settled_at(&self, omega_rad_s: f64) -> DVector<f64> {
        let l = self.layout();
        let mut x = DVector::<f64>::zeros(l.n);
        x[0] = omega_rad_s;
        x[l.lag] = omega_rad_s;
        for k in 0..l.sections {
            x[l.velocity + 2 * k] = omega_rad_s;
        }
        if let Some(d) = l.delay {
            // The delay line holds the settled command u = κβF̂_b ω (q = u: 2q − u = u).
            let kappa = 1.0 + self.mismatch.actuator_gain;
            let fb_hat = self.winch.viscous_nm_s_per_rad * (1.0 + self.mismatch.viscous);
            x[d] = kappa * self.beta * fb_hat * omega_rad_s;
        }
        x
    }

    /// The velocity's response for `duration_s`, every [`STEP_RESPONSE_DT_S`] (exact
    /// discretisation), to `protocol`: Fig. 9(a)'s step of the auxiliary weight's torque from
    /// rest, or Fig. 9(b)'s release at 60 rad/s with no manual torque.
    pub fn response(
        &self,
        protocol: Protocol,
        duration_s: f64,
    ) -> Result<Vec<(f64, f64)>, StabilityError> {
        let mut out = Vec::new();
        self.respond_while(protocol, duration_s, &mut |p| {
            out.push(p);
            true
        })?;
        Ok(out)
    }

    /// [`LinearLoop::response`], handing each point to `go` until it returns false.
    fn respond_while(
        &self,
        protocol: Protocol,
        duration_s: f64,
        go: &mut dyn FnMut((f64, f64)) -> bool,
    ) -> Result<(), StabilityError> {
        let (x0, torque) = match protocol {
            Protocol::Damping => (
                self.settled_at(crate::paper::FIG8_INITIAL_VELOCITY_RAD_S),
                0.0,
            ),
            _ => (
                DVector::zeros(self.layout().n),
                WinchParams::with_aux_weight().aux_weight_torque_nm(),
            ),
        };
        self.simulate_while(x0, torque, duration_s, go)
    }

    /// The velocity's response to a step of manual torque `torque_nm` from rest, every
    /// [`STEP_RESPONSE_DT_S`] for `duration_s` (exact discretisation of the linear loop).
    pub fn step_response(
        &self,
        torque_nm: f64,
        duration_s: f64,
    ) -> Result<Vec<(f64, f64)>, StabilityError> {
        self.simulate(DVector::zeros(self.layout().n), torque_nm, duration_s)
    }

    fn simulate(
        &self,
        x0: DVector<f64>,
        torque_nm: f64,
        duration_s: f64,
    ) -> Result<Vec<(f64, f64)>, StabilityError> {
        let mut out = Vec::new();
        self.simulate_while(x0, torque_nm, duration_s, &mut |p| {
            out.push(p);
            true
        })?;
        Ok(out)
    }

    /// [`LinearLoop::simulate`], handing each (t, θ̇) to `go` until it returns false. `go` is
    /// dynamic: one copy of the simulation in the page's wasm, whoever reads it.
    fn simulate_while(
        &self,
        x0: DVector<f64>,
        torque_nm: f64,
        duration_s: f64,
        go: &mut dyn FnMut((f64, f64)) -> bool,
    ) -> Result<(), StabilityError> {
        self.validate()?;
        check_range("duration_s", duration_s, 0.0, 60.0)?;
        check_range("torque_nm", torque_nm, -1.0, 1.0)?;
        let a = self.state_matrix();
        let b = self.input_vector();
        let n = a.nrows();
        // exp([[A, b u], [0, 0]] h) holds both A_d and the input's discrete effect.
        let mut aug = DMatrix::<f64>::zeros(n + 1, n + 1);
        aug.view_mut((0, 0), (n, n)).copy_from(&a);
        for i in 0..n {
            aug[(i, n)] = b[i] * torque_nm;
        }
        let e = expm(&(aug * STEP_RESPONSE_DT_S));
        let ad = e.view((0, 0), (n, n)).into_owned();
        let bd: DVector<f64> = e.view((0, n), (n, 1)).column(0).into_owned();
        if ad.iter().chain(bd.iter()).any(|x| !x.is_finite()) {
            return Err(StabilityError::Singular);
        }
        let steps = (duration_s / STEP_RESPONSE_DT_S).round() as usize;
        let mut x = x0;
        if !go((0.0, x[0])) {
            return Ok(());
        }
        // x ← A_d x + b_d into a second vector, then swapped: the same products and sums as
        // `&ad * &x + &bd` (nalgebra's product is this `mul_to`), without two allocations a
        // step (an eighth of the α-β map's time).
        let mut next = DVector::zeros(x.len());
        for k in 1..=steps {
            ad.mul_to(&x, &mut next);
            next += &bd;
            std::mem::swap(&mut x, &mut next);
            if !go((k as f64 * STEP_RESPONSE_DT_S, x[0])) {
                break;
            }
        }
        Ok(())
    }

    /// How far the linear step response's peak passes its final value, as a fraction of it
    /// (0 when it creeps up without passing it, or when it has no final value within
    /// [`ex::SWEEP_RUN_S`]): a loop that "settles" by the ringing criterion may still swing
    /// past (Fig. 9(c)'s α = 0.92 overshoots by 45 % and settles).
    pub fn step_overshoot(&self) -> Result<f64, StabilityError> {
        let r = self.response(Protocol::Step, ex::SWEEP_RUN_S)?;
        let last = r.last().map_or(0.0, |p| p.1);
        let peak = r.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        Ok(if last > 0.0 && peak.is_finite() {
            (peak / last - 1.0).max(0.0)
        } else {
            0.0
        })
    }

    /// Whether the linear response to `protocol` shows visible ringing by the report's
    /// criterion: at least [`ex::RINGING_MIN_REVERSALS`] reversals larger than
    /// [`ex::RINGING_MIN_SWING_RAD_S`] within [`ex::SWEEP_RUN_S`].
    pub fn rings(&self, protocol: Protocol) -> Result<bool, StabilityError> {
        // The response stops at the reversal that decides it: a reversal found stays found
        // ([`ex::Reversals`]), so the count over the whole record is at least as many.
        let mut found: Option<ex::Reversals> = None;
        let mut count = 0;
        self.respond_while(protocol, ex::SWEEP_RUN_S, &mut |p| {
            match &mut found {
                None => found = Some(ex::Reversals::new(p, ex::RINGING_MIN_SWING_RAD_S)),
                Some(r) => count += usize::from(r.next(p).is_some()),
            }
            count < ex::RINGING_MIN_REVERSALS
        })?;
        Ok(count >= ex::RINGING_MIN_REVERSALS)
    }
}

/// A pole as a mode: real part, damped frequency and damping ratio.
pub fn mode_of(z: Complex<f64>) -> Mode {
    let norm = z.norm();
    Mode {
        real_per_s: z.re,
        frequency_hz: z.im.abs() / std::f64::consts::TAU,
        damping_ratio: if norm > 0.0 { -z.re / norm } else { 1.0 },
    }
}

/// Where a scanned criterion first holds: the α (to [`ALPHA_RESOLUTION`]) and the frequency
/// there (for the α limit, of the pole that crosses, 0 for a real one; for ringing, of the
/// least stable oscillatory mode).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// The α.
    pub alpha: f64,
    /// The frequency.
    pub frequency_hz: f64,
}

/// The first α in [0, [`ALPHA_SCAN_MAX`]] where `test` holds: a scan on [`ALPHA_SCAN_STEP`],
/// not bisection alone (a criterion can hold, then fail, then hold again), then bisection
/// between that grid point and the one below. `Ok(None)` if it never holds.
fn first_alpha(
    l: &LinearLoop,
    test: impl Fn(&LinearLoop) -> Result<bool, StabilityError>,
) -> Result<Option<f64>, StabilityError> {
    first_alpha_on(l, test, (ALPHA_SCAN_MAX, ALPHA_SCAN_STEP, ALPHA_RESOLUTION))
}

/// [`first_alpha`] on a grid (top, step, resolution).
fn first_alpha_on(
    l: &LinearLoop,
    test: impl Fn(&LinearLoop) -> Result<bool, StabilityError>,
    (max, step, resolution): (f64, f64, f64),
) -> Result<Option<f64>, StabilityError> {
    let n = (max / step).round() as usize;
    let mut below = 0.0;
    for k in 0..=n {
        let alpha = (k as f64 * step).min(max);
        if test(&l.at_alpha(alpha))? {
            let mut top = alpha;
            if k > 0 {
                while top - below > resolution {
                    let mid = 0.5 * (below + top);
                    if test(&l.at_alpha(mid))? {
                        top = mid;
                    } else {
                        below = mid;
                    }
                }
            }
            return Ok(Some(top));
        }
        below = alpha;
    }
    Ok(None)
}

/// The α limit: the smallest α where a pole crosses into the right half-plane (α = 0 when the
/// loop is unstable without inertia compensation, as for β > 1), with the crossing mode's
/// frequency. The loop's own α is ignored.
pub fn alpha_limit(l: &LinearLoop) -> Result<Option<Crossing>, StabilityError> {
    let Some(alpha) = first_alpha(l, LinearLoop::unstable)? else {
        return Ok(None);
    };
    let crossing = l.at_alpha(alpha).poles()?[0];
    Ok(Some(Crossing {
        alpha,
        frequency_hz: mode_of(crossing).frequency_hz,
    }))
}

/// [`ringing_alpha`] on a grid (top, step, resolution), such as [`MAP_SCAN`]: the page's
/// live panel uses the coarser grid to answer within a frame or two.
pub fn ringing_alpha_on(
    l: &LinearLoop,
    protocol: Protocol,
    grid: (f64, f64, f64),
) -> Result<Option<Crossing>, StabilityError> {
    let Some(alpha) = first_alpha_on(l, |x| x.rings(protocol), grid)? else {
        return Ok(None);
    };
    let f = l
        .at_alpha(alpha)
        .dominant_oscillation()?
        .map_or(0.0, |m| m.frequency_hz);
    Ok(Some(Crossing {
        alpha,
        frequency_hz: f,
    }))
}

/// The smallest α where the linear response to `protocol` rings visibly
/// ([`LinearLoop::rings`]); the report's sweeps use Fig. 9(a)'s step, the map Fig. 9(b)'s
/// release ([`MAP_PROTOCOL`]).
pub fn ringing_alpha(
    l: &LinearLoop,
    protocol: Protocol,
) -> Result<Option<Crossing>, StabilityError> {
    ringing_alpha_on(
        l,
        protocol,
        (ALPHA_SCAN_MAX, ALPHA_SCAN_STEP, ALPHA_RESOLUTION),
    )
}

/// The map's boundaries are found on a coarser grid than [`alpha_limit`]'s: a 0.02 scan
/// refined to 0.001, finer than any map's cells.
pub const MAP_SCAN: (f64, f64, f64) = (MAP_ALPHA_MAX, 0.02, 1e-3);

/// The α-β stability map: the linear limit and ringing boundary for each β, and the
/// nonlinear behaviour of each cell once computed ([`map_cell`]; the CLI runs them on every
/// core, the page a few per frame).
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityMap {
    /// The grid's α values, 0 to [`MAP_ALPHA_MAX`].
    pub alphas: Vec<f64>,
    /// The grid's β values, 0 to [`MAP_BETA_MAX`].
    pub betas: Vec<f64>,
    /// The linear α limit for each β (`None`: stable up to [`MAP_ALPHA_MAX`]; 0: unstable
    /// at any α).
    pub limit: Vec<Option<f64>>,
    /// The linear visible-ringing α for each β under [`MAP_PROTOCOL`].
    pub ringing: Vec<Option<f64>>,
    /// Each cell's nonlinear behaviour, row by row (β), `None` until computed.
    pub cells: Vec<Option<Behaviour>>,
}

/// Grid sizes the map accepts.
pub const MAP_STEPS: (usize, usize) = (2, 100);

impl StabilityMap {
    /// The map of `l` (its α and β ignored; its winch without the auxiliary weight, as
    /// [`MAP_PROTOCOL`] runs) on `alpha_steps` × `beta_steps` points, with the linear
    /// boundaries and no nonlinear cell yet.
    pub fn linear(
        l: &LinearLoop,
        alpha_steps: usize,
        beta_steps: usize,
    ) -> Result<Self, StabilityError> {
        for (name, n) in [("alpha_steps", alpha_steps), ("beta_steps", beta_steps)] {
            if !(MAP_STEPS.0..=MAP_STEPS.1).contains(&n) {
                return Err(ParamError::OutOfRange {
                    name,
                    min: MAP_STEPS.0 as f64,
                    max: MAP_STEPS.1 as f64,
                    got: n as f64,
                }
                .into());
            }
        }
        let grid = |max: f64, n: usize| -> Vec<f64> {
            (0..n).map(|i| max * i as f64 / (n - 1) as f64).collect()
        };
        let alphas = grid(MAP_ALPHA_MAX, alpha_steps);
        let betas = grid(MAP_BETA_MAX, beta_steps);
        let plain = LinearLoop {
            winch: WinchParams {
                aux_mass_kg: 0.0,
                ..l.winch
            },
            ..*l
        };
        let mut limit = Vec::with_capacity(betas.len());
        let mut ringing = Vec::with_capacity(betas.len());
        for &beta in &betas {
            let at = LinearLoop { beta, ..plain };
            limit.push(first_alpha_on(&at, LinearLoop::unstable, MAP_SCAN)?);
            ringing.push(first_alpha_on(&at, |x| x.rings(MAP_PROTOCOL), MAP_SCAN)?);
        }
        Ok(Self {
            cells: vec![None; alphas.len() * betas.len()],
            alphas,
            betas,
            limit,
            ringing,
        })
    }

    /// (α, β) of cell `k` (row by row).
    pub fn cell_point(&self, k: usize) -> Option<(f64, f64)> {
        let na = self.alphas.len();
        Some((*self.alphas.get(k % na)?, *self.betas.get(k / na)?))
    }
}

/// One α of the root locus and the poles there, least stable first.
pub type LocusPoint = (f64, Vec<Complex<f64>>);

/// The root locus over α: the poles at each of `steps` + 1 values from 0 to
/// [`MAP_ALPHA_MAX`].
pub fn root_locus(l: &LinearLoop, steps: usize) -> Result<Vec<LocusPoint>, StabilityError> {
    let steps = steps.clamp(1, 10_000);
    (0..=steps)
        .map(|k| {
            let alpha = MAP_ALPHA_MAX * k as f64 / steps as f64;
            Ok((alpha, l.at_alpha(alpha).poles()?))
        })
        .collect()
}

/// What the nonlinear simulation does at one point of the map (Fig. 9's step, 8 s).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Behaviour {
    /// No visible ringing.
    Stable,
    /// Visible ringing that dies out ([`ex::ringing`] but not [`ex::hunting`]).
    Rings,
    /// Sustained oscillation ([`ex::hunting`]).
    Hunts,
    /// The velocity reaches the A/D's range (no viscous drag left, or unstable without
    /// oscillating).
    RunsAway,
}

impl Behaviour {
    /// Every behaviour, in the legend's order.
    pub const ALL: [Self; 4] = [Self::Stable, Self::Rings, Self::Hunts, Self::RunsAway];

    /// The name the JSON, the SVG legend and the page write.
    pub fn name(self) -> &'static str {
        match self {
            Self::Stable => "stable",
            Self::Rings => "rings",
            Self::Hunts => "hunts",
            Self::RunsAway => "runs away",
        }
    }
}

/// Classifies a record: runs away, else hunts, else rings, else stable.
pub fn classify(samples: &[Sample]) -> Behaviour {
    classify_of(samples.iter().any(|s| s.velocity_saturated), samples)
}

/// [`classify`] of a record that `saturated` the velocity A/D or not, with its (t, recorded
/// θ̇) points (what a map cell keeps).
pub fn classify_of<R: ex::VelocityRecord + ?Sized>(saturated: bool, record: &R) -> Behaviour {
    let mut verdict = Verdict {
        saturated,
        ..Verdict::new()
    };
    for p in record.points() {
        verdict.next(p, false);
    }
    verdict.behaviour()
}

/// [`classify_of`] one point at a time, keeping none of the record: whether the velocity A/D
/// saturated, [`ex::hunting`]'s two windows (its test, [`ex::sustained`]) and the reversals of
/// visible ringing ([`ex::ringing`]: at least [`ex::RINGING_MIN_REVERSALS`]). The map's cells
/// classify so, without their half-megabyte records (issue 26).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Verdict {
    saturated: bool,
    windows: [ex::Swing; 2],
    /// The reversal count's state from the record's first point on, and the reversals found.
    reversals: Option<ex::Reversals>,
    found: usize,
}

impl Verdict {
    fn new() -> Self {
        Self {
            saturated: false,
            windows: ex::HUNTING_WINDOWS_S.map(|(t0, t1)| ex::Swing::new(t0, t1)),
            reversals: None,
            found: 0,
        }
    }

    /// The record's next (t, recorded θ̇), and whether the velocity A/D saturated there.
    fn next(&mut self, point: (f64, f64), saturated: bool) {
        self.saturated |= saturated;
        for w in &mut self.windows {
            w.next(point);
        }
        match &mut self.reversals {
            Some(r) => self.found += usize::from(r.next(point).is_some()),
            None => self.reversals = Some(ex::Reversals::new(point, ex::RINGING_MIN_SWING_RAD_S)),
        }
    }

    /// Runs away, else hunts, else rings, else stable, by the points so far.
    fn behaviour(&self) -> Behaviour {
        let [earlier, later] = self.windows.map(|w| w.amplitude());
        if self.saturated {
            Behaviour::RunsAway
        } else if ex::sustained(earlier, later) {
            Behaviour::Hunts
        } else if self.found >= ex::RINGING_MIN_REVERSALS {
            Behaviour::Rings
        } else {
            Behaviour::Stable
        }
    }
}

/// The map's protocol: Fig. 9(b)'s release of the weight at 60 rad/s without the auxiliary
/// weight. Fig. 9(a)'s step would carry every β above 0.58 past the A/D's 66 rad/s (its steady
/// state is 28/(1 − β) rad/s): a limit of the range, not an instability.
pub const MAP_PROTOCOL: Protocol = Protocol::Damping;

/// The nonlinear run of one map cell: [`MAP_PROTOCOL`] for [`ex::SWEEP_RUN_S`] at this α and
/// β, γ = δ = 1, with `base`'s sensors (cut-off, order, roll-off, delay), hats and torque
/// source, as the report's α sweep runs. The operator's hand is in the linear picture only
/// (the nonlinear hand is Sec. 4.5's handling experiment).
pub fn map_cell(base: &LoopParams, alpha: f64, beta: f64) -> Result<Behaviour, ParamError> {
    let mut run = CellRun::new(base, alpha, beta)?;
    loop {
        if let Some(b) = run.advance() {
            return Ok(b);
        }
    }
}

/// Every cell's nonlinear run at `points` (α, β) by [`map_cell`], on up to `threads` threads
/// (1: in this thread, as the page runs it). Each thread takes the next cell from a shared
/// counter, so a run that ends early frees its thread at once. The results are in the order
/// of `points` and do not depend on the thread count. The first error is returned.
pub fn map_cells(
    base: &LoopParams,
    points: &[(f64, f64)],
    threads: usize,
) -> Result<Vec<Behaviour>, ParamError> {
    // In the order of `points`, so the first error is the first in that order, whatever the
    // threads' timing.
    crate::parallel::map(points, threads, |&(a, b)| map_cell(base, a, b))
        .into_iter()
        .collect()
}

/// Simulated time one [`CellRun::advance`] runs: a fixed slice, so that a run cut into
/// slices between the page's frames is the run the CLI makes in one go, period for period.
pub const CELL_SLICE_S: f64 = 0.25;

/// One map cell's nonlinear run, resumable in slices of [`CELL_SLICE_S`] (the page computes
/// the map between frames without freezing).
#[derive(Debug, Clone)]
pub struct CellRun {
    lp: ClosedLoop,
    /// What [`classify`] would say of the (t, recorded θ̇) of the periods so far.
    verdict: Verdict,
    left_s: f64,
}

impl CellRun {
    /// The run of the cell at (α, β) with `base`'s sensors, hats and torque source, refused
    /// by name outside the map.
    pub fn new(base: &LoopParams, alpha: f64, beta: f64) -> Result<Self, ParamError> {
        check_range("alpha", alpha, 0.0, MAP_ALPHA_MAX)?;
        check_range("beta", beta, 0.0, MAP_BETA_MAX)?;
        let sc = Scenario::variable(
            "map",
            "stability map",
            MAP_PROTOCOL,
            Compensation::new(alpha, beta, 1.0, 1.0),
            ex::SWEEP_RUN_S,
        );
        let params = LoopParams {
            sensors: base.sensors,
            hat_errors: base.hat_errors,
            torque_source: base.torque_source,
            ..sc.params
        };
        Ok(Self {
            lp: ClosedLoop::new(params)?,
            verdict: Verdict::new(),
            left_s: ex::SWEEP_RUN_S,
        })
    }

    /// Runs one slice; the cell's behaviour once the record is complete, or as soon as a slice
    /// saturates the velocity A/D: that is [`classify`]'s first test, so the rest of the record
    /// cannot change the answer (a fifth of the 40 × 40 map runs away, on average by 0.56 s).
    pub fn advance(&mut self) -> Option<Behaviour> {
        if self.left_s > 0.0 {
            let dt = self.left_s.min(CELL_SLICE_S);
            let verdict = &mut self.verdict;
            self.lp.step_recording(Hand::Free, dt, |s| {
                verdict.next((s.t_s, s.omega_meas_rad_s), s.velocity_saturated);
            });
            self.left_s -= dt;
            if self.verdict.saturated {
                self.left_s = 0.0;
            }
        }
        (self.left_s <= 0.0).then(|| self.verdict.behaviour())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `rings` stops the response at its deciding reversal; the whole record's count says
    /// the same, across the map's α scan, β and both protocols.
    #[test]
    fn ringing_decided_early_is_ringing_over_the_whole_record() {
        let l = LinearLoop::of(&LoopParams::default(), 0.0, 0.0);
        let (mut rang, mut quiet) = (0, 0);
        for beta in [0.0, 0.5, 1.0] {
            for k in 0..=55 {
                let at = LinearLoop { beta, ..l }.at_alpha(0.02 * f64::from(k));
                for protocol in [Protocol::Step, Protocol::Damping] {
                    let whole = at.response(protocol, ex::SWEEP_RUN_S).unwrap();
                    let count = ex::reversals_of(whole, ex::RINGING_MIN_SWING_RAD_S).len();
                    let rings = at.rings(protocol).unwrap();
                    assert_eq!(rings, count >= ex::RINGING_MIN_REVERSALS, "β {beta} k {k}");
                    if rings {
                        rang += 1
                    } else {
                        quiet += 1
                    }
                }
            }
        }
        // Both answers are among them.
        assert!(rang >= 20 && quiet >= 20, "{rang} ring, {quiet} quiet");
    }

    /// The cells come back in the order asked, the same on any number of threads, and a
    /// point off the map is refused by name.
    #[test]
    fn map_cells_do_not_depend_on_the_thread_count() {
        let base = LoopParams::default();
        let points = [(0.0, 0.0), (1.05, 0.0), (0.5, 1.0)];
        let one = map_cells(&base, &points, 1).unwrap();
        for threads in [2, 3, 8] {
            assert_eq!(map_cells(&base, &points, threads).unwrap(), one);
        }
        for (k, &(a, b)) in points.iter().enumerate() {
            assert_eq!(one[k], map_cell(&base, a, b).unwrap());
        }
        // The first bad point in the order asked is the one named, whichever thread met it.
        let two_bad = [(0.0, 0.0), (3.0, 0.0), (0.0, 0.0), (0.0, 9.0)];
        for threads in [1, 2, 4] {
            let err = map_cells(&base, &two_bad, threads).unwrap_err();
            assert!(err.to_string().starts_with("alpha"), "{threads}: {err}");
        }
        let err = map_cells(&base, &[(0.0, 0.0), (3.0, 0.0)], 2).unwrap_err();
        assert!(
            err.to_string().starts_with("alpha must be in [0, 1.1]"),
            "{err}"
        );
    }

    /// A map cell's whole 8 s record, every sample kept (the map's protocol and laws at α, β).
    fn whole_record(alpha: f64, beta: f64) -> Vec<Sample> {
        let sc = Scenario::variable(
            "t",
            "t",
            MAP_PROTOCOL,
            Compensation::new(alpha, beta, 1.0, 1.0),
            ex::SWEEP_RUN_S,
        );
        ex::run(sc.params, Hand::Free, ex::SWEEP_RUN_S).unwrap()
    }

    /// What the record's own criteria say, in [`classify`]'s order.
    fn by_the_criteria<R: ex::VelocityRecord + ?Sized>(saturated: bool, record: &R) -> Behaviour {
        if saturated {
            Behaviour::RunsAway
        } else if ex::hunting_of(record).is_some() {
            Behaviour::Hunts
        } else if ex::ringing_of(record).is_some() {
            Behaviour::Rings
        } else {
            Behaviour::Stable
        }
    }

    /// The verdict point by point tells a decaying oscillation from a growing one as
    /// [`ex::hunting`] does (its later window against its earlier), and counts ringing's
    /// reversals as [`ex::ringing`] does, on 1.5 Hz oscillations made to order.
    #[test]
    fn the_verdict_is_the_criteria_on_oscillations_made_to_order() {
        let wave = |amplitude: &dyn Fn(f64) -> f64| -> Vec<(f64, f64)> {
            (0..=(ex::SWEEP_RUN_S / 2.6e-4) as usize)
                .map(|k| {
                    let t = k as f64 * 2.6e-4;
                    (t, amplitude(t) * (std::f64::consts::TAU * 1.5 * t).sin())
                })
                .collect()
        };
        let cases = [
            // 20 % decay in 2 s is the limit: 5 e^(−t/8) loses 22 % from one window to the next.
            (
                "decays",
                wave(&|t| 5.0 * (-t / 8.0).exp()),
                Behaviour::Rings,
            ),
            ("grows", wave(&|t| (t / 8.0).exp()), Behaviour::Hunts),
            ("below 1 rad/s", wave(&|_| 0.9), Behaviour::Stable),
            // 2.2 rad/s swings (the first sets the direction, each later one is a reversal)
            // for 1.5 s: three reversals, one short of visible ringing; for 2 s, four.
            (
                "three reversals",
                wave(&|t| if t < 1.5 { 1.1 } else { 0.0 }),
                Behaviour::Stable,
            ),
            (
                "four reversals",
                wave(&|t| if t < 2.0 { 1.1 } else { 0.0 }),
                Behaviour::Rings,
            ),
        ];
        for (what, record, expected) in cases {
            assert_eq!(
                by_the_criteria(false, record.as_slice()),
                expected,
                "{what}"
            );
            assert_eq!(classify_of(false, record.as_slice()), expected, "{what}");
            assert_eq!(
                classify_of(true, record.as_slice()),
                Behaviour::RunsAway,
                "{what}"
            );
        }
    }

    /// A map cell keeps no record: its verdict, point by point, is what the record's own
    /// criteria say of the whole 8 s record (saturation, [`ex::hunting`], [`ex::ringing`], in
    /// that order), for cells of all four behaviours.
    #[test]
    fn a_cell_without_its_record_classifies_as_the_record_does() {
        let base = LoopParams::default();
        let mut seen = Vec::new();
        let grid = [0.3, 0.95, 1.05, 1.1].map(|a| [0.0, 0.6, 1.2].map(|b| (a, b)));
        // The 40 × 40 map's one hunting cell: α at 3 and β at 31 of its 39 steps.
        let hunting = (MAP_ALPHA_MAX * 3.0 / 39.0, MAP_BETA_MAX * 31.0 / 39.0);
        for (alpha, beta) in grid.into_iter().flatten().chain([hunting]) {
            let record = whole_record(alpha, beta);
            let saturated = record.iter().any(|s| s.velocity_saturated);
            let expected = by_the_criteria(saturated, record.as_slice());
            assert_eq!(classify(&record), expected, "α {alpha} β {beta}");
            assert_eq!(
                map_cell(&base, alpha, beta).unwrap(),
                expected,
                "α {alpha} β {beta}"
            );
            seen.push(expected);
        }
        for b in Behaviour::ALL {
            assert!(seen.contains(&b), "{} among the cells: {seen:?}", b.name());
        }
    }

    /// A cell that runs away stops at the slice where the velocity A/D first saturates, with
    /// the behaviour the whole 8 s record gives; one that does not runs the whole record.
    #[test]
    fn a_runaway_cell_stops_at_its_first_saturated_slice() {
        let base = LoopParams::default();
        let whole = |a: f64, b: f64| {
            let record = whole_record(a, b);
            let first_saturated = record.iter().position(|s| s.velocity_saturated);
            (classify(&record), record.len(), first_saturated)
        };
        let full = whole(0.5, 0.0).1;
        // β = 1.2 leaves negative damping: the 60 rad/s release speeds up past 66 rad/s.
        let mut run = CellRun::new(&base, 0.2, 1.2).unwrap();
        let mut slices = 1;
        let got = loop {
            match run.advance() {
                Some(b) => break b,
                None => slices += 1,
            }
        };
        assert_eq!(got, Behaviour::RunsAway);
        assert_eq!(got, whole(0.2, 1.2).0);
        let first = whole(0.2, 1.2).2.unwrap();
        let slice = (CELL_SLICE_S / base.sensors.control_period_s).round() as usize;
        assert_eq!(
            slices,
            first / slice + 1,
            "stopped at the slice that saturated"
        );
        // The periods a run made, from its loop's clock.
        let periods =
            |r: &CellRun| (r.lp.time_s() / base.sensors.control_period_s).round() as usize;
        assert!(
            periods(&run) < full / 4,
            "{} of {full} samples",
            periods(&run)
        );
        // A stable cell keeps the whole record.
        let mut calm = CellRun::new(&base, 0.5, 0.0).unwrap();
        let b = loop {
            if let Some(b) = calm.advance() {
                break b;
            }
        };
        assert_eq!(b, Behaviour::Stable);
        assert_eq!(b, whole(0.5, 0.0).0);
        assert_eq!(periods(&calm), full);
    }
}
