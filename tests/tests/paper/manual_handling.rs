//! Sec. 4.5, manual handling, claim by claim. The operator is a hand model (mass carried with
//! the weight, endpoint spring and damper towards a minimum-jerk target: 0.2 m down in 1 s,
//! hold 2 s, up, hold; experiments.rs states each value and the human range it comes from).
//! The controller's Ĵ is the rig's identified inertia: the hand's mass is unknown to it, which
//! is the paper's own explanation of why α felt milder by hand. RMS forces are taken while the
//! target moves; positioning is the RMS position error while it holds still.
//!
//! Named deviation: with the mid-range hand (1 kg, 300 N/m, 20 N s/m) no α up to 1.2 rings on
//! stopping; where a hand of the stated range rings (a stiff or lightly damped grip), it is
//! the hand-spring mode, and it oscillates while moving too, which the paper did not see.

use paper_tests::{assert_abs, assert_rel, assert_within};
use power_assist::assist::Compensation;
use power_assist::detector::{HatErrors, Identified};
use power_assist::experiments::{self as ex, HandModel};
use power_assist::paper;
use power_assist::plant::WinchParams;
use power_assist::sensors::SensorParams;

fn effort(alpha: f64, beta: f64, hand: &HandModel) -> ex::Effort {
    ex::manual_handling(Compensation::new(alpha, beta, 1.0, 1.0), hand)
        .unwrap()
        .0
}

#[test]
fn the_controller_does_not_know_the_operators_hand() {
    // The defect this guards against: Ĵ taken from the plant including the hand's mass.
    let w = WinchParams {
        hand_mass_kg: 1.0,
        ..WinchParams::default()
    };
    let h = Identified::from_truth(&w, &SensorParams::default(), &HatErrors::default());
    paper_tests::assert_rel(
        "Ĵ with a hand on",
        h.inertia_kg_m2,
        WinchParams::default().inertia_kg_m2(),
        1e-15,
    );
    assert!(
        w.inertia_kg_m2() > 1.6 * h.inertia_kg_m2,
        "1 kg at 1 cm adds 1e-4 kg m²"
    );
}

#[test]
fn compensating_every_term_takes_a_smaller_force_than_gravity_only() {
    // "both acceleration/deceleration and regular velocity operations were found to be possible
    // with a smaller force if the compensation covered all the terms": model 3.09 N → 1.29 N
    // RMS, 5.66 N → 2.31 N peak.
    let hand = HandModel::default();
    let gravity = ex::manual_handling(Compensation::new(0.0, 0.0, 0.0, 1.0), &hand)
        .unwrap()
        .0;
    let all = effort(paper::HANDLING_ALPHA, paper::HANDLING_BETA, &hand);
    assert!(all.rms_n < 0.5 * gravity.rms_n, "{all:?} vs {gravity:?}");
    assert!(all.peak_n < 0.5 * gravity.peak_n, "{all:?} vs {gravity:?}");
}

#[test]
fn handling_gets_lighter_as_alpha_approaches_one() {
    // "the handling is lighter when both α and β are close to 1": the RMS force falls with
    // every step of α (model: 1.86, 1.53, 1.29, 1.22, 1.14 N with the default hand).
    let hand = HandModel::default();
    let rms: Vec<f64> = [0.5, 0.7, 0.85, 0.9, 0.95]
        .iter()
        .map(|&a| effort(a, paper::HANDLING_BETA, &hand).rms_n)
        .collect();
    assert!(rms.windows(2).all(|w| w[1] < w[0]), "{rms:?}");
}

#[test]
fn viscous_compensation_of_80_percent_stops_the_weight_better_than_100() {
    // "If positioning is performed, however, the main weight can be easily stopped, with
    // β = 0.8": the RMS position error during the holds is smaller with β = 0.8 than with 1,
    // by a few per cent only (the hand's 20 N s/m dwarfs the rig's F_b / r² = 3.5 N s/m).
    let hand = HandModel::default();
    let b08 = effort(paper::HANDLING_ALPHA, 0.8, &hand);
    let b10 = effort(paper::HANDLING_ALPHA, 1.0, &hand);
    assert!(
        b08.hold_error_rms_m < 0.97 * b10.hold_error_rms_m,
        "{b08:?} vs {b10:?}"
    );
}

/// "When the operator tried to stop the main weight, overshooting and oscillation took place"
/// at α = 0.9, while the handling was stable as the weight moved. Over the stated range of
/// hands, on a grid that starts at 0.3 (below every hand's linearised limit), the model finds
/// no hand that does both: where a hand rings on stopping it oscillates while moving from the
/// same α, at its hand-spring mode, near the linearised loop's limit with that hand. A named
/// deviation: the paper's report is reproduced for no hand of the range.
#[test]
fn oscillation_with_a_hand_is_the_hand_spring_mode_moving_or_stopping() {
    let default = ex::hand_onsets(&HandModel::default()).unwrap();
    assert_eq!(default.stop_ringing_alpha, None, "{default:?}");
    assert_eq!(default.move_ringing_alpha, None, "{default:?}");
    let mut ringing_hands = 0;
    for h in ex::hand_range() {
        let o = ex::hand_onsets(&h).unwrap();
        // Oscillation while moving starts at or below ringing on stopping.
        match (o.move_ringing_alpha, o.stop_ringing_alpha) {
            (Some(m), Some(s)) => assert!(m <= s, "{h:?}: {o:?}"),
            (None, Some(_)) => panic!("{h:?} rings on stopping only: {o:?}"),
            _ => {}
        }
        if let Some(a) = o.move_ringing_alpha {
            ringing_hands += 1;
            // The grid's start never clips an onset.
            assert!(a > ex::HANDLING_ALPHA_GRID.0, "{h:?}");
            // Within 0.1 above the linearised loop's limit with the hand (grid 0.05, plus the
            // criterion's 2 rad/s reversals needing some growth).
            let (limit, _) = ex::hand_linear_limit(&h).unwrap();
            assert_within(
                &format!("onset vs linear limit, {h:?}"),
                a,
                limit,
                limit + 0.1,
            );
        }
        let at_090 = effort(0.9, paper::HANDLING_BETA, &h);
        assert!(
            !at_090.rings_on_stopping() || at_090.rings_while_moving(),
            "Sec. 4.5's report holds for {h:?}"
        );
    }
    assert!(ringing_hands >= 3, "{ringing_hands}");
    // The stiff, light, lightly damped grip: its limit 0.556 at 3.8 Hz; at α = 0.9 it moves the
    // weight with a peak force of about 30 N against 2.2 N for the mid-range hand.
    let stiff = HandModel {
        mass_kg: 0.5,
        stiffness_n_per_m: 800.0,
        damping_n_s_per_m: 10.0,
        ..HandModel::default()
    };
    let (limit, f) = ex::hand_linear_limit(&stiff).unwrap();
    assert_abs("stiff hand's linear limit", limit, 0.556, 0.003);
    assert_rel("stiff hand's mode", f, 3.83, 0.02);
    let e = effort(0.9, paper::HANDLING_BETA, &stiff);
    assert!(e.peak_n > 10.0 * effort(0.9, paper::HANDLING_BETA, &HandModel::default()).peak_n);
}

/// Where the paper's picture does appear: a lightly damped hand just above its linear limit.
/// 1 kg, 600 N/m, 10 N s/m (inside the stated ranges, limit 0.79 at 3.2 Hz) moves the weight
/// without oscillating and rings on stopping at α = 0.8, with a peak force near the
/// mid-range hand's; at 0.9 it oscillates while moving too (peak about 24 N).
#[test]
fn a_lightly_damped_hand_rings_only_on_stopping_just_above_its_limit() {
    let hand = HandModel {
        mass_kg: 1.0,
        stiffness_n_per_m: 600.0,
        damping_n_s_per_m: 10.0,
        ..HandModel::default()
    };
    let (limit, _) = ex::hand_linear_limit(&hand).unwrap();
    assert_abs("linear limit", limit, 0.791, 0.003);
    let e = effort(0.8, paper::HANDLING_BETA, &hand);
    assert!(e.rings_on_stopping() && !e.rings_while_moving(), "{e:?}");
    assert!(e.peak_n < 5.0, "{e:?}");
    let e = effort(0.9, paper::HANDLING_BETA, &hand);
    assert!(e.rings_while_moving() && e.peak_n > 15.0, "{e:?}");
}
