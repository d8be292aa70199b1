//! Fig. 7, Sec. 4.2: the step response to the 0.1 kg auxiliary weight. Coulomb compensation
//! gives 61 rad/s² and 28 rad/s (a); β = 0.5 keeps the rate and doubles the final velocity
//! (b); β = 1 gives a constant acceleration of 58 rad/s² until the A/D saturates at 66 rad/s
//! (c); α = 0.5 doubles the rate, 107 rad/s² measured (d).
//!
//! Rates of settling records (a, b) are read as θ̇(∞)/t₆₃; rates of ramps (c, d) as the
//! least-squares slope between 10 % and 90 % of the A/D range (experiments.rs). J and F_b are
//! calibrated so that the model's own Fig. 7(a) record, through its D/A, reads 61 and 28
//! (power_assist::calibration); every band is taken with the calibration redone at each D/A
//! offset. Breaks if the calibration is changed, or if the 10 Hz filter is removed from the
//! velocity channel (then c and d come out at the theory's 2 × 7(a)).

use paper_tests::{assert_abs, assert_rel, assert_within};
use power_assist::experiments as ex;
use power_assist::paper::{self, AD_VELOCITY_LIMIT_RAD_S as FS};

use crate::READING;

fn record(letter: char) -> Vec<power_assist::closed_loop::Sample> {
    ex::fig7(letter).unwrap().run().unwrap()
}

/// Fig. 7(a)'s two numbers are the calibration of J and F_b, solved through the model's own
/// D/A: the nominal run reads them to the record's resolution, and so does the run at every
/// D/A offset of the band, each calibrated through its own converter. The closed forms
/// (J = m g r / 61, F_b = m g r / 28) read 1.2 % high, because the D/A puts γF̂_c 0.22 LSB
/// above F_c.
#[test]
fn coulomb_compensation_gives_61_rad_s2_and_28_rad_s() {
    use power_assist::calibration::{RATE_TOLERANCE_RAD_S2, VELOCITY_TOLERANCE_RAD_S};
    let sc = ex::fig7('a').unwrap();
    let (lo, hi) = sc
        .quantisation_band(ex::first_order_initial_rate)
        .unwrap()
        .unwrap();
    let rate = paper::FIG7A_INITIAL_RATE_RAD_S2;
    assert_within("rate band", lo, rate - RATE_TOLERANCE_RAD_S2, rate);
    assert_within("rate band", hi, rate, rate + RATE_TOLERANCE_RAD_S2);
    let (lo, hi) = sc
        .quantisation_band(|s| Some(ex::final_velocity(s, 0.5)))
        .unwrap()
        .unwrap();
    let v = paper::FIG7A_FINAL_VELOCITY_RAD_S;
    assert_within("velocity band", lo, v - VELOCITY_TOLERANCE_RAD_S, v);
    assert_within("velocity band", hi, v, v + VELOCITY_TOLERANCE_RAD_S);
    // The closed forms' rig, through the same D/A: 61.8 and 28.3, 1.2 % high.
    let mut closed = sc;
    closed.params.winch = power_assist::plant::WinchParams {
        aux_mass_kg: paper::AUX_MASS_KG,
        ..power_assist::plant::WinchParams::closed_form()
    };
    let s = closed.run().unwrap();
    assert_rel(
        "closed-form rate",
        ex::first_order_initial_rate(&s).unwrap(),
        61.80,
        0.002,
    );
    assert_rel(
        "closed-form velocity",
        ex::final_velocity(&s, 0.5),
        28.33,
        0.002,
    );
}

/// The calibration's constants are its solve: solving again with the default sensors gives
/// the same numbers, and the solve lands in 1-3 steps at every D/A offset of the band.
#[test]
fn the_calibration_constants_are_the_solve_through_the_default_dac() {
    use power_assist::calibration::{self as cal, calibrate};
    use power_assist::sensors::SensorParams;
    let c = calibrate(&SensorParams::default()).unwrap();
    assert_eq!(c.rotor_inertia_kg_m2, cal::ROTOR_INERTIA_KG_M2);
    assert_eq!(c.viscous_nm_s_per_rad, cal::VISCOUS_NM_S_PER_RAD);
    for offset in ex::BAND_OFFSETS_LSB {
        let s = SensorParams {
            dac_offset_lsb: offset,
            ..SensorParams::default()
        };
        let c = calibrate(&s).unwrap();
        assert!((1..=3).contains(&c.iterations), "{offset}: {c:?}");
        // One LSB of offset moves the calibrated F_b by about one D/A level over 28 rad/s:
        // 20 V / 4096 × 0.113 N m/V / 28 = 1.97e-5 N m s/rad, 5.6 % of F_b.
        let shift = c.viscous_nm_s_per_rad / cal::VISCOUS_NM_S_PER_RAD - 1.0;
        assert_rel(
            &format!("F_b shift at {offset} LSB"),
            shift / offset,
            0.056,
            0.1,
        );
    }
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

/// Fig. 7(b)'s 58 rad/s is a named deviation. Eq. (25) doubles 7(a)'s velocity; the model,
/// calibrated at each D/A offset, reads 1.92-1.98 times its 28 (the D/A's rounding of the
/// held torque does not double with it), 54.5 rad/s nominal, band 54.1-55.2 rad/s: the
/// nominal value more than the reading tolerance below 58. Entered from 60 rad/s the loop holds a second equilibrium 1.6 rad/s higher,
/// still below 58. The gap is unexplained; an F̂_b error cannot close it (see
/// `an_fhat_b_error_that_would_give_58_breaks_the_flat_beta_1_record`).
#[test]
fn viscous_compensation_doubles_final_velocity_to_about_56_not_58() {
    let sc = ex::fig7('b').unwrap();
    let to = sc.params.winch.aux_weight_torque_nm();
    let a = ex::fig7('a').unwrap();
    assert_rel(
        "eq. (25) doubles Fig. 7(a)",
        sc.theory().unwrap().final_velocity(to) / a.theory().unwrap().final_velocity(to),
        2.0,
        1e-9,
    );
    let v = |s: &ex::Scenario| ex::final_velocity(&s.run().unwrap(), 0.5);
    for (b, a) in sc
        .band_scenarios()
        .unwrap()
        .iter()
        .zip(a.band_scenarios().unwrap())
    {
        let offset = b.params.sensors.dac_offset_lsb;
        // 1.92-1.98 at every offset (theory 2, paper 58/28 = 2.07): within 4 % of 2.
        assert_rel(
            &format!("7(b)/7(a) at {offset} LSB"),
            v(b) / v(&a),
            2.0,
            0.04,
        );
    }
    let (lo, hi) = sc
        .quantisation_band(|s| Some(ex::final_velocity(s, 0.5)))
        .unwrap()
        .unwrap();
    // The nominal run, 54.5, lies more than the reading tolerance below 58; the band's top,
    // 55.2, just inside it; the band does not reach 58.
    let nominal = v(&sc);
    assert!(
        nominal < (1.0 - READING) * paper::FIG7B_FINAL_VELOCITY_RAD_S,
        "the deviation is real: {nominal}"
    );
    assert!(hi < paper::FIG7B_FINAL_VELOCITY_RAD_S, "{lo}..{hi}");
    // The band is about one D/A level wide: 20 V / 2^12 · K̂_t K̂_a / ((1 − β) F_b) =
    // 3.1 rad/s; the recalibration at each offset takes back about two thirds of it.
    let lsb_nm = 20.0 / 4096.0 * power_assist::paper::TORQUE_CONSTANT_NM_PER_A;
    let level = lsb_nm / (0.5 * sc.params.winch.viscous_nm_s_per_rad);
    assert_within("band width in D/A levels", (hi - lo) / level, 0.2, 0.6);
    // From above: the upper equilibrium, 1.6 rad/s (half of that level, within 20 %) above the
    // nominal run.
    let mut above = sc;
    above.params.initial_omega_rad_s = 60.0;
    above.duration_s = 8.0;
    let up = v(&above) - v(&sc);
    assert_rel("from above minus from rest", up, 0.5 * level, 0.2);
}

/// The bound on F̂_b from Sec. 4.4's flat β = 1 record: an F̂_b error ε leaves −ε F_b of drag
/// at β = 1, which over 5 s at 60 rad/s changes the velocity by about 60 (e^{5 ε F_b / J} − 1)
/// (7 rad/s at 1 %), less what the D/A's rounding of the held torque absorbs. Measured: ±1 %
/// stays within 1.1 rad/s, ±2 % leaves the reading tolerance of 60 rad/s (3 rad/s) by far.
/// Lifting 7(b) from 54.5 to 58 takes ε ≈ +6 % (58 = T_o / ((1 − 0.5 (1 + ε)) F_b)): its
/// β = 1 record would run into the A/D's 66 rad/s.
#[test]
fn an_fhat_b_error_that_would_give_58_breaks_the_flat_beta_1_record() {
    use power_assist::detector::HatErrors;
    let change = |eps: f64| {
        let mut sc = ex::fig8_beta1(0.0);
        sc.params.hat_errors = HatErrors {
            viscous: eps,
            ..HatErrors::default()
        };
        ex::velocity_change(&sc.run().unwrap()).unwrap()
    };
    let b = ex::final_velocity(&record('b'), 0.5);
    let eps_58 = 2.0 * (1.0 - 0.5 * b / paper::FIG7B_FINAL_VELOCITY_RAD_S) - 1.0;
    assert_within("F̂_b error that gives 58", eps_58, 0.05, 0.08);
    let tolerance = READING * paper::FIG8_INITIAL_VELOCITY_RAD_S;
    // The A/D saturates at 66: the record leaves the paper's flat line by its whole headroom.
    assert!(change(eps_58) > tolerance, "{}", change(eps_58));
    for eps in [-0.01, 0.01] {
        assert!(change(eps).abs() < tolerance, "ε = {eps}: {}", change(eps));
    }
    for eps in [-0.02, 0.02] {
        assert!(change(eps).abs() > tolerance, "ε = {eps}: {}", change(eps));
    }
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

/// The lesson "viscous β and the runaway at β = 1" says what the run does past the A/D's
/// limit: β F̂_b θ̇ is computed from the recorded 66 rad/s, so the drag above it is no longer
/// cancelled, and the true speed levels where F_b (θ̇ − 66) balances the weight's pull, which
/// Fig. 7(a) measures as F_b × 28 rad/s: near 66 + 28 = 94 rad/s. (The lesson said "keeps
/// rising" before; the student's own plot contradicted it.)
#[test]
fn past_the_ad_limit_the_runaway_levels_near_66_plus_28_rad_s() {
    let mut sc = ex::fig7('c').unwrap();
    sc.duration_s = 5.0;
    let s = sc.run().unwrap();
    // The last sample at or before t (the record's last is a period short of 5 s).
    let at = |t: f64| s.iter().rev().find(|x| x.t_s <= t).unwrap().omega_rad_s;
    assert!(
        s.last().unwrap().t_s > 4.9,
        "the weight ran the whole 5 s, off the floor"
    );
    let level = FS + paper::FIG7A_FINAL_VELOCITY_RAD_S;
    // Within 1 %: Coulomb friction's D/A rounding is not in the 66 + 28 (it is 93.4 here).
    assert_rel("the true speed at 4 s", at(4.0), level, 0.01);
    // Levelled: the last second adds under 0.3 % (it rose 36 rad/s in its second second).
    assert_rel("from 4 s to 5 s", at(5.0), at(4.0), 0.003);
    assert!(at(2.0) - at(1.0) > 20.0, "{} -> {}", at(1.0), at(2.0));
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
    // "nearly equal to the theoretical value" 122, twice 7(a)'s 61: the filter lag keeps it
    // below. The theory here is eq. (24) with the calibrated J (120.6; the theory leaves out
    // the D/A's 0.12 mN m), so the ratio to 7(a)'s theory is the paper's 2.
    let th = ex::fig7('d').unwrap().theory().unwrap();
    let to = power_assist::plant::WinchParams::with_aux_weight().aux_weight_torque_nm();
    let th_a = ex::fig7('a').unwrap().theory().unwrap().initial_rate(to);
    assert_rel(
        "eq. (24): 7(d) / 7(a)",
        th.initial_rate(to) / th_a,
        2.0,
        1e-9,
    );
    assert!(rate < 0.95 * th.initial_rate(to));
}
