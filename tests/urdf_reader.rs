//! truckdyn reads URDF itself (line-aware messages, urdfdom's leniency, no recursion); this
//! checks it against an independent reader, urdf-rs, on every file both accept: the ROS
//! corpus's expansions and the shipped models. Links, masses, inertias, centres of mass,
//! shapes, joints, origins, axes and limits must agree exactly.

use nalgebra::{Translation3, UnitQuaternion, Vector3};
use std::path::Path;
use truckdyn::model::{load_str, Geometry, JointKind, LoadOptions, Pose};

fn pose(p: &urdf_rs::Pose) -> Pose {
    Pose::from_parts(
        Translation3::from(Vector3::from(p.xyz.0)),
        UnitQuaternion::from_euler_angles(p.rpy.0[0], p.rpy.0[1], p.rpy.0[2]),
    )
}

fn close(a: &Pose, b: &Pose) -> bool {
    (a.translation.vector - b.translation.vector).norm()
        <= 1e-12 * (1.0 + a.translation.vector.norm())
        && a.rotation.angle_to(&b.rotation) <= 1e-12
}

fn compare(text: &str, name: &str) -> Option<usize> {
    let theirs = urdf_rs::read_from_string(text).ok()?;
    let ours = load_str(text, name, &LoadOptions::default())
        .unwrap_or_else(|e| panic!("{name}: urdf-rs reads it, truckdyn does not: {e}"));
    for l in &theirs.links {
        let i = ours
            .link_index(&l.name)
            .unwrap_or_else(|| panic!("{name}: link {}", l.name));
        let o = &ours.links[i];
        if let Some(oi) = o.inertial {
            let t = &l.inertial;
            assert_eq!(oi.mass, t.mass.value, "{name}: {}", l.name);
            let ti = &t.inertia;
            let want = [ti.ixx, ti.ixy, ti.ixz, ti.iyy, ti.iyz, ti.izz];
            let got = [
                oi.inertia[(0, 0)],
                oi.inertia[(0, 1)],
                oi.inertia[(0, 2)],
                oi.inertia[(1, 1)],
                oi.inertia[(1, 2)],
                oi.inertia[(2, 2)],
            ];
            assert_eq!(got, want, "{name}: {}", l.name);
            assert!(close(&oi.origin, &pose(&t.origin)), "{name}: {}", l.name);
        } else {
            assert_eq!(l.inertial.mass.value, 0.0, "{name}: {}", l.name);
        }
        assert_eq!(o.visuals.len(), l.visual.len(), "{name}: {}", l.name);
        assert_eq!(o.collisions.len(), l.collision.len(), "{name}: {}", l.name);
        for (ov, tv) in o.visuals.iter().zip(&l.visual) {
            assert!(close(&ov.origin, &pose(&tv.origin)), "{name}: {}", l.name);
            let same = match (&ov.geometry, &tv.geometry) {
                (Geometry::Box { size }, urdf_rs::Geometry::Box { size: s }) => *size == s.0,
                (
                    Geometry::Cylinder { radius, length },
                    urdf_rs::Geometry::Cylinder {
                        radius: r,
                        length: h,
                    },
                ) => radius == r && length == h,
                (Geometry::Sphere { radius }, urdf_rs::Geometry::Sphere { radius: r }) => {
                    radius == r
                }
                (
                    Geometry::Capsule { radius, length },
                    urdf_rs::Geometry::Capsule {
                        radius: r,
                        length: h,
                    },
                ) => radius == r && length == h,
                (
                    Geometry::Mesh { filename, scale },
                    urdf_rs::Geometry::Mesh {
                        filename: f,
                        scale: s,
                    },
                ) => filename == f && *scale == s.map(|s| s.0).unwrap_or([1.0; 3]),
                _ => false,
            };
            assert!(
                same,
                "{name}: {} {:?} vs {:?}",
                l.name, ov.geometry, tv.geometry
            );
        }
    }
    for j in &theirs.joints {
        let i = ours
            .joint_index(&j.name)
            .unwrap_or_else(|| panic!("{name}: joint {}", j.name));
        let o = &ours.joints[i];
        let kind = match j.joint_type {
            urdf_rs::JointType::Revolute => JointKind::Revolute,
            urdf_rs::JointType::Continuous => JointKind::Continuous,
            urdf_rs::JointType::Prismatic => JointKind::Prismatic,
            urdf_rs::JointType::Fixed => JointKind::Fixed,
            urdf_rs::JointType::Floating => JointKind::Floating,
            urdf_rs::JointType::Spherical => JointKind::Ball,
            urdf_rs::JointType::Planar => unreachable!(),
        };
        assert_eq!(o.kind, kind, "{name}: {}", j.name);
        assert_eq!(
            ours.links[o.parent].name, j.parent.link,
            "{name}: {}",
            j.name
        );
        assert_eq!(ours.links[o.child].name, j.child.link, "{name}: {}", j.name);
        assert!(close(&o.origin, &pose(&j.origin)), "{name}: {}", j.name);
        let axis = Vector3::from(j.axis.xyz.0);
        if matches!(
            kind,
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
        ) {
            assert!(
                (o.axis - axis / axis.norm()).norm() < 1e-15,
                "{name}: {}",
                j.name
            );
        }
        if let (Some(l), JointKind::Revolute | JointKind::Prismatic) = (o.limits, kind) {
            assert_eq!(l, [j.limit.lower, j.limit.upper], "{name}: {}", j.name);
        }
    }
    Some(theirs.links.len())
}

#[test]
fn our_urdf_reader_agrees_with_urdf_rs() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut compared = 0;
    let mut links = 0;
    let mut dirs = vec![
        root.join("tests/data/ros/expected"),
        root.join("tests/data/xacro/expected"),
    ];
    for f in [
        "urdf/quarter_car.urdf",
        "urdf/quarter_truck_semi_active.urdf",
    ] {
        let text = std::fs::read_to_string(root.join(f)).unwrap();
        if let Some(n) = compare(&text, f) {
            compared += 1;
            links += n;
        }
    }
    while let Some(d) = dirs.pop() {
        let mut entries: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for p in entries {
            let text = std::fs::read_to_string(&p).unwrap();
            // Skip the cases that are not valid robots (tests/xacro_ros.rs lists why).
            let name = p.file_name().unwrap().to_string_lossy().to_string();
            if name.starts_with("xs_")
                || name.starts_with("jackal_accessories")
                || name.starts_with("pointgrey_test")
            {
                continue;
            }
            // The shipped models' expansions name files relative to urdf/, or to
            // urdf/subsystems/ for the elements the subsystem files write (`../mounts/...`).
            let as_named = if d.ends_with("xacro/expected") {
                let dir = if text.contains("\"../mounts/") || text.contains("\"../tyres/") {
                    root.join("urdf/subsystems")
                } else {
                    root.join("urdf")
                };
                dir.join(&name).display().to_string()
            } else {
                name.clone()
            };
            if let Some(n) = compare(&text, &as_named) {
                compared += 1;
                links += n;
            }
        }
    }
    eprintln!("compared {compared} files, {links} links");
    assert!(
        compared >= 25 && links > 500,
        "{compared} files, {links} links"
    );
}
