//! Cost of a step as the model grows: quarter truck (one tyre) → double-wishbone corner → IFS
//! front axle → tractor solo → tractor-semitrailer (IFS and rigid front axle), each as its
//! shipped scene (the truck on the class-C road at 80 km/h, 1 ms, impulse joints, four
//! iterations). Criterion times 500 steps of each from a running state; then one profiled run of
//! 2000 steps per model prints where the time goes (Rapier, tyres, other elements, probes).
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::path::PathBuf;
use truckdyn::model::{self, Arg, LoadOptions};
use truckdyn::scene::Scene;

fn repo(p: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(p)
}

/// The benchmarked models: (name, scene).
fn cases() -> Vec<(&'static str, Scene)> {
    let load = |p: &str| Scene::load(&repo(p)).unwrap();
    let mut solo = load("scenes/ride_rough_ifs.toml");
    solo.model = model::load(
        &repo("urdf/tractor_semitrailer.urdf.xacro"),
        &LoadOptions {
            args: vec![Arg {
                name: "semitrailer".into(),
                value: "false".into(),
            }],
            ..Default::default()
        },
    )
    .unwrap();
    vec![
        ("quarter_truck", load("scenes/quarter_truck_road_c.toml")),
        ("corner", load("scenes/double_wishbone_droop.toml")),
        ("ifs_axle", load("scenes/ifs_axle_hanging.toml")),
        ("tractor_solo", solo),
        (
            "tractor_semitrailer_ifs",
            load("scenes/ride_rough_ifs.toml"),
        ),
        (
            "tractor_semitrailer_rigid",
            load("scenes/ride_rough_rigid.toml"),
        ),
    ]
}

const STEPS: usize = 500;

fn bench(c: &mut Criterion) {
    let cases = cases();
    let mut g = c.benchmark_group("vehicle_500_steps");
    g.sample_size(10);
    for (name, scene) in &cases {
        g.bench_function(*name, |b| {
            b.iter_batched(
                || {
                    let (mut sim, probes) = scene.build().unwrap();
                    // Past the start-up transient.
                    for _ in 0..200 {
                        sim.step().unwrap();
                    }
                    (sim, probes)
                },
                |(mut sim, _probes)| {
                    for _ in 0..STEPS {
                        sim.step().unwrap();
                    }
                    black_box(sim.time())
                },
                criterion::BatchSize::LargeInput,
            )
        });
    }
    g.finish();
    // Where the time goes, with the scenes' probes sampled every step as `truckdyn run` does.
    for (name, scene) in &cases {
        let (mut sim, mut probes) = scene.build().unwrap();
        sim.set_profiling(true);
        truckdyn::sim::run::run_simulation(&mut sim, &mut probes, 2.0, None, &mut |_| {}).unwrap();
        let m = &sim.model;
        eprintln!(
            "{name}: {} links, {} elements, {}",
            m.links.len(),
            m.elements.len(),
            sim.timings().summary()
        );
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
