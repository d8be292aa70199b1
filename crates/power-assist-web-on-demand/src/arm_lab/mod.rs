//! The page's second scene: the 2-link arm of Sec. 2.2 and 3.2 in a vertical plane. The
//! student grabs any point of either link (the same spring coupling as the winch), sets the
//! virtual link masses per link, places a post to collide with, and watches true and detected
//! torques per joint and the tip's apparent-mass ellipse for the real and the assisted arm.

mod cues;
mod feed;
#[cfg(feature = "test-hooks")]
mod hooks;
mod lesson_run;
mod pointer;
mod view;

use lesson_run::LOAD_LOG_CAP;

use std::collections::VecDeque;

use nalgebra::Vector2;
use power_assist::arm::{ApparentMass, Arm, ArmParams, JointVector, MAX_LINKS};
use power_assist::arm_loop::{self as al, ArmLaw, ArmLoop, ArmLoopParams, ArmSample, Load};
use power_assist_plot::{Chart, Series, Style};
use wasm_bindgen::prelude::*;

use power_assist_web_common::lessons::fixed;
use power_assist_web_common::pointer::{
    frame_target, smooth_anchor, ANCHOR_SLICE_S, POINTER_DAMPING_N_S_PER_M,
    POINTER_STIFFNESS_N_PER_M,
};
use power_assist_web_common::settings::{arm_preset, ArmSettings, ARM_PRESETS};
use power_assist_web_common::{
    canvas_arg, cleared, css_size, draw_chart, hit, js, lessons, pixel_ratio, text_arg,
};
use web_sys::CanvasRenderingContext2d;

/// The shipped arm description, the same file `power-assist inverse-dynamics` is tested on.
pub const TWO_LINK_JSON: &str = include_str!("../../../power-assist/arms/two-link.json");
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
    /// The Estimators panel's feed (every control period, see [`power_assist_web_common::tap`]),
    /// kept only while the panel asks for it.
    tap: Option<Vec<f64>>,
    /// The Estimators panel's momentum observer, while it is on (see `feed.rs`).
    observer: Option<crate::arm::ArmArena>,
    /// The loads of every slice since the lesson started (the hand, the post), for its
    /// baseline's replay.
    load_log: Vec<(Vec<Load>, f64)>,
    /// The tip's farthest distance from the base since the lesson started (m): a drag that
    /// pulled the arm out straight is told so.
    farthest_m: f64,
    /// The last cue whose cause was seen, and when (see [`CUE_HOLD_S`]).
    held_cue: Option<(&'static str, f64)>,
}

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
        if let Some(a) = self.observer.as_mut() {
            a.clear();
        }
        self.tap = self.tap.as_ref().map(|_| Vec::new());
        self.held_cue = None;
        self.release();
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
                power_assist_web_common::tap::push_arm(tap, s);
                if ((s.t_s / period).round() as u64).is_multiple_of(DECIMATION) {
                    hist.push_back(*s);
                    while hist.len() as u64 > keep {
                        hist.pop_front();
                    }
                }
            });
        }
        self.feed_observer().map_err(js)?;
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

    /// Simulated time.
    pub fn time_s(&self) -> f64 {
        self.lp.time_s()
    }
}

impl ArmLab {
    /// The arm (owned by the loop's plant).
    pub(crate) fn arm(&self) -> &Arm {
        self.lp.plant().arm()
    }

    pub(crate) fn build() -> Result<Self, String> {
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
            observer: None,
            load_log: Vec::new(),
            farthest_m: 0.0,
            held_cue: None,
        })
    }

    pub(crate) fn tip(&self) -> Vector2<f64> {
        self.arm().tip(&self.lp.plant().state().q)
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
mod tests;
