//! The handling issue's performance floors: a 30 s steering sweep of the full
//! tractor-semitrailer (IFS) at 1 ms — one criterion sample is the whole sweep (38 s simulated:
//! 3 s settling, 30 s sweep, 5 s tail) with its probes and the frequency-response reduction;
//! the floor is 10× real time, i.e. under 3.8 s — and the ramp-steer understeer test of the solo
//! tractor (30 s simulated).

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::path::PathBuf;
use truckdyn::handling::steering_frf::{steering_frf, SteeringSweep};
use truckdyn::handling::understeer::{ramp_steer, RampSteer};
use truckdyn::handling::{Servo, VehicleParts};
use truckdyn::scene::Scene;

fn repo(p: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("handling");
    g.sample_size(10);
    let scene = Scene::load(&repo("scenes/handling_ifs.toml")).unwrap();
    let parts = VehicleParts::tractor().resolve(&scene).unwrap();
    g.bench_function("steering_sweep_30s_combination_ifs", |b| {
        b.iter(|| {
            black_box(
                steering_frf(&scene, &parts, &SteeringSweep::default(), &mut |_| {})
                    .unwrap()
                    .1
                    .figures,
            )
        })
    });
    let solo = Scene::load(&repo("scenes/handling_solo_rigid.toml")).unwrap();
    let solo_parts = VehicleParts::tractor().resolve(&solo).unwrap();
    let ramp = RampSteer {
        rate_rad_s: 1.5f64.to_radians(),
        start_s: 3.0,
        duration_s: 30.0,
        max_ay_m_s2: 1.0,
        servo: Servo::default(),
    };
    g.bench_function("ramp_steer_30s_solo_rigid", |b| {
        b.iter(|| {
            black_box(
                ramp_steer(&solo, &solo_parts, &ramp, &mut |_| {})
                    .unwrap()
                    .1
                    .understeer_gradient_deg_g,
            )
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
