//! The registry of presets: Sec. 4's experiments (and Sec. 4.5's free handling) as typed
//! entries in the paper's order. The CLI's report, its figures, the page's menu and the tests
//! all read this one table.

use super::{Protocol, Scenario};
use crate::assist::Compensation;
use crate::paper;

/// Which of the paper's figures a preset's record is drawn in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Figure {
    /// Fig. 7: step responses.
    Fig7,
    /// Fig. 8 and Sec. 4.4's β = 1: damping from 60 rad/s.
    Fig8,
    /// Fig. 9: overshoot and hunting.
    Fig9,
}

impl Figure {
    /// The figure's file stem (`fig7`) and its title.
    pub fn name_and_title(self) -> (&'static str, &'static str) {
        match self {
            Self::Fig7 => ("fig7", "Fig. 7: step response (auxiliary weight 0.1 kg)"),
            Self::Fig8 => ("fig8", "Fig. 8: damping from 60 rad/s"),
            Self::Fig9 => ("fig9", "Fig. 9: overshoot and hunting (beta = 0)"),
        }
    }
}

/// What the paper read from a preset's record (see [`super::metrics`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Readout {
    /// Sec. 4.2: the weight does not move.
    GravityOnly,
    /// Fig. 7(a): initial rate and final velocity (the calibration).
    Fig7a,
    /// Fig. 7(b): initial rate and final velocity.
    Fig7b,
    /// Fig. 7(c): the ramp's rate and the A/D's limit.
    Fig7c,
    /// Fig. 7(d): the ramp's rate.
    Fig7d,
    /// Fig. 8: the decay's time constant.
    Fig8,
    /// Sec. 4.4: the velocity does not change with β = 1.
    Fig8Beta1,
    /// Fig. 9(a), (c): the step response's overshoot.
    Fig9Step,
    /// Fig. 9(b), (d): the swing below zero after release.
    Fig9Damping,
    /// Nothing the paper reports (free play, sweeps).
    None,
}

/// One preset of the registry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preset {
    /// Stable identifier, as the CLI, the page and the links use.
    pub id: &'static str,
    /// Its name in the page's menu.
    pub menu: &'static str,
    /// What the paper calls it.
    pub title: &'static str,
    /// How the run starts.
    pub protocol: Protocol,
    /// Eq. (16)'s α, β, γ, δ.
    pub gains: (f64, f64, f64, f64),
    /// Record length (the protocol's; free play goes on until the student stops).
    pub duration_s: f64,
    /// What is read from the record.
    pub readout: Readout,
    /// The figure it is drawn in.
    pub figure: Option<Figure>,
    /// Its label on the stability lab's α-β map, or `None` when the map does not mark it. The
    /// map marks the points its text and lessons visit: the calibration (7a), viscous
    /// compensation at β = 0.5 (7b, 8b) and Fig. 9's overshoot and hunting; presets at one
    /// (α, β) share a marker.
    pub map_label: Option<&'static str>,
}

#[allow(clippy::too_many_arguments)] // a table row: each argument is a column
const fn entry(
    id: &'static str,
    menu: &'static str,
    title: &'static str,
    protocol: Protocol,
    gains: (f64, f64, f64, f64),
    duration_s: f64,
    readout: Readout,
    figure: Option<Figure>,
) -> Preset {
    Preset {
        id,
        menu,
        title,
        protocol,
        gains,
        duration_s,
        readout,
        figure,
        map_label: None,
    }
}

impl Preset {
    /// The same entry, marked on the stability lab's α-β map with `label`.
    const fn on_map(self, label: &'static str) -> Self {
        Self {
            map_label: Some(label),
            ..self
        }
    }
}

use Protocol::{Damping, Free, Step};

const A85: f64 = paper::FIG9_ALPHA_OVERSHOOT;
const A92: f64 = paper::FIG9_ALPHA_HUNTING;

/// Every preset, in the paper's order.
pub static PRESETS: [Preset; 14] = [
    entry(
        "gravity-only",
        "gravity only (Sec. 4.2)",
        "Gravity compensation only (α = β = γ = 0, δ = 1)",
        Step,
        (0.0, 0.0, 0.0, 1.0),
        3.0,
        Readout::GravityOnly,
        None,
    ),
    entry(
        "fig7a",
        "Fig. 7(a) step: Coulomb + gravity",
        "Fig. 7(a): α = β = 0, γ = δ = 1",
        Step,
        (0.0, 0.0, 1.0, 1.0),
        4.0,
        Readout::Fig7a,
        Some(Figure::Fig7),
    )
    .on_map("7a"),
    entry(
        "fig7b",
        "Fig. 7(b) step: + viscous β = 0.5",
        "Fig. 7(b): α = 0, β = 0.5, γ = δ = 1",
        Step,
        (0.0, 0.5, 1.0, 1.0),
        7.0,
        Readout::Fig7b,
        Some(Figure::Fig7),
    )
    .on_map("7b"),
    entry(
        "fig7c",
        "Fig. 7(c) step: β = 1",
        "Fig. 7(c): α = 0, β = γ = δ = 1",
        Step,
        (0.0, 1.0, 1.0, 1.0),
        3.0,
        Readout::Fig7c,
        Some(Figure::Fig7),
    ),
    entry(
        "fig7d",
        "Fig. 7(d) step: + inertia α = 0.5",
        "Fig. 7(d): α = 0.5, β = γ = δ = 1",
        Step,
        (0.5, 1.0, 1.0, 1.0),
        2.0,
        Readout::Fig7d,
        Some(Figure::Fig7),
    ),
    entry(
        "fig8a",
        "Fig. 8(a) damping: Coulomb + gravity",
        "Fig. 8(a): α = β = 0, γ = δ = 1",
        Damping,
        (0.0, 0.0, 1.0, 1.0),
        4.0,
        Readout::Fig8,
        Some(Figure::Fig8),
    ),
    entry(
        "fig8b",
        "Fig. 8(b) damping: + viscous β = 0.5",
        "Fig. 8(b): α = 0, β = 0.5, γ = δ = 1",
        Damping,
        (0.0, 0.5, 1.0, 1.0),
        4.0,
        Readout::Fig8,
        Some(Figure::Fig8),
    )
    .on_map("8b"),
    entry(
        "fig8c",
        "Fig. 8(c) damping: α = β = 0.5",
        "Fig. 8(c): α = β = 0.5, γ = δ = 1",
        Damping,
        (0.5, 0.5, 1.0, 1.0),
        4.0,
        Readout::Fig8,
        Some(Figure::Fig8),
    ),
    entry(
        "fig8-beta1",
        "β = 1 damping (Sec. 4.4)",
        "Sec. 4.4: β = 1 damping (γ = δ = 1)",
        Damping,
        (0.0, 1.0, 1.0, 1.0),
        5.0,
        Readout::Fig8Beta1,
        Some(Figure::Fig8),
    ),
    entry(
        "fig9a",
        "Fig. 9(a) step, α = 0.85",
        "Fig. 9(a): step, α = 0.85",
        Step,
        (A85, 0.0, 1.0, 1.0),
        4.0,
        Readout::Fig9Step,
        Some(Figure::Fig9),
    )
    .on_map("9a"),
    entry(
        "fig9b",
        "Fig. 9(b) damping, α = 0.85",
        "Fig. 9(b): damping, α = 0.85",
        Damping,
        (A85, 0.0, 1.0, 1.0),
        4.0,
        Readout::Fig9Damping,
        Some(Figure::Fig9),
    )
    .on_map("9b"),
    entry(
        "fig9c",
        "Fig. 9(c) step, α = 0.92",
        "Fig. 9(c): step, α = 0.92",
        Step,
        (A92, 0.0, 1.0, 1.0),
        4.0,
        Readout::Fig9Step,
        Some(Figure::Fig9),
    )
    .on_map("9c"),
    entry(
        "fig9d",
        "Fig. 9(d) damping, α = 0.92",
        "Fig. 9(d): damping, α = 0.92",
        Damping,
        (A92, 0.0, 1.0, 1.0),
        4.0,
        Readout::Fig9Damping,
        Some(Figure::Fig9),
    )
    .on_map("9d"),
    entry(
        "free-handling",
        "free handling (Sec. 4.5)",
        "Sec. 4.5: free handling (α = 0.85, β = 0.8, γ = δ = 1)",
        Free,
        (paper::HANDLING_ALPHA, paper::HANDLING_BETA, 1.0, 1.0),
        10.0,
        Readout::None,
        None,
    ),
];

impl Preset {
    /// The preset as a runnable scenario.
    pub fn scenario(&self) -> Scenario {
        let (a, b, c, d) = self.gains;
        Scenario {
            readout: self.readout,
            figure: self.figure,
            ..Scenario::variable(
                self.id,
                self.title,
                self.protocol,
                Compensation::new(a, b, c, d),
                self.duration_s,
            )
        }
    }
}

/// Every preset the paper reports something on, as scenarios, in the paper's order.
pub fn presets() -> Vec<Scenario> {
    PRESETS
        .iter()
        .filter(|p| p.readout != Readout::None)
        .map(Preset::scenario)
        .collect()
}

/// Looks a preset up by id (any entry of [`PRESETS`]).
pub fn preset(id: &str) -> Option<Scenario> {
    PRESETS.iter().find(|p| p.id == id).map(Preset::scenario)
}

/// Sec. 4.2's first case: only gravity compensated (α = β = γ = 0, δ = 1).
pub fn gravity_only() -> Scenario {
    registered("gravity-only")
}

/// A preset this module's own table holds (a typo here is caught by every test that runs it).
fn registered(id: &str) -> Scenario {
    preset(id).unwrap_or_else(|| PRESETS[0].scenario())
}

fn lettered(prefix: &str, letter: char) -> Option<Scenario> {
    preset(&format!("{prefix}{letter}"))
}

/// Fig. 7 (a)-(d): step response. `letter` is 'a'..='d'.
pub fn fig7(letter: char) -> Option<Scenario> {
    lettered("fig7", letter)
}

/// Fig. 8 (a)-(c): damping from 60 rad/s. `letter` is 'a'..='c'.
pub fn fig8(letter: char) -> Option<Scenario> {
    lettered("fig8", letter)
}

/// Sec. 4.4: damping with β = 1 ("the main weight continues to fall at the initial speed"),
/// at this α (the paper: the same for α from 0 to 0.8).
pub fn fig8_beta1(alpha: f64) -> Scenario {
    let mut sc = registered("fig8-beta1");
    if let crate::assist::AssistLaw::Variable(c) = &mut sc.params.law {
        c.alpha = alpha;
    }
    sc
}

/// Fig. 9 (a)-(d): overshoot and hunting, β = 0, γ = δ = 1. `letter` is 'a'..='d'.
pub fn fig9(letter: char) -> Option<Scenario> {
    lettered("fig9", letter)
}
