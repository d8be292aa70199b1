//! Eqs. (6) and (19): the n-link arm's inertia matrix, coupling terms and gravity. Checked
//! against the kinetic energy computed independently from link velocities, the skew-symmetry
//! of Ṁ − 2C, energy conservation, the textbook 2-link closed form and the 1-DOF winch.

use paper_tests::{assert_abs, assert_rel};
use power_assist::arm::{Arm, ArmInput, ArmParams, ArmPlant, JointMatrix, JointVector, Link};
use power_assist::plant::WinchParams;

fn jv(xs: &[f64]) -> JointVector {
    let mut v = JointVector::zeros();
    for (i, x) in xs.iter().enumerate() {
        v[i] = *x;
    }
    v
}

fn frictionless(n: usize) -> ArmParams {
    let mut links = Vec::new();
    for i in 0..n {
        let l = 0.4 - 0.05 * i as f64;
        let m = 2.0 - 0.3 * i as f64;
        links.push(Link {
            length_m: l,
            mass_kg: m,
            com_m: 0.45 * l,
            inertia_kg_m2: m * l * l / 12.0,
            viscous_nm_s_per_rad: 0.0,
            coulomb_nm: 0.0,
            static_coulomb_nm: None,
            torque_constant_nm_per_a: 2.0,
            current_limit_a: 10.0,
        });
    }
    ArmParams {
        gravity_m_s2: 9.81,
        links,
    }
}

const STATES: [[f64; 6]; 3] = [
    [0.3, -1.1, 0.7, 0.2, -0.4, 1.3],
    [-1.2, 2.0, -0.3, 0.9, 0.1, -0.6],
    [2.5, 0.05, 1.9, -2.2, 0.6, 0.4],
];

#[test]
fn inertia_matrix_is_spd_and_matches_the_kinetic_energy_of_the_links() {
    for n in 1..=6 {
        let arm = Arm::new(frictionless(n)).unwrap();
        for st in STATES {
            let q = jv(&st[..n]);
            let qd = jv(&st.iter().rev().take(n).copied().collect::<Vec<_>>());
            let m = arm.dynamics(&q, &qd).mass_matrix;
            assert!((m - m.transpose()).abs().max() < 1e-14);
            assert!(m.cholesky().is_some(), "n = {n}: not positive definite");
            // Independent kinetic energy: link centre velocities by central differences of the
            // forward kinematics along θ̇, angular velocities as sums of joint rates.
            let h = 1e-6;
            let mut ke = 0.0;
            let mut omega = 0.0;
            for (l, link) in arm.params().links.iter().enumerate() {
                let v = (arm.point(&(q + qd * h), l, link.com_m)
                    - arm.point(&(q - qd * h), l, link.com_m))
                    / (2.0 * h);
                omega += qd[l];
                ke += 0.5 * link.mass_kg * v.norm_squared()
                    + 0.5 * link.inertia_kg_m2 * omega * omega;
            }
            // 1e-8 relative: the finite difference's truncation error.
            assert_rel(
                &format!("kinetic energy, n = {n}"),
                0.5 * qd.dot(&(m * qd)),
                ke,
                1e-8,
            );
        }
    }
}

#[test]
fn mdot_minus_two_c_is_skew_symmetric() {
    for n in 2..=6 {
        let arm = Arm::new(frictionless(n)).unwrap();
        for st in STATES {
            let q = jv(&st[..n]);
            let qd = jv(&st[6 - n..]);
            let (c, mdot) = arm.coriolis_matrix(&q, &qd);
            let s = mdot - 2.0 * c;
            // The Coriolis vector of the hot path equals C θ̇ (to 1e-8: central differences).
            let cor = arm.dynamics(&q, &qd).coriolis;
            assert!((c * qd - cor).abs().max() < 1e-7, "n = {n}");
            // 1e-7: the finite differences behind Ṁ and C.
            assert!(
                (s + s.transpose()).abs().max() < 1e-7,
                "n = {n}: {}",
                (s + s.transpose()).abs().max()
            );
        }
    }
}

#[test]
fn a_two_link_arm_matches_the_textbook_closed_form() {
    let p = frictionless(2);
    let arm = Arm::new(p.clone()).unwrap();
    let (l1, m1, c1, i1) = (
        p.links[0].length_m,
        p.links[0].mass_kg,
        p.links[0].com_m,
        p.links[0].inertia_kg_m2,
    );
    let (m2, c2, i2) = (
        p.links[1].mass_kg,
        p.links[1].com_m,
        p.links[1].inertia_kg_m2,
    );
    let g = p.gravity_m_s2;
    for st in STATES {
        let (q1, q2, qd1, qd2) = (st[0], st[1], st[2], st[3]);
        let d = arm.dynamics(&jv(&[q1, q2]), &jv(&[qd1, qd2]));
        // Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, Sec. 7.4.
        let m11 = m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2 * q2.cos()) + i1 + i2;
        let m12 = m2 * (c2 * c2 + l1 * c2 * q2.cos()) + i2;
        let m22 = m2 * c2 * c2 + i2;
        let h = -m2 * l1 * c2 * q2.sin();
        let cor = [h * (2.0 * qd1 * qd2 + qd2 * qd2), -h * qd1 * qd1];
        let grav = [
            (m1 * c1 + m2 * l1) * g * q1.cos() + m2 * c2 * g * (q1 + q2).cos(),
            m2 * c2 * g * (q1 + q2).cos(),
        ];
        let tol = 1e-12;
        assert_abs("M11", d.mass_matrix[(0, 0)], m11, tol);
        assert_abs("M12", d.mass_matrix[(0, 1)], m12, tol);
        assert_abs("M22", d.mass_matrix[(1, 1)], m22, tol);
        assert_abs("c1", d.coriolis[0], cor[0], tol);
        assert_abs("c2", d.coriolis[1], cor[1], tol);
        assert_abs("g1", d.gravity[0], grav[0], tol);
        assert_abs("g2", d.gravity[1], grav[1], tol);
    }
}

#[test]
fn energy_is_conserved_without_friction_or_input() {
    for n in [2, 4, 6] {
        let arm = Arm::new(frictionless(n)).unwrap();
        let mut plant = ArmPlant::new(arm, jv(&STATES[0][..n]));
        let e0 = plant.energy();
        let input = ArmInput {
            motor: JointVector::zeros(),
            motor_per_accel: JointMatrix::zeros(),
            external: JointVector::zeros(),
        };
        let mut worst: f64 = 0.0;
        let scale = plant
            .arm()
            .params()
            .links
            .iter()
            .map(|l| l.mass_kg * 9.81 * 0.4 * n as f64)
            .sum::<f64>();
        for _ in 0..(2.0 / 65e-6) as usize {
            plant.step(&input, 65e-6);
            worst = worst.max((plant.energy() - e0).abs());
        }
        // Semi-implicit Euler at 65 µs keeps the energy within 0.5 % of the arm's potential
        // energy scale over 2 s of a chaotic swing (it oscillates, it does not drift).
        assert!(
            worst < 5e-3 * scale,
            "n = {n}: energy error {worst} J of {scale} J"
        );
    }
}

#[test]
fn one_link_with_the_winchs_numbers_is_the_winch() {
    // The winch is a 1-link arm held horizontal: J = rotor + M r², gravity torque M g r.
    let w = WinchParams::default();
    let link = Link {
        length_m: w.drum_radius_m,
        mass_kg: w.main_mass_kg,
        com_m: w.drum_radius_m,
        inertia_kg_m2: w.rotor_inertia_kg_m2,
        viscous_nm_s_per_rad: w.viscous_nm_s_per_rad,
        coulomb_nm: w.coulomb_dynamic_nm,
        static_coulomb_nm: Some(w.coulomb_static_nm),
        torque_constant_nm_per_a: power_assist::paper::TORQUE_CONSTANT_NM_PER_A,
        current_limit_a: power_assist::paper::PEAK_CURRENT_A,
    };
    let arm = Arm::new(ArmParams {
        gravity_m_s2: w.gravity_m_s2,
        links: vec![link],
    })
    .unwrap();
    let d = arm.dynamics(&JointVector::zeros(), &JointVector::zeros());
    assert_rel("J", d.mass_matrix[(0, 0)], w.inertia_kg_m2(), 1e-12);
    // The arm's θ is counter-clockwise (raising), the winch's θ lowers: g(θ) flips sign.
    assert_rel("g", d.gravity[0], -w.gravity_torque_nm(), 1e-12);
    // Under the same net torque from rest both accelerate alike (eq. 1).
    let drive = 0.05;
    let qdd = arm.forward_dynamics(
        &JointVector::zeros(),
        &JointVector::zeros(),
        &jv(&[drive + d.gravity[0]]),
    );
    assert_rel("θ̈", qdd[0], drive / w.inertia_kg_m2(), 1e-12);
}

#[test]
fn bad_arm_descriptions_name_the_link_and_field() {
    type Edit = fn(&mut ArmParams);
    let cases: [(Edit, &str); 5] = [
        (
            |p| p.links[0].length_m = 0.0,
            "link 1: length_m must be in [0.001, 10], got 0",
        ),
        (
            |p| p.links[1].mass_kg = -2.0,
            "link 2: mass_kg must be > 0, got -2",
        ),
        (
            |p| p.links[1].com_m = 0.5,
            "link 2: com_m must be in [0, 0.3], got 0.5",
        ),
        (
            |p| p.links[0].inertia_kg_m2 = -1.0,
            "link 1: inertia_kg_m2 must be in [0, 1000], got -1",
        ),
        (
            |p| p.links[0].viscous_nm_s_per_rad = f64::NAN,
            "link 1: viscous_nm_s_per_rad must be a finite number",
        ),
    ];
    for (edit, msg) in cases {
        let mut p = ArmParams::two_link();
        edit(&mut p);
        assert_eq!(Arm::new(p).unwrap_err().to_string(), msg);
    }
    let mut p = ArmParams::two_link();
    p.links = vec![p.links[0]; 7];
    assert_eq!(
        Arm::new(p).unwrap_err().to_string(),
        "number of links must be in [1, 6], got 7"
    );
}
