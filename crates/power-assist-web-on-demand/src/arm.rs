//! The arm's side of the Estimators panel: De Luca's momentum observer per joint beside the
//! arm's own detector, eq. (6), on the signals the arm's loop measured. `ArmLab` owns it and
//! feeds it inside the module: nothing of it crosses to JavaScript but its live values.

use std::collections::VecDeque;

use power_assist::arm::{Arm, ArmParams};
use power_assist::estimators::ArmMomentumObserver;
use power_assist_web_common::{tap, PLOT_DECIMATION};

use crate::opt;

/// The joints the panel shows (the page's arm has two).
const JOINTS: usize = 2;

/// What the observer is built on: the detector's identified arm (eq. 6's hats), the control
/// period and the gain K of the settings.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Design {
    pub(crate) arm: ArmParams,
    pub(crate) period_s: f64,
    pub(crate) momentum_gain_per_s: f64,
}

/// One plotted period: t, then per joint the true external torque, eq. (6)'s estimate and
/// the momentum observer's.
type Point = (f64, [f64; JOINTS], [f64; JOINTS], [f64; JOINTS]);

/// The momentum observer beside the page's arm.
#[derive(Debug, Clone)]
pub(crate) struct ArmArena {
    observer: ArmMomentumObserver,
    design: Design,
    /// (t, true external torques, eq. 6, momentum observer), every
    /// [`PLOT_DECIMATION`]-th period.
    history: VecDeque<Point>,
    last_t_s: f64,
}

fn observer_of(d: Design) -> Result<(Design, ArmMomentumObserver), String> {
    let arm = Arm::new(d.arm.clone()).map_err(|e| e.to_string())?;
    if arm.joints() != JOINTS {
        return Err(format!(
            "the arm must have {JOINTS} joints, it has {}",
            arm.joints()
        ));
    }
    let o = ArmMomentumObserver::new(arm, d.momentum_gain_per_s, d.period_s)
        .map_err(|e| e.to_string())?;
    Ok((d, o))
}

impl ArmArena {
    /// The observer's curve for the joint plots: (t, r₁, r₂) triples.
    pub(crate) fn curve(&self) -> Vec<f64> {
        self.history
            .iter()
            .flat_map(|(t, _, _, r)| [*t, r[0], r[1]])
            .collect()
    }

    /// Per joint over the window, in N·m, as JSON `{"joints": [{"joint", "eq6_rms_error",
    /// "momentum_rms_error", "true_now", "eq6_now", "momentum_now"}]}`.
    pub(crate) fn live_json(&self) -> String {
        let h = &self.history;
        let n = h.len().max(1) as f64;
        let joints: Vec<serde_json::Value> = (0..JOINTS)
            .map(|i| {
                let rms = |f: fn(&Point) -> [f64; JOINTS]| {
                    (!h.is_empty()).then(|| {
                        (h.iter().map(|x| (f(x)[i] - x.1[i]).powi(2)).sum::<f64>() / n).sqrt()
                    })
                };
                let last = h.back();
                serde_json::json!({"joint": i + 1,
                    "eq6_rms_error": opt(rms(|x| x.2)), "momentum_rms_error": opt(rms(|x| x.3)),
                    "true_now": opt(last.map(|x| x.1[i])), "eq6_now": opt(last.map(|x| x.2[i])),
                    "momentum_now": opt(last.map(|x| x.3[i]))})
            })
            .collect();
        serde_json::json!({ "joints": joints }).to_string()
    }
}

impl ArmArena {
    /// Steps the observer through the periods the arm's tap kept and forgets what is older
    /// than `from_s`; a period earlier than the last starts a new run. Refused, with nothing
    /// done, unless whole rows of finite numbers.
    pub(crate) fn feed_rows(&mut self, rows: &[f64], from_s: f64) -> Result<(), String> {
        tap::check_rows(rows, tap::ARM_WIDTH, from_s)?;
        for r in rows.chunks_exact(tap::ARM_WIDTH) {
            let s = tap::arm_sample(r.try_into().expect("a chunk of ARM_WIDTH"));
            if s.t_s < self.last_t_s {
                self.observer.reset();
                self.history.clear();
            }
            self.last_t_s = s.t_s;
            let r = self.observer.step(&s);
            if ((s.t_s / self.design.period_s).round() as u64).is_multiple_of(PLOT_DECIMATION) {
                let two = |v: &power_assist::arm::JointVector| [v[0], v[1]];
                self.history
                    .push_back((s.t_s, two(&s.external), two(&s.detected), two(&r)));
            }
        }
        while self.history.front().is_some_and(|h| h.0 < from_s) {
            self.history.pop_front();
        }
        Ok(())
    }
}

impl ArmArena {
    /// The observer for `design`, from zero.
    pub(crate) fn new(design: Design) -> Result<ArmArena, String> {
        let (design, observer) = observer_of(design)?;
        Ok(Self {
            observer,
            design,
            history: VecDeque::new(),
            last_t_s: f64::NEG_INFINITY,
        })
    }

    /// Follows a new design (a new K): rebuilt, from zero, only if it changed. On error
    /// nothing changes.
    pub(crate) fn follow(&mut self, design: &Design) -> Result<(), String> {
        if *design != self.design {
            *self = Self::new(design.clone())?;
        }
        Ok(())
    }

    /// Forgets the curve (a reset of the arm).
    pub(crate) fn clear(&mut self) {
        self.observer.reset();
        self.history.clear();
        self.last_t_s = f64::NEG_INFINITY;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use power_assist::arm_loop::{ArmLoop, ArmLoopParams};

    fn design(lp: &ArmLoop, k: f64) -> Design {
        Design {
            arm: lp.hat_arm().params().clone(),
            period_s: lp.params().sensors.control_period_s,
            momentum_gain_per_s: k,
        }
    }

    /// Fed the arena's arm-collision run through the page's rows, the observer gives the
    /// arena's residuals bit for bit, and sees the post at joint 1 only.
    #[test]
    fn the_fed_observer_is_the_arenas_and_sees_the_post_at_joint_1_only() {
        let lp = ArmLoop::new(ArmLoopParams::two_link(
            power_assist::arm_loop::collision_law(),
        ))
        .unwrap();
        let (samples, residuals) =
            power_assist::estimators::arm_collision_run(62.8, lp.params().sensors).unwrap();
        let rows: Vec<f64> = samples.iter().flat_map(tap::arm_row).collect();
        let mut a = ArmArena::new(design(&lp, 62.8)).unwrap();
        a.feed_rows(&rows, 0.0).unwrap();
        assert!(a.history.len() > 50);
        for (t, truth, _, r) in &a.history {
            let k = samples.iter().position(|s| s.t_s == *t).unwrap();
            assert_eq!(*r, [residuals[k][0], residuals[k][1]]);
            assert_eq!(*truth, [samples[k].external[0], samples[k].external[1]]);
        }
        let (_, truth, _, r) = *a.history.back().unwrap();
        assert!(truth[0].abs() > 0.5 && truth[1] == 0.0, "{truth:?}");
        // Resting on the post, the estimate is the smallest torque consistent with static
        // friction (eq. 6's rule), so it reads below the truth: across the threshold at
        // joint 1 only.
        let threshold = power_assist::estimators::COLLISION_THRESHOLD_NM;
        assert!(r[0] > threshold && r[0] <= truth[0], "{r:?} {truth:?}");
        assert!(r[1].abs() < threshold, "{r:?}");
        assert_eq!(a.curve().len(), 3 * a.history.len());
        assert!(a.feed_rows(&rows[..5], 0.0).is_err());
        // A new K rebuilds it from zero.
        a.follow(&design(&lp, 100.0)).unwrap();
        assert!(a.history.is_empty());
    }
}
