//! Fig. 9, Sec. 4.4: overshoot grows as α → 1 and hunting sets in at "α = 0.9-0.95" with a
//! frequency of "0.7-1.3 Hz", whatever β.
//!
//! The model reproduces the mechanism (the 10 Hz filter's lag on the inertia compensation
//! makes a lightly damped mode near 1.5·√(1−β) Hz) but, with exact hats, not the limit:
//! lags and saturations of gain ≤ 1 cannot destabilise below α = J/Ĵ = 1, so the sweep finds
//! about 1.02. These tests assert the model's own values, name the deviation, and show that
//! the documented mismatch Ĵ > J (identified with the auxiliary weight on) lowers the limit.

use paper_tests::{assert_rel, assert_within};
use power_assist::closed_loop::LoopParams;
use power_assist::detector::HatErrors;
use power_assist::experiments as ex;
use power_assist::paper;
use power_assist::plant::WinchParams;
use power_assist::sensors::SensorParams;
use power_assist::theory::{self, LinearMismatch};

#[test]
fn overshoot_grows_as_alpha_approaches_one() {
    let a = ex::fig9('a').unwrap().run().unwrap();
    let c = ex::fig9('c').unwrap().run().unwrap();
    let (oa, oc) = (ex::overshoot(&a), ex::overshoot(&c));
    // "a very large overshoot" at α = 0.85: the model overshoots by a quarter.
    assert_within("Fig. 9(a) overshoot", oa, 0.15, 0.40);
    assert!(oc > oa + 0.1, "α = 0.92 overshoots more: {oc} vs {oa}");
    // Damping records swing below zero after release, more at 0.92.
    let b = ex::undershoot(&ex::fig9('b').unwrap().run().unwrap());
    let d = ex::undershoot(&ex::fig9('d').unwrap().run().unwrap());
    assert!(b > 1.0 && d > b, "{b} {d}");
}

#[test]
fn the_filter_mode_loses_damping_as_alpha_rises() {
    let w = WinchParams::with_aux_weight();
    let s = SensorParams::default();
    let m = LinearMismatch::default();
    let z85 = theory::dominant_mode(&w, &s, 0.85, 0.0, &m);
    let z92 = theory::dominant_mode(&w, &s, 0.92, 0.0, &m);
    assert!(z92.damping_ratio < z85.damping_ratio);
    // Near 1.5 Hz for β = 0 (shared/MODEL-NOTES.md), ±20 %.
    assert_rel(
        "filter mode frequency at α = 0.92",
        z92.frequency_hz,
        1.5,
        0.2,
    );
}

/// Named deviation: the paper's hunting limit is 0.9-0.95; the model's is about 1.02.
#[test]
fn hunting_onset_with_exact_hats_lies_just_above_alpha_one() {
    let base = LoopParams::default();
    let onset = ex::hunting_onset(0.0, &base)
        .unwrap()
        .expect("hunts by α = 1.2");
    assert_within("model hunting onset, β = 0", onset.alpha, 1.0, 1.05);
    assert!(
        onset.alpha > paper::HUNTING_ALPHA_RANGE.1,
        "the deviation is real"
    );
    // The simulated sweep and the linear loop agree within 0.02 in α.
    let w = WinchParams::with_aux_weight();
    let (lin, lin_f) = theory::stability_limit(
        &w,
        &SensorParams::default(),
        0.0,
        &LinearMismatch::default(),
    )
    .unwrap();
    assert!((onset.alpha - lin).abs() < 0.02, "{} vs {lin}", onset.alpha);
    // Frequency: the model's 1.5 Hz, within 10 % of the linear mode; the paper saw 0.7-1.3 Hz.
    assert_rel(
        "hunting frequency vs linear mode",
        onset.frequency_hz,
        lin_f,
        0.10,
    );
    assert!(onset.frequency_hz > paper::HUNTING_FREQUENCY_RANGE_HZ.1);
}

#[test]
fn hunting_cannot_be_avoided_by_beta() {
    // "This oscillation could not be avoided regardless of the value of β."
    let onset = ex::hunting_onset(0.5, &LoopParams::default())
        .unwrap()
        .expect("hunts");
    assert_within("model hunting onset, β = 0.5", onset.alpha, 1.0, 1.08);
    let w = WinchParams::with_aux_weight();
    let (_, lin_f) = theory::stability_limit(
        &w,
        &SensorParams::default(),
        0.5,
        &LinearMismatch::default(),
    )
    .unwrap();
    // Lower than at β = 0 (1.5·√(1−β)), within 15 % of the linear mode.
    assert_rel(
        "hunting frequency, β = 0.5",
        onset.frequency_hz,
        lin_f,
        0.15,
    );
}

#[test]
fn an_inertia_identified_too_high_lowers_the_limit_towards_the_paper() {
    let with_aux = WinchParams::with_aux_weight().inertia_kg_m2();
    let without = WinchParams::default().inertia_kg_m2();
    let jerr = with_aux / without - 1.0;
    let base = LoopParams {
        hat_errors: HatErrors {
            inertia: jerr,
            ..HatErrors::default()
        },
        ..LoopParams::default()
    };
    let exact = ex::hunting_onset(0.0, &LoopParams::default())
        .unwrap()
        .unwrap();
    let high = ex::hunting_onset(0.0, &base).unwrap().unwrap();
    assert!(high.alpha < exact.alpha - 0.02);
    // Small-gain bound: never below J/Ĵ.
    assert!(high.alpha >= 1.0 / (1.0 + jerr) - 0.01);
}
