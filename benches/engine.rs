//! The engine study's costs: 4000 steps (1 s simulated at 0.25 ms) of the powertrain on its
//! three Berg mounts with the chassis following the recorded frame motion and the engine
//! excitation (scenes/engine_smooth_berg.toml, probes sampled as `truckdyn run` does, every
//! second step), `modes` of the same scene (equilibrium, K, C, M, eigenproblems), and one
//! Nelder–Mead optimisation of the adaptronic actuators.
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
    // One optimisation of the eight Eq. (10) coefficients (docs/engine.md's command): about
    // 40 s a sample on this machine, so ten samples take minutes; select it with
    // `cargo bench --bench engine -- optimize`.
    let mut g = c.benchmark_group("engine_optimize");
    g.sample_size(10);
    let vary = |s: &str| -> truckdyn::kinematics::study::Vary { s.parse().unwrap() };
    let study = truckdyn::scene::study::SceneStudy {
        scenes: vec![repo("scenes/engine_smooth_adaptronic.toml")],
        fixed: Vec::new(),
        vary: [
            "act_front_a=-1e6:1e6:3",
            "act_front_b=-5e8:5e8:3",
            "act_front_c=-1e4:1e4:3",
            "act_front_d=-2e5:2e5:3",
            "act_rear_a=-1e6:1e6:3",
            "act_rear_b=-5e8:5e8:3",
            "act_rear_c=-1e4:1e4:3",
            "act_rear_d=-2e5:2e5:3",
        ]
        .iter()
        .map(|s| vary(s))
        .collect(),
        objectives: vec![truckdyn::scene::study::Objective::parse(
            "transmitted_n:stat_rms",
            &["engine_smooth_adaptronic".to_string()],
        )
        .unwrap()],
        duration_s: None,
    };
    g.bench_function("adaptronic_eq10_smooth", |b| {
        b.iter(|| black_box(study.optimize(300).unwrap().best.objectives[0]))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
