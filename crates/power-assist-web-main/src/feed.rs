//! The main module's side of the Estimators panel. The estimators themselves live in the
//! on-demand module (`power-assist-web-on-demand`), which the page loads only when the student first
//! opens the panel or the Arm screen; this side hands it every control period's measured signals and keeps
//! what the lesson needs from it.

use wasm_bindgen::prelude::*;

use crate::{js, Lab};
use power_assist_web_common::text_arg;

#[wasm_bindgen]
impl Lab {
    /// Starts (`true`) or stops keeping every control period's measured signals for the
    /// Estimators panel. Stopping drops what was not taken. Starting hands over the recorded
    /// run on the plots' time axis first, so a panel opened mid-run, or after a preset has
    /// ended, shows the run so far as the plots above it do.
    pub fn set_estimator_feed(&mut self, on: bool) {
        if !on {
            self.tap = None;
        } else if self.tap.is_none() {
            let (from_s, _) = self.window();
            let mut tap = Some(Vec::new());
            for s in self.recording.iter().filter(|s| s.t_s >= from_s) {
                power_assist_web_common::tap::push(&mut tap, s);
            }
            self.tap = tap;
        }
    }

    /// The signals kept since the last call, [`power_assist_web_common::tap::WIDTH`] numbers per
    /// control period (empty if the feed is off).
    pub fn take_signals(&mut self) -> Vec<f64> {
        self.tap.as_mut().map(std::mem::take).unwrap_or_default()
    }

    /// The plots' time axis `[from_s, to_s]`: a preset's whole protocol, or the rolling
    /// window of free play.
    pub fn plot_window(&self) -> Vec<f64> {
        let (a, b) = self.window();
        vec![a, b]
    }

    /// The recorded run (up to the last 60 s since a reset) as identification reads it: the
    /// tacho's reading (rad/s) and the current monitor's (A), a pair per control period.
    pub fn drag_record(&self) -> Vec<f64> {
        let period = self.lp.params().sensors.control_period_s;
        // Streamed from the recording: a copy of 60 s of samples would be 35 MB of wasm memory.
        power_assist_web_common::tap::record_pairs(
            &power_assist::identification::Record::of_samples(
                &self.recording,
                period,
                self.lp.hats().torque_constant_nm_per_a,
            ),
        )
    }

    /// Records, for the lesson "Which detector beside people?", what the on-demand module
    /// found in its arm-collision table (a sentence of at most 600 characters).
    pub fn note_detectors(&mut self, observation: &JsValue) -> Result<(), JsError> {
        let observation = text_arg(observation, "observation")?;
        let observation = observation.as_str();
        if observation.is_empty() || observation.chars().count() > 600 {
            return Err(js("observation must be 1 to 600 characters"));
        }
        self.detectors_seen = Some(observation.to_string());
        Ok(())
    }
}

impl Lab {
    /// Takes over the panel's feed, the observation and the settings revision when the page builds a new loop for a
    /// preset or a lesson.
    pub(crate) fn keep_panel_state_of(&mut self, old: &mut Lab) {
        self.tap = old.tap.take();
        self.detectors_seen = old.detectors_seen.take();
        // The scope keeps its probes; they are on from the new run's start.
        self.probes = old.probes.iter().map(|(p, _)| (*p, 0.0)).collect();
        // A new run with new settings: the page must see them as a change.
        self.revision = old.revision.wrapping_add(1);
    }

    /// The lesson's observation: the last arm-collision table's detection times.
    pub(crate) fn observe_detectors(&self) -> (bool, String) {
        match &self.detectors_seen {
            Some(o) => (true, o.clone()),
            None => (
                false,
                "Run the standard input \"the arm: link 1 falls onto a post\" in the Estimators panel.".into(),
            ),
        }
    }
}
