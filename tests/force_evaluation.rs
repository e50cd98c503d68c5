//! When in the step the force elements see the bodies (`[solver] force_evaluation`): undamped
//! 20 Hz oscillators against their closed form x0 cos ωt over 20 periods, on Rapier's impulse
//! joints, no gravity: 1 kg on a prismatic joint with a 15.8 kN/m spring element (the
//! predicted translation), and 0.01 kg m² on a revolute joint with a 158 N m/rad torsional
//! bushing (the predicted rotation).

mod common;

use std::path::Path;
use truckdyn::scene::Scene;

/// Writes the translational oscillator and a scene with `iterations` Rapier sub-steps at step
/// `dt`.
fn oscillator(dir: &Path, dt: f64, iterations: usize, evaluation: &str) -> Scene {
    oscillator_of(dir, dt, iterations, evaluation, false)
}

/// The torsional oscillator (a bushing about the joint's axis).
fn torsional(dir: &Path, dt: f64, evaluation: &str) -> Scene {
    oscillator_of(dir, dt, 4, evaluation, true)
}

fn oscillator_of(dir: &Path, dt: f64, iterations: usize, evaluation: &str, turn: bool) -> Scene {
    let spring = if turn {
        r#"<joint name="q" type="continuous"><parent link="world"/><child link="m"/><axis xyz="0 0 1"/></joint>
  <truckdyn:bushing name="s" stiffness="0 0 0 0 0 157.91367" damping="0 0 0 0 0 0">
    <truckdyn:body_a link="world"/><truckdyn:body_b link="m"/>
  </truckdyn:bushing>"#
    } else {
        r#"<joint name="q" type="prismatic"><parent link="world"/><child link="m"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="0" velocity="0"/></joint>
  <truckdyn:spring_damper name="s" stiffness="15791.367" damping="0">
    <truckdyn:body_a link="world" xyz="0 0 1"/><truckdyn:body_b link="m" xyz="0 0 0"/>
  </truckdyn:spring_damper>"#
    };
    let urdf = format!(
        r#"<?xml version="1.0"?>
<robot name="osc" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="world"/>
  <link name="m"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  {spring}
</robot>
"#
    );
    let file = if turn { "torsion.urdf" } else { "osc.urdf" };
    std::fs::write(dir.join(file), urdf).unwrap();
    let scene = format!(
        "model = \"{file}\"\n[run]\nduration_s = 1.0\n[solver]\ndt_s = {dt}\n\
         joints = \"impulse\"\niterations = {iterations}\nforce_evaluation = \"{evaluation}\"\n\
         gravity_m_s2 = [0.0, 0.0, 0.0]\n[[initial]]\njoint = \"q\"\nq = 0.01\n\
         [[probes]]\nname = \"q\"\ntype = \"joint\"\njoint = \"q\"\n"
    );
    let p = dir.join(format!("{file}_{evaluation}_{iterations}_{dt}.toml"));
    std::fs::write(&p, scene).unwrap();
    Scene::load(&p).unwrap()
}

/// (largest deviation from x0 cos ωt, m; the amplitude over the last 50 ms / x0).
fn against_closed_form(scene: &Scene) -> (f64, f64) {
    let rec = scene.run(&mut |_| {}).unwrap();
    let (t, q) = (
        rec.column("t_s").unwrap(),
        rec.column("q_m").or_else(|| rec.column("q_rad")).unwrap(),
    );
    let w = std::f64::consts::TAU * 20.0;
    let err = t
        .iter()
        .zip(&q)
        .map(|(t, q)| (q - 0.01 * (w * t).cos()).abs())
        .fold(0.0, f64::max);
    let amp = t
        .iter()
        .zip(&q)
        .filter(|(t, _)| **t > 0.95)
        .map(|(_, q)| q.abs())
        .fold(0.0, f64::max);
    (err, amp / 0.01)
}

/// With four Rapier sub-steps and the force held from the step's start, the positions lag the
/// held force and the oscillator gains energy (amplitude ×19 in 20 periods at 1 ms, ωh =
/// 0.126); evaluated at the predicted poses h (k − 1)/(2k) = 3h/8 into the step, it keeps its
/// amplitude within 3 % (−2.3 % measured) and converges in the second order: halving the step
/// divides the largest deviation by more than 3.5 (4.9; 8.7e-4 → 1.8e-4 m) and leaves the
/// amplitude within 0.5 % (−0.3 %).
#[test]
fn predicted_poses_make_the_held_force_second_order() {
    let dir = tempfile::tempdir().unwrap();
    let e1 = second_order(&|dt, e| oscillator(dir.path(), dt, 4, e), "translation, m");
    assert!(e1 < 1e-3, "{e1}");
}

/// The closed-form checks of both oscillators (`scene(dt, evaluation)`): from the step's start
/// the amplitude grows more than 15-fold (19.07 measured); predicted it stays within 3 % at 1 ms and 0.5 % at 0.5 ms,
/// and the largest deviation falls more than 3.5-fold when the step is halved. Returns that
/// deviation at 1 ms.
fn second_order(scene: &dyn Fn(f64, &str) -> Scene, what: &str) -> f64 {
    let (_, pumped) = against_closed_form(&scene(1e-3, "step_start"));
    let (e1, a1) = against_closed_form(&scene(1e-3, "predicted"));
    let (e2, a2) = against_closed_form(&scene(5e-4, "predicted"));
    println!(
        "{what}: step start amplitude x{pumped:.2}; predicted {e1:.3e}, x{a1:.4} at 1 ms, \
         {e2:.3e}, x{a2:.4} at 0.5 ms (order {:.2})",
        (e1 / e2).log2()
    );
    assert!(pumped > 15.0, "{pumped}");
    assert!(
        (a1 - 1.0).abs() < 0.03 && (a2 - 1.0).abs() < 0.005,
        "{a1} {a2}"
    );
    assert!(e1 / e2 > 3.5, "{e1} / {e2}");
    e1
}

/// With one Rapier sub-step the lead is 0: the record is the step start's bit for bit.
#[test]
fn with_one_sub_step_the_prediction_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let run = |evaluation: &str| {
        oscillator(dir.path(), 1e-3, 1, evaluation)
            .run(&mut |_| {})
            .unwrap()
            .rows
    };
    assert_eq!(run("step_start"), run("predicted"));
}

/// The same for a rotation: the body turns on its revolute joint against a torsional bushing;
/// predicted, its pose turns by the extrapolated angular velocity and the oscillator keeps its
/// amplitude within 3 % at 1 ms and converges in the second order (the deviation falls more
/// than 3.5-fold when the step is halved); from the step's start it gains energy.
#[test]
fn predicted_rotation_makes_the_held_moment_second_order() {
    let dir = tempfile::tempdir().unwrap();
    second_order(&|dt, e| torsional(dir.path(), dt, e), "rotation, rad");
}
