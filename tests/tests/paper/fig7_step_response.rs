//! Fig. 7, Sec. 4.2: the step response to the 0.1 kg auxiliary weight. Coulomb compensation
//! gives 61 rad/s² and 28 rad/s (a); β = 0.5 keeps the rate and doubles the final velocity
//! (b); β = 1 gives a constant acceleration of 58 rad/s² until the A/D saturates at 66 rad/s
//! (c); α = 0.5 doubles the rate, 107 rad/s² measured (d).
//!
//! Rates of settling records (a, b) are read as θ̇(∞)/t₆₃; rates of ramps (c, d) as the
//! least-squares slope between 10 % and 90 % of the A/D range (experiments.rs). Breaks if the
//! inertia or viscous coefficient derived from Fig. 7(a) is changed, or if the 10 Hz filter
//! is removed from the velocity channel (then c and d come out at the theory's 61 and 122).

use paper_tests::{assert_abs, assert_rel, assert_within};
use power_assist::experiments as ex;
use power_assist::paper::{self, AD_VELOCITY_LIMIT_RAD_S as FS};

use crate::READING;

fn record(letter: char) -> Vec<power_assist::closed_loop::Sample> {
    ex::fig7(letter).unwrap().run().unwrap()
}

/// Fig. 7(a)'s two numbers are the calibration of J and F_b; with the D/A rounding γF̂_c to
/// its 4.9 mV grid the nominal run sits 1.2 % above them, and the quantisation band (D/A
/// offsets of ±½ LSB) holds both.
#[test]
fn coulomb_compensation_gives_61_rad_s2_and_28_rad_s() {
    let sc = ex::fig7('a').unwrap();
    let (lo, hi) = sc
        .quantisation_band(ex::first_order_initial_rate)
        .unwrap()
        .unwrap();
    assert_within(
        "61 rad/s² inside the rate's band",
        paper::FIG7A_INITIAL_RATE_RAD_S2,
        lo,
        hi,
    );
    let (lo, hi) = sc
        .quantisation_band(|s| Some(ex::final_velocity(s, 0.5)))
        .unwrap()
        .unwrap();
    assert_within(
        "28 rad/s inside the final velocity's band",
        paper::FIG7A_FINAL_VELOCITY_RAD_S,
        lo,
        hi,
    );
    let s = record('a');
    assert_rel(
        "Fig. 7(a) initial rate",
        ex::first_order_initial_rate(&s).unwrap(),
        paper::FIG7A_INITIAL_RATE_RAD_S2,
        READING,
    );
    assert_rel(
        "Fig. 7(a) final velocity",
        ex::final_velocity(&s, 0.5),
        paper::FIG7A_FINAL_VELOCITY_RAD_S,
        READING,
    );
}

#[test]
fn viscous_compensation_keeps_the_rate() {
    let rate = ex::first_order_initial_rate(&record('b')).unwrap();
    assert_rel(
        "Fig. 7(b) initial rate",
        rate,
        paper::FIG7B_INITIAL_RATE_RAD_S2,
        READING,
    );
}

/// Fig. 7(b)'s 58 rad/s is a named deviation: a linear viscous model doubles 28 to 56 exactly
/// (eq. 25), so 58 cannot come from it. Where the model settles is a quantisation accident:
/// the steady state sits on one D/A level, and levels are one D/A step (0.55 mN m) apart,
/// which at (1 − β) F_b = 1.75e-4 N m s/rad is 3.2 rad/s of final velocity. So the claim is
/// the band over D/A offsets of ±½ LSB, not one level: it holds 56 and stops below 58.
#[test]
fn viscous_compensation_doubles_final_velocity_to_56_not_58() {
    let sc = ex::fig7('b').unwrap();
    let theory = sc.theory().unwrap();
    let w = power_assist::plant::WinchParams::with_aux_weight();
    let to = w.aux_weight_torque_nm();
    assert_rel(
        "eq. (25) doubles Fig. 7(a)'s 28",
        theory.final_velocity(to),
        56.0,
        1e-9,
    );
    let (lo, hi) = sc
        .quantisation_band(|s| Some(ex::final_velocity(s, 0.5)))
        .unwrap()
        .unwrap();
    assert_within("56 rad/s inside the band", 56.0, lo, hi);
    assert!(
        hi < paper::FIG7B_FINAL_VELOCITY_RAD_S,
        "58 lies above the band: {lo}..{hi}"
    );
    // The band is one D/A level wide: 20 V / 2^12 · K̂_t K̂_a / ((1 − β) F_b), within 5 %.
    let lsb_nm = 20.0 / 4096.0 * power_assist::paper::TORQUE_CONSTANT_NM_PER_A;
    let level = lsb_nm / (0.5 * w.viscous_nm_s_per_rad);
    assert_rel("band width = one D/A level", hi - lo, level, 0.05);
    // Still "resembles" the paper: the band's top within 1 % of 58.
    assert_rel(
        "band top vs paper",
        hi,
        paper::FIG7B_FINAL_VELOCITY_RAD_S,
        0.01,
    );
}

#[test]
fn full_viscous_compensation_ramps_at_58_rad_s2_until_the_ad_saturates_at_66() {
    let s = record('c');
    let rate = ex::ramp_rate(&s, FS).unwrap();
    assert_rel("Fig. 7(c) rate", rate, paper::FIG7C_RATE_RAD_S2, READING);
    // Below the ideal 61: the filtered velocity lags by √2/ω_c, an added inertia F_b √2/ω_c.
    assert!(rate < paper::FIG7A_INITIAL_RATE_RAD_S2 - 1.0, "{rate}");
    let peak = ex::peak_velocity(&s);
    // The recorded velocity stops at the A/D limit, within one 12-bit step (0.032 rad/s).
    assert_abs(
        "Fig. 7(c) recorded limit",
        peak,
        paper::FIG7C_SATURATION_VELOCITY_RAD_S,
        0.04,
    );
    // The true velocity goes on past it: the recorder saturates, not the weight.
    assert!(s.iter().any(|x| x.omega_rad_s > FS + 5.0));
}

#[test]
fn inertia_compensation_doubles_the_rate_to_about_107() {
    let s = record('d');
    let rate = ex::ramp_rate(&s, FS).unwrap();
    assert_rel(
        "Fig. 7(d) rate",
        rate,
        paper::FIG7D_INITIAL_RATE_RAD_S2,
        READING,
    );
    // "nearly equal to the theoretical value" 122: the filter lag keeps it below.
    let th = ex::fig7('d').unwrap().theory().unwrap();
    let to = power_assist::plant::WinchParams::with_aux_weight().aux_weight_torque_nm();
    assert_rel("eq. (24) for Fig. 7(d)", th.initial_rate(to), 122.0, 1e-9);
    assert!(rate < 0.95 * th.initial_rate(to));
}
