//! The stability lab on the page: the live s-plane (poles, root locus, α limit) for the present
//! settings, and the α-β map, whose nonlinear cells the page computes a slice at a time
//! between frames.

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

/// The map being shown: its grid, the settings it was computed for, and the cell in progress.
#[derive(Debug, Clone)]
pub(crate) struct MapState {
    map: StabilityMap,
    base: LoopParams,
    /// The loop the map describes (its α and β aside): a change makes the map stale.
    linear: LinearLoop,
    next: usize,
    run: Option<CellRun>,
    nonlinear: bool,
}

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

    /// Starts a map of `alpha_steps` × `beta_steps` points for the present settings: the
    /// linear boundaries at once, and with `nonlinear` every cell's run afterwards, through
    /// [`Lab::map_work`]. Steps outside [2, 100] are refused by name.
    pub fn map_start(
        &mut self,
        alpha_steps: f64,
        beta_steps: f64,
        nonlinear: bool,
    ) -> Result<(), JsError> {
        let l = linear_of(&self.settings).map_err(js)?;
        // Taken as numbers, so that NaN or 2.5 is refused as itself (as u32, wasm-bindgen
        // turned NaN into 0 and the message said "got 0").
        for (name, n) in [("alpha_steps", alpha_steps), ("beta_steps", beta_steps)] {
            let range = MAP_STEPS.0 as f64..=MAP_STEPS.1 as f64;
            if !(range.contains(&n) && n.fract() == 0.0) {
                return Err(js(format!(
                    "{name} must be a whole number in [{}, {}], got {}",
                    MAP_STEPS.0,
                    MAP_STEPS.1,
                    power_assist::error::number(n)
                )));
            }
        }
        let (alpha_steps, beta_steps) = (alpha_steps as u32, beta_steps as u32);
        // The linear lines (a quarter of a second in the browser) are kept when the map's grid
        // and hardware are unchanged: only the cells start again.
        let same = self.map.as_ref().filter(|m| {
            m.linear == shape(&l)
                && m.map.alphas.len() == alpha_steps as usize
                && m.map.betas.len() == beta_steps as usize
        });
        let map = match same {
            Some(m) => StabilityMap {
                cells: vec![None; m.map.cells.len()],
                ..m.map.clone()
            },
            None => StabilityMap::linear(&shape(&l), alpha_steps as usize, beta_steps as usize)
                .map_err(js)?,
        };
        self.map = Some(MapState {
            map,
            base: self.settings.loop_params(),
            linear: shape(&l),
            next: 0,
            run: None,
            nonlinear,
        });
        Ok(())
    }

    /// Runs the map's nonlinear cells for about `budget_ms` of wall time (in slices of 0.25 s
    /// of simulated time; `now_ms` is the page's clock, read before each slice). Returns
    /// `{"total", "done", "running"}`.
    pub fn map_work(&mut self, budget_ms: f64, now: &js_sys::Function) -> Result<String, JsError> {
        if !budget_ms.is_finite() || !(0.0..=1000.0).contains(&budget_ms) {
            return Err(js("budget_ms must be a number in [0, 1000]"));
        }
        let clock = || -> f64 {
            now.call0(&JsValue::NULL)
                .ok()
                .and_then(|v| v.as_f64())
                .unwrap_or(f64::INFINITY)
        };
        let start = clock();
        let Some(st) = self.map.as_mut() else {
            return Ok(serde_json::json!({"total": 0, "done": 0, "running": false}).to_string());
        };
        let total = st.map.cells.len();
        while st.nonlinear && st.next < total && clock() - start < budget_ms {
            let run = match st.run.as_mut() {
                Some(r) => r,
                None => {
                    let (a, b) = st
                        .map
                        .cell_point(st.next)
                        .ok_or_else(|| js("map cell out of range"))?;
                    st.run.insert(CellRun::new(&st.base, a, b).map_err(js)?)
                }
            };
            if let Some(b) = run.advance() {
                st.map.cells[st.next] = Some(b);
                st.next += 1;
                st.run = None;
            }
        }
        let done = st.map.cells.iter().filter(|c| c.is_some()).count();
        Ok(serde_json::json!({"total": total, "done": done, "running": st.nonlinear && st.next < total}).to_string())
    }

    /// The Ĵ error of an inertia identified with the 0.1 kg auxiliary weight hung, applied to
    /// the rig without it (the report's damping test): J_with / J_without − 1.
    pub fn jhat_error_with_aux_weight() -> f64 {
        use power_assist::plant::WinchParams;
        WinchParams::with_aux_weight().inertia_kg_m2() / WinchParams::default().inertia_kg_m2()
            - 1.0
    }

    /// Whether the map was computed for other settings than the present ones (α and β
    /// aside, which only move the present point).
    pub fn map_stale(&self) -> bool {
        match (&self.map, linear_of(&self.settings)) {
            (Some(m), Ok(l)) => m.linear != shape(&l),
            _ => true,
        }
    }

    /// Draws the map with the present (α, β) marked; returns where the mark is, `[x, y]` in CSS
    /// px (empty when it is off the map). Without a map, nothing is drawn.
    pub fn draw_map(&self, canvas: &JsValue, dpr: f64) -> Result<Vec<f64>, JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvas = canvas_arg(canvas, "map canvas")?;
        css_size(&canvas, dpr, "map canvas")?;
        let Some(st) = &self.map else {
            return Ok(Vec::new());
        };
        let present = linear_of(&self.settings).ok().map(|l| (l.alpha, l.beta));
        let plot = map_plot(&st.map, present, self.map_stale());
        let backend =
            MeasuredCanvas::new(canvas.clone()).ok_or_else(|| js("map canvas is not usable"))?;
        let at = draw_map(
            &backend.into_drawing_area(),
            &plot,
            power_assist_web_common::chart_font_px(13.0, dpr),
        )
        .map_err(js)?;
        Ok(at.map_or_else(Vec::new, |(x, y)| {
            vec![f64::from(x) / dpr, f64::from(y) / dpr]
        }))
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
