//! The stability lab on the page: the live s-plane (poles, root locus, α limit) for the present
//! settings, and the α-β map, whose nonlinear cells the page computes a slice at a time
//! between frames.

mod map;

pub(crate) use map::MapState;

use plotters::prelude::*;
use power_assist::closed_loop::LoopParams;
use power_assist::experiments::Protocol;
use power_assist::stability::{
    alpha_limit, ringing_alpha_on, CellRun, LinearLoop, StabilityMap, MAP_SCAN, MAP_STEPS,
};
use power_assist_plot::stability::{draw_map, draw_poles, map_plot, pole_plot};
use power_assist_web_common::lessons::fixed;
use power_assist_web_common::measured::MeasuredCanvas;
use wasm_bindgen::prelude::*;

use crate::settings::Settings;
use crate::{canvas_arg, css_size, js, pixel_ratio, Lab};

/// The present settings as a linear loop, or why the linear picture does not apply.
pub(crate) fn linear_of(s: &Settings) -> Result<LinearLoop, String> {
    let (alpha, beta) = match s.law.as_str() {
        "variable" => {
            let c = s.compensation();
            (c.alpha, c.beta)
        }
        "gain-voltage" => (1.0 - 1.0 / s.gain, 1.0 - 1.0 / s.gain),
        "off" => (0.0, 0.0),
        _ => {
            return Err("The poles are drawn for eq. (16) and eq. (13) (voltage gain, α = β = 1 − 1/G). Eq. (7) feeds the measured current back through its monitor, which the linear model leaves out.".into())
        }
    };
    if s.ideal_sensors {
        return Err("Ideal sensors have no filter and no lag: no slow pair to lose its damping. Switch them off to see the poles.".into());
    }
    Ok(LinearLoop {
        hand: s.hand(),
        ..LinearLoop::of(&s.loop_params(), alpha, beta)
    })
}

/// The loop a map describes: α and β cleared (they only move the present point), no hand
/// (the map's cells are simulated without one, so its lines are drawn without one too) and no
/// auxiliary weight (the map's release runs without it whatever the scene has).
fn shape(l: &LinearLoop) -> LinearLoop {
    LinearLoop {
        alpha: 0.0,
        beta: 0.0,
        hand: None,
        winch: power_assist::plant::WinchParams {
            aux_mass_kg: 0.0,
            ..l.winch
        },
        ..*l
    }
}

#[wasm_bindgen]
impl Lab {
    /// The linear picture's numbers as JSON: `{"ok": true, "alpha", "beta", "dominant":
    /// {"frequency_hz", "damping_ratio", "real_per_s"} | null, "state" (`settles`, `rings`,
    /// `hunts`, `runs away`), "overshoot" (the step response's, a fraction), "alpha_limit",
    /// "limit_frequency_hz", "ringing_alpha", "ringing_frequency_hz", "states"}`, or
    /// `{"ok": false, "note"}` when it does not apply.
    pub fn stability_json(&self) -> Result<String, JsError> {
        let l = match linear_of(&self.settings) {
            Ok(l) => l,
            Err(note) => return Ok(serde_json::json!({"ok": false, "note": note}).to_string()),
        };
        let dominant = Some(l.dominant().map_err(js)?);
        let limit = alpha_limit(&l).map_err(js)?;
        let ringing = ringing_alpha_on(&l, Protocol::Step, MAP_SCAN).map_err(js)?;
        Ok(serde_json::json!({
            "ok": true,
            "alpha": l.alpha,
            "beta": l.beta,
            "dominant": dominant.map(|m| serde_json::json!({"frequency_hz": m.frequency_hz, "damping_ratio": m.damping_ratio, "real_per_s": m.real_per_s})),
            "state": l.state().map_err(js)?,
            "overshoot": l.step_overshoot().map_err(js)?,
            "alpha_limit": limit.map(|c| c.alpha),
            "limit_frequency_hz": limit.map(|c| c.frequency_hz),
            "ringing_alpha": ringing.map(|c| c.alpha),
            "ringing_frequency_hz": ringing.map(|c| c.frequency_hz),
            "states": l.state_names().len(),
        })
        .to_string())
    }

    /// Draws the s-plane of the present settings on `canvas` (nothing when the linear picture
    /// does not apply: [`Lab::stability_json`] says why).
    pub fn draw_poles(&self, canvas: &JsValue, dpr: f64) -> Result<(), JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvas = canvas_arg(canvas, "poles canvas")?;
        css_size(&canvas, dpr, "poles canvas")?;
        let Ok(l) = linear_of(&self.settings) else {
            return Ok(());
        };
        let plot = pole_plot(&l).map_err(js)?;
        let backend =
            MeasuredCanvas::new(canvas).ok_or_else(|| js("poles canvas is not usable"))?;
        draw_poles(
            &backend.into_drawing_area(),
            &plot,
            power_assist_web_common::chart_font_px(13.0, dpr),
        )
        .map_err(js)
    }

    /// The Ĵ error of an inertia identified with the 0.1 kg auxiliary weight hung, applied to
    /// the rig without it (the report's damping test): J_with / J_without − 1.
    pub fn jhat_error_with_aux_weight() -> f64 {
        use power_assist::plant::WinchParams;
        WinchParams::with_aux_weight().inertia_kg_m2() / WinchParams::default().inertia_kg_m2()
            - 1.0
    }
}

impl Lab {
    /// The root-locus lesson: done once α has reached `alpha` under eq. (16).
    pub(crate) fn observe_locus(&self, alpha: f64) -> (bool, String) {
        let Ok(l) = linear_of(&self.settings) else {
            return (
                false,
                "Use the independent law (eq. 16) with real sensors.".into(),
            );
        };
        let zeta = |a: f64| l.at_alpha(a).dominant().map_or(1.0, |m| m.damping_ratio);
        let text = match l.dominant() {
            Ok(m) if m.frequency_hz > 0.0 => format!(
                "At α = {:.2} the slowest mode swings at {:.2} Hz with damping ratio ζ = {} (at α = 0.5 it was {}: {}).",
                l.alpha,
                m.frequency_hz,
                fixed(m.damping_ratio, 2),
                fixed(zeta(0.5), 2),
                if zeta(0.5) >= 1.0 { "no swing at all" } else { "a swing" }
            ),
            _ => format!("At α = {:.2} the slowest mode does not swing yet (ζ = 1).", l.alpha),
        };
        let done = l.alpha >= alpha - 1e-9;
        // Not yet: what is missing ("Not yet" alone left a student at 0.91 guessing).
        let text = if done {
            text
        } else {
            format!("{text} Raise α to {alpha:.2}.")
        };
        (done, text)
    }

    /// The mismatch lesson: done once the loop rings (the report's rule on the linear step
    /// response) at a frequency inside [lo, hi].
    pub(crate) fn observe_band(&self, lo_hz: f64, hi_hz: f64) -> (bool, String) {
        let Ok(l) = linear_of(&self.settings) else {
            return (
                false,
                "Use the independent law (eq. 16) with real sensors.".into(),
            );
        };
        let rings = l.rings(Protocol::Step).unwrap_or(false);
        match l.dominant_oscillation().ok().flatten() {
            Some(m) => {
                let inside = (lo_hz..=hi_hz).contains(&m.frequency_hz);
                let text = format!(
                    "At α = {:.2}, roll-off {} the loop {} at {:.2} Hz (ζ = {}); the paper saw {lo_hz}-{hi_hz} Hz.",
                    l.alpha,
                    if self.settings.rolloff_hz > 0.0 { format!("{:.0} Hz", self.settings.rolloff_hz) } else { "none".into() },
                    if rings { "rings" } else { "settles" },
                    m.frequency_hz,
                    fixed(m.damping_ratio, 2)
                );
                (rings && inside, text)
            }
            None => (false, "No oscillating pair.".into()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_is_drawn_for_what_its_cells_simulate() {
        // The defect this guards against: the map's lines included a hand its cells lack.
        let mut s = Settings {
            alpha: 0.5,
            hand_mass_kg: 1.0,
            aux_weight: true,
            ..Settings::default()
        };
        let with_hand = shape(&linear_of(&s).unwrap());
        s.hand_mass_kg = 0.0;
        s.aux_weight = false;
        s.alpha = 0.9;
        assert_eq!(with_hand, shape(&linear_of(&s).unwrap()));
        assert!(with_hand.hand.is_none() && with_hand.winch.aux_mass_kg == 0.0);
    }

    #[test]
    fn the_linear_picture_follows_the_law_and_says_when_it_does_not_apply() {
        let mut s = Settings {
            alpha: 0.9,
            ..Settings::default()
        };
        assert_eq!(linear_of(&s).unwrap().alpha, 0.9);
        s.alpha_on = false;
        assert_eq!(
            linear_of(&s).unwrap().alpha,
            0.0,
            "a term switched off counts as 0"
        );
        s.law = "gain-voltage".into();
        s.gain = 4.0;
        let l = linear_of(&s).unwrap();
        assert_eq!((l.alpha, l.beta), (0.75, 0.75));
        s.law = "gain-current".into();
        assert!(linear_of(&s).unwrap_err().contains("Eq. (7)"));
        s.law = "variable".into();
        s.ideal_sensors = true;
        assert!(linear_of(&s).unwrap_err().contains("Ideal sensors"));
    }

    #[test]
    fn a_map_cell_cut_into_slices_classifies_as_the_whole_run() {
        use power_assist::assist::Compensation;
        use power_assist::closed_loop::Hand;
        use power_assist::experiments::{self as ex, Scenario};
        use power_assist::stability::{classify, map_cell, MAP_PROTOCOL};
        let base = Settings::default().loop_params();
        for (a, b) in [(0.5, 0.0), (1.05, 0.3), (1.1, 0.0), (0.2, 1.2)] {
            let sc = Scenario::variable(
                "t",
                "t",
                MAP_PROTOCOL,
                Compensation::new(a, b, 1.0, 1.0),
                8.0,
            );
            let whole = classify(&ex::run(sc.params, Hand::Free, 8.0).unwrap());
            assert_eq!(map_cell(&base, a, b).unwrap(), whole, "α {a} β {b}");
        }
    }
}
