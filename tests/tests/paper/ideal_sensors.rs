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
