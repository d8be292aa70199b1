//! Fig. 8, Sec. 4.3-4.4: damping from 60 rad/s without manual force. Viscous compensation
//! slows the decay (b); adding inertia compensation restores it "at a level equivalent to
//! that in Fig. 8(a)" (c), as eq. (26) predicts; with β = 1 the weight "continues to fall at
//! the initial speed", for α from 0 to 0.8. The paper gives no time constants; the claims are
//! ratios, and the theory column is eq. (26)'s (1−α)J/((1−β)F_b).

use paper_tests::{assert_abs, assert_rel};
use power_assist::experiments as ex;
use power_assist::paper;

fn tau(letter: char) -> (f64, f64) {
    let sc = ex::fig8(letter).unwrap();
    let s = sc.run().unwrap();
    (
        ex::decay_time_constant(&s).unwrap(),
        sc.theory().unwrap().time_constant_s(),
    )
}

#[test]
fn coulomb_compensation_decays_with_the_plants_time_constant() {
    let (model, theory) = tau('a');
    // β = 0, α = 0: no filtered signal in the loop, so eq. (26) holds to the 1/e reading, up to
    // the D/A's rounding of γF̂_c: eq. (26)'s τ lies inside the quantisation band ...
    let (lo, hi) = ex::fig8('a')
        .unwrap()
        .quantisation_band(ex::decay_time_constant)
        .unwrap()
        .unwrap();
    paper_tests::assert_within("eq. (26) τ inside the D/A band", theory, lo, hi);
    // ... and the nominal run within 2 % of it (1 % reading, 1 % from γF̂_c's 0.22 LSB rounding).
    assert_rel("Fig. 8(a) time constant", model, theory, 0.02);
}

#[test]
fn viscous_compensation_slows_the_decay_twofold() {
    let (a, _) = tau('a');
    let (b, theory_b) = tau('b');
    // Eq. (26): halving (1−β)F_b doubles τ; the filter lag on β adds about 3 %.
    assert_rel("τ(8b)/τ(8a)", b / a, 2.0, 0.05);
    assert_rel("Fig. 8(b) vs eq. (26)", b, theory_b, 0.05);
}

#[test]
fn inertia_compensation_restores_the_decay_of_fig_8a() {
    let (a, _) = tau('a');
    let (c, _) = tau('c');
    // "at a level equivalent to that in Fig. 8(a)": within 10 % (the filter lag on α and β).
    assert_rel("τ(8c)/τ(8a)", c / a, 1.0, 0.10);
}

#[test]
fn full_viscous_compensation_keeps_falling_at_60_rad_s() {
    for alpha in [0.0, 0.4, paper::FIG8_BETA1_ALPHA_MAX] {
        let s = ex::fig8_beta1(alpha).run().unwrap();
        let dv = ex::velocity_change(&s).unwrap();
        // "Does not change": within a line width of the paper's record (the reading
        // tolerance, 5 % of 60 rad/s). The D/A's rounding of the held torque leaves a drift
        // that depends on the offset: the report's band over offsets is about −1.2..2.3 rad/s.
        assert_abs(
            &format!("β = 1 velocity change, α = {alpha}"),
            dv,
            paper::FIG8_BETA1_VELOCITY_CHANGE_RAD_S,
            crate::READING * paper::FIG8_INITIAL_VELOCITY_RAD_S,
        );
        // "The angular velocity does not oscillate": no swing beyond 1 rad/s.
        let (lo, hi) = s.iter().fold((f64::MAX, f64::MIN), |(l, h), x| {
            (l.min(x.omega_meas_rad_s), h.max(x.omega_meas_rad_s))
        });
        assert!(hi - lo < 1.0, "α = {alpha}: swing {lo}..{hi}");
    }
}
