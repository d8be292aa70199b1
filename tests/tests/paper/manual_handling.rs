//! Sec. 4.5: "both acceleration/deceleration and regular velocity operations were found to be
//! possible with a smaller force if the compensation covered all the terms"; stable handling
//! "up to α = 0.85"; at α = 0.9 "overshooting and oscillation took place" on stopping.
//! The operator is a hand model (1 kg, 300 N/m, 20 N s/m, mid-range human values) moving the
//! weight 0.2 m down and up in 1 s moves. Breaks if a compensation term acts with the wrong
//! sign or the hand coupling is lost.

use power_assist::experiments::{self as ex, HandModel};

fn effort(id: &str) -> ex::Effort {
    let (_, _, gains) = ex::handling_cases()
        .into_iter()
        .find(|c| c.0 == id)
        .unwrap();
    ex::manual_handling(gains, &HandModel::default()).unwrap().0
}

#[test]
fn every_term_compensated_takes_the_smallest_force() {
    let gravity = effort("gravity");
    let coulomb = effort("coulomb");
    let viscous = effort("viscous");
    let all = effort("inertia");
    // Each added term lowers the RMS effort by at least 5 % (peak: Coulomb and inertia).
    assert!(
        coulomb.rms_n < 0.95 * gravity.rms_n,
        "{coulomb:?} vs {gravity:?}"
    );
    assert!(coulomb.peak_n < 0.95 * gravity.peak_n);
    assert!(viscous.peak_n < 0.95 * coulomb.peak_n);
    assert!(all.rms_n < 0.5 * viscous.rms_n, "{all:?} vs {viscous:?}");
    assert!(all.peak_n < 0.5 * viscous.peak_n);
}

#[test]
fn alpha_0_9_oscillates_where_0_85_is_stable() {
    let stable = effort("inertia");
    let hunting = effort("alpha090");
    assert!(
        hunting.peak_n > 3.0 * stable.peak_n,
        "{hunting:?} vs {stable:?}"
    );
    // Stable handling follows the hand's target within 1 cm.
    assert!(stable.max_tracking_error_m < 0.01);
}
