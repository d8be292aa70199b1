//! The arm: forward and inverse dynamics per call for 1 to 6 links, and the 2-link closed loop in
//! simulated seconds per wall second.

use criterion::{black_box, criterion_main, BenchmarkId, Criterion, Throughput};
use nalgebra::Vector2;
use power_assist::arm::{Arm, ArmParams, JointVector, Link};
use power_assist::arm_loop::{ArmLaw, ArmLoop, ArmLoopParams, Load, VirtualArm};

fn arm(n: usize) -> Arm {
    let link = ArmParams::two_link().links[1];
    Arm::new(ArmParams {
        links: vec![Link { ..link }; n],
        ..ArmParams::two_link()
    })
    .expect("valid arm")
}

/// The benchmark state (the first n entries of each).
fn state() -> (JointVector, JointVector, JointVector) {
    (
        JointVector::from_row_slice(&[0.3, -0.7, 0.4, 0.2, -0.1, 0.5]),
        JointVector::from_row_slice(&[0.5, 0.1, -0.3, 0.2, 0.4, -0.2]),
        JointVector::from_row_slice(&[1.0, 0.5, 0.2, 0.1, 0.05, 0.02]),
    )
}

/// Padding beyond n is zero, as the plant keeps it.
fn first(v: &JointVector, n: usize) -> JointVector {
    JointVector::from_fn(|i, _| if i < n { v[i] } else { 0.0 })
}

/// Forward dynamics (composite-rigid-body inertia, Newton-Euler bias, Cholesky), inverse
/// dynamics (Newton-Euler), and the Christoffel form's forward dynamics for comparison, at
/// every n from 1 to 6 (the sizes `cargo xtask bench-anchors` compares).
fn dynamics(c: &mut Criterion) {
    let (q, qd, tau) = state();
    type Call = fn(&Arm, &JointVector, &JointVector, &JointVector) -> JointVector;
    let groups: [(&str, Call); 3] = [
        ("arm_forward_dynamics", Arm::forward_dynamics),
        ("arm_inverse_dynamics", Arm::inverse_dynamics),
        (
            "arm_forward_dynamics_christoffel",
            Arm::forward_dynamics_christoffel,
        ),
    ];
    for (name, call) in groups {
        let mut g = c.benchmark_group(name);
        for n in 1..=6 {
            let a = arm(n);
            let (q, qd, x) = (first(&q, n), first(&qd, n), first(&tau, n));
            g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
                b.iter(|| call(&a, black_box(&q), black_box(&qd), black_box(&x)))
            });
        }
        g.finish();
    }
}

fn closed_loop(c: &mut Criterion) {
    let mut g = c.benchmark_group("arm_closed_loop");
    g.throughput(Throughput::Elements(1));
    let p = ArmLoopParams::two_link(ArmLaw::Virtual(VirtualArm::uniform(0.7, 0.8, 1.0, 1.0)));
    g.bench_function("two_link_one_simulated_second", |b| {
        let mut lp = ArmLoop::new(p.clone()).expect("valid");
        b.iter(|| {
            lp.reset();
            lp.step(&[], 1.0);
            lp.sample().q[0]
        })
    });
    // The same arm moved by a hand: a spring from an anchor that circles at 0.5 Hz pulls the
    // tip (the page's drag), so that the joints slide and no step sees the last one's state.
    g.bench_function("two_link_moved_by_a_hand_one_simulated_second", |b| {
        let mut lp = ArmLoop::new(p.clone()).expect("valid");
        b.iter(|| {
            lp.reset();
            for k in 0..1000 {
                let phase = std::f64::consts::TAU * 0.5 * f64::from(k) * 1e-3;
                let hand = Load::Spring {
                    link: 1,
                    s_m: 0.25,
                    anchor: Vector2::new(0.35 + 0.1 * phase.cos(), 0.1 * phase.sin()),
                    anchor_velocity: Vector2::new(-0.1 * phase.sin(), 0.1 * phase.cos())
                        * std::f64::consts::PI,
                    stiffness_n_per_m: 300.0,
                    damping_n_s_per_m: 10.0,
                };
                lp.step(&[hand], 1e-3);
            }
            lp.sample().q[0]
        })
    });
    g.finish();
}

// criterion's macro defines an undocumented function.
#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::dynamics, super::closed_loop);
}
use group::benches;
criterion_main!(benches);
