//! Recording and replaying a run: `truckdyn run` writes every link's pose to `poses.csv`; the
//! replay track reads it back and interpolates. Checked against the run's own position probe
//! (a different path through the simulation) and against the written precision.

use std::path::Path;
use truckdyn::scene::Scene;
use truckdyn::sim::replay::{PoseTrack, ProbeTrack};

#[test]
fn poses_csv_round_trips_and_agrees_with_the_position_probe() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scene = Scene::load(&root.join("scenes/double_wishbone_droop.toml")).unwrap();
    let (probes, poses) = scene.run_with_poses(&mut |_| {}).unwrap();
    assert_eq!(
        poses.columns.len(),
        1 + 7 * scene.model.links.len() + scene.model.elements.len()
    );
    assert_eq!(poses.rows.len(), probes.rows.len());
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("poses.csv");
    poses
        .write_csv(std::fs::File::create(&file).unwrap())
        .unwrap();
    let ts = dir.path().join("timeseries.csv");
    probes
        .write_csv(std::fs::File::create(&ts).unwrap())
        .unwrap();
    let track = PoseTrack::read(&file, &scene.model).unwrap();
    let wheel = scene.model.link_index("wheel_left").unwrap();
    // The wheel-centre probe (position of the wheel link origin) at every recorded row.
    let z = probes.column("wheel_centre_z_m").unwrap();
    let t = probes.column("t_s").unwrap();
    for k in (0..t.len()).step_by(50) {
        let p = track.pose(wheel, t[k]).unwrap();
        assert!(
            (p.translation.z - z[k]).abs() < 1e-8,
            "t {}: pose z {} vs probe {}",
            t[k],
            p.translation.z,
            z[k]
        );
    }
    // Rotations: the recorded quaternion is the link's (unit, so the replay needs no repair),
    // and the spring-damper's recorded line force equals its own force output (the element's
    // channel vs the wrench projected on the attachment line: two different paths).
    let f_probe = probes.column("coilover_force_n").unwrap();
    let e = scene.model.element_index("coilover_left").unwrap();
    for k in (0..t.len()).step_by(50) {
        let q = track.pose(wheel, t[k]).unwrap().rotation;
        assert!(
            (q.quaternion().norm() - 1.0).abs() < 1e-9,
            "{q:?} {}",
            q.quaternion().norm()
        );
        let f = track.force(e, t[k]).unwrap();
        assert!(
            (f - f_probe[k]).abs() < 1e-6 * f_probe[k].abs().max(1.0),
            "t {}: line force {f} vs element force {}",
            t[k],
            f_probe[k]
        );
    }
    // Between samples the position is interpolated linearly.
    let (a, b) = (t[100], t[101]);
    let mid = track.pose(wheel, 0.5 * (a + b)).unwrap().translation.z;
    assert!((mid - 0.5 * (z[100] + z[101])).abs() < 1e-8);
    // Probe values at a time are the row at or before it.
    let values = ProbeTrack::read(&ts).unwrap().values(t[10] + 1e-9);
    let v = values
        .iter()
        .find(|(c, _)| c == "wheel_centre_z_m")
        .unwrap()
        .1;
    assert!((v - z[10]).abs() < 1e-8);
}

#[test]
fn a_pose_file_of_another_model_is_refused_with_the_link_named() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let quarter = Scene::load(&root.join("scenes/quarter_car_sine.toml")).unwrap();
    let corner = Scene::load(&root.join("scenes/double_wishbone_droop.toml")).unwrap();
    let (_, poses) = quarter.run_with_poses(&mut |_| {}).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("poses.csv");
    poses
        .write_csv(std::fs::File::create(&file).unwrap())
        .unwrap();
    let e = PoseTrack::read(&file, &corner.model)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("no pose columns for link") && e.contains("poses.csv"),
        "{e}"
    );
}
