//! The browser page's handle over the model crate: one exported type, [`Lab`], wrapping the
//! closed loop. Only numbers, strings and canvases cross the boundary. Every exported method
//! returns `Result<_, JsError>` where input can be bad, converts errors in one place, and
//! never panics; a panic would still be reported on the page by the hook [`start`] installs.

mod baseline;
mod equations;
mod feed;
mod scene;
mod stability;

use std::collections::VecDeque;

use power_assist::closed_loop::{ClosedLoop, Hand, PeriodClock, Sample, CSV_HEADER, MAX_STEP_S};
use power_assist::experiments::{self as ex, Scenario};
use power_assist_plot::{Chart, Series, Style};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use power_assist_page::lessons::fixed;
use power_assist_page::pointer::{
    frame_target, smooth_anchor, ANCHOR_SLICE_S, POINTER_DAMPING_N_S_PER_M,
    POINTER_STIFFNESS_N_PER_M,
};
pub use power_assist_page::settings;
use power_assist_page::{
    canvas_arg, css_size, draw_chart, hit, js, lessons, pixel_ratio, text_arg,
};
pub use power_assist_page::{PLOT_DECIMATION, PLOT_WINDOW_S};
use scene::{Camera, SceneState};
use settings::Settings;

/// Seconds of every control period kept for the CSV export (60 s is 230,000 rows, 15 MB).
pub const RECORD_S: f64 = 60.0;
/// Longest simulated time one `advance` accepts (a frame of a stalled tab is capped by the page).
pub const MAX_ADVANCE_S: f64 = 1.0;

/// Installs the panic hook that shows the message on the page (`#panic`) as well as the
/// console.
#[wasm_bindgen(start)]
pub fn start() {
    power_assist_page::install_panic_hook();
}

/// How the hand is on the weight.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Grip {
    Free,
    Pointer { anchor_depth_m: f64 },
    Key { force_n: f64 },
}

/// A lesson under way (its run is the record since it started).
#[derive(Debug, Clone, Copy)]
struct LessonRun {
    lesson: &'static lessons::Lesson,
}

/// Where a preset's protocol stands.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Run {
    /// Free play: no protocol, the plots roll.
    Free,
    /// A preset's protocol is running; it ends after this many control periods, as
    /// `power-assist reproduce` runs it.
    Protocol { periods: usize },
    /// The protocol ended: the run paused and its table froze.
    Done,
}

/// The table of a completed protocol, kept until another completes.
#[derive(Debug, Clone)]
struct Frozen {
    preset: &'static str,
    title: &'static str,
    rows: Vec<ReportRow>,
}

/// A hand force beyond this, either way, counts as a side of a wobble (noise and rounding
/// stay far below it: ±0.1 N with nobody touching).
const WOBBLE_N: f64 = 0.3;
/// A detected force beyond this on average with nobody touching is worth a cue (the
/// converters' noise averages to a few hundredths of a newton; a 50 % wrong F̂_c reads
/// about 0.5 N).
const GHOST_N: f64 = 0.3;
/// The wobble's cue: a 1 mm jump of the pointer's target gives at once 20 N·s/m × 1 mm over
/// the anchor's 50 ms smoothing, 0.4 N, falling to the spring's 300 N/m × 1 mm = 0.3 N.
const WOBBLE_CUE: &str =
    "your force wobbles: the page pulls the weight through a springy link from your pointer, and each millimetre the pointer jumps is about 0.4 N";

/// Ringing is called hunting only with this much inertia compensation and no hand on the
/// weight (a jerky drag rings too, for other reasons); Fig. 9's is at 0.85 and above.
const HUNTING_CUE_ALPHA: f64 = 0.8;

/// The simulator behind the page.
#[wasm_bindgen]
pub struct Lab {
    lp: ClosedLoop,
    settings: Settings,
    scenario: Option<Scenario>,
    run: Run,
    protocol_clock: PeriodClock,
    frozen: Option<Frozen>,
    bands: Vec<Option<(f64, f64)>>,
    run_start_s: f64,
    recording: VecDeque<Sample>,
    dropped: bool,
    history: VecDeque<Sample>,
    grip: Grip,
    ever_held: bool,
    lesson: Option<LessonRun>,
    anchor_prev: Option<(f64, f64)>,
    /// The pointer's target at the end of the last frame (see [`frame_target`]).
    target_from: Option<f64>,
    grab_offset_m: f64,
    camera: Camera,
    map: Option<stability::MapState>,
    /// The Estimators panel's feed (every control period's measured signals, see
    /// [`power_assist_page::tap`]), kept only while the panel asks for it.
    tap: Option<Vec<f64>>,
    /// The lesson's observation from the extra module's last arm-collision table.
    detectors_seen: Option<String>,
    /// Counts the changes of `settings` (see [`Lab::settings_revision`]).
    revision: u32,
    /// The hand's input of every free-play slice since the lesson started, for its baseline's
    /// replay ([`baseline`]).
    hand_log: Vec<(Hand, f64)>,
}

fn scenario_for(id: &str) -> Option<Scenario> {
    ex::preset(id)
}

#[wasm_bindgen]
impl Lab {
    /// A simulator with these settings (JSON, as [`Lab::settings_json`] gives), or the defaults
    /// when `settings_json` is empty.
    #[wasm_bindgen(constructor)]
    pub fn new(settings_json: &JsValue) -> Result<Lab, JsError> {
        let settings_json = text_arg(settings_json, "settings_json")?;
        let settings_json = settings_json.as_str();
        let settings = if settings_json.trim().is_empty() {
            Settings::default()
        } else {
            Settings::from_json(settings_json).map_err(js)?
        };
        Self::build(settings).map_err(js)
    }

    /// The settings in force, as JSON.
    pub fn settings_json(&self) -> String {
        self.settings.to_json()
    }

    /// A number that changes whenever the settings do (applied, a preset or lesson loaded,
    /// or the preset turned custom by a drag): the page reads the settings again only then,
    /// instead of polling [`Lab::settings_json`] every frame.
    pub fn settings_revision(&self) -> u32 {
        self.revision
    }

    /// Applies new settings without resetting the run. On error nothing changes.
    pub fn apply_settings(&mut self, settings_json: &JsValue) -> Result<(), JsError> {
        let settings_json = text_arg(settings_json, "settings_json")?;
        let settings_json = settings_json.as_str();
        let s = Settings::from_json(settings_json).map_err(js)?;
        let mut params = s.loop_params();
        params.initial_omega_rad_s = self.lp.params().initial_omega_rad_s;
        self.lp.reconfigure(params).map_err(js)?;
        if s.preset != self.settings.preset {
            // Touching a control makes the preset custom: free play, the last table kept.
            self.scenario = scenario_for(&s.preset);
            self.bands = self.scenario.as_ref().map(preset_bands).unwrap_or_default();
            self.run = Run::Free;
        }
        self.settings = s;
        self.revision = self.revision.wrapping_add(1);
        Ok(())
    }

    /// Loads a preset (the paper's protocol, gains and rig) and restarts the run from its
    /// initial state. Unknown ids are refused.
    pub fn load_preset(&mut self, id: &JsValue) -> Result<(), JsError> {
        self.load_preset_text(&text_arg(id, "id")?).map_err(js)
    }

    /// The guided lessons as JSON `[{"id", "title", "question", "choices", "task", "explain",
    /// "equation", "figure", "now_try"}]`, in teaching order.
    pub fn lessons_json() -> String {
        let items: Vec<serde_json::Value> = lessons::LESSONS
            .iter()
            .map(|l| {
                let preset = match l.setup {
                    lessons::Setup::Preset(p) => Some(p),
                    _ => None,
                };
                let arm_preset = match l.setup {
                    lessons::Setup::ArmPreset(p) => Some(p),
                    _ => None,
                };
                let standard_input = match l.goal {
                    lessons::Goal::DetectorsCompared { scenario } => Some(scenario),
                    _ => None,
                };
                serde_json::json!({"id": l.id, "screen": l.screen(), "preset": preset, "title": l.title,
                    "question": l.question, "choices": l.choices, "answer": l.answer, "task": l.task, "explain": l.explain,
                    "equation": l.equation, "figure": l.figure, "now_try": l.now_try,
                    "standard_input": standard_input, "panel": l.panel(),
                    "baseline": l.baseline.map(|b| b.what), "arm_preset": arm_preset})
            })
            .collect();
        serde_json::Value::Array(items).to_string()
    }

    /// Starts a lesson: sets the winch up as the lesson says and restarts the run.
    pub fn start_lesson(&mut self, id: &JsValue) -> Result<(), JsError> {
        self.start_lesson_text(&text_arg(id, "id")?).map_err(js)
    }

    /// Takes up a lesson after a reload: its goal is measured from now on, with the settings as
    /// they are (the lesson's set-up and whatever the student changed since, which the page
    /// saved); nothing is reset.
    pub fn resume_lesson(&mut self, id: &JsValue) -> Result<(), JsError> {
        let id = text_arg(id, "id")?;
        let l = lessons::lesson(&id)
            .filter(|l| l.screen() != "arm")
            .ok_or_else(|| {
                js(format!(
                    "unknown lesson '{}'",
                    power_assist::error::echo(&id)
                ))
            })?;
        self.lesson = Some(LessonRun { lesson: l });
        Ok(())
    }

    /// The lesson under way as JSON `{"id", "done", "observation", "value", "baseline",
    /// "unit"}` (`id` null when none): the observation is measured from the student's own
    /// run. Cheap, for the page's status every half second: `value`, `baseline` and `unit`
    /// are null here (see [`Lab::lesson_result`]).
    pub fn lesson_progress(&self) -> String {
        self.progress_json(false)
    }

    /// [`Lab::lesson_progress`] with the claim beside its baseline once the task is done: the
    /// student's hand replayed, or the protocol run again (milliseconds to a second for a
    /// long lesson: asked when the student presses Check, not every frame).
    pub fn lesson_result(&self) -> String {
        self.progress_json(true)
    }
}

impl Lab {
    fn progress_json(&self, compare: bool) -> String {
        let Some(run) = self.lesson else {
            return serde_json::json!({"id": null, "done": false, "observation": "",
                "value": null, "baseline": null, "unit": null})
            .to_string();
        };
        let (done, mut observation) = self.observe(&run);
        // The claim beside its baseline, once the task is done (a replay costs a few ms).
        let compared = if done && compare {
            self.compared(run.lesson)
        } else {
            None
        };
        if let (Some(c), Some(b)) = (&compared, run.lesson.baseline) {
            let then = baseline::sentence(&b, c, &observation);
            observation.push_str(&then);
        }
        serde_json::json!({"id": run.lesson.id, "done": done, "observation": observation,
            "value": compared.as_ref().map(|c| c.value),
            "baseline": compared.as_ref().and_then(|c| c.baseline),
            "unit": compared.as_ref().map(|c| c.unit)})
        .to_string()
    }
}

#[wasm_bindgen]
impl Lab {
    /// The presets of the model's registry for the page's menu, as JSON
    /// `[{"id", "menu", "title"}]` in the paper's order.
    pub fn presets_json() -> String {
        let items: Vec<serde_json::Value> = ex::PRESETS
            .iter()
            .map(|p| serde_json::json!({"id": p.id, "menu": p.menu, "title": p.title}))
            .collect();
        serde_json::Value::Array(items).to_string()
    }

    /// Restarts the run from the initial state of the settings (or of the active preset,
    /// whose protocol then runs again).
    pub fn reset(&mut self) {
        self.lp.reset();
        self.clear_records();
        self.run = self.protocol_of(self.scenario.as_ref());
    }

    /// Advances the simulation by `dt_s` of simulated time (0 to 1 s) at the 0.26 ms period.
    /// A preset's protocol stops at its end: then the table freezes and `true` is returned
    /// (the page pauses). A hand on the weight during a protocol makes the run custom.
    pub fn advance(&mut self, dt_s: f64) -> Result<bool, JsError> {
        if !dt_s.is_finite() || !(0.0..=MAX_ADVANCE_S).contains(&dt_s) {
            return Err(js(format!(
                "dt_s must be a number in [0, {MAX_ADVANCE_S}], got {}",
                power_assist::error::number(dt_s)
            )));
        }
        if let Run::Protocol { periods } = self.run {
            if self.grip == Grip::Free {
                return Ok(self.advance_protocol(dt_s, periods));
            }
            self.become_custom();
        }
        if self.run == Run::Done && dt_s > 0.0 {
            // Played on after the protocol's end: free play, the frozen table kept.
            self.run = Run::Free;
        }
        self.advance_free(dt_s);
        Ok(false)
    }

    /// The pointer at a canvas point (CSS px from the scene's top left): grabs the weight if
    /// it lands on it (or drags it, while held) and says whether it holds. The point grabbed
    /// keeps its offset from the cord's end, so grabbing does not pull.
    pub fn grab_at(&mut self, x_px: f64, y_px: f64) -> Result<bool, JsError> {
        if !x_px.is_finite() || !y_px.is_finite() {
            return Err(js("x_px and y_px must be finite numbers"));
        }
        let at = self.camera.depth_at(y_px);
        if !matches!(self.grip, Grip::Pointer { .. }) {
            let depth = self.lp.plant().depth_m();
            let (top, bottom) = self.camera.weight_span(depth);
            if !hit::grabs((x_px, y_px), top, bottom) {
                return Ok(false);
            }
            self.grab_offset_m = at - depth;
        }
        self.grip = Grip::Pointer {
            anchor_depth_m: at - self.grab_offset_m,
        };
        self.ever_held = true;
        Ok(true)
    }

    /// Pushes with the keyboard force: `direction` +1 down, −1 up.
    pub fn push_key(&mut self, direction: f64) -> Result<(), JsError> {
        if direction != 1.0 && direction != -1.0 {
            return Err(js(format!(
                "direction must be 1 (down) or -1 (up), got {}",
                power_assist::error::number(direction)
            )));
        }
        self.grip = Grip::Key {
            force_n: direction * self.settings.key_force_n,
        };
        self.ever_held = true;
        Ok(())
    }

    /// Lets go.
    pub fn release(&mut self) {
        self.grip = Grip::Free;
        self.anchor_prev = None;
        self.target_from = None;
    }

    /// Simulated time since the run started.
    pub fn time_s(&self) -> f64 {
        self.lp.time_s() - self.run_start_s
    }

    /// What the page shows as numbers, as JSON: `time_s`, `velocity_rad_s` (the A/D's),
    /// `true_velocity_rad_s`, `manual_torque_nm` (true T_o, hand plus auxiliary weight),
    /// `detected_torque_nm` (T̂_o, eq. 5), `motor_torque_nm` (K_t I), `depth_m`, `holding`,
    /// `status` (saturations and limits, empty when none applies), `cue` (what the physics does
    /// that a student would not expect, or how to start; empty when nothing), `weight_x`/`weight_y` (the
    /// weight's centre on the scene, CSS px), `px_per_m` and `drum_radius_m` (force at the
    /// hand = torque / r).
    pub fn readouts(&self) -> String {
        let s = self.lp.sample();
        let depth = self.lp.plant().depth_m();
        let (x, y) = self.camera.weight_centre(depth);
        serde_json::json!({
            "time_s": self.time_s(),
            "velocity_rad_s": s.omega_meas_rad_s,
            "true_velocity_rad_s": s.omega_rad_s,
            "manual_torque_nm": s.manual_torque_nm,
            "detected_torque_nm": s.detected_manual_torque_nm,
            "motor_torque_nm": s.motor_torque_nm,
            "depth_m": depth,
            "holding": self.grip != Grip::Free,
            "status": self.status(),
            "cue": self.cue(),
            "weight_x": x,
            "weight_y": y,
            "px_per_m": self.camera.px_per_m,
            "drum_radius_m": self.lp.params().winch.drum_radius_m,
        })
        .to_string()
    }

    /// Draws the winch; returns where the weight's centre is drawn, `[x, y]` in CSS px (the
    /// page marks it on the canvas for a test's pointer).
    pub fn draw_scene(&mut self, canvas: &JsValue, dpr: f64) -> Result<Vec<f64>, JsError> {
        let dpr = pixel_ratio(dpr)?;
        let canvas = &canvas_arg(canvas, "canvas")?;
        let (w, h) = css_size(canvas, dpr, "canvas")?;
        if self.camera.width_px != w || self.camera.height_px != h {
            let top = self.camera.top_m;
            self.camera = Camera {
                top_m: top,
                ..Camera::new(w, h)
            };
        }
        let p = self.lp.params().winch;
        let depth = self.lp.plant().depth_m();
        // The view holds still while the pointer holds the weight: the pointer's depth is read
        // through the camera, and a camera that followed would drag the anchor along with it.
        if !matches!(self.grip, Grip::Pointer { .. }) {
            self.camera.follow(depth, p.travel_m);
        }
        let s = self.lp.sample();
        let r = p.drum_radius_m;
        let state = SceneState {
            depth_m: depth,
            theta_rad: self.lp.plant().state().theta_rad,
            travel_m: p.travel_m,
            aux: p.aux_mass_kg > 0.0,
            manual_force_n: s.manual_torque_nm / r,
            detected_force_n: s.detected_manual_torque_nm / r,
            anchor_depth_m: match self.grip {
                Grip::Pointer { anchor_depth_m } => Some(anchor_depth_m),
                _ => None,
            },
            cue: self.cue(),
        };
        scene::draw(canvas, &self.camera, &state, dpr).map_err(js)?;
        let (x, y) = self.camera.weight_centre(depth);
        Ok(vec![x, y])
    }

    /// Draws the four live plots (velocity, acceleration, manual torque, motor torque); a null
    /// in place of a canvas skips that plot.
    pub fn draw_plots(
        &self,
        velocity: &JsValue,
        acceleration: &JsValue,
        manual: &JsValue,
        motor: &JsValue,
        dpr: f64,
    ) -> Result<(), JsError> {
        let dpr = pixel_ratio(dpr)?;
        // A plot the page does not show (the Intro hides three) is passed as null: skipped.
        let arg = |v: &JsValue, name: &str| -> Result<Option<HtmlCanvasElement>, JsError> {
            if v.is_null() || v.is_undefined() {
                Ok(None)
            } else {
                canvas_arg(v, name).map(Some)
            }
        };
        let velocity = &arg(velocity, "velocity")?;
        let acceleration = &arg(acceleration, "acceleration")?;
        let manual = &arg(manual, "manual")?;
        let motor = &arg(motor, "motor")?;
        for (canvas, chart) in [
            (velocity, self.velocity_chart()),
            (
                acceleration,
                self.simple_chart(
                    ("Angular acceleration (filtered)", "θ̈ (rad/s²)"),
                    |s| s.accel_filtered_rad_s2,
                    2,
                    10.0,
                ),
            ),
            (manual, self.manual_chart()),
            (
                motor,
                self.simple_chart(
                    ("Motor torque K_t I", "T_m (mN·m)"),
                    |s| 1e3 * s.motor_torque_nm,
                    3,
                    1.0,
                ),
            ),
        ] {
            if let Some(canvas) = canvas {
                draw_chart(canvas, &chart, dpr)?;
            }
        }
        Ok(())
    }

    /// The active law and the detector as MathML with the live numbers.
    pub fn equations_mathml(&self) -> String {
        let (h, s) = (self.lp.hats(), self.lp.sample());
        format!(
            "{}{}",
            equations::law_mathml(&self.lp.params().law, h, s),
            equations::detector_mathml(h, s)
        )
    }

    /// The paper-versus-live table as JSON `{"state", "preset", "title", "rows"}`: `state` is
    /// `running` (a preset's protocol; `live` is null until it ends), `done` (its table frozen),
    /// `last` (free play after a completed preset: that preset's frozen table) or `free` (the
    /// student's own effort). Rows: `{"quantity", "unit", "paper", "live", "theory", "band":
    /// [min, max], "role"}`, `role` `input` for a calibration number.
    pub fn preset_report(&self) -> String {
        let (state, preset, title, rows) = match (&self.scenario, self.run, &self.frozen) {
            (Some(sc), Run::Protocol { .. }, _) => {
                ("running", sc.id, sc.title, self.metric_rows(sc, false))
            }
            (_, Run::Done, Some(f)) => ("done", f.preset, f.title, f.rows.clone()),
            (_, _, Some(f)) => ("last", f.preset, f.title, f.rows.clone()),
            _ => {
                let rec = self.record();
                ("free", "custom", "", self.effort_rows(&rec))
            }
        };
        let items: Vec<serde_json::Value> = rows
            .into_iter()
            .map(|r| {
                serde_json::json!({"id": r.id, "quantity": r.quantity, "unit": r.unit, "paper": r.paper, "live": r.live,
                    "theory": r.theory, "band": r.band.map(|b| [b.0, b.1]),
                    "role": if r.input { "input" } else { "output" }, "note": r.note})
            })
            .collect();
        serde_json::json!({"state": state, "preset": preset, "title": title, "rows": items})
            .to_string()
    }

    /// The recorded run as CSV, the columns of `power-assist simulate`.
    pub fn csv(&self) -> String {
        let mut out = String::with_capacity(self.recording.len() * 90 + 200);
        out.push_str(CSV_HEADER);
        out.push('\n');
        for s in &self.recording {
            out.push_str(&s.csv_row());
        }
        out
    }

    /// Number of recorded control periods.
    pub fn recorded_samples(&self) -> usize {
        self.recording.len()
    }

    /// Sets the charts' text size to `scale` times the usual (the page's present mode). Refused
    /// by name outside [1, 2]; then nothing changes.
    pub fn set_chart_text_scale(scale: f64) -> Result<(), JsError> {
        power_assist_page::set_text_scale(scale)
    }

    /// Runs the Fig. 7(d) closed loop for `seconds` of simulated time off-screen (for the page's
    /// speed measurement; the page times it). Returns the final velocity.
    pub fn benchmark(seconds: f64) -> Result<f64, JsError> {
        if !seconds.is_finite() || !(0.0..=60.0).contains(&seconds) {
            return Err(js(format!(
                "seconds must be a number in [0, 60], got {}",
                power_assist::error::number(seconds)
            )));
        }
        let sc = ex::fig7('d').ok_or_else(|| js("fig7d preset missing"))?;
        let mut lp = ClosedLoop::new(sc.params).map_err(js)?;
        lp.step(Hand::Free, seconds);
        Ok(lp.sample().omega_rad_s)
    }
}

/// One row of the page's paper-versus-live table.
#[derive(Debug, Clone)]
struct ReportRow {
    /// The row's id in `reproduce --json` (`fig7a.initial_rate`), empty for the student's own.
    id: String,
    quantity: &'static str,
    unit: &'static str,
    paper: Option<f64>,
    live: Option<f64>,
    theory: Option<f64>,
    /// The quantisation band of the preset's metric (D/A offsets of ±½ LSB), as the report's.
    band: Option<(f64, f64)>,
    /// The paper's number is a calibration input of the model.
    input: bool,
    /// Why model and paper differ, or what the row is (the report's note), empty if nothing.
    note: &'static str,
}

/// Each metric's quantisation band for a preset, as `reproduce` reports it.
fn preset_bands(sc: &Scenario) -> Vec<Option<(f64, f64)>> {
    let runs: Vec<Vec<ex::Metric>> = sc
        .band_scenarios()
        .unwrap_or_default()
        .into_iter()
        .filter_map(|shifted| shifted.run().ok().map(|s| ex::metrics(&shifted, &s)))
        .collect();
    let n = runs.first().map_or(0, Vec::len);
    (0..n)
        .map(|i| {
            let values: Vec<f64> = runs.iter().filter_map(|r| r.get(i)?.model).collect();
            let lo = values.iter().copied().reduce(f64::min)?;
            let hi = values.iter().copied().reduce(f64::max)?;
            Some((lo, hi))
        })
        .collect()
}

impl Lab {
    /// [`Lab::load_preset`] by its id's text (what native code and tests call).
    pub(crate) fn load_preset_text(&mut self, id: &str) -> Result<(), String> {
        let s = Settings::preset(id)?;
        let mut next = Self::build(s)?;
        next.camera = self.camera;
        next.frozen = self.frozen.take();
        next.map = self.map.take();
        next.keep_panel_state_of(self);
        *self = next;
        Ok(())
    }

    /// [`Lab::start_lesson`] by its id's text.
    pub(crate) fn start_lesson_text(&mut self, id: &str) -> Result<(), String> {
        let l = lessons::lesson(id)
            .ok_or_else(|| format!("unknown lesson '{}'", power_assist::error::echo(id)))?;
        if let lessons::Setup::Preset(p) = l.setup {
            self.load_preset_text(p)?;
        } else {
            let mut next = Self::build(l.winch_settings()?)?;
            next.camera = self.camera;
            next.frozen = self.frozen.take();
            next.keep_panel_state_of(self);
            *self = next;
        }
        self.lesson = Some(LessonRun { lesson: l });
        self.hand_log.clear();
        Ok(())
    }

    /// A line on saturations and limits, empty when none applies.
    fn status(&self) -> String {
        let s = self.lp.sample();
        let mut parts = Vec::new();
        if s.current_saturated {
            parts.push("servo amplifier at its 9.8 A limit");
        }
        if s.velocity_saturated {
            parts.push("velocity A/D saturated at 66 rad/s");
        }
        match self.lp.contact() {
            power_assist::plant::Contact::AtFloor => parts.push("weight on the floor"),
            power_assist::plant::Contact::AtTop => parts.push("weight at the top stop"),
            power_assist::plant::Contact::Stuck => parts.push("held by static friction"),
            power_assist::plant::Contact::Sliding { .. } => {}
        }
        if self.dropped {
            parts.push("recording keeps the last 60 s");
        }
        parts.join("; ")
    }

    /// Whether the lesson's task is done, and what the run shows, in a sentence with the
    /// student's own numbers.
    fn observe(&self, run: &LessonRun) -> (bool, String) {
        let p = self.lp.params();
        let r = p.winch.drum_radius_m;
        let aux = p.winch.aux_weight_torque_nm();
        match run.lesson.goal {
            lessons::Goal::PullDown { metres } => {
                let rec = self.record();
                let h = ex::hand_pull(&rec, r, aux);
                // The weight's way down since the task started, as the ruler shows it (it
                // catches up with the pointer after a release), of which the hand must have
                // moved at least half: a weight that runs down by itself (a wrong F̂_c drives
                // it) does not do the student's task. (Counting only the hand's share failed
                // a pull of exactly 20 cm on the ruler: 0.18 m, with no reason given.)
                let went_m = match (rec.first(), rec.last()) {
                    (Some(a), Some(b)) => (b.theta_rad - a.theta_rad) * r,
                    _ => 0.0,
                };
                let done = went_m >= metres - 0.005 && h.pulled_m >= 0.5 * metres;
                let text = if done {
                    format!("You pulled the weight {} m down with {} N on average (peak {} N); the detector saw {} N.", fixed(went_m, 2), fixed(h.mean_n, 2), fixed(h.peak_n, 2), fixed(h.detected_n, 2))
                } else if went_m >= metres - 0.005 {
                    format!("The weight went {} m down, but your hand moved only {} m of it: pull it yourself.", fixed(went_m, 2), fixed(h.pulled_m, 2))
                } else {
                    format!("The weight is {} m below where the task started, of the {metres:.2} m; your hand moved {} m of it.", fixed(went_m.max(0.0), 2), fixed(h.pulled_m, 2))
                };
                (done, text)
            }
            lessons::Goal::LetGo { watch_s } => self.observe_let_go(watch_s),
            lessons::Goal::PushAtRest { seconds } => {
                let rec = self.record();
                let h = ex::rest_push(&rec, r, aux, p.sensors.control_period_s);
                let fs = p.winch.coulomb_static_nm / r;
                (h.held_s >= seconds, format!("You pushed with {} N for {:.1} s and the weight did not move; the detector read {} N (static friction holds up to {fs:.2} N at the cord).", fixed(h.push_n, 2), h.held_s, fixed(h.detected_n, 2)))
            }
            lessons::Goal::ArmRuns { .. } | lessons::Goal::ArmTipMoved { .. } => {
                (false, "This lesson is on the arm scene.".into())
            }
            lessons::Goal::AlphaReached { alpha } => self.observe_locus(alpha),
            lessons::Goal::HuntsInBand { lo_hz, hi_hz } => self.observe_band(lo_hz, hi_hz),
            lessons::Goal::DetectorsCompared { .. } => self.observe_detectors(),
            lessons::Goal::Protocol => match (&self.frozen, self.run) {
                (Some(f), Run::Done | Run::Free)
                    if self.scenario.is_some_and(|s| s.id == f.preset) =>
                {
                    let parts: Vec<String> = f
                        .rows
                        .iter()
                        .filter_map(|row| {
                            let live = row.live?;
                            let unit = lessons::unit_text(row.unit);
                            let paper = row.paper.map_or(String::new(), |p| {
                                format!(" (the paper: {}{unit})", lessons::significant(p))
                            });
                            Some(format!(
                                "{} {}{unit}{paper}",
                                row.quantity,
                                lessons::significant(live)
                            ))
                        })
                        .collect();
                    (true, format!("Your run: {}.", parts.join("; ")))
                }
                _ => (false, "The experiment is running…".into()),
            },
        }
    }

    /// The cue for what the physics is doing that a student would not expect, or empty: the
    /// page shows it beside the weight and announces it.
    fn cue(&self) -> &'static str {
        let s = self.lp.sample();
        let p = self.lp.params();
        let hand_n = self.hand_n(s);
        let moving = s.omega_meas_rad_s.abs() > 0.5;
        let (alpha, beta) = match p.law {
            power_assist::assist::AssistLaw::Variable(c) => (c.alpha, c.beta),
            _ => (0.0, 0.0),
        };
        if s.velocity_saturated {
            "A/D saturated at 66 rad/s: the computer cannot see the weight go any faster"
        } else if s.current_saturated {
            "current limit reached: the motor gives all it has (9.8 A)"
        } else if self.lp.contact() == power_assist::plant::Contact::AtFloor {
            // The floor holds the weight, and the detector's model has no floor: it reads the
            // floor's push as a hand (-8.6 N with nobody touching, motor off).
            "on the floor: the cord has run out, and the detector takes the floor's push for a hand; press Reset"
        } else if alpha >= HUNTING_CUE_ALPHA && self.grip == Grip::Free && self.hunting_now() {
            "hunting: the filter's lag against the inertia compensation (α near 1)"
        } else if beta >= 1.0 && moving {
            "runaway: β ≥ 1 removes all damping, nothing slows the weight"
        } else if s.at_rest && hand_n.abs() > 0.05 && s.detected_manual_torque_nm == 0.0 {
            "below static friction: the detector cannot see this force"
        } else if matches!(self.grip, Grip::Pointer { .. }) && self.wobbling(hand_n) {
            WOBBLE_CUE
        } else if self.grip == Grip::Free && self.ghost_reading() {
            "nobody is touching it: the detector takes its model's error (a wrong hat, say) for a hand"
        } else if self.run == Run::Free
            && (self.recording.is_empty() || (self.grip == Grip::Free && !self.ever_held))
        {
            "drag the weight down, or hold ↓ push down"
        } else {
            ""
        }
    }

    /// The hand's force changed sign at least twice in the last second of a drag (each time
    /// beyond [`WOBBLE_N`]): the spring between the pointer and the weight turns the pointer's
    /// uneven steps into force. `hand_n` is the force now, which the history may not hold yet.
    fn wobbling(&self, hand_n: f64) -> bool {
        let forces = self.recent(1.0).map(|s| self.hand_n(s)).chain([hand_n]);
        let mut side = 0.0_f64;
        let mut flips = 0;
        for f in forces.filter(|f| f.abs() > WOBBLE_N) {
            if side != 0.0 && f.signum() != side {
                flips += 1;
            }
            side = f.signum();
        }
        flips >= 2
    }

    /// Nobody has touched the weight for the last half second, yet the detector read more
    /// than [`GHOST_N`] on average: the error of eq. 5's model (a wrong hat; a floor is cued
    /// before this) reads as a hand.
    fn ghost_reading(&self) -> bool {
        let p = self.lp.params();
        let (r, aux) = (p.winch.drum_radius_m, p.winch.aux_weight_torque_nm());
        let (mut n, mut sum, mut touched) = (0.0, 0.0, false);
        for s in self.recent(0.5) {
            touched |= self.hand_n(s).abs() > 0.05;
            // The detector sees the auxiliary weight's pull as the paper's operator: taken out,
            // as `hand_n` takes it out of the true force (Fig. 7(a)'s 0.98 N, the weight's own
            // pull read right, was cued as a ghost).
            sum += (s.detected_manual_torque_nm - aux) / r;
            n += 1.0;
        }
        !touched && n >= 10.0 && (sum / n).abs() > GHOST_N
    }

    /// The recorded velocity reverses at least 4 times by more than 2 rad/s in the last 2 s:
    /// the Fig. 9 criterion of visible ringing.
    fn hunting_now(&self) -> bool {
        let tail: Vec<Sample> = self.recent(2.0).copied().collect();
        ex::ringing(&tail).is_some()
    }

    /// The plots' history over the last `seconds` of the run: what the cues read.
    fn recent(&self, seconds: f64) -> impl Iterator<Item = &Sample> + '_ {
        let from = self.time_s() - seconds;
        self.history.iter().filter(move |s| s.t_s >= from)
    }

    /// A [`lessons::Goal::LetGo`] task: done once the hand has been on the weight and then
    /// off it for `watch_s`; the observation reads the second from 1 s to 2 s after the
    /// release, nobody touching (see [`baseline::untouched_after_release`]).
    fn observe_let_go(&self, watch_s: f64) -> (bool, String) {
        let (held_s, free_s) = baseline::held_and_free_s(&self.hand_log);
        if held_s < lessons::LET_GO_HELD_S {
            return (
                false,
                "Catch the weight with your hand first: drag it, or hold a push button.".into(),
            );
        }
        if free_s < watch_s {
            let text = if free_s == 0.0 {
                format!("Now let go, and watch the weight for {watch_s:.0} s without touching it.")
            } else {
                format!("Watching, nobody touching: {free_s:.1} of {watch_s:.0} s.")
            };
            return (false, text);
        }
        let r = self.lp.params().winch.drum_radius_m;
        let u = baseline::untouched_after_release(&self.record(), r, &self.hand_log);
        let way = |x: f64| if x >= 0.0 { "down" } else { "up" };
        // Signed as the force cards show it (down positive): "0.492 N (pulling up)" beside a
        // card at −0.50 N read as a contradiction.
        let since = match self.lp.contact() {
            power_assist::plant::Contact::AtTop => " It has since run up to the top stop.",
            power_assist::plant::Contact::AtFloor => " It has since run down to the floor.",
            _ => "",
        };
        (true, format!("From 1 s to 2 s after you let go, with nobody's hand on it, the weight ran {} by itself at {} m/s, and the detector read {} N (a pull {}, with no hand).{since}", way(u.velocity_m_s), lessons::significant(u.velocity_m_s.abs()), lessons::significant(u.detected_n), way(u.detected_n)))
    }

    /// A sample's force at the hand (N, the auxiliary weight's pull taken out).
    fn hand_n(&self, s: &Sample) -> f64 {
        let p = self.lp.params();
        (s.manual_torque_nm - p.winch.aux_weight_torque_nm()) / p.winch.drum_radius_m
    }

    fn build(settings: Settings) -> Result<Self, String> {
        let scenario = scenario_for(&settings.preset);
        let mut params = settings.loop_params();
        if let Some(sc) = &scenario {
            params.initial_omega_rad_s = sc.params.initial_omega_rad_s;
        }
        let lp = ClosedLoop::new(params).map_err(|e| e.to_string())?;
        let bands = scenario.as_ref().map(preset_bands).unwrap_or_default();
        let mut lab = Self {
            lp,
            settings,
            scenario,
            run: Run::Free,
            protocol_clock: PeriodClock::default(),
            frozen: None,
            bands,
            run_start_s: 0.0,
            recording: VecDeque::new(),
            dropped: false,
            history: VecDeque::new(),
            grip: Grip::Free,
            ever_held: false,
            lesson: None,
            anchor_prev: None,
            target_from: None,
            grab_offset_m: 0.0,
            camera: Camera::new(360.0, 520.0),
            map: None,
            tap: None,
            detectors_seen: None,
            revision: 0,
            hand_log: Vec::new(),
        };
        lab.clear_records();
        lab.run = lab.protocol_of(lab.scenario.as_ref());
        Ok(lab)
    }

    /// The protocol a preset runs, or free play.
    fn protocol_of(&self, sc: Option<&Scenario>) -> Run {
        match sc {
            Some(sc) if sc.readout != ex::Readout::None => {
                let period = sc.params.sensors.control_period_s;
                let periods = PeriodClock::default().due(sc.duration_s, period, MAX_STEP_S);
                Run::Protocol {
                    periods: periods as usize,
                }
            }
            _ => Run::Free,
        }
    }

    /// Whole control periods of the protocol, no more than it has left; at its end the table
    /// freezes. Returns whether it ended now.
    fn advance_protocol(&mut self, dt_s: f64, periods: usize) -> bool {
        let period = self.lp.params().sensors.control_period_s;
        let due = self.protocol_clock.due(dt_s, period, MAX_ADVANCE_S) as usize;
        let k = due.min(periods.saturating_sub(self.recording.len()));
        if k > 0 {
            let start = self.run_start_s;
            let (rec, hist, tap) = (&mut self.recording, &mut self.history, &mut self.tap);
            self.lp.step_recording(Hand::Free, k as f64 * period, |s| {
                let mut s = *s;
                s.t_s -= start;
                keep(rec, hist, &s, None, period);
                power_assist_page::tap::push(tap, &s);
            });
        }
        if self.recording.len() < periods {
            return false;
        }
        self.run = Run::Done;
        if let Some(sc) = self.scenario {
            self.frozen = Some(Frozen {
                preset: sc.id,
                title: sc.title,
                rows: self.metric_rows(&sc, true),
            });
        }
        true
    }

    /// Free play: the pointer's target ramps across the frame from the last frame's, and the
    /// anchor follows it smoothed in slices of ANCHOR_SLICE_S; the plots roll.
    fn advance_free(&mut self, dt_s: f64) {
        let start = self.run_start_s;
        let period = self.lp.params().sensors.control_period_s;
        let cap = (RECORD_S / period) as usize;
        let window = (PLOT_WINDOW_S / period) as u64;
        let mut left = dt_s;
        while left > 0.0 {
            let h = left.min(ANCHOR_SLICE_S);
            left -= h;
            let hand = self.hand(h, 1.0 - left / dt_s);
            self.log_hand(hand, h);
            let (rec, hist, dropped) = (&mut self.recording, &mut self.history, &mut self.dropped);
            let tap = &mut self.tap;
            self.lp.step_recording(hand, h, |s| {
                let mut s = *s;
                s.t_s -= start;
                if rec.len() >= cap {
                    rec.pop_front();
                    *dropped = true;
                }
                keep(rec, hist, &s, Some(window), period);
                power_assist_page::tap::push(tap, &s);
            });
        }
        // A frame of no time moves no target: the next frame ramps from where this one began.
        if dt_s > 0.0 {
            self.target_from = match self.grip {
                Grip::Pointer { anchor_depth_m } => Some(anchor_depth_m),
                _ => None,
            };
        }
    }

    /// The preset turns custom: its protocol stops, the last frozen table stays.
    fn become_custom(&mut self) {
        self.settings.preset = "custom".into();
        self.revision = self.revision.wrapping_add(1);
        self.scenario = None;
        self.bands.clear();
        self.run = Run::Free;
    }

    fn clear_records(&mut self) {
        self.protocol_clock.reset();
        self.run_start_s = self.lp.time_s();
        self.recording.clear();
        self.history.clear();
        self.dropped = false;
    }

    /// The hand for the next `dt_s`, which ends at `fraction` of the frame.
    fn hand(&mut self, dt_s: f64, fraction: f64) -> Hand {
        let r = self.lp.params().winch.drum_radius_m;
        match self.grip {
            Grip::Free => Hand::Free,
            Grip::Key { force_n } => Hand::Torque {
                torque_nm: force_n * r,
            },
            Grip::Pointer { anchor_depth_m } => {
                let target = frame_target(self.target_from, anchor_depth_m, fraction);
                let (pos, v) = smooth_anchor(self.anchor_prev, target, dt_s);
                self.anchor_prev = Some((pos, v));
                let anchor_depth_m = pos;
                Hand::Spring {
                    anchor_depth_m,
                    anchor_velocity_m_s: v.clamp(-5.0, 5.0),
                    stiffness_n_per_m: POINTER_STIFFNESS_N_PER_M,
                    damping_n_s_per_m: POINTER_DAMPING_N_S_PER_M,
                }
            }
        }
    }

    /// The plots' time axis: a preset's whole protocol from t = 0, or a rolling window in
    /// free play.
    fn window(&self) -> (f64, f64) {
        if let (Some(sc), Run::Protocol { .. } | Run::Done) = (&self.scenario, self.run) {
            return (0.0, sc.duration_s);
        }
        let t = self.time_s();
        ((t - PLOT_WINDOW_S).max(0.0), t.max(PLOT_WINDOW_S))
    }

    fn series(&self, label: &str, f: impl Fn(&Sample) -> f64, style: Style) -> Series {
        Series {
            label: label.into(),
            points: self.history.iter().map(|s| (s.t_s, f(s))).collect(),
            style,
        }
    }

    fn velocity_chart(&self) -> Chart {
        let mut series = vec![
            self.series("recorded (A/D)", |s| s.omega_meas_rad_s, Style::Recorded(0)),
            self.series("true", |s| s.omega_rad_s, Style::Truth(1)),
        ];
        if let Some(sc) = &self.scenario {
            let (t0, t1) = self.window();
            // Clipped to the data's range: no theory ahead of the record.
            let t_end = self.history.back().map_or(0.0, |s| s.t_s);
            let pts: Vec<(f64, f64)> = (0..=200)
                .map(|i| t0 + (t1 - t0) * f64::from(i) / 200.0)
                .filter(|t| *t <= t_end)
                .filter_map(|t| sc.theory_velocity(t).map(|v| (t, v)))
                .collect();
            series.push(Series {
                label: "theory (eq. 23/26)".into(),
                points: pts,
                style: Style::Theory,
            });
        }
        Chart {
            title: "Angular velocity".into(),
            x_label: "t (s)".into(),
            y_label: "θ̇ (rad/s)".into(),
            x_range: Some(self.window()),
            y_range: None,
            min_span: 2.0,
            series,
        }
    }

    /// The manual force at the hand (N at the cord: T_o / r), true and detected.
    fn manual_chart(&self) -> Chart {
        let r = self.lp.params().winch.drum_radius_m;
        Chart {
            title: "Force at the hand: true and detected".into(),
            x_label: "t (s)".into(),
            y_label: "force (N)".into(),
            x_range: Some(self.window()),
            y_range: None,
            min_span: 0.2,
            series: vec![
                self.series(
                    "true Tₒ / r",
                    |s| s.manual_torque_nm / r,
                    Style::Recorded(0),
                ),
                self.series(
                    "detected T̂ₒ / r",
                    |s| s.detected_manual_torque_nm / r,
                    Style::Recorded(2),
                ),
            ],
        }
    }

    fn simple_chart(
        &self,
        (title, y): (&str, &str),
        f: impl Fn(&Sample) -> f64,
        colour: usize,
        min_span: f64,
    ) -> Chart {
        Chart {
            title: title.into(),
            x_label: "t (s)".into(),
            y_label: y.into(),
            x_range: Some(self.window()),
            y_range: None,
            min_span,
            series: vec![self.series("", f, Style::Recorded(colour))],
        }
    }

    /// A preset's metrics over the record; `done`: the protocol is complete, so the live
    /// values are read (before, they are not yet defined).
    fn metric_rows(&self, sc: &Scenario, done: bool) -> Vec<ReportRow> {
        let rec = self.record();
        ex::metrics(sc, &rec)
            .into_iter()
            .enumerate()
            .map(|(i, m)| ReportRow {
                id: power_assist::report::metric_row_id(sc.id, m.key),
                quantity: m.label,
                unit: m.unit,
                paper: m.paper,
                live: m.model.filter(|x| done && x.is_finite()),
                theory: m.theory,
                band: self.bands.get(i).copied().flatten(),
                input: m.role == ex::Role::Input,
                note: m.note,
            })
            .collect()
    }

    /// The recording as one slice: borrowed while the deque is contiguous (until the 60 s cap
    /// starts dropping the oldest samples), copied only after that.
    fn record(&self) -> std::borrow::Cow<'_, [Sample]> {
        match self.recording.as_slices() {
            (all, []) => std::borrow::Cow::Borrowed(all),
            _ => std::borrow::Cow::Owned(self.recording.iter().copied().collect()),
        }
    }

    fn effort_rows(&self, rec: &[Sample]) -> Vec<ReportRow> {
        let r = self.lp.params().winch.drum_radius_m;
        let aux = self.lp.params().winch.aux_weight_torque_nm();
        let forces: Vec<f64> = rec.iter().map(|s| (s.manual_torque_nm - aux) / r).collect();
        if forces.is_empty() {
            return Vec::new();
        }
        let peak = forces.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        let rms = (forces.iter().map(|f| f * f).sum::<f64>() / forces.len() as f64).sqrt();
        let row = |quantity, live| ReportRow {
            id: String::new(),
            quantity,
            unit: "N",
            paper: None,
            live: Some(live),
            theory: None,
            band: None,
            input: false,
            note: "",
        };
        vec![
            row("your peak hand force", peak),
            row("your RMS hand force", rms),
        ]
    }
}

/// Keeps a sample in the recording and, every [`PLOT_DECIMATION`]-th period, in the plots'
/// history; `window` (in periods) trims the history to a rolling window, `None` keeps it whole.
fn keep(
    rec: &mut VecDeque<Sample>,
    hist: &mut VecDeque<Sample>,
    s: &Sample,
    window: Option<u64>,
    period: f64,
) {
    rec.push_back(*s);
    let k = (s.t_s / period).round() as u64;
    if k.is_multiple_of(PLOT_DECIMATION) {
        hist.push_back(*s);
        if let Some(w) = window {
            while hist.len() as u64 > w / PLOT_DECIMATION {
                hist.pop_front();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_build_and_run() {
        for p in &ex::PRESETS {
            let id = &p.id;
            let s = Settings::preset(id).unwrap();
            let mut lab = Lab::build(s).unwrap();
            lab.advance(0.5).map_err(|_| ()).unwrap();
            assert!(lab.lp.sample().omega_meas_rad_s.is_finite());
        }
    }

    /// The defect: the panel's feed started empty when it was switched on, so Estimators
    /// opened after a preset had ended showed no curve at all.
    #[test]
    fn the_estimator_feed_starts_with_the_run_on_the_plots() {
        let mut lab = Lab::build(Settings::preset("fig7a").unwrap()).unwrap();
        let ended = (0..30).any(|_| lab.advance(1.0).map_err(|_| ()).unwrap());
        assert!(
            ended && matches!(lab.run, Run::Done),
            "the preset ran to its end"
        );
        let (from_s, to_s) = lab.window();
        lab.set_estimator_feed(true);
        let rows = lab.take_signals();
        let width = power_assist_page::tap::WIDTH;
        let periods = (to_s - from_s) / lab.lp.params().sensors.control_period_s;
        assert!(
            rows.len() / width + 2 >= periods as usize,
            "{} rows",
            rows.len() / width
        );
        assert_eq!(rows[0], 0.0, "from the start of the protocol's axis");
        // On again: nothing handed over twice.
        lab.set_estimator_feed(true);
        assert!(lab.take_signals().is_empty());
    }

    /// Runs a lesson's preset to its end and returns its number beside its baseline's.
    fn protocol_lesson(id: &str) -> baseline::Compared {
        let mut lab = Lab::build(Settings::default()).unwrap();
        lab.start_lesson_text(id).unwrap();
        assert!(
            (0..40).any(|_| lab.advance(0.5).map_err(|_| ()).unwrap()),
            "{id} ran to its end"
        );
        let l = lessons::lesson(id).unwrap();
        assert!(
            lab.observe(&LessonRun { lesson: l }).0,
            "{id} is done at its end"
        );
        lab.compared(l)
            .unwrap_or_else(|| panic!("{id} has a baseline"))
    }

    /// Each experiment lesson's claim against the same protocol without its term (issue 23):
    /// the numbers the student's result shows beside each other.
    #[test]
    fn each_experiment_lessons_claim_holds_against_its_baseline() {
        // Fig. 7(a): with γ = δ = 1 the weight starts at 61 rad/s²; without Coulomb
        // compensation static friction (1.18 N at the cord) holds the 0.98 N pull: no start.
        let c = protocol_lesson("gravity-coulomb");
        assert!((c.value - 61.0).abs() < 0.05 * 61.0, "{c:?}");
        assert_eq!(c.baseline, None, "{c:?}");
        // β = 1 runs away to the A/D's limit and past it (93 rad/s in 3 s); β = 0 settles at
        // Fig. 7(a)'s 28 rad/s.
        let c = protocol_lesson("viscous-runaway");
        assert!(c.value > 85.0, "{c:?}");
        let b = c.baseline.unwrap();
        assert!((b - 28.0).abs() < 0.05 * 28.0, "{c:?}");
        // α = 0.5 starts 1/(1 − α) = 2 times faster, less the 10 Hz filter's lag (an added
        // inertia): between 1.5 and 2 times.
        let c = protocol_lesson("inertia");
        let ratio = c.value / c.baseline.unwrap();
        assert!((1.5..2.0).contains(&ratio), "{c:?}: {ratio}");
        // α = 0.92 overshoots by 45 %; α = 0 does not overshoot.
        let c = protocol_lesson("hunting");
        assert!(c.value > 0.4, "{c:?}");
        assert!(c.baseline.unwrap() < 0.05, "{c:?}");
    }

    /// A scripted hand: the pointer drawn down at `speed_m_s` for `frames` + 1 frames of 1/60 s.
    fn pull_down(lab: &mut Lab, speed_m_s: f64, frames: u32) {
        let start = lab.lp.plant().depth_m();
        for k in 0..=frames {
            lab.grip = Grip::Pointer {
                anchor_depth_m: start + speed_m_s * f64::from(k) / 60.0,
            };
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
        }
    }

    /// The defect: the pointer's target stepped once a frame, so the smoothed anchor's
    /// velocity, and the damper's force, ran a 60 Hz sawtooth of 1 N peak to peak, and the
    /// readout (the frame's last sample, the trough) showed 0.03 N in a steady 0.15 m/s pull
    /// that took 0.52 N on average (the viscous load F_b θ̇ / r, β = 0). With the target
    /// ramped across the frame, the reading is the mean, and the detector agrees with both.
    #[test]
    fn a_steady_pull_reads_the_force_it_takes() {
        let mut lab = Lab::build(Settings::default()).unwrap();
        let p = *lab.lp.params();
        let r = p.winch.drum_radius_m;
        let start = lab.lp.plant().depth_m();
        pull_down(&mut lab, 0.15, 180);
        let mut shown = Vec::new();
        let n0 = lab.recording.len();
        for k in 181..=240_u32 {
            lab.grip = Grip::Pointer {
                anchor_depth_m: start + 0.15 * f64::from(k) / 60.0,
            };
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            shown.push(lab.lp.sample().manual_torque_nm / r);
        }
        let tail: Vec<&Sample> = lab.recording.iter().skip(n0).collect();
        let mean =
            |f: &dyn Fn(&Sample) -> f64| tail.iter().map(|s| f(s)).sum::<f64>() / tail.len() as f64;
        let true_n = mean(&|s| s.manual_torque_nm / r);
        let detected_n = mean(&|s| s.detected_manual_torque_nm / r);
        let viscous_n = p.winch.viscous_nm_s_per_rad * 15.0 / r;
        assert!(
            (true_n - viscous_n).abs() < 0.05,
            "{true_n} vs F_b θ̇ / r = {viscous_n}"
        );
        assert!(
            (detected_n - true_n).abs() < 0.05,
            "{detected_n} vs {true_n}"
        );
        let worst = shown.iter().map(|f| (f - true_n).abs()).fold(0.0, f64::max);
        assert!(
            worst < 0.1,
            "a frame's reading is {worst} N off the mean {true_n}"
        );
    }

    /// The cues that explain what a student saw without a reason: a force that wobbles and
    /// flips sign in a pull (this one: its number), and a detected force with nobody touching.
    #[test]
    fn a_pointer_jump_of_1_mm_is_about_0_4_n() {
        // The wobble's number: the weight held by static friction, the pointer's target
        // jumps 1 mm; the hand's force rises by about 0.4 N (the damper through the
        // anchor's smoothing), then settles at the spring's 0.3 N.
        assert!(WOBBLE_CUE.contains("about 0.4 N"));
        // (γ = 0: the Coulomb compensation would help the weight break away.)
        let held = Settings {
            gamma: 0.0,
            ..Settings::default()
        };
        let mut lab = Lab::build(held).unwrap();
        let start = lab.lp.plant().depth_m();
        let r = lab.lp.params().winch.drum_radius_m;
        lab.grip = Grip::Pointer {
            anchor_depth_m: start,
        };
        lab.advance(0.5).map_err(|_| ()).unwrap();
        let before = lab.lp.sample().manual_torque_nm / r;
        lab.grip = Grip::Pointer {
            anchor_depth_m: start + 1e-3,
        };
        let mut peak = 0.0_f64;
        for _ in 0..30 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            peak = peak.max(lab.lp.sample().manual_torque_nm / r - before);
        }
        let settled = lab.lp.sample().manual_torque_nm / r - before;
        assert!(lab.lp.sample().at_rest, "static friction holds the weight");
        assert!((0.3..0.5).contains(&peak), "{peak}");
        assert!(
            (settled - POINTER_STIFFNESS_N_PER_M * 1e-3).abs() < 0.02,
            "{settled}"
        );
    }

    /// The wobble's cue shows in an uneven drag, not in a smooth one.
    #[test]
    fn an_uneven_drag_wobbles_and_a_smooth_one_does_not() {
        // A pointer drawn down at 0.2 m/s with ±5 mm of unevenness each frame (a real
        // mouse's steps): the hand's force flips sign, and the cue says why.
        let mut lab = Lab::build(Settings::default()).unwrap();
        let start = lab.lp.plant().depth_m();
        let mut seed = 12_345_u64;
        let mut wobbled = 0;
        for k in 0..120_u32 {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let uneven = ((seed >> 33) as f64 / 2_f64.powi(31) - 0.5) * 0.01;
            lab.grip = Grip::Pointer {
                anchor_depth_m: start + 0.2 * f64::from(k) / 60.0 + uneven,
            };
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            wobbled += usize::from(lab.cue() == WOBBLE_CUE);
        }
        assert!(wobbled > 30, "{wobbled} of 120 frames");
        // The same pull, smooth: no wobble (the force rises and settles, never flips).
        let mut lab = Lab::build(Settings::default()).unwrap();
        let mut cues = Vec::new();
        let start = lab.lp.plant().depth_m();
        for k in 0..120_u32 {
            lab.grip = Grip::Pointer {
                anchor_depth_m: start + 0.2 * f64::from(k) / 60.0,
            };
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            cues.push(lab.cue());
        }
        assert!(!cues.contains(&WOBBLE_CUE), "{cues:?}");
    }

    /// A detected force with nobody touching: on the floor, and with a wrong F̂_c.
    #[test]
    fn a_reading_nobody_makes_is_cued() {
        // The motor off, the weight let fall to the floor: the floor holds it, the detector
        // has no floor in its model and reads the weight's 9.81 N less the 1.18 N static
        // friction may carry (at rest it reports the least hand that fits), -8.63 N, with
        // nobody touching; the cue says so.
        let s = Settings {
            law: "off".into(),
            ..Settings::default()
        };
        let mut lab = Lab::build(s).unwrap();
        for _ in 0..(15 * 60) {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
        }
        assert_eq!(lab.lp.contact(), power_assist::plant::Contact::AtFloor);
        let r = lab.lp.params().winch.drum_radius_m;
        let detected_n = lab.lp.sample().detected_manual_torque_nm / r;
        assert!(
            (detected_n + 8.63).abs() < 0.4,
            "{detected_n}: the current monitor's noise is ±0.13 N"
        );
        assert!(
            lab.cue().contains("takes the floor's push for a hand"),
            "{}",
            lab.cue()
        );
        // A wrong F̂_c (the wrong-hats lesson) with nobody touching after a push: the
        // weight moves under the wrong γ and the detector reads a force no hand makes.
        let mut lab = Lab::build(Settings::default()).unwrap();
        lab.start_lesson_text("wrong-hats").unwrap();
        pull_down(&mut lab, 0.2, 30);
        lab.release();
        let mut ghost = 0;
        let mut ghost_n = 0.0;
        for _ in 0..120 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            ghost += usize::from(lab.cue().starts_with("nobody is touching it"));
            let r = lab.lp.params().winch.drum_radius_m;
            // (F̂_c − F_c) / r: the law's extra push is what the detector reads.
            ghost_n = lab.lp.sample().detected_manual_torque_nm / r;
        }
        assert!(ghost > 30, "{ghost} of 120 frames: {}", lab.cue());
        assert!((ghost_n - 0.49).abs() < 0.25, "{ghost_n}");
    }

    /// The defect: the ghost cue compared the detected force, the auxiliary weight's pull in
    /// it, with nobody's hand, and a Fig. 7(a) run (0.98 N detected: the 0.1 kg weight, read
    /// right) said "nobody is touching it: the detector takes its model's error for a hand".
    #[test]
    fn the_auxiliary_weight_read_right_is_no_ghost() {
        let mut lab = Lab::build(Settings::preset("fig7a").unwrap()).unwrap();
        for _ in 0..120 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
            assert!(
                !lab.cue().starts_with("nobody is touching it"),
                "{}",
                lab.cue()
            );
        }
    }

    /// The constant-gain lesson with a scripted hand: the pointer drawn down 0.3 m at
    /// 0.1 m/s. Its claim: with G = 2 the hand's force halves, so the same hand under G = 1
    /// needs about twice as much (within a quarter: the spring and the start are the same
    /// path, not the same force).
    #[test]
    fn the_same_hand_needs_about_twice_the_force_without_the_gain() {
        let mut lab = Lab::build(Settings::default()).unwrap();
        lab.start_lesson_text("constant-gain").unwrap();
        pull_down(&mut lab, 0.1, 180);
        let l = lessons::lesson("constant-gain").unwrap();
        let (done, observation) = lab.observe(&LessonRun { lesson: l });
        assert!(done, "{observation}");
        let c = lab.compared(l).unwrap();
        let ratio = c.baseline.unwrap() / c.value;
        assert!((1.5..2.5).contains(&ratio), "{c:?}: {ratio}");
        // The replay is deterministic: the same hand, the same baseline.
        assert_eq!(lab.compared(l), Some(c));
    }

    /// "Pull the weight down 20 cm": a pull of exactly 20 cm on the ruler does it (the weight
    /// catches up with the pointer after the release; counting only the hand's share gave
    /// 0.18 m and no reason), and a weight that runs down by itself does not (what a wrong
    /// F̂_c does once completed in 2 s untouched).
    #[test]
    fn a_pull_of_20_cm_on_the_ruler_does_the_task_and_a_runaway_does_not() {
        let mut lab = Lab::build(Settings::default()).unwrap();
        lab.start_lesson_text("feel-the-hand").unwrap();
        pull_down(&mut lab, 0.2, 60);
        lab.release();
        lab.advance(1.0).map_err(|_| ()).unwrap();
        let l = lessons::lesson("feel-the-hand").unwrap();
        let (done, text) = lab.observe(&LessonRun { lesson: l });
        assert!(done, "{text}");

        // The same pull lesson with F̂_c 50 % too high: the weight runs the 20 cm by itself.
        let mut lab = Lab::build(Settings {
            hat_fc: 0.5,
            ..Settings::default()
        })
        .unwrap();
        lab.lesson = Some(LessonRun { lesson: l });
        lab.advance(1.0).map_err(|_| ()).unwrap();
        lab.advance(1.0).map_err(|_| ()).unwrap();
        lab.advance(1.0).map_err(|_| ()).unwrap();
        let (done, text) = lab.observe(&LessonRun { lesson: l });
        assert!(!done, "untouched: {text}");
        assert!(
            text.contains("pull it yourself"),
            "the weight ran the 20 cm by itself: {text}"
        );
    }

    /// What a wrong F̂_c does, with a scripted hand (issue 23: the lesson completed untouched
    /// and counted the runaway as the student's pull). F̂_c 50 % high and γ = 1: untouched,
    /// the weight runs off by itself, and the task is not done; the hand catches it and holds
    /// it 1 s, lets go, and 3 s later the weight runs at the steady speed where F_b θ̇ takes
    /// the excess 0.5 F_c (0.5 · 0.981 N · 0.01 m / F_b = 13.8 rad/s, 0.138 m/s; the model's
    /// D/A rounds γF̂_c up a little: asserted 0.12 to 0.16 m/s), and the detector reads
    /// (F̂_c − F_c) / r = 0.49 N (within 0.1 N: the current monitor's ripple and the
    /// filters). The same hand replayed with the true F̂_c: the weight stays put (under
    /// 0.005 m/s) and the detector reads nothing (under 0.05 N).
    #[test]
    fn a_wrong_coulomb_hat_runs_the_weight_off_and_reads_as_a_hand() {
        let mut lab = Lab::build(Settings::default()).unwrap();
        lab.start_lesson_text("wrong-hats").unwrap();
        let l = lessons::lesson("wrong-hats").unwrap();
        for _ in 0..180 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
        }
        let (done, text) = lab.observe(&LessonRun { lesson: l });
        assert!(!done, "untouched: {text}");
        assert!(
            lab.lp.plant().state().omega_rad_s > 5.0,
            "it runs off by itself"
        );
        let held_at = lab.lp.plant().depth_m();
        for _ in 0..60 {
            lab.grip = Grip::Pointer {
                anchor_depth_m: held_at,
            };
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
        }
        lab.release();
        for _ in 0..150 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
        }
        let (done, text) = lab.observe(&LessonRun { lesson: l });
        assert!(!done, "2.5 s after the release: {text}");
        for _ in 0..40 {
            lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
        }
        let (done, text) = lab.observe(&LessonRun { lesson: l });
        assert!(done, "{text}");
        let r = lab.lp.params().winch.drum_radius_m;
        let u = baseline::untouched_after_release(&lab.record(), r, &lab.hand_log);
        // Either way: the weight runs off in the direction it last moved.
        assert!((0.12..0.16).contains(&u.velocity_m_s.abs()), "{u:?}");
        assert_eq!(u.velocity_m_s.signum(), u.detected_n.signum(), "{u:?}");
        assert!(text.contains("by itself at 0.1"), "{text}");
        let c = lab.compared(l).unwrap();
        assert!((c.value.abs() - 0.49).abs() < 0.1, "{c:?}");
        let base = c.baseline.unwrap();
        assert!(base.abs() < 0.05, "{c:?}");
        let b = l.baseline.unwrap();
        let replayed = lab.replayed_untouched(l, &b).unwrap();
        assert!(replayed.velocity_m_s.abs() < 0.005, "{replayed:?}");
        assert_eq!(lab.compared(l), Some(c));
    }
}
