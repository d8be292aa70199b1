//! The stability lab's frequency response (issue 27): the felt admittance and the loop gain as
//! Bode plots on two canvases, and the loop gain's margins for the page's readouts.

use plotters::drawing::IntoDrawingArea;
use power_assist::frequency::{bode, margins, Margin};
use power_assist::stability::alpha_limit;
use power_assist_i18n::{tr, trf};
use power_assist_plot::bode::{bode_plot, draw_pair};
use power_assist_web_common::lessons::{fixed, Goal};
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

#[wasm_bindgen]
impl StabilityDrawing {
    /// The loop-gain lesson's observation of `settings_json` (the main module's
    /// `Lab.note_margins` keeps it): while α is under the lesson's goal, the margins to watch
    /// and what is missing; at the goal, the margin to hunting, how close L comes to +1 and
    /// what the hand feels there, beside α = 0.5 of the same settings.
    pub fn margin_observation(&self, settings_json: &JsValue) -> Result<String, JsError> {
        let alpha = power_assist_web_common::lessons::LESSONS
            .iter()
            .find_map(|l| match l.goal {
                Goal::MarginRead { alpha } => Some(alpha),
                _ => None,
            })
            .ok_or_else(|| js("no lesson reads the margins"))?;
        let Ok(l) = linear_of(&settings_of(settings_json)?) else {
            return Ok(tr("obs.use-eq16"));
        };
        let read = |a: f64| margins(&l.at_alpha(a)).ok();
        let Some(now) = read(l.alpha) else {
            return Ok(tr("obs.use-eq16"));
        };
        if l.alpha < alpha - 1e-9 {
            // Not yet: the two numbers to watch, short (the whole sentence in the strip pushed
            // a phone's Check below the screen), and what is missing.
            let short = match (now.hunting_margin, now.modulus_margin) {
                (Some(gm), Some(mm)) => trf!(
                    "obs.margin-so-far",
                    [
                        ("alpha", &format!("{:.2}", l.alpha)),
                        ("gm", &fixed(gm.value, 2)),
                        ("mm", &fixed(mm.value, 3))
                    ]
                ),
                _ => trf!("obs.margin-none", [("alpha", &format!("{:.2}", l.alpha))]),
            };
            return Ok(trf!(
                "obs.raise-alpha",
                [("text", &short), ("alpha", &format!("{alpha:.2}"))],
            ));
        }
        // Done: the whole sentence, beside α = 0.5 of the same settings.
        let half = read(0.5).and_then(|m| m.hunting_margin);
        let text = match (now.hunting_margin, now.modulus_margin, half) {
            (Some(gm), Some(mm), Some(gm_half)) => {
                let peak = -20.0 * mm.value.max(1e-12).log10();
                trf!(
                    "obs.margin-read",
                    [
                        ("alpha", &format!("{:.2}", l.alpha)),
                        ("gm", &fixed(gm.value, 2)),
                        ("hz", &format!("{:.2}", gm.frequency_hz)),
                        ("mm", &fixed(mm.value, 3)),
                        ("peak", &format!("{peak:.0}")),
                        ("gm_half", &fixed(gm_half.value, 1)),
                        (
                            "pm",
                            &now.phase_margin.map_or_else(
                                || tr("obs.margin-no-pm"),
                                |m| trf!("obs.margin-pm", [("deg", &fixed(m.value, 1))]),
                            )
                        ),
                    ]
                )
            }
            _ => trf!("obs.margin-none", [("alpha", &format!("{:.2}", l.alpha))]),
        };
        Ok(text)
    }
}
