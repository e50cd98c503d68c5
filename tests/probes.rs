//! Vector probes in the link's axes (`frame = "link"`) and the angular-velocity probe against
//! the closed form of a disc spinning at a constant rate about a vertical axle (ω about z, the
//! rim point's velocity (0, ω r, 0) and centripetal acceleration (−ω² r, 0, 0) in the disc's
//! axes, rotating vectors in the world's); the `joint_servo` input against a spring's statics,
//! natural frequency and forced response; the cone-track clearance of a spinning box against
//! its corners' closed form; a recorded CSV reads back bit for bit.
mod common;

use truckdyn::scene::Scene;

#[test]
fn a_spinning_disc_reports_its_rates_in_link_and_world_axes() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("disc.urdf"),
        r#"<robot name="disc">
  <link name="ground"/>
  <link name="disc"><inertial><mass value="10"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="2"/></inertial></link>
  <joint name="spin" type="continuous"><parent link="ground"/><child link="disc"/><axis xyz="0 0 1"/></joint>
</robot>"#,
    )
    .unwrap();
    let probe = |name: &str, kind: &str, frame: &str| {
        format!(
            "[[probes]]\nname = \"{name}\"\ntype = \"{kind}\"\nlink = \"disc\"\npoint = [0.5, 0.0, 0.0]\nframe = \"{frame}\"\n"
        )
    };
    let mut text = String::from(
        "model = \"disc.urdf\"\n[run]\nduration_s = 1.0\n[solver]\ngravity_m_s2 = [0.0, 0.0, 0.0]\n\
         [[initial]]\njoint = \"spin\"\nqdot = 2.0\n",
    );
    text += &probe("w_link", "angular_velocity", "link");
    text += &probe("w_world", "angular_velocity", "world");
    text += &probe("v_link", "velocity", "link");
    text += &probe("v_world", "velocity", "world");
    text += &probe("a_link", "acceleration", "link");
    std::fs::write(dir.path().join("s.toml"), text).unwrap();
    let scene = Scene::load(&dir.path().join("s.toml")).unwrap();
    let rec = scene.run(&mut |_| {}).unwrap();
    let col = |c: &str| rec.column(c).unwrap();
    let (w, r) = (2.0, 0.5);
    let n = rec.rows.len();
    let t = col("t_s");
    let (wl, ww) = (col("w_link_z_rad_s"), col("w_world_z_rad_s"));
    let (vlx, vly) = (col("v_link_x_m_s"), col("v_link_y_m_s"));
    let (vwx, vwy) = (col("v_world_x_m_s"), col("v_world_y_m_s"));
    let alx = col("a_link_x_m_s2");
    let mut worst = [0.0f64; 4];
    for (k, &tk) in t.iter().enumerate().take(n - 1).skip(1) {
        worst[0] = worst[0].max((wl[k] - w).abs()).max((ww[k] - w).abs());
        worst[1] = worst[1].max(vlx[k].abs()).max((vly[k] - w * r).abs());
        // The world velocity turns with the disc: its angle is ω t.
        let th = w * tk;
        worst[2] = worst[2]
            .max((vwx[k] + w * r * th.sin()).abs())
            .max((vwy[k] - w * r * th.cos()).abs());
        worst[3] = worst[3].max((alx[k] + w * w * r).abs());
    }
    // Constant rate and link-axes velocity: rounding only; the world velocity follows ω t to
    // the integrator's phase error over 1 s; the forward-difference acceleration to O((ω dt)²).
    assert!(worst[0] < 1e-9 && worst[1] < 1e-9, "{worst:?}");
    assert!(worst[2] < 1e-5, "{worst:?}");
    assert!(worst[3] < 1e-5 * w * w * r, "{worst:?}");
    // The tangential part of the forward difference is −ω³ r dt / 2.
    let ay = col("a_link_y_m_s2")[n / 2];
    assert!((ay + w.powi(3) * r * 0.001 / 2.0).abs() < 1e-6, "{ay}");
}

#[test]
fn frame_link_is_refused_where_it_means_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("s.toml");
    std::fs::write(
        &p,
        format!(
            "model = \"{}\"\n[run]\nduration_s = 0.1\n[[probes]]\nname = \"x\"\ntype = \"position\"\nlink = \"sprung\"\nframe = \"link\"\n",
            common::repo("urdf/quarter_car.urdf").display()
        ),
    )
    .unwrap();
    let e = Scene::load(&p)
        .and_then(|s| s.build().map(|_| ()))
        .unwrap_err();
    assert!(e.to_string().contains("frame"), "{e}");
}

/// The `joint_servo` input (Rapier's joint motor, force-based): a 100 kg slider on a vertical
/// prismatic joint held by a servo of k = 1e5 N/m sags by m g / k, and released without damping
/// oscillates at √(k/m); on a free parent (no ground) it follows a slow target.
#[test]
fn a_joint_servo_is_a_spring_on_the_joint_coordinate() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("slider.urdf"),
        r#"<robot name="slider">
  <link name="ground"/>
  <link name="base"><inertial><mass value="400"/><inertia ixx="50" ixy="0" ixz="0" iyy="50" iyz="0" izz="50"/></inertial></link>
  <link name="slider"><inertial><mass value="100"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="base_free" type="floating"><parent link="ground"/><child link="base"/></joint>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="slider"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="0" velocity="0"/></joint>
</robot>"#,
    )
    .unwrap();
    let run = |joints: &str, gravity: f64, damping: f64, target: &str, extra: &str| {
        let text = format!(
            "model = \"slider.urdf\"\n[run]\nduration_s = 2.0\n[solver]\njoints = \"{joints}\"\ngravity_m_s2 = [0.0, 0.0, {gravity}]\n\
             [[inputs]]\ntype = \"joint_servo\"\njoint = \"slide\"\nstiffness = 1e5\ndamping = {damping}\nsignal = {target}\n\
             {extra}[[probes]]\nname = \"q\"\ntype = \"joint\"\njoint = \"slide\"\n"
        );
        std::fs::write(dir.path().join("s.toml"), text).unwrap();
        let s = Scene::load(&dir.path().join("s.toml")).unwrap();
        let rec = s.run(&mut |_| {}).unwrap();
        (rec.column("t_s").unwrap(), rec.column("q_m").unwrap())
    };
    // Statics and the free oscillation on a ground-fixed base (the floating joint made fixed).
    std::fs::write(
        dir.path().join("slider.urdf"),
        std::fs::read_to_string(dir.path().join("slider.urdf"))
            .unwrap()
            .replace(r#"type="floating""#, r#"type="fixed""#),
    )
    .unwrap();
    for joints in ["multibody", "impulse"] {
        // Statics: sag m g / k, damped to rest.
        let (_, q) = run(
            joints,
            -9.81,
            6000.0,
            "{ type = \"constant\", value = 0.0 }",
            "",
        );
        let sag = q[q.len() - 1];
        assert!(
            (sag / (-100.0 * 9.81 / 1e5) - 1.0).abs() < 1e-3,
            "{joints}: sag {sag}"
        );
        // Undamped from the unloaded position: oscillation at √(k/m) about the sag.
        let (t, q) = run(
            joints,
            -9.81,
            0.0,
            "{ type = \"constant\", value = 0.0 }",
            "",
        );
        let mean = -100.0 * 9.81 / 1e5;
        let ups: Vec<f64> = (1..q.len())
            .filter(|&k| q[k - 1] < mean && q[k] >= mean)
            .map(|k| t[k])
            .collect();
        let period = (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64;
        let want = std::f64::consts::TAU * (100.0f64 / 1e5).sqrt();
        assert!(
            (period / want - 1.0).abs() < 0.01,
            "{joints}: period {period} vs {want}"
        );
    }
    // A free parent: no gravity, the pair floats; the slider follows a slow 1 cm sine.
    std::fs::write(
        dir.path().join("slider.urdf"),
        std::fs::read_to_string(dir.path().join("slider.urdf"))
            .unwrap()
            .replace(r#"type="fixed""#, r#"type="floating""#),
    )
    .unwrap();
    let (t, q) = run(
        "impulse",
        0.0,
        6000.0,
        "{ type = \"sine\", amplitude = 0.01, frequency_hz = 0.5 }",
        "",
    );
    // The relative coordinate is a spring-damper between the two masses (reduced mass
    // μ = 100·400/500 = 80 kg): steady state q = A |H| sin(ωt + ∠H), H = k/(k − μω² + i c ω).
    let (k, c, mu, w) = (1e5f64, 6000.0f64, 80.0f64, std::f64::consts::PI);
    let (re, im) = (k - mu * w * w, c * w);
    let den = re * re + im * im;
    let (hr, hi) = (k * re / den, -k * im / den);
    let (gain, phase) = ((hr * hr + hi * hi).sqrt(), hi.atan2(hr));
    let worst = t
        .iter()
        .zip(&q)
        .skip(q.len() / 2)
        .map(|(t, q)| (q - 0.01 * gain * (w * t + phase).sin()).abs())
        .fold(0.0f64, f64::max);
    assert!(
        worst < 0.01 * 0.01,
        "error {worst} m against the closed form"
    );
    // Not linearised yet: linearize and modes say so instead of treating the joint as free.
    let s = Scene::load(&dir.path().join("s.toml")).unwrap();
    let e = s.linearize(&[], &[]).unwrap_err().to_string();
    assert!(e.contains("joint_servo"), "{e}");
    let e = s.modes("slider", 10.0, 1e-4).unwrap_err().to_string();
    assert!(e.contains("joint_servo"), "{e}");
}

/// The gate-clearance probe against the closed form: a 4 m × 2 m box visual spinning at ω about
/// a vertical axle at the origin, inside the first gate of an ISO 3888-1 track for b = 2 m
/// (1.1 b + 0.25 = 2.45 m wide, centred on y = 0). Its corners' largest |y| at angle θ = ω t
/// is 2 |sin θ| + |cos θ|, so the clearance is 1.225 − (2 |sin θ| + |cos θ|) (negative when a
/// corner is over a cone line); the second gate, 30 m on, has no point in it (NaN), and the
/// run does not call that a divergence.
#[test]
fn the_gate_clearance_of_a_spinning_box_is_its_corners_closed_form() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("box.urdf"),
        r#"<robot name="box">
  <link name="ground"/>
  <link name="box"><inertial><mass value="10"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="2"/></inertial>
    <visual><geometry><box size="4 2 1"/></geometry></visual></link>
  <link name="wheel"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="spin" type="continuous"><parent link="ground"/><child link="box"/><axis xyz="0 0 1"/></joint>
  <joint name="steer" type="continuous"><parent link="ground"/><child link="wheel"/><axis xyz="1 0 0"/></joint>
</robot>"#,
    )
    .unwrap();
    let text = "model = \"box.urdf\"\n[run]\nduration_s = 1.0\noutput_dt_s = 0.01\n\
        [solver]\ngravity_m_s2 = [0.0, 0.0, 0.0]\n\
        [[initial]]\njoint = \"spin\"\nqdot = 2.0\n\
        [driver]\njoint = \"steer\"\nbody = \"box\"\npreview_s = 1.0\nwheelbase_m = 1.0\nsteering_ratio = 1.0\n\
        path = { type = \"iso3888\", part = 1, start_m = -7.5, vehicle_width_m = 2.0 }\n\
        [[probes]]\nname = \"cones\"\ntype = \"gate_clearance\"\n";
    std::fs::write(dir.path().join("s.toml"), text).unwrap();
    let scene = Scene::load(&dir.path().join("s.toml")).unwrap();
    let rec = scene.run(&mut |_| {}).unwrap();
    let t = rec.column("t_s").unwrap();
    let g1 = rec.column("cones_gate_1_m").unwrap();
    let g2 = rec.column("cones_gate_2_m").unwrap();
    let mut worst = 0.0f64;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..t.len() {
        let th = 2.0 * t[k];
        let expected = 1.225 - (2.0 * th.sin().abs() + th.cos().abs());
        worst = worst.max((g1[k] - expected).abs());
        lo = lo.min(g1[k]);
        hi = hi.max(g1[k]);
        assert!(g2[k].is_nan(), "{}", g2[k]);
    }
    println!("clearance {lo:.4}..{hi:.4} m, largest error {worst:.2e} m");
    // A torque-free spin about a principal axis integrates exactly: rounding only (2e-15).
    assert!(worst < 1e-13, "{worst}");
    assert!(lo < -0.9 && hi > 0.2, "{lo} {hi}");
    // The run's statistics (summary.json) skip the NaN samples: gate 1's mean is its column's.
    let stats = rec.stats();
    let (_, s1) = stats.iter().find(|(c, _)| c == "cones_gate_1_m").unwrap();
    let mean = g1.iter().sum::<f64>() / g1.len() as f64;
    assert!((s1.mean - mean).abs() < 1e-12 && s1.min == lo, "{s1:?}");
    // Gate 2, never reached, has no samples: no statistics, not zeros.
    let (_, s2) = stats.iter().find(|(c, _)| c == "cones_gate_2_m").unwrap();
    assert!(
        s2.mean.is_nan() && s2.rms.is_nan() && s2.max_abs.is_nan(),
        "{s2:?}"
    );
    // The recorded CSV reads back: gate 1 as numbers, gate 2 refused where a number is needed
    // (line and column named) and given with its gaps where asked.
    let csv = dir.path().join("ts.csv");
    rec.write_csv(std::fs::File::create(&csv).unwrap()).unwrap();
    let table = truckdyn::table::Table::read(&csv).unwrap();
    assert_eq!(table.column("cones_gate_1_m").unwrap().len(), t.len());
    let e = table.column("cones_gate_2_m").unwrap_err().to_string();
    assert!(e.contains("line 2") && e.contains("cones_gate_2_m"), "{e}");
    assert!(table
        .column_with_gaps("cones_gate_2_m")
        .unwrap()
        .iter()
        .all(|v| v.is_nan()));
    // The probe needs an ISO 3888 path; a bad part is refused with its key.
    let plain = text.replace(
        "{ type = \"iso3888\", part = 1, start_m = -7.5, vehicle_width_m = 2.0 }",
        "{ type = \"lane_change\", start_m = 0.0, offset_m = 1.0, transition_m = 10.0 }",
    );
    std::fs::write(dir.path().join("p.toml"), plain).unwrap();
    let e = Scene::load(&dir.path().join("p.toml"))
        .and_then(|s| s.run(&mut |_| {}))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("probes[0]") && e.contains("gate_clearance"),
        "{e}"
    );
    std::fs::write(
        dir.path().join("q.toml"),
        text.replace("part = 1", "part = 3"),
    )
    .unwrap();
    let e = Scene::load(&dir.path().join("q.toml"))
        .and_then(|s| s.run(&mut |_| {}))
        .unwrap_err()
        .to_string();
    assert!(e.contains("driver.path.part") && e.contains('3'), "{e}");
    let narrow = text.replace("vehicle_width_m = 2.0", "vehicle_width_m = 0.1");
    std::fs::write(dir.path().join("w.toml"), narrow).unwrap();
    let e = Scene::load(&dir.path().join("w.toml"))
        .and_then(|s| s.run(&mut |_| {}))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("driver.path") && e.contains("vehicle_width_m = 0.1"),
        "{e}"
    );
}

#[test]
fn bad_steering_laws_are_refused_with_their_keys() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("m.urdf"),
        r#"<robot name="m">
  <link name="ground"/>
  <link name="body"><inertial><mass value="10"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="steer" type="continuous"><parent link="ground"/><child link="body"/><axis xyz="0 0 1"/></joint>
</robot>"#,
    )
    .unwrap();
    let base = "model = \"m.urdf\"\n[run]\nduration_s = 0.1\n\
        [driver]\njoint = \"steer\"\nbody = \"body\"\npreview_s = 1.0\nwheelbase_m = 1.0\n\
        steering_ratio = 1.0\nLAW\n\
        path = { type = \"lane_change\", start_m = 0.0, offset_m = 1.0, transition_m = 10.0 }\n";
    for (law, key, value) in [
        ("law = \"mpc\"", "driver.law", "mpc"),
        (
            "law = \"preview\"\npreview_points = 0",
            "driver.preview_points",
            "0",
        ),
        (
            "law = \"preview\"\nyaw_lag_s = -0.5",
            "driver.yaw_lag_s",
            "-0.5",
        ),
        (
            "law = \"preview\"\nsmoothing = nan",
            "driver.smoothing",
            "NaN",
        ),
        (
            "law = \"preview\"\npreview_points = 201",
            "driver.preview_points",
            "201",
        ),
        (
            "law = \"preview\"\nundersteer_rad_m_s2 = -0.001",
            "driver.understeer_rad_m_s2",
            "-0.001",
        ),
        // a preview key without the preview law is a mistake, not ignored
        ("yaw_lag_s = 0.5", "driver.yaw_lag_s", "pure pursuit"),
    ] {
        let p = dir.path().join("s.toml");
        std::fs::write(&p, base.replace("LAW", law)).unwrap();
        let e = Scene::load(&p)
            .and_then(|s| s.run(&mut |_| {}))
            .unwrap_err()
            .to_string();
        assert!(e.contains(key) && e.contains(value), "{law}: {e}");
    }
    // The same scene with a good preview law runs.
    let p = dir.path().join("s.toml");
    std::fs::write(&p, base.replace("LAW", "law = \"preview\"")).unwrap();
    Scene::load(&p).unwrap().run(&mut |_| {}).unwrap();
}

/// A body faster than any part of a road vehicle (1000 m/s) stops the run as diverged, naming
/// the link, although its state is still finite (a world that blows up without overflowing).
#[test]
fn a_runaway_body_stops_the_run() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("m.urdf"),
        r#"<robot name="m">
  <link name="ground"/>
  <link name="body"><inertial><mass value="10"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="free" type="floating"><parent link="ground"/><child link="body"/></joint>
</robot>"#,
    )
    .unwrap();
    let text = |v: f64| {
        format!(
            "model = \"m.urdf\"\n[run]\nduration_s = 0.05\n[solver]\ngravity_m_s2 = [0.0, 0.0, 0.0]\n\
             [vehicle]\nspeed_m_s = {v}\n"
        )
    };
    let p = dir.path().join("s.toml");
    std::fs::write(&p, text(900.0)).unwrap();
    Scene::load(&p).unwrap().run(&mut |_| {}).unwrap();
    std::fs::write(&p, text(1100.0)).unwrap();
    let e = Scene::load(&p)
        .unwrap()
        .run(&mut |_| {})
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("diverged") && e.contains("\"body\" runs away"),
        "{e}"
    );
}

#[test]
fn a_recorded_csv_reads_back_bit_for_bit() {
    // The recorder writes each value's shortest round-trip digits: reading the file gives the
    // very f64 recorded (a replay shows the run exactly), at the extremes of the format too:
    // negative zero, the smallest subnormal, the largest finite value, thirds, NaN (no value).
    let values = [
        0.0,
        -0.0,
        1.0 / 3.0,
        -2.0 / 3.0,
        std::f64::consts::PI,
        5e-324,
        2.2250738585072014e-308,
        f64::MAX,
        -1.0e-7,
        123456789.12345679,
        0.1 + 0.2,
        f64::NAN,
    ];
    let rec = truckdyn::sim::probes::Recorder {
        columns: vec!["t_s".into(), "a_m".into(), "b_m_s".into()],
        rows: values
            .iter()
            .enumerate()
            .map(|(i, v)| vec![i as f64 * 0.001, *v, -v / 7.0])
            .collect(),
    };
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("timeseries.csv");
    rec.write_csv(std::fs::File::create(&path).unwrap())
        .unwrap();
    let t = truckdyn::table::Table::read(&path).unwrap();
    for (c, name) in rec.columns.iter().enumerate() {
        let read = t.column_with_gaps(name).unwrap();
        assert_eq!(read.len(), values.len());
        for (r, row) in rec.rows.iter().enumerate() {
            let (want, got) = (row[c], read[r]);
            assert!(
                want.to_bits() == got.to_bits() || (want.is_nan() && got.is_nan()),
                "{name} row {r}: wrote {want:e}, read {got:e}"
            );
        }
    }
}
