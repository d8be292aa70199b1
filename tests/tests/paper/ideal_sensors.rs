//! Eqs. (23)-(26) are exact for the plant with ideal sensors: with no filter, no quantisation
//! and an exact derivative, the simulation must reproduce them within 1 % across
//! α, β ∈ [0, 0.9] and γ, δ ∈ [0, 1]. The first validation of the simulator: breaks with any
//! error in the plant's integration, the friction events or the law's signs.

use power_assist::assist::Compensation;
use power_assist::experiments::{self as ex, Protocol, Scenario};
use power_assist::sensors::SensorParams;

const GRID: [f64; 3] = [0.0, 0.45, 0.9];
const UNIT: [f64; 3] = [0.0, 0.5, 1.0];

/// Worst |simulated − eq.| over the record, relative to the largest |eq.| value.
fn worst_error(protocol: Protocol, g: Compensation) -> f64 {
    let sc =
        Scenario::variable("ideal", "ideal", protocol, g, 1.0).with_sensors(SensorParams::ideal());
    let th = sc.theory().unwrap();
    // Long enough for three time constants, short enough to stay off the floor and off the
    // current limit (both outside eq. 21).
    let mut duration = (3.0 * th.time_constant_s()).min(3.0);
    loop {
        let s = power_assist::experiments::run(sc.params, Default::default(), duration).unwrap();
        let hit_limit = s.iter().any(|x| x.current_saturated)
            || s.last().unwrap().theta_rad >= 0.99 * sc.params.winch.floor_angle_rad();
        if hit_limit && duration > 0.01 {
            duration *= 0.5;
            continue;
        }
        let mut worst: f64 = 0.0;
        // At least 1 rad/s, so a weight that (rightly) never moves compares in absolute terms.
        let mut scale: f64 = 1.0;
        for x in &s {
            let v = sc.theory_velocity(x.t_s).unwrap();
            if protocol == Protocol::Damping && v <= 0.0 {
                // Eq. (26) holds "where θ̇ > 0"; past the stop static friction holds the weight.
                break;
            }
            worst = worst.max((x.omega_rad_s - v).abs());
            scale = scale.max(v.abs());
        }
        return worst / scale;
    }
}

/// Every (α, β, γ, δ) of the grid: α, β ∈ {0, 0.45, 0.9}, γ, δ ∈ {0, 0.5, 1}.
fn grid() -> impl Iterator<Item = Compensation> {
    GRID.into_iter().flat_map(|a| {
        GRID.into_iter().flat_map(move |b| {
            UNIT.into_iter()
                .flat_map(move |c| UNIT.into_iter().map(move |d| Compensation::new(a, b, c, d)))
        })
    })
}

#[test]
fn step_response_matches_eqs_23_to_25_within_one_percent() {
    for g in grid() {
        let e = worst_error(Protocol::Step, g);
        assert!(e < 0.01, "step {g:?}: {:.3} %", 100.0 * e);
    }
}

#[test]
fn damping_matches_eq_26_within_one_percent() {
    for g in grid() {
        let e = worst_error(Protocol::Damping, g);
        assert!(e < 0.01, "damping {g:?}: {:.3} %", 100.0 * e);
    }
}

#[test]
fn the_initial_rate_is_eq_24() {
    let sc = ex::fig7('d').unwrap().with_sensors(SensorParams::ideal());
    let s = sc.run().unwrap();
    let to = sc.params.winch.aux_weight_torque_nm();
    // Slope over the first 50 ms, where eq. (23) is straight within 0.5 % (β = 1: exactly).
    let pts: Vec<(f64, f64)> = s
        .iter()
        .filter(|x| x.t_s <= 0.05)
        .map(|x| (x.t_s, x.omega_rad_s))
        .collect();
    paper_tests::assert_rel(
        "ideal Fig. 7(d) rate",
        ex::slope(&pts).unwrap(),
        sc.theory().unwrap().initial_rate(to),
        0.01,
    );
}

/// With ideal sensors the inertia term closes an algebraic loop whose inertia is J − αĴ: at
/// α = J/Ĵ it vanishes, beyond it is negative. A defect let α = 1 through (the first period
/// then had θ̈ = 8e14 rad/s² and T_m = 1e11 N m, the second put the weight 5.5 m away) and
/// α = 1.01-1.2 reach 10,615 rad/s and 377 N m. Now such a setting is refused by name, with
/// the valid range, and the range moves with Ĵ's error.
#[test]
fn ideal_sensors_refuse_alpha_where_the_loops_inertia_vanishes() {
    use power_assist::closed_loop::{ClosedLoop, IDEAL_ALPHA_MARGIN};
    use power_assist::detector::HatErrors;
    let at = |alpha: f64, jhat_error: f64| {
        let mut sc = Scenario::variable(
            "ideal",
            "ideal",
            Protocol::Step,
            Compensation::new(alpha, 0.0, 1.0, 1.0),
            1.0,
        )
        .with_sensors(SensorParams::ideal());
        sc.params.hat_errors = HatErrors {
            inertia: jhat_error,
            ..HatErrors::default()
        };
        ClosedLoop::new(sc.params).map(|_| ())
    };
    for alpha in [1.0, 1.01, 1.2] {
        let e = at(alpha, 0.0).unwrap_err().to_string();
        assert!(e.starts_with("alpha (with ideal sensors"), "{e}");
        assert!(
            e.contains(&format!("[0, {}]", 1.0 - IDEAL_ALPHA_MARGIN)),
            "{e}"
        );
    }
    assert!(at(0.998, 0.0).is_ok());
    // Ĵ 6.6 % high: J/Ĵ = 0.938, so 0.95 is refused too.
    assert!(at(0.95, 0.066).is_err());
    assert!(at(0.93, 0.066).is_ok());
    // The real chain's filter lag bounds the loop: α up to 1.2 stays accepted there.
    let mut real = Scenario::variable(
        "real",
        "real",
        Protocol::Step,
        Compensation::new(1.2, 0.0, 1.0, 1.0),
        1.0,
    );
    real.params.sensors = SensorParams::default();
    assert!(ClosedLoop::new(real.params).is_ok());
}

/// No accepted setting drives the motor beyond the amplifier's limit or moves the weight by
/// more than one period's physics: with the torque at its peak, the weights and friction, the
/// velocity changes by at most (K_t I_max + m g r + M g r + F_c) / J · period = 1.97 rad/s
/// per period. Ideal sensors keep the amplifier's current limit (a defect removed it).
#[test]
fn ideal_sensors_keep_the_amplifiers_limit_and_the_periods_physics() {
    let w = power_assist::plant::WinchParams::with_aux_weight();
    let s = SensorParams::ideal();
    let peak = s.torque_constant_nm_per_a * s.current_limit_a;
    let max_net =
        peak + w.aux_weight_torque_nm() + w.gravity_torque_nm().abs() + w.coulomb_static_nm;
    let max_dw = max_net / w.inertia_kg_m2() * s.control_period_s;
    for alpha in [0.5, 0.9, 0.99, 0.998] {
        let sc = Scenario::variable(
            "ideal",
            "ideal",
            Protocol::Step,
            Compensation::new(alpha, 0.5, 1.0, 1.0),
            1.0,
        )
        .with_sensors(s);
        let rec = ex::run(sc.params, Default::default(), 1.0).unwrap();
        for pair in rec.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            assert!(
                b.motor_torque_nm.abs() <= peak + 1e-12,
                "α = {alpha}: {b:?}"
            );
            assert!(
                (b.omega_rad_s - a.omega_rad_s).abs() <= max_dw,
                "α = {alpha} at {}: {} -> {}",
                b.t_s,
                a.omega_rad_s,
                b.omega_rad_s
            );
            assert!(b.omega_rad_s.is_finite() && b.theta_rad.is_finite());
        }
    }
}
