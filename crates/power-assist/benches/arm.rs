//! The arm: forward dynamics per call for 2, 4 and 6 links, and the 2-link closed loop in
//! simulated seconds per wall second.

use criterion::{criterion_main, BenchmarkId, Criterion, Throughput};
use power_assist::arm::{Arm, ArmParams, JointVector, Link};
use power_assist::arm_loop::{ArmLaw, ArmLoop, ArmLoopParams, VirtualArm};

fn arm(n: usize) -> Arm {
    let link = ArmParams::two_link().links[1];
    Arm::new(ArmParams {
        links: vec![Link { ..link }; n],
        ..ArmParams::two_link()
    })
    .expect("valid arm")
}

fn forward_dynamics(c: &mut Criterion) {
    let mut g = c.benchmark_group("arm_forward_dynamics");
    for n in [2, 4, 6] {
        let a = arm(n);
        let q = JointVector::from_row_slice(&[0.3, -0.7, 0.4, 0.2, -0.1, 0.5]);
        let qd = JointVector::from_row_slice(&[0.5, 0.1, -0.3, 0.2, 0.4, -0.2]);
        let tau = JointVector::from_row_slice(&[1.0, 0.5, 0.2, 0.1, 0.05, 0.02]);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| a.forward_dynamics(&q, &qd, &tau))
        });
    }
    g.finish();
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
    g.finish();
}

// criterion's macro defines an undocumented function.
#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::forward_dynamics, super::closed_loop);
}
use group::benches;
criterion_main!(benches);
