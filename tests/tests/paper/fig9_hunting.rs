//! Fig. 9, Sec. 4.4: overshoot grows as α → 1 and hunting sets in at "α = 0.9-0.95" with a
//! frequency of "0.7-1.3 Hz", whatever β.
//!
//! Each 8 s record is classified (experiments/sweep.rs): it settles, rings (at least 4 velocity
//! reversals larger than 2 rad/s, what the paper's records show), sticks (the weight stops and
//! static friction holds it) or hunts (an oscillation over 1 rad/s that decays by less than
//! 20 % per 2 s). The sweep classifies a 0.02 grid and a 0.002 grid around the linear limit and
//! bisects every change to 0.001, so that the bands near the limit are not skipped. The model
//! rings inside the paper's 0.9-0.95 at β = 0 and 0.5 with exact hats; it hunts from just below
//! the linear limit (1.021 at β = 0, limit 1.026), sticks above it (1.028-1.050), and hunts
//! again from 1.052. The ringing frequency at β = 0 is the filter mode's 1.5 Hz, above the
//! paper's 0.7-1.3 Hz with the assumed 1 ms differentiator: a named deviation. Breaks if the
//! filter lag, the criteria or the scan change.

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

/// The report's sweep: the coarse grid, the dense grid around the linear limit, every change
/// of regime bisected; on two threads (the result does not depend on the count).
fn sweep(protocol: Protocol, beta: f64, base: &LoopParams) -> ex::Onsets {
    let w = if protocol == Protocol::Step {
        WinchParams::with_aux_weight()
    } else {
        WinchParams::default()
    };
    let mismatch = LinearMismatch {
        inertia: base.hat_errors.inertia,
        ..LinearMismatch::default()
    };
    let limit = theory::stability_limit(&w, &base.sensors, beta, &mismatch).map(|l| l.0);
    ex::alpha_sweep(protocol, beta, base, limit, 2).unwrap()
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

/// Named deviation: the paper's limit is 0.9-0.95; sustained oscillation starts just above 1.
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
        // The linear loop's limit (1.026, 1.038): the criterion is met from within 0.01 below
        // it, where the filter mode decays by less than 20 % per 2 s.
        let (lin, _) = theory::stability_limit(
            &w,
            &SensorParams::default(),
            beta,
            &LinearMismatch::default(),
        )
        .unwrap();
        assert_within(
            &format!("onset vs limit, β = {beta}"),
            onset.alpha,
            lin - 0.01,
            lin,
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

/// The linear limit for the step protocol at β (exact hats).
fn step_limit(beta: f64) -> (f64, f64) {
    theory::stability_limit(
        &WinchParams::with_aux_weight(),
        &SensorParams::default(),
        beta,
        &LinearMismatch::default(),
    )
    .unwrap()
}

/// The step record at α, β (γ = δ = 1), 8 s.
fn step_record(alpha: f64, beta: f64) -> Vec<power_assist::closed_loop::Sample> {
    let sc = ex::Scenario::variable(
        "t",
        "t",
        Protocol::Step,
        power_assist::assist::Compensation::new(alpha, beta, 1.0, 1.0),
        ex::SWEEP_RUN_S,
    );
    sc.run().unwrap()
}

/// The sweep's bands agree with a classification of α the scan never ran: the odd thousandths
/// around the linear limit, between the points of its 0.002 grid.
#[test]
fn the_sweeps_bands_agree_with_a_dense_scan_of_their_own() {
    for beta in [0.0, 0.5] {
        let o = sweep(Protocol::Step, beta, &LoopParams::default());
        let (lin, _) = step_limit(beta);
        let alphas: Vec<f64> = (0..45)
            .map(|k| ((lin - 0.045) * 500.0).floor() / 500.0 + 0.001 + 0.002 * k as f64)
            .collect();
        let regimes = power_assist::parallel::map(&alphas, 2, |&a| {
            ex::regime(&step_record(a, beta), Protocol::Step).0
        });
        let mut checked = 0;
        for (&a, r) in alphas.iter().zip(regimes) {
            // Inside a band (not in the 0.001 gap between two): its regime.
            if let Some(b) = o
                .bands
                .iter()
                .find(|b| b.from_alpha <= a && a <= b.to_alpha)
            {
                assert_eq!(b.regime, r, "β = {beta}, α = {a}: {:?}", o.bands);
                checked += 1;
            }
        }
        assert!(checked >= 40, "β = {beta}: {checked}");
    }
}

/// Around the linear limit the step record hunts, then sticks, then hunts again: the first
/// hunting band lies at the limit with its frequency; the stick band after it is wider than
/// the first hunting band; the second hunting band is slower.
#[test]
fn hunting_then_sticking_then_hunting_again_around_the_linear_limit() {
    for beta in [0.0, 0.5] {
        let o = sweep(Protocol::Step, beta, &LoopParams::default());
        let (lin, f_lin) = step_limit(beta);
        let h = o.hunting.unwrap();
        let band = o
            .bands
            .iter()
            .find(|b| b.regime == ex::Regime::Hunts)
            .unwrap();
        let (s0, s1) = o.stick_band.expect("a stick band");
        let again = o.hunting_again.expect("hunts again");
        assert!(
            band.to_alpha < s0 && s1 < again.alpha,
            "β = {beta}: {:?}",
            o.bands
        );
        assert!(
            s1 - s0 > band.to_alpha - band.from_alpha,
            "β = {beta}: {:?}",
            o.bands
        );
        assert!(
            again.frequency_hz < h.frequency_hz,
            "β = {beta}: {again:?} vs {h:?}"
        );
        if beta == 0.0 {
            // At β = 0 the stick band lies above the limit (1.028 vs 1.026); at β = 0.5 it
            // starts just below it (1.035 vs 1.038), where the swing is already large.
            assert!(s0 > lin, "sticks above the limit {lin}: {s0}");
            // At β = 0 the first band's oscillation is the linear loop's crossing mode.
            assert_rel(
                "first hunting band vs linear mode",
                h.frequency_hz,
                f_lin,
                0.02,
            );
        }
    }
}

/// Why the weight sticks (β = 0): at α = 1.030 it never moves up; it slows from about 56 rad/s
/// to a stop, the 10 Hz-filtered velocity undershoots past the 0.1 rad/s rest band, so the
/// Coulomb compensation turns to point upwards, and at rest it cancels the auxiliary weight's
/// pull, leaving less than static friction. With the direction held "lowering" at rest (what
/// a direction from the unfiltered velocity would do here) the weight would break away.
#[test]
fn a_stuck_weight_is_held_by_its_coulomb_compensation_turned_upwards() {
    let s = step_record(1.030, 0.0);
    assert!(ex::sticks(&s));
    let min_true = s.iter().map(|x| x.omega_rad_s).fold(f64::MAX, f64::min);
    let min_filtered = s
        .iter()
        .map(|x| x.omega_filtered_rad_s)
        .fold(f64::MAX, f64::min);
    assert!(min_true > -0.01, "the weight went up: {min_true}");
    assert!(
        min_filtered < -0.1,
        "the filtered velocity stayed in the rest band: {min_filtered}"
    );
    let end = s.last().unwrap();
    assert_eq!(end.direction, -1.0);
    // At rest the net torque on the weight is the auxiliary weight's pull less the D/A's
    // Coulomb level, and the gravity offset cancels gravity: below static friction.
    let w = WinchParams::with_aux_weight();
    let net = end.manual_torque_nm + end.motor_torque_nm - w.gravity_torque_nm();
    assert!(net.abs() < w.coulomb_static_nm, "{net}");
    // The Coulomb term pointing down instead (+F̂_c) would leave about 2 m g r > static.
    assert!(
        net + 2.0 * w.coulomb_dynamic_nm > w.coulomb_static_nm,
        "{net}"
    );
}

/// The ringing onset under other criteria (`ringing_sensitivity`): the model's own values
/// 0.856 (4 reversals over 1 rad/s), 0.922 (over 2, the report's) and 0.933 (over 3); a larger
/// swing or more reversals never lowers the onset.
#[test]
fn the_ringing_criterion_decides_the_digit() {
    let sens = power_assist::report::ringing_sensitivity(2).unwrap();
    let at = |swing: f64, n: usize| {
        sens.iter()
            .find(|e| e.swing_rad_s == swing && e.reversals == n)
            .and_then(|e| e.alpha)
            .unwrap()
    };
    let report = sweep(Protocol::Step, 0.0, &LoopParams::default())
        .ringing
        .unwrap();
    assert_eq!(at(2.0, 4), report.alpha);
    for (swing, alpha) in [(1.0, 0.856), (2.0, 0.922), (3.0, 0.933)] {
        paper_tests::assert_abs(
            &format!("4 reversals over {swing}"),
            at(swing, 4),
            alpha,
            0.0015,
        );
    }
    for n in [3, 4, 5] {
        assert!(
            at(1.0, n) <= at(2.0, n) && at(2.0, n) <= at(3.0, n),
            "{sens:?}"
        );
    }
    for swing in [1.0, 2.0, 3.0] {
        assert!(
            at(swing, 3) <= at(swing, 4) && at(swing, 4) <= at(swing, 5),
            "{sens:?}"
        );
    }
}

/// The nine criteria share their runs (`ringing_onsets_by`, issue 26): each onset is the one
/// its own scan and bisection find, criterion by criterion (three of them here, at both ends
/// and in the middle of the ranges).
#[test]
fn criteria_that_share_their_runs_find_each_onset_as_alone() {
    let base = LoopParams::default();
    let criteria = [(1.0, 3), (2.0, 4), (3.0, 5)];
    let together = ex::ringing_onsets_by(Protocol::Step, 0.0, &base, &criteria, 2).unwrap();
    for (&(swing, n), shared) in criteria.iter().zip(together) {
        let alone = ex::ringing_onset_by(Protocol::Step, 0.0, &base, swing, n).unwrap();
        assert_eq!(shared, alone, "{n} reversals over {swing} rad/s");
        assert!(alone.is_some());
    }
}

/// At β = 0.5 the ringing onset is not sharp: 0.943-0.947 ring, 0.948 does not, 0.949 rings
/// again. What decides the count is the D/A level the weight settles on: the ringing records
/// end on the upper of Fig. 7(b)'s two equilibria, 1.6 rad/s above the others.
#[test]
fn at_beta_05_the_dac_level_the_weight_settles_on_decides_the_ringing() {
    let runs: Vec<(f64, bool, f64)> = [0.942, 0.945, 0.948, 0.950]
        .iter()
        .map(|&a| {
            let s = step_record(a, 0.5);
            (a, ex::ringing(&s).is_some(), ex::final_velocity(&s, 0.5))
        })
        .collect();
    let rings: Vec<bool> = runs.iter().map(|r| r.1).collect();
    assert_eq!(rings, [false, true, false, true], "{runs:?}");
    let lsb_nm = 20.0 / 4096.0 * paper::TORQUE_CONSTANT_NM_PER_A;
    let level = lsb_nm / (0.5 * WinchParams::default().viscous_nm_s_per_rad);
    for r in &runs {
        let quiet = runs.iter().find(|q| !q.1).unwrap();
        let expected = if r.1 { 0.5 * level } else { 0.0 };
        paper_tests::assert_abs(&format!("α = {}", r.0), r.2 - quiet.2, expected, 0.2);
    }
}

/// The page's note on the ringing criterion (`#ringing-criterion`, its text in each language's
/// catalog, web/i18n/*.json) quotes the model's own onsets for swings of 1, 2 and 3 rad/s: a
/// change of the model shows here.
#[test]
fn the_pages_ringing_criterion_note_quotes_the_model() {
    let catalogs = [
        ("en", include_str!("../../../web/i18n/en.json")),
        ("ja", include_str!("../../../web/i18n/ja.json")),
    ];
    let sens = power_assist::report::ringing_sensitivity(2).unwrap();
    for swing in [1.0, 2.0, 3.0] {
        let alpha = sens
            .iter()
            .find(|e| e.swing_rad_s == swing && e.reversals == ex::RINGING_MIN_REVERSALS)
            .and_then(|e| e.alpha)
            .unwrap();
        // As the JSON file writes it: the attribute's quotes escaped.
        let quoted = format!("<span data-swing=\\\"{swing}\\\">{alpha:.3}</span>");
        for (lang, catalog) in catalogs {
            assert!(
                catalog.contains(&quoted),
                "web/i18n/{lang}.json's page.ringing-criterion should say {quoted}"
            );
        }
    }
}

/// The report's band rows as the model's own values, to the sweep's resolution (0.001):
/// β = 0 hunts from 1.021, sticks 1.028-1.050, hunts again from 1.052; β = 0.5 hunts from
/// 1.030, sticks 1.035-1.044, hunts again from 1.045. A change of the chain shows here.
#[test]
fn the_reported_bands_are_the_models_own_values() {
    let tol = ex::SWEEP_RESOLUTION + 1e-9;
    for (beta, hunt, stick, again) in [
        (0.0, 1.021, (1.028, 1.050), 1.052),
        (0.5, 1.030, (1.035, 1.044), 1.045),
    ] {
        let o = sweep(Protocol::Step, beta, &LoopParams::default());
        let what = |s: &str| format!("{s}, β = {beta}");
        paper_tests::assert_abs(&what("hunting"), o.hunting.unwrap().alpha, hunt, tol);
        let (s0, s1) = o.stick_band.unwrap();
        paper_tests::assert_abs(&what("stick from"), s0, stick.0, tol);
        paper_tests::assert_abs(&what("stick to"), s1, stick.1, tol);
        paper_tests::assert_abs(
            &what("hunting again"),
            o.hunting_again.unwrap().alpha,
            again,
            tol,
        );
    }
}
