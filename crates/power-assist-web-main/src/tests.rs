//! The handle's native tests: the presets run, the lessons' claims hold against their
//! baselines, and the cues read what the model does.

use super::*;

#[test]
fn presets_build_and_run() {
    for p in &ex::PRESETS {
        let id = &p.id;
        let s = Settings::preset(id).unwrap();
        let mut lab = Lab::build(s).unwrap();
        lab.advance(0.5).map_err(|_| ()).unwrap();
        assert!(lab.lp.sample().omega_meas_rad_s.is_finite());
    }
}

/// The defect (issue 24): after Fig. 7(d), choosing "free handling (Sec. 4.5)" said "the
/// settings are now custom" and kept 7(d)'s table, while the menu and the link said
/// free-handling. A preset without a protocol reports the student's own effort under its name.
#[test]
fn free_handling_after_a_protocol_reports_its_own_run() {
    let mut lab = Lab::build(Settings::preset("fig7d").unwrap()).unwrap();
    while !lab.advance(0.25).map_err(|_| ()).unwrap() {}
    let done: serde_json::Value = serde_json::from_str(&lab.preset_report()).unwrap();
    assert_eq!(done["state"], "done");
    lab.load_preset_text("free-handling").unwrap();
    lab.advance(0.5).map_err(|_| ()).unwrap();
    let r: serde_json::Value = serde_json::from_str(&lab.preset_report()).unwrap();
    assert_eq!(r["state"], "free", "{r}");
    assert_eq!(r["preset"], "free-handling");
    let rows = r["rows"].as_array().unwrap();
    assert!(
        !rows.is_empty() && rows.iter().all(|row| row["paper"].is_null()),
        "{r}"
    );
    assert_eq!(lab.settings.preset, "free-handling");
}

/// The defect: the panel's feed started empty when it was switched on, so Estimators
/// opened after a preset had ended showed no curve at all.
#[test]
fn the_estimator_feed_starts_with_the_run_on_the_plots() {
    let mut lab = Lab::build(Settings::preset("fig7a").unwrap()).unwrap();
    let ended = (0..30).any(|_| lab.advance(1.0).map_err(|_| ()).unwrap());
    assert!(
        ended && matches!(lab.run, Run::Done),
        "the preset ran to its end"
    );
    let (from_s, to_s) = lab.window();
    lab.set_estimator_feed(true);
    let rows = lab.take_signals();
    let width = power_assist_web_common::tap::WIDTH;
    let periods = (to_s - from_s) / lab.lp.params().sensors.control_period_s;
    assert!(
        rows.len() / width + 2 >= periods as usize,
        "{} rows",
        rows.len() / width
    );
    assert_eq!(rows[0], 0.0, "from the start of the protocol's axis");
    // On again: nothing handed over twice.
    lab.set_estimator_feed(true);
    assert!(lab.take_signals().is_empty());
}

/// Runs a lesson's preset to its end and returns its number beside its baseline's.
fn protocol_lesson(id: &str) -> baseline::Compared {
    let mut lab = Lab::build(Settings::default()).unwrap();
    lab.start_lesson_text(id).unwrap();
    assert!(
        (0..40).any(|_| lab.advance(0.5).map_err(|_| ()).unwrap()),
        "{id} ran to its end"
    );
    let l = lessons::lesson(id).unwrap();
    assert!(
        lab.observe(&LessonRun { lesson: l }).0,
        "{id} is done at its end"
    );
    lab.compared(l)
        .unwrap_or_else(|| panic!("{id} has a baseline"))
}

/// Each experiment lesson's claim against the same protocol without its term (issue 23):
/// the numbers the student's result shows beside each other.
#[test]
fn each_experiment_lessons_claim_holds_against_its_baseline() {
    // Fig. 7(a): with γ = δ = 1 the weight starts at 61 rad/s²; without Coulomb
    // compensation static friction (1.18 N at the cord) holds the 0.98 N pull: no start.
    let c = protocol_lesson("gravity-coulomb");
    assert!((c.value - 61.0).abs() < 0.05 * 61.0, "{c:?}");
    assert_eq!(c.baseline, None, "{c:?}");
    // β = 1 runs away to the A/D's limit and past it (93 rad/s in 3 s); β = 0 settles at
    // Fig. 7(a)'s 28 rad/s.
    let c = protocol_lesson("viscous-runaway");
    assert!(c.value > 85.0, "{c:?}");
    let b = c.baseline.unwrap();
    assert!((b - 28.0).abs() < 0.05 * 28.0, "{c:?}");
    // α = 0.5 starts 1/(1 − α) = 2 times faster, less the 10 Hz filter's lag (an added
    // inertia): between 1.5 and 2 times.
    let c = protocol_lesson("inertia");
    let ratio = c.value / c.baseline.unwrap();
    assert!((1.5..2.0).contains(&ratio), "{c:?}: {ratio}");
    // α = 0.92 overshoots by 45 %; α = 0 does not overshoot.
    let c = protocol_lesson("hunting");
    assert!(c.value > 0.4, "{c:?}");
    assert!(c.baseline.unwrap() < 0.05, "{c:?}");
}

/// A scripted hand: the pointer drawn down at `speed_m_s` for `frames` + 1 frames of 1/60 s.
pub(crate) fn pull_down(lab: &mut Lab, speed_m_s: f64, frames: u32) {
    let start = lab.lp.plant().depth_m();
    for k in 0..=frames {
        lab.grip = Grip::Pointer {
            anchor_depth_m: start + speed_m_s * f64::from(k) / 60.0,
        };
        lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
    }
}

/// The defect: the pointer's target stepped once a frame, so the smoothed anchor's
/// velocity, and the damper's force, ran a 60 Hz sawtooth of 1 N peak to peak, and the
/// readout (the frame's last sample, the trough) showed 0.03 N in a steady 0.15 m/s pull
/// that took 0.52 N on average (the viscous load F_b θ̇ / r, β = 0). With the target
/// ramped across the frame, the reading is the mean, and the detector agrees with both.
#[test]
fn a_steady_pull_reads_the_force_it_takes() {
    let mut lab = Lab::build(Settings::default()).unwrap();
    let p = *lab.lp.params();
    let r = p.winch.drum_radius_m;
    let start = lab.lp.plant().depth_m();
    pull_down(&mut lab, 0.15, 180);
    let mut shown = Vec::new();
    let n0 = lab.recording.len();
    for k in 181..=240_u32 {
        lab.grip = Grip::Pointer {
            anchor_depth_m: start + 0.15 * f64::from(k) / 60.0,
        };
        lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
        shown.push(lab.lp.sample().manual_torque_nm / r);
    }
    let tail: Vec<&Sample> = lab.recording.iter().skip(n0).collect();
    let mean =
        |f: &dyn Fn(&Sample) -> f64| tail.iter().map(|s| f(s)).sum::<f64>() / tail.len() as f64;
    let true_n = mean(&|s| s.manual_torque_nm / r);
    let detected_n = mean(&|s| s.detected_manual_torque_nm / r);
    let viscous_n = p.winch.viscous_nm_s_per_rad * 15.0 / r;
    assert!(
        (true_n - viscous_n).abs() < 0.05,
        "{true_n} vs F_b θ̇ / r = {viscous_n}"
    );
    assert!(
        (detected_n - true_n).abs() < 0.05,
        "{detected_n} vs {true_n}"
    );
    let worst = shown.iter().map(|f| (f - true_n).abs()).fold(0.0, f64::max);
    assert!(
        worst < 0.1,
        "a frame's reading is {worst} N off the mean {true_n}"
    );
}

/// The constant-gain lesson with a scripted hand: the pointer drawn down 0.3 m at
/// 0.1 m/s. Its claim: with G = 2 the hand's force halves, so the same hand under G = 1
/// needs about twice as much (within a quarter: the spring and the start are the same
/// path, not the same force).
#[test]
fn the_same_hand_needs_about_twice_the_force_without_the_gain() {
    let mut lab = Lab::build(Settings::default()).unwrap();
    lab.start_lesson_text("constant-gain").unwrap();
    pull_down(&mut lab, 0.1, 180);
    let l = lessons::lesson("constant-gain").unwrap();
    let (done, observation) = lab.observe(&LessonRun { lesson: l });
    assert!(done, "{observation}");
    let c = lab.compared(l).unwrap();
    let ratio = c.baseline.unwrap() / c.value;
    assert!((1.5..2.5).contains(&ratio), "{c:?}: {ratio}");
    // The replay is deterministic: the same hand, the same baseline.
    assert_eq!(lab.compared(l), Some(c));
}

/// "Pull the weight down 20 cm": a pull of exactly 20 cm on the ruler does it (the weight
/// catches up with the pointer after the release; counting only the hand's share gave
/// 0.18 m and no reason), and a weight that runs down by itself does not (what a wrong
/// F̂_c does once completed in 2 s untouched).
#[test]
fn a_pull_of_20_cm_on_the_ruler_does_the_task_and_a_runaway_does_not() {
    let mut lab = Lab::build(Settings::default()).unwrap();
    lab.start_lesson_text("feel-the-hand").unwrap();
    pull_down(&mut lab, 0.2, 60);
    lab.release();
    lab.advance(1.0).map_err(|_| ()).unwrap();
    let l = lessons::lesson("feel-the-hand").unwrap();
    let (done, text) = lab.observe(&LessonRun { lesson: l });
    assert!(done, "{text}");

    // The same pull lesson with F̂_c 50 % too high: the weight runs the 20 cm by itself.
    let mut lab = Lab::build(Settings {
        hat_fc: 0.5,
        ..Settings::default()
    })
    .unwrap();
    lab.lesson = Some(LessonRun { lesson: l });
    lab.advance(1.0).map_err(|_| ()).unwrap();
    lab.advance(1.0).map_err(|_| ()).unwrap();
    lab.advance(1.0).map_err(|_| ()).unwrap();
    let (done, text) = lab.observe(&LessonRun { lesson: l });
    assert!(!done, "untouched: {text}");
    assert!(
        text.contains("pull it yourself"),
        "the weight ran the 20 cm by itself: {text}"
    );
}

/// What a wrong F̂_c does, with a scripted hand (issue 23: the lesson completed untouched
/// and counted the runaway as the student's pull). F̂_c 50 % high and γ = 1: untouched,
/// the weight runs off by itself, and the task is not done; the hand catches it and holds
/// it 1 s, lets go, and 3 s later the weight runs at the steady speed where F_b θ̇ takes
/// the excess 0.5 F_c (0.5 · 0.981 N · 0.01 m / F_b = 13.8 rad/s, 0.138 m/s; the model's
/// D/A rounds γF̂_c up a little: asserted 0.12 to 0.16 m/s), and the detector reads
/// (F̂_c − F_c) / r = 0.49 N (within 0.1 N: the current monitor's ripple and the
/// filters). The same hand replayed with the true F̂_c: the weight stays put (under
/// 0.005 m/s) and the detector reads nothing (under 0.05 N).
#[test]
fn a_wrong_coulomb_hat_runs_the_weight_off_and_reads_as_a_hand() {
    let mut lab = Lab::build(Settings::default()).unwrap();
    lab.start_lesson_text("wrong-hats").unwrap();
    let l = lessons::lesson("wrong-hats").unwrap();
    for _ in 0..180 {
        lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
    }
    let (done, text) = lab.observe(&LessonRun { lesson: l });
    assert!(!done, "untouched: {text}");
    assert!(
        lab.lp.plant().state().omega_rad_s > 5.0,
        "it runs off by itself"
    );
    let held_at = lab.lp.plant().depth_m();
    for _ in 0..60 {
        lab.grip = Grip::Pointer {
            anchor_depth_m: held_at,
        };
        lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
    }
    lab.release();
    for _ in 0..150 {
        lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
    }
    let (done, text) = lab.observe(&LessonRun { lesson: l });
    assert!(!done, "2.5 s after the release: {text}");
    for _ in 0..40 {
        lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
    }
    let (done, text) = lab.observe(&LessonRun { lesson: l });
    assert!(done, "{text}");
    let r = lab.lp.params().winch.drum_radius_m;
    let u = baseline::untouched_after_release(&lab.record(), r, &lab.hand_log);
    // Either way: the weight runs off in the direction it last moved.
    assert!((0.12..0.16).contains(&u.velocity_m_s.abs()), "{u:?}");
    assert_eq!(u.velocity_m_s.signum(), u.detected_n.signum(), "{u:?}");
    assert!(text.contains("by itself at 0.1"), "{text}");
    let c = lab.compared(l).unwrap();
    assert!((c.value.abs() - 0.49).abs() < 0.1, "{c:?}");
    let base = c.baseline.unwrap();
    assert!(base.abs() < 0.05, "{c:?}");
    let b = l.baseline.unwrap();
    let replayed = lab.replayed_untouched(l, &b).unwrap();
    assert!(replayed.velocity_m_s.abs() < 0.005, "{replayed:?}");
    assert_eq!(lab.compared(l), Some(c));
}
