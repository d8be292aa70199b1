//! The browser page's handle over the model crate: one exported type, [`Lab`], wrapping the
//! closed loop. Only numbers, strings and canvases cross the boundary. Every exported method
//! returns `Result<_, JsError>` where input can be bad, converts errors in one place, and
//! never panics; a panic would still be reported on the page by the hook [`start`] installs.

mod baseline;
mod cues;
mod diagram;
mod equations;
mod feed;
mod follow;
#[cfg(feature = "test-hooks")]
mod hooks;
mod lesson_run;
mod mathml;
mod observe;
mod pointer;
mod protocol;
mod recorder;
mod scene;
mod stability;
mod view;

use std::collections::VecDeque;

use power_assist::closed_loop::{ClosedLoop, Hand, PeriodClock, Sample, CSV_HEADER, MAX_STEP_S};
use power_assist::experiments::{self as ex, Scenario};
use power_assist_plot::{Chart, Series, Style};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use power_assist_web_common::lessons::fixed;
use power_assist_web_common::pointer::{
    frame_target, smooth_anchor, ANCHOR_SLICE_S, POINTER_DAMPING_N_S_PER_M,
    POINTER_STIFFNESS_N_PER_M,
};
pub use power_assist_web_common::settings;
use power_assist_web_common::{
    canvas_arg, css_size, draw_chart, hit, js, lessons, pixel_ratio, text_arg,
};
pub use power_assist_web_common::{PLOT_DECIMATION, PLOT_WINDOW_S};
use protocol::{preset_bands, ReportRow};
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
    power_assist_web_common::install_panic_hook();
}

/// Makes `json` the catalog this module's texts come from (the page's, of the language it
/// shows: the lessons, ...); refused unless it is one.
#[wasm_bindgen]
pub fn set_catalog(json: &JsValue) -> Result<(), JsError> {
    power_assist_web_common::set_catalog(json)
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
    rows: Vec<ReportRow>,
}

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
    /// The Estimators panel's feed (every control period's measured signals, see
    /// [`power_assist_web_common::tap`]), kept only while the panel asks for it.
    tap: Option<Vec<f64>>,
    /// The lesson's observation from the on-demand module's last arm-collision table.
    detectors_seen: Option<String>,
    /// Counts the changes of `settings` (see [`Lab::settings_revision`]).
    revision: u32,
    /// The hand's input of every free-play slice since the lesson started, for its baseline's
    /// replay ([`baseline`]).
    hand_log: Vec<(Hand, f64)>,
    /// The block diagram's scope: its probes, each with the sample time it came on.
    probes: Vec<(power_assist::probe::Probe, f64)>,
    /// The loop-gain lesson's observation from the on-demand module, with the settings
    /// revision it was read at.
    margins_seen: Option<(u32, String)>,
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
        self.lp
            .reconfigure(params)
            .map_err(|e| js(power_assist_web_common::model_text::param_error(&e)))?;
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
}

#[wasm_bindgen]
impl Lab {
    /// Simulated time since the run started.
    pub fn time_s(&self) -> f64 {
        self.lp.time_s() - self.run_start_s
    }

    /// Sets the charts' text size to `scale` times the usual (the page's present mode). Refused
    /// by name outside [1, 2]; then nothing changes.
    pub fn set_chart_text_scale(scale: f64) -> Result<(), JsError> {
        power_assist_web_common::set_text_scale(scale)
    }
}

impl Lab {
    /// [`Lab::load_preset`] by its id's text (what native code and tests call).
    pub(crate) fn load_preset_text(&mut self, id: &str) -> Result<(), String> {
        let s = Settings::preset(id)?;
        let mut next = Self::build(s)?;
        next.camera = self.camera;
        next.frozen = self.frozen.take();
        next.keep_panel_state_of(self);
        *self = next;
        Ok(())
    }

    fn build(settings: Settings) -> Result<Self, String> {
        let scenario = scenario_for(&settings.preset);
        let mut params = settings.loop_params();
        if let Some(sc) = &scenario {
            params.initial_omega_rad_s = sc.params.initial_omega_rad_s;
        }
        let lp = ClosedLoop::new(params)
            .map_err(|e| power_assist_web_common::model_text::param_error(&e))?;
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
            tap: None,
            detectors_seen: None,
            revision: 0,
            hand_log: Vec::new(),
            probes: Vec::new(),
            margins_seen: None,
        };
        lab.clear_records();
        lab.run = lab.protocol_of(lab.scenario.as_ref());
        Ok(lab)
    }
}

#[cfg(test)]
mod tests;
