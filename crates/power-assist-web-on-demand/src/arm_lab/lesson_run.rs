//! A lesson under way on the arm: starting and resuming it, measuring its goal from the
//! student's drag, and the replayed baseline its claim is compared with.

use super::*;
use power_assist_i18n::{tr, trf};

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
pub(crate) const EFFORT_CUTOFF_HZ: f64 = 2.0;

/// At most this many slices of loads are kept for a lesson's replay (minutes of play).
pub(crate) const LOAD_LOG_CAP: usize = 100_000;

#[wasm_bindgen]
impl ArmLab {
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
    pub(crate) fn progress_json(&self, compare: bool) -> String {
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
        if let (Some((value, base)), Some(_)) = (compared, l.baseline) {
            // Two numbers, both from the whole task's replay (the live one was a 5 s window,
            // and three numbers left the student unsure which two to compare).
            observation = trf!(
                "obs.arm-compared",
                [
                    ("value", &lessons::significant(value)),
                    ("what", &l.baseline_what().unwrap_or_default()),
                    ("base", &lessons::significant(base)),
                    ("why", &self.why_so(value, base)),
                ],
            );
        }
        serde_json::json!({"id": l.id, "done": done, "observation": observation,
            "value": compared.map(|c| c.0), "baseline": compared.map(|c| c.1),
            "unit": compared.map(|_| "N·m")})
        .to_string()
    }

    /// The sentence after the virtual arm's two numbers, from the student's own numbers first
    /// (lighter or not), then from how far the hand took the arm (nearly straight: the tip
    /// past 95 % of the reach). A student's pull to 66.6 cm came out lighter (64 %) while the
    /// sentence, chosen by the reach alone, said it loaded more.
    pub(crate) fn why_so(&self, value: f64, base: f64) -> String {
        let reach = self.reach();
        let far = self.farthest_m > 0.95 * reach;
        let pct = fixed(100.0 * value / base, 0);
        if value >= base && far {
            trf!(
                "obs.arm-straight-more",
                [
                    ("tip", &fixed(100.0 * self.farthest_m, 0)),
                    ("reach", &format!("{:.0}", 100.0 * reach)),
                    ("pct", &pct)
                ]
            )
        } else if value >= base {
            trf!("obs.arm-no-gain", [("pct", &pct)])
        } else if far {
            trf!(
                "obs.arm-lighter-far",
                [("pct", &pct), ("tip", &fixed(100.0 * self.farthest_m, 0))]
            )
        } else {
            trf!("obs.arm-lighter", [("pct", &pct)])
        }
    }

    /// The logged loads replayed from the lesson's start through an arm with these settings:
    /// joint 1's RMS hand torque over the whole replay, smoothed as the hand's effort (see
    /// [`EFFORT_CUTOFF_HZ`]). Each grip's hand path is replayed
    /// from where the replayed link is when it grabs: after a release the two arms have moved
    /// apart, and the logged anchor would have pulled the other arm from centimetres away
    /// (a student who let go and grabbed again was compared with a hand no one had).
    pub(crate) fn replay_rms(&self, settings: &ArmSettings) -> Result<f64, String> {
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
    pub(crate) fn replayed_against(&self, b: &lessons::Baseline) -> Result<(f64, f64), String> {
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
    pub(crate) fn reach(&self) -> f64 {
        self.arm().params().links.iter().map(|l| l.length_m).sum()
    }

    /// The tip's distance from the base now.
    pub(crate) fn reach_now(&self) -> f64 {
        let q = self.lp.plant().state().q;
        let pts = self.arm().joint_positions(&q);
        (pts[pts.len() - 1] - pts[0]).norm()
    }

    /// Whether an arm lesson's task is done, and what the run shows in the student's numbers.
    pub(crate) fn observe(&self, l: &lessons::Lesson, tip0: Vector2<f64>) -> (bool, String) {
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
                trf!(
                    "obs.arm-post",
                    [
                        ("e1", &fixed(e1, 2)),
                        ("d1", &fixed(d1, 2)),
                        ("e2", &fixed(e2, 2)),
                        ("d2", &fixed(d2, 2)),
                        ("tip", &fixed(tip_n, 2))
                    ]
                ),
            ),
            lessons::Goal::ArmTipMoved { metres } => {
                // Within 5 mm, as the winch's pull: the hand's spring holds the tip a little
                // short of the pointer.
                let moved = (self.tip() - tip0).norm();
                if moved < metres - 0.005 {
                    return (
                        false,
                        trf!(
                            "obs.arm-tip-so-far",
                            [
                                ("moved", &fixed(100.0 * moved, 1)),
                                ("metres", &format!("{:.0}", 100.0 * metres))
                            ]
                        ),
                    );
                }
                let all = self.history.len().max(1) as f64;
                let rms = |i: usize| {
                    (self
                        .history
                        .iter()
                        .map(|s| s.external[i].powi(2))
                        .sum::<f64>()
                        / all)
                        .sqrt()
                };
                (
                    true,
                    trf!(
                        "obs.arm-guided",
                        [("j1", &fixed(rms(0), 2)), ("j2", &fixed(rms(1), 2))]
                    ),
                )
            }
            _ => (false, tr("obs.on-winch")),
        }
    }
}
