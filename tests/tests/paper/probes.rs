//! The block diagram's probes (issue 27): every wire is the recorded sample's own number, and
//! the wires inside the detector and the law add up as eqs. (5) and (16) say. And the
//! detected force follows the hand's true force a filter's delay behind (the lesson "Follow
//! your hand through the detector").

use power_assist::assist::{AssistLaw, Compensation};
use power_assist::closed_loop::{ClosedLoop, Hand, LoopParams, Sample};
use power_assist::experiments::{self as ex, START_THETA_RAD};
use power_assist::probe::{Probe, PROBES};
use power_assist::sensors::SensorParams;

/// The page's pointer: its spring and damper (power-assist-web-common's pointer.rs).
const POINTER_N_PER_M: f64 = 300.0;
const POINTER_N_S_PER_M: f64 = 20.0;

/// A student's drag: the pointer's anchor moved down 0.25 m and back up 0.1 m in smooth
/// (raised-cosine) strokes of 1 s each, a record of every period.
fn drag(params: LoopParams) -> (ClosedLoop, Vec<Sample>) {
    let mut lp = ClosedLoop::new(params).unwrap();
    let r = params.winch.drum_radius_m;
    let start = lp.plant().depth_m();
    let dt = 1.0 / 240.0;
    let mut rec = Vec::new();
    let stroke = |t: f64| -> (f64, f64) {
        // Down 0.25 m in 0 < t < 1, back up 0.1 m in 1.5 < t < 2.5.
        let s = |u: f64, d: f64| {
            let u = u.clamp(0.0, 1.0);
            let v = if (0.0..1.0).contains(&u) {
                d * std::f64::consts::PI * 0.5 * (std::f64::consts::PI * u).sin()
            } else {
                0.0
            };
            (d * 0.5 * (1.0 - (std::f64::consts::PI * u).cos()), v)
        };
        let (a, va) = s(t, 0.25);
        let (b, vb) = s(t - 1.5, -0.1);
        (a + b, va + vb)
    };
    let mut t = 0.0;
    while t < 3.0 {
        let (d, v) = stroke(t);
        let hand = Hand::Spring {
            anchor_depth_m: start + d,
            anchor_velocity_m_s: v,
            stiffness_n_per_m: POINTER_N_PER_M,
            damping_n_s_per_m: POINTER_N_S_PER_M,
        };
        lp.step_recording(hand, dt, |s| rec.push(*s));
        t += dt;
    }
    assert!(r > 0.0);
    (lp, rec)
}

fn assist(c: Compensation) -> LoopParams {
    LoopParams {
        law: AssistLaw::Variable(c),
        initial_theta_rad: START_THETA_RAD,
        ..LoopParams::default()
    }
}

#[test]
fn every_probe_is_its_samples_number_and_the_detector_and_law_add_up() {
    let params = assist(Compensation::new(0.5, 0.5, 1.0, 1.0));
    let (lp, rec) = drag(params);
    let (h, law) = (lp.hats(), &params.law);
    let moving = rec.iter().filter(|s| !s.at_rest).count();
    assert!(
        moving > rec.len() / 2,
        "the drag moves the weight: {moving} of {}",
        rec.len()
    );
    for s in &rec {
        let v = |p: Probe| p.value(s, h, law);
        // The fields themselves, to the bit.
        for (p, field) in [
            (Probe::Hand, s.manual_torque_nm),
            (Probe::Motor, s.motor_torque_nm),
            (Probe::Velocity, s.omega_rad_s),
            (Probe::Tacho, s.omega_meas_rad_s),
            (Probe::Differentiator, s.accel_meas_rad_s2),
            (Probe::VelocityFiltered, s.omega_filtered_rad_s),
            (Probe::AccelFiltered, s.accel_filtered_rad_s2),
            (Probe::Current, s.current_a),
            (Probe::TorqueReading, s.motor_torque_reading_nm),
            (Probe::MeasuredTorque, s.measured_motor_torque_nm),
            (Probe::Detected, s.detected_manual_torque_nm),
            (Probe::Command, s.command_nm),
        ] {
            assert_eq!(
                v(p).to_bits(),
                field.to_bits(),
                "{} at {} s",
                p.name(),
                s.t_s
            );
        }
        // Eq. (5): T̂_o = model − T̂_m while moving (1e-12 N·m: rounding of a 1e-2 sum).
        if !s.at_rest {
            let eq5 = v(Probe::Model) - v(Probe::MeasuredTorque);
            assert!(
                (eq5 - s.detected_manual_torque_nm).abs() < 1e-12,
                "eq. (5) at {} s",
                s.t_s
            );
        }
        // Eq. (16): the D/A's part is the three terms, the command that plus the offset.
        let terms = v(Probe::InertiaTerm) + v(Probe::ViscousTerm) + v(Probe::CoulombTerm);
        assert!(
            (terms - v(Probe::Digital)).abs() < 1e-12,
            "eq. (16) at {} s",
            s.t_s
        );
        let whole = v(Probe::Digital) + v(Probe::GravityOffset);
        assert_eq!(
            whole.to_bits(),
            s.command_nm.to_bits(),
            "command at {} s",
            s.t_s
        );
    }
}

#[test]
fn probes_have_unique_names_and_an_unknown_one_is_refused_by_name() {
    let names: Vec<&str> = PROBES.iter().map(|p| p.name()).collect();
    let mut unique = names.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), names.len(), "probe names are unique");
    assert_eq!(Probe::parse("detected"), Ok(Probe::Detected));
    let err = Probe::parse("force").unwrap_err();
    assert!(
        err.contains("probe must be one of hand, motor") && err.contains("'force'"),
        "{err}"
    );
}

#[test]
fn the_gain_laws_have_no_eq16_terms_and_their_command_adds_up() {
    for law in [
        AssistLaw::GainCurrent { gain: 2.0 },
        AssistLaw::GainVoltage { gain: 2.0 },
    ] {
        let params = LoopParams {
            law,
            initial_theta_rad: START_THETA_RAD,
            ..LoopParams::default()
        };
        let (lp, rec) = drag(params);
        for p in [Probe::InertiaTerm, Probe::ViscousTerm, Probe::CoulombTerm] {
            assert!(!p.applies(&law), "{} under {law:?}", p.name());
        }
        for s in &rec {
            let v = |p: Probe| p.value(s, lp.hats(), &law);
            assert_eq!(
                (v(Probe::Digital) + v(Probe::GravityOffset)).to_bits(),
                s.command_nm.to_bits()
            );
        }
    }
}

/// Sec. 4.1's 10 Hz 2nd-order Butterworth delays a slow signal by √2 / (2π · 10 Hz).
const FILTER_DELAY_S: f64 = std::f64::consts::SQRT_2 / (std::f64::consts::TAU * 10.0);

#[test]
fn the_detected_force_follows_the_hand_a_filters_delay_behind() {
    assert!((SensorParams::default().filter_delay_s() - FILTER_DELAY_S).abs() < 1e-15);
    let four = SensorParams {
        filter_order: 4,
        ..SensorParams::default()
    };
    // (2 cos π/8 + 2 cos 3π/8) / ω_c
    assert!(
        (four.filter_delay_s() - 0.041_59).abs() < 1e-4,
        "{}",
        four.filter_delay_s()
    );
    for (what, c) in [
        ("γ δ", Compensation::new(0.0, 0.0, 1.0, 1.0)),
        ("α β γ δ 0.5", Compensation::new(0.5, 0.5, 1.0, 1.0)),
    ] {
        let params = assist(c);
        let (lp, rec) = drag(params);
        let (r, period) = (params.winch.drum_radius_m, params.sensors.control_period_s);
        let f = ex::follow(&rec, lp.hats(), r, period).expect("a drag that moves");
        // The lag is the filter's (the detector's every input passes the same low-pass), within
        // 3 ms: the search steps 1.04 ms (4 periods), the differentiator's 1 ms time constant
        // adds about 1 ms, and the errors around the stops pull a whole-record fit about 1 ms
        // short (an independent model: 21.8 ms here, 20.8 with an exact θ̈, 22.4 away from the
        // stops; the D/A and a computation delay add nothing, the detector reads the current
        // that flows).
        assert!(
            (f.lag_s - FILTER_DELAY_S).abs() < 0.003,
            "{what}: lag {:.4} s, filter {FILTER_DELAY_S:.4} s",
            f.lag_s
        );
        // Moved back by that lag the detected force is closer than as it is, by at least a
        // tenth (the model: 0.18 -> 0.11 N, and 0.16 -> 0.13 N with α = β = 0.5): the delay is
        // a real part of the error. What is left, by an independent model's exact split:
        // F̂_c applied for about 30 ms after each true stop (the filtered velocity is still
        // outside the rest band) and the filter's memory of the stuck phase after a breakaway,
        // the current monitor's noise, and this drag's anchor held per 1/240 s frame (steps no
        // 10 Hz filter follows); the A/D's steps add nothing measurable.
        assert!(f.rms_at_lag_n < 0.9 * f.rms_n, "{what}: {f:?}");
        assert!(
            f.swing_n > 3.0 * f.rms_at_lag_n,
            "{what}: the hand's swing {f:?}"
        );
    }
    // A 40 Hz filter is four times quicker: the lag falls with it.
    let mut params = assist(Compensation::new(0.0, 0.0, 1.0, 1.0));
    params.sensors.cutoff_hz = 40.0;
    let (lp, rec) = drag(params);
    let f = ex::follow(
        &rec,
        lp.hats(),
        params.winch.drum_radius_m,
        params.sensors.control_period_s,
    )
    .unwrap();
    assert!(
        (f.lag_s - FILTER_DELAY_S / 4.0).abs() < 0.003,
        "40 Hz: {f:?}"
    );
    // Too little motion to read a lag.
    let still = ClosedLoop::new(assist(Compensation::new(0.0, 0.0, 0.0, 1.0))).unwrap();
    assert_eq!(
        ex::follow(&[*still.sample()], still.hats(), 0.01, 1e-3),
        None
    );
}
