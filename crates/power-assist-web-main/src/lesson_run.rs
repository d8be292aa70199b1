//! A lesson under way on the winch: its list for the page, starting and resuming it, and
//! measuring its goal from the student's own run (the baseline's replay is `baseline.rs`).

use super::*;
use power_assist_i18n::tr;

#[wasm_bindgen]
impl Lab {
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
                serde_json::json!({"id": l.id, "screen": l.screen(), "preset": preset, "title": l.title(),
                    "question": l.question(), "choices": l.choices(), "answer": l.answer, "task": l.task(), "explain": l.explain(),
                    "equation": l.equation(), "figure": l.figure(), "now_try": l.now_try(),
                    "standard_input": standard_input, "panel": l.panel(), "goal": l.goal_name(),
                    "baseline": l.baseline_what(), "arm_preset": arm_preset})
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
    pub(crate) fn progress_json(&self, compare: bool) -> String {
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
        if let (Some(c), Some(what)) = (&compared, run.lesson.baseline_what()) {
            let then = baseline::sentence(&what, c, &observation);
            observation.push_str(&then);
        }
        serde_json::json!({"id": run.lesson.id, "done": done, "observation": observation,
            "value": compared.as_ref().map(|c| c.value),
            "baseline": compared.as_ref().and_then(|c| c.baseline),
            "unit": compared.as_ref().map(|c| c.unit)})
        .to_string()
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
    pub(crate) fn status(&self) -> String {
        let s = self.lp.sample();
        let mut parts = Vec::new();
        if s.current_saturated {
            parts.push(tr("status.current-limit"));
        }
        if s.velocity_saturated {
            parts.push(tr("status.velocity-saturated"));
        }
        match self.lp.contact() {
            power_assist::plant::Contact::AtFloor => parts.push(tr("status.floor")),
            power_assist::plant::Contact::AtTop => parts.push(tr("status.top")),
            power_assist::plant::Contact::Stuck => parts.push(tr("status.stuck")),
            power_assist::plant::Contact::Sliding { .. } => {}
        }
        if self.dropped {
            parts.push(tr("status.recording"));
        }
        parts.join(&tr("status.joiner"))
    }
}
