//! Sec. 4.5, manual handling, claim by claim. The operator is a hand model (mass carried with
//! the weight, endpoint spring and damper towards a minimum-jerk target: 0.2 m down in 1 s,
//! hold 2 s, up, hold; experiments.rs states each value and the human range it comes from).
//! The controller's Ĵ is the rig's identified inertia: the hand's mass is unknown to it, which
//! is the paper's own explanation of why α felt milder by hand. RMS forces are taken while the
//! target moves; positioning is the RMS position error while it holds still.
//!
//! Named deviation: with the mid-range hand (1 kg, 300 N/m, 20 N s/m) no α up to 1.2 rings on
//! stopping; ringing at α = 0.9 needs a stiff, lightly damped grip within the stated range.

use paper_tests::assert_within;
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

#[test]
fn ringing_on_stopping_depends_on_the_hand() {
    // "When the operator tried to stop the main weight, overshooting and oscillation took
    // place" at α = 0.9. The mid-range hand never rings up to α = 1.2 (named deviation); over
    // the stated range of hands the onset spans the paper's 0.9: a stiff, lightly damped grip
    // rings below it, heavy or well-damped hands do not ring at all.
    let default = ex::stop_ringing_alpha(&HandModel::default()).unwrap();
    assert_eq!(default, None, "the mid-range hand rings at {default:?}");
    let onsets: Vec<Option<f64>> = ex::hand_range()
        .iter()
        .map(|h| ex::stop_ringing_alpha(h).unwrap())
        .collect();
    let rung: Vec<f64> = onsets.iter().flatten().copied().collect();
    let lowest = rung.iter().copied().fold(f64::INFINITY, f64::min);
    assert_within("lowest onset over the range", lowest, 0.8, 0.9);
    assert!(onsets.iter().any(Option::is_none), "{onsets:?}");
    // The stiff, lightly damped light hand (0.5 kg, 800 N/m, 10 N s/m) rings by α = 0.9.
    let stiff = HandModel {
        mass_kg: 0.5,
        stiffness_n_per_m: 800.0,
        damping_n_s_per_m: 10.0,
        ..HandModel::default()
    };
    assert!(effort(0.9, paper::HANDLING_BETA, &stiff).rings_on_stopping());
    assert!(!effort(0.9, paper::HANDLING_BETA, &HandModel::default()).rings_on_stopping());
}
