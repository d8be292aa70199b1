//! Sec. 2.2, eq. (5): the detector recovers the manual torque from the motor current and the
//! internal sensors, without a force sensor, once the 10 Hz filter has settled. Breaks if a
//! term of eq. (5) is dropped or carries a different lag from the others.

use paper_tests::assert_rel;
use power_assist::assist::{AssistLaw, Compensation};
use power_assist::closed_loop::{ClosedLoop, Hand, LoopParams};
use power_assist::detector::TorqueSource;
use power_assist::experiments::{self as ex, START_THETA_RAD};
use power_assist::sensors::SensorParams;

fn detected_mean(params: LoopParams, hand_nm: f64) -> (f64, f64) {
    let mut lp = ClosedLoop::new(params).unwrap();
    let hand = Hand::Torque { torque_nm: hand_nm };
    lp.step(hand, 2.0); // settle: 4 time constants of the 10 Hz filter many times over
    let (mut sum_d, mut sum_t, mut n) = (0.0, 0.0, 0.0);
    lp.step_recording(hand, 1.0, |s| {
        sum_d += s.detected_manual_torque_nm;
        sum_t += s.manual_torque_nm;
        n += 1.0;
    });
    (sum_d / n, sum_t / n)
}

fn params(law: AssistLaw, source: TorqueSource, sensors: SensorParams) -> LoopParams {
    LoopParams {
        law,
        torque_source: source,
        sensors,
        initial_theta_rad: START_THETA_RAD,
        ..LoopParams::default()
    }
}

#[test]
fn detector_recovers_a_constant_hand_torque() {
    // 4 mN m pull (0.4 N at the cord) under Coulomb and gravity compensation: the weight
    // runs at a steady 11 rad/s, so every term of eq. (5) is at work.
    let law = AssistLaw::Variable(Compensation::new(0.0, 0.0, 1.0, 1.0));
    for source in [TorqueSource::Current, TorqueSource::Voltage] {
        let (d, t) = detected_mean(params(law, source, SensorParams::default()), 4.0e-3);
        // 2 %: the A/D and D/A steps (0.55 mN m on the torque) average out to this.
        assert_rel(&format!("detected torque, {source:?}"), d, t, 0.02);
    }
}

#[test]
fn detector_sees_through_ripple_and_noise() {
    let sensors = SensorParams {
        tacho_ripple_fraction: 0.05,
        velocity_noise_rad_s: 0.2,
        accel_noise_rad_s2: 5.0,
        ..SensorParams::default()
    };
    let law = AssistLaw::Variable(Compensation::new(0.5, 0.5, 1.0, 1.0));
    let (d, t) = detected_mean(params(law, TorqueSource::Current, sensors), 2.0e-3);
    // 5 %: 5 % tacho ripple at 32 cycles/rev is filtered, not removed.
    assert_rel("detected torque with ripple and noise", d, t, 0.05);
}

#[test]
fn detector_follows_the_auxiliary_weight_in_fig_7a() {
    let sc = power_assist::experiments::fig7('a').unwrap();
    let s = sc.run().unwrap();
    let tail: Vec<_> = s.iter().filter(|x| x.t_s > 2.0).collect();
    let d = tail
        .iter()
        .map(|x| x.detected_manual_torque_nm)
        .sum::<f64>()
        / tail.len() as f64;
    assert_rel(
        "detected m g r",
        d,
        sc.params.winch.aux_weight_torque_nm(),
        0.02,
    );
}

/// Sec. 2.4: "use of the input voltage instead of the motor current will eliminate the
/// influence of high-frequency noise due to switching in the PWM control". With the PWM
/// ripple and switching noise of the current monitor (stated in `SensorParams`), T̂_o from
/// V_in is quieter than from the current, while both stay unbiased.
#[test]
fn the_amplifier_input_gives_a_quieter_detection_than_the_pwm_current() {
    let law = AssistLaw::Variable(Compensation::new(0.0, 0.0, 1.0, 1.0));
    let spread = |source| {
        let mut lp = ClosedLoop::new(params(law, source, SensorParams::default())).unwrap();
        let hand = Hand::Torque { torque_nm: 4.0e-3 };
        lp.step(hand, 2.0);
        let mut xs = Vec::new();
        lp.step_recording(hand, 1.0, |s| xs.push(s.detected_manual_torque_nm));
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64).sqrt()
    };
    let (current, voltage) = (spread(TorqueSource::Current), spread(TorqueSource::Voltage));
    // 0.05 A RMS of switching noise through the 10 Hz filter leaves about 0.4 mN m; V_in only
    // the velocity channel's A/D steps.
    assert!(
        current > 2.0 * voltage,
        "current {current:e} vs V_in {voltage:e} N m RMS"
    );
    assert!(
        current > 1.0e-4,
        "the PWM noise reaches the detection: {current:e}"
    );
}

/// The blind spot (the exception after eq. 4), as the page's lesson measures it: a 1 N push on
/// a weight held by static friction (1.18 N at the cord, no Coulomb compensation) moves
/// nothing, and the detector reports zero for all of it.
#[test]
fn a_push_below_static_friction_is_invisible_to_the_detector() {
    let params = LoopParams {
        law: AssistLaw::Variable(Compensation::new(0.0, 0.0, 0.0, 1.0)),
        initial_theta_rad: START_THETA_RAD,
        ..LoopParams::default()
    };
    let s = ex::run(params, Hand::Torque { torque_nm: 0.01 }, 2.0).unwrap();
    let w = params.winch;
    let push = ex::rest_push(&s, w.drum_radius_m, 0.0, params.sensors.control_period_s);
    paper_tests::assert_rel("held the whole 2 s", push.held_s, 2.0, 1e-3);
    paper_tests::assert_rel("the push at the hand", push.push_n, 1.0, 1e-9);
    assert_eq!(push.detected_n, 0.0, "the detector sees none of it");
    // With γ = 1 the same push slides the weight, and the detector sees it while it moves.
    let params = LoopParams {
        law: AssistLaw::Variable(Compensation::new(0.0, 0.0, 1.0, 1.0)),
        ..params
    };
    let s = ex::run(params, Hand::Torque { torque_nm: 0.01 }, 3.0).unwrap();
    let pull = ex::hand_pull(&s, w.drum_radius_m, 0.0);
    assert_rel("detected while sliding", pull.detected_n, pull.mean_n, 0.05);
}

/// The lessons' "pull the weight down 20 cm" counts the way the hand pulled it: a weight that
/// runs down by itself (the motor unpowered, or a wrong F̂_c driving it) adds nothing, and a
/// hand that pulls it counts all of its way down. Before, the lesson "what a wrong F̂_c does"
/// completed within 2 s without a touch.
#[test]
fn only_the_way_the_hand_pulled_the_weight_counts_as_pulled() {
    let w = power_assist::plant::WinchParams::default();
    let falling = LoopParams {
        law: AssistLaw::Off,
        initial_theta_rad: START_THETA_RAD,
        ..LoopParams::default()
    };
    let s = ex::run(falling, Hand::Torque { torque_nm: 0.0 }, 1.0).unwrap();
    let fell_m = (s.last().unwrap().theta_rad - START_THETA_RAD) * w.drum_radius_m;
    assert!(fell_m > 0.2, "the unpowered weight falls {fell_m} m in 1 s");
    assert_eq!(ex::hand_pull(&s, w.drum_radius_m, 0.0).pulled_m, 0.0);

    // A 1 N pull (at the cord) under gravity and Coulomb compensation: every metre is the hand's.
    let assisted = LoopParams {
        law: AssistLaw::Variable(Compensation::new(0.0, 0.0, 1.0, 1.0)),
        ..falling
    };
    let s = ex::run(
        assisted,
        Hand::Torque {
            torque_nm: w.drum_radius_m,
        },
        2.0,
    )
    .unwrap();
    let went_m = (s.last().unwrap().theta_rad - START_THETA_RAD) * w.drum_radius_m;
    let pulled = ex::hand_pull(&s, w.drum_radius_m, 0.0).pulled_m;
    assert!(
        went_m > 0.2,
        "a 1 N pull moves the weight {went_m} m in 2 s"
    );
    // The first sample's step is before the record's first window: within one period's travel.
    assert_rel("pulled against travelled", pulled, went_m, 0.01);
}
