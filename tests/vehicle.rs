//! The tractor-semitrailer (urdf/tractor_semitrailer.urdf.xacro) in the Rapier world: static
//! equilibrium on its ten tyres, loop closures, step-size convergence of the cab comfort figure,
//! and the failure modes (divergence, bad scene).

mod common;

use std::path::{Path, PathBuf};
use truckdyn::model::ElementKind;
use truckdyn::scene::Scene;

/// A scene on the shipped truck, written into `dir`.
fn truck_scene(dir: &Path, args: &str, body: &str) -> PathBuf {
    let model = common::repo("urdf/tractor_semitrailer.urdf.xacro");
    let p = dir.join("truck.toml");
    std::fs::write(
        &p,
        format!(
            "model = {:?}\n[args]\n{args}\n{body}",
            model.to_str().unwrap()
        ),
    )
    .unwrap();
    p
}

const SOLVER: &str =
    "[solver]\ndt_s = 0.001\njoints = \"impulse\"\niterations = 4\npgs_iterations = 3\n";

/// Standing on a flat road, the ten tyres carry the whole weight: the sum of their vertical
/// forces, averaged over the last second of a 4 s settle, equals m g within 0.1 % (the weight
/// itself is the model's total mass, 40.01 t IFS / 39.975 t rigid, times 9.81 m/s²). Loop
/// closures stay closed to 1e-5 m after the first 0.1 s (Rapier's impulse solver at the ride
/// scenes' setting; docs/vehicle.md).
#[test]
fn the_tyres_carry_the_weight_at_rest() {
    for variant in ["ifs", "rigid"] {
        let dir = tempfile::tempdir().unwrap();
        let p = truck_scene(
            dir.path(),
            &format!("front_suspension = \"{variant}\""),
            &format!("[run]\nduration_s = 4.0\n{SOLVER}"),
        );
        let scene = Scene::load(&p).unwrap();
        let (mut sim, _) = scene.build().unwrap();
        let weight = sim.model.total_mass() * 9.81;
        let tyres: Vec<usize> = sim
            .model
            .elements
            .iter()
            .enumerate()
            .filter(|(_, e)| matches!(e.kind, ElementKind::Tyre(_)))
            .map(|(i, _)| i)
            .collect();
        assert_eq!(tyres.len(), 10, "{variant}");
        let fz = sim
            .element_channels(tyres[0])
            .iter()
            .position(|c| c == "fz_n");
        let fz = fz.unwrap();
        let (mut sum, mut n, mut max_gap) = (0.0, 0, 0.0f64);
        for step in 0..4000 {
            sim.step().unwrap();
            if step >= 3000 {
                sum += tyres
                    .iter()
                    .map(|&e| sim.element_outputs(e)[fz])
                    .sum::<f64>();
                n += 1;
            }
            if step >= 100 {
                for c in 0..sim.model.closures.len() {
                    max_gap = max_gap.max(sim.closure_error(c));
                }
            }
        }
        let mean = sum / n as f64;
        println!(
            "{variant}: tyre forces {mean:.1} N, weight {weight:.1} N ({:+.4} %), closure gap {max_gap:.2e} m",
            (mean / weight - 1.0) * 100.0
        );
        assert!(
            (mean / weight - 1.0).abs() < 1e-3,
            "{variant}: {mean} vs {weight}"
        );
        assert!(max_gap < 1e-5, "{variant}: {max_gap}");
    }
}

/// With the coil-over's preload sized through the linkage's measured ratio, the IFS holds its
/// design pose at rest: after 3 s on a flat road each front wheel centre sits within 0.5 mm of
/// its design height relative to the frame (0.29 / 0.35 mm measured: the suspension's own
/// settle; with the assumed ratio 0.6 of before 2026-12-21 the front sank about 8 mm).
#[test]
fn the_ifs_holds_its_design_height_at_rest() {
    let dir = tempfile::tempdir().unwrap();
    let p = truck_scene(
        dir.path(),
        "front_suspension = \"ifs\"",
        &format!("[run]\nduration_s = 3.0\n{SOLVER}"),
    );
    let scene = Scene::load(&p).unwrap();
    let (mut sim, _) = scene.build().unwrap();
    let m = sim.model.clone();
    let (frame, design) = (m.link_index("frame").unwrap(), m.design_poses());
    for _ in 0..3000 {
        sim.step().unwrap();
    }
    for w in ["wheel_left", "wheel_right"] {
        let l = m.link_index(w).unwrap();
        let z = (sim.link_pose(frame).inverse() * sim.link_pose(l))
            .translation
            .z;
        let z0 = (design[frame].inverse() * design[l]).translation.z;
        println!(
            "{w}: {:.3} mm from its design height in the frame",
            1e3 * (z - z0)
        );
        assert!((z - z0).abs() < 5e-4, "{w}: {} m", z - z0);
    }
}

/// The vertical tyre forces per axle (front, drive, semitrailer; N) averaged over 2–3 s after the
/// truck is released at rest.
fn settled_axle_loads(scene: &Scene) -> [f64; 3] {
    let (mut sim, _) = scene.build().unwrap();
    let groups: Vec<Vec<usize>> = ["tyre_front", "tyres_drive", "tyre_trailer"]
        .iter()
        .map(|prefix| {
            sim.model
                .elements
                .iter()
                .enumerate()
                .filter(|(_, e)| {
                    matches!(e.kind, ElementKind::Tyre(_)) && e.name.starts_with(prefix)
                })
                .map(|(i, _)| i)
                .collect()
        })
        .collect();
    let mut sums = [0.0; 3];
    let mut n = 0;
    for step in 0..3000 {
        sim.step().unwrap();
        if step >= 2000 {
            for (g, s) in groups.iter().zip(sums.iter_mut()) {
                *s += g.iter().map(|&e| sim.element_outputs(e)[2]).sum::<f64>();
            }
            n += 1;
        }
    }
    sums.map(|s| s / n as f64)
}

/// The axle loads are those the data sheet states (docs/vehicle.md): the tyre forces per axle
/// at rest against the lever-rule statics of subsystems/data.xacro, 7.1 / 11.5 / 21.4 t, within
/// 0.5 % (the IFS variant is 10 kg heavier at the front than the rigid axle the statics
/// assume: 7.11 t; the rest is the settling left after 2 s).
#[test]
fn axle_loads_match_the_statics() {
    let dir = tempfile::tempdir().unwrap();
    let p = truck_scene(
        dir.path(),
        "",
        &format!("[run]\nduration_s = 3.0\n{SOLVER}"),
    );
    let scene = Scene::load(&p).unwrap();
    let want_t = [7.1, 11.5, 21.4];
    let loads: Vec<f64> = settled_axle_loads(&scene)
        .iter()
        .map(|s| s / 9.81 / 1000.0)
        .collect();
    println!("axle loads {loads:.3?} t (data sheet {want_t:?} t)");
    for (i, &t) in loads.iter().enumerate() {
        assert!((t / want_t[i] - 1.0).abs() < 0.005, "axle {i}: {t} t");
    }
}

/// Halving the step changes the cab's ISO 2631-1 weighted r.m.s. (B-pillar vertical, 80 km/h,
/// class-C road) by less than 0.1 % (the issue asks 1 %; 0.04 % measured over these 8 s, 0.02 %
/// over the scene's 60 s; 0.7 % with the forces evaluated at the step's start): the figure is
/// converged in the step at the scene's 1 ms with `force_evaluation = "predicted"`. The
/// scene's four closure-gap probes stay below 2e-6 m throughout at both steps (the issue asks
/// 1e-5 m).
#[test]
fn halving_the_step_changes_the_cab_comfort_figure_by_under_1_percent() {
    let mut scene = Scene::load(&common::repo("scenes/ride_rough_ifs.toml")).unwrap();
    scene.spec.run.duration_s = 8.0;
    if let Some(c) = &mut scene.spec.comfort {
        c.settle_s = 2.0;
    }
    let figure = |scene: &Scene| {
        let rec = scene.run(&mut |_| {}).unwrap();
        // On the road too, every closure stays within 2e-6 m throughout, the start included
        // (the issue asks 1e-5 m; 7.6e-7 m measured at 1 ms).
        for c in rec.columns.iter().filter(|c| c.ends_with("_gap_m")) {
            let max = rec
                .column(c)
                .unwrap()
                .iter()
                .fold(0.0, |m: f64, g| m.max(*g));
            println!("{c}: largest gap {max:.2e} m");
            assert!(max < 2e-6, "{c}: {max}");
        }
        let f = scene.comfort(&rec).unwrap();
        f.iter()
            .find(|(c, _, _)| c == "b_pillar_z_m_s2")
            .map(|(_, _, f)| f.weighted_rms_m_s2)
            .unwrap()
    };
    let a = figure(&scene);
    scene.spec.solver.dt_s = 0.0005;
    let b = figure(&scene);
    println!("B-pillar z weighted r.m.s.: {a:.5} m/s² at 1 ms, {b:.5} at 0.5 ms");
    assert!(a > 0.05, "{a}");
    assert!((a / b - 1.0).abs() < 0.001, "{a} vs {b}");
}

/// `model check` lists the subsystems (one per xacro file), the elements with their kinds and
/// both front-axle variants' DoF; a wrong argument value fails with exit code 2 naming it.
#[test]
fn model_check_lists_subsystems_and_refuses_a_bad_variant() {
    let exe = env!("CARGO_BIN_EXE_truckdyn");
    let model = common::repo("urdf/tractor_semitrailer.urdf.xacro");
    let o = std::process::Command::new(exe)
        .args([
            "model",
            "check",
            model.to_str().unwrap(),
            "--arg",
            "front_suspension=rigid",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    let out = String::from_utf8_lossy(&o.stdout);
    for want in [
        "subsystems/rigid_front_axle.xacro: 6 links",
        "subsystems/steering.xacro: 1 link, 8.000 kg",
        "steering_gear [steering_gear]: joint steering_wheel -> joint pitman_arm, ratio -0.05 rad/rad",
        "driver_hands [bushing]",
        "subsystems/semitrailer.xacro: 5 links, 31498.000 kg",
        "front_leaf_left [leaf_spring]",
        "engine_mount_front [mount]",
        "tyres_drive_left [tyre]",
        "degrees of freedom: 74 (tree), 68",
    ] {
        assert!(out.contains(want), "{want} in\n{out}");
    }
    let o = std::process::Command::new(exe)
        .args([
            "model",
            "check",
            model.to_str().unwrap(),
            "--arg",
            "front_suspension=beam",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("front_suspension must be ifs or rigid, not beam"),
        "{err}"
    );
}

/// A cab spring a million times too stiff for the 1 ms step diverges (explicit force elements):
/// exit code 1, the message names the time and the body; an unknown joint in the speed controller is a scene error (exit 2) naming the key.
#[test]
fn divergence_and_bad_scenes_fail_with_their_exit_codes() {
    let exe = env!("CARGO_BIN_EXE_truckdyn");
    let dir = tempfile::tempdir().unwrap();
    let p = truck_scene(
        dir.path(),
        "semitrailer = \"false\"",
        &format!("[set]\ncab_front_k = 3.5e10\n[run]\nduration_s = 2.0\n{SOLVER}"),
    );
    let o = std::process::Command::new(exe)
        .args(["run", p.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("diverged at t = ") && err.contains("link \""),
        "{err}"
    );
    let p = truck_scene(
        dir.path(),
        "",
        "[run]\nduration_s = 0.1\n[vehicle]\nspeed_m_s = 10.0\n[vehicle.speed_control]\njoints = [\"no_such_joint\"]\nlink = \"frame\"\nkp_n_m_s = 1.0\nki_n_m = 0.0\nmax_torque_n_m = 1.0\n",
    );
    let o = std::process::Command::new(exe)
        .args(["run", p.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("no_such_joint") && err.contains("speed_control"),
        "{err}"
    );
}

/// `truckdyn compare` on two earlier runs' summaries prints Eq. (12) in the Table 2 layout.
#[test]
fn compare_reads_run_summaries() {
    let exe = env!("CARGO_BIN_EXE_truckdyn");
    let dir = tempfile::tempdir().unwrap();
    let mut paths = Vec::new();
    for (name, z, z4) in [("a", 0.8, 0.3), ("b", 1.0, 0.5)] {
        let d = dir.path().join(name);
        std::fs::create_dir_all(&d).unwrap();
        let p = d.join("summary.json");
        std::fs::write(
            &p,
            format!(
                r#"{{"label": "smooth", "comfort": [{{"column": "b_pillar_z_m_s2", "figures": {{"weighted_rms_m_s2": {z}, "weighted_rms_above_4hz_m_s2": {z4}}}}}]}}"#
            ),
        )
        .unwrap();
        paths.push(p);
    }
    let o = std::process::Command::new(exe)
        .arg("compare")
        .args(&paths)
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let out = String::from_utf8_lossy(&o.stdout);
    // (0.8 − 1.0) / 0.9 = −22.2 %, (0.3 − 0.5) / 0.4 = −50.0 %.
    let row = out
        .lines()
        .find(|l| l.starts_with("b_pillar_z_m_s2"))
        .unwrap();
    let cells: Vec<&str> = row.split_whitespace().collect();
    assert_eq!(cells[1..], ["-22.2", "-50.0"], "{out}");
    let o = std::process::Command::new(exe)
        .arg("compare")
        .arg(&paths[0])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

/// The attitude probe gives ISO 8855 Cardan angles (yaw, then pitch, then roll — URDF's rpy
/// order): a free body placed with rpy = (0.1, 0.2, 0.3) rad reads exactly those angles, and
/// relative to a body turned by the same yaw alone it reads (0.1, 0.2, 0).
#[test]
fn attitude_probe_reads_cardan_angles() {
    let dir = tempfile::tempdir().unwrap();
    let body = |name: &str, rpy: &str| {
        format!(
            r#"<link name="{name}"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="{name}_free" type="floating"><parent link="world"/><child link="{name}"/><origin rpy="{rpy}"/></joint>"#
        )
    };
    std::fs::write(
        dir.path().join("m.urdf"),
        format!(
            "<robot name=\"r\"><link name=\"world\"/>{}{}</robot>",
            body("a", "0.1 0.2 0.3"),
            body("b", "0 0 0.3")
        ),
    )
    .unwrap();
    std::fs::write(
        dir.path().join("s.toml"),
        "model = \"m.urdf\"\n[run]\nduration_s = 0.01\n[solver]\ngravity_m_s2 = [0.0, 0.0, 0.0]\n\
         [[probes]]\nname = \"a\"\ntype = \"attitude\"\nlink = \"a\"\n\
         [[probes]]\nname = \"ab\"\ntype = \"attitude\"\nlink = \"a\"\nrelative_to = \"b\"\n",
    )
    .unwrap();
    let scene = Scene::load(&dir.path().join("s.toml")).unwrap();
    let rec = scene.run(&mut |_| {}).unwrap();
    let last = |c: &str| *rec.column(c).unwrap().last().unwrap();
    for (c, want) in [
        ("a_roll_rad", 0.1),
        ("a_pitch_rad", 0.2),
        ("a_yaw_rad", 0.3),
        ("ab_roll_rad", 0.1),
        ("ab_pitch_rad", 0.2),
        ("ab_yaw_rad", 0.0),
    ] {
        assert!((last(c) - want).abs() < 1e-12, "{c}: {}", last(c));
    }
}

/// The half truck of src/control is derived from this model (control::plants::derive): its
/// lumped statics give the axle loads the multibody truck (rigid front axle) carries at rest —
/// two independent routes, the lumped stiffness matrix and the Rapier world's tyre forces.
#[test]
fn the_derived_half_truck_carries_the_multibody_axle_loads() {
    let dir = tempfile::tempdir().unwrap();
    let p = truck_scene(
        dir.path(),
        "front_suspension = \"rigid\"",
        &format!("[run]\nduration_s = 3.0\n{SOLVER}"),
    );
    let scene = Scene::load(&p).unwrap();
    let sums = settled_axle_loads(&scene);
    let lumped = truckdyn::control::plants::HalfTruck::from_vehicle(&scene.model)
        .unwrap()
        .static_axle_loads()
        .unwrap();
    for i in 0..3 {
        let multibody = sums[i];
        println!(
            "axle {i}: lumped {:.1} N, multibody {multibody:.1} N",
            lumped[i]
        );
        assert!(
            (lumped[i] / multibody - 1.0).abs() < 0.002,
            "axle {i}: lumped {} vs multibody {multibody}",
            lumped[i]
        );
    }
}

/// The roll-plane ride models (`control --model roll`, `roll-ifs`) are derived from this model
/// (control::plants::derive_roll). Two independent routes each:
/// - the front sprung mass (the lever rule over the model's links) is what the multibody front
///   tyres carry at rest in the Rapier world less the front unsprung weight;
/// - the IFS's roll stiffness at the wheels, k + 2 K_arb / T² per wheel (k the wheel rate of the
///   compliance rig, K_arb from the kinematic twist of the anti-roll bar's coupling), is what
///   the compliance roll sweep gives, where the coupling element acts in the static
///   equilibrium.
#[test]
fn the_derived_roll_planes_match_the_multibody_truck() {
    use truckdyn::control::plants::{RollPlane, RollVariant};
    let dir = tempfile::tempdir().unwrap();
    for (arg, variant) in [("rigid", RollVariant::RigidAxle), ("ifs", RollVariant::Ifs)] {
        let p = truck_scene(
            dir.path(),
            &format!("front_suspension = \"{arg}\""),
            &format!("[run]\nduration_s = 3.0\n{SOLVER}"),
        );
        let scene = Scene::load(&p).unwrap();
        let rp = RollPlane::from_vehicle(&scene.model, variant).unwrap();
        println!("{arg}: {rp:?}");
        let unsprung = match variant {
            RollVariant::RigidAxle => rp.axle.0,
            RollVariant::Ifs => 2.0 * rp.m_wheel,
        };
        let multibody = settled_axle_loads(&scene)[0] / 9.81 - unsprung;
        println!(
            "{arg}: front sprung mass derived {:.1} kg, multibody {multibody:.1} kg",
            rp.m_chassis
        );
        // Measured: 0.08 % (rigid), 0.20 % (IFS: the arms' split between sprung and
        // unsprung is a modelling choice the Rapier world does not make).
        let bound = match variant {
            RollVariant::RigidAxle => 0.0015,
            RollVariant::Ifs => 0.003,
        };
        assert!(
            (rp.m_chassis / multibody - 1.0).abs() < bound,
            "{arg}: derived {} kg vs multibody {multibody} kg",
            rp.m_chassis
        );
        assert!((rp.track - 2.04).abs() < 1e-9, "{arg}: track {}", rp.track);
        // The figures docs/control.md states (to their rounding).
        let documented: &[(&str, f64, f64)] = match variant {
            RollVariant::RigidAxle => &[
                ("m_chassis", rp.m_chassis, 6319.0),
                ("i_chassis", rp.i_chassis, 3792.0),
                ("axle mass", rp.axle.0, 765.0),
                ("axle roll inertia", rp.axle.1, 502.0),
                ("k_arb", rp.k_arb, 150e3),
            ],
            RollVariant::Ifs => &[
                ("m_chassis", rp.m_chassis, 6581.0),
                ("i_chassis", rp.i_chassis, 3860.0),
                ("m_wheel", rp.m_wheel, 265.0),
            ],
        };
        for (what, got, doc) in documented {
            assert!(
                (got / doc - 1.0).abs() < 0.003,
                "{arg}: {what} {got} no longer the documented {doc}"
            );
        }
        if variant == RollVariant::Ifs {
            // The xacro sizes the coil-over's spring and the bar from data.xacro's wheel rate
            // (300 kN/m) and roll rate (150 kN m/rad) through two of the three ratios of the
            // linkage it states (ifs_motion_ratio, arm_rate; the damper's below); measured on
            // the linkage they give those rates
            // (0.015 % and 0.004 %): a hardpoint change that leaves the ratios stale fails here.
            assert!((rp.k_spring / 300e3 - 1.0).abs() < 5e-4, "{}", rp.k_spring);
            assert!((rp.k_arb / 150e3 - 1.0).abs() < 5e-4, "{}", rp.k_arb);
            use truckdyn::kinematics::characteristics::Axle;
            use truckdyn::kinematics::compliance::{compliance_sweep, ComplianceKind};
            let m = &scene.model;
            let axle = Axle::new(m, "wheel_left", "wheel_right", "rack").unwrap();
            let (t, _) =
                compliance_sweep(m, &axle, ComplianceKind::Roll, &[-1000.0, 1000.0]).unwrap();
            let per_wheel = 1.0 / t.gradient("travel_right_m").unwrap().abs();
            let derived = rp.k_spring + 2.0 * rp.k_arb / rp.track.powi(2);
            println!(
                "ifs roll rate per wheel: derived {derived:.1} N/m (bar {:.0} N m/rad), compliance sweep {per_wheel:.1} N/m",
                rp.k_arb
            );
            assert!(
                (derived / per_wheel - 1.0).abs() < 5e-6,
                "derived {derived} vs {per_wheel}"
            );
            // The damper: the wheel damping is c (dL/dz)², dL/dz the coil-over's velocity
            // ratio, here a central difference of its length over ±0.1 mm of wheel travel on
            // the kinematic solver; by virtual work it is also the rig's design load over the
            // coil's preload (the xacro's ifs_force_ratio, which sizes the damper). data.xacro
            // asks 12 kN s/m at the wheel. Measured: both ratios 0.562043 (six digits alike), 12.002
            // kN s/m.
            let coil = m
                .elements
                .iter()
                .find(|e| e.name == "coilover_left")
                .unwrap();
            let ElementKind::SpringDamper {
                damping, preload, ..
            } = coil.kind
            else {
                panic!("coilover_left is not a spring-damper")
            };
            let mut kin = truckdyn::kinematics::solver::Solver::new(m);
            let mut length = |dz: f64| {
                kin.solve(&axle.targets([dz, dz], 0.0)).unwrap();
                let p = kin.poses();
                let a = p[coil.a.link] * nalgebra::Point3::from(coil.a.pose.translation.vector);
                let b = p[coil.b.link] * nalgebra::Point3::from(coil.b.pose.translation.vector);
                (a - b).norm()
            };
            let h = 1e-4;
            let ratio = (length(-h) - length(h)) / (2.0 * h);
            let rig = truckdyn::kinematics::compliance::ComplianceRig::new(m, &axle).unwrap();
            let virtual_work = rig.design_load[0] / preload;
            let c_wheel = damping * ratio * ratio;
            println!(
                "ifs coil-over velocity ratio {ratio:.6} (design load / preload {virtual_work:.6}), wheel damping {c_wheel:.1} N s/m"
            );
            assert!(
                (ratio / virtual_work - 1.0).abs() < 1e-5,
                "{ratio} vs {virtual_work}"
            );
            assert!((c_wheel / 12e3 - 1.0).abs() < 5e-4, "{c_wheel}");
        }
    }
}

/// The ride scenes keep their lane: the rigid variant on the class-C road for 15 s with its
/// pure-pursuit driver on the straight lane y = 0 stays within 6 cm (the cab's lateral
/// position; 5.1 cm measured, as over the scene's 65 s), while the same truck with the steering wheel held
/// at its centre by the same grip (a servo of 200 N m/rad, 2 N m s/rad to 0) wanders off by
/// more than 3 m (4.0 m; 10.7 m after 25 s) — beyond its road's two tracks, where the
/// road has no roll left to excite it.
#[test]
fn the_ride_driver_keeps_the_truck_on_its_road() {
    use truckdyn::scene::file::InputSection;
    use truckdyn::sim::signal::Signal;
    let mut scene = Scene::load(&common::repo("scenes/ride_rough_rigid.toml")).unwrap();
    scene.spec.run.duration_s = 15.0;
    scene.spec.comfort = None;
    let wander = |scene: &Scene| {
        let rec = scene.run(&mut |_| {}).unwrap();
        rec.column("cab_y_m")
            .unwrap()
            .iter()
            .fold(0.0f64, |m, y| m.max(y.abs()))
    };
    let kept = wander(&scene);
    scene.spec.driver = None;
    scene.spec.inputs.push(InputSection::JointServo {
        joint: "steering_wheel".into(),
        signal: Signal::Constant { value: 0.0 },
        stiffness: 200.0,
        damping: 2.0,
    });
    let held = wander(&scene);
    println!("largest lateral excursion: {kept:.4} m with the driver, {held:.3} m without");
    assert!(kept < 0.06, "{kept}");
    assert!(held > 3.0, "{held}");
}
