//! The engine on its three mounts (urdf/engine_on_mounts.urdf.xacro, scenes/engine_*.toml):
//! the chassis follows the recorded frame motion exactly; the transmitted-force probe equals the
//! mounts' own forces summed by hand (Eq. 11); the Kelvin–Voigt files are the equivalents at
//! the points their headers name, and those points are the smooth-road run's; the engine's own
//! excitation moves it by less than 0.3 mm (thesis §3.2); halving the step changes the figures
//! by less than 1 %.
mod common;

use nalgebra::{Quaternion, Rotation3, UnitQuaternion, Vector3};
use truckdyn::elements::mount::MountParams;
use truckdyn::scene::{InputSection, ProbeSection, Scene};
use truckdyn::sim::probes::Recorder;

fn scene(name: &str) -> Scene {
    Scene::load(&common::repo(&format!("scenes/{name}.toml"))).unwrap_or_else(|e| panic!("{e}"))
}

fn col(rec: &Recorder, c: &str) -> Vec<f64> {
    rec.column(c)
        .unwrap_or_else(|| panic!("no column {c}: {:?}", rec.columns))
}

fn probe(name: &str, kind: &str, link: &str) -> ProbeSection {
    ProbeSection {
        name: name.into(),
        kind: kind.into(),
        link: Some(link.into()),
        point: None,
        joint: None,
        element: None,
        elements: None,
        closure: None,
        axes: None,
        frame: None,
        relative_to: None,
    }
}

#[test]
fn the_chassis_follows_the_recorded_frame_motion_relative_to_its_first_row() {
    let mut s = scene("engine_smooth_berg");
    s.spec.run.duration_s = 0.5;
    s.spec.probes.push(probe("chassis", "pose", "chassis"));
    let rec = s.run(&mut |_| {}).unwrap();
    // By hand from the CSV: p' = R0ᵀ(p − p0 − v̄ t), R' = R0ᵀ R, v̄ = (p_end − p0)/(t_end − t0).
    let table =
        truckdyn::table::Table::read(&common::repo("data/frame_motion/ride_smooth_ifs.csv"))
            .unwrap();
    let c = |n: &str| table.column(n).unwrap().to_vec();
    let (t, x, y, z) = (c("t_s"), c("frame_x_m"), c("frame_y_m"), c("frame_z_m"));
    let (qw, qx, qy, qz) = (c("frame_qw"), c("frame_qx"), c("frame_qy"), c("frame_qz"));
    let q = |i: usize| UnitQuaternion::from_quaternion(Quaternion::new(qw[i], qx[i], qy[i], qz[i]));
    let p = |i: usize| Vector3::new(x[i], y[i], z[i]);
    let last = t.len() - 1;
    let v = (p(last) - p(0)) / (t[last] - t[0]);
    let r0 = q(0).inverse();
    let (rt, rz, rqw) = (
        col(&rec, "t_s"),
        col(&rec, "chassis_z_m"),
        col(&rec, "chassis_qw"),
    );
    let rx = col(&rec, "chassis_x_m");
    let mut worst: f64 = 0.0;
    let mut checked = 0;
    for (k, &tk) in rt.iter().enumerate() {
        // The CSV rows every 2 ms are the samples; the run records every 0.5 ms.
        let i = ((tk / 0.002).round()) as usize;
        if ((i as f64) * 0.002 - tk).abs() > 1e-9 || i > last {
            continue;
        }
        let want = r0 * (p(i) - p(0) - v * (t[i] - t[0]));
        let wq = r0 * q(i);
        worst = worst
            .max((rx[k] - want.x).abs())
            .max((rz[k] - want.z).abs())
            .max((rqw[k].abs() - wq.w.abs()).abs());
        checked += 1;
    }
    assert!(checked > 200, "{checked} samples compared");
    assert!(
        worst < 1e-9,
        "chassis pose differs from the CSV by {worst:.3e}"
    );
}

#[test]
fn the_transmitted_force_is_the_sum_of_the_mount_forces_less_the_static_load() {
    let mut s = scene("engine_rough_berg");
    s.spec.run.duration_s = 0.6;
    let rec = s.run(&mut |_| {}).unwrap();
    // The mount force on the chassis is f in each mount's frame (element channels fx, fy, fz;
    // the preload is the static part); rotate to chassis axes by each mount frame's rpy.
    let incline = 30f64.to_radians();
    let mounts = [
        ("mount_front", 0.0),
        ("mount_rear_left", incline),
        ("mount_rear_right", -incline),
    ];
    let n = rec.rows.len();
    let mut want = vec![Vector3::zeros(); n];
    for (name, roll) in mounts {
        let r = Rotation3::from_euler_angles(roll, 0.0, 0.0);
        let f: Vec<Vec<f64>> = ["fx_n", "fy_n", "fz_n"]
            .iter()
            .map(|a| col(&rec, &format!("{name}_{a}")))
            .collect();
        for k in 0..n {
            want[k] += r * Vector3::new(f[0][k], f[1][k], f[2][k]);
        }
    }
    // Both in chassis axes (the mount frames are fixed on the chassis): rounding level only.
    let got: Vec<Vec<f64>> = ["x_n", "y_n", "z_n", "total_n"]
        .iter()
        .map(|a| col(&rec, &format!("transmitted_{a}")))
        .collect();
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for k in 0..n {
        let d = want[k] - want[0];
        for a in 0..3 {
            worst = worst.max((got[a][k] - d[a]).abs());
        }
        worst = worst.max((got[3][k] - d.norm()).abs());
        scale = scale.max(d.norm());
    }
    assert!(
        scale > 1000.0,
        "the rough road loads the mounts ({scale} N)"
    );
    assert!(
        worst < 1e-12 * scale,
        "probe vs hand sum: {worst:.3e} N of {scale:.1} N"
    );
}

/// The frequency (Hz) and amplitude (m) a `truckdyn mount kv` header names.
fn kv_point(text: &str) -> (f64, f64) {
    let line = text.lines().next().unwrap();
    let rest = line.split(" at ").nth(1).unwrap();
    let mut w = rest.split_whitespace();
    let f: f64 = w.next().unwrap().parse().unwrap();
    assert_eq!(w.next(), Some("Hz"));
    assert_eq!(w.next(), Some("and"));
    let a: f64 = w.next().unwrap().parse().unwrap();
    (f, a)
}

#[test]
fn the_kelvin_voigt_files_are_the_equivalents_at_the_smooth_roads_dominant_point() {
    let s = scene("engine_smooth_berg");
    let rec = s.run(&mut |_| {}).unwrap();
    let stats = s.statistics(&rec).unwrap();
    let stat = |c: &str| {
        stats
            .iter()
            .find(|(n, _)| n == c)
            .unwrap_or_else(|| panic!("no statistic {c}"))
            .1
    };
    for (file, column) in [
        ("front_x", "mount_front_dx_m"),
        ("front_y", "mount_front_dy_m"),
        ("front_z", "mount_front_dz_m"),
        ("rear_x", "mount_rear_left_dx_m"),
        ("rear_y", "mount_rear_left_dy_m"),
        ("rear_z", "mount_rear_left_dz_m"),
    ] {
        let path = common::repo(&format!("urdf/mounts/{file}_kv.toml"));
        let text = std::fs::read_to_string(&path).unwrap();
        let (f, a) = kv_point(&text);
        // The point: the deflection's dominant frequency and √2 × its r.m.s. in the Berg run.
        let st = stat(column);
        assert!(
            (f - st.dominant_hz).abs() <= 0.5,
            "{file}: {f} Hz vs {st:?}"
        );
        let amp = 2f64.sqrt() * st.rms;
        assert!(
            (a / amp - 1.0).abs() < 0.05,
            "{file}: {a} m vs √2 rms {amp}"
        );
        // The parameters: the equivalent of the Berg file there.
        let berg = MountParams::read(&common::repo(&format!("urdf/mounts/{file}.toml"))).unwrap();
        let want = truckdyn::mounts::kelvin_voigt_equivalent(&berg, f, a).unwrap();
        let got = MountParams::read(&path).unwrap();
        let (MountParams::KelvinVoigt { k: k1, c: c1 }, MountParams::KelvinVoigt { k: k2, c: c2 }) =
            (want, got)
        else {
            panic!("{file}: not Kelvin–Voigt")
        };
        assert!(
            (k1 / k2 - 1.0).abs() < 1e-12 && (c1 / c2 - 1.0).abs() < 1e-12,
            "{file}"
        );
    }
}

#[test]
fn the_engines_own_excitation_moves_it_by_less_than_0_3_mm() {
    // Thesis §3.2: engine-induced vibrations have amplitudes below 0.3 mm. Both engine speeds,
    // the chassis still.
    for name in ["engine_smooth_berg", "engine_idle_berg"] {
        let mut s = scene(name);
        s.spec
            .inputs
            .retain(|i| !matches!(i, InputSection::BodyMotion { .. }));
        s.spec.run.duration_s = 2.0;
        let rec = s.run(&mut |_| {}).unwrap();
        let mut worst: f64 = 0.0;
        for c in rec
            .columns
            .iter()
            .filter(|c| c.starts_with("mount_") && c.contains("_d"))
        {
            let v = col(&rec, c);
            worst = worst.max(v.iter().skip(v.len() / 4).fold(0.0, |m, x| m.max(x.abs())));
        }
        assert!(
            worst > 1e-6 && worst < 3e-4,
            "{name}: largest mount deflection {worst:.3e} m"
        );
    }
}

#[test]
fn halving_the_step_changes_the_transmitted_force_by_less_than_1_percent() {
    let figures = |dt: f64| {
        let mut s = scene("engine_smooth_berg");
        s.spec.run.duration_s = 3.0;
        s.spec.solver.dt_s = dt;
        let rec = s.run(&mut |_| {}).unwrap();
        let st = s.statistics(&rec).unwrap();
        let f = st.iter().find(|(c, _)| c == "transmitted_n").unwrap().1;
        (f.rms, f.rms_above.unwrap())
    };
    let (a, b) = (figures(0.00025), figures(0.000125));
    let (e1, e2) = ((a.0 / b.0 - 1.0).abs(), (a.1 / b.1 - 1.0).abs());
    // The issue asks < 1 %; over these 3 s halving moves them by 2.5e-4 and 3.4e-4: asserted
    // at 1e-3 so that a loss of convergence shows.
    assert!(
        e1 < 1e-3 && e2 < 1e-3,
        "F_T rms {e1:.2e}, above 30 Hz {e2:.2e}"
    );
}

#[test]
fn actuators_at_zero_are_the_passive_system_and_saturate_at_500_n() {
    let figures = |name: &str, set: &[(&str, &str)]| {
        let ov: Vec<truckdyn::model::Override> = set
            .iter()
            .map(|(n, v)| truckdyn::model::Override {
                name: n.to_string(),
                value: v.to_string(),
            })
            .collect();
        let mut s = Scene::load_with(&common::repo(&format!("scenes/{name}.toml")), &ov).unwrap();
        s.spec.run.duration_s = 2.0;
        let rec = s.run(&mut |_| {}).unwrap();
        let st = s.statistics(&rec).unwrap();
        (
            st.iter().find(|(c, _)| c == "transmitted_n").unwrap().1,
            rec,
        )
    };
    let (passive, _) = figures("engine_smooth_berg", &[]);
    let (zero, _) = figures("engine_smooth_adaptronic", &[]);
    assert_eq!(passive.rms, zero.rms, "zero coefficients add nothing");
    assert_eq!(passive.max, zero.max);
    // A very stiff rear actuator saturates: |F_a| reaches and never exceeds 500 N.
    let (_, rec) = figures("engine_smooth_adaptronic", &[("act_rear_a", "1e9")]);
    let f = col(&rec, "actuator_rear_force_n");
    let peak = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert_eq!(peak, 500.0);
    assert!(f.iter().filter(|v| v.abs() == 500.0).count() > 100);
}

#[test]
fn the_optimiser_finds_at_least_the_best_grid_point_of_a_one_parameter_study() {
    use truckdyn::scene::study::{Objective, SceneStudy};
    let scene = common::repo("scenes/engine_smooth_adaptronic.toml");
    let study = |vary: &str| SceneStudy {
        scenes: vec![scene.clone()],
        fixed: Vec::new(),
        vary: vec![vary.parse().unwrap()],
        objectives: vec![Objective::parse(
            "transmitted_n:stat_rms",
            &["engine_smooth_adaptronic".to_string()],
        )
        .unwrap()],
        duration_s: Some(2.0),
    };
    // The grid: 21 values of the rear actuator's stiffness term, in parallel.
    let grid = study("act_rear_a=-1e6:1e6:21");
    let vs = grid.run(0, 1, None, &|_| {}).unwrap();
    let best_grid = vs
        .iter()
        .map(|v| v.objectives[0])
        .fold(f64::INFINITY, f64::min);
    let opt = grid.optimize(40).unwrap();
    assert!(opt.history.len() <= 40);
    assert_eq!(opt.start.params, vec![0.0]);
    // Nelder–Mead on a smooth 1-D cost lands at or below the grid's best (0.1 % slack: the
    // grid point can sit closer to the minimum than the simplex's last step).
    let best = opt.best.objectives[0];
    assert!(
        best <= best_grid * 1.001,
        "optimum {best} vs best of the grid {best_grid}"
    );
    assert!(best < opt.start.objectives[0]);
}
