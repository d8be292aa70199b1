//! The block diagram's side of the page (issue 27): which wires the law in force has, their
//! live values and the scope of up to four of them. Every number is a probe's
//! ([`power_assist::probe`]) of a recorded sample: the page formats them, never computes one.

use power_assist::assist::AssistLaw;
use power_assist::probe::{Probe, Quantity, PROBES};
use power_assist_i18n::{tr, trf};
use power_assist_plot::{Chart, Style};
use wasm_bindgen::prelude::*;

use crate::{canvas_arg, js, pixel_ratio, text_arg, Lab};
use power_assist_web_common::lessons::fixed;

/// At most this many probes are on the scope at once.
pub const MAX_PROBES: usize = 4;

/// How the page shows a quantity: the factor from SI and the unit (torques in mN·m, as the
/// motor's plot).
fn shown(q: Quantity) -> (f64, &'static str) {
    match q {
        Quantity::Torque => (1e3, "mN·m"),
        _ => (1.0, q.unit()),
    }
}

/// `text` as a JSON string.
fn quoted(text: &str) -> String {
    serde_json::to_string(text).unwrap_or_else(|_| "\"\"".into())
}

/// The law block's parameters: its equation and gains.
fn law_text(law: &AssistLaw) -> String {
    match *law {
        AssistLaw::Off => tr("diagram.law-off"),
        AssistLaw::GainCurrent { gain } => format!("(7) G = {gain:.1}"),
        AssistLaw::GainVoltage { gain } => format!("(13) G = {gain:.1}"),
        AssistLaw::Variable(c) => format!(
            "(16) α {} β {} γ {} δ {}",
            fixed(c.alpha, 2),
            fixed(c.beta, 2),
            fixed(c.gamma, 2),
            fixed(c.delta, 2)
        ),
    }
}

#[wasm_bindgen]
impl Lab {
    /// The diagram for the law in force, as JSON: `{"law"` (the settings' `law`: `off`,
    /// `gain-current`, `gain-voltage`, `variable`), `"probes": [{"name", "unit", "chart", "applies"}]`
    /// in the diagram's order, `"params": {block: text}` (each block's parameters with their
    /// values), `"shown"` (the scope's probes), `"max"` (at most this many on it)`}`. Written out by hand: `serde_json::json!` of it was
    /// 5.5 KB of the first load's code.
    pub fn diagram_json(&self) -> String {
        let p = self.lp.params();
        let probes: Vec<String> = PROBES
            .iter()
            .map(|q| {
                format!(
                    r#"{{"name":"{}","unit":"{}","chart":"{}","applies":{}}}"#,
                    q.name(),
                    shown(q.quantity()).1,
                    ScopeChart::of(*q).name(),
                    q.applies(&p.law)
                )
            })
            .collect();
        let params = self.block_params();
        let params: Vec<String> = params
            .iter()
            .map(|(k, v)| format!("\"{k}\":{}", quoted(v)))
            .collect();
        let shown_names: Vec<String> = self
            .probes
            .iter()
            .map(|(q, _)| format!("\"{}\"", q.name()))
            .collect();
        format!(
            r#"{{"law":{},"probes":[{}],"params":{{{}}},"shown":[{}],"max":{MAX_PROBES}}}"#,
            quoted(&self.settings.law),
            probes.join(","),
            params.join(","),
            shown_names.join(",")
        )
    }

    /// Every probe's value in the latest sample, in the diagram's order (see
    /// [`Lab::diagram_json`]), in the units it gives.
    pub fn probe_values(&self) -> Vec<f64> {
        let (s, h, law) = (self.lp.sample(), self.lp.hats(), &self.lp.params().law);
        PROBES
            .iter()
            .map(|q| shown(q.quantity()).0 * q.value(s, h, law))
            .collect()
    }

    /// Puts these probes on the scope (names separated by spaces, at most four, each once); a
    /// probe already on keeps the time it came on. Refused by name otherwise; then nothing
    /// changes.
    pub fn set_probes(&mut self, names: &JsValue) -> Result<(), JsError> {
        self.set_probes_text(&text_arg(names, "names")?).map_err(js)
    }

    /// Draws the scope: the probes on it against time, one chart for each quantity.
    pub fn draw_probes(&self, canvas: &JsValue, dpr: f64) -> Result<(), JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvas = canvas_arg(canvas, "canvas")?;
        power_assist_web_common::draw_chart_stack(&canvas, &self.scope_charts(), dpr)
    }
}

impl Lab {
    /// Each block's parameters with their values, for [`Lab::diagram_json`].
    fn block_params(&self) -> [(&'static str, String); 12] {
        let p = self.lp.params();
        let (w, s, h) = (&p.winch, &p.sensors, self.lp.hats());
        let law = law_text(&p.law);
        let ideal = |text: String| if s.ideal { tr("diagram.ideal") } else { text };
        let bits = trf!("diagram.bits", [("bits", &s.converter_bits)]);
        [
            (
                "hand",
                if w.aux_mass_kg > 0.0 {
                    tr("diagram.hand-aux")
                } else {
                    String::new()
                },
            ),
            (
                "plant",
                format!(
                    "J {} g·m²",
                    power_assist_web_common::lessons::significant(1e3 * w.inertia_kg_m2())
                ),
            ),
            (
                "tacho",
                ideal(format!("{} %", fixed(100.0 * s.tacho_ripple_fraction, 1))),
            ),
            (
                "differentiator",
                ideal(format!(
                    "τ {} ms",
                    fixed(1e3 * s.differentiator_time_constant_s, 1)
                )),
            ),
            ("ad", ideal(bits.clone())),
            (
                "filter",
                ideal(format!("{} Hz, {}", fixed(s.cutoff_hz, 1), s.filter_order)),
            ),
            ("detector", "M̂ = Ĵθ̈ + F̂_bθ̇ + F̂_c + ĝ".to_string()),
            ("law", law),
            ("da", ideal(format!("{bits}, ±{:.0} V", s.dac_limit_v))),
            (
                "gravity-offset",
                format!("ĝ {:.1} mN·m", 1e3 * h.gravity_torque_nm),
            ),
            (
                "amplifier",
                format!(
                    "K_t {:.3} N·m/A, ±{:.1} A",
                    s.torque_constant_nm_per_a, s.current_limit_a
                ),
            ),
            (
                "monitor",
                ideal(format!("K̂_t {:.3}", h.torque_constant_nm_per_a)),
            ),
        ]
    }
}

impl Lab {
    /// [`Lab::set_probes`] by its text.
    pub(crate) fn set_probes_text(&mut self, names: &str) -> Result<(), String> {
        let mut next: Vec<(Probe, f64)> = Vec::new();
        for name in names.split_whitespace() {
            let p = Probe::parse(name)?;
            if next.iter().any(|(q, _)| *q == p) {
                return Err(format!("probe '{name}' is named twice"));
            }
            let since = self
                .probes
                .iter()
                .find(|(q, _)| *q == p)
                .map_or(self.lp.time_s(), |(_, t)| *t);
            next.push((p, since));
        }
        if next.len() > MAX_PROBES {
            return Err(format!(
                "at most {MAX_PROBES} probes at once, got {}",
                next.len()
            ));
        }
        self.probes = next;
        Ok(())
    }

    /// The scope's charts: a chart for each [`ScopeChart`] on it, in the order the probes came
    /// on.
    pub(crate) fn scope_charts(&self) -> Vec<Chart> {
        let (h, law) = (*self.lp.hats(), self.lp.params().law);
        let mut charts: Vec<(ScopeChart, Chart)> = Vec::new();
        for (i, (p, _)) in self.probes.iter().enumerate() {
            let (q, on) = (p.quantity(), ScopeChart::of(*p));
            let (k, unit) = shown(q);
            let series = self.series(
                &tr(&format!("probe.{}", p.name())),
                |s| k * p.value(s, &h, &law),
                Style::Recorded(i),
            );
            match charts.iter_mut().find(|(c, _)| *c == on) {
                Some((_, chart)) => chart.series.push(series),
                None => charts.push((
                    on,
                    Chart {
                        title: on.title(),
                        x_label: "t (s)".into(),
                        y_label: unit.into(),
                        x_range: Some(self.window()),
                        y_range: None,
                        min_span: if q == Quantity::Torque { 1.0 } else { 0.5 },
                        series: vec![series],
                    },
                )),
            }
        }
        charts.into_iter().map(|(_, c)| c).collect()
    }

    /// When the last of `names` came on the scope (sample time), or `None` while one is off.
    pub(crate) fn probes_on_since(&self, names: &[&str]) -> Option<f64> {
        names.iter().try_fold(0.0f64, |since, name| {
            self.probes
                .iter()
                .find(|(p, _)| p.name() == *name)
                .map(|(_, t)| since.max(*t))
        })
    }
}

/// The scope's chart a probe is drawn on: one for each quantity, and the hand's torque, true
/// and detected, apart from the torques the motor and the model carry (about the weight's
/// 100 mN·m, ten times the hand's: on one axis the hand's was a flat line).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ScopeChart {
    Hand,
    Torque,
    Velocity,
    Acceleration,
    Current,
}

impl ScopeChart {
    fn of(p: Probe) -> Self {
        match (p, p.quantity()) {
            (Probe::Hand | Probe::Detected, _) => Self::Hand,
            (_, Quantity::Torque) => Self::Torque,
            (_, Quantity::Velocity) => Self::Velocity,
            (_, Quantity::Acceleration) => Self::Acceleration,
            (_, Quantity::Current) => Self::Current,
        }
    }

    /// Its name in `Lab.diagram_json`.
    fn name(self) -> &'static str {
        match self {
            Self::Hand => "hand",
            Self::Torque => "torque",
            Self::Velocity => "velocity",
            Self::Acceleration => "acceleration",
            Self::Current => "current",
        }
    }

    /// Its title: what its probes measure.
    fn title(self) -> String {
        match self {
            Self::Hand => tr("diagram.quantity-hand"),
            Self::Torque => tr("diagram.quantity-torque"),
            Self::Velocity => tr("diagram.quantity-velocity"),
            Self::Acceleration => tr("diagram.quantity-acceleration"),
            Self::Current => tr("diagram.quantity-current"),
        }
    }
}

#[cfg(test)]
mod tests;
