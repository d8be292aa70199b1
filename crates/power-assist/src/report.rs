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
    let to = WinchParams::with_aux_weight().aux_weight_torque_nm();

    let g = Record::new(ex::gravity_only())?;
    rows.push(row(
        "gravity_only.final_velocity",
        "final velocity, gravity only",
        "rad/s",
        Some(paper::GRAVITY_ONLY_FINAL_VELOCITY_RAD_S),
        Some(ex::final_velocity(&g.samples, 0.5)),
        g.scenario.theory().map(|t| t.final_velocity(to).max(0.0)),
        "",
    ));
    records.push(g);

    let [a, b, c, d] = ['a', 'b', 'c', 'd'].map(|l| ex::fig7(l).map(Record::new));
    let (a, b, c, d) = (
        a.expect("fig7a")?,
        b.expect("fig7b")?,
        c.expect("fig7c")?,
        d.expect("fig7d")?,
    );
    let th = |r: &Record| r.scenario.theory().expect("variable law");
    let fs = paper::AD_VELOCITY_LIMIT_RAD_S;
    rows.push(row(
        "fig7a.initial_rate",
        "initial rate (eq. 24)",
        "rad/s^2",
        Some(paper::FIG7A_INITIAL_RATE_RAD_S2),
        ex::first_order_initial_rate(&a.samples),
        Some(th(&a).initial_rate(to)),
        "",
    ));
    rows.push(row(
        "fig7a.final_velocity",
        "final velocity (eq. 25)",
        "rad/s",
        Some(paper::FIG7A_FINAL_VELOCITY_RAD_S),
        Some(ex::final_velocity(&a.samples, 0.5)),
        Some(th(&a).final_velocity(to)),
        "",
    ));
    rows.push(row(
        "fig7b.initial_rate",
        "initial rate (eq. 24)",
        "rad/s^2",
        Some(paper::FIG7B_INITIAL_RATE_RAD_S2),
        ex::first_order_initial_rate(&b.samples),
        Some(th(&b).initial_rate(to)),
        "the 10 Hz filter delays the viscous compensation: an added inertia F_b*sqrt(2)/w_c",
    ));
    rows.push(row("fig7b.final_velocity", "final velocity (eq. 25)", "rad/s",
        Some(paper::FIG7B_FINAL_VELOCITY_RAD_S), Some(ex::final_velocity(&b.samples, 0.5)),
        Some(th(&b).final_velocity(to)),
        "a linear viscous model doubles 28 to 56 exactly (58 is beyond it); the model's D/A step (4.9 mV, 0.55 mN m) lowers it further"));
    rows.push(row(
        "fig7c.rate",
        "constant acceleration (eq. 24)",
        "rad/s^2",
        Some(paper::FIG7C_RATE_RAD_S2),
        ex::ramp_rate(&c.samples, fs),
        Some(th(&c).initial_rate(to)),
        "",
    ));
    rows.push(row(
        "fig7c.saturation_velocity",
        "recorded velocity limit (A/D)",
        "rad/s",
        Some(paper::FIG7C_SATURATION_VELOCITY_RAD_S),
        Some(ex::peak_velocity(&c.samples)),
        None,
        "",
    ));
    rows.push(row(
        "fig7d.initial_rate",
        "rate with inertia compensation (eq. 24)",
        "rad/s^2",
        Some(paper::FIG7D_INITIAL_RATE_RAD_S2),
        ex::ramp_rate(&d.samples, fs),
        Some(th(&d).initial_rate(to)),
        "filter lag of the viscous and inertia terms lowers the theory's 122",
    ));
    records.extend([a, b, c, d]);

    let [a, b, c] = ['a', 'b', 'c'].map(|l| ex::fig8(l).map(Record::new));
    let (a, b, c) = (a.expect("fig8a")?, b.expect("fig8b")?, c.expect("fig8c")?);
    for (r, id) in [(&a, "fig8a"), (&b, "fig8b"), (&c, "fig8c")] {
        rows.push(row(
            &format!("{id}.time_constant"),
            "decay to 1/e of 60 rad/s (eq. 26)",
            "s",
            None,
            ex::decay_time_constant(&r.samples),
            Some(th(r).time_constant_s()),
            "",
        ));
    }
    let beta1 = Record::new(ex::fig8_beta1(0.0))?;
    rows.push(row(
        "fig8_beta1.velocity_change",
        "velocity change over 5 s with beta = 1",
        "rad/s",
        Some(paper::FIG8_BETA1_VELOCITY_CHANGE_RAD_S),
        ex::velocity_change(&beta1.samples),
        Some(0.0),
        "",
    ));
    records.extend([a, b, c, beta1]);

    for l in ['a', 'b', 'c', 'd'] {
        let r = Record::new(ex::fig9(l).expect("fig9"))?;
        let (q, unit, v) = match r.scenario.protocol {
            ex::Protocol::Step => (
                "overshoot of the step response",
                "1",
                ex::overshoot(&r.samples),
            ),
            ex::Protocol::Damping => (
                "swing below zero after release",
                "rad/s",
                ex::undershoot(&r.samples),
            ),
        };
        let mode = theory::dominant_mode(
            &r.scenario.params.winch,
            &r.scenario.params.sensors,
            r.scenario.gains().expect("gains").alpha,
            0.0,
            &LinearMismatch::default(),
        );
        rows.push(row(
            &format!(
                "fig9{l}.{}",
                if unit == "1" {
                    "overshoot"
                } else {
                    "undershoot"
                }
            ),
            q,
            unit,
            None,
            Some(v),
            None,
            "",
        ));
        rows.push(row(
            &format!("fig9{l}.damping_ratio"),
            "damping ratio of the filter mode (linear loop)",
            "1",
            None,
            None,
            Some(mode.damping_ratio),
            "",
        ));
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
