//! The stability lab's frequency response (issue 27): the felt admittance and the loop gain as
//! Bode plots on two canvases, and the loop gain's margins for the page's readouts.

use plotters::drawing::IntoDrawingArea;
use power_assist::frequency::{bode, Margin};
use power_assist::stability::alpha_limit;
use power_assist_plot::bode::{bode_plot, draw_pair};
use power_assist_web_common::linear::linear_of;
use power_assist_web_common::measured::MeasuredCanvas;
use power_assist_web_common::{canvas_arg, chart_font_px, css_size, js, pixel_ratio};
use wasm_bindgen::prelude::*;

use crate::stability::{settings_of, StabilityDrawing};

#[wasm_bindgen]
impl StabilityDrawing {
    /// Draws the frequency response of `settings_json`: the felt admittance (magnitude over
    /// phase) on `admittance`, the loop gain with its margins on `loop_gain`. Returns the
    /// margins as JSON `{"gain_margin_db", "gain_margin_hz", "hunting_margin_db",
    /// "phase_margin_deg", "phase_margin_hz", "modulus_margin", "modulus_margin_hz",
    /// "summary"}` (a margin null when there is none), or `null`, drawing nothing, where the
    /// linear picture does not apply (the main module's `Lab.stability_json` says why).
    pub fn draw_bode(
        &self,
        settings_json: &JsValue,
        admittance: &JsValue,
        loop_gain: &JsValue,
        dpr: f64,
    ) -> Result<String, JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvases = [
            canvas_arg(admittance, "admittance canvas")?,
            canvas_arg(loop_gain, "loop gain canvas")?,
        ];
        for c in &canvases {
            css_size(c, dpr, "Bode canvas")?;
        }
        let Ok(l) = linear_of(&settings_of(settings_json)?) else {
            return Ok("null".into());
        };
        let b = bode(&l).map_err(js)?;
        let limit = alpha_limit(&l).map_err(js)?.map(|c| c.alpha);
        let plot = bode_plot(&l, &b, limit);
        let [a, g] = canvases;
        let font = chart_font_px(13.0, dpr);
        for (canvas, pair) in [
            (a, (&plot.admittance_magnitude, &plot.admittance_phase)),
            (g, (&plot.loop_magnitude, &plot.loop_phase)),
        ] {
            let backend =
                MeasuredCanvas::new(canvas).ok_or_else(|| js("Bode canvas is not usable"))?;
            draw_pair(&backend.into_drawing_area(), pair, font).map_err(js)?;
        }
        let value = |m: Option<Margin>| m.map(|m| m.value);
        let at = |m: Option<Margin>| m.map(|m| m.frequency_hz);
        Ok(serde_json::json!({
            "gain_margin_db": value(b.gain_margin),
            "gain_margin_hz": at(b.gain_margin),
            "hunting_margin_db": value(b.hunting_margin),
            "phase_margin_deg": value(b.phase_margin),
            "phase_margin_hz": at(b.phase_margin),
            "modulus_margin": value(b.modulus_margin),
            "modulus_margin_hz": at(b.modulus_margin),
            "summary": plot.summary,
        })
        .to_string())
    }
}
