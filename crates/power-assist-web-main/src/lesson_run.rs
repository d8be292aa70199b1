//! A lesson under way on the winch: its list for the page, starting and resuming it, and
//! measuring its goal from the student's own run (the baseline's replay is `baseline.rs`).

use super::*;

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
                    "standard_input": standard_input, "panel": l.panel(),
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
    pub(crate) fn observe(&self, run: &LessonRun) -> (bool, String) {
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

    /// A [`lessons::Goal::LetGo`] task: done once the hand has been on the weight and then
    /// off it for `watch_s`; the observation reads the second from 1 s to 2 s after the
    /// release, nobody touching (see [`baseline::untouched_after_release`]).
    pub(crate) fn observe_let_go(&self, watch_s: f64) -> (bool, String) {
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
}
