//! The engine study's costs: 4000 steps (1 s simulated at 0.25 ms) of the powertrain on its
//! three Berg mounts with the chassis following the recorded frame motion and the engine
//! excitation (scenes/engine_smooth_berg.toml, probes sampled as `truckdyn run` does, every
//! second step), and `modes` of the same scene (equilibrium, K, C, M, eigenproblems).
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::path::PathBuf;
use truckdyn::scene::Scene;

fn repo(p: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn bench(c: &mut Criterion) {
    let scene = Scene::load(&repo("scenes/engine_smooth_berg.toml")).unwrap();
    let mut g = c.benchmark_group("engine");
    g.sample_size(20);
    g.bench_function("one_second_berg_mounts_0_25ms", |b| {
        b.iter_batched(
            || scene.build().unwrap(),
            |(mut sim, mut probes)| {
                truckdyn::sim::run::run_simulation(
                    &mut sim,
                    &mut probes,
                    1.0,
                    scene.spec.run.output_dt_s,
                    &mut |_| {},
                )
                .unwrap();
                black_box(sim.time())
            },
            criterion::BatchSize::LargeInput,
        )
    });
    g.bench_function("modes_powertrain", |b| {
        b.iter(|| black_box(scene.modes("powertrain", 10.0, 1e-4).unwrap()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
