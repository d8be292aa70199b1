//! The α-β map's nonlinear cells on every core (issue 26): the page starts one Web Worker per
//! core, each with its own instance of this module, and hands out the cells in chunks. A
//! worker runs a cell with [`map_cell_behaviour`]; the page's [`StabilityDrawing`] takes the
//! answer with [`StabilityDrawing::map_put`] and draws the map as the cells arrive. A cell is
//! the same run the page's slices between frames make (and the CLI's map): the worker only
//! moves it off the main thread.

use crate::stability::{settings_of, StabilityDrawing};
use power_assist::stability::{map_cell, Behaviour};
use power_assist_web_common::js;
use wasm_bindgen::prelude::*;

/// What the nonlinear run at (α, β) does with `settings_json`'s sensors, hats and torque
/// source ([`map_cell`]): `"stable"`, `"rings"`, `"hunts"` or `"runs away"`. A point off
/// the map is refused by name with its range.
#[wasm_bindgen]
pub fn map_cell_behaviour(
    settings_json: &JsValue,
    alpha: f64,
    beta: f64,
) -> Result<String, JsError> {
    let base = settings_of(settings_json)?.loop_params();
    Ok(map_cell(&base, alpha, beta).map_err(js)?.name().to_string())
}

#[wasm_bindgen]
impl StabilityDrawing {
    /// The number of cells of the map (0 without one).
    pub fn map_cell_count(&self) -> usize {
        self.map.as_ref().map_or(0, |m| m.map.cells.len())
    }

    /// `[α, β]` of cell `k` (row by row); empty past the last cell, or without a map.
    pub fn map_point(&self, k: usize) -> Vec<f64> {
        self.map
            .as_ref()
            .and_then(|m| m.map.cell_point(k))
            .map_or_else(Vec::new, |(a, b)| vec![a, b])
    }

    /// Sets cell `k` to `behaviour` (a name [`map_cell_behaviour`] returns), as a worker
    /// computed it. Refused: without a map, past its last cell, or an unknown name.
    pub fn map_put(&mut self, k: usize, behaviour: &str) -> Result<(), JsError> {
        let b = Behaviour::ALL
            .into_iter()
            .find(|b| b.name() == behaviour)
            .ok_or_else(|| {
                js(format!(
                    "behaviour must be one of stable, rings, hunts, runs away, got {behaviour:?}"
                ))
            })?;
        let st = self.map.as_mut().ok_or_else(|| js("no map was started"))?;
        let total = st.map.cells.len();
        let cell = st
            .map
            .cells
            .get_mut(k)
            .ok_or_else(|| js(format!("cell must be below {total}, got {k}")))?;
        *cell = Some(b);
        Ok(())
    }

    /// The behaviour of cell `k` by name, or `""` while it has none (or past the last cell).
    pub fn map_cell_name(&self, k: usize) -> String {
        self.map
            .as_ref()
            .and_then(|m| m.map.cells.get(k).copied().flatten())
            .map_or_else(String::new, |b| b.name().to_string())
    }

    /// How many of the map's cells have their behaviour.
    pub fn map_done(&self) -> usize {
        self.map.as_ref().map_or(0, |m| m.done())
    }
}
