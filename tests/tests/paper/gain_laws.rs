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
