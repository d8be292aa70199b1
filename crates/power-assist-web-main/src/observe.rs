//! A lesson's observation: whether its task is done, and what the student's own run shows,
//! in a sentence with its numbers (the baseline's comparison is added by `lesson_run.rs`).

use super::*;
use power_assist_i18n::{tr, trf};

impl Lab {
    /// Whether the lesson's task is done, and what the run shows, in a sentence with the
    /// student's own numbers.
    pub(crate) fn observe(&self, run: &LessonRun) -> (bool, String) {
        let p = self.lp.params();
        let r = p.winch.drum_radius_m;
        let aux = p.winch.aux_weight_torque_nm();
        match run.lesson.goal {
            lessons::Goal::PullDown { metres } => self.observe_pull(metres),
            lessons::Goal::LetGo { watch_s } => self.observe_let_go(watch_s),
            lessons::Goal::PushAtRest { seconds } => {
                let rec = self.record();
                let h = ex::rest_push(&rec, r, aux, p.sensors.control_period_s);
                let fs = p.winch.coulomb_static_nm / r;
                (
                    h.held_s >= seconds,
                    trf!(
                        "obs.pushed",
                        [
                            ("push", &fixed(h.push_n, 2)),
                            ("held", &format!("{:.1}", h.held_s)),
                            ("detected", &fixed(h.detected_n, 2)),
                            ("static", &format!("{fs:.2}")),
                        ],
                    ),
                )
            }
            lessons::Goal::ArmRuns { .. } | lessons::Goal::ArmTipMoved { .. } => {
                (false, tr("obs.on-arm"))
            }
            lessons::Goal::AlphaReached { alpha } => self.observe_locus(alpha),
            lessons::Goal::MarginRead { alpha } => self.observe_margin(alpha),
            lessons::Goal::HuntsInBand { lo_hz, hi_hz } => self.observe_band(lo_hz, hi_hz),
            lessons::Goal::ProbesFollowed { probes, seconds } => {
                self.observe_follow(probes, seconds)
            }
            lessons::Goal::DetectorsCompared { .. } => self.observe_detectors(),
            lessons::Goal::Protocol => self.observe_protocol(),
        }
    }

    /// A [`lessons::Goal::PullDown`] task: the weight pulled `metres` down, at least half of it
    /// by the hand.
    fn observe_pull(&self, metres: f64) -> (bool, String) {
        let p = self.lp.params();
        let (r, aux) = (p.winch.drum_radius_m, p.winch.aux_weight_torque_nm());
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
            trf!(
                "obs.pulled",
                [
                    ("went", &fixed(went_m, 2)),
                    ("mean", &fixed(h.mean_n, 2)),
                    ("peak", &fixed(h.peak_n, 2)),
                    ("detected", &fixed(h.detected_n, 2)),
                ],
            )
        } else if went_m >= metres - 0.005 {
            trf!(
                "obs.not-your-pull",
                [
                    ("went", &fixed(went_m, 2)),
                    ("pulled", &fixed(h.pulled_m, 2)),
                ],
            )
        } else {
            trf!(
                "obs.pull-so-far",
                [
                    ("went", &fixed(went_m.max(0.0), 2)),
                    ("metres", &format!("{metres:.2}")),
                    ("pulled", &fixed(h.pulled_m, 2)),
                ],
            )
        };
        (done, text)
    }

    /// A [`lessons::Goal::Protocol`] task: the preset's run to its end, read as its table.
    fn observe_protocol(&self) -> (bool, String) {
        match (&self.frozen, self.run) {
            (Some(f), Run::Done | Run::Free) if self.scenario.is_some_and(|s| s.id == f.preset) => {
                let parts: Vec<String> = f
                    .rows
                    .iter()
                    .filter_map(|row| {
                        let live = row.live?;
                        let unit = lessons::unit_text(row.unit);
                        let paper = row.paper.map_or(String::new(), |p| {
                            trf!(
                                "obs.paper",
                                [("value", &format!("{}{unit}", lessons::significant(p)))],
                            )
                        });
                        Some(trf!(
                            "obs.reading",
                            [
                                ("quantity", &row.quantity),
                                ("value", &format!("{}{unit}", lessons::significant(live))),
                                ("paper", &paper),
                            ],
                        ))
                    })
                    .collect();
                (
                    true,
                    trf!(
                        "obs.your-run",
                        [("parts", &parts.join(&tr("status.joiner")))],
                    ),
                )
            }
            _ => (false, tr("obs.running")),
        }
    }

    /// A [`lessons::Goal::LetGo`] task: done once the hand has been on the weight and then
    /// off it for `watch_s`; the observation reads the second from 1 s to 2 s after the
    /// release, nobody touching (see [`baseline::untouched_after_release`]).
    pub(crate) fn observe_let_go(&self, watch_s: f64) -> (bool, String) {
        let (held_s, free_s) = baseline::held_and_free_s(&self.hand_log);
        if held_s < lessons::LET_GO_HELD_S {
            return (false, tr("obs.catch"));
        }
        if free_s < watch_s {
            let text = if free_s == 0.0 {
                trf!("obs.let-go", [("watch", &format!("{watch_s:.0}"))])
            } else {
                trf!(
                    "obs.watching",
                    [
                        ("free", &format!("{free_s:.1}")),
                        ("watch", &format!("{watch_s:.0}")),
                    ],
                )
            };
            return (false, text);
        }
        let r = self.lp.params().winch.drum_radius_m;
        let u = baseline::untouched_after_release(&self.record(), r, &self.hand_log);
        let way = |x: f64| {
            if x >= 0.0 {
                tr("obs.down")
            } else {
                tr("obs.up")
            }
        };
        // Signed as the force cards show it (down positive): "0.492 N (pulling up)" beside a
        // card at −0.50 N read as a contradiction.
        let since = match self.lp.contact() {
            power_assist::plant::Contact::AtTop => tr("obs.since-top"),
            power_assist::plant::Contact::AtFloor => tr("obs.since-floor"),
            _ => String::new(),
        };
        (
            true,
            trf!(
                "obs.let-go-done",
                [
                    ("way", &way(u.velocity_m_s)),
                    ("speed", &lessons::significant(u.velocity_m_s.abs())),
                    ("detected", &lessons::significant(u.detected_n)),
                    ("pull", &way(u.detected_n)),
                    ("since", &since),
                ],
            ),
        )
    }
}
