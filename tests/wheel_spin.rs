//! Folded wheels (`[solver] wheels = "folded"`, src/sim/wheel_spin.rs) against closed forms and
//! against the same wheel as a Rapier body on its revolute joint: spin-up under a joint torque,
//! a gyroscope's precession, a commanded brake (which keeps its wheel a body), and the ride
//! run of the tractor-semitrailer (the cab's comfort figures).
mod common;

use truckdyn::scene::Scene;

/// A carrier on a floating joint 5 m above the road (the tyre never touches it) with a 30 kg
/// wheel (I_s = 20 kg m² about y, 11 kg m² across) on a continuous joint, with a brake.
fn gyro_files(dir: &std::path::Path) {
    let tir = common::repo("urdf/tyres/CityBus_Pac02Tire.tir");
    std::fs::write(
        dir.join("gyro.urdf"),
        format!(
            r#"<robot name="gyro" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="world"/>
  <link name="carrier"><inertial><mass value="50"/><inertia ixx="4" ixy="0" ixz="0" iyy="3" iyz="0" izz="4"/></inertial></link>
  <link name="wheel"><inertial><mass value="30"/><inertia ixx="11" ixy="0" ixz="0" iyy="20" iyz="0" izz="11"/></inertial></link>
  <joint name="free" type="floating"><parent link="world"/><child link="carrier"/><origin xyz="0 0 5"/></joint>
  <joint name="spin" type="continuous"><parent link="carrier"/><child link="wheel"/><origin xyz="0 0.3 0"/><axis xyz="0 1 0"/></joint>
  <truckdyn:tyre name="tyre" link="wheel" tir="{}" contact="point"/>
  <truckdyn:brake name="brake" joint="spin" gain="100"/>
</robot>"#,
            tir.display()
        ),
    )
    .unwrap();
}

/// Runs the gyro scene with `extra` TOML (inputs, initial conditions) in `wheels` mode.
fn run_gyro(
    dir: &std::path::Path,
    wheels: &str,
    duration: f64,
    extra: &str,
) -> truckdyn::sim::probes::Recorder {
    let text = format!(
        "model = \"gyro.urdf\"\n[run]\nduration_s = {duration}\noutput_dt_s = 0.01\n\
         [solver]\ngravity_m_s2 = [0.0, 0.0, 0.0]\njoints = \"impulse\"\niterations = 4\n\
         wheels = \"{wheels}\"\n\
         [[probes]]\nname = \"spin\"\ntype = \"angular_velocity\"\nlink = \"wheel\"\nframe = \"link\"\n\
         [[probes]]\nname = \"carrier\"\ntype = \"attitude\"\nlink = \"carrier\"\n\
         [[probes]]\nname = \"q\"\ntype = \"joint\"\njoint = \"spin\"\n{extra}"
    );
    std::fs::write(dir.join(format!("{wheels}.toml")), text).unwrap();
    let scene = Scene::load(&dir.join(format!("{wheels}.toml"))).unwrap();
    scene.run(&mut |_| {}).unwrap()
}

/// A joint torque T on the wheel spins it up at T/I_s about the carrier, and the carrier the
/// other way at T/I_c (I_c = 3 kg m², the carrier's own about y: the wheel's mass 0.3 m along
/// y adds nothing about y): the relative angle after t is ½ T t² (1/I_s + 1/I_c). Both
/// mappings, against the closed form, to 1e-9.
#[test]
fn a_joint_torque_spins_a_folded_wheel_up_as_the_closed_form() {
    let dir = tempfile::tempdir().unwrap();
    gyro_files(dir.path());
    let extra = "[[inputs]]\ntype = \"joint_torque\"\njoint = \"spin\"\nsignal = { type = \"constant\", value = 40.0 }\n";
    // the carrier's inertia about y: its own 3 kg m² (the wheel's y inertia is the spin, and
    // its mass sits on the y axis: no parallel-axis term)
    let (t_end, tau, i_s, i_c) = (1.0, 40.0, 20.0, 3.0);
    for wheels in ["bodies", "folded"] {
        let rec = run_gyro(dir.path(), wheels, t_end, extra);
        let t = rec.column("t_s").unwrap();
        let w = rec.column("spin_y_rad_s").unwrap();
        let n = t.len() - 1;
        // the wheel's absolute rate T t / I_s
        let want = tau * t[n] / i_s;
        println!(
            "{wheels}: spin {} rad/s at {} s, closed form {want}",
            w[n], t[n]
        );
        assert!(
            (w[n] - want).abs() < 1e-9 * want,
            "{wheels}: {} vs {want}",
            w[n]
        );
        let q = rec.column("q_rad").unwrap();
        // the relative angle ½ c t², c = T (1/I_s + 1/I_c), compared modulo a turn: the folded
        // wheel's trapezoid is exact; Rapier's symplectic Euler over its 4 sub-steps leads by
        // ½ c t h/4
        let c = tau * (1.0 / i_s + 1.0 / i_c);
        let want = 0.5 * c * t[n] * t[n];
        let off = (q[n] - want + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        println!(
            "{wheels}: angle {} rad, closed form {want} (mod 2π: {off:e} off)",
            q[n]
        );
        // (the body's lead agrees within 0.2 %, its joint's residual)
        let (lead, tol) = if wheels == "folded" {
            (0.0, 1e-9 * want)
        } else {
            let lead = 0.5 * c * t[n] * 1e-3 / 4.0;
            (lead, 0.01 * lead)
        };
        assert!((off - lead).abs() < tol, "{wheels}: {} vs {want}", q[n]);
    }
}

/// A brake of capacity C = g p decelerates a wheel spinning at w₀ relative to its carrier at
/// C (1/I_s + 1/I_c) and holds it locked: w₀ = 10 rad/s, C = 100 N m stops it after
/// w₀ / (C (1/20 + 1/3)) = 0.2609 s. A commanded brake keeps its wheel a Rapier body under
/// `wheels = "folded"` (its lock is solved with the carrier's joints): the two records agree
/// bit for bit, follow the closed form, and the wheel stays locked (0 relative rate measured).
#[test]
fn a_commanded_brake_keeps_its_wheel_a_body() {
    let dir = tempfile::tempdir().unwrap();
    gyro_files(dir.path());
    let extra = "[[initial]]\njoint = \"spin\"\nqdot = 10.0\n\
                 [[inputs]]\ntype = \"brake_pressure\"\nsignal = { type = \"constant\", value = 1.0 }\n\
                 [[probes]]\nname = \"rate\"\ntype = \"angular_velocity\"\nlink = \"carrier\"\nframe = \"link\"\n";
    let stop = 10.0 / (100.0 * (1.0 / 20.0 + 1.0 / 3.0));
    let recs: Vec<_> = ["bodies", "folded"]
        .iter()
        .map(|w| run_gyro(dir.path(), w, 0.6, extra))
        .collect();
    assert_eq!(recs[0].rows, recs[1].rows);
    let rec = &recs[0];
    let t = rec.column("t_s").unwrap();
    let ws = rec.column("spin_y_rad_s").unwrap();
    let wc = rec.column("rate_y_rad_s").unwrap();
    let rel: Vec<f64> = ws.iter().zip(&wc).map(|(a, b)| a - b).collect();
    // halfway to the stop: the linear decay
    let k = t.iter().position(|&x| x >= 0.5 * stop).unwrap();
    let want = 10.0 * (1.0 - t[k] / stop);
    println!("relative rate {} at {} s, closed form {want}", rel[k], t[k]);
    assert!((rel[k] - want).abs() < 1e-9, "{} vs {want}", rel[k]);
    let after = t.iter().position(|&x| x >= stop + 0.02).unwrap();
    let creep = rel[after..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    println!("largest relative rate after the stop {creep:e} rad/s");
    assert!(creep < 1e-9, "{creep}");
}

/// A gyroscope: the wheel spinning at w = 100 rad/s (I_s = 20 kg m²) and a constant torque
/// τ = 100 N m on the carrier about x precess the spin axis about z at τ/(I_s w) = 0.05 rad/s
/// (the fast-top limit; the nutation's amplitude is about τ I_t/(I_s w)² = 4e-4 rad). The
/// folded wheel's gyroscopic moment on its carrier against that closed form (1 %; 0.26 %
/// measured) and against Rapier's own gyroscopic integration of the wheel body (0.1 % of the
/// turn; 0.02 % measured).
#[test]
fn a_folded_wheel_precesses_like_a_gyroscope() {
    let dir = tempfile::tempdir().unwrap();
    gyro_files(dir.path());
    let extra = "[[initial]]\njoint = \"spin\"\nqdot = 100.0\n\
                 [[inputs]]\ntype = \"torque\"\nlink = \"carrier\"\naxis = [1.0, 0.0, 0.0]\n\
                 signal = { type = \"constant\", value = 100.0 }\n";
    let t_end = 2.0;
    let mut yaw_end = Vec::new();
    for wheels in ["bodies", "folded"] {
        let rec = run_gyro(dir.path(), wheels, t_end, extra);
        let yaw = rec.column("carrier_yaw_rad").unwrap();
        let t = rec.column("t_s").unwrap();
        let n = t.len() - 1;
        let want = 100.0 / (20.0 * 100.0) * t[n];
        println!(
            "{wheels}: yaw {} rad at {} s, precession {want}",
            yaw[n], t[n]
        );
        // dh/dt = τ: the spin axis +y turns towards +x, a negative yaw
        assert!((yaw[n] + want).abs() < 0.01 * want, "{wheels}: {}", yaw[n]);
        yaw_end.push(yaw[n]);
    }
    assert!(
        (yaw_end[0] - yaw_end[1]).abs() < 1e-3 * yaw_end[0].abs(),
        "{yaw_end:?}"
    );
}

/// The tractor-semitrailer's rough-road ride (IFS, class C at 80 km/h, 25 s) with its ten
/// wheels folded against the same run with them as bodies: every comfort figure of the cab
/// points and the seat within 0.6 % (at most 0.47 % measured, the cab floor rear's lateral
/// figure above 4 Hz). For scale, the cab floor's lateral figures at the scene's 1 ms are
/// 0.6–1.6 % from their values at 0.25 ms (docs/vehicle.md): the two mappings agree within
/// the step's own accuracy.
#[test]
fn folded_wheels_ride_as_wheel_bodies() {
    use truckdyn::sim::WheelMode;
    let mut figures = Vec::new();
    for wheels in [WheelMode::Bodies, WheelMode::Folded] {
        let mut scene = Scene::load(&common::repo("scenes/ride_rough_ifs.toml")).unwrap();
        scene.spec.run.duration_s = 25.0;
        scene.spec.solver.wheels = wheels;
        let (sim, _) = scene.build().unwrap();
        let bodies = sim.bodies.len();
        drop(sim);
        let rec = scene.run(&mut |_| {}).unwrap();
        let c = scene.comfort(&rec).unwrap();
        println!("{wheels:?}: {bodies} Rapier bodies");
        figures.push((bodies, c));
    }
    assert_eq!(
        figures[0].0 - figures[1].0,
        10,
        "the ten wheels leave Rapier"
    );
    for ((col, _, a), (_, _, b)) in figures[0].1.iter().zip(&figures[1].1) {
        for (x, y, what) in [
            (a.weighted_rms_m_s2, b.weighted_rms_m_s2, "weighted r.m.s."),
            (
                a.weighted_rms_above_4hz_m_s2,
                b.weighted_rms_above_4hz_m_s2,
                "above 4 Hz",
            ),
            (a.vdv_m_s1_75, b.vdv_m_s1_75, "VDV"),
        ] {
            let d = (y - x).abs() / x;
            println!(
                "{col} {what}: bodies {x:.5}, folded {y:.5} ({:.2} %)",
                100.0 * d
            );
            assert!(d < 0.006, "{col} {what}: {x} vs {y}");
        }
    }
}

/// A folded wheel's spin joint has no Rapier joint and so no reaction: a `joint_reaction`
/// probe on it is refused naming the probe, the joint and the setting; the wheel as a body
/// reports it.
#[test]
fn a_folded_joint_refuses_a_reaction_probe() {
    let dir = tempfile::tempdir().unwrap();
    gyro_files(dir.path());
    let probe = "[[probes]]\nname = \"r\"\ntype = \"joint_reaction\"\njoint = \"spin\"\n";
    for wheels in ["bodies", "folded"] {
        let text = format!(
            "model = \"gyro.urdf\"\n[run]\nduration_s = 0.01\n[solver]\njoints = \"impulse\"\n\
             wheels = \"{wheels}\"\n{probe}"
        );
        std::fs::write(dir.path().join("r.toml"), text).unwrap();
        let scene = Scene::load(&dir.path().join("r.toml")).unwrap();
        let r = scene.run(&mut |_| {});
        match wheels {
            "bodies" => assert!(r.is_ok(), "{:?}", r.err()),
            _ => {
                let Err(e) = r else {
                    panic!("a joint_reaction probe on a folded joint ran")
                };
                let e = e.to_string();
                assert!(
                    e.contains("probe \"r\"") && e.contains("\"spin\"") && e.contains("folded"),
                    "{e}"
                );
            }
        }
    }
}

/// Only an axisymmetric wheel folds (its inertia less the spin is then the same at every
/// angle): with unequal transverse inertias (11 and 12 kg m²) the wheel stays a Rapier body.
#[test]
fn an_unbalanced_wheel_stays_a_body() {
    let dir = tempfile::tempdir().unwrap();
    gyro_files(dir.path());
    let count = |urdf: &str| {
        std::fs::write(dir.path().join("g2.urdf"), urdf).unwrap();
        let text = "model = \"g2.urdf\"\n[run]\nduration_s = 0.01\n[solver]\nwheels = \"folded\"\n";
        std::fs::write(dir.path().join("g2.toml"), text).unwrap();
        let scene = Scene::load(&dir.path().join("g2.toml")).unwrap();
        scene.build().unwrap().0.bodies.len()
    };
    let round = std::fs::read_to_string(dir.path().join("gyro.urdf")).unwrap();
    let unbalanced = round.replace(
        r#"ixx="11" ixy="0" ixz="0" iyy="20" iyz="0" izz="11""#,
        r#"ixx="11" ixy="0" ixz="0" iyy="20" iyz="0" izz="12""#,
    );
    assert_ne!(round, unbalanced);
    // world, carrier (+ the folded wheel) / world, carrier, wheel
    assert_eq!((count(&round), count(&unbalanced)), (2, 3));
}

/// A joint the scene names in `solver.impulse_joints` stays in Rapier: the wheel on it is a
/// body even under `wheels = "folded"`.
#[test]
fn a_joint_named_as_an_impulse_joint_keeps_its_wheel_a_body() {
    let dir = tempfile::tempdir().unwrap();
    gyro_files(dir.path());
    let count = |solver: &str| {
        let text = format!(
            "model = \"gyro.urdf\"\n[run]\nduration_s = 0.01\n[solver]\nwheels = \"folded\"\n{solver}"
        );
        std::fs::write(dir.path().join("g3.toml"), text).unwrap();
        let scene = Scene::load(&dir.path().join("g3.toml")).unwrap();
        scene.build().unwrap().0.bodies.len()
    };
    // world, carrier (+ the folded wheel) / world, carrier, wheel
    assert_eq!((count(""), count("impulse_joints = [\"spin\"]\n")), (2, 3));
}

/// `link_pose_at_forces` of a folded wheel's link is its pose when the forces were evaluated,
/// the start of the step (what a transmitted-force probe needs): after each step it equals the
/// pose before the step, though the wheel turns (0.4 mrad a step by 0.2 s under a 40 N m
/// torque).
#[test]
fn a_folded_wheel_link_pose_at_forces_is_the_pose_at_the_start_of_the_step() {
    let dir = tempfile::tempdir().unwrap();
    gyro_files(dir.path());
    let text = "model = \"gyro.urdf\"\n[run]\nduration_s = 1.0\n\
                [solver]\ngravity_m_s2 = [0.0, 0.0, 0.0]\njoints = \"impulse\"\nwheels = \"folded\"\n\
                [[inputs]]\ntype = \"joint_torque\"\njoint = \"spin\"\nsignal = { type = \"constant\", value = 40.0 }\n";
    std::fs::write(dir.path().join("p.toml"), text).unwrap();
    let scene = Scene::load(&dir.path().join("p.toml")).unwrap();
    let (mut sim, _) = scene.build().unwrap();
    let wheel = sim.model.link_index("wheel").unwrap();
    let mut turned = 0.0f64;
    for _ in 0..200 {
        let before = sim.link_pose(wheel);
        sim.step().unwrap();
        let at_forces = sim.link_pose_at_forces(wheel);
        assert!(
            (at_forces.rotation.angle_to(&before.rotation)) < 1e-12
                && (at_forces.translation.vector - before.translation.vector).norm() < 1e-12,
            "at t = {}",
            sim.time()
        );
        turned = turned.max(sim.link_pose(wheel).rotation.angle_to(&before.rotation));
    }
    assert!(turned > 3e-4, "the wheel turned {turned} rad a step");
}

/// Builds `model` (a file in `dir`) under `wheels` with the extra TOML `inputs`, steps it
/// `steps` times and returns (Rapier bodies, kinetic energy, potential energy).
fn energies_after(
    dir: &std::path::Path,
    model: &str,
    wheels: &str,
    steps: usize,
    inputs: &str,
) -> (usize, f64, f64) {
    let text = format!(
        "model = \"{model}\"\n[run]\nduration_s = 1.0\n\
         [solver]\njoints = \"impulse\"\nwheels = \"{wheels}\"\n{inputs}"
    );
    let path = dir.join(format!("energies_{wheels}.toml"));
    std::fs::write(&path, text).unwrap();
    let (mut sim, _) = Scene::load(&path).unwrap().build().unwrap();
    for _ in 0..steps {
        sim.step().unwrap();
    }
    (
        sim.bodies.len(),
        sim.kinetic_energy(),
        sim.potential_energy(),
    )
}

/// A wheel folded into a fixed carrier (no dynamic body) keeps its energies: the kinetic
/// energy ½ I_s w² and the potential energy m g z of the wheel as a body, 1e-12 relative after
/// a 40 N m spin-up for 0.5 s (2e-13 and 5e-14 measured), and the kinetic energy as the closed
/// form (1e-12; 2e-13).
#[test]
fn a_wheel_folded_into_a_fixed_carrier_keeps_its_energies() {
    let dir = tempfile::tempdir().unwrap();
    gyro_files(dir.path());
    let urdf = std::fs::read_to_string(dir.path().join("gyro.urdf"))
        .unwrap()
        .replace(
            r#"<joint name="free" type="floating">"#,
            r#"<joint name="free" type="fixed">"#,
        );
    assert!(urdf.contains(r#"type="fixed""#));
    std::fs::write(dir.path().join("fixed.urdf"), urdf).unwrap();
    let spin_up = "[[inputs]]\ntype = \"joint_torque\"\njoint = \"spin\"\nsignal = { type = \"constant\", value = 40.0 }\n";
    let energies = |wheels: &str| energies_after(dir.path(), "fixed.urdf", wheels, 500, spin_up);
    let (nb, kb, pb) = energies("bodies");
    let (nf, kf, pf) = energies("folded");
    println!("bodies {nb}: {kb} J, {pb} J; folded {nf}: {kf} J, {pf} J");
    // the world with the carrier / the wheel besides
    assert_eq!((nf, nb), (1, 2));
    // w = T t / I_s = 1 rad/s: ½ I_s w² = 10 J; −m g·z = 30 × 9.81 × 5 = 1471.5 J
    assert!((kb - 10.0).abs() < 1e-12 * 10.0, "{kb}");
    assert!((kf - kb).abs() < 1e-12 * kb, "{kf} vs {kb}");
    assert!((pb - 30.0 * 9.81 * 5.0).abs() < 1e-12 * pb, "{pb}");
    assert!((pf - pb).abs() < 1e-12 * pb, "{pf} vs {pb}");
}

/// A wheel folded into a kinematic carrier (moved by a prescribed lift, 0.1 m at 1 Hz) keeps
/// the kinetic and potential energy of the wheel as a body: ½ m v² of the lift and ½ ωᵀ I ω
/// of its spin, with the wheel's inertial frame turned 90° about x (its spin inertia on the
/// frame's z), and m g z; after a 40 N m spin-up for 0.55 s the two mappings within 1e-9
/// (3e-10 measured; the potential energy within 1e-12, 6e-14) and the closed form within 1e-3 (6e-4: the lift's speed is Rapier's
/// step-averaged one).
#[test]
fn a_wheel_folded_into_a_kinematic_carrier_keeps_its_energies() {
    let dir = tempfile::tempdir().unwrap();
    let tir = common::repo("urdf/tyres/CityBus_Pac02Tire.tir");
    std::fs::write(
        dir.path().join("lift.urdf"),
        format!(
            r#"<robot name="lift" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="world"/>
  <link name="carrier"><inertial><mass value="50"/><inertia ixx="4" ixy="0" ixz="0" iyy="3" iyz="0" izz="4"/></inertial></link>
  <link name="wheel"><inertial><origin rpy="1.5707963267948966 0 0"/><mass value="30"/><inertia ixx="11" ixy="0" ixz="0" iyy="11" iyz="0" izz="20"/></inertial></link>
  <joint name="lift" type="prismatic"><parent link="world"/><child link="carrier"/><origin xyz="0 0 5"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1e6" velocity="10"/></joint>
  <joint name="spin" type="continuous"><parent link="carrier"/><child link="wheel"/><origin xyz="0 0.3 0"/><axis xyz="0 1 0"/></joint>
  <truckdyn:tyre name="tyre" link="wheel" tir="{}" contact="point"/>
</robot>"#,
            tir.display()
        ),
    )
    .unwrap();
    let inputs = "[[inputs]]\ntype = \"joint_torque\"\njoint = \"spin\"\nsignal = { type = \"constant\", value = 40.0 }\n\
                  [[inputs]]\ntype = \"joint_motion\"\njoint = \"lift\"\nsignal = { type = \"sine\", amplitude = 0.1, frequency_hz = 1.0 }\n";
    let energies = |wheels: &str| energies_after(dir.path(), "lift.urdf", wheels, 550, inputs);
    let (nb, kb, pb) = energies("bodies");
    let (nf, kf, pf) = energies("folded");
    println!("bodies {nb}: {kb} J, {pb} J; folded {nf}: {kf} J, {pf} J");
    // world, the lifted carrier (+ the folded wheel) / and the wheel
    assert_eq!((nf, nb), (2, 3));
    // the spin: w = T t / I_s = 1.1 rad/s, ½ I_s w² = 12.1 J; the lift's speed at 0.55 s:
    // 0.2 π cos(1.1 π) = −0.598 m/s, ½ m v² = 5.36 J (the carrier's own, kinematic, not counted)
    let v: f64 = 0.2 * std::f64::consts::PI * (1.1 * std::f64::consts::PI).cos();
    let want = 12.1 + 0.5 * 30.0 * v * v;
    assert!((kf / want - 1.0).abs() < 1e-3, "{kf} vs {want}");
    assert!((kf / kb - 1.0).abs() < 1e-9, "{kf} vs {kb}");
    assert!((pf / pb - 1.0).abs() < 1e-12, "{pf} vs {pb}");
}
