//! The detector lesson's reading of the block diagram's scope ("Follow your hand through the
//! detector"): how the detected force followed the hand's since the lesson's probes came on,
//! and the same of the student's hand replayed through its baseline.

use power_assist_i18n::tr;

use crate::Lab;

impl Lab {
    /// The record since `names` all came on the scope, and how the detected force followed
    /// the hand's in it.
    fn follow_since(
        &self,
        names: &[&str],
    ) -> Option<(f64, Option<power_assist::experiments::Follow>)> {
        let since = self.probes_on_since(names)?;
        let rec = self.record();
        let from = rec.partition_point(|s| s.t_s < since);
        let p = self.lp.params();
        let f = power_assist::experiments::follow(
            &rec[from..],
            self.lp.hats(),
            p.winch.drum_radius_m,
            p.sensors.control_period_s,
        );
        Some((since, f))
    }

    /// The detector lesson: done once `names` are on the scope and the weight has moved for
    /// `seconds` with them on.
    pub(crate) fn observe_follow(&self, names: &[&str], seconds: f64) -> (bool, String) {
        use power_assist_i18n::trf;
        let Some((_, f)) = self.follow_since(names) else {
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
        let moved = f.map_or(0.0, |f| f.seconds);
        match f {
            Some(f) if moved >= seconds => {
                let delay = self.lp.params().sensors.filter_delay_s();
                (
                    true,
                    trf!(
                        "obs.follow-done",
                        [
                            ("seconds", &format!("{moved:.1}")),
                            ("motor", &lessons_sig(f.motor_peak_n)),
                            ("model", &lessons_sig(f.model_peak_n)),
                            ("swing", &lessons_sig(f.swing_n)),
                            ("lag", &lessons_sig(1e3 * f.lag_s)),
                            ("filter", &format!("{:.1}", 1e3 * delay)),
                            ("rms", &lessons_sig(f.rms_n)),
                            ("rms_lag", &lessons_sig(f.rms_at_lag_n)),
                        ],
                    ),
                )
            }
            _ => (
                false,
                trf!(
                    "obs.follow-so-far",
                    [
                        ("moved", &format!("{moved:.1}")),
                        ("seconds", &format!("{seconds:.1}")),
                    ],
                ),
            ),
        }
    }

    /// The lesson's number: the delay of the detected force in the student's run, ms.
    pub(crate) fn follow_lag_ms(&self, names: &[&str]) -> Option<f64> {
        self.follow_since(names)?.1.map(|f| 1e3 * f.lag_s)
    }

    /// The same of the student's hand replayed through `rec` (a baseline's record), over the
    /// same stretch.
    pub(crate) fn follow_lag_ms_of(
        &self,
        names: &[&str],
        rec: &[power_assist::closed_loop::Sample],
        p: &power_assist::closed_loop::LoopParams,
        h: &power_assist::detector::Identified,
    ) -> Option<f64> {
        let since = self.probes_on_since(names)?;
        let from = rec.partition_point(|s| s.t_s < since);
        power_assist::experiments::follow(
            &rec[from..],
            h,
            p.winch.drum_radius_m,
            p.sensors.control_period_s,
        )
        .map(|f| 1e3 * f.lag_s)
    }
}

fn lessons_sig(x: f64) -> String {
    power_assist_web_common::lessons::significant(x)
}

impl Lab {
    /// The detector lesson's claim beside its baseline: the delay of the detected force in the
    /// student's run and in the student's hand replayed with the baseline's filters.
    pub(crate) fn compared_follow(
        &self,
        l: &power_assist_web_common::lessons::Lesson,
        b: &power_assist_web_common::lessons::Baseline,
        probes: &[&str],
    ) -> Option<crate::baseline::Compared> {
        let (p, rec) = self.replayed(l, b).ok()?;
        let h = *power_assist::closed_loop::ClosedLoop::new(p).ok()?.hats();
        Some(crate::baseline::Compared {
            value: self.follow_lag_ms(probes)?,
            baseline: self.follow_lag_ms_of(probes, &rec, &p, &h),
            unit: "ms",
            detail: None,
            label: tr("obs.detection-lag"),
        })
    }
}
