//! Sec. 4.2: "When only gravity is compensated (α = β = γ = 0, δ = 1), the auxiliary weight is
//! balanced by the Coulomb friction": the weight does not move at all. Breaks if static
//! friction is smoothed (tanh) or handled without stick logic, which creeps.

use paper_tests::assert_abs;
use power_assist::{experiments as ex, paper};

#[test]
fn the_weight_does_not_move_at_all() {
    let sc = ex::gravity_only();
    let s = sc.run().unwrap();
    let theta0 = s[0].theta_rad;
    let drift = s
        .iter()
        .map(|x| (x.theta_rad - theta0).abs())
        .fold(0.0, f64::max);
    // Exactly still: static friction holds, no numerical creep (one ulp of slack).
    assert!(drift <= 1e-12, "the weight crept {drift} rad");
    assert_abs(
        "gravity-only final velocity",
        ex::final_velocity(&s, 0.5),
        paper::GRAVITY_ONLY_FINAL_VELOCITY_RAD_S,
        1e-12,
    );
}

#[test]
fn coulomb_compensation_is_what_starts_the_weight() {
    // Fig. 7(a) differs from gravity-only by γ = 1 alone, and it moves.
    let s = ex::fig7('a').unwrap().run().unwrap();
    assert!(ex::final_velocity(&s, 0.5) > 20.0);
}
