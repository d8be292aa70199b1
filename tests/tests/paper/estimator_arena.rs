//! The estimator arena and identification (beyond the paper: its future work, Sec. 5 item 2).
//!
//! Claims: the disturbance observer answers a torque step as a first-order lag of time
//! constant 1/g; the momentum observer's residual is the true torque through the first-order
//! lag of gain K; the Kalman filter's gain solves its Riccati equation; eq. (5) in the arena is
//! the loop's own detector; on the arm the momentum observer sees the post on link 1 at joint 1
//! and not at joint 2; identification recovers the rig's J, F_b, F_c and gravity, and refuses
//! static friction. A wrong discretisation, a sign error in the friction model, a missing
//! Coriolis term or a regression on misaligned samples breaks them.

use paper_tests::{assert_abs, assert_rel, assert_within};
use power_assist::assist::{AssistLaw, Compensation};
use power_assist::closed_loop::{ClosedLoop, Hand, LoopParams};
use power_assist::detector::{Identified, TorqueSource};
use power_assist::estimators::{
    self as est, ArenaScenario, Bank, EstimatorKind, EstimatorSettings, KalmanDesign, Signals,
    COLLISION_THRESHOLD_NM,
};
use power_assist::experiments::START_THETA_RAD;
use power_assist::identification::{
    identify, identify_record, identify_with_static_friction, run_excitation, Excitation,
    Experiment, IdentifyError, Record, Waveform,
};
use power_assist::plant::WinchParams;
use power_assist::sensors::SensorParams;

/// The torque step of the observer tests: 15 mN m, 1.5 times the auxiliary weight's pull.
const STEP_NM: f64 = 0.015;

/// The weight sliding down at 10 rad/s (the step takes it to 10 + 0.015/F_b = 53 rad/s,
/// inside the tacho A/D's 66 rad/s) under Coulomb and gravity compensation (so that the
/// friction stays dynamic), then a steady hand torque from t = 0: 1.5 s of the four
/// estimators with `sensors`. Returns (t, true T_o, estimates).
fn torque_step(sensors: SensorParams, settings: &EstimatorSettings) -> Vec<(f64, f64, [f64; 4])> {
    torque_step_for(sensors, settings, 1.5)
}

/// [`torque_step`] for `duration_s`.
fn torque_step_for(
    sensors: SensorParams,
    settings: &EstimatorSettings,
    duration_s: f64,
) -> Vec<(f64, f64, [f64; 4])> {
    let params = LoopParams {
        sensors,
        law: AssistLaw::Variable(Compensation::new(0.0, 0.0, 1.0, 1.0)),
        initial_theta_rad: START_THETA_RAD,
        initial_omega_rad_s: 10.0,
        ..LoopParams::default()
    };
    let mut lp = ClosedLoop::new(params).unwrap();
    let mut bank = Bank::new(lp.hats(), &sensors, TorqueSource::Current, settings).unwrap();
    let mut out = Vec::new();
    let hand = Hand::Torque { torque_nm: STEP_NM };
    lp.step_recording(hand, duration_s, |s| {
        out.push((
            s.t_s,
            s.manual_torque_nm,
            bank.step(&Signals::of(s, params.rest_band_rad_s)),
        ));
    });
    out
}

/// The time constant of a step response y(t) → STEP_NM by its area: τ = ∫(1 − y/y∞) dt over
/// the record (the record is many time constants long; noise averages out of the integral).
fn area_time_constant(rec: &[(f64, f64, [f64; 4])], k: usize, period_s: f64) -> f64 {
    rec.iter()
        .map(|(_, _, e)| 1.0 - e[k] / STEP_NM)
        .sum::<f64>()
        * period_s
}

#[test]
fn disturbance_observer_answers_a_torque_step_with_time_constant_one_over_g() {
    let period = SensorParams::default().control_period_s;
    for g in [20.0, 62.8, 200.0] {
        let settings = EstimatorSettings {
            dob_bandwidth_rad_s: g,
            ..EstimatorSettings::default()
        };
        // The 5 %; with ideal sensors the exact discretisation gives 1/g to the
        // period's rounding (one period is 0.5 % of 1/200 s).
        let ideal = torque_step(SensorParams::ideal(), &settings);
        assert_rel(
            "DOB τ, ideal sensors",
            area_time_constant(&ideal, 1, period),
            1.0 / g,
            0.01,
        );
        // First order, not just the right area: within 1 % of the step of 1 − e^(−gt) throughout.
        for (t, _, e) in &ideal {
            let first_order = STEP_NM * (1.0 - (-g * t).exp());
            assert_abs("DOB step response", e[1], first_order, 0.01 * STEP_NM);
        }
        // The rig's sensors, 5 %. The steady value is off the step by the current A/D's
        // rounding of a constant current (±½ LSB, ±0.28 mN m, 2 % of the step), so the shape
        // is measured against the run's own settled value (its mean over [8/g, 16/g]). One
        // run's current-monitor noise (8.4 mN m per sample) puts about 20 % into the area, so
        // the response is the mean over 256 noise seeds (1.3 %, one standard deviation); the
        // window's truncation leaves e^(−8) = 0.03 %.
        let window = 8.0 / g;
        let mut mean: Vec<(f64, f64)> = Vec::new();
        for seed in 1..=256 {
            let sensors = SensorParams {
                noise_seed: seed,
                ..SensorParams::default()
            };
            let run = torque_step_for(sensors, &settings, 2.0 * window);
            mean.resize(run.len(), (0.0, 0.0));
            for (m, (t, _, e)) in mean.iter_mut().zip(&run) {
                *m = (*t, m.1 + e[1] / 256.0);
            }
        }
        let settled: Vec<f64> = mean
            .iter()
            .filter(|(t, _)| *t >= window)
            .map(|m| m.1)
            .collect();
        let y_final = settled.iter().sum::<f64>() / settled.len() as f64;
        assert_rel("DOB settled value", y_final, STEP_NM, 0.03);
        let rise = mean.iter().filter(|(t, _)| *t < window);
        let tau = rise.map(|(_, y)| 1.0 - y / y_final).sum::<f64>() * period;
        assert_rel("DOB τ, the rig's sensors", tau, 1.0 / g, 0.05);
    }
}

#[test]
fn momentum_residual_is_the_true_torque_through_a_first_order_lag() {
    // Ideal sensors, the 1 % of the step. The rectangle rule's pole 1 − KT instead
    // of e^(−KT) shortens the lag by KT/2 = 0.8 % at K = 62.8, worth at most 0.3 % of the step.
    for k in [20.0, 62.8, 200.0] {
        let settings = EstimatorSettings {
            momentum_gain_per_s: k,
            ..EstimatorSettings::default()
        };
        let rec = torque_step(SensorParams::ideal(), &settings);
        let mut filtered = 0.0;
        let mut worst: f64 = 0.0;
        for (i, (_, truth, e)) in rec.iter().enumerate() {
            // The true T_o through e^(−K t) exactly, the torque held over each period.
            if i > 0 {
                filtered += (1.0 - (-k * rec[1].0).exp()) * (truth - filtered);
            }
            worst = worst.max((e[2] - filtered).abs());
        }
        assert_within(
            "momentum residual − filtered T_o",
            worst,
            0.0,
            0.01 * STEP_NM,
        );
    }
}

#[test]
fn kalman_gain_solves_its_riccati_equation() {
    let w = WinchParams::default();
    for sensors in [SensorParams::default(), SensorParams::ideal()] {
        let hats = Identified::from_truth(&w, &sensors, &Default::default());
        for drift in [0.005, 0.05, 0.5] {
            let d = KalmanDesign::new(&hats, &sensors, TorqueSource::Current, drift).unwrap();
            // The fixed point, to the iteration's 1e-13 stopping rule.
            assert_within("Riccati residual", d.riccati_residual(), 0.0, 1e-10);
            // The gain is P Hᵀ (H P Hᵀ + R)⁻¹ of that P.
            let h = d.observation;
            let s = h * d.prior_covariance * h.transpose() + d.measurement_noise;
            let k = d.prior_covariance * h.transpose() * s.try_inverse().unwrap();
            assert_within("gain", (k - d.gain).norm() / d.gain.norm(), 0.0, 1e-12);
            // The error dynamics (I − KH)Φ are stable: every eigenvalue inside the unit circle.
            let a = (nalgebra::Matrix3::identity() - d.gain * h) * d.transition;
            for z in a.complex_eigenvalues().iter() {
                assert_within("|eigenvalue|", z.norm(), 0.0, 1.0 - 1e-9);
            }
        }
    }
}

#[test]
fn eq5_in_the_arena_is_the_loops_own_detector() {
    let run = est::run_scenario(
        ArenaScenario::Drag,
        &EstimatorSettings::default(),
        SensorParams::default(),
    )
    .unwrap();
    for (s, e) in run.samples.iter().zip(&run.estimates) {
        assert_eq!(e[0].to_bits(), s.detected_manual_torque_nm.to_bits());
    }
}

#[test]
fn static_friction_hides_a_small_push_from_every_estimator() {
    // Half the static friction at rest: the weight never moves, so every estimator misses
    // the push (bias ≈ −push) within its noise; none is a force sensor.
    let t = est::table(
        ArenaScenario::BelowStatic,
        &EstimatorSettings::default(),
        SensorParams::default(),
    )
    .unwrap();
    let push = 0.5 * WinchParams::default().coulomb_static_nm;
    for row in &t.rows {
        let m = row.metrics;
        let noise = m.noise_rms_nm.unwrap();
        assert_abs(&row.name, m.bias_nm.unwrap(), -push, 3.0 * noise + 1e-4);
    }
}

#[test]
fn momentum_observer_sees_the_post_at_joint_1_and_not_at_joint_2() {
    let t = est::arm_arena(&EstimatorSettings::default(), SensorParams::default()).unwrap();
    let row = |id: &str| t.rows.iter().find(|r| r.id == id).unwrap().metrics;
    let j1 = row("momentum-joint1");
    let j2 = row("momentum-joint2");
    // Joint 1: above the threshold within 10 ms of contact, and not before it.
    assert_within(
        "detection delay, joint 1",
        j1.detection_delay_s.unwrap(),
        0.0,
        0.01,
    );
    assert_within(
        "peak before contact, joint 1",
        j1.peak_before_contact_nm.unwrap(),
        0.0,
        COLLISION_THRESHOLD_NM,
    );
    // Joint 2: the post loads link 1 only, so J₂ᵀF = 0 and the residual never crosses.
    assert_eq!(j2.detection_delay_s, None, "momentum observer at joint 2");
    // And the observer is faster than eq. (6), which waits for the 10 Hz filter.
    let eq6 = row("eq6-joint1").detection_delay_s.unwrap();
    assert!(
        j1.detection_delay_s.unwrap() < eq6,
        "momentum {j1:?} vs eq. (6) {eq6}"
    );
}

#[test]
fn arena_settings_are_refused_by_name_with_their_range() {
    let bad = EstimatorSettings {
        dob_bandwidth_rad_s: 5000.0,
        ..EstimatorSettings::default()
    };
    let e = est::table(ArenaScenario::Fig7aStep, &bad, SensorParams::default()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "dob_bandwidth_rad_s must be in [1, 1000], got 5000"
    );
    let bad = EstimatorSettings {
        kalman_drift_nm_per_sqrt_s: f64::NAN,
        ..EstimatorSettings::default()
    };
    let e = est::table(ArenaScenario::Drag, &bad, SensorParams::default()).unwrap_err();
    assert!(e.to_string().contains("kalman_drift_nm_per_sqrt_s"), "{e}");
    assert_eq!(EstimatorKind::ALL.len(), 4);
}

/// The bare rig's truth (no auxiliary weight).
fn truth() -> [f64; 4] {
    let w = WinchParams::default();
    [
        w.rig_inertia_kg_m2(),
        w.viscous_nm_s_per_rad,
        w.coulomb_dynamic_nm,
        w.gravity_torque_nm(),
    ]
}

#[test]
fn identification_with_ideal_sensors_recovers_the_rig_within_half_a_percent() {
    for waveform in [Waveform::Multisine, Waveform::Chirp] {
        for known in [None, Some(0.1)] {
            let x = Experiment {
                excitation: Excitation {
                    waveform,
                    ..Excitation::default()
                },
                sensors: SensorParams::ideal(),
                known_mass_kg: known,
                ..Experiment::default()
            };
            let r = identify(&x).unwrap();
            let v = r.value;
            let got = [
                v.inertia_kg_m2,
                v.viscous_nm_s_per_rad,
                v.coulomb_nm,
                v.gravity_nm,
            ];
            for ((name, g), t) in ["J", "F_b", "F_c", "g"].iter().zip(got).zip(truth()) {
                assert_rel(name, g, t, 0.005);
            }
            if known.is_some() {
                assert_rel("K_t", v.torque_constant_nm_per_a, 0.113, 0.005);
            }
        }
    }
}

/// Over noise seeds the identified values are accurate, but their standard errors understate
/// the spread: a named deviation, found in issue 26 (a trial of another noise generator moved
/// this test's nominal J to 3.1 standard errors). The least-squares errors assume independent
/// residuals; the likely reason (not yet confirmed by an independent model) is that the current
/// monitor's aliased PWM ripple and the A/D's quantisation are not independent from one period
/// to the next. Measured over seeds 1-20 and both waveforms: the worst errors J 0.88 %, F_b
/// 4.5 %, F_c 2.1 %, g 0.15 %, K_t 0.10 %; the errors over the standard errors have an RMS of
/// 2.4 (J), 2.2 (F_b), 2.1 (F_c), 2.8 (g), 35 of 160 beyond 3 (the trial generator: 0.63, 6.0,
/// 3.1, 0.21, 0.19 % and RMS 1.8-3.0). This test once asserted 3 standard errors for seed 1,
/// which holds for that seed only.
#[test]
fn identification_with_the_rigs_sensors_is_accurate_and_its_standard_errors_understate_the_spread()
{
    // Each tolerance: the worst error over the 20 seeds (of either generator), rounded up.
    let within = [0.01, 0.09, 0.05, 0.003];
    let mut z_sq = Vec::new();
    for seed in 1..=4 {
        for waveform in [Waveform::Multisine, Waveform::Chirp] {
            let mut x = Experiment {
                excitation: Excitation {
                    waveform,
                    ..Excitation::default()
                },
                known_mass_kg: Some(0.1),
                ..Experiment::default()
            };
            x.sensors.noise_seed = seed;
            let r = identify(&x).unwrap();
            let (v, s) = (r.value, r.std);
            let got = [
                (v.inertia_kg_m2, s.inertia_kg_m2),
                (v.viscous_nm_s_per_rad, s.viscous_nm_s_per_rad),
                (v.coulomb_nm, s.coulomb_nm),
                (v.gravity_nm, s.gravity_nm),
            ];
            let names = ["J", "F_b", "F_c", "g"];
            for (k, ((name, (g, sd)), t)) in names.iter().zip(got).zip(truth()).enumerate() {
                assert_rel(&format!("{name}, seed {seed}"), g, t, within[k]);
                // The standard errors themselves under 1.5 % of each value (a 20 s record).
                assert_within(
                    &format!("{name}'s standard error"),
                    sd / t.abs(),
                    0.0,
                    0.015,
                );
                z_sq.push(((g - t) / sd).powi(2));
            }
            assert_rel("K_t", v.torque_constant_nm_per_a, 0.113, 0.003);
        }
    }
    // The deviation: the spread is about twice the standard errors (an RMS of 1, were they
    // right). Between 1.3 and 4 for these 32 values (2.3 measured).
    let rms = (z_sq.iter().sum::<f64>() / z_sq.len() as f64).sqrt();
    assert_within("RMS of the errors in standard errors", rms, 1.3, 4.0);
}

#[test]
fn static_friction_is_not_identifiable_from_sliding_data() {
    let e = identify_with_static_friction(&Experiment::default()).unwrap_err();
    assert!(
        matches!(
            e,
            IdentifyError::NotIdentifiable {
                parameter: "static friction",
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn an_excitation_that_cannot_identify_is_refused_with_its_reason() {
    // Too strong: 9.5 A (1.07 N m) saturates the amplifier, the tacho's A/D or reaches a
    // stop: refused if too little is left, else cut short with a note saying where.
    let x = Experiment {
        excitation: Excitation {
            amplitude_a: 9.5,
            ..Excitation::default()
        },
        ..Experiment::default()
    };
    let said = match identify(&x) {
        Err(e) => e.to_string(),
        Ok(r) => r.notes.join("; "),
    };
    assert!(
        ["amplifier", "saturated", "stop"]
            .iter()
            .any(|w| said.contains(w)),
        "{said}"
    );
    // Too weak to break static friction (0.05 A is 5.7 mN m, under the 11.8 mN m level) with
    // no position loop: the weight slides under gravity one way only, and Coulomb friction
    // cannot be told from gravity without a reversal.
    let x = Experiment {
        excitation: Excitation {
            amplitude_a: 0.05,
            stiffness_a_per_rad: 0.0,
            damping_a_s_per_rad: 0.0,
            duration_s: 2.5,
            ..Excitation::default()
        },
        ..Experiment::default()
    };
    let e = identify(&x).unwrap_err().to_string();
    assert!(
        e.contains("cannot be identified") || e.contains("usable"),
        "{e}"
    );
    // Out of range, by name.
    let x = Experiment {
        excitation: Excitation {
            high_hz: 0.1,
            ..Excitation::default()
        },
        ..Experiment::default()
    };
    assert_eq!(
        identify(&x).unwrap_err().to_string(),
        "high_hz must be in [0.2, 20], got 0.1"
    );
}

#[test]
fn an_excitation_that_clips_the_tacho_is_cut_where_it_clips() {
    // No position loop: gravity (0.098 N m on 1.5e-4 kg m²) takes the weight past the tacho
    // A/D's 66 rad/s at about 0.1 s, long before a stop (0.96 s). A clipped θ̇ would enter
    // the regression as if true, so the record ends there, and 0.1 s is too short.
    let x = Experiment {
        excitation: Excitation {
            stiffness_a_per_rad: 0.0,
            damping_a_s_per_rad: 0.0,
            ..Excitation::default()
        },
        ..Experiment::default()
    };
    let e = identify(&x).unwrap_err().to_string();
    assert!(e.contains("the velocity A/D saturated at 0.1"), "{e}");
}

#[test]
fn a_record_with_no_hand_identifies_as_the_experiment_does() {
    // The same regression on the same record: bit for bit.
    let x = Experiment::default();
    let rec = run_excitation(&x.excitation, WinchParams::default(), x.sensors).unwrap();
    let from_record = identify_record(&rec, WinchParams::default(), x.sensors).unwrap();
    assert_eq!(from_record.value, identify(&x).unwrap().value);
    // With the 0.1 kg weight hung (its mass stated, so its pull known): the whole rig's Ĵ and
    // the main weight's ĝ, each within 3 standard errors.
    let hung = WinchParams::with_aux_weight();
    let rec = run_excitation(&x.excitation, hung, x.sensors).unwrap();
    let r = identify_record(&rec, hung, x.sensors).unwrap();
    assert_abs(
        "J with the weight",
        r.value.inertia_kg_m2,
        hung.rig_inertia_kg_m2(),
        3.0 * r.std.inertia_kg_m2,
    );
    assert_abs(
        "g of the main weight",
        r.value.gravity_nm,
        hung.gravity_torque_nm(),
        3.0 * r.std.gravity_nm,
    );
}

/// A drag under eq. (16): the motor's current is the law's output αĴθ̈ + βF̂_bθ̇ + γF̂_c + δĝ
/// and the hand supplies the rest of the torque, so least squares on the current returns the
/// law's share (αJ, βF_b, γF_c, δg), not the rig.
///
/// Tolerances, from one mechanism: the law reads θ̈ and θ̇ through the 10 Hz filter (τ = 16
/// ms), the regression the 20 Hz zero-phase filtered tacho, so each of the law's terms lags
/// the regression's signals by τ and leaks into the column of the next derivative (−βF_bτ into
/// the inertia column, about αJτω² into the viscous one at the drag's ω), and the Coulomb
/// term switches late at reversals. With α = 0 there is no inertia term to leak: 5 % of J for
/// Ĵ, 5 % for F̂_b and F̂_c, 1 % for ĝ (a constant, filtered alike). With α = 0.5 the inertia
/// term's leak into F̂_b is 0.125 F_b on this drag (measured): 10 % of J, 20 % of F_b, 10 % of
/// F_c, 1 %.
#[test]
fn a_drag_under_the_assist_law_identifies_the_laws_share_not_the_rig() {
    let sensors = SensorParams::default();
    // The tolerances in shares of the rig's value. γ = 0.5's F_c reads low: 0.425 ± 0.024 of
    // F_c over noise seeds 1-20 (0.374-0.481; 0.444 for the nominal seed; found in issue 26,
    // where another noise generator's nominal seed read 0.385), so its tolerance is 0.15, not
    // 0.10. Why is not yet confirmed; the suspect is the
    // law's Coulomb term, which switches with the filtered velocity's sign, lagging each
    // reversal.
    let cases = [
        ([0.0, 0.5, 1.0, 1.0], [0.05, 0.05, 0.05, 0.01]),
        ([0.5, 0.8, 0.5, 1.0], [0.10, 0.20, 0.15, 0.01]),
    ];
    for (gains, tolerances) in cases {
        let [a, b, c, d] = gains;
        let params = LoopParams {
            law: AssistLaw::Variable(Compensation::new(a, b, c, d)),
            ..ArenaScenario::Drag.loop_params(sensors)
        };
        let mut lp = ClosedLoop::new(params).unwrap();
        let period = sensors.control_period_s;
        let mut samples = Vec::new();
        let n = (ArenaScenario::Drag.duration_s() / period).round() as usize;
        for k in 0..n {
            let hand = ArenaScenario::Drag.hand(&params.winch, k as f64 * period);
            lp.step_recording(hand, period, |s| samples.push(*s));
        }
        let rec = Record::of_samples(&samples, period, lp.hats().torque_constant_nm_per_a);
        let r = identify_record(&rec, params.winch, sensors).unwrap();
        let v = r.value;
        let got = [
            (v.inertia_kg_m2, r.std.inertia_kg_m2),
            (v.viscous_nm_s_per_rad, r.std.viscous_nm_s_per_rad),
            (v.coulomb_nm, r.std.coulomb_nm),
            (v.gravity_nm, r.std.gravity_nm),
        ];
        for (k, name) in ["Ĵ = αJ", "F̂_b = βF_b", "F̂_c = γF_c", "ĝ = δg"]
            .iter()
            .enumerate()
        {
            let (t, (x, sd)) = (truth()[k], got[k]);
            assert_abs(name, x, gains[k] * t, tolerances[k] * t.abs());
            if (1.0 - gains[k]).abs() > 2.0 * tolerances[k] {
                // Where the share and the rig are told apart by more than the tolerance: nearer
                // the share, and far outside the standard errors, which assume the model fits
                // and do not cover the hand.
                assert!(
                    (x - gains[k] * t).abs() < (x - t).abs(),
                    "{name}: {x} vs {t}"
                );
                assert!((x - t).abs() > 10.0 * sd, "{name}: {x} ± {sd} vs {t}");
            }
        }
    }
}

#[test]
fn a_bad_record_is_refused_by_name() {
    let record = |n_omega: usize, n_current: usize| Record {
        period_s: 0.00026,
        omega_rad_s: vec![0.0; n_omega],
        current_a: vec![0.0; n_current],
        note: None,
    };
    let refusal = |r: &Record| {
        identify_record(r, WinchParams::default(), SensorParams::default())
            .unwrap_err()
            .to_string()
    };
    let e = refusal(&record(10, 9));
    assert!(e.contains("one of each per period"), "{e}");
    // An empty record (a run just reset) and a weight that never moved: nothing to identify
    // from, and it says so (not a panic).
    for r in [record(0, 0), record(10, 10)] {
        let e = refusal(&r);
        assert!(e.contains("at rest"), "{e}");
    }
}
