//! Fig. 9, Sec. 4.4: overshoot grows as α → 1 and hunting sets in at "α = 0.9-0.95" with a
//! frequency of "0.7-1.3 Hz", whatever β.
//!
//! Two onsets, each with its stated criterion (experiments.rs): visible ringing (at least 4
//! velocity reversals larger than 2 rad/s in the 8 s record), which is what the paper's records
//! show, and sustained instability (an oscillation over 1 rad/s that does not decay). Both are
//! found by a scan of α on a 0.02 grid, refined to 0.001. The model rings inside the paper's
//! 0.9-0.95 at β = 0 and 0.5 with exact hats; sustained instability cannot start below
//! α = J/Ĵ = 1 (small-gain), so it lies near 1.05. The ringing frequency at β = 0 is the filter
//! mode's 1.5 Hz, above the paper's 0.7-1.3 Hz with the assumed 1 ms differentiator: a named
//! deviation. Breaks if the filter lag, the criteria or the scan change.

use paper_tests::{assert_rel, assert_within};
use power_assist::closed_loop::LoopParams;
use power_assist::detector::HatErrors;
use power_assist::experiments::{self as ex, Protocol};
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
    // Near 1.5 Hz for β = 0 (the filter mode, docs/modelling.md), ±20 %.
    assert_rel(
        "filter mode frequency at α = 0.92",
        z92.frequency_hz,
        1.5,
        0.2,
    );
}

fn sweep(protocol: Protocol, beta: f64, base: &LoopParams) -> ex::Onsets {
    ex::alpha_sweep(protocol, beta, base).unwrap()
}

#[test]
fn visible_ringing_starts_inside_the_papers_range() {
    let (lo, hi) = paper::HUNTING_ALPHA_RANGE;
    for beta in [0.0, 0.5] {
        let ringing = sweep(Protocol::Step, beta, &LoopParams::default())
            .ringing
            .expect("rings by α = 1.2");
        // The model's own values: 0.920 (β = 0) and 0.949 (β = 0.5), each to the sweep's 0.001.
        assert_within(&format!("ringing onset, β = {beta}"), ringing.alpha, lo, hi);
    }
}

#[test]
fn ringing_frequency_is_the_filter_mode_above_the_papers_range_at_beta_0() {
    // Named deviation: Fig. 9 (β = 0) rang at 0.7-1.3 Hz; the model rings at the filter mode's
    // 1.51 Hz with the assumed 1 ms differentiator (a slower differentiator would lower it).
    let base = LoopParams::default();
    let r0 = sweep(Protocol::Step, 0.0, &base).ringing.unwrap();
    let w = WinchParams::with_aux_weight();
    let m0 = theory::dominant_mode(
        &w,
        &SensorParams::default(),
        r0.alpha,
        0.0,
        &LinearMismatch::default(),
    );
    // Reversal spacing against the linear mode's damped frequency: within 5 % (half a period
    // of reading resolution over 4-6 reversals).
    assert_rel(
        "ringing frequency vs linear filter mode",
        r0.frequency_hz,
        m0.frequency_hz,
        0.05,
    );
    assert!(
        r0.frequency_hz > paper::HUNTING_FREQUENCY_RANGE_HZ.1,
        "the deviation is real"
    );
    // At β = 0.5 the mode is slower, 1.5·√(1−β) ≈ 1.06 Hz: the claim the old test only wrote.
    let r5 = sweep(Protocol::Step, 0.5, &base).ringing.unwrap();
    assert!(
        r5.frequency_hz < 0.8 * r0.frequency_hz,
        "{} vs {}",
        r5.frequency_hz,
        r0.frequency_hz
    );
    assert_rel(
        "β = 0.5 ringing vs 1.5·√(1−β) Hz",
        r5.frequency_hz,
        1.5 * 0.5f64.sqrt(),
        0.1,
    );
}

/// Named deviation: the paper's limit is 0.9-0.95; sustained instability starts near 1.05.
#[test]
fn sustained_instability_with_exact_hats_lies_just_above_alpha_one() {
    let w = WinchParams::with_aux_weight();
    for beta in [0.0, 0.5] {
        let onset = sweep(Protocol::Step, beta, &LoopParams::default())
            .hunting
            .expect("hunts by α = 1.2");
        assert_within(
            &format!("sustained onset, β = {beta}"),
            onset.alpha,
            1.0,
            1.08,
        );
        assert!(
            onset.alpha > paper::HUNTING_ALPHA_RANGE.1,
            "the deviation is real"
        );
        // The linear loop's limit (1.026, 1.038) agrees within 0.03 in α: the simulated sweep
        // adds sampling, quantisation and the stick-slip of the weight.
        let (lin, _) = theory::stability_limit(
            &w,
            &SensorParams::default(),
            beta,
            &LinearMismatch::default(),
        )
        .unwrap();
        assert!(
            (onset.alpha - lin).abs() < 0.03,
            "β = {beta}: {} vs {lin}",
            onset.alpha
        );
    }
}

#[test]
fn ringing_comes_before_sustained_instability() {
    let o = sweep(Protocol::Step, 0.0, &LoopParams::default());
    assert!(o.ringing.unwrap().alpha < o.hunting.unwrap().alpha - 0.05);
}

#[test]
fn an_inertia_identified_with_the_auxiliary_weight_lowers_the_damping_tests_limit() {
    // Physical where it applies: Ĵ identified with the 0.1 kg hanging (the step tests), used in
    // the damping tests without it, 6.6 % high.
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
    let exact = sweep(Protocol::Damping, 0.0, &LoopParams::default());
    let high = sweep(Protocol::Damping, 0.0, &base);
    let (e, h) = (exact.hunting.unwrap(), high.hunting.unwrap());
    assert!(h.alpha < e.alpha - 0.03, "{h:?} vs {e:?}");
    // Small-gain bound: never below J/Ĵ = 0.938.
    assert!(h.alpha >= 1.0 / (1.0 + jerr) - 0.01);
    // Ringing with the mismatch: 0.964, just above the paper's range.
    assert_within(
        "damping ringing onset, Ĵ high",
        high.ringing.unwrap().alpha,
        0.93,
        0.98,
    );
}

#[test]
fn reversals_count_turning_points_beyond_the_hysteresis() {
    use power_assist::closed_loop::Sample;
    // A 1 Hz sine of 5 rad/s amplitude over 3 s: 6 turning points, each a 10 rad/s swing.
    let s: Vec<Sample> = (0..3000)
        .map(|k| {
            let t = k as f64 * 1e-3;
            Sample {
                t_s: t,
                omega_meas_rad_s: 5.0 * (std::f64::consts::TAU * t).sin(),
                ..Sample::default()
            }
        })
        .collect();
    let r = ex::reversals(&s, 2.0);
    assert_eq!(r.len(), 6, "{r:?}");
    assert_rel("reversal frequency", ex::reversal_frequency(&r), 1.0, 1e-3);
    assert!(
        ex::reversals(&s, 11.0).is_empty(),
        "swings of 10 rad/s do not pass 11"
    );
}
