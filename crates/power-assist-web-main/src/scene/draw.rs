//! The scene's drawing: the rig, the weights, the ruler, the hand's spring, the force arrows,
//! the cue and the magnified drum, in the camera's pixels.

use power_assist_i18n::tr;
use std::f64::consts::TAU;

use power_assist_web_common::cleared;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use super::*;

fn line(ctx: &CanvasRenderingContext2d, x0: f64, y0: f64, x1: f64, y1: f64) {
    ctx.begin_path();
    ctx.move_to(x0, y0);
    ctx.line_to(x1, y1);
    ctx.stroke();
}

fn arrow(ctx: &CanvasRenderingContext2d, x: f64, y0: f64, y1: f64, colour: &str) {
    ctx.set_stroke_style_str(colour);
    ctx.set_fill_style_str(colour);
    ctx.set_line_width(10.0);
    line(ctx, x, y0, x, y1);
    let dir = if y1 >= y0 { 1.0 } else { -1.0 };
    ctx.begin_path();
    ctx.move_to(x, y1 + 18.0 * dir);
    ctx.line_to(x - 13.0, y1);
    ctx.line_to(x + 13.0, y1);
    ctx.close_path();
    ctx.fill();
}

/// Draws the scene; `dpr` is the device pixel ratio the canvas was sized with.
pub fn draw(
    canvas: &HtmlCanvasElement,
    cam: &Camera,
    s: &SceneState,
    dpr: f64,
) -> Result<(), String> {
    let ctx = cleared(canvas, dpr, (cam.width_px, cam.height_px))?;
    draw_ruler(&ctx, cam, s);
    draw_rig(&ctx, cam, s);
    let weight = draw_weights(&ctx, cam, s);
    if let Some(a) = s.anchor_depth_m {
        draw_hand_spring(&ctx, cam, weight, a);
    }
    draw_force_arrows(&ctx, cam, s, weight);
    draw_drum_inset(&ctx, cam, s);
    // Last, on its backing: on a short scene (a phone's lesson) the cue reaches the drum's
    // inset, whose label once showed through it.
    draw_cue(&ctx, cam, s, weight);
    Ok(())
}

/// The main weight's top (CSS px) and its width and height on screen.
#[derive(Clone, Copy)]
struct WeightBox {
    top: f64,
    w: f64,
    h: f64,
}

/// Depth ruler: a tick every 0.1 m, a label every 0.5 m.
fn draw_ruler(ctx: &CanvasRenderingContext2d, cam: &Camera, s: &SceneState) {
    ctx.set_stroke_style_str("#888");
    ctx.set_fill_style_str("#444");
    ctx.set_line_width(1.0);
    ctx.set_font(&scene_font(16.0, false));
    let first = (cam.top_m * 10.0).floor() as i64;
    let last = (cam.depth_at(cam.height_px) * 10.0).ceil() as i64;
    for i in first..=last {
        let d = i as f64 / 10.0;
        if d < 0.0 || d > s.travel_m {
            continue;
        }
        let y = cam.y(d);
        let len = if i % 5 == 0 { 18.0 } else { 9.0 };
        line(ctx, 0.0, y, len, y);
        if i % 5 == 0 {
            let _ = ctx.fill_text(&format!("{d:.1} m"), 22.0, y + 5.0);
        }
    }
}

/// Top stop, drum (to scale: r = 10 mm) and the floor.
fn draw_rig(ctx: &CanvasRenderingContext2d, cam: &Camera, s: &SceneState) {
    let (x, k) = (cam.cord_x(), cam.px_per_m);
    let drum_y = cam.y(0.0);
    let r = 0.01 * k;
    ctx.set_fill_style_str("#555");
    ctx.fill_rect(x - 40.0, drum_y - r - 8.0, 80.0, 6.0);
    ctx.begin_path();
    let _ = ctx.arc(x - r, drum_y, r, 0.0, TAU);
    ctx.fill();
    let aux_h = if s.aux { cam.aux_px().1 + 2.0 } else { 0.0 };
    let floor_y = cam.y(s.travel_m) + cam.weight_px().1 + aux_h;
    if floor_y < cam.height_px {
        ctx.set_fill_style_str("#c9c2b5");
        ctx.fill_rect(0.0, floor_y, cam.width_px, cam.height_px - floor_y);
        ctx.set_fill_style_str("#444");
        let _ = ctx.fill_text(&tr("scene.floor"), 60.0, floor_y + 20.0);
    }
}

/// The cord from the drum's side down to the weight, the main weight and the auxiliary
/// weight on a short link.
fn draw_weights(ctx: &CanvasRenderingContext2d, cam: &Camera, s: &SceneState) -> WeightBox {
    let x = cam.cord_x();
    let drum_y = cam.y(0.0);
    let top = cam.y(s.depth_m);
    ctx.set_stroke_style_str("#333");
    ctx.set_line_width(1.5);
    line(ctx, x, drum_y, x, top);

    // Main weight, then the auxiliary weight on a short link.
    let (w, h) = cam.weight_px();
    ctx.set_fill_style_str("#3b5b7a");
    ctx.fill_rect(x - 0.5 * w, top, w, h);
    ctx.set_fill_style_str("#fff");
    ctx.set_font(&scene_font(16.0, true));
    ctx.set_text_align("center");
    let _ = ctx.fill_text("1 kg", x, top + 0.5 * h + 4.0);
    if s.aux {
        let (aw, ah) = cam.aux_px();
        ctx.set_fill_style_str("#a0522d");
        ctx.fill_rect(x - 0.5 * aw, top + h + 2.0, aw, ah);
        ctx.set_fill_style_str("#fff");
        ctx.set_font(&scene_font(14.0, true));
        let _ = ctx.fill_text("0.1", x, top + h + 2.0 + 0.5 * ah + 4.0);
    }
    ctx.set_text_align("start");

    WeightBox { top, w, h }
}

/// The hand's spring from the weight to the pointer's anchor at depth `anchor_m`.
fn draw_hand_spring(ctx: &CanvasRenderingContext2d, cam: &Camera, b: WeightBox, anchor_m: f64) {
    let (x, top, w, h) = (cam.cord_x(), b.top, b.w, b.h);
    let a = anchor_m;
    let ya = cam.y(a);
    let yc = top + 0.5 * h;
    ctx.set_stroke_style_str(HAND_COLOUR);
    ctx.set_line_width(2.0);
    ctx.begin_path();
    ctx.move_to(x + 0.5 * w + 6.0, yc);
    let n = 10;
    for i in 1..=n {
        let f = i as f64 / n as f64;
        let zig = if i == n {
            0.0
        } else if i % 2 == 0 {
            -6.0
        } else {
            6.0
        };
        ctx.line_to(x + 0.5 * w + 18.0 + zig, yc + f * (ya - yc));
    }
    ctx.stroke();
    ctx.begin_path();
    let _ = ctx.arc(x + 0.5 * w + 18.0, ya, 6.0, 0.0, TAU);
    ctx.stroke();
}

/// Manual force arrows: true (left, blue) and detected (right, green), 25 px per newton.
fn draw_force_arrows(ctx: &CanvasRenderingContext2d, cam: &Camera, s: &SceneState, b: WeightBox) {
    let (x, top, w, h) = (cam.cord_x(), b.top, b.w, b.h);
    let yc = top + 0.5 * h;
    let len = |f: f64| (f * ARROW_PX_PER_N).clamp(-0.45 * cam.height_px, 0.45 * cam.height_px);
    for (force_n, offset, colour) in [
        (s.manual_force_n, 22.0, TRUE_COLOUR),
        (s.detected_force_n, 50.0, DETECTED_COLOUR),
    ] {
        if force_n.abs() > 1e-3 {
            arrow(ctx, x - 0.5 * w - offset, yc, yc + len(force_n), colour);
        }
    }
    // On a light backing, so that the legend reads where the top stop's bar or the ruler
    // passes under it; as wide as its longest line (a translation's are not English's).
    let t = power_assist_web_common::text_scale();
    let rows = [
        (tr("scene.your-force"), true, TRUE_COLOUR),
        (tr("scene.detected-force"), true, DETECTED_COLOUR),
        (tr("scene.not-to-scale"), false, "#444"),
    ];
    let widest = rows
        .iter()
        .map(|(text, bold, _)| {
            ctx.set_font(&scene_font(16.0, *bold));
            ctx.measure_text(text).map_or(150.0 * t, |m| m.width())
        })
        .fold(150.0 * t, f64::max);
    let left = cam.width_px - widest - 10.0;
    ctx.set_fill_style_str("rgba(251, 250, 247, 0.9)");
    ctx.fill_rect(left - 5.0, 4.0, widest + 13.0, 68.0 * t);
    for (i, (text, bold, colour)) in rows.iter().enumerate() {
        ctx.set_font(&scene_font(16.0, *bold));
        ctx.set_fill_style_str(colour);
        let _ = ctx.fill_text(text, left, (22.0 + 22.0 * i as f64) * t);
    }
}

/// The cue beside the weight, wrapped into lines that fit right of the cord, on a light
/// backing so that it reads over the ruler.
fn draw_cue(ctx: &CanvasRenderingContext2d, cam: &Camera, s: &SceneState, b: WeightBox) {
    if s.cue.is_empty() {
        return;
    }
    let x = cam.cord_x() + 0.5 * b.w + 12.0;
    let width = (cam.width_px - x - 8.0).max(80.0);
    let t = power_assist_web_common::text_scale();
    let line_px = 20.0 * t;
    ctx.set_font(&scene_font(16.0, true));
    // At spaces, and between the characters of a language written without them.
    let lines = power_assist_web_common::wrap::wrap(&s.cue, |line| {
        ctx.measure_text(line).map_or(0.0, |m| m.width()) <= width
    });
    // Beside the weight, but below the drum's inset and its label (on a short scene, a
    // phone's or a lesson's, the weight's middle is level with them and the cue covered them).
    let (_, cy, rr) = drum_inset(cam);
    // And inside the scene: on a short one a long cue ran off its bottom edge; there it may
    // cover the inset (it is drawn last, on its backing).
    let lowest = cam.height_px - line_px * lines.len() as f64 + 8.0;
    let top = (b.top + 0.5 * b.h - 0.5 * line_px * lines.len() as f64)
        .max(cy + rr + 28.0 + line_px - 2.0)
        .min(lowest)
        .max(24.0 * t);
    ctx.set_fill_style_str("rgba(251, 250, 247, 0.92)");
    ctx.fill_rect(
        x - 4.0,
        top - 16.0 * t,
        width + 8.0,
        line_px * lines.len() as f64 + 8.0,
    );
    ctx.set_fill_style_str("#5a2d00");
    for (i, l) in lines.iter().enumerate() {
        let _ = ctx.fill_text(l, x, top + line_px * i as f64);
    }
}

/// Where the magnified drum is drawn: its centre and radius (CSS px). Top right, under the
/// legend; its label ends 24 px below it.
fn drum_inset(cam: &Camera) -> (f64, f64, f64) {
    let k = cam.px_per_m;
    let rr = 0.01 * k * 8.0_f64.max(40.0 / (0.01 * k));
    let t = power_assist_web_common::text_scale();
    (cam.width_px - 12.0 - rr, 16.0 + 68.0 * t + rr, rr)
}

/// Magnified drum (×8) with a spoke showing θ.
fn draw_drum_inset(ctx: &CanvasRenderingContext2d, cam: &Camera, s: &SceneState) {
    let (cx, cy, rr) = drum_inset(cam);
    ctx.set_stroke_style_str("#555");
    ctx.set_line_width(2.0);
    ctx.begin_path();
    let _ = ctx.arc(cx, cy, rr, 0.0, TAU);
    ctx.stroke();
    line(
        ctx,
        cx,
        cy,
        cx + rr * s.theta_rad.cos(),
        cy + rr * s.theta_rad.sin(),
    );
    ctx.set_fill_style_str("#444");
    ctx.set_font(&scene_font(16.0, false));
    ctx.set_text_align("center");
    let _ = ctx.fill_text(
        &tr("scene.drum"),
        cx,
        cy + rr + 18.0 * power_assist_web_common::text_scale(),
    );
    ctx.set_text_align("start");
}
