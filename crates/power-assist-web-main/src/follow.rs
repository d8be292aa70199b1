//! The detector lesson's reading of the block diagram's scope ("Follow your hand through the
//! detector"): how the detected force followed the hand's since the lesson's probes came on,
//! and the same of the student's hand replayed through its baseline.

use power_assist::closed_loop::{LoopParams, Sample};
use power_assist::detector::Identified;
use power_assist::experiments::{self as ex, Follow};
use power_assist_i18n::{tr, trf};
use power_assist_web_common::lessons::{significant, Baseline, Lesson};

use crate::baseline::Compared;
use crate::Lab;

impl Lab {
    /// The part of `rec` since `names` all came on the scope; `None` while one is off.
    fn since_probes<'a>(&self, names: &[&str], rec: &'a [Sample]) -> Option<&'a [Sample]> {
        let since = self.probes_on_since(names)?;
        Some(&rec[rec.partition_point(|s| s.t_s < since)..])
    }

    /// The detector lesson: done once `names` are on the scope and the weight has moved for
    /// `seconds` with them on.
    pub(crate) fn observe_follow(&self, names: &[&str], seconds: f64) -> (bool, String) {
        let rec = self.record();
        let Some(rec) = self.since_probes(names, &rec) else {
            let missing: Vec<String> = names
                .iter()
                .filter(|n| !self.probes.iter().any(|(p, _)| p.name() == **n))
                .map(|n| tr(&format!("probe.{n}")))
                .collect();
            return (
                false,
                trf!(
                    "obs.follow-probes",
                    [("missing", &missing.join(&tr("status.joiner")))]
                ),
            );
        };
        let p = self.lp.params();
        // The motion is counted first: the search for the delay runs only once it is enough.
        let moved = ex::follow_seconds(rec, p.sensors.control_period_s);
        let done = if moved >= seconds {
            follow_of(rec, p, self.lp.hats())
        } else {
            None
        };
        let Some(f) = done else {
            return (
                false,
                trf!(
                    "obs.follow-so-far",
                    [
                        ("moved", &format!("{moved:.1}")),
                        ("seconds", &format!("{seconds:.1}")),
                    ],
                ),
            );
        };
        (
            true,
            trf!(
                "obs.follow-done",
                [
                    ("seconds", &format!("{:.1}", f.seconds)),
                    ("motor", &significant(f.motor_peak_n)),
                    ("model", &significant(f.model_peak_n)),
                    ("swing", &significant(f.swing_n)),
                    ("lag", &significant(1e3 * f.lag_s)),
                    (
                        "filter",
                        &format!("{:.1}", 1e3 * p.sensors.filter_delay_s())
                    ),
                    ("rms", &significant(f.rms_n)),
                    ("rms_lag", &significant(f.rms_at_lag_n)),
                ],
            ),
        )
    }

    /// The detector lesson's claim beside its baseline: the delay of the detected force in the
    /// student's run, and in the student's hand replayed with the baseline's filters over the
    /// same stretch, ms.
    pub(crate) fn compared_follow(
        &self,
        l: &Lesson,
        b: &Baseline,
        names: &[&str],
    ) -> Option<Compared> {
        let lag_ms = |rec: &[Sample], p: &LoopParams, h: &Identified| {
            follow_of(self.since_probes(names, rec)?, p, h).map(|f| 1e3 * f.lag_s)
        };
        let (p, replay) = self.replayed(l, b).ok()?;
        // The hats the replay's loop used (as `ClosedLoop::new` makes them).
        let h = Identified::from_truth(&p.winch, &p.sensors, &p.hat_errors);
        Some(Compared {
            value: lag_ms(&self.record(), self.lp.params(), self.lp.hats())?,
            baseline: lag_ms(&replay, &p, &h),
            unit: "ms",
            detail: None,
            label: tr("obs.detection-lag"),
        })
    }
}

/// How the detected force followed the hand's in `rec`, a record of a loop with parameters `p`
/// and hats `h`.
fn follow_of(rec: &[Sample], p: &LoopParams, h: &Identified) -> Option<Follow> {
    ex::follow(rec, h, p.winch.drum_radius_m, p.sensors.control_period_s)
}
