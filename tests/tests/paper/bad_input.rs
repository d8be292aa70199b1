//! Bad input: every parameter is validated once, with a message naming it and its range;
//! after that stepping never panics and never produces NaN or infinity, whatever finite (or
//! non-finite) inputs arrive.

use power_assist::assist::{AssistLaw, Compensation};
use power_assist::closed_loop::{ClosedLoop, Hand, LoopParams};
use power_assist::sensors::{Noise, SensorParams};

fn err(params: LoopParams) -> String {
    ClosedLoop::new(params).unwrap_err().to_string()
}

#[test]
fn out_of_range_gains_are_named_with_their_range() {
    let law = AssistLaw::Variable(Compensation::new(1.3, 0.0, 1.0, 1.0));
    assert_eq!(
        err(LoopParams {
            law,
            ..Default::default()
        }),
        "alpha must be in [0, 1.2], got 1.3"
    );
    let law = AssistLaw::Variable(Compensation::new(0.0, f64::NAN, 1.0, 1.0));
    assert_eq!(
        err(LoopParams {
            law,
            ..Default::default()
        }),
        "beta must be a finite number"
    );
    let law = AssistLaw::GainCurrent { gain: 0.5 };
    assert_eq!(
        err(LoopParams {
            law,
            ..Default::default()
        }),
        "gain must be in [1, 50], got 0.5"
    );
    let sensors = SensorParams {
        cutoff_hz: -1.0,
        ..Default::default()
    };
    assert!(err(LoopParams {
        sensors,
        ..Default::default()
    })
    .starts_with("cutoff_hz must be in"));
    let p = LoopParams {
        initial_theta_rad: 1e9,
        ..Default::default()
    };
    assert!(err(p).contains("initial_theta_rad"));
}

#[test]
fn stepping_never_produces_nan_whatever_arrives() {
    let mut noise = Noise::new(42);
    let law = AssistLaw::Variable(Compensation::new(1.2, 1.2, 1.5, 1.5));
    let mut lp = ClosedLoop::new(LoopParams {
        law,
        ..Default::default()
    })
    .unwrap();
    let wild = [f64::NAN, f64::INFINITY, -f64::INFINITY, 1e300, -1e300, 0.0];
    for k in 0..4000 {
        let t = noise.gaussian() * 10f64.powi((k % 7) as i32 - 3);
        let hand = match k % 4 {
            0 => Hand::Torque { torque_nm: t },
            1 => Hand::Torque {
                torque_nm: wild[k % wild.len()],
            },
            2 => Hand::Spring {
                anchor_depth_m: t,
                anchor_velocity_m_s: wild[(k / 4) % wild.len()],
                stiffness_n_per_m: 1e6,
                damping_n_s_per_m: 1e3,
            },
            _ => Hand::Free,
        };
        let dt = if k % 97 == 0 {
            wild[k % wild.len()]
        } else {
            1e-3 * noise.gaussian().abs()
        };
        lp.step(hand, dt);
        let s = lp.sample();
        for v in [
            s.theta_rad,
            s.omega_rad_s,
            s.motor_torque_nm,
            s.detected_manual_torque_nm,
            s.accel_filtered_rad_s2,
        ] {
            assert!(v.is_finite(), "step {k}: non-finite sample {s:?}");
        }
        let floor = lp.params().winch.floor_angle_rad();
        assert!(
            (0.0..=floor).contains(&s.theta_rad),
            "left the cord's travel: {}",
            s.theta_rad
        );
    }
}
