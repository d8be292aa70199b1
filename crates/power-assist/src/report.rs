//! The paper-versus-model table of Sec. 4: every reported number beside the model's value
//! (measured from the simulated A/D record), its quantisation band, and the theory's (eqs.
//! 23-26 or the linear loop). Each row says whether the paper's number is a calibration input
//! of the model or an output of it.

use crate::closed_loop::{LoopParams, Sample};
use crate::detector::HatErrors;
use crate::error::ParamError;
use crate::experiments::{self as ex, Protocol, Role, Scenario};
use crate::paper;
use crate::plant::WinchParams;
use crate::sensors::SensorParams;
use crate::theory::{self, LinearMismatch};

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Stable id, `experiment.quantity`.
    pub id: String,
    /// What is measured.
    pub quantity: String,
    /// SI unit.
    pub unit: &'static str,
    /// Calibration input or output of the model.
    pub role: Role,
    /// The paper's value, where it reports one number.
    pub paper: Option<f64>,
    /// The paper's range, where it reports a range ("0.9-0.95") instead of one number.
    pub paper_range: Option<(f64, f64)>,
    /// The model's value, with the nominal D/A (offset 0).
    pub model: Option<f64>,
    /// Lowest model value over the quantisation band (D/A offsets of ±½ LSB), where computed.
    pub model_min: Option<f64>,
    /// Highest model value over the quantisation band.
    pub model_max: Option<f64>,
    /// The theory's value.
    pub theory: Option<f64>,
    /// Why model and paper differ, or what the row is.
    pub note: &'static str,
}

impl Row {
    fn new(id: &str, quantity: &str, unit: &'static str) -> Self {
        Self {
            id: id.to_string(),
            quantity: quantity.to_string(),
            unit,
            role: Role::Output,
            paper: None,
            paper_range: None,
            model: None,
            model_min: None,
            model_max: None,
            theory: None,
            note: "",
        }
    }

    /// The relative deviation of the model from the paper: (model − paper) / paper for a
    /// number, 0 inside a reported range and the distance to its nearer end outside. `None`
    /// for a calibration input (agreement there is by construction) or where either is missing.
    pub fn relative_deviation(&self) -> Option<f64> {
        if self.role == Role::Input {
            return None;
        }
        let m = self.model?;
        if let Some((lo, hi)) = self.paper_range {
            return Some(if m < lo {
                (m - lo) / lo
            } else if m > hi {
                (m - hi) / hi
            } else {
                0.0
            });
        }
        match self.paper {
            Some(p) if p != 0.0 => Some((m - p) / p),
            _ => None,
        }
    }

    /// Whether the quantisation band includes the paper's value (or overlaps its range).
    pub fn band_reaches_paper(&self) -> Option<bool> {
        let (lo, hi) = (self.model_min?, self.model_max?);
        let (plo, phi) = self.paper_range.or(self.paper.map(|p| (p, p)))?;
        Some(lo <= phi && hi >= plo)
    }
}

/// One recorded scenario with its theory curve, for the figures.
#[derive(Debug, Clone)]
pub struct Record {
    /// The scenario.
    pub scenario: Scenario,
    /// Its samples.
    pub samples: Vec<Sample>,
}

/// The full reproduction: the table and the records behind Figs. 7-9.
#[derive(Debug, Clone)]
pub struct Reproduction {
    /// The table's rows.
    pub rows: Vec<Row>,
    /// Records of every preset, in the paper's order.
    pub records: Vec<Record>,
}

/// The reading tolerance applied to the paper's numbers: about a line width on a figure.
pub const READING_TOLERANCE: f64 = 0.05;

/// Note for the sustained-instability rows.
pub const HUNTING_NOTE: &str = "sustained instability: with exact hats lags of gain <= 1 cannot destabilise below alpha = J/J_hat = 1 (small-gain); the paper's 0.9-0.95 is visible ringing, see fig9.ringing_alpha";

/// The table's id of a preset's metric, `experiment.quantity` (`fig7a.initial_rate`): the same
/// on the page's table as in `reproduce --json`.
pub fn metric_row_id(preset_id: &str, key: &str) -> String {
    format!("{}.{key}", preset_id.replace('-', "_"))
}

/// Runs every experiment and builds the table (about 2 s natively).
///
/// ```no_run
/// let rep = power_assist::report::reproduce().unwrap();
/// let row = rep.rows.iter().find(|r| r.id == "fig7b.final_velocity").unwrap();
/// // The paper's 58 rad/s lies just above the model's quantisation band.
/// assert!(row.model_max.unwrap() < 58.0);
/// ```
pub fn reproduce() -> Result<Reproduction, ParamError> {
    let (mut rows, records) = preset_rows()?;
    rows.extend(sweep_rows()?);
    rows.extend(gain_rows()?);
    rows.extend(handling_rows()?);
    Ok(Reproduction { rows, records })
}

/// The presets' metrics, each with its quantisation band, and Fig. 9's linear damping ratios.
fn preset_rows() -> Result<(Vec<Row>, Vec<Record>), ParamError> {
    let mut rows = Vec::new();
    let mut records = Vec::new();
    for sc in ex::presets() {
        let samples = sc.run()?;
        let mut band: Vec<Vec<ex::Metric>> = Vec::new();
        for offset in ex::BAND_OFFSETS_LSB {
            let mut shifted = sc;
            shifted.params.sensors.dac_offset_lsb = offset;
            band.push(ex::metrics(&shifted, &shifted.run()?));
        }
        for (i, m) in ex::metrics(&sc, &samples).into_iter().enumerate() {
            let values = band.iter().filter_map(|b| b.get(i).and_then(|x| x.model));
            let all: Vec<f64> = values.chain(m.model).collect();
            let quantity = if m.source.is_empty() {
                m.label.to_string()
            } else {
                format!("{} ({})", m.label, m.source)
            };
            rows.push(Row {
                role: m.role,
                paper: m.paper,
                model: m.model,
                model_min: all.iter().copied().reduce(f64::min),
                model_max: all.iter().copied().reduce(f64::max),
                theory: m.theory,
                note: m.note,
                ..Row::new(&metric_row_id(sc.id, m.key), &quantity, m.unit)
            });
        }
        if let Some(g) = sc.gains().filter(|_| sc.figure == Some(ex::Figure::Fig9)) {
            let mode = theory::dominant_mode(
                &sc.params.winch,
                &sc.params.sensors,
                g.alpha,
                0.0,
                &LinearMismatch::default(),
            );
            rows.push(Row {
                theory: Some(mode.damping_ratio),
                ..Row::new(
                    &metric_row_id(sc.id, "damping_ratio"),
                    "damping ratio of the filter mode (linear loop)",
                    "1",
                )
            });
        }
        records.push(Record {
            scenario: sc,
            samples,
        });
    }
    Ok((rows, records))
}

/// Rows of one α sweep: the ringing and the sustained-instability onsets with frequencies.
fn onset_rows(
    suffix: &str,
    what: &str,
    onsets: &ex::Onsets,
    linear: Option<(f64, f64)>,
    paper_frequency: bool,
) -> Vec<Row> {
    let alpha_range = Some(paper::HUNTING_ALPHA_RANGE);
    let f_range = paper_frequency.then_some(paper::HUNTING_FREQUENCY_RANGE_HZ);
    let f_note = if paper_frequency {
        "Fig. 9 (beta = 0): the filter mode lies near 1.5*sqrt(1-beta) Hz with the assumed 1 ms differentiator; the paper saw 0.7-1.3 Hz"
    } else {
        "the paper reports its frequency for Fig. 9's beta = 0 only"
    };
    let ringing_note =
        "visible ringing: >= 4 velocity reversals larger than 2 rad/s in the 8 s record";
    let (r, h) = (onsets.ringing, onsets.hunting);
    [
        (
            "ringing_alpha",
            "onset of visible ringing",
            alpha_range,
            r.map(|o| o.alpha),
            None,
            ringing_note,
        ),
        (
            "ringing_frequency",
            "ringing frequency at onset",
            f_range,
            r.map(|o| o.frequency_hz),
            None,
            f_note,
        ),
        (
            "hunting_alpha",
            "onset of sustained instability",
            alpha_range,
            h.map(|o| o.alpha),
            linear.map(|l| l.0),
            HUNTING_NOTE,
        ),
        (
            "hunting_frequency",
            "frequency at the instability",
            f_range,
            h.map(|o| o.frequency_hz),
            linear.map(|l| l.1),
            f_note,
        ),
    ]
    .into_iter()
    .map(|(key, quantity, paper_range, model, theory, note)| Row {
        paper_range,
        model,
        theory,
        note,
        ..Row::new(
            &format!("fig9.{key}{suffix}"),
            &format!("{quantity}, {what}"),
            if key.ends_with("alpha") { "1" } else { "Hz" },
        )
    })
    .collect()
}

/// Sec. 4.4's α sweeps: the step protocol at β = 0 and 0.5 with exact hats, and the damping
/// protocol (no auxiliary weight) with Ĵ identified with the auxiliary weight on.
fn sweep_rows() -> Result<Vec<Row>, ParamError> {
    let base = LoopParams::default();
    let s = SensorParams::default();
    let w = WinchParams::with_aux_weight();
    let exact = LinearMismatch::default();
    let mut rows = Vec::new();
    for (beta, suffix, what) in [
        (0.0, "", "step, beta = 0"),
        (0.5, "_beta05", "step, beta = 0.5"),
    ] {
        let onsets = ex::alpha_sweep(Protocol::Step, beta, &base)?;
        let linear = theory::stability_limit(&w, &s, beta, &exact);
        rows.extend(onset_rows(suffix, what, &onsets, linear, beta == 0.0));
    }
    // Where the mismatch is physical: Sec. 4.2's step tests identify J with the auxiliary weight
    // hanging; the damping tests of Sec. 4.3 run without it: Ĵ/J = 1.608e-4/1.508e-4.
    let jerr = w.inertia_kg_m2() / WinchParams::default().inertia_kg_m2() - 1.0;
    let mismatched = LoopParams {
        hat_errors: HatErrors {
            inertia: jerr,
            ..HatErrors::default()
        },
        ..base
    };
    let onsets = ex::alpha_sweep(Protocol::Damping, 0.0, &mismatched)?;
    let linear = theory::stability_limit(
        &WinchParams::default(),
        &s,
        0.0,
        &LinearMismatch {
            inertia: jerr,
            ..exact
        },
    );
    let what = "damping, beta = 0, J_hat identified with the auxiliary weight (6.6 % high)";
    rows.extend(onset_rows("_jhat_with_aux", what, &onsets, linear, true));
    Ok(rows)
}

/// Eq. (7) with the real sensor chain: the largest gain without visible ringing.
fn gain_rows() -> Result<Vec<Row>, ParamError> {
    let g = ex::max_stable_gain(&LoopParams::default())?;
    Ok(vec![Row {
        model: g,
        note: "eq. (7) is eq. (16) with alpha = beta = gamma = 1 - 1/G (eq. 11): at the first ringing G (+0.5) that alpha is near 0.95, where Fig. 9 rings too. The inertia part rings through the 10 Hz filter's lag as in Fig. 9, with the current monitor's one-sample delay on top; beyond it the weight hops between sticking and ringing",
        ..Row::new(
            "gain_current.max_stable_gain",
            "largest eq. (7) gain G without visible ringing (damping from 60 rad/s)",
            "1",
        )
    }])
}

/// Sec. 4.5's manual handling with the default hand, then the stop-ringing onset over the
/// stated range of hands.
fn handling_rows() -> Result<Vec<Row>, ParamError> {
    let mut rows = Vec::new();
    let hand = ex::HandModel::default();
    for (id, name, gains) in ex::handling_cases() {
        let (e, _) = ex::manual_handling(gains, &hand)?;
        for (key, what, value, unit) in [
            ("peak_force", "peak hand force while moving", e.peak_n, "N"),
            ("rms_force", "RMS hand force while moving", e.rms_n, "N"),
            (
                "hold_error",
                "RMS position error while holding",
                e.hold_error_rms_m,
                "m",
            ),
        ] {
            rows.push(Row {
                model: Some(value),
                ..Row::new(
                    &format!("handling.{id}.{key}"),
                    &format!("{what}, {name}"),
                    unit,
                )
            });
        }
    }
    for h in ex::hand_range() {
        let id = format!(
            "handling.hand_{}kg_{}n_per_m_{}n_s_per_m.stop_ringing_alpha",
            h.mass_kg, h.stiffness_n_per_m, h.damping_n_s_per_m
        );
        rows.push(Row {
            paper: Some(0.9),
            model: ex::stop_ringing_alpha(&h)?,
            note: "Sec. 4.5 felt oscillation on stopping at alpha = 0.9; null: no ringing up to alpha = 1.2. The hand's mass (unknown to J_hat) lowers the effective alpha, its damping damps the filter mode",
            ..Row::new(
                &id,
                &format!(
                    "smallest alpha (grid 0.05, beta = 0.8) ringing on stopping, hand {} kg, {} N/m, {} N s/m",
                    h.mass_kg, h.stiffness_n_per_m, h.damping_n_s_per_m
                ),
                "1",
            )
        });
    }
    Ok(rows)
}
