//! The α-β map on the page: cells simulated a slice at a time between frames, drawn with
//! their boundaries and the presets' points.

use super::*;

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

#[wasm_bindgen]
impl Lab {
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
