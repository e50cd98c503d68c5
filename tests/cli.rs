//! The `truckdyn` binary: outputs, files and exit codes (0 ok, 2 bad input, 1 failed run).
mod common;

use std::process::{Command, Output};

fn truckdyn(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_truckdyn"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run truckdyn")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn model_check_prints_the_tree() {
    let o = truckdyn(&["model", "check", "urdf/double_wishbone_corner.urdf.xacro"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    for f in [
        "links: 7  joints: 6  closures: 2  force elements: 1",
        "total mass: 310.000 kg",
        "degrees of freedom: 9 (tree), 3 (after closures",
        "knuckle_left (80.000 kg)  <- ball \"lower_ball_left\"",
        "upper_ball_left: upper_arm_left",
        "coilover_left [spring_damper]",
    ] {
        assert!(out.contains(f), "missing `{f}` in\n{out}");
    }
}

#[test]
fn model_check_reports_errors_with_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.urdf");
    std::fs::write(
        &bad,
        "<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/></robot>",
    )
    .unwrap();
    let o = truckdyn(&["model", "check", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(
        err.contains("bad.urdf") && err.contains("more than one root"),
        "{err}"
    );
    assert!(o.stdout.is_empty());
    let o = truckdyn(&["model", "check", "no/such/file.urdf"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("no/such/file.urdf"));
    let o = truckdyn(&[
        "model",
        "check",
        "urdf/quarter_car.urdf",
        "--set",
        "novalue",
    ]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn model_expand_applies_overrides() {
    let o = truckdyn(&[
        "model",
        "expand",
        "urdf/double_wishbone_corner.urdf.xacro",
        "--set",
        "rack_length=0.9",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains(r#"<origin xyz="0 0.45 0""#), "{out}");
    assert!(!out.contains("xacro:"));
}

#[test]
fn run_writes_timeseries_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let o = truckdyn(&[
        "run",
        "scenes/quarter_car_sine.toml",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with(
            "t_s,sprung_z_m,sprung_accel_z_m_s2,unsprung_z_m,road_m,suspension_force_n"
        ),
        "{header}"
    );
    assert_eq!(csv.lines().count(), 1 + 2001); // 10 s at 5 ms, t = 0 included
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    let road = &summary["columns"]["road_m"];
    assert!(
        (road["max"].as_f64().unwrap() - 0.01).abs() < 1e-6,
        "{road}"
    );
    assert!(
        (road["rms"].as_f64().unwrap() - 0.01 / 2f64.sqrt()).abs() < 1e-4,
        "{road}"
    );
    // The suspension carries the sprung weight on average: 3000 kg · 9.81 m/s².
    let mean = summary["columns"]["suspension_force_n"]["mean"]
        .as_f64()
        .unwrap();
    assert!((mean - 29430.0).abs() < 50.0, "{mean}");
}

fn scene(dir: &std::path::Path, model: &str, extra: &str) -> std::path::PathBuf {
    let p = dir.join("s.toml");
    std::fs::write(
        &p,
        format!(
            "model = {model:?}\n[run]\nduration_s = 0.05\n{extra}\n[[probes]]\nname = \"zs\"\ntype = \"joint\"\njoint = \"sprung_z\"\n"
        ),
    )
    .unwrap();
    p
}

#[test]
fn run_without_out_prints_csv_on_stdout() {
    let dir = tempfile::tempdir().unwrap();
    let model = common::repo("urdf/quarter_car.urdf");
    // The road prescribed (left free, its 1 kg on the 1 MN/m tyre diverges at the default step).
    let road = "[[inputs]]\ntype = \"joint_motion\"\njoint = \"road_z\"\n\
                signal = { type = \"sine\", amplitude = 0.01, frequency_hz = 1.5 }\n";
    let p = scene(dir.path(), model.to_str().unwrap(), road);
    let o = truckdyn(&["run", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.starts_with("t_s,zs_m\n"), "{out}");
    assert_eq!(out.lines().count(), 52);
}

#[test]
fn bad_scene_keys_exit_2_and_name_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let model = common::repo("urdf/quarter_car.urdf");
    let p = scene(
        dir.path(),
        model.to_str().unwrap(),
        "[solver]\ndt_s = -1.0\n",
    );
    let o = truckdyn(&["run", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("solver.dt_s"),
        "{}",
        text(&o.stderr)
    );
    let p = scene(
        dir.path(),
        model.to_str().unwrap(),
        "[solver]\ndt = 0.001\n",
    );
    let o = truckdyn(&["run", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("unknown field `dt`"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn divergence_stops_with_exit_code_1() {
    let dir = tempfile::tempdir().unwrap();
    // A tyre a million times too stiff for a 10 ms step: explicit integration blows up.
    let urdf = std::fs::read_to_string(common::repo("urdf/quarter_car.urdf"))
        .unwrap()
        .replace("stiffness=\"1000000\"", "stiffness=\"1e12\"");
    let m = dir.path().join("stiff.urdf");
    std::fs::write(&m, urdf).unwrap();
    let p = scene(
        dir.path(),
        m.to_str().unwrap(),
        "[solver]\ndt_s = 0.01\n[[initial]]\njoint = \"unsprung_z\"\nq = 0.01\n",
    );
    let o = truckdyn(&["run", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("diverged"), "{}", text(&o.stderr));
    assert!(o.stdout.is_empty(), "no partial output");
}

#[test]
fn help_documents_units() {
    let o = truckdyn(&["run", "--help"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(text(&o.stdout).contains("t_s"));
    let o = truckdyn(&["model", "check", "--help"]);
    assert!(text(&o.stdout).contains("kg"));
}

#[test]
fn road_writes_csv_and_plot() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("road.csv");
    let png = dir.path().join("road.png");
    let o = truckdyn(&[
        "road",
        "--class",
        "C",
        "--length-m",
        "200",
        "--dx-m",
        "0.05",
        "--seed",
        "7",
        "--tracks",
        "2",
        "--track-m",
        "2.0",
        "--bump",
        "50,2,0.05,left",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let t = std::fs::read_to_string(&csv).unwrap();
    assert!(t.starts_with("x_m,z_left_m,z_right_m\n"));
    assert_eq!(t.lines().count(), 1 + 4001);
    let png_bytes = std::fs::read(&png).unwrap();
    assert!(png_bytes.starts_with(b"\x89PNG") && png_bytes.len() > 10_000);
    // Same seed, same road on stdout.
    let o2 = truckdyn(&[
        "road",
        "--class",
        "C",
        "--length-m",
        "200",
        "--dx-m",
        "0.05",
        "--seed",
        "7",
        "--tracks",
        "2",
        "--track-m",
        "2.0",
        "--bump",
        "50,2,0.05,left",
    ]);
    assert_eq!(text(&o2.stdout), t);
    // Bad values exit 2 and name the flag.
    let o = truckdyn(&["road", "--class", "Q"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("road class `Q`"));
    let o = truckdyn(&["road", "--bump", "1,0,0.1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("length_m"), "{}", text(&o.stderr));
}

fn sine_csv(dir: &std::path::Path) -> std::path::PathBuf {
    // 60 s at 500 Hz: az = 2 sin(2π 5 t) + 9.81 (gravity offset), ax = 1 sin(2π 1 t).
    let p = dir.join("acc.csv");
    let mut s = String::from("t_s,az_m_s2,ax_m_s2\n");
    for i in 0..30_000 {
        let t = i as f64 / 500.0;
        let tau = std::f64::consts::TAU;
        s.push_str(&format!(
            "{t},{},{}\n",
            2.0 * (tau * 5.0 * t).sin() + 9.81,
            (tau * t).sin()
        ));
    }
    std::fs::write(&p, s).unwrap();
    p
}

#[test]
fn comfort_reports_iso_metrics_as_json() {
    use truckdyn::analysis::weighting::Weighting;
    let dir = tempfile::tempdir().unwrap();
    let p = sine_csv(dir.path());
    let o = truckdyn(&[
        "comfort",
        "--input",
        p.to_str().unwrap(),
        "--column",
        "az_m_s2",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let expected = Weighting::Wk.magnitude(5.0) * 2.0 / 2f64.sqrt();
    let aw = j["weighted_rms"].as_f64().unwrap();
    assert!((aw / expected - 1.0).abs() < 0.01, "{aw} vs {expected}");
    assert!(
        (j["rms"].as_f64().unwrap() - 2f64.sqrt()).abs() < 1e-3,
        "mean removed: {}",
        j["rms"]
    );
    assert_eq!(j["weighting"], "wk");
    for k in ["vdv", "mtvv", "crest_factor"] {
        assert!(j[k].as_f64().unwrap() > 0.0, "{k}");
    }
    // Two axes with health factors: a_v = sqrt((1.4 a_wx)² + a_wz²).
    let o = truckdyn(&[
        "comfort",
        "--input",
        p.to_str().unwrap(),
        "--column",
        "ax_m_s2,az_m_s2",
        "--axis",
        "x,z",
        "--factors",
        "health",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let ax = j["columns"][0]["weighted_rms"].as_f64().unwrap();
    let az = j["columns"][1]["weighted_rms"].as_f64().unwrap();
    assert_eq!(j["columns"][0]["weighting"], "wd");
    let vtv = j["vibration_total_value"].as_f64().unwrap();
    assert!((vtv - ((1.4 * ax).powi(2) + az * az).sqrt()).abs() < 1e-12);
    let o = truckdyn(&[
        "comfort",
        "--input",
        p.to_str().unwrap(),
        "--column",
        "nope",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("no column `nope`"));
}

#[test]
fn psd_writes_csv_and_png() {
    let dir = tempfile::tempdir().unwrap();
    let p = sine_csv(dir.path());
    let o = truckdyn(&[
        "psd",
        "--input",
        p.to_str().unwrap(),
        "--column",
        "az_m_s2",
        "--weighting",
        "wk",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.starts_with("freq_hz,psd_per_hz,psd_weighted_per_hz\n"));
    // The peak sits at 5 Hz and the PSD integrates to the variance A²/2 = 2.
    let rows: Vec<Vec<f64>> = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let df = rows[1][0] - rows[0][0];
    let power: f64 = rows.iter().map(|r| r[1]).sum::<f64>() * df;
    assert!((power - 2.0).abs() < 0.02, "{power}");
    let peak = rows.iter().max_by(|a, b| a[1].total_cmp(&b[1])).unwrap();
    assert!((peak[0] - 5.0).abs() < 1e-9);
    let png = dir.path().join("psd.png");
    let o = truckdyn(&[
        "psd",
        "--input",
        p.to_str().unwrap(),
        "--column",
        "az_m_s2",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
}

#[test]
fn mount_sd_identify_fit_leaf_and_plot() {
    let o = truckdyn(&[
        "mount",
        "sd",
        "--params",
        "urdf/mounts/front_z.toml",
        "--freq",
        "5,100",
        "--amp",
        "0.000025,0.002",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(
        out.starts_with("freq_hz,amp_m,stiffness_n_per_m,damping,energy_j\n"),
        "{out}"
    );
    assert_eq!(out.lines().count(), 5);
    let dir = tempfile::tempdir().unwrap();
    let toml = dir.path().join("fit.toml");
    let o = truckdyn(&[
        "mount",
        "identify",
        "--data",
        "tests/data/mount_front_z_sd.csv",
        "--model",
        "berg",
        "--out",
        toml.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("S max") && text(&o.stderr).contains("D max"));
    // The identified TOML feeds straight back into `mount sd`.
    let o = truckdyn(&[
        "mount",
        "sd",
        "--params",
        toml.to_str().unwrap(),
        "--freq",
        "10",
        "--amp",
        "0.001",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let o = truckdyn(&[
        "mount",
        "identify",
        "--data",
        "tests/data/mount_front_z_sd_noise2.csv",
        "--split-hz",
        "25",
        "--out",
        toml.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(
        dir.path().join("fit.below.toml").exists() && dir.path().join("fit.above.toml").exists()
    );
    let o = truckdyn(&["mount", "fit-leaf", "--params", "urdf/mounts/front_z.toml"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).starts_with("model = \"leaf\"\n"));
    let o = truckdyn(&[
        "mount",
        "plot",
        "--params",
        "urdf/mounts/front_z.toml",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    for f in [
        "sd_vs_frequency.png",
        "sd_over_frequency_and_amplitude.png",
        "force_displacement_loops.png",
    ] {
        assert!(
            std::fs::read(dir.path().join(f))
                .unwrap()
                .starts_with(b"\x89PNG"),
            "{f}"
        );
    }
    // Bad parameter files and data exit 2 and name the file.
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "model = \"berg\"\nk_e = 1\n").unwrap();
    let o = truckdyn(&["mount", "sd", "--params", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("bad.toml") && text(&o.stderr).contains("missing key `k_1`"));
    let o = truckdyn(&[
        "mount",
        "identify",
        "--data",
        "tests/data/mount_front_z_sd.csv",
        "--model",
        "maxwell",
    ]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn sweep_and_study_commands() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("bump.csv");
    let png = dir.path().join("bump.png");
    let o = truckdyn(&[
        "sweep",
        "bump",
        "--urdf",
        "urdf/ifs_front_axle.urdf.xacro",
        "--from",
        "-0.05",
        "--to",
        "0.05",
        "--step",
        "0.05",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let t = std::fs::read_to_string(&csv).unwrap();
    assert!(t.starts_with("travel_m,toe_left_deg,toe_right_deg,total_toe_deg,camber_left_deg,camber_right_deg,caster_left_deg,caster_right_deg,kpi_left_deg,kpi_right_deg,scrub_radius_left_m,scrub_radius_right_m,track_change_m,roll_centre_height_m\n"), "{t}");
    assert_eq!(t.lines().count(), 4);
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("bump.json")).unwrap())
            .unwrap();
    assert!(
        j["bump_steer_left_deg_per_m"].is_number() && j["camber_gain_left_deg_per_m"].is_number()
    );
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    let o = truckdyn(&[
        "sweep",
        "roll",
        "--urdf",
        "urdf/ifs_front_axle.urdf.xacro",
        "--from",
        "-1",
        "--to",
        "1",
        "--step",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout)
        .lines()
        .next()
        .unwrap()
        .ends_with("roll_steer_deg"));
    let o = truckdyn(&[
        "sweep",
        "steer",
        "--urdf",
        "urdf/ifs_front_axle.urdf.xacro",
        "--from",
        "0",
        "--to",
        "0.04",
        "--step",
        "0.02",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout)
        .lines()
        .next()
        .unwrap()
        .ends_with("steer_left_deg,steer_right_deg,ackermann_error_deg"));
    // Out of reach: exit 1 with the reason.
    let o = truckdyn(&[
        "sweep",
        "bump",
        "--urdf",
        "urdf/ifs_front_axle.urdf.xacro",
        "--from",
        "0.9",
        "--to",
        "0.9",
        "--step",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("cannot be assembled"));
    // A study with shards and merge.
    for i in 0..2 {
        let d = dir.path().join(format!("s{i}"));
        let o = truckdyn(&[
            "study",
            "--urdf",
            "urdf/ifs_front_axle.urdf.xacro",
            "--vary",
            "rack_length=0.75:0.85:3",
            "--vary",
            "steering_arm_joint_z=0.42:0.48:2",
            "--shard",
            &format!("{i}/2"),
            "--out",
            d.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    }
    let m = dir.path().join("merged");
    let o = truckdyn(&[
        "study",
        "merge",
        dir.path().join("s0").to_str().unwrap(),
        dir.path().join("s1").to_str().unwrap(),
        "--out",
        m.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let t = std::fs::read_to_string(m.join("study.csv")).unwrap();
    assert!(t.starts_with(
        "variant,rack_length,steering_arm_joint_z,roll_steer,toe_variation,status,pareto\n"
    ));
    assert_eq!(t.lines().count(), 7);
    assert!(std::fs::read(m.join("study.png"))
        .unwrap()
        .starts_with(b"\x89PNG"));
    // The merged shards are the whole 3 × 2 grid: the objectives over the second property, one
    // line per value of the first (each shard holds one value of it: no lines).
    assert!(std::fs::read(m.join("study_lines.png"))
        .unwrap()
        .starts_with(b"\x89PNG"));
    assert!(!dir.path().join("s0/study_lines.png").exists());
    let o = truckdyn(&[
        "study",
        "--urdf",
        "urdf/ifs_front_axle.urdf.xacro",
        "--vary",
        "no_such=1:2:2",
    ]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn control_compare_writes_the_table_and_plots() {
    let dir = tempfile::tempdir().unwrap();
    let o = truckdyn(&[
        "control",
        "compare",
        "--duration-s",
        "6",
        "--controllers",
        "passive,skyhook,lq",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.starts_with("controller,cab_accel_z_iso_rms_m_s2,cab_accel_z_iso_max_m_s2,tyre_force_front_rms_n,susp_defl_front_rms_m,susp_defl_front_max_m,"), "{out}");
    assert_eq!(out.lines().count(), 4);
    assert!(std::fs::read(dir.path().join("psd_cab_accel_iso.png"))
        .unwrap()
        .starts_with(b"\x89PNG"));
    assert!(std::fs::read(dir.path().join("damper_force_velocity.png"))
        .unwrap()
        .starts_with(b"\x89PNG"));
    let o = truckdyn(&["control", "compare", "--model", "full"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("unknown ride model `full`"));
    let o = truckdyn(&["control", "compare", "--controllers", "bogus"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("unknown controller `bogus`"));
    let o = truckdyn(&["control", "compare", "--sample-hz", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("sample rate"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn control_compare_runs_the_half_truck_and_the_roll_model_over_bumps() {
    // A double-sided bump on the half truck and a single-sided one on the roll plane: each
    // controller row is finite, and the single-sided bump on the pitch-plane model says it
    // takes the symmetric half.
    for (model, road) in [
        ("half", "bump-double"),
        ("roll-ifs", "bump-single"),
        ("half", "bump-single"),
    ] {
        let o = truckdyn(&[
            "control",
            "compare",
            "--model",
            model,
            "--road",
            road,
            "--duration-s",
            "4",
            "--controllers",
            "passive,skyhook,lq",
        ]);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{model} {road}: {}",
            text(&o.stderr)
        );
        let out = text(&o.stdout);
        assert_eq!(out.lines().count(), 4, "{out}");
        for line in out.lines().skip(1) {
            let cab: f64 = line.split(',').nth(1).unwrap().parse().unwrap();
            assert!(cab.is_finite() && cab > 0.0, "{line}");
        }
        if model == "half" && road == "bump-single" {
            assert!(text(&o.stderr).contains("symmetric part"));
        }
    }
}

#[test]
fn control_freq_writes_the_damping_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let o = truckdyn(&[
        "control",
        "freq",
        "--model",
        "half",
        "--damping-n-s-m",
        "5000,20000",
        "--points",
        "50",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.starts_with("damping_n_s_m,freq_hz,cab_accel_gain_m_s2_per_m,tyre_force_gain_n_per_m,susp_defl_gain_m_per_m\n"));
    assert_eq!(out.lines().count(), 101);
    assert!(std::fs::read(dir.path().join("freq_response.png"))
        .unwrap()
        .starts_with(b"\x89PNG"));
    let o = truckdyn(&["control", "freq", "--model", "half", "--roll-input"]);
    assert_eq!(o.status.code(), Some(2));
    let o = truckdyn(&["control", "freq", "--damping-n-s-m=-3"]);
    assert!(
        text(&o.stderr).contains("non-negative"),
        "{}",
        text(&o.stderr)
    );
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn every_out_creates_its_folder_and_sweeps_warn_beyond_the_joint_limits() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("new/deeper/bump.csv");
    let plot = dir.path().join("plots/bump.png");
    let o = truckdyn(&[
        "sweep",
        "bump",
        "--urdf",
        "urdf/ifs_front_axle.urdf.xacro",
        "--from",
        "0.3",
        "--to",
        "0.5",
        "--step",
        "0.1",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(csv.exists() && plot.exists());
    // 0.3 m of jounce swings the upper arms past their ±0.6 rad limits: said on stderr, once
    // per joint.
    let err = text(&o.stderr);
    assert!(
        err.contains("travel_m = 0.3: joint \"upper_arm_left_pivot\" is at 0.8706 beyond its limits [-0.6, 0.6]"),
        "{err}"
    );
    assert_eq!(err.matches("upper_arm_left_pivot").count(), 1, "{err}");
    // Within the travel: no warning.
    let o = truckdyn(&["sweep", "bump", "--urdf", "urdf/ifs_front_axle.urdf.xacro"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(!text(&o.stderr).contains("warning"), "{}", text(&o.stderr));
    let road = dir.path().join("r/road.csv");
    let o = truckdyn(&[
        "road",
        "--class",
        "C",
        "--length-m",
        "100",
        "--out",
        road.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(road.exists());
}

#[test]
fn tyres_roads_and_csv_signals_in_scenes() {
    // model check lists the tyre with its file, nominal load and radius.
    let o = truckdyn(&["model", "check", "urdf/quarter_truck_tyre.urdf.xacro"]);
    let out = text(&o.stdout);
    assert!(
        out.contains("tyre [tyre]: wheel, urdf/tyres/CityBus_Pac02Tire.tir (PAC2002, FNOMIN 35000 N, R0 0.548 m, tandem-cam contact)"),
        "{out}"
    );
    // A scene on a measured (CSV) road, driven by a torque from a CSV signal.
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("s.toml");
    let data = common::repo("tests/data");
    std::fs::write(
        &scene,
        format!(
            "model = \"{}\"\n[run]\nduration_s = 2.0\noutput_dt_s = 0.01\n[solver]\njoints = \"impulse\"\n\
             [road]\ntype = \"csv\"\nfile = \"{}\"\nstart_x_m = 0.0\n\
             [[initial]]\njoint = \"travel_x\"\nqdot = 10.0\n[[initial]]\njoint = \"wheel_spin\"\nrolling_speed_m_s = 10.0\n\
             [[inputs]]\ntype = \"joint_torque\"\njoint = \"wheel_spin\"\nsignal = {{ type = \"csv\", file = \"{}\", column = \"torque_nm\" }}\n\
             [[probes]]\nname = \"tyre\"\ntype = \"element\"\nelement = \"tyre\"\n",
            common::repo("urdf/quarter_truck_tyre.urdf.xacro").display(),
            data.join("road_profile.csv").display(),
            data.join("drive_torque.csv").display()
        ),
    )
    .unwrap();
    let out_dir = dir.path().join("out");
    let o = truckdyn(&[
        "run",
        scene.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let csv = std::fs::read_to_string(out_dir.join("timeseries.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for c in [
        "tyre_fx_n",
        "tyre_fy_n",
        "tyre_fz_n",
        "tyre_mx_nm",
        "tyre_my_nm",
        "tyre_mz_nm",
        "tyre_slip_angle_rad",
        "tyre_slip_ratio",
        "tyre_camber_rad",
        "tyre_contact_x_m",
        "tyre_contact_y_m",
        "tyre_contact_z_m",
    ] {
        assert!(header.contains(&c), "{c} in {header:?}");
    }
    // The drive torque from the CSV (1.5 kN m after 0.5 s) makes Fx positive.
    let fx = header.iter().position(|c| *c == "tyre_fx_n").unwrap();
    let last: Vec<f64> = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(last[fx] > 1000.0, "drive force {}", last[fx]);
    // Bad road keys are errors naming the key.
    std::fs::write(
        &scene,
        format!(
            "model = \"{}\"\n[run]\nduration_s = 1\n[road]\ntype = \"gravel\"\n",
            common::repo("urdf/quarter_truck_tyre.urdf.xacro").display()
        ),
    )
    .unwrap();
    let o = truckdyn(&["run", scene.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(err.contains("road.type") && err.contains("gravel"), "{err}");
}

#[test]
fn model_check_loads_a_ros_description_with_args_and_package_paths() {
    // Universal Robots' UR5e, as ROS users load it: ur_type:=ur5e, packages found by folder.
    let o = truckdyn(&[
        "model",
        "check",
        "tests/data/ros/pkgs/ur_description/urdf/ur.urdf.xacro",
        "--arg",
        "ur_type:=ur5e",
        "--arg",
        "name:=ur5e",
        "--package-path",
        "tests/data/ros/pkgs",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("robot \"ur5e\""), "{out}");
    assert!(out.contains("shoulder_pan_joint"), "{out}");
    // Without the package folder, $(find) names the package and how to give it.
    let o = truckdyn(&[
        "model",
        "check",
        "tests/data/ros/pkgs/ur_description/urdf/ur.urdf.xacro",
        "--arg",
        "ur_type:=ur5e",
        "--arg",
        "name:=ur5e",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(
        err.contains("package `ur_description` not found") && err.contains("--package-path"),
        "{err}"
    );
    // A limit stops a file and names its flag; raising it lets the file through.
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("deep.urdf.xacro");
    let body = "<xacro:if value=\"1\">".repeat(300) + &"</xacro:if>".repeat(300);
    std::fs::write(
        &f,
        format!("<robot name=\"d\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><link name=\"a\"/>{body}</robot>"),
    )
    .unwrap();
    let p = f.to_str().unwrap();
    let o = truckdyn(&["model", "check", p]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("--max-depth"),
        "{}",
        text(&o.stderr)
    );
    let o = truckdyn(&["model", "check", p, "--max-depth", "400"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
}

/// `run --road-class/--road-seed/--speed-kmh/--duration/--set` change the scene for one run:
/// the same seed's class-A road has a quarter of class C's amplitude (ISO 8608 Gd(n₀) 16e-6
/// against 256e-6 m³), so the linear-range quarter truck's sprung acceleration r.m.s. is a
/// quarter too; bad changes exit 2 naming the problem.
#[test]
fn run_flags_change_the_road_speed_and_duration() {
    let sprung_rms = |class: &str| {
        let dir = tempfile::tempdir().unwrap();
        let o = truckdyn(&[
            "run",
            "scenes/quarter_truck_road_c.toml",
            "--road-class",
            class,
            "--road-seed",
            "2",
            "--duration",
            "3",
            "--set",
            "c_susp=20000",
            "--out",
            dir.path().to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
        assert_eq!(csv.lines().count(), 1 + 601); // 3 s at 5 ms, t = 0 included
        let s: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(dir.path().join("summary.json")).unwrap(),
        )
        .unwrap();
        s["columns"]["sprung_accel_z_m_s2"]["rms"].as_f64().unwrap()
    };
    let (a, c) = (sprung_rms("A"), sprung_rms("C"));
    // amplitude ∝ √Gd: class A is a quarter of class C's road r.m.s. (Gd 16e-6 vs 256e-6 m³)
    assert!((a / c - 0.25).abs() < 0.005, "A {a} / C {c} = {}", a / c); // 0.2502 measured
    for (flags, what) in [
        (vec!["--speed-kmh", "60"], "no [vehicle] section"),
        (vec!["--road-seed", "3"], "needs a random road"),
        (vec!["--road-class", "Q"], "A–H"),
        (vec!["--duration=-1"], "must be positive"),
    ] {
        let mut args = vec!["run", "scenes/quarter_car_sine.toml"];
        args.extend(flags);
        let o = truckdyn(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(text(&o.stderr).contains(what), "{}", text(&o.stderr));
    }
    // The lane change takes the same two overrides for all its scenes, refused alike.
    for (flags, what) in [
        (
            vec!["--speed-kmh", "300"],
            "--speed-kmh: 300 must be in [0, 250] km/h",
        ),
        (vec!["--duration", "0"], "--duration: 0 must be positive"),
    ] {
        let mut args = vec!["handling", "lane-change", "scenes/lane_change_ifs.toml"];
        args.extend(flags);
        let o = truckdyn(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(text(&o.stderr).contains(what), "{}", text(&o.stderr));
    }
}

#[test]
fn modes_prints_the_decoupling_table_and_rejects_bad_flags() {
    let o = truckdyn(&[
        "modes",
        "scenes/engine_idle_berg.toml",
        "--body",
        "powertrain",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines[0],
        "mode,freq_hz,damping_ratio,ke_x,ke_y,ke_z,ke_rx,ke_ry,ke_rz"
    );
    assert_eq!(
        lines.len(),
        7,
        "six rigid-body modes of the powertrain:\n{out}"
    );
    let mut last = 0.0;
    for l in &lines[1..] {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        assert!(v[1] >= last, "ascending frequency:\n{out}");
        last = v[1];
        let sum: f64 = v[3..].iter().sum();
        assert!((sum - 1.0).abs() < 1e-5, "energy fractions sum to 1: {l}");
    }
    for bad in [
        vec!["modes", "scenes/engine_idle_berg.toml", "--body", "nope"],
        vec!["modes", "scenes/engine_idle_berg.toml", "--body", "chassis"],
        vec![
            "modes",
            "scenes/engine_idle_berg.toml",
            "--body",
            "powertrain",
            "--mount-freq-hz=0",
        ],
    ] {
        let o = truckdyn(&bad);
        assert_eq!(o.status.code(), Some(2), "{bad:?}: {}", text(&o.stderr));
    }
}

#[test]
fn compare_statistics_tabulates_the_engine_runs() {
    let o = truckdyn(&[
        "compare",
        "--statistics",
        "scenes/engine_idle_berg.toml",
        "scenes/engine_idle_kv.toml",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let scene_table = out.clone();
    for f in [
        "Δrms %",
        "transmitted_n",
        "engine_cm_acc_m_s2",
        "mount_front_dz_m",
    ] {
        assert!(out.contains(f), "missing `{f}` in\n{out}");
    }
    // With --out and --plot: the CSV and the two kinds of figures.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cmp");
    let o = truckdyn(&[
        "compare",
        "--statistics",
        "scenes/engine_idle_berg.toml",
        "scenes/engine_idle_kv.toml",
        "--plot",
        "transmitted_n,transmitted_z_n",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    for f in ["compare.csv", "normalised.png", "timeseries_pair1.png"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let csv = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    assert!(csv.starts_with("column,pair,a_label,b_label,a_rms,b_rms,delta_rms_pct"));
    // The same figures from two earlier runs' summary.json files.
    let mut sums = Vec::new();
    for m in ["berg", "kv"] {
        let d = dir.path().join(m);
        let o = truckdyn(&[
            "run",
            &format!("scenes/engine_idle_{m}.toml"),
            "--out",
            d.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        sums.push(d.join("summary.json").display().to_string());
    }
    let o = truckdyn(&["compare", "--statistics", &sums[0], &sums[1]]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let from_files = text(&o.stdout);
    let line = |t: &str| {
        t.lines()
            .find(|l| l.starts_with("transmitted_n "))
            .map(str::to_string)
            .unwrap_or_default()
    };
    assert!(!line(&from_files).is_empty(), "{from_files}");
    assert_eq!(
        line(&from_files),
        line(&scene_table),
        "summary.json and scene runs agree"
    );
    let o = truckdyn(&[
        "compare",
        "--statistics",
        "scenes/ride_smooth_ifs.toml",
        "scenes/engine_idle_kv.toml",
    ]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "a scene without [statistics]: {}",
        text(&o.stderr)
    );
}

#[test]
fn engine_inputs_and_actuators_reject_bad_data_with_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let model = common::repo("urdf/engine_on_mounts.urdf.xacro");
    let csv = dir.path().join("motion.csv");
    std::fs::write(&csv, "t_s,frame_x_m\n0,0\n0.1,0\n").unwrap();
    let scene = dir.path().join("s.toml");
    std::fs::write(
        &scene,
        format!(
            "model = \"{}\"\n[run]\nduration_s = 0.1\n[[inputs]]\ntype = \"body_motion\"\nfile = \"motion.csv\"\nprefix = \"frame\"\n",
            model.display()
        ),
    )
    .unwrap();
    let o = truckdyn(&["run", scene.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(
        err.contains("motion.csv") && err.contains("frame_y_m"),
        "{err}"
    );
    // An actuator without a force limit.
    let urdf = dir.path().join("a.urdf");
    std::fs::write(
        &urdf,
        r#"<robot name="a" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="g"/><link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j" type="floating"><parent link="g"/><child link="b"/></joint>
  <truckdyn:actuator name="act" a="1e5" axis="0 0 1">
    <truckdyn:body_a link="g"/><truckdyn:body_b link="b"/>
  </truckdyn:actuator>
</robot>"#,
    )
    .unwrap();
    let o = truckdyn(&["model", "check", urdf.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(err.contains("act") && err.contains("f_max"), "{err}");
}
