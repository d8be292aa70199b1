//! The arm handle's native tests: the presets run, the lessons' claims hold against their
//! replayed baselines, and every pose is on the canvas.

use super::cues::STRAIGHT_CUE;
use super::view::layout;
use super::*;

#[test]
fn the_shipped_arm_is_the_models_two_link_arm() {
    let p: ArmParams = serde_json::from_str(TWO_LINK_JSON).unwrap();
    assert_eq!(p, ArmParams::two_link());
}

/// The defect: the base sat at 30 % of the canvas's height, and an arm that swung up
/// (it coasts on after a release) left the canvas. Every pose within the reach is on it,
/// at the projector's 520 px and a phone's 358 px.
#[test]
fn every_pose_of_the_arm_is_on_its_canvas() {
    let lab = ArmLab::build().unwrap();
    let reach = lab.reach();
    for side in [520.0, 358.0] {
        let (k, x, y) = layout(side, side);
        for (dx, dy) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
            let (px, py) = (x + k * reach * dx, y - k * reach * dy);
            assert!(
                (0.0..=side).contains(&px) && (0.0..=side).contains(&py),
                "{side} px: ({px}, {py})"
            );
        }
    }
}

/// A lab on `preset` with the virtual-manipulator lesson started where the tip is.
fn lesson_lab(preset: &str) -> ArmLab {
    let mut lab = ArmLab::build().unwrap();
    lab.load_preset_id(preset).map_err(|_| ()).unwrap();
    lab.lesson = Some((lessons::lesson("virtual-manipulator").unwrap(), lab.tip()));
    lab
}

/// One frame (1/60 s) of the hand holding link 2's tip with its anchor at `anchor`.
fn hand_at_tip(lab: &mut ArmLab, anchor: Vector2<f64>) {
    let l2 = lab.arm().params().links[1].length_m;
    lab.grip = Grip::Pointer {
        link: 1,
        s_m: l2,
        anchor,
        offset: Vector2::zeros(),
    };
    lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
}

#[test]
fn presets_load_and_run() {
    let mut lab = ArmLab::build().unwrap();
    for p in ARM_PRESETS {
        lab.load_preset_id(p.id).map_err(|_| ()).unwrap();
        lab.advance(0.2).map_err(|_| ()).unwrap();
        let r: serde_json::Value = serde_json::from_str(&lab.readouts()).unwrap();
        assert!(r["detected"][0].as_f64().is_some_and(f64::is_finite));
    }
}

/// The virtual-manipulator lesson's claim, with a scripted hand as the page's pointer
/// moves: the tip dragged 0.15 m sideways at 0.1 m/s in whole CSS pixels (3.2 mm steps at
/// 1280×720). Replayed through the virtual arm and through plain guiding, the same drag
/// takes about two-fifths of the effort (0.41 when this was written; asserted: below 0.6,
/// inside the lesson's measured 31-57 %). The defect: the unsmoothed RMS counted the ripple
/// each pixel step rings out of the light arm, and put the two arms near even (0.81 here,
/// up to 1.15 on a 2 s drag), as students' drags found.
#[test]
fn the_same_drag_loads_joint_1_less_on_the_virtual_arm() {
    let mut lab = lesson_lab("guiding-virtual");
    let tip = lab.tip();
    let pixel = VIEW_M / 520.0;
    for k in 0..120 {
        let d = (0.1 * f64::from(k) / 60.0).min(0.16);
        hand_at_tip(
            &mut lab,
            tip + Vector2::new((d / pixel).round() * pixel, 0.0),
        );
    }
    let r: serde_json::Value = serde_json::from_str(&lab.lesson_result()).unwrap();
    assert_eq!(r["done"], true, "{r}");
    let (value, baseline) = (
        r["value"].as_f64().unwrap(),
        r["baseline"].as_f64().unwrap(),
    );
    assert!(value < 0.6 * baseline, "{r}");
    // The replay is deterministic: asked again, the same numbers.
    let again: serde_json::Value = serde_json::from_str(&lab.lesson_result()).unwrap();
    assert_eq!(r, again);
}

/// The lesson's answer within the reach, with a smooth (minimum-jerk) hand: the tip drawn
/// 15 cm along +x in `seconds`, then held 1 s. The ratio of the hand's effort (see
/// [`EFFORT_CUTOFF_HZ`]), virtual to plain guiding, from an independent model (its own
/// code, the same arm, law, sensor chain and hand): 0.31 at 1 s and 0.49 at 0.3 s (0.308
/// and 0.488 here when this was written); asserted within 0.05 (the two models' smoothing
/// of static friction and their filters' discretisations differ). The lesson's explanation
/// quotes this band, 31 to 49 %, for a smooth hand.
#[test]
fn a_drag_within_reach_loads_joint_1_less_the_less_quick_it_is() {
    const INDEPENDENT_RATIO_1_S: f64 = 0.31;
    const INDEPENDENT_RATIO_0_3_S: f64 = 0.49;
    let ratio = |seconds: f64| {
        let mut lab = lesson_lab("guiding-virtual");
        let from = lab.tip();
        for k in 1..=((seconds + 1.0) * 60.0) as u32 {
            let s = (f64::from(k) / 60.0 / seconds).min(1.0);
            let d = 0.15 * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
            hand_at_tip(&mut lab, from + Vector2::new(d, 0.0));
        }
        let r: serde_json::Value = serde_json::from_str(&lab.lesson_result()).unwrap();
        assert_eq!(r["done"], true, "{r}");
        let text = r["observation"].as_str().unwrap().to_string();
        (
            r["value"].as_f64().unwrap() / r["baseline"].as_f64().unwrap(),
            text,
        )
    };
    let (slow, text) = ratio(1.0);
    assert!(
        (slow - INDEPENDENT_RATIO_1_S).abs() < 0.05,
        "{slow}: {text}"
    );
    assert!(
        text.contains("Within its reach the lighter arm needed 3"),
        "{text}"
    );
    let (quick, text) = ratio(0.3);
    assert!(
        (quick - INDEPENDENT_RATIO_0_3_S).abs() < 0.05,
        "{quick}: {text}"
    );
}

/// The defect: the sentence after the two numbers was chosen by the reach alone, and a
/// student's pull to 66.6 cm (past 95 % of the 70 cm reach) that came out lighter (0.0531
/// against 0.0829 N·m) was told it "loads you more". The numbers choose first.
#[test]
fn the_result_follows_the_students_numbers_before_the_reach() {
    let mut lab = ArmLab::build().unwrap();
    lab.farthest_m = 0.666;
    let lighter = lab.why_so(0.0531, 0.0829);
    assert!(
        lighter.contains("needed 64 %") && !lighter.contains("took more"),
        "{lighter}"
    );
    let heavier = lab.why_so(0.958, 0.230);
    assert!(
        heavier.contains("pulled the arm out nearly straight") && heavier.contains("417 %"),
        "{heavier}"
    );
    lab.farthest_m = 0.5;
    assert!(lab.why_so(0.1, 0.09).contains("gained nothing"));
    assert!(lab
        .why_so(0.03, 0.09)
        .starts_with(" Within its reach the lighter arm needed 33 %"));
}

/// The defect: a replay re-used the logged anchor of a second grip, and after a release
/// the replayed arms had moved apart, so the baseline's hand pulled its arm from
/// centimetres away. Scripted: a quick drag (10 cm in 0.4 s), let go for 1 s while both arms
/// coast apart, then the tip grabbed where it is and drawn 5 cm in 1 s and held. Replayed
/// from where each arm's tip is at the second grab, the virtual arm needs less than plain
/// guiding, as the lesson says of a drag within reach; with the logged anchors the
/// baseline's second grip started stretched, and joint 1's RMS said otherwise.
#[test]
fn a_second_grip_is_replayed_from_where_the_replayed_arm_is() {
    let mut lab = lesson_lab("guiding-virtual");
    let drag = |lab: &mut ArmLab, d: Vector2<f64>, seconds: f64, hold: f64| {
        let from = lab.tip();
        let frames = (seconds * 60.0) as u32;
        for k in 1..=frames + (hold * 60.0) as u32 {
            let s = (f64::from(k) / f64::from(frames)).min(1.0);
            hand_at_tip(lab, from + d * (s * s * (3.0 - 2.0 * s)));
        }
    };
    drag(&mut lab, Vector2::new(0.1, 0.0), 0.4, 0.0);
    lab.release();
    for _ in 0..60 {
        lab.advance(1.0 / 60.0).map_err(|_| ()).unwrap();
    }
    drag(&mut lab, Vector2::new(0.05, 0.0), 1.0, 0.5);
    let (value, baseline) = lab
        .replayed_against(
            &lessons::lesson("virtual-manipulator")
                .unwrap()
                .baseline
                .unwrap(),
        )
        .unwrap();
    // 0.21 against 0.47 N·m when this was written (0.45); with the logged anchors the
    // baseline read 3.1 N·m (0.065).
    let ratio = value / baseline;
    assert!((0.2..0.8).contains(&ratio), "{value} against {baseline}");
}

/// The other half of the lesson's answer: a sweep that pulls the arm out straight (the tip
/// drawn 0.55 m at 0.1 m/s across the base-to-tip line, ending 0.74 m from the base, past
/// the 0.7 m reach, then held 0.4 s) takes more effort on the virtual arm than on plain
/// guiding (0.238 against 0.142 N·m smoothed, 0.65 against 0.20 unsmoothed, when this was
/// written; asserted: more than 1.5 times), and the arm swings (joint 1 past 2 rad/s),
/// where plain guiding stays under 1 rad/s. An independent model found why: beyond the reach the hand cannot damp the
/// straightened arm's elbow mode, friction compensation removes its only damping, and the
/// lagged inertia compensation makes it grow (linearised at the held straight pose: 2.34 Hz,
/// growing e-fold every 0.32 s; plain guiding's 1.58 Hz mode decays); within the reach the
/// virtual arm loads the hand less.
#[test]
fn a_sweep_out_of_reach_loads_joint_1_more_on_the_virtual_arm() {
    let sweep = |preset: &str| {
        let mut lab = lesson_lab(preset);
        let q = lab.lp.plant().state().q;
        let pts = lab.arm().joint_positions(&q);
        let (base, tip) = (pts[0], pts[pts.len() - 1]);
        let d = tip - base;
        let across = Vector2::new(-d.y, d.x).normalize();
        let reach = lab.reach();
        assert!(
            (tip + across * 0.55 - base).norm() > reach,
            "the sweep ends out of reach"
        );
        let mut peak: f64 = 0.0;
        for k in 0..(0.55 / 0.1 * 60.0) as u32 + 24 {
            let s = (0.1 * f64::from(k) / 60.0).min(0.55);
            hand_at_tip(&mut lab, tip + across * s);
            peak = peak.max(lab.lp.plant().state().qd[0].abs());
        }
        let r: serde_json::Value = serde_json::from_str(&lab.lesson_result()).unwrap();
        (r, peak)
    };
    let (r, peak) = sweep("guiding-virtual");
    let (value, baseline) = (
        r["value"].as_f64().unwrap(),
        r["baseline"].as_f64().unwrap(),
    );
    assert!(value > 1.5 * baseline, "{r}");
    // The result tells the student why: the drag pulled the arm out straight.
    assert!(
        r["observation"]
            .as_str()
            .unwrap()
            .contains("pulled the arm out nearly straight"),
        "{r}"
    );
    assert!(peak > 2.0, "the light arm swings: {peak} rad/s");
    let (_, guided) = sweep("guiding");
    assert!(guided < 1.0, "plain guiding: {guided} rad/s");
}

/// The defect (issue 24): dragging the tip 400 px (1.3 m) past the 0.7 m reach under the
/// virtual manipulator, the torques chattered by ±30-60 N·m and the elbow swung ±0.5 rad. An
/// independent model (docs/arm.md) found the sway genuine, the paper's law at full stretch,
/// and its size set by a fault of the hand: the loads' 200 N cap applied to the pointer's
/// spring and damper together, so a hand pulling at the limit lost its damping. With the cap
/// on the pull alone the elbow sways ±0.2 rad, and the page says why; plain guiding settles
/// straight and says nothing.
#[test]
fn a_far_drag_sways_the_straight_virtual_arm_by_little_and_says_why() {
    for (preset, sways) in [("guiding-virtual", true), ("guiding", false)] {
        let mut lab = ArmLab::build().unwrap();
        lab.load_preset_id(preset).map_err(|_| ()).unwrap();
        let tip = lab.tip();
        let pixel = VIEW_M / 520.0;
        let (mut lo, mut hi, mut cued) = (f64::INFINITY, f64::NEG_INFINITY, 0);
        for k in 0..300 {
            let d = (f64::from(k) / 12.0).min(1.0) * (400.0 * pixel / pixel).round() * pixel;
            hand_at_tip(&mut lab, tip + Vector2::new(d, 0.0));
            if k >= 120 {
                let q2 = lab.lp.sample().q[1];
                (lo, hi) = (lo.min(q2), hi.max(q2));
                cued += usize::from(lab.cue_key() == STRAIGHT_CUE);
            }
        }
        if sways {
            assert!(
                lo > -0.3 && hi < 0.3 && hi - lo > 0.1,
                "{preset}: the elbow between {lo} and {hi} rad"
            );
            assert!(cued > 60, "{preset}: the cue shown {cued} of 180 frames");
        } else {
            assert!(hi - lo < 0.01, "{preset}: {lo}..{hi}");
            assert_eq!(cued, 0, "{preset}");
        }
    }
}
