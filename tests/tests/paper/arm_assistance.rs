//! Sec. 2.3 and 3.2 on a 2-link arm: the virtual manipulator of eq. (18) makes the arm move as
//! an arm with other link masses; the per-joint detector of eq. (6) sees a collision in the
//! middle of link 1 where a tip force sensor reads nothing; the tip's apparent mass shrinks.

use nalgebra::Vector2;
use paper_tests::assert_rel;
use power_assist::arm::{
    ApparentMass, Arm, ArmInput, ArmParams, ArmPlant, JointMatrix, JointVector,
};
use power_assist::arm_loop::{self as al, ArmLaw, ArmLoopParams, Load, VirtualArm};
use power_assist::sensors::SensorParams;

fn frictionless_coulomb() -> ArmParams {
    let mut p = ArmParams::two_link();
    for l in &mut p.links {
        l.coulomb_nm = 0.0;
        l.static_coulomb_nm = Some(0.0);
    }
    p
}

#[test]
fn the_assisted_arm_moves_as_the_virtual_arm() {
    // α_l = δ_l = 0.6, β = 0.5: the virtual arm has 40 % of each link's mass and half the
    // viscous friction. The same spring pulls both tips towards the same point.
    let (alpha, beta) = (0.6, 0.5);
    let arm_params = frictionless_coulomb();
    // `uniform` compensates the coupling terms too, as the directly simulated virtual arm has them.
    let law = VirtualArm::uniform(alpha, beta, 0.0, alpha);
    let params = ArmLoopParams {
        arm: arm_params.clone(),
        sensors: SensorParams::ideal(),
        ..ArmLoopParams::two_link(ArmLaw::Virtual(law))
    };
    let anchor = Vector2::new(0.3, -0.2);
    let spring = Load::Spring {
        link: 1,
        s_m: 0.3,
        anchor,
        anchor_velocity: Vector2::zeros(),
        stiffness_n_per_m: 50.0,
        damping_n_s_per_m: 2.0,
    };
    let assisted = al::run_arm(params.clone(), 1.0, |_| vec![spring]).unwrap();

    // The virtual arm simulated directly: masses (1 − α) M_l, viscous (1 − β) F_b, no motor.
    let mut vp = arm_params.clone();
    for l in &mut vp.links {
        *l = l.scaled(1.0 - alpha);
        l.viscous_nm_s_per_rad *= 1.0 - beta;
    }
    let virt = Arm::new(vp).unwrap();
    let mut plant = ArmPlant::new(virt.clone(), JointVector::from_row_slice(&params.q0));
    let h = params.sensors.control_period_s / f64::from(params.sensors.substeps);
    let mut worst: f64 = 0.0;
    for k in 1..assisted.len() {
        for _ in 0..params.sensors.substeps {
            let st = *plant.state();
            let p = virt.point(&st.q, 1, 0.3);
            let v = virt.point_jacobian(&st.q, 1, 0.3) * st.qd;
            let f = 50.0 * (anchor - p) - 2.0 * v;
            plant.step(
                &ArmInput {
                    motor: JointVector::zeros(),
                    motor_per_accel: JointMatrix::zeros(),
                    external: virt.external_torques(&st.q, 1, 0.3, f),
                },
                h,
            );
        }
        if k + 1 < assisted.len() {
            let next = &assisted[k + 1];
            worst = worst.max((next.q - plant.state().q).abs().max());
        }
    }
    // Same trajectory within 5 mrad over 1 s of a 0.5 rad swing: the only difference is that
    // the assisted arm's motor torque is held over each 0.26 ms period.
    assert!(
        worst < 5e-3,
        "assisted and virtual arms part by {worst} rad"
    );
    let moved = (assisted.last().unwrap().q - assisted[0].q).abs().max();
    assert!(moved > 0.1, "the spring moved the arm ({moved} rad)");
}

#[test]
fn the_virtual_manipulator_lightens_hand_guiding() {
    let (peak_g, rms_g, _) = al::hand_guiding(ArmLaw::GravityOnly).unwrap();
    let (peak_v, rms_v, s) =
        al::hand_guiding(ArmLaw::Virtual(VirtualArm::uniform(0.7, 0.8, 1.0, 1.0))).unwrap();
    // Removing 70 % of the link masses, 80 % of viscous and all Coulomb friction: at least
    // halves the hand's effort.
    eprintln!("hand guiding RMS: gravity only {rms_g:.3} N, virtual {rms_v:.3} N");
    assert!(rms_v < 0.5 * rms_g, "RMS {rms_v} vs {rms_g}");
    assert!(peak_v < 0.7 * peak_g, "peak {peak_v} vs {peak_g}");
    assert!(s.iter().all(|x| x.q.iter().all(|v| v.is_finite())));
}

#[test]
fn a_collision_in_the_middle_of_link_1_is_seen_at_joint_1_only() {
    let s = al::collision().unwrap();
    let hit: Vec<_> = s.iter().filter(|x| x.external[0].abs() > 1e-3).collect();
    assert!(!hit.is_empty(), "link 1 reaches the post");
    // A force on link 1 loads joint 1 only (Jᵀ F has no joint-2 row for link 1), and a tip
    // force sensor reads nothing, ever.
    assert!(s.iter().all(|x| x.external[1].abs() < 1e-12));
    assert!(s.iter().all(|x| x.tip_sensor_n.norm() == 0.0));
    // Resting on the post (the last 0.5 s, the filter long settled), joint 1's T̂_o is the
    // post's torque within 5 % and joint 2's is under 5 % of it.
    let tail: Vec<_> = s.iter().filter(|x| x.t_s > 1.5).collect();
    let mean = |i: usize, det: bool| {
        tail.iter()
            .map(|x| if det { x.detected[i] } else { x.external[i] })
            .sum::<f64>()
            / tail.len() as f64
    };
    let (true1, det1, det2) = (mean(0, false), mean(0, true), mean(1, true));
    // Half of link 1's weight torque, ½ m₁ g c₁ cos θ₁ ≈ 0.43 N m at the post, less what joint
    // 1's static friction (up to 0.06 N m) takes: at least 0.3 N m.
    assert!(
        true1.abs() > 0.3,
        "the post carries half of link 1's weight torque: {true1}"
    );
    assert_rel("detected collision torque at joint 1", det1, true1, 0.05);
    assert!(
        det2.abs() < 0.05 * det1.abs(),
        "joint 2 sees {det2} vs joint 1 {det1}"
    );
}

#[test]
fn the_tip_feels_lighter_on_the_assisted_arm_and_singular_when_stretched() {
    let arm = Arm::new(ArmParams::two_link()).unwrap();
    let q = JointVector::from_row_slice(&[-1.0, 1.2, 0.0, 0.0, 0.0, 0.0]);
    let m = arm.dynamics(&q, &JointVector::zeros()).mass_matrix;
    let virt = arm
        .with_scaled_links(&[0.3, 0.3])
        .dynamics(&q, &JointVector::zeros())
        .mass_matrix;
    let (
        ApparentMass::Ellipse {
            major_kg: a,
            minor_kg: b,
            ..
        },
        ApparentMass::Ellipse {
            major_kg: va,
            minor_kg: vb,
            ..
        },
    ) = (arm.apparent_mass(&q, &m), arm.apparent_mass(&q, &virt))
    else {
        panic!("a bent arm has an ellipse");
    };
    assert!(a >= b && va >= vb);
    // Masses scale linearly: 30 % of each link's mass gives 30 % of the apparent mass.
    assert_rel("assisted major axis", va, 0.3 * a, 1e-9);
    // Stretched straight, the arm cannot move its tip along itself: singular, not huge.
    let straight = JointVector::from_row_slice(&[-1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let ms = arm.dynamics(&straight, &JointVector::zeros()).mass_matrix;
    assert_eq!(arm.apparent_mass(&straight, &ms), ApparentMass::Singular);
    // One link: a rank-one mobility, singular as well.
    let one = Arm::new(ArmParams {
        links: vec![ArmParams::two_link().links[0]],
        ..ArmParams::two_link()
    })
    .unwrap();
    let m1 = one.dynamics(&q, &JointVector::zeros()).mass_matrix;
    assert_eq!(one.apparent_mass(&q, &m1), ApparentMass::Singular);
}

#[test]
fn constant_gain_per_joint_multiplies_the_hands_torque() {
    // Eq. (14) with G = 2 at both joints, realistic sensors: a constant tip force moves the
    // arm further than gravity compensation alone does.
    let pull = |law: ArmLaw| {
        let p = ArmLoopParams::two_link(law);
        let s = al::run_arm(p, 0.5, |_| {
            vec![Load::Spring {
                link: 1,
                s_m: 0.3,
                anchor: Vector2::new(2.0, -0.3),
                anchor_velocity: Vector2::zeros(),
                stiffness_n_per_m: 2.0,
                damping_n_s_per_m: 0.0,
            }]
        })
        .unwrap();
        (s.last().unwrap().q - s[0].q).norm()
    };
    let base = pull(ArmLaw::GravityOnly);
    let gained = pull(ArmLaw::Gain { gains: [2.0; 6] });
    assert!(
        gained > 1.3 * base,
        "G = 2 moved {gained} rad vs {base} rad"
    );
}

/// One sensor chain serves the winch and every arm joint: each field of `SensorParams` either
/// changes the arm's run (it is honoured) or is refused by name (the motor's K_t and current
/// limit, which an arm sets per link). Before, the arm ignored 9 of the chain's fields.
#[test]
#[expect(
    clippy::too_many_lines,
    reason = "a table: one case per field of SensorParams"
)]
fn every_sensor_field_is_honoured_or_refused_by_the_arm() {
    // Ripple and noise on, so that the fields that shape them matter too.
    let base_sensors = SensorParams {
        tacho_ripple_fraction: 0.05,
        velocity_noise_rad_s: 0.05,
        accel_noise_rad_s2: 1.0,
        ..SensorParams::default()
    };
    let run = |sensors: SensorParams| -> Result<ArmSampleDigest, String> {
        let params = ArmLoopParams {
            sensors,
            q0: [-1.2, 1.6, 0.0, 0.0, 0.0, 0.0],
            qd0: [0.5, -0.3, 0.0, 0.0, 0.0, 0.0],
            ..ArmLoopParams::two_link(ArmLaw::Virtual(VirtualArm::uniform(0.5, 0.5, 1.0, 0.8)))
        };
        let s = al::run_arm(params, 0.3, |_| Vec::new()).map_err(|e| e.to_string())?;
        let last = s.last().unwrap();
        Ok([
            last.q[0],
            last.q[1],
            last.detected[0],
            last.detected[1],
            last.motor[0],
        ])
    };
    let base = run(base_sensors).unwrap();
    let b = base_sensors;
    let variants: Vec<(&str, SensorParams)> = vec![
        ("ideal", SensorParams { ideal: true, ..b }),
        (
            "cutoff_hz",
            SensorParams {
                cutoff_hz: 5.0,
                ..b
            },
        ),
        (
            "tacho_ripple_fraction",
            SensorParams {
                tacho_ripple_fraction: 0.1,
                ..b
            },
        ),
        (
            "tacho_ripple_cycles_per_rev",
            SensorParams {
                tacho_ripple_cycles_per_rev: 7.0,
                ..b
            },
        ),
        (
            "velocity_noise_rad_s",
            SensorParams {
                velocity_noise_rad_s: 0.5,
                ..b
            },
        ),
        (
            "accel_noise_rad_s2",
            SensorParams {
                accel_noise_rad_s2: 10.0,
                ..b
            },
        ),
        (
            "noise_seed",
            SensorParams {
                noise_seed: 99,
                ..b
            },
        ),
        (
            "differentiator_time_constant_s",
            SensorParams {
                differentiator_time_constant_s: 0.01,
                ..b
            },
        ),
        (
            "differentiator_gain",
            SensorParams {
                differentiator_gain: 1.1,
                ..b
            },
        ),
        (
            "velocity_limit_rad_s",
            SensorParams {
                velocity_limit_rad_s: 0.2,
                ..b
            },
        ),
        (
            "accel_limit_rad_s2",
            SensorParams {
                accel_limit_rad_s2: 1.0,
                ..b
            },
        ),
        (
            "converter_bits",
            SensorParams {
                converter_bits: 8,
                ..b
            },
        ),
        (
            "dac_limit_v",
            SensorParams {
                dac_limit_v: 1.0,
                ..b
            },
        ),
        (
            "dac_offset_lsb",
            SensorParams {
                dac_offset_lsb: 0.5,
                ..b
            },
        ),
        (
            "pwm_ripple_a",
            SensorParams {
                pwm_ripple_a: 0.5,
                ..b
            },
        ),
        (
            "pwm_frequency_hz",
            SensorParams {
                pwm_frequency_hz: 17.0e3,
                ..b
            },
        ),
        (
            "current_noise_a",
            SensorParams {
                current_noise_a: 0.5,
                ..b
            },
        ),
        (
            "amplifier_gain_a_per_v",
            SensorParams {
                amplifier_gain_a_per_v: 2.0,
                ..b
            },
        ),
        (
            "control_period_s",
            SensorParams {
                control_period_s: 0.5e-3,
                ..b
            },
        ),
        ("substeps", SensorParams { substeps: 2, ..b }),
    ];
    // The stability lab's chain options: the roll-off and the 4th-order filter live in the
    // shared chain, so the arm honours them too.
    let variants = variants.into_iter().chain([
        (
            "differentiator_rolloff_hz",
            SensorParams {
                differentiator_rolloff_hz: 15.0,
                ..b
            },
        ),
        (
            "filter_order",
            SensorParams {
                filter_order: 4,
                ..b
            },
        ),
    ]);
    for (name, sensors) in variants {
        let got = run(sensors).unwrap_or_else(|e| panic!("{name} refused: {e}"));
        assert!(got != base, "{name} changes nothing in the arm's run");
    }
    // The computation delay is a winch option (the stability lab): the arm refuses it by name.
    let e = run(SensorParams {
        delay_samples: 4,
        ..b
    })
    .unwrap_err();
    assert!(e.contains("delay_samples"), "{e}");
    for (name, sensors) in [
        (
            "torque_constant_nm_per_a",
            SensorParams {
                torque_constant_nm_per_a: 0.2,
                ..b
            },
        ),
        (
            "current_limit_a",
            SensorParams {
                current_limit_a: 5.0,
                ..b
            },
        ),
    ] {
        let e = run(sensors).unwrap_err();
        assert!(e.contains("set per link"), "{name}: {e}");
    }
}

type ArmSampleDigest = [f64; 5];
