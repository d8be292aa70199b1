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

/// With the real chain, eq. (7)'s limit is the stop's kick amplified, not Fig. 9's ringing:
/// when the weight sticks, the lagged detector still reports motion and (G − 1) T̂_o kicks it.
/// Without any current noise or ripple that rings from G = 4.5; the monitor's noise and the
/// ripple's dither decide, seed by seed, whether a kick starts ringing, so the first ringing G
/// depends on the seed (the model's own values over seeds 1-10: 4.0-22.0, nominal 16.5). The
/// ringing is faster than the filter mode's 1.5 Hz, and eq. (13), which feeds back no measured
/// current, does not ring on the same grid at the same α = β = γ = 1 − 1/G.
#[test]
fn eq7_with_the_real_chain_is_limited_by_amplified_noise() {
    let scan = |seed: u64, form| {
        let mut base = LoopParams::default();
        base.sensors.noise_seed = seed;
        ex::gain_scan(&base, form).unwrap()
    };
    let scans: Vec<ex::GainScan> = power_assist::report::GAIN_SEEDS
        .map(|s| scan(s, ex::GainForm::Current))
        .collect();
    let gains: Vec<f64> = scans.iter().map(|s| s.max_quiet_gain.unwrap()).collect();
    let (lo, hi) = gains
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &g| (l.min(g), h.max(g)));
    // A spread of a factor of several: the seed, not the loop, decides the digit.
    assert!(hi > 3.0 * lo, "{gains:?}");
    paper_tests::assert_abs("nominal seed", gains[0], 16.5, 0.25);
    for s in &scans {
        let f = s.ringing_frequency_hz.unwrap();
        // Faster than Fig. 9's filter mode (1.5 Hz) by a third at least: the kicked weight.
        assert!(f > 2.0, "{s:?}");
    }
    // Eq. (13) at the same gains: none of the grid rings, for the nominal seed and another.
    for seed in [1, 2] {
        let v = scan(seed, ex::GainForm::Voltage);
        assert_eq!(v.max_quiet_gain, Some(ex::GAIN_GRID.1), "seed {seed}");
    }
    // Without the current monitor's noise and ripple the seed no longer matters, and the
    // kick alone rings from G = 4.5: the low end of the spread is the mechanism itself.
    let mut quiet = LoopParams::default();
    quiet.sensors.current_noise_a = 0.0;
    quiet.sensors.pwm_ripple_a = 0.0;
    let g1 = ex::max_stable_gain(&quiet).unwrap();
    assert_eq!(g1, Some(4.0));
    quiet.sensors.noise_seed = 7;
    assert_eq!(ex::max_stable_gain(&quiet).unwrap(), g1);
}
