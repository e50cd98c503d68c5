//! xacro expansion on the shipped double-wishbone corner: properties, expressions, macros and
//! `--set` overrides, and model errors reported at the .xacro source line.
mod common;

use truckdyn::model::{expand_file, load, load_str, LoadOptions, Override};

fn ov(s: &str) -> Override {
    s.parse().unwrap()
}

#[test]
fn corner_expands_and_its_closures_are_assembled() {
    let m = common::load("urdf/double_wishbone_corner.urdf.xacro");
    assert_eq!(m.closures.len(), 2);
    assert_eq!(m.tree_dofs(), 9);
    assert_eq!(m.closed_dofs(), 3);
    assert!(m.notes.iter().all(|n| !n.contains("open")), "{:?}", m.notes);
    // The macro wrote the left corner: names from ${side}.
    for n in [
        "lower_arm_left",
        "upper_arm_left",
        "knuckle_left",
        "wheel_left",
        "tie_rod_left",
    ] {
        assert!(m.link_index(n).is_some(), "{n}");
    }
    // The box-inertia macro computed m (y² + z²)/12 for the lower arm, y its front-view length
    // |lbj_y − lca_front_y| = 0.52 m: 40 (0.52² + 0.08²)/12.
    let la = m.links[m.link_index("lower_arm_left").unwrap()]
        .inertial
        .unwrap();
    assert!((la.inertia[(0, 0)] - 40.0 * (0.52f64.powi(2) + 0.0064) / 12.0).abs() < 1e-12);
}

#[test]
fn set_overrides_change_the_geometry() {
    let path = common::repo("urdf/double_wishbone_corner.urdf.xacro");
    let base = load(&path, &LoadOptions::default()).unwrap();
    let opts = LoadOptions {
        overrides: vec![ov("rack_length=0.9"), ov("steering_arm_joint_z=0.47")],
        ..Default::default()
    };
    let changed = load(&path, &opts).unwrap();
    let j = |m: &truckdyn::model::Model, n: &str| m.joints[m.joint_index(n).unwrap()].origin;
    // Inner tie-rod point at rack_length / 2 on the rack (P1).
    assert!((j(&base, "tie_rod_left_inner").translation.y - 0.365).abs() < 1e-12);
    assert!((j(&changed, "tie_rod_left_inner").translation.y - 0.45).abs() < 1e-12);
    // P2 moves the steering-arm joint on the knuckle (0.47 m above the road, the lower ball
    // joint at 0.32 m) and leaves the rack at its height.
    let outer = |m: &truckdyn::model::Model| {
        m.closures
            .iter()
            .find(|c| c.name == "tie_rod_left_outer")
            .unwrap()
            .p_b
    };
    assert!((outer(&changed).z - 0.15).abs() < 1e-12);
    assert!((outer(&base).z - 0.13).abs() < 1e-12);
    assert_eq!(
        j(&changed, "rack").translation.z,
        j(&base, "rack").translation.z
    );
    // The expansion is plain URDF that loads by itself.
    let text = expand_file(&path, &opts).unwrap().text;
    assert!(!text.contains("xacro:") && !text.contains("${"));
    let again = load_str(&text, "expanded.urdf", &LoadOptions::default()).unwrap();
    assert_eq!(again.links.len(), changed.links.len());
    // A property the file does not define is an error, not silently ignored.
    let e = load(
        &path,
        &LoadOptions {
            overrides: vec![ov("rack_lenght=0.9")],
            ..Default::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("rack_lenght"), "{e}");
}

#[test]
fn model_errors_point_at_the_xacro_source_line() {
    let src = r#"<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="m" value="-1"/>
  <link name="base"/>
  <xacro:macro name="arm" params="n">
    <link name="arm_${n}">
      <inertial><mass value="${m}"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    </link>
    <joint name="j_${n}" type="continuous"><parent link="base"/><child link="arm_${n}"/></joint>
  </xacro:macro>
  <xacro:arm n="1"/>
</robot>"#;
    let e = load_str(src, "arm.urdf.xacro", &LoadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("arm.urdf.xacro:5")
            && e.contains("link \"arm_1\"")
            && e.contains("mass value=\"-1\""),
        "{e}"
    );
    // With the property overridden the same file loads.
    let ok = load_str(
        src,
        "arm.urdf.xacro",
        &LoadOptions {
            overrides: vec![ov("m=2.5")],
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(ok.links[1].inertial.unwrap().mass, 2.5);
}
