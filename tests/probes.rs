//! Vector probes in the link's axes (`frame = "link"`) and the angular-velocity probe, against
//! the closed form of a disc spinning at a constant rate about a vertical axle: ω about z, the
//! rim point's velocity (0, ω r, 0) and centripetal acceleration (−ω² r, 0, 0) in the disc's
//! axes, rotating vectors in the world's.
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
