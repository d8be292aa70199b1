//! The paper-versus-model table of Sec. 4: every reported number beside the model's value
//! (measured from the simulated A/D record) and the theory's (eqs. 23-26 or the linear loop).

use crate::closed_loop::{LoopParams, Sample};
use crate::detector::HatErrors;
use crate::error::ParamError;
use crate::experiments::{self as ex, Scenario};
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
    /// The paper's value, where it reports one.
    pub paper: Option<f64>,
    /// The model's value.
    pub model: Option<f64>,
    /// The theory's value.
    pub theory: Option<f64>,
    /// Why model and paper differ, where they do by more than the reading tolerance.
    pub note: &'static str,
}

impl Row {
    /// (model − paper) / paper, where both exist and the paper's value is not zero.
    pub fn relative_deviation(&self) -> Option<f64> {
        match (self.paper, self.model) {
            (Some(p), Some(m)) if p != 0.0 => Some((m - p) / p),
            _ => None,
        }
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

impl Record {
    fn new(scenario: Scenario) -> Result<Self, ParamError> {
        Ok(Self {
            samples: scenario.run()?,
            scenario,
        })
    }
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

/// Note for the hunting limit, which the default model places above the paper's.
pub const HUNTING_NOTE: &str = "with exact hats the filter lag alone cannot hunt below alpha = J/J_hat = 1 (small-gain); the paper's 0.9-0.95 needs J_hat > J, see the J_hat-with-aux row";

fn row(
    id: &str,
    quantity: &str,
    unit: &'static str,
    paper: Option<f64>,
    model: Option<f64>,
    theory: Option<f64>,
    note: &'static str,
) -> Row {
    Row {
        id: id.to_string(),
        quantity: quantity.to_string(),
        unit,
        paper,
        model,
        theory,
        note,
    }
}

/// Runs every experiment and builds the table.
pub fn reproduce() -> Result<Reproduction, ParamError> {
    let mut rows = Vec::new();
    let mut records = Vec::new();

    for sc in ex::presets() {
        let r = Record::new(sc)?;
        let prefix = sc.id.replace('-', "_");
        for m in ex::metrics(&sc, &r.samples) {
            let quantity = if m.source.is_empty() {
                m.label.to_string()
            } else {
                format!("{} ({})", m.label, m.source)
            };
            rows.push(row(
                &format!("{prefix}.{}", m.key),
                &quantity,
                m.unit,
                m.paper,
                m.model,
                m.theory,
                m.note,
            ));
        }
        if let Some(g) = sc.gains().filter(|_| sc.id.starts_with("fig9")) {
            let mode = theory::dominant_mode(
                &sc.params.winch,
                &sc.params.sensors,
                g.alpha,
                0.0,
                &LinearMismatch::default(),
            );
            rows.push(row(
                &format!("{prefix}.damping_ratio"),
                "damping ratio of the filter mode (linear loop)",
                "1",
                None,
                None,
                Some(mode.damping_ratio),
                "",
            ));
        }
        records.push(r);
    }

    let base = LoopParams::default();
    let w = WinchParams::with_aux_weight();
    let s = SensorParams::default();
    let lin0 = theory::stability_limit(&w, &s, 0.0, &LinearMismatch::default());
    let onset0 = ex::hunting_onset(0.0, &base)?;
    rows.push(row(
        "fig9.hunting_alpha",
        "onset of hunting, beta = 0 (alpha sweep)",
        "1",
        Some(paper::midpoint(paper::HUNTING_ALPHA_RANGE)),
        onset0.map(|o| o.alpha),
        lin0.map(|l| l.0),
        HUNTING_NOTE,
    ));
    rows.push(row(
        "fig9.hunting_frequency",
        "hunting frequency at onset, beta = 0",
        "Hz",
        Some(paper::midpoint(paper::HUNTING_FREQUENCY_RANGE_HZ)),
        onset0.map(|o| o.frequency_hz),
        lin0.map(|l| l.1),
        "the filter mode lies near 1.5*sqrt(1-beta) Hz; the paper saw 0.7-1.3 Hz",
    ));
    let lin5 = theory::stability_limit(&w, &s, 0.5, &LinearMismatch::default());
    let onset5 = ex::hunting_onset(0.5, &base)?;
    rows.push(row(
        "fig9.hunting_alpha_beta05",
        "onset of hunting, beta = 0.5",
        "1",
        Some(paper::midpoint(paper::HUNTING_ALPHA_RANGE)),
        onset5.map(|o| o.alpha),
        lin5.map(|l| l.0),
        HUNTING_NOTE,
    ));
    rows.push(row(
        "fig9.hunting_frequency_beta05",
        "hunting frequency at onset, beta = 0.5",
        "Hz",
        Some(paper::midpoint(paper::HUNTING_FREQUENCY_RANGE_HZ)),
        onset5.map(|o| o.frequency_hz),
        lin5.map(|l| l.1),
        "the filter mode lies near 1.5*sqrt(1-beta) Hz",
    ));
    // The documented mismatch: J_hat identified with the auxiliary weight on (Sec. 4.2's rig)
    // and used without it, J_hat/J = 1.608e-4/1.508e-4.
    let jerr = w.inertia_kg_m2() / WinchParams::default().inertia_kg_m2() - 1.0;
    let mismatched = LoopParams {
        hat_errors: HatErrors {
            inertia: jerr,
            ..HatErrors::default()
        },
        ..base
    };
    let onset_j = ex::hunting_onset(0.0, &mismatched)?;
    let lin_j = theory::stability_limit(
        &w,
        &s,
        0.0,
        &LinearMismatch {
            inertia: jerr,
            ..LinearMismatch::default()
        },
    );
    rows.push(row(
        "fig9.hunting_alpha_jhat_with_aux",
        "onset of hunting, beta = 0, J_hat 6.6 % high",
        "1",
        Some(paper::midpoint(paper::HUNTING_ALPHA_RANGE)),
        onset_j.map(|o| o.alpha),
        lin_j.map(|l| l.0),
        "explicit mismatch, not a default",
    ));

    let hand = ex::HandModel::default();
    for (id, name, gains) in ex::handling_cases() {
        let (e, _) = ex::manual_handling(gains, &hand)?;
        rows.push(row(
            &format!("handling.{id}.peak_force"),
            &format!("peak hand force, {name}"),
            "N",
            None,
            Some(e.peak_n),
            None,
            "",
        ));
        rows.push(row(
            &format!("handling.{id}.rms_force"),
            &format!("RMS hand force, {name}"),
            "N",
            None,
            Some(e.rms_n),
            None,
            "",
        ));
    }
    Ok(Reproduction { rows, records })
}
