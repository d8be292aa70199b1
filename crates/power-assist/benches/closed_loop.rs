//! Closed-loop speed: simulated seconds per wall second at the paper's 0.26 ms period.

use criterion::{criterion_main, Criterion, Throughput};
use power_assist::closed_loop::{ClosedLoop, Hand};
use power_assist::experiments;

fn closed_loop(c: &mut Criterion) {
    let sc = experiments::fig7('d').expect("fig7d");
    let mut g = c.benchmark_group("closed_loop");
    // One simulated second per iteration: throughput in "elements" = simulated seconds.
    g.throughput(Throughput::Elements(1));
    g.bench_function("fig7d_one_simulated_second", |b| {
        let mut lp = ClosedLoop::new(sc.params).expect("valid preset");
        b.iter(|| {
            lp.reset();
            lp.step(Hand::Free, 1.0);
            lp.sample().omega_rad_s
        })
    });
    // Each iteration a seed not drawn before (and past the kept seeds' room, noise.rs), so
    // that no sample is read from an earlier run: what a new loop costs the first time
    // (its construction included). The bench above reruns seed 1, whose samples are kept.
    g.bench_function("fig7d_first_run_of_its_seed", |b| {
        let mut seed = 1_000_000_u64;
        b.iter(|| {
            seed += 1;
            let mut params = sc.params;
            params.sensors.noise_seed = seed;
            let mut lp = ClosedLoop::new(params).expect("valid preset");
            lp.step(Hand::Free, 1.0);
            lp.sample().omega_rad_s
        })
    });
    // The same run without the current monitor's PWM ripple and switching noise: what the
    // sine, logarithm and square root those need per period cost (README, Performance).
    let mut quiet = sc.params;
    quiet.sensors.pwm_ripple_a = 0.0;
    quiet.sensors.current_noise_a = 0.0;
    g.bench_function("fig7d_without_monitor_ripple_and_noise", |b| {
        let mut lp = ClosedLoop::new(quiet).expect("valid preset");
        b.iter(|| {
            lp.reset();
            lp.step(Hand::Free, 1.0);
            lp.sample().omega_rad_s
        })
    });
    g.finish();
}

fn reproduce(c: &mut Criterion) {
    let mut g = c.benchmark_group("reproduce");
    g.sample_size(10);
    // The whole Sec. 4 table, including the three α sweeps.
    g.bench_function("all_experiments", |b| {
        b.iter(|| {
            power_assist::report::reproduce()
                .expect("presets are valid")
                .rows
                .len()
        })
    });
    g.finish();
}

// criterion's macro defines an undocumented function.
#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::closed_loop, super::reproduce);
}
use group::benches;
criterion_main!(benches);
