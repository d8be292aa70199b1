//! The experiments of Sec. 4 as named, reusable scenarios, each following the paper's
//! protocol and returning its traces and its metrics, measured from the recorded (A/D)
//! velocity by the methods stated on each metric function.

mod handling;
mod metrics;
mod presets;
mod sweep;

// The experiments' API in one place; each item lives in the module of its job.
pub use handling::{
    hand_linear_limit, hand_onsets, hand_range, hand_scan, hand_scan_gains, handling_cases,
    handling_effort, manual_handling, stop_ringing_alpha, Effort, HandModel, HandOnsets,
    HANDLING_ALPHA_GRID, HAND_DAMPING_RANGE_N_S_PER_M, HAND_MASS_RANGE_KG,
    HAND_STIFFNESS_RANGE_N_PER_M,
};
pub use metrics::{
    decay_time_constant, final_velocity, first_order_initial_rate, first_time_at_or_above,
    first_time_at_or_below, follow, follow_seconds, hand_pull, metrics, oscillation_amplitude,
    oscillation_amplitude_of, oscillation_frequency, oscillation_frequency_of, overshoot,
    peak_velocity, ramp_rate, rest_push, slope, undershoot, untouched, velocity_change, Follow,
    HandPull, Metric, RestPush, Role, Swing, Untouched, VelocityRecord, FOLLOW_MAX_LAG_S,
    FOLLOW_STRIDE,
};
pub use presets::{
    fig7, fig8, fig8_beta1, fig9, gravity_only, preset, presets, Figure, Preset, Readout, PRESETS,
};
pub use sweep::{
    alpha_sweep, gain_scan, hunting, hunting_of, max_stable_gain, regime, regime_of,
    reversal_frequency, reversals, reversals_of, ringing, ringing_of, ringing_onset_by,
    ringing_onsets_by, sticks, sticks_of, sustained, Band, GainForm, GainScan, Onset, Onsets,
    Regime, Reversals, GAIN_GRID, HUNTING_MIN_AMPLITUDE_RAD_S, HUNTING_WINDOWS_S,
    RINGING_MIN_REVERSALS, RINGING_MIN_SWING_RAD_S, STICK_MIN_S, SWEEP_DENSE_HALF_WIDTH,
    SWEEP_DENSE_STEP, SWEEP_GRID, SWEEP_RESOLUTION, SWEEP_RUN_S,
};

use crate::assist::{AssistLaw, Compensation};
use crate::closed_loop::{ClosedLoop, Hand, LoopParams, Sample};
use crate::error::ParamError;
use crate::paper;
use crate::plant::WinchParams;
use crate::sensors::SensorParams;
use crate::theory::AssistedWinch;

/// How a run starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Protocol {
    /// Sec. 4.2: at rest, the 0.1 kg auxiliary weight hung at t = 0 (the step manual force).
    Step,
    /// Sec. 4.3: no auxiliary weight, the weight first falling at 60 rad/s, assistance from t = 0.
    Damping,
    /// Sec. 4.5: no auxiliary weight, at rest; the operator's hand is the manual force.
    Free,
}

/// A named scenario: the loop's parameters, how long it runs, and its protocol.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scenario {
    /// Stable identifier (`fig7a`, …), as the CLI's and the page's presets use.
    pub id: &'static str,
    /// What the paper calls it.
    pub title: &'static str,
    /// The protocol.
    pub protocol: Protocol,
    /// Everything else.
    pub params: LoopParams,
    /// Record length.
    pub duration_s: f64,
    /// What the paper read from the record.
    pub readout: Readout,
    /// The figure the record is drawn in.
    pub figure: Option<Figure>,
}

/// Where the weight starts: 0.5 m below the top stop, leaving 5.5 m of cord below it.
pub const START_THETA_RAD: f64 = 50.0;

impl Scenario {
    /// A scenario for `gains` under eq. (16) with the given protocol and sensors.
    pub fn variable(
        id: &'static str,
        title: &'static str,
        protocol: Protocol,
        gains: Compensation,
        duration_s: f64,
    ) -> Self {
        let (winch, omega0) = match protocol {
            Protocol::Step => (WinchParams::with_aux_weight(), 0.0),
            Protocol::Damping => (WinchParams::default(), paper::FIG8_INITIAL_VELOCITY_RAD_S),
            Protocol::Free => (WinchParams::default(), 0.0),
        };
        Self {
            id,
            title,
            protocol,
            params: LoopParams {
                winch,
                law: AssistLaw::Variable(gains),
                initial_theta_rad: START_THETA_RAD,
                initial_omega_rad_s: omega0,
                ..LoopParams::default()
            },
            duration_s,
            readout: Readout::None,
            figure: None,
        }
    }

    /// The same scenario with other sensors.
    pub fn with_sensors(mut self, sensors: SensorParams) -> Self {
        self.params.sensors = sensors;
        self
    }

    /// The compensation gains of this scenario (eq. 16), or the equivalent of eq. (13).
    pub fn gains(&self) -> Option<Compensation> {
        match self.params.law {
            AssistLaw::Variable(c) => Some(c),
            AssistLaw::GainVoltage { gain } => Some(AssistLaw::equivalent_compensation(gain)),
            _ => None,
        }
    }

    /// The theory of eqs. (23)-(26) for this scenario, where its law has gains.
    pub fn theory(&self) -> Option<AssistedWinch> {
        self.gains()
            .map(|g| AssistedWinch::new(&self.params.winch, g))
    }

    /// The theory curve: eq. (23) for a step, eq. (26) for damping.
    pub fn theory_velocity(&self, t_s: f64) -> Option<f64> {
        let th = self.theory()?;
        Some(match self.protocol {
            Protocol::Step => th.step_velocity(self.params.winch.aux_weight_torque_nm(), t_s),
            Protocol::Damping => th.damping_velocity(self.params.initial_omega_rad_s, t_s),
            Protocol::Free => return None,
        })
    }

    /// Runs the scenario with no hand on the weight.
    pub fn run(&self) -> Result<Vec<Sample>, ParamError> {
        run(self.params, Hand::Free, self.duration_s)
    }

    /// The same scenario on a rig whose D/A has this offset (in LSB) and which was calibrated
    /// through it: J and F_b solved again so that its own Fig. 7(a) reads 61 and 28
    /// ([`crate::calibration::calibrate`]). The scenario's weights, friction and hats' errors
    /// are kept.
    pub fn recalibrated(&self, offset_lsb: f64) -> Result<Self, ParamError> {
        let mut sensors = self.params.sensors;
        sensors.dac_offset_lsb = offset_lsb;
        let cal = crate::calibration::calibrate(&sensors)?;
        Ok(self.calibrated_at(offset_lsb, &cal))
    }

    /// The same scenario with this D/A offset and the calibration solved through it (what
    /// [`Self::recalibrated`] solves, given once for many scenarios).
    pub fn calibrated_at(&self, offset_lsb: f64, cal: &crate::calibration::Calibration) -> Self {
        let mut sc = *self;
        sc.params.sensors.dac_offset_lsb = offset_lsb;
        cal.apply(&mut sc.params.winch);
        sc
    }

    /// The scenario and its [`Self::recalibrated`] copies at each of [`BAND_OFFSETS_LSB`]:
    /// the runs a quantisation band is taken over.
    pub fn band_scenarios(&self) -> Result<Vec<Self>, ParamError> {
        let cals = crate::calibration::band_calibrations(&self.params.sensors)?;
        Ok(self.band_scenarios_with(&cals))
    }

    /// [`Self::band_scenarios`] with the offsets' calibrations solved once
    /// ([`crate::calibration::band_calibrations`]), for many scenarios of one sensor chain.
    pub fn band_scenarios_with(
        &self,
        cals: &[(f64, crate::calibration::Calibration)],
    ) -> Vec<Self> {
        std::iter::once(*self)
            .chain(cals.iter().map(|(o, c)| self.calibrated_at(*o, c)))
            .collect()
    }

    /// The quantisation band of a metric: its range over [`Self::band_scenarios`], the nominal
    /// run and the runs of the rig calibrated through a D/A offset at each of
    /// [`BAND_OFFSETS_LSB`]. `None` where a run has no value.
    pub fn quantisation_band(
        &self,
        metric: impl Fn(&[Sample]) -> Option<f64>,
    ) -> Result<Option<(f64, f64)>, ParamError> {
        let mut range: Option<(f64, f64)> = None;
        for sc in self.band_scenarios()? {
            let Some(v) = metric(&sc.run()?) else {
                return Ok(None);
            };
            range = Some(range.map_or((v, v), |(lo, hi)| (lo.min(v), hi.max(v))));
        }
        Ok(range)
    }
}

/// The D/A offsets (in LSB) over which a quantisation band is taken, besides the nominal 0: a
/// trimmed converter's offset lies within ±½ LSB, which shifts every D/A level by as much, so a
/// steady state that sits on one D/A level moves across its whole band. Each offset's rig is
/// calibrated through its own D/A ([`Scenario::recalibrated`]), as the paper's rig was
/// calibrated through its one converter.
pub const BAND_OFFSETS_LSB: [f64; 4] = [-0.5, -0.25, 0.25, 0.5];

/// Longest record [`run`] makes (a minute of samples is 230,000 rows).
pub const MAX_RUN_S: f64 = 600.0;

/// Runs a loop for `duration_s` (in [0, [`MAX_RUN_S`]]), recording every control period: one
/// sample per period, the first at t = 0.
pub fn run(params: LoopParams, hand: Hand, duration_s: f64) -> Result<Vec<Sample>, ParamError> {
    run_recording(params, hand, duration_s, |s| *s)
}

/// [`run`], keeping only each sample's (t, recorded θ̇): what the stability criteria read
/// ([`VelocityRecord`]), a tenth of the memory.
pub fn run_velocities(
    params: LoopParams,
    hand: Hand,
    duration_s: f64,
) -> Result<Vec<(f64, f64)>, ParamError> {
    run_recording(params, hand, duration_s, |s| (s.t_s, s.omega_meas_rad_s))
}

/// The run, keeping `keep` of each sample.
fn run_recording<T>(
    params: LoopParams,
    hand: Hand,
    duration_s: f64,
    keep: impl Fn(&Sample) -> T,
) -> Result<Vec<T>, ParamError> {
    crate::error::check_range("duration_s", duration_s, 0.0, MAX_RUN_S)?;
    let mut lp = ClosedLoop::new(params)?;
    let n = (duration_s / params.sensors.control_period_s).ceil() as usize;
    let mut out = Vec::with_capacity(n + 1);
    // `step` advances at most MAX_STEP_S a call (a stalled page must not freeze): go in chunks.
    let mut left = duration_s;
    while left > 0.0 {
        let dt = left.min(crate::closed_loop::MAX_STEP_S);
        lp.step_recording(hand, dt, |s| out.push(keep(s)));
        left -= dt;
    }
    Ok(out)
}
