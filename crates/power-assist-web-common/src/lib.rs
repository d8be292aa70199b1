//! What the page's two wasm modules share. The main module (`power-assist-web-main`: the winch,
//! the stability lab, the lessons' list) and the on-demand module (`power-assist-web-on-demand`: the
//! Arm screen and the estimators, loaded when the student first opens either) each link their
//! own copy of the model; they agree because
//! they read the same settings with the same code, draw with the same chart code and keep
//! their plots on the same time base. This crate exports nothing to JavaScript itself.

pub mod hit;
pub mod lessons;
pub mod linear;
pub mod measured;
pub mod model_text;
pub mod pointer;
pub mod settings;
pub mod tap;
pub mod wrap;

use plotters::prelude::*;
use power_assist_plot::Chart;
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// Seconds shown by the scrolling plots.
pub const PLOT_WINDOW_S: f64 = 5.0;
/// Plot history keeps every n-th control period (26 × 0.26 ms ≈ 6.8 ms, 740 points in 5 s,
/// more than one per pixel column of a plot; the CSV keeps every period).
pub const PLOT_DECIMATION: u64 = 26;

/// Makes `json` (the page's catalog, of the language it shows: web/lib/messages.js's
/// `catalogJson`) the one this module's texts come from; refused unless it is one.
pub fn set_catalog(json: &JsValue) -> Result<(), JsError> {
    power_assist_i18n::set_catalog(&text_arg(json, "catalog")?).map_err(js)
}

/// A catalog's keys under `prefix`, with their messages, as `web/i18n/<lang>.json` holds them
/// (the tests of the key families named from ids: the lessons', the model's).
#[cfg(test)]
pub(crate) fn catalog_family(lang: &str, prefix: &str) -> Vec<(String, String)> {
    let path = format!("{}/../../web/i18n/{lang}.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    let c = power_assist_i18n::parse(&text, &path).unwrap();
    c.into_iter()
        .filter(|(k, _)| k.starts_with(prefix))
        .collect()
}

/// The one place errors become JavaScript errors.
pub fn js(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// A text argument from JavaScript, refused by name unless it is a string. The exports take
/// a `JsValue` rather than `&str`: wasm-bindgen's glue, given a number for a `&str`, read
/// outside the module's memory and trapped ("memory access out of bounds").
pub fn text_arg(value: &JsValue, name: &str) -> Result<String, JsError> {
    value
        .as_string()
        .ok_or_else(|| js(format!("{name} must be a string")))
}

/// The device pixel ratio the page sized its canvases with; refused unless finite and > 0.
pub fn pixel_ratio(dpr: f64) -> Result<f64, JsError> {
    if dpr.is_finite() && dpr > 0.0 && dpr <= 16.0 {
        Ok(dpr)
    } else {
        Err(js(format!(
            "dpr must be a number in (0, 16], got {}",
            power_assist::error::number(dpr)
        )))
    }
}

/// The canvas a page passed, refused by name unless it is a `<canvas>` element.
pub fn canvas_arg(value: &JsValue, name: &str) -> Result<HtmlCanvasElement, JsError> {
    value
        .dyn_ref::<HtmlCanvasElement>()
        .cloned()
        .ok_or_else(|| js(format!("{name} must be a <canvas> element")))
}

/// A canvas's size in CSS pixels; refused unless at least 1 × 1 (a zero-height canvas has no
/// scale to draw the scene at).
pub fn css_size(canvas: &HtmlCanvasElement, dpr: f64, name: &str) -> Result<(f64, f64), JsError> {
    let (w, h) = (
        f64::from(canvas.width()) / dpr,
        f64::from(canvas.height()) / dpr,
    );
    if w >= 1.0 && h >= 1.0 {
        Ok((w, h))
    } else {
        Err(js(format!(
            "{name} must be at least 1 × 1 CSS px, got {} × {}",
            power_assist::error::number(w),
            power_assist::error::number(h)
        )))
    }
}

thread_local! {
    /// The charts' text size over its usual one (present mode's larger text), 1 to 2.
    static TEXT_SCALE: std::cell::Cell<f64> = const { std::cell::Cell::new(1.0) };
}

/// Sets the charts' text size to `scale` times its usual size (the page's present mode, for a
/// projector: 22 px over 17 px). Refused by name outside [1, 2]; then nothing changes.
pub fn set_text_scale(scale: f64) -> Result<(), JsError> {
    if !(1.0..=2.0).contains(&scale) {
        return Err(js(format!(
            "text scale must be a number in [1, 2], got {}",
            power_assist::error::number(scale)
        )));
    }
    TEXT_SCALE.with(|s| s.set(scale));
    Ok(())
}

/// The text scale in force (1, or present mode's larger text): the scenes scale their labels
/// and the room around them by it, as the charts do.
pub fn text_scale() -> f64 {
    TEXT_SCALE.with(std::cell::Cell::get)
}

/// A chart's text size in canvas pixels: `css_px` CSS px at the present text scale.
pub fn chart_font_px(css_px: f64, dpr: f64) -> u32 {
    (css_px * TEXT_SCALE.with(std::cell::Cell::get) * dpr).round() as u32
}

/// Draws on a canvas with the shared chart code, its text at 14 CSS px (times the text scale).
fn draw_on<E: std::fmt::Display>(
    canvas: &HtmlCanvasElement,
    dpr: f64,
    draw: impl FnOnce(
        &DrawingArea<measured::MeasuredCanvas, plotters::coord::Shift>,
        u32,
    ) -> Result<(), E>,
) -> Result<(), JsError> {
    css_size(canvas, dpr, "plot canvas")?;
    let backend = measured::MeasuredCanvas::new(canvas.clone())
        .ok_or_else(|| js("plot canvas is not usable"))?;
    draw(&backend.into_drawing_area(), chart_font_px(14.0, dpr)).map_err(js)
}

/// Draws a chart on a canvas with the shared chart code, text at 14 CSS px (times the text
/// scale).
pub fn draw_chart(canvas: &HtmlCanvasElement, chart: &Chart, dpr: f64) -> Result<(), JsError> {
    draw_on(canvas, dpr, |area, font| {
        power_assist_plot::draw(area, chart, font)
    })
}

/// Draws `charts` one under another on `canvas` (see [`power_assist_plot::draw_stack`]).
pub fn draw_chart_stack(
    canvas: &HtmlCanvasElement,
    charts: &[Chart],
    dpr: f64,
) -> Result<(), JsError> {
    draw_on(canvas, dpr, |area, font| {
        power_assist_plot::draw_stack(area, charts, font)
    })
}

#[wasm_bindgen]
extern "C" {
    /// The page's `globalThis.powerAssistPanic(message)` (web/main.js), which shows the
    /// message in `#panic`: Rust writes to no DOM element but its canvases.
    #[wasm_bindgen(catch, js_namespace = globalThis, js_name = powerAssistPanic)]
    fn show_panic(message: &str) -> Result<(), JsValue>;
}

/// Installs a panic hook that logs the message to the console and hands it to the page to
/// show (a page without `powerAssistPanic`, node say, only logs it).
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let msg = format!("The simulator stopped on an internal error (a bug): {info}. Reload the page; your settings are kept in the address.");
        web_sys::console::error_1(&msg.clone().into());
        let _ = show_panic(&msg);
    }));
}

/// The 2D context of a canvas.
pub fn context(canvas: &HtmlCanvasElement) -> Result<CanvasRenderingContext2d, String> {
    canvas
        .get_context("2d")
        .map_err(|_| "canvas has no 2d context".to_string())?
        .ok_or("canvas has no 2d context")?
        .dyn_into::<CanvasRenderingContext2d>()
        .map_err(|_| "canvas context is not 2d".to_string())
}

/// A scene canvas's 2D context, scaled to CSS px and cleared to the page's background.
pub fn cleared(
    canvas: &HtmlCanvasElement,
    dpr: f64,
    (width_px, height_px): (f64, f64),
) -> Result<CanvasRenderingContext2d, String> {
    let ctx = context(canvas)?;
    let _ = ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0);
    ctx.set_fill_style_str("#fbfaf7");
    ctx.fill_rect(0.0, 0.0, width_px, height_px);
    Ok(ctx)
}
