//! The double-wishbone hardpoint template: inclined pivot axes against a closed form, the
//! hardpoint table out and back in, and the shipped IFS design point (docs/kinematics.md).
mod common;

use std::process::Command;
use truckdyn::kinematics::characteristics::{toe_camber, Axle};
use truckdyn::kinematics::hardpoints::{read_overrides, table_csv};
use truckdyn::kinematics::solver::Solver;
use truckdyn::kinematics::sweep::{points, sweep, SweepKind};
use truckdyn::model::{load, LoadOptions, Model, Override};

fn ifs(overrides: Vec<Override>) -> Model {
    let opts = LoadOptions {
        overrides,
        ..Default::default()
    };
    load(&common::repo("urdf/ifs_front_axle.urdf.xacro"), &opts).unwrap_or_else(|e| panic!("{e}"))
}

fn ov(s: &str) -> Override {
    s.parse().unwrap()
}

#[test]
fn tilted_parallelogram_translates_normal_to_its_pivot_axes() {
    // tests/data/hardpoints/tilted_parallelogram.csv: equal parallel arms (0.5 m levers along
    // y) and tie rod on pivot axes tilted α = 5° nose-up in the side view, a = (cos α, 0,
    // sin α). The carrier translates on a circle of radius L in the plane normal to a: for a
    // wheel-centre rise dz, sin θ = dz / (L cos α), the centre moves back by dz tan α and
    // inboard by L (1 − cos θ); toe and camber stay at zero.
    let mut o = read_overrides(&common::repo(
        "tests/data/hardpoints/tilted_parallelogram.csv",
    ))
    .unwrap();
    o.extend(
        ["static_camber_deg=0", "rack_length=0.7"]
            .iter()
            .map(|s| ov(s)),
    );
    let m = ifs(o);
    let axle = Axle::new(&m, "wheel_left", "wheel_right", "rack").unwrap();
    let w = axle.wheels[0];
    let mut s = Solver::new(&m);
    s.solve(&axle.targets([0.0, 0.0], 0.0)).unwrap();
    let p0 = s.poses()[w].translation.vector;
    let (alpha, l) = (5f64.to_radians(), 0.5);
    for dz in points(-0.1, 0.1, 0.025).unwrap() {
        s.solve(&axle.targets([dz, dz], 0.0)).unwrap();
        let p = s.poses()[w];
        let d = p.translation.vector - p0;
        let theta = (dz / (l * alpha.cos())).asin();
        assert!(
            (d.x + dz * alpha.tan()).abs() < 1e-12,
            "{dz}: x {} vs {}",
            d.x,
            -dz * alpha.tan()
        );
        assert!(
            (d.y + l * (1.0 - theta.cos())).abs() < 1e-12,
            "{dz}: y {}",
            d.y
        );
        let (toe, camber) = toe_camber(&p, 1.0);
        assert!(
            toe.abs() < 1e-9 && camber.abs() < 1e-9,
            "{dz}: {toe} {camber}"
        );
    }
}

#[test]
fn the_hardpoint_table_reads_back_to_the_same_model() {
    let exe = env!("CARGO_BIN_EXE_truckdyn");
    let dir = std::env::temp_dir().join(format!("truckdyn_hp_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("hp.csv");
    let o = Command::new(exe)
        .args([
            "model",
            "hardpoints",
            "urdf/ifs_front_axle.urdf.xacro",
            "--set",
        ])
        .arg("lbj_z=0.31")
        .arg("--out")
        .arg(&csv)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("name,link,x_m,y_m,z_m\n"));
    assert!(text.contains("\nlbj,chassis,0,0.87,0.31\n"), "{text}");
    // The table, read back, places every joint and closure where the --set did.
    let a = ifs(vec![ov("lbj_z=0.31")]);
    let b = ifs(read_overrides(&csv).unwrap());
    assert_eq!(table_csv(&a), table_csv(&b));
    for (ja, jb) in a.joints.iter().zip(&b.joints) {
        assert!((ja.origin.translation.vector - jb.origin.translation.vector).norm() < 1e-15);
    }
    for (ca, cb) in a.closures.iter().zip(&b.closures) {
        assert!((ca.p_a - cb.p_a).norm() < 1e-15 && (ca.p_b - cb.p_b).norm() < 1e-15);
    }
    // A bad value exits 2 naming the file, the line, the hardpoint and the value.
    std::fs::write(&csv, "name,x_m,y_m,z_m\nlbj,0,0.87,0.31\nubj,0,abc,0.7\n").unwrap();
    let o = Command::new(exe)
        .args([
            "sweep",
            "bump",
            "--urdf",
            "urdf/ifs_front_axle.urdf.xacro",
            "--hardpoints",
        ])
        .arg(&csv)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("hp.csv: line 3") && err.contains("`ubj`") && err.contains("`abc`"),
        "{err}"
    );
    // A hardpoint the file does not have is refused, not ignored.
    std::fs::write(&csv, "name,x_m,y_m,z_m\nlbj_typo,0,0.87,0.31\n").unwrap();
    let o = Command::new(exe)
        .args([
            "sweep",
            "bump",
            "--urdf",
            "urdf/ifs_front_axle.urdf.xacro",
            "--hardpoints",
        ])
        .arg(&csv)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("lbj_typo_x"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_shipped_ifs_design_point_is_as_documented() {
    // docs/kinematics.md, "The IFS design point". Kingpin from the ball joints (0, 0.87, 0.32)
    // and (−0.025, 0.815, 0.72): KPI atan(0.055/0.40), caster atan(0.025/0.40); its ground
    // point 0.32 tan(KPI) outboard of the lower ball joint, so the scrub radius is the
    // contact point's y (the wheel centre at 1.0 m, cambered 0.25°: the contact point moves
    // inboard by r sin γ) minus 0.87 + 0.32 · 0.055/0.40.
    let m = ifs(vec![]);
    let axle = Axle::new(&m, "wheel_left", "wheel_right", "rack").unwrap();
    let t = sweep(
        &m,
        &axle,
        SweepKind::Bump,
        &points(-0.1, 0.1, 0.01).unwrap(),
        3.8,
    )
    .unwrap();
    let mid = t.rows.len() / 2;
    let col = |n: &str| t.column(n).unwrap()[mid];
    assert!((col("kpi_left_deg") - (0.055f64 / 0.40).atan().to_degrees()).abs() < 1e-5);
    assert!((col("caster_left_deg") - (0.025f64 / 0.40).atan().to_degrees()).abs() < 1e-5);
    let scrub = 1.0 - 0.5 * 0.25f64.to_radians().sin() - (0.87 + 0.32 * 0.055 / 0.40);
    // (The caster tilts the axis in x as well: 0.7 µm of difference.)
    assert!(
        (col("scrub_radius_left_m") - scrub).abs() < 2e-6,
        "{} vs {scrub}",
        col("scrub_radius_left_m")
    );
    assert!((col("camber_left_deg") - 0.25).abs() < 1e-9);
    // Bump steer near zero at design (the issue's ±2 °/m), and the toe curve flat over
    // ±0.1 m (the tie rod on the line through the arms' instant axis; docs/kinematics.md).
    let bs = t.gradient("toe_left_deg").unwrap();
    assert!(bs.abs() < 2.0, "bump steer {bs} deg/m");
    let toe = t.column("total_toe_deg").unwrap();
    let range =
        toe.iter().cloned().fold(f64::MIN, f64::max) - toe.iter().cloned().fold(f64::MAX, f64::min);
    assert!(range < 0.1, "total toe varies {range}° over ±0.1 m");
    // The roll centre at the documented 0.22 m: the front-view line from the contact point
    // through the instant centre of the arms (their lines meet inboard), evaluated here from
    // the hardpoints independently of the solver's velocity construction.
    let line = |a: (f64, f64), b: (f64, f64)| (a, ((b.1 - a.1) / (b.0 - a.0)));
    let (l0, kl) = line((0.35, 0.40), (0.87, 0.32));
    let (u0, ku) = line((0.48, 0.74), (0.815, 0.72));
    // Intersection of z = l0.z + kl (y − l0.y) and z = u0.z + ku (y − u0.y).
    let yi = (u0.1 - l0.1 + kl * l0.0 - ku * u0.0) / (kl - ku);
    let zi = l0.1 + kl * (yi - l0.0);
    let contact_y = 1.0 - 0.5 * 0.25f64.to_radians().sin();
    let rc = zi * (0.0 - contact_y) / (yi - contact_y);
    // The 3-D geometry (caster, the ball joints' x offsets) moves it by 1.4 mm.
    assert!(
        (col("roll_centre_height_m") - rc).abs() < 0.0025,
        "{} vs front-view {rc}",
        col("roll_centre_height_m")
    );
}

fn study(objectives: &[&str], vary: &[&str]) -> truckdyn::kinematics::study::Study {
    truckdyn::kinematics::study::Study {
        text: std::fs::read_to_string(common::repo("urdf/ifs_front_axle.urdf.xacro")).unwrap(),
        file: common::repo("urdf/ifs_front_axle.urdf.xacro")
            .display()
            .to_string(),
        fixed: vec![],
        vary: vary.iter().map(|v| v.parse().unwrap()).collect(),
        objectives: objectives.iter().map(|s| s.to_string()).collect(),
        wheels: ("wheel_left".into(), "wheel_right".into(), "rack".into()),
    }
}

#[test]
fn hardpoint_sensitivities_match_the_kingpin_closed_form() {
    // KPI = atan(Δy/Δz), caster = atan(Δx/Δz) with Δy = lbj_y − ubj_y, Δz = ubj_z − lbj_z,
    // Δx = lbj_x − ubj_x: ∂KPI/∂ubj_y = −Δz/(Δy² + Δz²), ∂KPI/∂ubj_z = −Δy/(Δy² + Δz²),
    // ∂caster/∂lbj_x = Δz/(Δx² + Δz²) (rad/m; here in deg/m). Central differences of ±1 mm
    // carry an O(h²) error of about 1e-5 relative.
    let st = study(&["kpi", "caster"], &[]);
    let params: Vec<(String, f64)> = [("ubj_y", 0.815), ("ubj_z", 0.72), ("lbj_x", 0.0)]
        .iter()
        .map(|(n, v)| (n.to_string(), *v))
        .collect();
    let rows = st.sensitivity(&params, 1e-3);
    let (dx, dy, dz) = (0.025f64, 0.055f64, 0.40f64);
    let deg = 180.0 / std::f64::consts::PI;
    let expect = [
        (0, 0, -dz / (dy * dy + dz * dz) * deg),
        (1, 0, -dy / (dy * dy + dz * dz) * deg),
        (2, 1, dz / (dx * dx + dz * dz) * deg),
    ];
    for (row, obj, e) in expect {
        let g = rows[row].gradient[obj];
        assert_eq!(rows[row].status, "ok");
        assert!(
            (g / e - 1.0).abs() < 1e-4,
            "{}: {g} vs {e}",
            rows[row].property
        );
    }
}

#[test]
fn the_constrained_optimum_sits_on_the_active_constraint() {
    // Minimise the scrub radius over the lower ball joint's y: moving it out shrinks the scrub
    // radius but inclines the kingpin more, so with KPI ≤ 9° the optimum is where KPI = 9°:
    // lbj_y = ubj_y + (ubj_z − lbj_z) tan 9° = 0.815 + 0.40 tan 9°.
    let st = study(&["scrub_radius"], &["lbj_y=0.85:0.90:3"]);
    let opt = st
        .optimize(&[("kpi".to_string(), 5.0, 9.0)], 200)
        .unwrap_or_else(|e| panic!("{e}"));
    let best = opt.best.expect("a feasible optimum");
    let expected = 0.815 + 0.40 * 9f64.to_radians().tan();
    assert!(
        (best.params[0] - expected).abs() < 1e-5,
        "lbj_y {} vs {expected} ({})",
        best.params[0],
        opt.status
    );
    assert!(best.objectives[1] <= 9.0 && best.objectives[1] > 8.999);
    assert!(best.objectives[0] < opt.start.objectives[0]);
}
