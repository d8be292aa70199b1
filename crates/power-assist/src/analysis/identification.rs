//! Where the hats come from (the paper's future work, Sec. 5 item 2): an excitation
//! experiment on the rig without the auxiliary weight, and linear least squares for Ĵ, F̂_b,
//! F̂_c and ĝ (and K̂_t given one known weight), with standard errors.
//!
//! The experiment: a soft position loop on the motor current keeps the weight near the middle
//! of its travel while a stated multisine or chirp current shakes it. The regression is eq. (1)
//! averaged over each control period, which holds exactly for a current held over the period:
//! K_t I_k = J (θ̇_k − θ̇_{k−1})/T + F_b (θ̇_k + θ̇_{k−1})/2 + F_c sgn θ̇ + g, with θ̇ the tacho
//! through its A/D (the differentiator is not used) and I the current monitor's reading. Every
//! series passes the same zero-phase low-pass, so the equation, linear in the parameters,
//! still holds; samples near a reversal are left out (static friction there is unknown), and
//! the rest are thinned to a rate at which the residuals are nearly independent, so that the
//! standard errors mean what they say.
//!
//! Static friction is not identifiable from sliding data: it acts only at rest, where the
//! record gives the inequality |K_t I − g| ≤ F_s and no equation; a regression that asks for
//! it is refused, naming it.

use std::fmt;

use nalgebra::{DMatrix, DVector};

use crate::closed_loop::Sample;
use crate::error::{check_positive, check_range, ParamError};
use crate::plant::{Contact, PlantInput, Winch, WinchParams};
use crate::sensors::{Actuator, LowPass, SensorChain, SensorParams};

/// The excitation's waveform.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Waveform {
    /// Eight sines log-spaced over the band, Schroeder phases (a low crest factor), scaled so
    /// that their sum peaks at the amplitude.
    #[default]
    Multisine,
    /// A sine swept logarithmically from the band's low end to its high end.
    Chirp,
}

impl Waveform {
    /// The waveform of a name (`multisine`, `chirp`).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "multisine" => Some(Self::Multisine),
            "chirp" => Some(Self::Chirp),
            _ => None,
        }
    }
}

/// Sines in the multisine.
const MULTISINE_LINES: usize = 8;

/// The excitation experiment. `Default`: a 0.5 A multisine over 0.2-4 Hz for 20 s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excitation {
    /// The waveform.
    pub waveform: Waveform,
    /// Peak of the excitation current (0.05-9.8 A, the amplifier's limit). 0.5 A is 56 mN m,
    /// five times the static friction, so the weight slides through most of the record.
    pub amplitude_a: f64,
    /// Low end of the band (0.05-20 Hz; 0.2 Hz is below the loop's 1 Hz spring mode).
    pub low_hz: f64,
    /// High end of the band (above the low end, to 20 Hz; at 4 Hz inertia dominates).
    pub high_hz: f64,
    /// Length of the record (2-120 s).
    pub duration_s: f64,
    /// The position loop's stiffness (experiment design: 0.05 A/rad, 5.6 mN m/rad, a 1 Hz
    /// spring with the rig's inertia; gravity sags it 17 rad, 0.17 m, from mid-travel).
    pub stiffness_a_per_rad: f64,
    /// The position loop's damping (experiment design: 0.005 A s/rad, ζ ≈ 0.3).
    pub damping_a_s_per_rad: f64,
    /// Cut-off of the zero-phase low-pass every series passes (20 Hz, five times the band's
    /// top; the regression thins to 4 × 20 = 80 samples a second).
    pub filter_hz: f64,
}

impl Default for Excitation {
    fn default() -> Self {
        Self {
            waveform: Waveform::Multisine,
            amplitude_a: 0.5,
            low_hz: 0.2,
            high_hz: 4.0,
            duration_s: 20.0,
            stiffness_a_per_rad: 0.05,
            damping_a_s_per_rad: 0.005,
            filter_hz: 20.0,
        }
    }
}

impl Excitation {
    /// Validates every field.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_range(
            "amplitude_a",
            self.amplitude_a,
            0.05,
            crate::paper::PEAK_CURRENT_A,
        )?;
        check_range("low_hz", self.low_hz, 0.05, 20.0)?;
        check_range("high_hz", self.high_hz, self.low_hz, 20.0)?;
        check_range("duration_s", self.duration_s, 2.0, 120.0)?;
        check_range("stiffness_a_per_rad", self.stiffness_a_per_rad, 0.0, 10.0)?;
        check_range("damping_a_s_per_rad", self.damping_a_s_per_rad, 0.0, 1.0)?;
        check_range("filter_hz", self.filter_hz, 1.0, 200.0)
    }

    /// The excitation current at `t_s` (the multisine's peak is found anew: for one value).
    pub fn current_a(&self, t_s: f64) -> f64 {
        self.current_with_peak(t_s, self.multisine_peak())
    }

    /// The excitation current at `t_s`, given the unscaled multisine's peak.
    fn current_with_peak(&self, t_s: f64, peak: f64) -> f64 {
        let tau = std::f64::consts::TAU;
        match self.waveform {
            Waveform::Multisine => self.amplitude_a * multisine(self, t_s) / peak,
            Waveform::Chirp => {
                // Log sweep: phase = 2π f0 L (r^(t/L) − 1) / ln r, r = f1/f0.
                let (f0, f1, len) = (self.low_hz, self.high_hz, self.duration_s);
                let ratio = f1 / f0;
                let phase = if (ratio - 1.0).abs() < 1e-12 {
                    tau * f0 * t_s
                } else {
                    tau * f0 * len * (ratio.powf(t_s / len) - 1.0) / ratio.ln()
                };
                self.amplitude_a * phase.sin()
            }
        }
    }

    /// The unscaled multisine's peak over its slowest period (sampled at 1 ms).
    fn multisine_peak(&self) -> f64 {
        let span = (1.0 / self.low_hz).min(self.duration_s);
        (0..=(span * 1000.0) as usize)
            .map(|k| multisine(self, k as f64 * 1e-3).abs())
            .fold(1e-12, f64::max)
    }
}

/// The unscaled multisine: unit sines at log-spaced frequencies with Schroeder's phases
/// φ_k = −π k (k − 1) / N.
fn multisine(e: &Excitation, t_s: f64) -> f64 {
    let n = MULTISINE_LINES;
    (0..n)
        .map(|k| {
            let f = e.low_hz * (e.high_hz / e.low_hz).powf(k as f64 / (n - 1) as f64);
            let phi = -std::f64::consts::PI * (k * (k + 1)) as f64 / n as f64;
            (std::f64::consts::TAU * f * t_s + phi).sin()
        })
        .sum()
}

/// What identification can refuse, naming the cause.
#[derive(Debug, Clone, PartialEq)]
pub enum IdentifyError {
    /// A parameter out of range.
    Param(ParamError),
    /// The regression cannot separate this parameter from the others.
    NotIdentifiable {
        /// The parameter.
        parameter: &'static str,
        /// Why, in words.
        reason: &'static str,
    },
    /// Too little usable record.
    TooShort {
        /// Seconds of record kept.
        kept_s: f64,
        /// Why the record was cut.
        reason: String,
    },
}

impl fmt::Display for IdentifyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Param(e) => write!(f, "{e}"),
            Self::NotIdentifiable { parameter, reason } => {
                write!(
                    f,
                    "{parameter} cannot be identified from this record: {reason}"
                )
            }
            Self::TooShort { kept_s, reason } => write!(
                f,
                "only {kept_s:.2} s of record is usable ({reason}); at least 2 s is needed"
            ),
        }
    }
}

impl std::error::Error for IdentifyError {}

impl From<ParamError> for IdentifyError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}

/// One experiment's record, as the computer saw it.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// The control period.
    pub period_s: f64,
    /// θ̇: the tacho through its A/D, one per period.
    pub omega_rad_s: Vec<f64>,
    /// The current monitor's reading of the current held over the period ending at the sample.
    pub current_a: Vec<f64>,
    /// Why the record was cut short, if it was.
    pub note: Option<String>,
}

impl Record {
    /// The record of a closed-loop run (the loop's samples, one per control period): the
    /// tacho's A/D reading, and the current as the detector read it (T̂_m's reading over the
    /// detector's K̂_t `hat_kt_nm_per_a`).
    pub fn of_samples<'a>(
        samples: impl IntoIterator<Item = &'a Sample>,
        period_s: f64,
        hat_kt_nm_per_a: f64,
    ) -> Self {
        let (omega_rad_s, current_a) = samples
            .into_iter()
            .map(|s| {
                (
                    s.omega_meas_rad_s,
                    s.motor_torque_reading_nm / hat_kt_nm_per_a,
                )
            })
            .unzip();
        Self {
            period_s,
            omega_rad_s,
            current_a,
            note: None,
        }
    }

    /// Refused, naming what is wrong, unless a period > 0 and two series of finite numbers
    /// of one length.
    fn validate(&self) -> Result<(), IdentifyError> {
        check_positive("period_s", self.period_s)?;
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if self.omega_rad_s.len() != self.current_a.len()
            || !finite(&self.omega_rad_s)
            || !finite(&self.current_a)
        {
            return Err(IdentifyError::Param(ParamError::Inconsistent {
                rule: "a record's velocities and currents must be finite numbers, one of each per period",
            }));
        }
        Ok(())
    }
}

/// Where the weight starts: the middle of the cord's travel.
fn mid_travel(w: &WinchParams) -> f64 {
    0.5 * w.floor_angle_rad()
}

/// Runs the excitation on the rig `winch` (its auxiliary weight is hung if it has one) with
/// `sensors`. Stops early, saying why, if the weight reaches a stop or the command reaches the
/// amplifier's limit.
pub fn run_excitation(
    e: &Excitation,
    winch: WinchParams,
    sensors: SensorParams,
) -> Result<Record, IdentifyError> {
    e.validate()?;
    let theta0 = mid_travel(&winch);
    let mut plant = Winch::new(winch, theta0)?;
    plant.reset();
    let mut chain = SensorChain::new(&sensors, Actuator::of(&sensors), 0);
    chain.reset(theta0, 0.0, 0.0);
    let (period, substeps) = (sensors.control_period_s, sensors.substeps);
    let h = period / f64::from(substeps);
    let n = (e.duration_s / period).round() as usize;
    let mut rec = Record {
        period_s: period,
        omega_rad_s: Vec::with_capacity(n),
        current_a: Vec::with_capacity(n),
        note: None,
    };
    let mut current = 0.0;
    let peak = e.multisine_peak();
    // A hung weight's pull, which the winch takes as a manual torque (its inertia is the
    // plant's).
    let pull_nm = winch.aux_weight_torque_nm();
    for k in 0..n {
        let t = k as f64 * period;
        let st = plant.state();
        let r = chain.sample(
            st.theta_rad,
            st.omega_rad_s,
            plant.acceleration_rad_s2(),
            current,
            t,
        );
        let command = e.stiffness_a_per_rad * (theta0 - st.theta_rad)
            - e.damping_a_s_per_rad * r.omega_ad
            + e.current_with_peak(t, peak);
        let stop = Stop {
            at_a_stop: matches!(st.contact, Contact::AtTop | Contact::AtFloor),
            velocity_saturated: chain.velocity_saturated(r.tacho_v),
            command_saturated: command.abs() >= sensors.current_limit_a,
        };
        if let Some(note) = stop.note(t, sensors.current_limit_a) {
            rec.note = Some(note);
            break;
        }
        rec.omega_rad_s.push(r.omega_ad);
        rec.current_a.push(r.current_ad);
        (_, current) = chain.output(command / sensors.amplifier_gain_a_per_v, 0.0);
        let input = PlantInput {
            motor_torque_nm: sensors.torque_constant_nm_per_a * current,
            manual_torque_nm: pull_nm,
        };
        integrate(&mut plant, &mut chain, input, sensors.substeps, h);
    }
    let kept = rec.omega_rad_s.len() as f64 * period;
    if kept < 2.0 {
        return Err(IdentifyError::TooShort {
            kept_s: kept,
            reason: rec.note.clone().unwrap_or_default(),
        });
    }
    Ok(rec)
}

/// What ends an excitation early: a stop of the travel, the tacho's A/D at its range (the
/// regression would read a clipped θ̇), or a command at the amplifier's limit.
struct Stop {
    at_a_stop: bool,
    velocity_saturated: bool,
    command_saturated: bool,
}

impl Stop {
    /// The note for the record, if the run must end at `t_s`.
    fn note(&self, t_s: f64, limit_a: f64) -> Option<String> {
        if self.at_a_stop {
            Some(format!(
                "the weight reached a stop of the cord's travel at {t_s:.2} s"
            ))
        } else if self.velocity_saturated {
            Some(format!("the velocity A/D saturated at {t_s:.2} s"))
        } else if self.command_saturated {
            Some(format!(
                "the command reached the amplifier's {limit_a} A limit at {t_s:.2} s"
            ))
        } else {
            None
        }
    }
}

/// The plant under a held input for `substeps` steps of `h`, the differentiator following.
fn integrate(plant: &mut Winch, chain: &mut SensorChain, input: PlantInput, substeps: u32, h: f64) {
    for _ in 0..substeps {
        plant.step(input, h);
        let s = plant.state();
        chain.follow(s.theta_rad, s.omega_rad_s, h);
    }
}

/// Identified values with their standard errors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Ĵ.
    pub inertia_kg_m2: f64,
    /// F̂_b.
    pub viscous_nm_s_per_rad: f64,
    /// F̂_c (the dynamic level).
    pub coulomb_nm: f64,
    /// ĝ (negative: the weight pulls θ positive).
    pub gravity_nm: f64,
    /// K̂_t, where a known weight was used; else the value assumed.
    pub torque_constant_nm_per_a: f64,
}

impl Estimate {
    /// The four parameters from the regression's coefficients (per ampere) times K̂_t, with
    /// `torque_constant` in the fifth place.
    fn from_coefficients(c: &DVector<f64>, kt: f64, torque_constant: f64) -> Self {
        Self {
            inertia_kg_m2: c[0] * kt,
            viscous_nm_s_per_rad: c[1] * kt,
            coulomb_nm: c[2] * kt,
            gravity_nm: c[3] * kt,
            torque_constant_nm_per_a: torque_constant,
        }
    }
}

/// The result of an identification.
#[derive(Debug, Clone, PartialEq)]
pub struct Identification {
    /// The values.
    pub value: Estimate,
    /// Their standard errors from the residual covariance (K̂_t's is 0 when it was assumed).
    pub std: Estimate,
    /// Samples in the regression after leaving out reversals and thinning.
    pub samples_used: usize,
    /// RMS residual of the regression (A when K̂_t was identified, else N m).
    pub residual_rms: f64,
    /// Whether K̂_t was identified.
    pub torque_constant_identified: bool,
    /// Notes on the record (cut short, and why).
    pub notes: Vec<String>,
}

/// Rows of the regression before thinning: filtered regressors and the filtered output.
struct Rows {
    x: Vec<[f64; 5]>,
    y: Vec<f64>,
    keep: Vec<bool>,
}

/// The velocity below which a sample counts as at rest (3 A/D steps, as the loop's band).
const REST_BAND_RAD_S: f64 = 0.1;

/// The regression rows of one record: [θ̈, θ̇, sgn θ̇, 1, known torque], output the current.
/// `known` is the known weight's torque per unit θ̈ and its gravity torque, if one is hung.
fn rows(rec: &Record, e: &Excitation, known: Option<(f64, f64)>) -> Rows {
    let t = rec.period_s;
    let w = &rec.omega_rad_s;
    let n = w.len();
    let mut series: [Vec<f64>; 6] = Default::default();
    for k in 1..n {
        let accel = (w[k] - w[k - 1]) / t;
        let vel = 0.5 * (w[k] + w[k - 1]);
        let sign = if vel.abs() < REST_BAND_RAD_S {
            0.0
        } else {
            vel.signum()
        };
        let k_known = known.map_or(0.0, |(inertia, gravity)| inertia * accel + gravity);
        for (s, v) in series
            .iter_mut()
            .zip([accel, vel, sign, 1.0, k_known, rec.current_a[k]])
        {
            s.push(v);
        }
    }
    for s in &mut series {
        zero_phase(s, e.filter_hz, t);
    }
    let m = n.saturating_sub(1);
    let keep = sliding_mask(w, t);
    let x = (0..m)
        .map(|k| {
            [
                series[0][k],
                series[1][k],
                series[2][k],
                series[3][k],
                series[4][k],
            ]
        })
        .collect();
    Rows {
        x,
        y: series[5].clone(),
        keep,
    }
}

/// Which regression rows to keep: none within the filter's reach (0.1 s) of a sample at rest,
/// none in the first and last 0.5 s (the filter's edges).
fn sliding_mask(w: &[f64], period_s: f64) -> Vec<bool> {
    let reach = (0.1 / period_s).ceil() as usize;
    let edge = (0.5 / period_s).ceil() as usize;
    let m = w.len().saturating_sub(1);
    let mut keep = vec![true; m];
    for k in 0..m {
        let v = 0.5 * (w[k + 1] + w[k]);
        if v.abs() < REST_BAND_RAD_S {
            let (from, to) = (k.saturating_sub(reach), (k + reach + 1).min(m));
            keep[from..to].fill(false);
        }
        if k < edge || k + edge >= m {
            keep[k] = false;
        }
    }
    keep
}

/// Forward-backward 2nd-order Butterworth: no phase shift, the same filter on every series.
fn zero_phase(x: &mut [f64], cutoff_hz: f64, period_s: f64) {
    for _ in 0..2 {
        let mut lp = LowPass::new(cutoff_hz, period_s, false);
        if let Some(first) = x.first() {
            lp.reset_to(*first);
        }
        for v in x.iter_mut() {
            *v = lp.step(*v);
        }
        x.reverse();
    }
}

/// The parameters' names, in the regression's column order.
const NAMES: [&str; 5] = [
    "inertia",
    "viscous friction",
    "Coulomb friction",
    "gravity",
    "torque constant",
];

/// Linear least squares y ≈ X θ by the normal equations of the column-scaled X, solved by
/// Cholesky, with the covariance σ² (XᵀX)⁻¹, σ² = RSS / (N − p). A column whose part not
/// explained by the columns before it is under 1e-6 of its norm (a Cholesky pivot under 1e-12)
/// is refused, naming its parameter: its regressor is a combination of the others.
fn least_squares(
    x: &DMatrix<f64>,
    y: &DVector<f64>,
    names: &[&'static str],
) -> Result<(DVector<f64>, DVector<f64>, f64), IdentifyError> {
    let (n, p) = x.shape();
    let scale = DVector::from_iterator(p, x.column_iter().map(|c| c.norm().max(1e-300)));
    let mut xs = x.clone();
    for (j, mut c) in xs.column_iter_mut().enumerate() {
        c /= scale[j];
    }
    let a = xs.transpose() * &xs;
    // Cholesky a = L Lᵀ, by columns; the pivot is 1 − (the column's explained share).
    let mut l = DMatrix::<f64>::zeros(p, p);
    for j in 0..p {
        let pivot = a[(j, j)] - (0..j).map(|k| l[(j, k)].powi(2)).sum::<f64>();
        if pivot.is_nan() || pivot <= 1e-12 {
            return Err(IdentifyError::NotIdentifiable {
                parameter: names[j],
                reason: "its regressor is (nearly) a combination of the others",
            });
        }
        l[(j, j)] = pivot.sqrt();
        for i in j + 1..p {
            let dot: f64 = (0..j).map(|k| l[(i, k)] * l[(j, k)]).sum();
            l[(i, j)] = (a[(i, j)] - dot) / l[(j, j)];
        }
    }
    // (XᵀX)⁻¹ column by column, from L.
    let solve = |b: &DVector<f64>| {
        let mut z = b.clone();
        for i in 0..p {
            z[i] = (z[i] - (0..i).map(|k| l[(i, k)] * z[k]).sum::<f64>()) / l[(i, i)];
        }
        for i in (0..p).rev() {
            z[i] = (z[i] - (i + 1..p).map(|k| l[(k, i)] * z[k]).sum::<f64>()) / l[(i, i)];
        }
        z
    };
    let theta_s = solve(&(xs.transpose() * y));
    let resid = y - &xs * &theta_s;
    let dof = n.saturating_sub(p).max(1) as f64;
    let sigma2 = resid.norm_squared() / dof;
    let mut std = DVector::zeros(p);
    for j in 0..p {
        let inv_col = solve(&DVector::from_fn(p, |i, _| if i == j { 1.0 } else { 0.0 }));
        std[j] = (sigma2 * inv_col[j]).sqrt() / scale[j];
    }
    let theta = theta_s.component_div(&scale);
    Ok((theta, std, (resid.norm_squared() / n.max(1) as f64).sqrt()))
}

/// Stacks the kept rows of `parts`, every `thin`-th, into X (with `columns` of the five) and y.
fn stack(parts: &[Rows], columns: &[usize], thin: usize) -> (DMatrix<f64>, DVector<f64>) {
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for r in parts {
        let kept: Vec<usize> = (0..r.y.len()).filter(|k| r.keep[*k]).collect();
        for k in kept.into_iter().step_by(thin.max(1)) {
            xs.extend(columns.iter().map(|c| r.x[k][*c]));
            ys.push(r.y[k]);
        }
    }
    let n = ys.len();
    (
        DMatrix::from_row_slice(n, columns.len(), &xs),
        DVector::from_vec(ys),
    )
}

/// What [`identify`] runs. `Default`: the default excitation on Sec. 4.1's rig and sensors,
/// K̂_t assumed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Experiment {
    /// The excitation.
    pub excitation: Excitation,
    /// The rig (without its auxiliary weight: the regression is for the bare rig).
    pub winch: WinchParams,
    /// The sensors.
    pub sensors: SensorParams,
    /// A known weight (kg) for a second run, which identifies K̂_t; `None` assumes K̂_t is
    /// the motor's data-sheet value (Table 1).
    pub known_mass_kg: Option<f64>,
}

impl Experiment {
    /// The rig without its auxiliary weight or a hand: what the regression identifies.
    fn bare_rig(&self) -> WinchParams {
        WinchParams {
            aux_mass_kg: 0.0,
            hand_mass_kg: 0.0,
            ..self.winch
        }
    }

    /// Keep every n-th sliding row: 4 per period of the filter's cut-off (80 a second at
    /// 20 Hz), where the filtered residuals are nearly independent.
    fn thinning(&self) -> usize {
        (1.0 / (self.sensors.control_period_s * 4.0 * self.excitation.filter_hz)).floor() as usize
    }
}

/// Runs the experiment (twice with a known weight) and the regression.
pub fn identify(x: &Experiment) -> Result<Identification, IdentifyError> {
    let bare = x.bare_rig();
    let e = &x.excitation;
    let mut notes = Vec::new();
    let first = run_excitation(e, bare, x.sensors)?;
    notes.extend(first.note.clone());
    let mut parts = vec![rows(&first, e, None)];
    if let Some(m) = x.known_mass_kg {
        check_range("known_mass_kg", m, 0.01, 2.0)?;
        let loaded = WinchParams {
            aux_mass_kg: m,
            ..bare
        };
        let rec = run_excitation(e, loaded, x.sensors)?;
        notes.extend(rec.note.clone());
        let r = bare.drum_radius_m;
        parts.push(rows(&rec, e, Some((m * r * r, -m * bare.gravity_m_s2 * r))));
    }
    finish(&parts, x, x.thinning(), notes)
}

/// Identifies the rig from a record of normal use (a student's own drag on the page) by the
/// same regression as [`identify`], on whatever moved the weight. `winch` is the rig as it
/// was: a hung auxiliary weight is known (its mass is stated), so its pull is moved to the
/// measured side, and the values are the whole rig's (Ĵ with the hung weight, ĝ the main
/// weight's). A hand is not in the model: with a hand on the weight each value takes the part
/// of the hand's torque its regressor explains (a steady pull reads as gravity, a pull that
/// follows the motion as friction or inertia), and the standard errors, which assume a
/// model that fits, do not cover it.
pub fn identify_record(
    rec: &Record,
    winch: WinchParams,
    sensors: SensorParams,
) -> Result<Identification, IdentifyError> {
    rec.validate()?;
    let x = Experiment {
        excitation: Excitation::default(),
        winch,
        sensors,
        known_mass_kg: None,
    };
    let pull_a = winch.aux_weight_torque_nm() / sensors.torque_constant_nm_per_a;
    let moved = Record {
        current_a: rec.current_a.iter().map(|i| i + pull_a).collect(),
        ..rec.clone()
    };
    let notes = rec.note.iter().cloned().collect();
    finish(
        &[rows(&moved, &x.excitation, None)],
        &x,
        x.thinning(),
        notes,
    )
}

/// The regression over the rows; K̂_t from the known-weight column, else assumed.
fn finish(
    parts: &[Rows],
    x: &Experiment,
    thin: usize,
    notes: Vec<String>,
) -> Result<Identification, IdentifyError> {
    let with_kt = x.known_mass_kg.is_some();
    let columns: Vec<usize> = if with_kt {
        vec![0, 1, 2, 3, 4]
    } else {
        vec![0, 1, 2, 3]
    };
    let names: Vec<&'static str> = columns.iter().map(|c| NAMES[*c]).collect();
    let (xm, ym) = stack(parts, &columns, thin);
    if ym.len() < 4 * columns.len() {
        return Err(IdentifyError::TooShort {
            kept_s: ym.len() as f64 * thin as f64 * x.sensors.control_period_s,
            reason: "the weight was at rest or reversing for most of the record".into(),
        });
    }
    let (theta, std, rms) = least_squares(&xm, &ym, &names)?;
    // The regression is in amperes: I = (1/K_t)(J θ̈ + F_b θ̇ + F_c s + g + known).
    let (kt, kt_std) = if with_kt {
        (1.0 / theta[4], std[4] / theta[4].powi(2))
    } else {
        (x.sensors.torque_constant_nm_per_a, 0.0)
    };
    // A parameter's error is its coefficient's error times K̂_t (K̂_t's own error aside: it
    // scales every parameter alike and is reported on its own).
    Ok(Identification {
        value: Estimate::from_coefficients(&theta, kt, kt),
        std: Estimate::from_coefficients(&std, kt, kt_std),
        samples_used: ym.len(),
        residual_rms: if with_kt { rms } else { rms * kt },
        torque_constant_identified: with_kt,
        notes,
    })
}

/// Asks the same record for static friction beside the four: a column that is 1 at rest and 0
/// sliding. The regression keeps only sliding samples, so that column is all zeros and the
/// request is refused, naming static friction (the note at the top of this module). Were it
/// not, the five coefficients would be returned (in amperes per unit regressor).
pub fn identify_with_static_friction(x: &Experiment) -> Result<Vec<f64>, IdentifyError> {
    let e = &x.excitation;
    let rec = run_excitation(e, x.bare_rig(), x.sensors)?;
    let mut r = rows(&rec, e, None);
    // Column 4 becomes the static-friction indicator: 1 where the weight is at rest.
    for (k, row) in r.x.iter_mut().enumerate() {
        let v = 0.5 * (rec.omega_rad_s[k + 1] + rec.omega_rad_s[k]);
        row[4] = if v.abs() < REST_BAND_RAD_S { 1.0 } else { 0.0 };
    }
    let (xm, ym) = stack(&[r], &[0, 1, 2, 3, 4], x.thinning());
    let names = [NAMES[0], NAMES[1], NAMES[2], NAMES[3], "static friction"];
    let (theta, _, _) = least_squares(&xm, &ym, &names)?;
    Ok(theta.iter().copied().collect())
}
