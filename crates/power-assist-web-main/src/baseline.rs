//! A lesson's claim against its baseline (issue 23): the same set-up without the compensation
//! the lesson is about, with the student's own hand replayed (free play: the hand's input of
//! every slice since the lesson started, through the baseline law) or the same protocol (a
//! preset). The same code natively and in wasm; deterministic.

use power_assist::closed_loop::{ClosedLoop, Hand, LoopParams, Sample};
use power_assist::experiments as ex;
use power_assist_i18n::{tr, trf};
use power_assist_web_common::lessons::{self, Baseline, BaselineSetup, Lesson, Measure};
use power_assist_web_common::settings::Settings;

use crate::Lab;

/// At most this many slices of the hand's input are kept for a replay (a slice is at most
/// [`power_assist_web_common::pointer::ANCHOR_SLICE_S`]; 200,000 is minutes of play).
pub(crate) const HAND_LOG_CAP: usize = 200_000;

/// A number measured in the student's run beside the same under the baseline.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Compared {
    /// The student's run's value.
    pub value: f64,
    /// The baseline's value, `None` where it has none (a weight that never moved).
    pub baseline: Option<f64>,
    /// Its unit (`1` for a ratio).
    pub unit: &'static str,
    /// A sentence after the two numbers, or none.
    pub detail: Option<String>,
    /// What the value is, where the observation before it does not say ("top speed").
    pub label: String,
}

impl Lab {
    /// Keeps one slice of the hand's input while a lesson runs.
    pub(crate) fn log_hand(&mut self, hand: Hand, dt_s: f64) {
        if self.lesson.is_some() && self.hand_log.len() < HAND_LOG_CAP {
            self.hand_log.push((hand, dt_s));
        }
    }

    /// The settings the lesson started from, changed to its baseline's.
    fn baseline_settings(l: &Lesson, b: &Baseline) -> Result<Settings, String> {
        let mut s = l.winch_settings()?;
        match b.setup {
            BaselineSetup::Winch(apply) => apply(&mut s),
            BaselineSetup::ArmPreset(_) => return Err("an arm baseline".into()),
        }
        Ok(s)
    }

    /// The preset's measure under the baseline: the same protocol with one term changed.
    fn protocol_baseline(l: &Lesson, b: &Baseline, id: &str) -> Result<Option<f64>, String> {
        let s = Self::baseline_settings(l, b)?;
        let mut sc = ex::preset(id).ok_or("no such preset")?;
        let omega0 = sc.params.initial_omega_rad_s;
        sc.params = s.loop_params();
        sc.params.initial_omega_rad_s = omega0;
        let rec = sc.run().map_err(|e| e.to_string())?;
        Ok(measured(b.measure, &sc, &rec).map(|m| m.0))
    }

    /// The student's hand, replayed slice by slice through the baseline: the replay's
    /// parameters and record.
    pub(crate) fn replayed(
        &self,
        l: &Lesson,
        b: &Baseline,
    ) -> Result<(LoopParams, Vec<Sample>), String> {
        let p = Self::baseline_settings(l, b)?.loop_params();
        let mut lp = ClosedLoop::new(p).map_err(|e| e.to_string())?;
        let mut rec = Vec::new();
        for &(hand, dt) in &self.hand_log {
            lp.step_recording(hand, dt, |x| rec.push(*x));
        }
        Ok((p, rec))
    }

    /// The student's hand through the baseline: its mean force at the cord while the weight
    /// moved (as [`ex::hand_pull`] reads the student's run).
    fn replayed_baseline(&self, l: &Lesson, b: &Baseline) -> Result<Option<f64>, String> {
        let (p, rec) = self.replayed(l, b)?;
        let (r, aux) = (p.winch.drum_radius_m, p.winch.aux_weight_torque_nm());
        let moved = rec.iter().any(|x| x.omega_rad_s.abs() > 0.5);
        Ok(moved.then(|| ex::hand_pull(&rec, r, aux).mean_n))
    }

    /// The student's hand through the baseline: the weight with nobody's hand on it after the
    /// release, as [`untouched_after_release`] reads it.
    pub(crate) fn replayed_untouched(
        &self,
        l: &Lesson,
        b: &Baseline,
    ) -> Result<ex::Untouched, String> {
        let (p, rec) = self.replayed(l, b)?;
        Ok(untouched_after_release(
            &rec,
            p.winch.drum_radius_m,
            &self.hand_log,
        ))
    }

    /// The lesson's number beside its baseline's, once its goal holds; `None` for a lesson
    /// without a baseline.
    pub(crate) fn compared(&self, l: &Lesson) -> Option<Compared> {
        let b = l.baseline?;
        match (l.setup, l.goal) {
            (lessons::Setup::Preset(id), lessons::Goal::Protocol) => {
                let sc = self.scenario.filter(|sc| sc.id == id)?;
                let (value, unit) = measured(b.measure, &sc, &self.record())?;
                Some(Compared {
                    value,
                    baseline: Self::protocol_baseline(l, &b, id).ok()?,
                    unit,
                    detail: None,
                    label: match b.measure {
                        Measure::TopSpeed => tr("obs.top-speed"),
                        _ => String::new(),
                    },
                })
            }
            (_, lessons::Goal::PullDown { .. }) => {
                let p = self.lp.params();
                let h = ex::hand_pull(
                    &self.record(),
                    p.winch.drum_radius_m,
                    p.winch.aux_weight_torque_nm(),
                );
                Some(Compared {
                    value: h.mean_n,
                    baseline: self.replayed_baseline(l, &b).ok()?,
                    unit: "N",
                    detail: None,
                    label: tr("obs.mean-hand"),
                })
            }
            (_, lessons::Goal::LetGo { .. }) => {
                let r = self.lp.params().winch.drum_radius_m;
                let u = untouched_after_release(&self.record(), r, &self.hand_log);
                let base = self.replayed_untouched(l, &b).ok()?;
                // Signed, as the force cards show it: the weight runs off either way, in the
                // direction it last moved.
                Some(Compared {
                    value: u.detected_n,
                    baseline: Some(base.detected_n),
                    unit: "N",
                    label: tr("obs.untouched-detected"),
                    detail: Some(if base.velocity_m_s.abs() < 0.001 {
                        tr("obs.true-hat-stayed")
                    } else {
                        trf!(
                            "obs.true-hat-moving",
                            [("speed", &lessons::significant(base.velocity_m_s.abs()))],
                        )
                    }),
                })
            }
            (_, lessons::Goal::ProbesFollowed { probes, .. }) => {
                self.compared_follow(l, &b, probes)
            }
            _ => None,
        }
    }
}

/// The weight in the second from 1 s to 2 s after the hand last let go (the steady speed is
/// reached within 10 % after 1 s: J / F_b = 0.43 s; before it, 2 s, the weight reaches a stop
/// seldom), in a record of the lesson's `log`.
pub(crate) fn untouched_after_release(
    rec: &[Sample],
    drum_radius_m: f64,
    log: &[(Hand, f64)],
) -> ex::Untouched {
    let (_, free_s) = held_and_free_s(log);
    let released = rec.last().map_or(0.0, |s| s.t_s) - free_s;
    ex::untouched(rec, drum_radius_m, released + 1.0, released + 2.0)
}

/// How long the hand was on the weight in a lesson's log, and how long it has been off it
/// since it last let go (0 while it holds), seconds.
pub(crate) fn held_and_free_s(log: &[(Hand, f64)]) -> (f64, f64) {
    let held = log
        .iter()
        .filter(|(h, _)| *h != Hand::Free)
        .map(|(_, dt)| dt)
        .sum();
    let free = log
        .iter()
        .rev()
        .take_while(|(h, _)| *h == Hand::Free)
        .map(|(_, dt)| dt)
        .sum();
    (held, free)
}

/// A protocol's measure of a record, with its unit; `None` where the record has none.
fn measured(m: Measure, sc: &ex::Scenario, rec: &[Sample]) -> Option<(f64, &'static str)> {
    match m {
        Measure::FirstReading => {
            let first = ex::metrics(sc, rec).into_iter().next()?;
            Some((first.model?, first.unit))
        }
        Measure::TopSpeed => {
            let top = rec.iter().map(|x| x.omega_rad_s).fold(0.0, f64::max);
            Some((top, "rad/s"))
        }
        // A hand's lesson, not a protocol's.
        Measure::Untouched | Measure::DetectionLag => None,
    }
}

/// The sentence that puts the two numbers side by side, after the `observation`: this run's
/// number first unless the observation already states it, named when the observation does
/// not ("This run: 61.0 rad/s²" right after "Your run: initial rate 61.0 rad/s²" read as two
/// numbers, and "This run: 92.9 rad/s" after an acceleration had no name).
pub(crate) fn sentence(what: &str, c: &Compared, observation: &str) -> String {
    let unit = lessons::unit_text(c.unit);
    let value = lessons::significant(c.value);
    let this = if observation.contains(&format!("{value}{unit}")) {
        String::new()
    } else if c.label.is_empty() {
        trf!("obs.this-run", [("value", &format!("{value}{unit}"))])
    } else {
        trf!(
            "obs.this-run-of",
            [("label", &c.label), ("value", &format!("{value}{unit}"))],
        )
    };
    let detail = c.detail.as_deref().unwrap_or("");
    let both = match c.baseline {
        Some(v) => {
            let value = format!("{}{unit}", lessons::significant(v));
            this + &trf!("obs.same-with", [("what", &what), ("value", &value)])
        }
        None => this + &trf!("obs.same-with-still", [("what", &what)]),
    };
    both + detail
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The defect: the runaway's result set its acceleration (the observation's reading)
    /// against the baseline's top speed; the sentence now states this run's compared value
    /// too, named. And a number the observation states already is not said twice.
    #[test]
    fn the_comparison_states_both_numbers() {
        let l = lessons::lesson("viscous-runaway").unwrap();
        let b = &l.baseline_what().unwrap();
        let c = Compared {
            value: 92.9,
            baseline: Some(28.0),
            unit: "rad/s",
            detail: None,
            label: "top speed".into(),
        };
        let s = sentence(b, &c, "Your run: it accelerated at 20.1 rad/s².");
        assert!(
            s.contains("This run's top speed: 92.9 rad/s.") && s.contains(": 28.0 rad/s."),
            "{s}"
        );
        let none = sentence(
            b,
            &Compared {
                baseline: None,
                ..c.clone()
            },
            "",
        );
        assert!(
            none.contains("This run's top speed: 92.9 rad/s.") && none.contains("did not move"),
            "{none}"
        );
        let said = sentence(b, &c, "Your run: top speed 92.9 rad/s.");
        assert!(!said.contains("This run"), "{said}");
        assert!(said.starts_with(" The same with"), "{said}");
    }
}
