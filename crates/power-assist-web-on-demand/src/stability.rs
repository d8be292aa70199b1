//! The stability lab's drawings, in this module so that the page's first load does not carry
//! them (they arrive when the lab first comes on screen): the s-plane of the page's settings
//! (poles, root locus, α limit) and the α-β map, whose nonlinear cells the page computes a
//! slice at a time between frames. The lab's numbers, and the lessons that observe them, stay
//! in the main module; both read the loop through [`power_assist_web_common::linear`].

use plotters::drawing::IntoDrawingArea;
use power_assist::closed_loop::LoopParams;
use power_assist::stability::{CellRun, LinearLoop, StabilityMap, MAP_STEPS};
use power_assist_plot::stability::{draw_map, draw_poles, map_plot, pole_plot};
use power_assist_web_common::linear::{linear_of, map_shape};
use power_assist_web_common::measured::MeasuredCanvas;
use power_assist_web_common::settings::Settings;
use power_assist_web_common::{canvas_arg, chart_font_px, css_size, js, pixel_ratio, text_arg};
use wasm_bindgen::prelude::*;

/// The map being shown: its grid, the settings it was computed for, and the cell in progress.
#[derive(Debug, Clone)]
pub(crate) struct MapState {
    pub(crate) map: StabilityMap,
    base: LoopParams,
    /// The loop the map describes (its α and β aside): a change makes the map stale.
    linear: LinearLoop,
    next: usize,
    run: Option<CellRun>,
    nonlinear: bool,
}

/// The page's settings (its `Lab.settings_json()`), refused by name.
pub(crate) fn settings_of(settings_json: &JsValue) -> Result<Settings, JsError> {
    Settings::from_json(&text_arg(settings_json, "settings_json")?).map_err(js)
}

/// The stability lab's s-plane and α-β map. The map (and its simulated cells) lives here, so
/// that a change of the page's settings never throws a simulated map away: it is only
/// marked stale.
#[wasm_bindgen]
#[derive(Debug, Default)]
pub struct StabilityDrawing {
    pub(crate) map: Option<MapState>,
}

#[wasm_bindgen]
impl StabilityDrawing {
    /// No map yet.
    #[wasm_bindgen(constructor)]
    pub fn new() -> StabilityDrawing {
        StabilityDrawing::default()
    }

    /// Draws the s-plane of `settings_json` on `canvas` (nothing when the linear picture does
    /// not apply: the main module's `Lab.stability_json` says why).
    pub fn draw_poles(
        &self,
        settings_json: &JsValue,
        canvas: &JsValue,
        dpr: f64,
    ) -> Result<(), JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvas = canvas_arg(canvas, "poles canvas")?;
        css_size(&canvas, dpr, "poles canvas")?;
        let Ok(l) = linear_of(&settings_of(settings_json)?) else {
            return Ok(());
        };
        let plot = pole_plot(&l).map_err(js)?;
        let backend =
            MeasuredCanvas::new(canvas).ok_or_else(|| js("poles canvas is not usable"))?;
        draw_poles(
            &backend.into_drawing_area(),
            &plot,
            chart_font_px(13.0, dpr),
        )
        .map_err(js)
    }

    /// Starts a map of `alpha_steps` × `beta_steps` points for `settings_json`: the linear
    /// boundaries at once, and with `nonlinear` every cell's run afterwards, through
    /// [`StabilityDrawing::map_work`]. Steps outside [2, 100] are refused by name.
    pub fn map_start(
        &mut self,
        settings_json: &JsValue,
        alpha_steps: f64,
        beta_steps: f64,
        nonlinear: bool,
    ) -> Result<(), JsError> {
        let s = settings_of(settings_json)?;
        let l = linear_of(&s).map_err(js)?;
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
        let (alphas, betas) = (alpha_steps as usize, beta_steps as usize);
        // The linear lines (a quarter of a second in the browser) are kept when the map's grid
        // and hardware are unchanged: only the cells start again.
        let same = self.map.as_ref().filter(|m| {
            m.linear == map_shape(&l) && m.map.alphas.len() == alphas && m.map.betas.len() == betas
        });
        let map = match same {
            Some(m) => StabilityMap {
                cells: vec![None; m.map.cells.len()],
                ..m.map.clone()
            },
            None => StabilityMap::linear(&map_shape(&l), alphas, betas).map_err(js)?,
        };
        self.map = Some(MapState {
            map,
            base: s.loop_params(),
            linear: map_shape(&l),
            next: 0,
            run: None,
            nonlinear,
        });
        Ok(())
    }

    /// Runs the map's nonlinear cells for about `budget_ms` of wall time (in slices of 0.25 s
    /// of simulated time; `now` is the page's clock in ms, read before each slice). Returns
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
            // A cell the page's workers already ran is kept (the slices take over the rest).
            if st.run.is_none() && st.map.cells[st.next].is_some() {
                st.next += 1;
                continue;
            }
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
        let done = st.done();
        Ok(serde_json::json!({"total": total, "done": done, "running": st.nonlinear && st.next < total}).to_string())
    }

    /// Whether the map was computed for other settings than `settings_json` (α and β aside,
    /// which only move the present point), or there is none.
    pub fn map_stale(&self, settings_json: &JsValue) -> Result<bool, JsError> {
        Ok(self.stale_for(&settings_of(settings_json)?))
    }

    /// Draws the map with the present (α, β) of `settings_json` marked; returns where the
    /// mark is, `[x, y]` in CSS px (empty when it is off the map). Without a map, nothing is
    /// drawn.
    pub fn draw_map(
        &self,
        settings_json: &JsValue,
        canvas: &JsValue,
        dpr: f64,
    ) -> Result<Vec<f64>, JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvas = canvas_arg(canvas, "map canvas")?;
        css_size(&canvas, dpr, "map canvas")?;
        let s = settings_of(settings_json)?;
        let Some(st) = &self.map else {
            return Ok(Vec::new());
        };
        let present = linear_of(&s).ok().map(|l| (l.alpha, l.beta));
        let plot = map_plot(&st.map, present, self.stale_for(&s));
        let backend = MeasuredCanvas::new(canvas).ok_or_else(|| js("map canvas is not usable"))?;
        let at = draw_map(
            &backend.into_drawing_area(),
            &plot,
            chart_font_px(13.0, dpr),
        )
        .map_err(js)?;
        Ok(at.map_or_else(Vec::new, |(x, y)| {
            vec![f64::from(x) / dpr, f64::from(y) / dpr]
        }))
    }
}

impl MapState {
    /// How many of the map's cells have their behaviour.
    pub(crate) fn done(&self) -> usize {
        self.map.cells.iter().filter(|c| c.is_some()).count()
    }
}

impl StabilityDrawing {
    fn stale_for(&self, s: &Settings) -> bool {
        match (&self.map, linear_of(s)) {
            (Some(m), Ok(l)) => m.linear != map_shape(&l),
            _ => true,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn a_change_of_hardware_makes_the_map_stale_and_alpha_only_moves_its_point() {
        let mut d = StabilityDrawing::new();
        let s = Settings::default();
        assert!(d.stale_for(&s), "no map is a stale map");
        let l = linear_of(&s).unwrap();
        d.map = Some(MapState {
            map: StabilityMap::linear(&map_shape(&l), 3, 2).unwrap(),
            base: s.loop_params(),
            linear: map_shape(&l),
            next: 0,
            run: None,
            nonlinear: false,
        });
        assert!(!d.stale_for(&Settings {
            alpha: 0.9,
            ..s.clone()
        }));
        assert!(d.stale_for(&Settings {
            rolloff_hz: 15.0,
            ..s
        }));
    }
}
