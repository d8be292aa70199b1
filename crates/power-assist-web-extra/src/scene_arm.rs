//! The page's second scene: the 2-link arm of Sec. 2.2 and 3.2 in a vertical plane. The
//! student grabs any point of either link (the same spring coupling as the winch), sets the
//! virtual link masses per link, places a post to collide with, and watches true and detected
//! torques per joint and the tip's apparent-mass ellipse for the real and the assisted arm.

use std::collections::VecDeque;

use nalgebra::Vector2;
use power_assist::arm::{ApparentMass, Arm, ArmParams, JointVector, MAX_LINKS};
use power_assist::arm_loop::{self as al, ArmLaw, ArmLoop, ArmLoopParams, ArmSample, Load};
use power_assist_plot::{Chart, Series, Style};
use wasm_bindgen::prelude::*;

use crate::numbers_arg;
use power_assist_page::lessons::fixed;
use power_assist_page::pointer::{
    frame_target, smooth_anchor, ANCHOR_SLICE_S, POINTER_DAMPING_N_S_PER_M,
    POINTER_STIFFNESS_N_PER_M,
};
use power_assist_page::settings::{arm_preset, ArmSettings, ARM_PRESETS};
use power_assist_page::{
    canvas_arg, cleared, css_size, draw_chart, hit, js, lessons, pixel_ratio, text_arg,
};
use web_sys::CanvasRenderingContext2d;

/// The shipped arm description, the same file `power-assist inverse-dynamics` is tested on.
pub const TWO_LINK_JSON: &str = include_str!("../../power-assist/arms/two-link.json");
/// Metres shown across the arm canvas.
const VIEW_M: f64 = 1.7;
/// Plot window.
const WINDOW_S: f64 = 5.0;
/// Plot history keeps every n-th control period.
const DECIMATION: u64 = 26;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Grip {
    Free,
    Pointer {
        link: usize,
        s_m: f64,
        anchor: Vector2<f64>,
        offset: Vector2<f64>,
    },
    Key {
        force: Vector2<f64>,
    },
}

/// The arm canvas's scale and where the base is drawn, `(px per m, x, y)` for a `w` × `h`
/// CSS px canvas: the base at the centre, so that the arm is on the canvas in every pose (at
/// 30 % of the height, an arm that swung up left the canvas).
fn layout(w: f64, h: f64) -> (f64, f64, f64) {
    (w.min(h) / VIEW_M, 0.5 * w, 0.5 * h)
}

/// A detected torque this far from the true one (N·m, at either joint) is worth a cue: the
/// detector's noise at rest is a few hundredths.
const ARM_SPIKE_NM: f64 = 0.5;

/// A cue stays this long (of the model's time) after its cause was last seen, while the
/// hand stays off the arm. Shown only while the cause lasts, a bump's cue was on screen for
/// about 0.35 s, and a ringing arm's swing cue came and went with each swing: no one can read
/// a sentence in that time, a screen reader announced it again each time, and on a phone each
/// of its two or three lines pushed what is below it (a lesson's result) up and down by
/// 42 px under the student's eyes.
const CUE_HOLD_S: f64 = 3.0;

/// The cue of a bump on the post (see [`ArmLab::cue_cause`]).
const BUMP_CUE: &str = "a bump: the post's push lasts about 50 ms, and the detector sees it through its 10 Hz filter, late and lower, so it still reads the push after the link bounced off";
/// The cue of the arm swinging on after a release (see [`ArmLab::cue_cause`]).
const SWING_CUE: &str = "the arm swings on after your hand let go: the detector needs the acceleration, which its 10 Hz filter delays, so it reads a torque no one applies";

/// The arm simulator behind the page's second scene.
#[wasm_bindgen]
pub struct ArmLab {
    lp: ArmLoop,
    settings: ArmSettings,
    lesson: Option<(&'static lessons::Lesson, Vector2<f64>)>,
    post: Option<(Vector2<f64>, f64)>,
    grip: Grip,
    anchor_prev: Option<(Vector2<f64>, Vector2<f64>)>,
    /// The pointer's target at the end of the last frame (see [`frame_target`]).
    target_from: Option<Vector2<f64>>,
    /// When the hand last let go (the plot history's clock): the cue reads only after it.
    free_since_s: f64,
    history: VecDeque<ArmSample>,
    scale: (f64, f64, f64),
    /// The Estimators panel's feed (every control period, see [`power_assist_page::tap`]),
    /// kept only while the panel asks for it.
    tap: Option<Vec<f64>>,
    /// The momentum observer's curve from the estimators (`ArmArena`): (t, r₁, r₂) triples.
    observer_curve: Vec<f64>,
    /// The loads of every slice since the lesson started (the hand, the post), for its
    /// baseline's replay.
    load_log: Vec<(Vec<Load>, f64)>,
    /// The tip's farthest distance from the base since the lesson started (m): a drag that
    /// pulled the arm out straight is told so.
    farthest_m: f64,
    /// The last cue whose cause was seen, and when (see [`CUE_HOLD_S`]).
    held_cue: Option<(&'static str, f64)>,
}

/// The virtual-manipulator lesson compares the hand's effort: joint 1's hand torque through
/// a 2nd-order low-pass (two first-order stages) at this frequency, then its RMS. The pointer
/// moves in whole CSS pixels (3.2 mm of the arm's plane at 1280×720, 4.7 mm on a phone), and
/// each step rings the light arm's hand-and-arm swing (3.76 Hz, damping ratio 0.13 through the
/// filter's lag, against plain guiding's 1.90 Hz, 0.45): on a slow drag that ripple, which no
/// hand makes, outweighed the drag itself (a smooth 2 s drag, virtual / plain: 0.43
/// unsmoothed, 0.76 in pixel steps; smoothed 0.31 and 0.39; a steady 0.1 m/s drag in pixel
/// steps 0.81 and 0.41; a browser's uneven mouse events up to 1.1 unsmoothed). An independent
/// model found the same within 15 % (0.40, 0.78-0.90, 0.32, 0.34-0.38). A drag of 0.3 s or
/// longer has most of its force below 2 Hz; a 0.3 s flick's smoothed ratio (0.49) is lower
/// than its unsmoothed one (0.80).
const EFFORT_CUTOFF_HZ: f64 = 2.0;

/// At most this many slices of loads are kept for a lesson's replay (minutes of play).
const LOAD_LOG_CAP: usize = 100_000;

#[wasm_bindgen]
impl ArmLab {
    /// The shipped 2-link arm, gravity compensated, at rest.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Result<ArmLab, JsError> {
        Self::build().map_err(js)
    }

    /// Applies the arm's settings (JSON, as [`ArmLab::settings_json`] gives: the law, α and δ
    /// per link, β, γ and G for both joints, coupling) without resetting the run. On error
    /// nothing changes.
    pub fn apply_settings(&mut self, settings_json: &JsValue) -> Result<(), JsError> {
        let settings_json = text_arg(settings_json, "settings_json")?;
        let settings_json = settings_json.as_str();
        let s = ArmSettings::from_json(settings_json).map_err(js)?;
        self.lp.set_law(s.law()).map_err(js)?;
        self.settings = s;
        Ok(())
    }

    /// Loads a preset: guiding (gravity only), guiding-virtual, collision (link 1 falls onto a
    /// post), apparent-mass. Restarts the run.
    pub fn load_preset(&mut self, id: &JsValue) -> Result<(), JsError> {
        self.load_preset_id(&text_arg(id, "id")?)
    }

    /// Starts an arm lesson: loads its preset and remembers where the tip was.
    pub fn start_lesson(&mut self, id: &JsValue) -> Result<(), JsError> {
        let id = text_arg(id, "id")?;
        let id = id.as_str();
        let l = lessons::lesson(id)
            .filter(|l| l.screen() == "arm")
            .ok_or_else(|| {
                js(format!(
                    "unknown arm lesson '{}'",
                    power_assist::error::echo(id)
                ))
            })?;
        if let lessons::Setup::ArmPreset(p) = l.setup {
            self.load_preset_id(p)?;
        }
        self.lesson = Some((l, self.tip()));
        self.load_log.clear();
        self.farthest_m = self.reach_now();
        Ok(())
    }

    /// Takes up an arm lesson after a reload: measured from where the tip is now; nothing is
    /// reset.
    pub fn resume_lesson(&mut self, id: &JsValue) -> Result<(), JsError> {
        let id = text_arg(id, "id")?;
        let l = lessons::lesson(&id)
            .filter(|l| l.screen() == "arm")
            .ok_or_else(|| {
                js(format!(
                    "unknown arm lesson '{}'",
                    power_assist::error::echo(&id)
                ))
            })?;
        self.lesson = Some((l, self.tip()));
        self.load_log.clear();
        self.farthest_m = self.reach_now();
        Ok(())
    }

    /// The arm lesson under way as JSON `{"id", "done", "observation", "value", "baseline",
    /// "unit"}` (`id` null when none), the observation measured from the run. Cheap, for the
    /// page's status: `value`, `baseline` and `unit` are null here (see
    /// [`ArmLab::lesson_result`]).
    pub fn lesson_progress(&self) -> String {
        self.progress_json(false)
    }

    /// [`ArmLab::lesson_progress`] with the student's drag replayed through the arm as set and
    /// through the baseline once the task is done: asked when the student presses Check.
    pub fn lesson_result(&self) -> String {
        self.progress_json(true)
    }
}

impl ArmLab {
    fn progress_json(&self, compare: bool) -> String {
        let Some((l, tip0)) = self.lesson else {
            return serde_json::json!({"id": null, "done": false, "observation": "",
                "value": null, "baseline": null, "unit": null})
            .to_string();
        };
        let (done, mut observation) = self.observe(l, tip0);
        // The claim beside its baseline, once the task is done: the student's hand replayed
        // through the arm as set and through the baseline's preset.
        let compared = match (done && compare, l.baseline) {
            (true, Some(b)) => self.replayed_against(&b).ok(),
            _ => None,
        };
        if let (Some((value, base)), Some(b)) = (compared, l.baseline) {
            // Two numbers, both from the whole task's replay (the live one was a 5 s window,
            // and three numbers left the student unsure which two to compare).
            observation = format!(
                "Your drag loaded joint 1 with {} N·m on the virtual arm (your effort: RMS over the whole task, its ripple above 2 Hz smoothed out). The same with {} (the same drag): {} N·m.{}",
                lessons::significant(value),
                b.what,
                lessons::significant(base),
                self.why_so(value, base)
            );
        }
        serde_json::json!({"id": l.id, "done": done, "observation": observation,
            "value": compared.map(|c| c.0), "baseline": compared.map(|c| c.1),
            "unit": compared.map(|_| "N·m")})
        .to_string()
    }
}

impl ArmLab {
    /// The sentence after the virtual arm's two numbers, from the student's own numbers first
    /// (lighter or not), then from how far the hand took the arm (nearly straight: the tip
    /// past 95 % of the reach). A student's pull to 66.6 cm came out lighter (64 %) while the
    /// sentence, chosen by the reach alone, said it loaded more.
    fn why_so(&self, value: f64, base: f64) -> String {
        let reach = self.reach();
        let far = self.farthest_m > 0.95 * reach;
        let pct = fixed(100.0 * value / base, 0);
        if value >= base && far {
            format!(" Your hand pulled the arm out nearly straight (its tip {} cm from the base, of the {:.0} cm it reaches): there the light arm's elbow swings with nothing to damp it, and it took more effort ({pct} % of plain guiding's).", fixed(100.0 * self.farthest_m, 0), 100.0 * reach)
        } else if value >= base {
            format!(" Within its reach, but this drag gained nothing ({pct} % of plain guiding's effort): the inertia compensation comes about 23 ms late, through the 10 Hz filter.")
        } else if far {
            format!(" The lighter arm needed {pct} % of plain guiding's effort, though your hand took it nearly straight (its tip {} cm from the base): the swing that grows there had not yet set in.", fixed(100.0 * self.farthest_m, 0))
        } else {
            format!(" Within its reach the lighter arm needed {pct} % of plain guiding's effort.")
        }
    }
}

#[wasm_bindgen]
impl ArmLab {
    /// The law's settings as JSON, for the page's controls.
    pub fn settings_json(&self) -> String {
        self.settings.to_json()
    }

    /// Back to the initial pose.
    pub fn reset(&mut self) {
        self.lp.reset();
        self.history.clear();
        self.observer_curve.clear();
        self.held_cue = None;
        self.release();
    }

    /// Places the post just below the middle of link 1 at the current pose.
    pub fn place_post(&mut self) {
        let q = self.lp.plant().state().q;
        let l1 = self.arm().params().links[0].length_m;
        let mid = self.arm().point(&q, 0, 0.5 * l1);
        let normal = Vector2::new(q[0].sin(), -q[0].cos());
        self.post = Some((mid + normal * 0.06, 0.02));
    }

    /// Removes the post.
    pub fn remove_post(&mut self) {
        self.post = None;
    }

    /// Advances by `dt_s` (0 to 1 s).
    pub fn advance(&mut self, dt_s: f64) -> Result<(), JsError> {
        if !dt_s.is_finite() || !(0.0..=1.0).contains(&dt_s) {
            return Err(js(format!(
                "dt_s must be a number in [0, 1], got {}",
                power_assist::error::number(dt_s)
            )));
        }
        // The pointer's target ramps across the frame from the last frame's, and the anchor
        // follows it smoothed in slices of ANCHOR_SLICE_S.
        let mut left = dt_s;
        while left > 0.0 {
            let h = left.min(ANCHOR_SLICE_S);
            left -= h;
            let loads = self.loads(h, 1.0 - left / dt_s);
            if self.lesson.is_some() && self.load_log.len() < LOAD_LOG_CAP {
                self.load_log.push((loads.clone(), h));
                self.farthest_m = self.farthest_m.max(self.reach_now());
            }
            let (hist, tap) = (&mut self.history, &mut self.tap);
            let period = self.lp.params().sensors.control_period_s;
            let keep = (WINDOW_S / period) as u64 / DECIMATION;
            self.lp.step_recording(&loads, h, |s| {
                power_assist_page::tap::push_arm(tap, s);
                if ((s.t_s / period).round() as u64).is_multiple_of(DECIMATION) {
                    hist.push_back(*s);
                    while hist.len() as u64 > keep {
                        hist.pop_front();
                    }
                }
            });
        }
        let cause = self.cue_cause();
        if !cause.is_empty() {
            self.held_cue = Some((cause, self.time_s()));
        }
        // A frame of no time moves no target: the next frame ramps from where this one began.
        if dt_s > 0.0 {
            self.target_from = match self.grip {
                Grip::Pointer { anchor, .. } => Some(anchor),
                _ => None,
            };
        }
        Ok(())
    }

    /// Grabs (or drags) at a canvas position in CSS px. Returns whether a link was within
    /// reach: a grab far from every link is refused (false), a drag moves the anchor.
    pub fn grab_at(&mut self, x_px: f64, y_px: f64) -> Result<bool, JsError> {
        if !x_px.is_finite() || !y_px.is_finite() {
            return Err(js("x_px and y_px must be finite numbers"));
        }
        let w = self.to_world(x_px, y_px);
        if let Grip::Pointer {
            link, s_m, offset, ..
        } = self.grip
        {
            self.grip = Grip::Pointer {
                link,
                s_m,
                anchor: w - offset,
                offset,
            };
            return Ok(true);
        }
        let q = self.lp.plant().state().q;
        let pts = self.arm().joint_positions(&q);
        let mut best: Option<(f64, usize, f64)> = None;
        for l in 0..self.arm().joints() {
            let (a, b) = (self.px(pts[l]), self.px(pts[l + 1]));
            let (t, d) = hit::nearest_on_segment((x_px, y_px), a, b);
            if best.is_none_or(|(bd, ..)| d < bd) {
                best = Some((d, l, t));
            }
        }
        match best {
            Some((d, link, t)) if d <= hit::GRAB_RADIUS_PX => {
                let s_m = t * self.arm().params().links[link].length_m;
                let p = self.arm().point(&q, link, s_m);
                self.grip = Grip::Pointer {
                    link,
                    s_m,
                    anchor: p,
                    offset: w - p,
                };
                self.anchor_prev = None;
                Ok(true)
            }
            _ => Ok(false),
        }
    }

    /// Pushes the tip with the keyboard force (N) along (dx, dy), each −1, 0 or 1.
    pub fn push_key(&mut self, dx: f64, dy: f64, force_n: f64) -> Result<(), JsError> {
        if ![dx, dy].iter().all(|v| [-1.0, 0.0, 1.0].contains(v)) {
            return Err(js(format!(
                "dx and dy must each be -1, 0 or 1, got {}, {}",
                power_assist::error::number(dx),
                power_assist::error::number(dy)
            )));
        }
        power_assist::params::ARM_KEY_FORCE
            .check(force_n)
            .map_err(js)?;
        let f = force_n;
        self.grip = Grip::Key {
            force: Vector2::new(dx, dy) * f,
        };
        Ok(())
    }

    /// Every cue the arm can show: the page keeps room for the longest from the start, so that
    /// a cue's first appearance moves nothing below it (a lesson's result on a phone).
    pub fn cue_texts() -> Vec<String> {
        [BUMP_CUE, SWING_CUE].map(String::from).to_vec()
    }

    /// Lets go.
    pub fn release(&mut self) {
        self.grip = Grip::Free;
        self.anchor_prev = None;
        self.target_from = None;
        self.free_since_s = self.history.back().map_or(0.0, |s| s.t_s);
    }

    /// What the page shows as numbers, as JSON: per joint the true external torque
    /// (`external`, Jᵀ F) and the detected T̂_oi (`detected`, eq. 6), `time_s`, `has_post`,
    /// and the tip's apparent mass in words (`apparent_mass`).
    pub fn readouts(&self) -> String {
        let s = self.lp.sample();
        let n = self.arm().joints();
        serde_json::json!({
            "time_s": self.time_s(),
            "external": s.external.as_slice()[..n].to_vec(),
            "detected": s.detected.as_slice()[..n].to_vec(),
            "has_post": self.post.is_some(),
            "apparent_mass": self.apparent_mass_text(),
            "cue": self.cue(),
        })
        .to_string()
    }

    /// The cue shown: its cause now, or the last one seen less than [`CUE_HOLD_S`] ago with
    /// the hand off the arm since.
    fn cue(&self) -> &'static str {
        let cause = self.cue_cause();
        if !cause.is_empty() || !matches!(self.grip, Grip::Free) {
            return cause;
        }
        let t = self.time_s();
        match self.held_cue {
            Some((cue, seen_s))
                if seen_s <= t && t - seen_s < CUE_HOLD_S && seen_s >= self.free_since_s =>
            {
                cue
            }
            _ => "",
        }
    }

    /// What the physics is doing that a student would not expect, or empty: with nobody's
    /// hand on the arm since at least the window's start (the last 0.3 s, from the release at
    /// most), a detected torque more than [`ARM_SPIKE_NM`] from the true one at either joint.
    /// Two cases, told apart by whether the post pushes in the window:
    /// - a bump: the post's push lasts about 55 ms (a contact spring of 800 N·m/rad against
    ///   0.27 kg·m²), and the detector sees it through the 10 Hz filter on θ̈ about 25 ms late
    ///   and a fifth lower (4.9 N·m at 0.994 s against the true 6.3 N·m at 0.968 s);
    /// - a swing after a release: the arm moves on, and M̂(θ̈_f − θ̈) reads as a torque no one
    ///   applies (−4.6 N·m 20 ms after a 20 N push is let go).
    fn cue_cause(&self) -> &'static str {
        let t = self.history.back().map_or(0.0, |s| s.t_s);
        // A release later than now is from before a reset, whose clock started again.
        let from = (t - 0.3).max(if self.free_since_s > t {
            0.0
        } else {
            self.free_since_s
        });
        let window = || self.history.iter().filter(move |s| s.t_s >= from);
        let off = window()
            .flat_map(|s| (0..2).map(move |j| (s.detected[j] - s.external[j]).abs()))
            .fold(0.0, f64::max);
        let post = window().any(|s| s.external[0].abs() + s.external[1].abs() > 0.05);
        match (matches!(self.grip, Grip::Free) && off > ARM_SPIKE_NM, post) {
            (false, _) => "",
            (true, true) => BUMP_CUE,
            (true, false) => SWING_CUE,
        }
    }

    /// Mean true and detected torques per joint over the last `seconds` of the plot history,
    /// as JSON `{"external":[..],"detected":[..]}`.
    pub fn recent_means(&self, seconds: f64) -> String {
        let end = self.history.back().map_or(0.0, |s| s.t_s);
        let tail: Vec<&ArmSample> = self
            .history
            .iter()
            .filter(|s| s.t_s >= end - seconds)
            .collect();
        let n = tail.len().max(1) as f64;
        let mean = |f: &dyn Fn(&ArmSample) -> f64| tail.iter().map(|s| f(s)).sum::<f64>() / n;
        serde_json::json!({
            "external": [mean(&|s| s.external[0]), mean(&|s| s.external[1])],
            "detected": [mean(&|s| s.detected[0]), mean(&|s| s.detected[1])],
        })
        .to_string()
    }

    /// Simulated time.
    pub fn time_s(&self) -> f64 {
        self.lp.time_s()
    }

    /// Draws the arm, the post, the hand's spring and the apparent-mass ellipses; returns where
    /// the base, the middle of link 1 and the tip are drawn, `[base x, base y, link 1 x,
    /// link 1 y, tip x, tip y]` in CSS px (the page marks them on the canvas for a test's
    /// pointer).
    pub fn draw_scene(&mut self, canvas: &JsValue, dpr: f64) -> Result<Vec<f64>, JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvas = &canvas_arg(canvas, "canvas")?;
        let (w, h) = css_size(canvas, dpr, "canvas")?;
        self.scale = layout(w, h);
        let k = self.scale.0;
        let ctx = cleared(canvas, dpr, (w, h)).map_err(js)?;
        let q = self.lp.plant().state().q;
        let pts: Vec<(f64, f64)> = self
            .arm()
            .joint_positions(&q)
            .into_iter()
            .map(|p| self.px(p))
            .collect();
        let (base, tip) = (pts[0], pts[pts.len() - 1]);
        ctx.set_fill_style_str("#555");
        ctx.fill_rect(base.0 - 30.0, base.1 - 6.0, 60.0, 8.0);
        self.draw_ellipses(&ctx, tip, w);
        self.draw_post(&ctx);
        draw_links(&ctx, &pts);
        self.draw_hand_spring(&ctx, &q);
        ctx.set_fill_style_str("#333");
        ctx.set_font("14px sans-serif");
        let _ = ctx.fill_text(
            "tip's apparent mass: grey real, green assisted",
            8.0,
            h - 10.0,
        );
        // A scale: the lessons ask for drags in centimetres (a student could not tell 15 cm).
        let (x0, y0, bar) = (8.0, h - 34.0, 0.1 * k);
        ctx.set_stroke_style_str("#333");
        ctx.set_line_width(2.0);
        ctx.begin_path();
        ctx.move_to(x0, y0 - 6.0);
        ctx.line_to(x0, y0);
        ctx.line_to(x0 + bar, y0);
        ctx.line_to(x0 + bar, y0 - 6.0);
        ctx.stroke();
        let _ = ctx.fill_text("10 cm", x0 + bar + 6.0, y0 + 4.0);
        let mid = self.px(self
            .arm()
            .point(&q, 0, 0.5 * self.arm().params().links[0].length_m));
        Ok(vec![base.0, base.1, mid.0, mid.1, tip.0, tip.1])
    }

    /// Draws the per-joint plots: true external torque and detected T̂_oi.
    pub fn draw_plots(&self, joint1: &JsValue, joint2: &JsValue, dpr: f64) -> Result<(), JsError> {
        let dpr = pixel_ratio(dpr)?;
        let joint1 = &canvas_arg(joint1, "joint1")?;
        let joint2 = &canvas_arg(joint2, "joint2")?;
        let window = self.window();
        for (i, canvas) in [joint1, joint2].into_iter().enumerate() {
            let observer = Series {
                label: "momentum observer".into(),
                points: self
                    .observer_curve
                    .chunks_exact(3)
                    .map(|p| (p[0], p[1 + i]))
                    .collect(),
                style: Style::Truth(1),
            };
            let series = |label: &str, det: bool, colour: usize| Series {
                label: label.into(),
                points: self
                    .history
                    .iter()
                    .map(|s| (s.t_s, if det { s.detected[i] } else { s.external[i] }))
                    .collect(),
                style: Style::Recorded(colour),
            };
            let chart = Chart {
                title: format!("Joint {}: true and detected torque", i + 1),
                x_label: "t (s)".into(),
                y_label: "torque (N·m)".into(),
                x_range: Some(window),
                y_range: None,
                min_span: 0.01,
                series: [
                    series("true (Jᵀ F)", false, 0),
                    series("detected T̂ₒ", true, 2),
                ]
                .into_iter()
                .chain((!observer.points.is_empty()).then_some(observer))
                .collect(),
            };
            draw_chart(canvas, &chart, dpr)?;
        }
        Ok(())
    }
}

#[wasm_bindgen]
impl ArmLab {
    /// Starts (`true`) or stops keeping every control period's signals for the Estimators
    /// panel. Stopping drops what was not taken and the observer's curve.
    pub fn set_estimator_feed(&mut self, on: bool) {
        self.tap = on.then(|| self.tap.take().unwrap_or_default());
        if !on {
            self.observer_curve.clear();
        }
    }

    /// The signals kept since the last call, [`power_assist_page::tap::ARM_WIDTH`] numbers
    /// per control period (empty if the feed is off).
    pub fn take_signals(&mut self) -> Vec<f64> {
        self.tap.as_mut().map(std::mem::take).unwrap_or_default()
    }

    /// What the estimators' momentum observer (`ArmArena`) is built on, as JSON `{"arm", "period_s",
    /// "momentum_gain_per_s"}`: the detector's identified arm (eq. 6's hats), the control
    /// period and the gain K of the settings.
    pub fn observer_design_json(&self) -> String {
        serde_json::json!({"arm": self.lp.hat_arm().params(),
            "period_s": self.lp.params().sensors.control_period_s,
            "momentum_gain_per_s": self.settings.momentum_gain_per_s})
        .to_string()
    }

    /// The plots' time axis `[from_s, to_s]`.
    pub fn plot_window(&self) -> Vec<f64> {
        let (a, b) = self.window();
        vec![a, b]
    }

    /// The momentum observer's curve to draw on the per-joint plots, as (t, r₁, r₂) triples;
    /// empty removes it. Refused unless whole triples of finite numbers.
    pub fn set_observer_curve(&mut self, points: &JsValue) -> Result<(), JsError> {
        let points = numbers_arg(points, "points")?;
        let points = points.as_slice();
        if !points.len().is_multiple_of(3) || !points.iter().all(|x| x.is_finite()) {
            return Err(js(
                "points must be finite numbers, three (t, r1, r2) per point",
            ));
        }
        self.observer_curve = points.to_vec();
        Ok(())
    }
}

impl ArmLab {
    /// The plots' time axis: the last [`WINDOW_S`].
    fn window(&self) -> (f64, f64) {
        let t = self.lp.time_s();
        ((t - WINDOW_S).max(0.0), t.max(WINDOW_S))
    }

    /// The arm (owned by the loop's plant).
    fn arm(&self) -> &Arm {
        self.lp.plant().arm()
    }

    /// The loads for the next `dt_s`, which ends at `fraction` of the frame: the hand
    /// (pointer spring or key force) and the post.
    fn loads(&mut self, dt_s: f64, fraction: f64) -> Vec<Load> {
        let mut loads = Vec::with_capacity(2);
        match self.grip {
            Grip::Free => {}
            Grip::Pointer {
                link, s_m, anchor, ..
            } => {
                let target = frame_target(self.target_from, anchor, fraction);
                let (anchor, v) = smooth_anchor(self.anchor_prev, target, dt_s);
                self.anchor_prev = Some((anchor, v));
                loads.push(Load::Spring {
                    link,
                    s_m,
                    anchor,
                    anchor_velocity: Vector2::new(v.x.clamp(-5.0, 5.0), v.y.clamp(-5.0, 5.0)),
                    stiffness_n_per_m: POINTER_STIFFNESS_N_PER_M,
                    damping_n_s_per_m: POINTER_DAMPING_N_S_PER_M,
                });
            }
            Grip::Key { force } => loads.push(Load::Force {
                link: 1,
                s_m: self.arm().params().links[1].length_m,
                force_n: force,
            }),
        }
        if let Some((centre, radius)) = self.post {
            loads.push(Load::Obstacle {
                centre,
                radius_m: radius,
                stiffness_n_per_m: 2.0e4,
                damping_n_s_per_m: 100.0,
            });
        }
        loads
    }

    fn build() -> Result<Self, String> {
        let params: ArmParams =
            serde_json::from_str(TWO_LINK_JSON).map_err(|e| format!("shipped arm: {e}"))?;
        let lp = ArmLoop::new(ArmLoopParams {
            arm: params,
            ..ArmLoopParams::two_link(ArmLaw::GravityOnly)
        })
        .map_err(|e| e.to_string())?;
        Ok(Self {
            lp,
            settings: ArmSettings::default(),
            lesson: None,
            post: None,
            grip: Grip::Free,
            anchor_prev: None,
            target_from: None,
            free_since_s: 0.0,
            history: VecDeque::new(),
            scale: (520.0 / VIEW_M, 260.0, 156.0),
            tap: None,
            observer_curve: Vec::new(),
            load_log: Vec::new(),
            farthest_m: 0.0,
            held_cue: None,
        })
    }

    /// The tip's apparent mass, real and assisted, as a sentence.
    fn apparent_mass_text(&self) -> String {
        let (real, virt) = self.apparent_masses();
        let f = |m: ApparentMass| match m {
            ApparentMass::Ellipse {
                major_kg, minor_kg, ..
            } => {
                let kg = |m: f64| {
                    if m > 100.0 {
                        "over 100 kg".to_string()
                    } else {
                        format!("{} kg", power_assist_plot::sig3(m))
                    }
                };
                format!("{} to {}", kg(major_kg), kg(minor_kg))
            }
            ApparentMass::Singular => {
                "singular (the arm cannot move its tip in some direction)".into()
            }
        };
        format!(
            "the tip feels as heavy as (hardest to easiest direction): real {}; assisted {}",
            f(real),
            f(virt)
        )
    }

    /// The logged loads replayed from the lesson's start through an arm with these settings:
    /// joint 1's RMS hand torque over the whole replay, smoothed as the hand's effort (see
    /// [`EFFORT_CUTOFF_HZ`]). Each grip's hand path is replayed
    /// from where the replayed link is when it grabs: after a release the two arms have moved
    /// apart, and the logged anchor would have pulled the other arm from centimetres away
    /// (a student who let go and grabbed again was compared with a hand no one had).
    fn replay_rms(&self, settings: &ArmSettings) -> Result<f64, String> {
        let mut lab = Self::build()?;
        lab.lp.set_law(settings.law()).map_err(|e| e.to_string())?;
        lab.lp.reset();
        let (mut sum, mut n) = (0.0_f64, 0.0_f64);
        // The hand's effort: joint 1's torque through two first-order stages at
        // EFFORT_CUTOFF_HZ, exact for the control period.
        let a = 1.0
            - (-2.0
                * std::f64::consts::PI
                * EFFORT_CUTOFF_HZ
                * lab.lp.params().sensors.control_period_s)
                .exp();
        let (mut y1, mut y2) = (0.0_f64, 0.0_f64);
        let mut shift: Option<Vector2<f64>> = None;
        for (loads, h) in &self.load_log {
            let mut loads = loads.clone();
            let mut held = false;
            for load in &mut loads {
                if let Load::Spring {
                    link, s_m, anchor, ..
                } = load
                {
                    held = true;
                    let q = lab.lp.plant().state().q;
                    let d =
                        *shift.get_or_insert_with(|| lab.arm().point(&q, *link, *s_m) - *anchor);
                    *anchor += d;
                }
            }
            if !held {
                shift = None;
            }
            lab.lp.step_recording(&loads, *h, |s| {
                y1 += a * (s.external[0] - y1);
                y2 += a * (y1 - y2);
                sum += y2 * y2;
                n += 1.0;
            });
        }
        Ok((sum / n.max(1.0)).sqrt())
    }

    /// The student's drag replayed through the arm as set and through the baseline's preset.
    fn replayed_against(&self, b: &lessons::Baseline) -> Result<(f64, f64), String> {
        let lessons::BaselineSetup::ArmPreset(id) = b.setup else {
            return Err("a winch baseline".into());
        };
        let mut other = Self::build()?;
        other
            .load_preset_id(id)
            .map_err(|_| format!("unknown arm preset '{id}'"))?;
        Ok((
            self.replay_rms(&self.settings)?,
            self.replay_rms(&other.settings)?,
        ))
    }

    /// How far the tip can be from the base: the links' lengths together.
    fn reach(&self) -> f64 {
        self.arm().params().links.iter().map(|l| l.length_m).sum()
    }

    /// The tip's distance from the base now.
    fn reach_now(&self) -> f64 {
        let q = self.lp.plant().state().q;
        let pts = self.arm().joint_positions(&q);
        (pts[pts.len() - 1] - pts[0]).norm()
    }

    fn tip(&self) -> Vector2<f64> {
        self.arm().tip(&self.lp.plant().state().q)
    }

    /// Whether an arm lesson's task is done, and what the run shows in the student's numbers.
    fn observe(&self, l: &lessons::Lesson, tip0: Vector2<f64>) -> (bool, String) {
        let t = self.lp.time_s();
        let tail: Vec<&ArmSample> = self.history.iter().filter(|s| s.t_s >= t - 0.5).collect();
        let n = tail.len().max(1) as f64;
        let mean = |f: &dyn Fn(&ArmSample) -> f64| tail.iter().map(|s| f(s)).sum::<f64>() / n;
        let (e1, e2) = (mean(&|s| s.external[0]), mean(&|s| s.external[1]));
        let (d1, d2) = (mean(&|s| s.detected[0]), mean(&|s| s.detected[1]));
        let tip_n = mean(&|s| s.tip_sensor_n.norm());
        match l.goal {
            lessons::Goal::ArmRuns { seconds } => (
                t >= seconds,
                format!("Resting on the post, joint 1 felt {} N·m and its detector saw {} N·m; joint 2 felt {} N·m and saw {} N·m; a force sensor at the tip would read {} N.", fixed(e1, 2), fixed(d1, 2), fixed(e2, 2), fixed(d2, 2), fixed(tip_n, 2)),
            ),
            lessons::Goal::ArmTipMoved { metres } => {
                // Within 5 mm, as the winch's pull: the hand's spring holds the tip a little
                // short of the pointer.
                let moved = (self.tip() - tip0).norm();
                if moved < metres - 0.005 {
                    return (false, format!("The tip is {} cm from where the task started, of the {:.0} cm.", fixed(100.0 * moved, 1), 100.0 * metres));
                }
                let all = self.history.len().max(1) as f64;
                let rms = |i: usize| (self.history.iter().map(|s| s.external[i].powi(2)).sum::<f64>() / all).sqrt();
                (
                    true,
                    format!("Guiding the lighter virtual arm, your hand loaded joint 1 with {} N·m and joint 2 with {} N·m (RMS).", fixed(rms(0), 2), fixed(rms(1), 2)),
                )
            }
            _ => (false, "This lesson is on the winch.".into()),
        }
    }

    /// A point of the arm's plane on the canvas (CSS px).
    fn px(&self, p: Vector2<f64>) -> (f64, f64) {
        let (k, ox, oy) = self.scale;
        (ox + k * p.x, oy - k * p.y)
    }

    /// Apparent-mass ellipses at the tip: real (grey) and assisted (green), 0.1 m per kg.
    fn draw_ellipses(&self, ctx: &CanvasRenderingContext2d, tip: (f64, f64), width_px: f64) {
        let k = self.scale.0;
        let (real, virt) = self.apparent_masses();
        for (m, colour) in [(real, "rgba(90,90,90,0.8)"), (virt, "rgba(0,158,115,0.9)")] {
            if let ApparentMass::Ellipse {
                major_kg,
                minor_kg,
                angle_rad,
            } = m
            {
                ctx.set_stroke_style_str(colour);
                ctx.set_line_width(2.0);
                ctx.begin_path();
                let _ = ctx.ellipse(
                    tip.0,
                    tip.1,
                    (0.1 * k * major_kg).min(0.4 * width_px),
                    (0.1 * k * minor_kg).max(1.0),
                    -angle_rad,
                    0.0,
                    std::f64::consts::TAU,
                );
                ctx.stroke();
            }
        }
    }

    /// The post, where one is placed.
    fn draw_post(&self, ctx: &CanvasRenderingContext2d) {
        if let Some((c, r)) = self.post {
            let (cx, cy) = self.px(c);
            ctx.set_fill_style_str("#a0522d");
            ctx.begin_path();
            let _ = ctx.arc(cx, cy, r * self.scale.0, 0.0, std::f64::consts::TAU);
            ctx.fill();
        }
    }

    /// The hand's spring from the point grabbed to the pointer's smoothed anchor.
    fn draw_hand_spring(&self, ctx: &CanvasRenderingContext2d, q: &JointVector) {
        if let Grip::Pointer {
            link, s_m, anchor, ..
        } = self.grip
        {
            let shown = self.anchor_prev.map_or(anchor, |a| a.0);
            let (a, b) = (self.px(self.arm().point(q, link, s_m)), self.px(shown));
            ctx.set_stroke_style_str("#d55e00");
            ctx.set_line_width(2.0);
            ctx.begin_path();
            ctx.move_to(a.0, a.1);
            ctx.line_to(b.0, b.1);
            ctx.stroke();
            ctx.begin_path();
            let _ = ctx.arc(b.0, b.1, 6.0, 0.0, std::f64::consts::TAU);
            ctx.stroke();
        }
    }

    fn to_world(&self, x_px: f64, y_px: f64) -> Vector2<f64> {
        let (k, ox, oy) = self.scale;
        Vector2::new((x_px - ox) / k, (oy - y_px) / k)
    }

    fn apparent_masses(&self) -> (ApparentMass, ApparentMass) {
        let q: JointVector = self.lp.plant().state().q;
        let zero = JointVector::zeros();
        let m = self.arm().dynamics(&q, &zero).mass_matrix;
        let alpha = match self.lp.params().law {
            ArmLaw::Virtual(v) => v.alpha,
            _ => [0.0; MAX_LINKS],
        };
        let keep: Vec<f64> = alpha.iter().map(|a| 1.0 - a).collect();
        let mv = self
            .arm()
            .with_scaled_links(&keep)
            .dynamics(&q, &zero)
            .mass_matrix;
        (
            self.arm().apparent_mass(&q, &m),
            self.arm().apparent_mass(&q, &mv),
        )
    }
}

/// The links as thick strokes and the joints as dots, through the canvas points `pts`.
fn draw_links(ctx: &CanvasRenderingContext2d, pts: &[(f64, f64)]) {
    ctx.set_line_cap("round");
    for (l, colour) in ["#3b5b7a", "#5a86b0"]
        .iter()
        .enumerate()
        .take(pts.len() - 1)
    {
        let (a, b) = (pts[l], pts[l + 1]);
        ctx.set_stroke_style_str(colour);
        ctx.set_line_width(14.0);
        ctx.begin_path();
        ctx.move_to(a.0, a.1);
        ctx.line_to(b.0, b.1);
        ctx.stroke();
    }
    ctx.set_fill_style_str("#222");
    for &(x, y) in &pts[..pts.len() - 1] {
        ctx.begin_path();
        let _ = ctx.arc(x, y, 6.0, 0.0, std::f64::consts::TAU);
        ctx.fill();
    }
}

impl ArmLab {
    /// [`ArmLab::load_preset`] by its id's text (what native code and tests call).
    pub(crate) fn load_preset_id(&mut self, id: &str) -> Result<(), JsError> {
        let p = arm_preset(id).ok_or_else(|| {
            js(format!(
                "unknown arm preset '{}'; valid: {}",
                power_assist::error::echo(id),
                ARM_PRESETS.map(|p| p.id).join(", ")
            ))
        })?;
        let s = ArmSettings {
            law: p.law.into(),
            alpha1: p.alpha[0],
            alpha2: p.alpha[1],
            delta1: p.delta[0],
            delta2: p.delta[1],
            beta: p.beta,
            gamma: 1.0,
            gain: 2.0,
            coupling: true,
            // The observer watches; a preset keeps the student's K.
            momentum_gain_per_s: self.settings.momentum_gain_per_s,
        };
        self.lp.set_law(s.law()).map_err(js)?;
        self.settings = s;
        self.post = if p.post {
            Some(al::collision_post(self.lp.params()).map_err(js)?)
        } else {
            None
        };
        self.reset();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_arm_is_the_models_two_link_arm() {
        let p: ArmParams = serde_json::from_str(TWO_LINK_JSON).unwrap();
        assert_eq!(p, ArmParams::two_link());
    }

    /// Link 1 falling onto the post with nobody touching: the detector overshoots at the
    /// bump and the cue says why; guiding untouched never shows it.
    #[test]
    fn a_bump_is_cued_and_rest_is_not() {
        let mut lab = ArmLab::build().unwrap();
        lab.load_preset_id("collision").map_err(|_| ()).unwrap();
        let mut bumped = 0;
        for _ in 0..90 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            bumped += usize::from(lab.cue().starts_with("a bump"));
        }
        assert!(bumped > 0, "no frame of the fall showed the cue");
        // The cue stays to be read, and goes once the arm rests on the post.
        lab.advance(1.0).map_err(|_| ()).unwrap();
        assert!(
            lab.cue().starts_with("a bump"),
            "gone a second after the bump"
        );
        for _ in 0..3 {
            lab.advance(1.0).map_err(|_| ()).unwrap();
        }
        assert_eq!(lab.cue(), "", "resting on the post, the detector agrees");
        let mut lab = ArmLab::build().unwrap();
        lab.load_preset_id("guiding").map_err(|_| ()).unwrap();
        for _ in 0..180 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            assert_eq!(lab.cue(), "");
        }
        // A 20 N push held 0.5 s and let go: the arm swings on, and the detector reads a
        // torque no one applies (the physicist's model: -4.6 N·m 20 ms after the release).
        // While the push is on, and in the window's samples from before the release, no cue.
        lab.push_key(1.0, 0.0, 20.0).map_err(|_| ()).unwrap();
        for _ in 0..30 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            assert_eq!(lab.cue(), "", "a hand is on the arm");
        }
        lab.release();
        let mut swung = 0;
        for _ in 0..30 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            swung += usize::from(lab.cue().starts_with("the arm swings on"));
        }
        assert!(
            swung > 0,
            "no frame after the release showed the swing's cue"
        );
    }

    /// The defect: the cue was shown only while its cause lasted. After a drag let go, the
    /// virtual manipulator's light arm rings, and the swing's cue came and went with it:
    /// unreadable, announced again each time, and on a phone each appearance pushed the
    /// lesson's result 42 px down. Shown, it stays until the arm has been quiet for
    /// CUE_HOLD_S, and a hand on the arm takes it away at once.
    #[test]
    fn a_cue_stays_to_be_read() {
        for preset in ["guiding", "guiding-virtual"] {
            let mut lab = ArmLab::build().unwrap();
            lab.load_preset_id(preset).map_err(|_| ()).unwrap();
            lab.push_key(1.0, 0.0, 20.0).map_err(|_| ()).unwrap();
            lab.advance(0.5).map_err(|_| ()).unwrap();
            lab.release();
            let shown: Vec<bool> = (0..240)
                .map(|_| {
                    lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
                    !lab.cue().is_empty()
                })
                .collect();
            let first = shown.iter().position(|&s| s).expect("the swing is cued");
            let last = shown.iter().rposition(|&s| s).unwrap();
            assert!(
                shown[first..=last].iter().all(|&s| s),
                "{preset}: the cue went and came back: {shown:?}"
            );
            assert!(
                (last - first) as f64 / 60.0 >= CUE_HOLD_S - 0.05,
                "{preset}: shown {} frames",
                last - first + 1
            );
        }
        let mut lab = ArmLab::build().unwrap();
        lab.load_preset_id("guiding").map_err(|_| ()).unwrap();
        lab.push_key(1.0, 0.0, 20.0).map_err(|_| ()).unwrap();
        lab.advance(0.5).map_err(|_| ()).unwrap();
        lab.release();
        lab.advance(0.1).map_err(|_| ()).unwrap();
        assert!(!lab.cue().is_empty());
        lab.push_key(1.0, 0.0, 1.0).map_err(|_| ()).unwrap();
        assert_eq!(lab.cue(), "", "a hand on the arm again takes the cue away");
    }

    /// The defect: the base sat at 30 % of the canvas's height, and an arm that swung up
    /// (it coasts on after a release) left the canvas. Every pose within the reach is on it,
    /// at the projector's 520 px and a phone's 358 px.
    #[test]
    fn every_pose_of_the_arm_is_on_its_canvas() {
        let lab = ArmLab::build().unwrap();
        let reach = lab.reach();
        for side in [520.0, 358.0] {
            let (k, x, y) = layout(side, side);
            for (dx, dy) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
                let (px, py) = (x + k * reach * dx, y - k * reach * dy);
                assert!(
                    (0.0..=side).contains(&px) && (0.0..=side).contains(&py),
                    "{side} px: ({px}, {py})"
                );
            }
        }
    }

    /// A lab on `preset` with the virtual-manipulator lesson started where the tip is.
    fn lesson_lab(preset: &str) -> ArmLab {
        let mut lab = ArmLab::build().unwrap();
        lab.load_preset_id(preset).map_err(|_| ()).unwrap();
        lab.lesson = Some((lessons::lesson("virtual-manipulator").unwrap(), lab.tip()));
        lab
    }

    /// One frame (1/60 s) of the hand holding link 2's tip with its anchor at `anchor`.
    fn hand_at_tip(lab: &mut ArmLab, anchor: Vector2<f64>) {
        let l2 = lab.arm().params().links[1].length_m;
        lab.grip = Grip::Pointer {
            link: 1,
            s_m: l2,
            anchor,
            offset: Vector2::zeros(),
        };
        lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
    }

    #[test]
    fn presets_load_and_run() {
        let mut lab = ArmLab::build().unwrap();
        for p in ARM_PRESETS {
            lab.load_preset_id(p.id).map_err(|_| ()).unwrap();
            lab.advance(0.2).map_err(|_| ()).unwrap();
            let r: serde_json::Value = serde_json::from_str(&lab.readouts()).unwrap();
            assert!(r["detected"][0].as_f64().is_some_and(f64::is_finite));
        }
    }

    /// The virtual-manipulator lesson's claim, with a scripted hand as the page's pointer
    /// moves: the tip dragged 0.15 m sideways at 0.1 m/s in whole CSS pixels (3.2 mm steps at
    /// 1280×720). Replayed through the virtual arm and through plain guiding, the same drag
    /// takes about two-fifths of the effort (0.41 when this was written; asserted: below 0.6,
    /// inside the lesson's measured 31-57 %). The defect: the unsmoothed RMS counted the ripple
    /// each pixel step rings out of the light arm, and put the two arms near even (0.81 here,
    /// up to 1.15 on a 2 s drag), as students' drags found.
    #[test]
    fn the_same_drag_loads_joint_1_less_on_the_virtual_arm() {
        let mut lab = lesson_lab("guiding-virtual");
        let tip = lab.tip();
        let pixel = VIEW_M / 520.0;
        for k in 0..120 {
            let d = (0.1 * f64::from(k) / 60.0).min(0.16);
            hand_at_tip(
                &mut lab,
                tip + Vector2::new((d / pixel).round() * pixel, 0.0),
            );
        }
        let r: serde_json::Value = serde_json::from_str(&lab.lesson_result()).unwrap();
        assert_eq!(r["done"], true, "{r}");
        let (value, baseline) = (
            r["value"].as_f64().unwrap(),
            r["baseline"].as_f64().unwrap(),
        );
        assert!(value < 0.6 * baseline, "{r}");
        // The replay is deterministic: asked again, the same numbers.
        let again: serde_json::Value = serde_json::from_str(&lab.lesson_result()).unwrap();
        assert_eq!(r, again);
    }

    /// The lesson's answer within the reach, with a smooth (minimum-jerk) hand: the tip drawn
    /// 15 cm along +x in `seconds`, then held 1 s. The ratio of the hand's effort (see
    /// [`EFFORT_CUTOFF_HZ`]), virtual to plain guiding, from an independent model (its own
    /// code, the same arm, law, sensor chain and hand): 0.31 at 1 s and 0.49 at 0.3 s (0.308
    /// and 0.488 here when this was written); asserted within 0.05 (the two models' smoothing
    /// of static friction and their filters' discretisations differ). The lesson's explanation
    /// quotes this band, 31 to 49 %, for a smooth hand.
    #[test]
    fn a_drag_within_reach_loads_joint_1_less_the_less_quick_it_is() {
        const INDEPENDENT_RATIO_1_S: f64 = 0.31;
        const INDEPENDENT_RATIO_0_3_S: f64 = 0.49;
        let ratio = |seconds: f64| {
            let mut lab = lesson_lab("guiding-virtual");
            let from = lab.tip();
            for k in 1..=((seconds + 1.0) * 60.0) as u32 {
                let s = (f64::from(k) / 60.0 / seconds).min(1.0);
                let d = 0.15 * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
                hand_at_tip(&mut lab, from + Vector2::new(d, 0.0));
            }
            let r: serde_json::Value = serde_json::from_str(&lab.lesson_result()).unwrap();
            assert_eq!(r["done"], true, "{r}");
            let text = r["observation"].as_str().unwrap().to_string();
            (
                r["value"].as_f64().unwrap() / r["baseline"].as_f64().unwrap(),
                text,
            )
        };
        let (slow, text) = ratio(1.0);
        assert!(
            (slow - INDEPENDENT_RATIO_1_S).abs() < 0.05,
            "{slow}: {text}"
        );
        assert!(
            text.contains("Within its reach the lighter arm needed 3"),
            "{text}"
        );
        let (quick, text) = ratio(0.3);
        assert!(
            (quick - INDEPENDENT_RATIO_0_3_S).abs() < 0.05,
            "{quick}: {text}"
        );
    }

    /// The defect: the sentence after the two numbers was chosen by the reach alone, and a
    /// student's pull to 66.6 cm (past 95 % of the 70 cm reach) that came out lighter (0.0531
    /// against 0.0829 N·m) was told it "loads you more". The numbers choose first.
    #[test]
    fn the_result_follows_the_students_numbers_before_the_reach() {
        let mut lab = ArmLab::build().unwrap();
        lab.farthest_m = 0.666;
        let lighter = lab.why_so(0.0531, 0.0829);
        assert!(
            lighter.contains("needed 64 %") && !lighter.contains("took more"),
            "{lighter}"
        );
        let heavier = lab.why_so(0.958, 0.230);
        assert!(
            heavier.contains("pulled the arm out nearly straight") && heavier.contains("417 %"),
            "{heavier}"
        );
        lab.farthest_m = 0.5;
        assert!(lab.why_so(0.1, 0.09).contains("gained nothing"));
        assert!(lab
            .why_so(0.03, 0.09)
            .starts_with(" Within its reach the lighter arm needed 33 %"));
    }

    /// The defect: a replay re-used the logged anchor of a second grip, and after a release
    /// the replayed arms had moved apart, so the baseline's hand pulled its arm from
    /// centimetres away. Scripted: a quick drag (10 cm in 0.4 s), let go for 1 s while both arms
    /// coast apart, then the tip grabbed where it is and drawn 5 cm in 1 s and held. Replayed
    /// from where each arm's tip is at the second grab, the virtual arm needs less than plain
    /// guiding, as the lesson says of a drag within reach; with the logged anchors the
    /// baseline's second grip started stretched, and joint 1's RMS said otherwise.
    #[test]
    fn a_second_grip_is_replayed_from_where_the_replayed_arm_is() {
        let mut lab = lesson_lab("guiding-virtual");
        let drag = |lab: &mut ArmLab, d: Vector2<f64>, seconds: f64, hold: f64| {
            let from = lab.tip();
            let frames = (seconds * 60.0) as u32;
            for k in 1..=frames + (hold * 60.0) as u32 {
                let s = (f64::from(k) / f64::from(frames)).min(1.0);
                hand_at_tip(lab, from + d * (s * s * (3.0 - 2.0 * s)));
            }
        };
        drag(&mut lab, Vector2::new(0.1, 0.0), 0.4, 0.0);
        lab.release();
        for _ in 0..60 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
        }
        drag(&mut lab, Vector2::new(0.05, 0.0), 1.0, 0.5);
        let (value, baseline) = lab
            .replayed_against(
                &lessons::lesson("virtual-manipulator")
                    .unwrap()
                    .baseline
                    .unwrap(),
            )
            .unwrap();
        // 0.21 against 0.47 N·m when this was written (0.45); with the logged anchors the
        // baseline read 3.1 N·m (0.065).
        let ratio = value / baseline;
        assert!((0.2..0.8).contains(&ratio), "{value} against {baseline}");
    }

    /// The other half of the lesson's answer: a sweep that pulls the arm out straight (the tip
    /// drawn 0.55 m at 0.1 m/s across the base-to-tip line, ending 0.74 m from the base, past
    /// the 0.7 m reach, then held 0.4 s) takes more effort on the virtual arm than on plain
    /// guiding (0.238 against 0.142 N·m smoothed, 0.65 against 0.20 unsmoothed, when this was
    /// written; asserted: more than 1.5 times), and the arm swings (joint 1 past 2 rad/s),
    /// where plain guiding stays under 1 rad/s. An independent model found why: beyond the reach the hand cannot damp the
    /// straightened arm's elbow mode, friction compensation removes its only damping, and the
    /// lagged inertia compensation makes it grow (linearised at the held straight pose: 2.34 Hz,
    /// growing e-fold every 0.32 s; plain guiding's 1.58 Hz mode decays); within the reach the
    /// virtual arm loads the hand less.
    #[test]
    fn a_sweep_out_of_reach_loads_joint_1_more_on_the_virtual_arm() {
        let sweep = |preset: &str| {
            let mut lab = lesson_lab(preset);
            let q = lab.lp.plant().state().q;
            let pts = lab.arm().joint_positions(&q);
            let (base, tip) = (pts[0], pts[pts.len() - 1]);
            let d = tip - base;
            let across = Vector2::new(-d.y, d.x).normalize();
            let reach = lab.reach();
            assert!(
                (tip + across * 0.55 - base).norm() > reach,
                "the sweep ends out of reach"
            );
            let mut peak: f64 = 0.0;
            for k in 0..(0.55 / 0.1 * 60.0) as u32 + 24 {
                let s = (0.1 * f64::from(k) / 60.0).min(0.55);
                hand_at_tip(&mut lab, tip + across * s);
                peak = peak.max(lab.lp.plant().state().qd[0].abs());
            }
            let r: serde_json::Value = serde_json::from_str(&lab.lesson_result()).unwrap();
            (r, peak)
        };
        let (r, peak) = sweep("guiding-virtual");
        let (value, baseline) = (
            r["value"].as_f64().unwrap(),
            r["baseline"].as_f64().unwrap(),
        );
        assert!(value > 1.5 * baseline, "{r}");
        // The result tells the student why: the drag pulled the arm out straight.
        assert!(
            r["observation"]
                .as_str()
                .unwrap()
                .contains("pulled the arm out nearly straight"),
            "{r}"
        );
        assert!(peak > 2.0, "the light arm swings: {peak} rad/s");
        let (_, guided) = sweep("guiding");
        assert!(guided < 1.0, "plain guiding: {guided} rad/s");
    }
}
