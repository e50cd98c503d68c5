//! Loading the double-wishbone corner (xacro expansion, URDF, extensions, validation) and
//! building its Rapier world; loading large files (a 20,000-link chain as URDF and as a xacro
//! macro called 20,000 times, PR2's 60-file xacro description) to show the loader is linear.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::path::PathBuf;
use truckdyn::kinematics::characteristics::Axle;
use truckdyn::kinematics::compliance::{compliance_sweep, ComplianceKind};
use truckdyn::kinematics::sweep::{points, sweep, SweepKind};
use truckdyn::model::{load, load_str, LoadOptions};
use truckdyn::sim::{Simulation, SolverSettings};

fn chain_urdf(n: usize) -> String {
    let mut s = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..=n {
        s.push_str(&format!(
            "<link name=\"l{i}\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial><visual><geometry><cylinder radius=\"0.01\" length=\"0.01\"/></geometry></visual></link>\n<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{i}\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\"/></joint>\n",
            i - 1
        ));
    }
    s.push_str("</robot>\n");
    s
}

fn chain_xacro(n: usize) -> String {
    let mut s = String::from(
        "<robot name=\"chain\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n<link name=\"l0\"/>\n\
         <xacro:macro name=\"seg\" params=\"i\">\n\
         <link name=\"l${i}\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n\
         <joint name=\"j${i}\" type=\"revolute\"><parent link=\"l${i-1}\"/><child link=\"l${i}\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\"/></joint>\n\
         </xacro:macro>\n",
    );
    for i in 1..=n {
        s.push_str(&format!("<xacro:seg i=\"{i}\"/>\n"));
    }
    s.push_str("</robot>\n");
    s
}

fn bench(c: &mut Criterion) {
    let big = chain_urdf(20_000);
    c.bench_function("load_20000_link_urdf", |b| {
        b.iter(|| black_box(load_str(&big, "chain.urdf", &LoadOptions::default()).unwrap()))
    });
    let bigx = chain_xacro(20_000);
    c.bench_function("load_20000_link_xacro", |b| {
        b.iter(|| black_box(load_str(&bigx, "chain.urdf.xacro", &LoadOptions::default()).unwrap()))
    });
    let ros = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/ros");
    let pr2 = ros.join("pkgs/pr2_description/robots/pr2.urdf.xacro");
    let pr2_opts = LoadOptions {
        package_paths: vec![ros.join("pkgs")],
        ..Default::default()
    };
    c.bench_function("load_pr2_xacro", |b| {
        b.iter(|| black_box(load(&pr2, &pr2_opts).unwrap()))
    });
    let p =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("urdf/double_wishbone_corner.urdf.xacro");
    c.bench_function("double_wishbone_load", |b| {
        b.iter(|| black_box(load(&p, &LoadOptions::default()).unwrap()))
    });
    let ifs = load(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("urdf/ifs_front_axle.urdf.xacro"),
        &LoadOptions::default(),
    )
    .unwrap();
    let axle = Axle::new(&ifs, "wheel_left", "wheel_right", "rack").unwrap();
    let travel = points(-0.1, 0.1, 0.01).unwrap();
    c.bench_function("ifs_bump_sweep_21_points", |b| {
        b.iter(|| black_box(sweep(&ifs, &axle, SweepKind::Bump, &travel, 3.8).unwrap()))
    });
    // The compliance bump sweep (issue 18: 21 points under 20 ms): the design load, then 21
    // static equilibria of the bushing-released axle, each with the rigid linkage beside it.
    let (_, rig) = compliance_sweep(&ifs, &axle, ComplianceKind::Bump, &[30e3]).unwrap();
    let f0 = rig.design_load[0];
    let forces = points(0.5 * f0, 1.5 * f0, 0.05 * f0).unwrap();
    assert_eq!(forces.len(), 21);
    c.bench_function("ifs_compliance_bump_sweep_21_points", |b| {
        b.iter(|| black_box(compliance_sweep(&ifs, &axle, ComplianceKind::Bump, &forces).unwrap()))
    });
    c.bench_function("double_wishbone_load_and_build_world", |b| {
        b.iter(|| {
            let m = load(&p, &LoadOptions::default()).unwrap();
            black_box(Simulation::new(m, SolverSettings::default(), vec![], vec![], &[]).unwrap())
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
