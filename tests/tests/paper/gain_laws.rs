//! Sec. 3: eq. (13) with gain G is eq. (16) with α = β = γ = 1 − 1/G, δ = 1 (both are eq. 15);
//! eq. (7) with current detection behaves as eq. (13) once the filters settle ("as if the
//! manual force were multiplied by G", eq. 9).

use paper_tests::assert_rel;
use power_assist::assist::AssistLaw;
use power_assist::closed_loop::{Hand, LoopParams};
use power_assist::experiments::{self as ex, START_THETA_RAD};
use power_assist::plant::WinchParams;

fn run(law: AssistLaw) -> Vec<power_assist::closed_loop::Sample> {
    let params = LoopParams {
        winch: WinchParams::with_aux_weight(),
        law,
        initial_theta_rad: START_THETA_RAD,
        ..LoopParams::default()
    };
    ex::run(params, Hand::Free, 3.0).unwrap()
}

#[test]
fn eq13_with_gain_g_is_eq16_with_one_minus_one_over_g() {
    for gain in [1.5, 2.0, 4.0] {
        let a = run(AssistLaw::GainVoltage { gain });
        let b = run(AssistLaw::Variable(AssistLaw::equivalent_compensation(
            gain,
        )));
        for (x, y) in a.iter().zip(&b) {
            // Same arithmetic in another order: equal to rounding (1e-9 rad/s).
            assert!(
                (x.omega_rad_s - y.omega_rad_s).abs() < 1e-9,
                "G = {gain} at t = {}",
                x.t_s
            );
        }
    }
}

#[test]
fn gain_multiplies_the_manual_force() {
    // Eq. (9): G T_o = J θ̈ + F_b θ̇ + F_c; the final velocity of the auxiliary weight's pull
    // is G T_o/F_b minus the Coulomb part. With current detection the weight must first break
    // away by itself (static friction hides T_o at rest), so this runs from 20 rad/s.
    let gain = 2.0;
    let params = LoopParams {
        winch: WinchParams::with_aux_weight(),
        law: AssistLaw::GainCurrent { gain },
        initial_theta_rad: START_THETA_RAD,
        initial_omega_rad_s: 20.0,
        ..LoopParams::default()
    };
    let s = ex::run(params, Hand::Free, 5.0).unwrap();
    let w = params.winch;
    let expect = (gain * w.aux_weight_torque_nm() - w.coulomb_dynamic_nm) / w.viscous_nm_s_per_rad;
    assert_rel(
        "eq. (9) final velocity",
        ex::final_velocity(&s, 0.5),
        expect,
        0.03,
    );
}

/// With ideal sensors the current the detector measures is the one being commanded, an
/// algebraic loop solved within the sample. Then eq. (7) with gain G is eq. (16) with
/// α = β = γ = 1 − 1/G, δ = 1 (eqs. 9, 11) for every G of the range: the same damping record
/// from 60 rad/s to rounding. (Before the loop was solved, G ≥ 2 chattered at the current
/// limit: a sampled loop of gain −(G − 1).)
#[test]
fn eq7_with_ideal_sensors_is_eq16_with_one_minus_one_over_g() {
    use power_assist::sensors::SensorParams;
    for gain in [1.5, 2.0, 3.0, 10.0, 50.0] {
        let base = LoopParams {
            law: AssistLaw::GainCurrent { gain },
            sensors: SensorParams::ideal(),
            initial_theta_rad: START_THETA_RAD,
            initial_omega_rad_s: 60.0,
            ..LoopParams::default()
        };
        let a = ex::run(base, Hand::Free, 3.0).unwrap();
        let eq16 = LoopParams {
            law: AssistLaw::Variable(AssistLaw::equivalent_compensation(gain)),
            ..base
        };
        let b = ex::run(eq16, Hand::Free, 3.0).unwrap();
        assert!(
            a.iter().all(|s| !s.current_saturated),
            "G = {gain} saturates"
        );
        for (x, y) in a.iter().zip(&b) {
            // Two solvers of the same affine loop (bisection and secant): 1e-9 rad/s.
            assert!(
                (x.omega_rad_s - y.omega_rad_s).abs() < 1e-9,
                "G = {gain} at t = {}: {} vs {}",
                x.t_s,
                x.omega_rad_s,
                y.omega_rad_s
            );
        }
    }
}

/// With the real chain, eq. (7) rings above G = 18: 1 − 1/G = 0.946 is where Fig. 9's
/// inertia compensation rings through the 10 Hz filter's lag, and the current monitor adds
/// one sample of delay. The model's own value on the 0.5 grid, asserted as such.
#[test]
fn eq7_with_the_real_chain_rings_above_g_18() {
    let g = ex::max_stable_gain(&LoopParams::default())
        .unwrap()
        .unwrap();
    paper_tests::assert_abs("largest G without ringing", g, 18.0, 0.25);
    let alpha_equivalent = 1.0 - 1.0 / (g + ex::GAIN_GRID.2);
    paper_tests::assert_within(
        "1 − 1/G at the first ringing gain vs Fig. 9's ringing range",
        alpha_equivalent,
        0.9,
        0.95,
    );
}
