//! Many runs at once: the nonlinear α-β map of 40 × 40 cells of Fig. 9(b)'s 8 s release
//! (12,800 simulated seconds) on every core, as `power-assist stability-map --nonlinear
//! --alpha-steps 40 --beta-steps 40` runs it.

use criterion::{criterion_main, Criterion, Throughput};
use power_assist::closed_loop::LoopParams;
use power_assist::stability::{map_cells, MAP_ALPHA_MAX, MAP_BETA_MAX};

fn map(c: &mut Criterion) {
    let steps = 40;
    let grid = |max: f64| (0..steps).map(move |i| max * i as f64 / (steps - 1) as f64);
    let points: Vec<(f64, f64)> = grid(MAP_BETA_MAX)
        .flat_map(|b| grid(MAP_ALPHA_MAX).map(move |a| (a, b)))
        .collect();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let base = LoopParams::default();
    let mut g = c.benchmark_group("stability_map");
    g.sample_size(10);
    // Throughput in "elements" = simulated seconds (1,600 cells × 8 s).
    g.throughput(Throughput::Elements(
        points.len() as u64 * power_assist::experiments::SWEEP_RUN_S as u64,
    ));
    g.bench_function(format!("nonlinear_40x40_on_{threads}_threads"), |b| {
        b.iter(|| {
            map_cells(&base, &points, threads)
                .expect("valid cells")
                .len()
        })
    });
    g.finish();
}

// criterion's macro defines an undocumented function.
#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::map);
}
use group::benches;
criterion_main!(benches);
