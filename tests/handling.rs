//! Handling: the joint-coupling element (steering gear, IFS anti-roll bar) against closed forms,
//! the ramp-steer understeer test against the linear bicycle model of the same tractor, and the
//! sine-sweep steering frequency response against a sine dwell at the thesis's 0.2 Hz.

mod common;

use std::path::Path;
use truckdyn::handling::steering_frf::{steering_frf, SteeringSweep};
use truckdyn::handling::understeer::{ramp_steer, RampSteer};
use truckdyn::handling::{Servo, VehicleParts};
use truckdyn::scene::Scene;

const K: f64 = 115.0; // torsion bar, N m/rad
const A: f64 = 15.0; // assist
const RHO: f64 = -0.0125; // m/rad
const KR: f64 = 2.0e5; // rack spring, N/m
const M_RACK: f64 = 10.0;

/// A column on the ground driven to θ₀, a 10 kg rack on a spring to the ground, the steering
/// gear between them; no gravity.
fn gear_rig(dir: &Path, theta0: f64) -> std::path::PathBuf {
    let urdf = format!(
        r#"<?xml version="1.0"?>
<robot name="gear_rig" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="world"/>
  <link name="column"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.06"/></inertial></link>
  <joint name="steering_wheel" type="continuous"><parent link="world"/><child link="column"/><axis xyz="0 0 1"/></joint>
  <link name="rack"><inertial><mass value="{M_RACK}"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="rack" type="prismatic"><parent link="world"/><child link="rack"/><origin xyz="0 0 -0.5"/><axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="0.2" effort="0" velocity="0"/></joint>
  <truckdyn:spring_damper name="rack_spring" stiffness="{KR}" damping="2000">
    <truckdyn:body_a link="world" xyz="0 1 -0.5"/><truckdyn:body_b link="rack" xyz="0 0 0"/>
  </truckdyn:spring_damper>
  <truckdyn:steering_gear name="gear" input="steering_wheel" output="rack" ratio="{RHO}"
      torsion_stiffness="{K}" torsion_damping="0.2" assist="{A}"/>
</robot>
"#
    );
    std::fs::write(dir.join("rig.urdf"), urdf).unwrap();
    let scene = format!(
        r#"model = "rig.urdf"
[run]
duration_s = 3.0
[solver]
dt_s = 0.001
gravity_m_s2 = [0.0, 0.0, 0.0]
[[inputs]]
type = "joint_motion"
joint = "steering_wheel"
signal = {{ type = "step", time_s = 0.1, value = {theta0}, rise_s = 0.5 }}
[[probes]]
name = "gear"
type = "element"
element = "gear"
"#
    );
    let p = dir.join("rig.toml");
    std::fs::write(&p, scene).unwrap();
    p
}

/// Statics of the gear: with the column at θ₀ the rack sits where the assisted torsion bar
/// balances the spring, (1 + A) k (θ₀ − x/ρ)/ρ = k_r x, i.e.
/// x = (1 + A) k θ₀/ρ / (k_r + (1 + A) k/ρ²), and the torsion-bar torque is k (θ₀ − x/ρ).
#[test]
fn the_steering_gear_holds_the_rack_where_the_closed_form_puts_it() {
    let dir = tempfile::tempdir().unwrap();
    let theta0 = 0.3;
    let scene = Scene::load(&gear_rig(dir.path(), theta0)).unwrap();
    let rec = scene.run(&mut |_| {}).unwrap();
    let x = *rec.column("gear_output_m").unwrap().last().unwrap();
    let t = *rec.column("gear_torque_n_m").unwrap().last().unwrap();
    let ka = (1.0 + A) * K / (RHO * RHO);
    let x_want = (1.0 + A) * K * theta0 / RHO / (KR + ka);
    let t_want = K * (theta0 - x_want / RHO);
    println!("rack {x:.9e} m (closed form {x_want:.9e}), torque {t:.6} N m ({t_want:.6})");
    assert!((x / x_want - 1.0).abs() < 1e-8, "{x} vs {x_want}");
    assert!((t / t_want - 1.0).abs() < 1e-6, "{t} vs {t_want}");
}

/// The linearisation sees the gear: with the column driven, the rack's natural frequency is
/// √((k_r + (1 + A) k/ρ²)/m)/2π.
#[test]
fn the_linearised_gear_stiffens_the_rack_as_the_closed_form() {
    let dir = tempfile::tempdir().unwrap();
    let scene = Scene::load(&gear_rig(dir.path(), 0.0)).unwrap();
    let modes = scene.modes("rack", 10.0, 1e-4).unwrap();
    let ka = (1.0 + A) * K / (RHO * RHO);
    let want = ((KR + ka) / M_RACK).sqrt() / std::f64::consts::TAU;
    let got = modes
        .iter()
        .map(|m| m.undamped_freq_hz)
        .min_by(|a, b| (a - want).abs().total_cmp(&(b - want).abs()))
        .unwrap();
    println!("rack mode {got:.9} Hz, closed form {want:.9} Hz");
    assert!((got / want - 1.0).abs() < 1e-9, "{got} vs {want}");
}

/// An anti-roll bar as a joint coupling (ratio −1) between two mirrored arms pivoting about x,
/// each on a torsion spring k_s to the ground: the "bounce" mode (q_L = −q_R) keeps
/// √(k_s/I), the "roll" mode (q_L = q_R) stiffens to √((k_s + 2 k_c)/I).
#[test]
fn the_anti_roll_bar_couples_roll_and_leaves_bounce() {
    let dir = tempfile::tempdir().unwrap();
    let (ks, kc, i): (f64, f64, f64) = (1000.0, 400.0, 2.0);
    let arm = |side: &str, y: f64| {
        format!(
            r#"<link name="arm_{side}"><inertial><mass value="1"/><inertia ixx="{i}" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="arm_{side}" type="revolute"><parent link="world"/><child link="arm_{side}"/><origin xyz="0 {y} 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="0" velocity="0"/></joint>
  <truckdyn:bushing name="spring_{side}" stiffness="0 0 0 {ks} 0 0" damping="0 0 0 0 0 0">
    <truckdyn:body_a link="world" xyz="0 {y} 0"/><truckdyn:body_b link="arm_{side}" xyz="0 0 0"/>
  </truckdyn:bushing>"#
        )
    };
    let urdf = format!(
        r#"<?xml version="1.0"?>
<robot name="arb" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="world"/>
  {}
  {}
  <truckdyn:joint_coupling name="bar" input="arm_left" output="arm_right" ratio="-1" stiffness="{kc}"/>
</robot>"#,
        arm("left", 0.5),
        arm("right", -0.5)
    );
    std::fs::write(dir.path().join("arb.urdf"), urdf).unwrap();
    let p = dir.path().join("arb.toml");
    std::fs::write(
        &p,
        "model = \"arb.urdf\"\n[run]\nduration_s = 1.0\n[solver]\ndt_s = 0.001\ngravity_m_s2 = [0.0, 0.0, 0.0]\n",
    )
    .unwrap();
    let scene = Scene::load(&p).unwrap();
    let mut f: Vec<f64> = scene
        .modes("arm_left", 10.0, 1e-4)
        .unwrap()
        .iter()
        .map(|m| m.undamped_freq_hz)
        .collect();
    f.sort_by(f64::total_cmp);
    let tau = std::f64::consts::TAU;
    let want = [(ks / i).sqrt() / tau, ((ks + 2.0 * kc) / i).sqrt() / tau];
    println!("modes {f:?} Hz, closed form {want:?} Hz");
    assert_eq!(f.len(), 2);
    for (g, w) in f.iter().zip(want) {
        assert!((g / w - 1.0).abs() < 1e-9, "{g} vs {w}");
    }
}

/// The rigid solo tractor's scene, its parts and the default ramp steer (1.5 deg/s from 3 s,
/// 30 s, fitted up to 1 m/s²).
fn solo_rigid_ramp() -> (Scene, VehicleParts, RampSteer) {
    let scene = Scene::load(&common::repo("scenes/handling_solo_rigid.toml")).unwrap();
    let parts = VehicleParts::tractor().resolve(&scene).unwrap();
    let ramp = RampSteer {
        rate_rad_s: 1.5f64.to_radians(),
        start_s: 3.0,
        duration_s: 30.0,
        max_ay_m_s2: 1.0,
        servo: Servo::default(),
    };
    (scene, parts, ramp)
}

/// Constant-speed ramp steer of the solo tractor with the rigid front axle at 60 km/h, fitted up
/// to 1 m/s²: each axle's cornering compliance (its mean slip angle per lateral acceleration)
/// against the linear bicycle model built from the same model (static loads by the lever rule,
/// the .tir's cornering stiffness and pneumatic trail at those loads, the twin tyres' scrub
/// from their slip stiffness and their load split from the slope of the rolling radius, with
/// the drive axle's roll measured in the run): within 2.5 % (front +1.8 %, rear −1.4 %
/// measured; with the scrub alone +2.2 % and −1.6 %, without either +2.9 % and −2.0 %; the
/// multibody also has camber from roll and the yaw moments of the rolling resistance under
/// load transfer, which the bicycle lacks). The understeer gradient itself, the difference of
/// the two compliances (10.7 − 9.5 deg/g), is 1.23 deg/g against the bicycle's 0.94 (0.77
/// with neither twin term): docs/handling.md takes the difference apart term by term, and
/// `without_rolling_resistance_camber_and_offsets_the_gradient_nears_the_bicycle` brings it
/// within 5 % where the bicycle's assumptions hold; here it must at least be understeer and
/// below the front compliance.
#[test]
fn ramp_steer_matches_the_bicycle_model_axle_by_axle() {
    let (scene, parts, ramp) = solo_rigid_ramp();
    let (_, u) = ramp_steer(&scene, &parts, &ramp, &mut |_| {}).unwrap();
    println!("{}", serde_json::to_string_pretty(&u).unwrap());
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(
        rel(
            u.front_compliance_deg_g,
            u.bicycle_split_front_compliance_deg_g
        ) < 0.025,
        "front {} vs {}",
        u.front_compliance_deg_g,
        u.bicycle_split_front_compliance_deg_g
    );
    assert!(
        rel(
            u.rear_compliance_deg_g,
            u.bicycle_split_rear_compliance_deg_g
        ) < 0.025,
        "rear {} vs {}",
        u.rear_compliance_deg_g,
        u.bicycle_split_rear_compliance_deg_g
    );
    assert!(
        u.understeer_gradient_deg_g > 0.0
            && u.understeer_gradient_deg_g < 0.2 * u.front_compliance_deg_g
    );
    assert!(u.samples > 500, "{}", u.samples);
}

/// The understeer gradient's speed dependence is the twin tyres' scrub: a pair's tyres roll at
/// the same wheel speed while the outer one runs r s faster, so their longitudinal forces
/// differ by C_κ r s/u and resist the yaw with C_κ s² r/(2u); the lateral force that moves to
/// the front axle, S a_y/u², raises K by S/(u² L') (1/C_f + 1/C_r) (src/handling/bicycle.rs,
/// C_κ from the .tir at the twin's static load). The solo tractor's ramp steer at 45 and 90
/// km/h: the multibody's K falls by 0.155 deg/g, the closed form by 0.158 (within 3 %; 1.8 %
/// measured). What is left of K beside the bicycle does not depend on the speed.
#[test]
fn the_understeer_gradient_falls_with_speed_as_the_twin_tyres_scrub() {
    let (scene, parts, ramp) = solo_rigid_ramp();
    let at = |speed: f64| {
        let mut sc = scene.clone();
        sc.spec.vehicle.as_mut().unwrap().speed_m_s = Some(speed);
        ramp_steer(&sc, &parts, &ramp, &mut |_| {}).unwrap().1
    };
    let (slow, fast) = (at(12.5), at(25.0));
    let multibody = slow.understeer_gradient_deg_g - fast.understeer_gradient_deg_g;
    let closed =
        slow.bicycle_scrub_understeer_gradient_deg_g - fast.bicycle_scrub_understeer_gradient_deg_g;
    println!(
        "K at 12.5 / 25 m/s: multibody {:.4} / {:.4}, bicycle with scrub {:.4} / {:.4}",
        slow.understeer_gradient_deg_g,
        fast.understeer_gradient_deg_g,
        slow.bicycle_scrub_understeer_gradient_deg_g,
        fast.bicycle_scrub_understeer_gradient_deg_g
    );
    assert!(closed > 0.1, "{closed}");
    assert!(
        (multibody / closed - 1.0).abs() < 0.03,
        "{multibody} vs {closed}"
    );
    // The bicycle without the scrub does not depend on the speed.
    assert_eq!(
        slow.bicycle_understeer_gradient_deg_g,
        fast.bicycle_understeer_gradient_deg_g
    );
}

/// The sweep's frequency response against a sine dwell (another method: a steady 0.2 Hz
/// steering sine, five whole periods after 15 s, one DFT bin) on the tractor-semitrailer with
/// the IFS at 80 km/h: the yaw-rate gain within 1 % (0.74 % measured) and the time delay
/// within 8 ms (6.9 ms; with the IFS geometry before issue 18, 0.27 % and 2.6 ms). The scene
/// folds its wheels (0.73 % and 6.9 ms with wheel bodies).
#[test]
fn the_sweep_agrees_with_a_sine_dwell_at_0_2_hz() {
    let scene = Scene::load(&common::repo("scenes/handling_ifs.toml")).unwrap();
    let parts = VehicleParts::tractor().resolve(&scene).unwrap();
    let sweep = SteeringSweep::default();
    let (_, frf) = steering_frf(&scene, &parts, &sweep, &mut |_| {}).unwrap();
    // The dwell.
    let mut sc = scene.clone();
    let (f0, amp) = (0.2, sweep.amplitude_rad);
    sc.spec.run.duration_s = 40.0;
    sc.spec.run.output_dt_s = Some(0.01);
    sc.spec
        .inputs
        .push(truckdyn::scene::file::InputSection::JointServo {
            joint: "steering_wheel".into(),
            signal: truckdyn::sim::signal::Signal::Sine {
                amplitude: amp,
                frequency_hz: f0,
                phase_deg: 0.0,
                offset: 0.0,
            },
            stiffness: Servo::default().stiffness,
            damping: Servo::default().damping,
        });
    let mut pr = truckdyn::scene::file::ProbeSection {
        name: "cab".into(),
        kind: "angular_velocity".into(),
        link: Some("cab".into()),
        point: None,
        joint: None,
        element: None,
        elements: None,
        closure: None,
        axes: Some("z".into()),
        frame: Some("link".into()),
        relative_to: None,
    };
    pr.name = "cab".into();
    sc.spec.probes.push(pr);
    let rec = sc.run(&mut |_| {}).unwrap();
    let t = rec.column("t_s").unwrap();
    let y = rec.column("cab_z_rad_s").unwrap();
    let w = std::f64::consts::TAU * f0;
    let (mut re, mut im, mut n) = (0.0, 0.0, 0);
    for (ti, yi) in t.iter().zip(&y) {
        if *ti >= 15.0 && *ti < 40.0 {
            re += yi * (w * ti).cos();
            im -= yi * (w * ti).sin();
            n += 1;
        }
    }
    // The input amp·sin(ωt) has the bin −j amp/2 · n.
    let h = realfft::num_complex::Complex64::new(re, im)
        / realfft::num_complex::Complex64::new(0.0, -amp * n as f64 / 2.0);
    let gain = h.norm();
    let delay = -h.arg().to_degrees() / (360.0 * f0);
    let k = frf.freq_hz.partition_point(|&f| f < f0);
    let s = (f0 - frf.freq_hz[k - 1]) / (frf.freq_hz[k] - frf.freq_hz[k - 1]);
    let sweep_gain = frf.gain[k - 1] + s * (frf.gain[k] - frf.gain[k - 1]);
    let sweep_delay = frf.figures.delay_at_0_2_hz_s;
    println!(
        "dwell: gain {gain:.5} 1/s, delay {delay:.4} s; sweep: {sweep_gain:.5}, {sweep_delay:.4}"
    );
    assert!(
        (sweep_gain / gain - 1.0).abs() < 0.01,
        "{sweep_gain} vs {gain}"
    );
    assert!(
        (sweep_delay - delay).abs() < 0.008,
        "{sweep_delay} vs {delay}"
    );
    // docs/handling.md's IFS column (delay at 0.2 Hz, largest delay, peak gain) stays true.
    let f = &frf.figures;
    assert!(
        (f.delay_at_0_2_hz_s - 0.0885).abs() < 5e-4,
        "{}",
        f.delay_at_0_2_hz_s
    );
    assert!((f.max_delay_s - 0.2108).abs() < 5e-4, "{}", f.max_delay_s);
    assert!(
        (f.peak_gain / 0.28235 - 1.0).abs() < 1e-3,
        "{}",
        f.peak_gain
    );
}

/// Straight braking of the IFS tractor-semitrailer from 80 km/h at 2 bar (no wheel locks):
/// Newton's law for the whole vehicle with the brakes' torques acting through the tyres'
/// loaded radii r_l (each wheel: I ω̇ = F_x r_l − T_b, ω̇ = a/r_e), and the coasting
/// deceleration before the step for the rolling resistance:
/// a = Σ (g_i p / r_l,i) / (m + Σ I_i/(r_e,i r_l,i)) + a_coast, with each tyre's radii
/// averaged over the window (the load transfer shortens the front tyres' loaded radius), against
/// the record's mean deceleration 2–8 s after the step (4–10 s of the run), within 0.05 %
/// (0.03 % measured; 0.07 % with the IFS's coil-over and bar before they were sized through
/// the linkage's measured ratios). The residual is not explained: the front wheels' brake
/// steer (hundredths of a degree) and camber are too small to matter. The IFS before issue 18
/// matched within 0.007 % because its 0.53° of toe-out under braking added about 40 N of drag.
#[test]
fn braking_decelerates_as_newton_says() {
    use truckdyn::handling::braking::{brake_test, BrakeTest};
    use truckdyn::model::ElementKind;
    let scene = Scene::load(&common::repo("scenes/handling_ifs.toml")).unwrap();
    let parts = VehicleParts::tractor().resolve(&scene).unwrap();
    let p = 2.0;
    let test = BrakeTest {
        pressure_bar: p,
        start_s: 2.0,
        rise_s: 0.3,
        duration_s: 10.5,
        steer_rad: 0.0,
        circuits: None,
        servo: Servo::default(),
    };
    // Each brake's wheel: its tyre's radii from a probe (the tyre element on the brake's
    // joint child link).
    let m = &scene.model;
    let (mut force, mut inertia) = (0.0, 0.0);
    let mut sc = scene.clone();
    for e in &m.elements {
        if let ElementKind::Tyre(_) = e.kind {
            sc.spec.probes.push(truckdyn::scene::file::ProbeSection {
                name: format!("r_{}", e.name),
                kind: "element".into(),
                link: None,
                point: None,
                joint: None,
                element: Some(e.name.clone()),
                elements: None,
                closure: None,
                axes: None,
                frame: None,
                relative_to: None,
            });
        }
    }
    let (rec, b) = brake_test(&sc, &parts, &test, &mut |_| {}).unwrap();
    assert!(!b.wheel_locked);
    let t = rec.column("t_s").unwrap();
    let u = rec.column("hdl_speed_x_m_s").unwrap();
    let at = |x: f64| u[t.iter().position(|&ti| ti >= x).unwrap()];
    let measured = (at(4.0) - at(10.0)) / 6.0;
    let coast = (at(0.5) - at(1.9)) / 1.4;
    for e in &m.elements {
        let ElementKind::Brake { joint, gain, .. } = e.kind else {
            continue;
        };
        let wheel = m.joints[joint].child;
        let tyre = m
            .elements
            .iter()
            .find(|t| matches!(t.kind, ElementKind::Tyre(_)) && t.b.link == wheel)
            .unwrap();
        let ElementKind::Tyre(spec) = &tyre.kind else {
            unreachable!()
        };
        let mean = |c: &str| {
            let v = rec.column(&format!("r_{}_{c}", tyre.name)).unwrap();
            let w: Vec<f64> = t
                .iter()
                .zip(&v)
                .filter(|(ti, _)| **ti >= 4.0 && **ti <= 10.0)
                .map(|(_, x)| *x)
                .collect();
            w.iter().sum::<f64>() / w.len() as f64
        };
        let r0 = spec.params.c.unloaded_radius;
        let rl = r0 - mean("deflection_m");
        let re = mean("rolling_radius_m");
        let i_spin = spec.spin_inertia_kg_m2;
        force += gain * p / rl;
        inertia += i_spin / (re * rl);
    }
    let predicted = force / (m.total_mass() + inertia) + coast;
    println!("deceleration {measured:.5} m/s², Newton {predicted:.5} (coasting {coast:.5})");
    assert!(
        (measured / predicted - 1.0).abs() < 5e-4,
        "{measured} vs {predicted}"
    );
}

/// The pure-pursuit driver takes the solo tractor (IFS, 60 km/h) through a single 3.5 m lane
/// change and holds it in the new lane: 6 s after the transition the front axle centre is
/// within 2 cm of the offset (1 cm reached) and the heading within 0.1° (0.025°).
#[test]
fn the_driver_changes_lane_and_holds_the_new_one() {
    let mut scene = Scene::load(&common::repo("scenes/handling_solo_ifs.toml")).unwrap();
    scene.spec.run.duration_s = 12.0;
    scene.spec.driver = Some(truckdyn::scene::file::DriverSection {
        law: "pure_pursuit".into(),
        preview_points: None,
        yaw_lag_s: None,
        smoothing: None,
        joint: "steering_wheel".into(),
        body: "frame".into(),
        reference_m: -3.7,
        preview_s: 0.9,
        min_preview_m: 8.0,
        wheelbase_m: 3.7,
        steering_ratio: 25.0,
        understeer_rad_m_s2: 0.0,
        max_deg: 720.0,
        servo_n_m_rad: 1e4,
        servo_n_m_s_rad: 20.0,
        sample_s: 0.01,
        path: truckdyn::scene::file::PathSection::LaneChange {
            start_m: 20.0,
            offset_m: 3.5,
            transition_m: 40.0,
            hold_m: 0.0,
            double: false,
        },
    });
    let parts = VehicleParts::tractor().resolve(&scene).unwrap();
    let (rec, f) =
        truckdyn::handling::lane_change::lane_change(&scene, &parts, None, &mut |_| {}).unwrap();
    let y = *rec.column("hdl_front_y_m").unwrap().last().unwrap();
    let yaw = *rec.column("hdl_body_yaw_rad").unwrap().last().unwrap();
    println!(
        "final y {y:.4} m, heading {:.4} deg; {f:?}",
        yaw.to_degrees()
    );
    assert!((y - 3.5).abs() < 0.02, "{y}");
    assert!(yaw.to_degrees().abs() < 0.1, "{yaw}");
}

/// The pure-pursuit driver takes the tractor-semitrailer (both front axles) through a single
/// 3.5 m lane change at 80 km/h (scenes/lane_change_single_*.toml) and holds the combination
/// in the new lane: at the end of the 26 s run the tractor's front axle and the semitrailer's
/// rear axle are within 2 cm of the offset (IFS 0.2 / 0.5 mm; rigid 11.5 / 11.7 mm, its pull)
/// and the heading within 0.01° (0.001°); on the way, the path errors stay below 1 m (0.81 /
/// 0.89 m, the corner cut of a 0.9 s preview) and the semitrailer's load transfer ratio below
/// 0.5 (0.46 / 0.38).
#[test]
fn the_driver_takes_the_combination_through_a_single_lane_change_at_80_kmh() {
    for variant in ["ifs", "rigid"] {
        let scene = Scene::load(&common::repo(&format!(
            "scenes/lane_change_single_{variant}.toml"
        )))
        .unwrap();
        let parts = VehicleParts::tractor().resolve(&scene).unwrap();
        let (rec, f) = truckdyn::handling::lane_change::lane_change(
            &scene,
            &parts,
            Some("trailer_axle_3"),
            &mut |_| {},
        )
        .unwrap();
        let last = |c: &str| *rec.column(c).unwrap().last().unwrap();
        let (front, rear) = (last("hdl_front_y_m"), last("hdl_trailer_axle_y_m"));
        let yaw = last("hdl_body_yaw_rad").to_degrees();
        println!(
            "{variant}: front {front:.4} m, trailer rear {rear:.4} m, heading {yaw:.4} deg; {f:?}"
        );
        assert!((front - 3.5).abs() < 0.02, "{variant}: {front}");
        assert!((rear - 3.5).abs() < 0.02, "{variant}: {rear}");
        assert!(yaw.abs() < 0.01, "{variant}: {yaw}");
        assert!(
            f.max_path_error_m < 1.0 && f.trailer_peak_ltr < 0.5,
            "{variant}: {f:?}"
        );
    }
}

/// Runs an ISO 3888-1 preview-driver scene at `kmh` long enough to pass the track and returns
/// its lane-change figures.
fn preview_on_iso_3888_1(
    scene: &str,
    kmh: f64,
) -> truckdyn::handling::lane_change::LaneChangeFigures {
    let mut scene = Scene::load(&common::repo(scene)).unwrap();
    // 240 m: the track ends at 185 m, and the semitrailer's rear must pass it
    scene.spec.run.duration_s = 240.0 / (kmh / 3.6);
    let v = scene.spec.vehicle.as_mut().unwrap();
    v.speed_m_s = Some(kmh / 3.6);
    v.speed_control.as_mut().unwrap().target_m_s = Some(kmh / 3.6);
    let parts = VehicleParts::tractor().resolve(&scene).unwrap();
    let (_, f) = truckdyn::handling::lane_change::lane_change(
        &scene,
        &parts,
        Some("trailer_axle_3"),
        &mut |_| {},
    )
    .unwrap();
    println!("{f:?}");
    f
}

/// All three gates passed, none hit, every cone line cleared by more than `m` metres.
fn assert_clear_of_the_cones(f: &truckdyn::handling::lane_change::LaneChangeFigures, m: f64) {
    assert_eq!((f.gates_completed, f.gates_hit), (3, 0), "{f:?}");
    assert!(
        f.min_gate_clearance_m > m,
        "least clearance {}",
        f.min_gate_clearance_m
    );
}

/// The preview driver (optimal preview control on MacAdam's internal model, a steering
/// sequence over 1.5 s) takes the ISO 3888-1 track at 40 km/h with the IFS combination: it
/// passes all three gates without touching a cone line (0.072 m least clearance, measured),
/// where pure pursuit on the same centre line hits two of them (−0.25 m, docs/handling.md).
#[test]
fn the_preview_driver_takes_iso_3888_1_at_40_kmh() {
    let f = preview_on_iso_3888_1("scenes/iso3888_1_preview_ifs.toml", 40.0);
    assert_clear_of_the_cones(&f, 0.065);
}

/// The same with the rigid front axle, whose steering linkage (steering box, pitman arm, drag
/// link) lags the steering wheel more than the IFS's rack: all three gates, 0.078 m least
/// clearance measured. With the internal model's yaw lag at 1 s this world blew up: the
/// driver's gain on the measured yaw rate (about 3 τ / (G η) road-wheel rad per rad/s, G the
/// yaw-rate gain) closed a 4 Hz loop through the linkage (docs/handling.md).
#[test]
fn the_preview_driver_takes_iso_3888_1_at_40_kmh_with_the_rigid_axle() {
    let f = preview_on_iso_3888_1("scenes/iso3888_1_preview_rigid.toml", 40.0);
    assert_clear_of_the_cones(&f, 0.07);
}

/// The preview driver's yaw-rate gain grows as 1/G ~ 1/u: 20 km/h is the rigid axle's hardest
/// case. There the driver must still steer smoothly: the tractor's peak lateral acceleration
/// stays below the track centre line's own largest, u² d/2 (π/l)² for the half-cosine shift d
/// over l of each transition (0.82 m/s²; the driver cuts the corners: 0.62 measured), where the
/// 4 Hz steering oscillation of a yaw lag of 0.45 s (1 s: the run diverges) reached 8–10 m/s².
#[test]
fn the_preview_driver_steers_the_rigid_axle_smoothly_at_20_kmh() {
    use truckdyn::sim::cone_track::{ConeTrack, Iso3888};
    let f = preview_on_iso_3888_1("scenes/iso3888_1_preview_rigid.toml", 20.0);
    assert_eq!((f.gates_completed, f.gates_hit), (3, 0), "{f:?}");
    let track = ConeTrack::iso3888(Iso3888::DoubleLaneChange, 60.0, 2.55, true).unwrap();
    let centre_ay = track
        .gates
        .windows(2)
        .map(|g| {
            let d = (g[1].centre_m() - g[0].centre_m()).abs();
            let l = g[1].x_start_m - g[0].x_end_m;
            f.speed_m_s.powi(2) * 0.5 * d * (std::f64::consts::PI / l).powi(2)
        })
        .fold(0.0, f64::max);
    println!("centre line's peak lateral acceleration {centre_ay:.4} m/s^2");
    assert!(
        f.tractor_peak_ay_m_s2 < centre_ay,
        "peak lateral acceleration {} m/s^2 against the centre line's {centre_ay}",
        f.tractor_peak_ay_m_s2
    );
}

/// The same response from two inputs: the steering wheel's angle held by the servo, or a torque
/// on the free wheel (the thesis's input) with the responses divided by the measured wheel
/// angle's. For a linear vehicle the yaw rate per steering-wheel angle does not depend on how
/// the angle comes about: over 0.1–0.5 Hz (solo IFS tractor, 60 km/h) the gains agree within
/// 3 % and the phases within 2.5° (2.5 % and 2.1° measured; 0.8 % and 0.5° with the IFS
/// geometry before issue 18).
#[test]
fn torque_and_angle_inputs_give_the_same_yaw_response() {
    use truckdyn::handling::steering_frf::{Response, SweepInput};
    let scene = Scene::load(&common::repo("scenes/handling_solo_ifs.toml")).unwrap();
    let parts = VehicleParts::tractor().resolve(&scene).unwrap();
    let angle = SteeringSweep {
        response: Response::YawRate,
        ..SteeringSweep::default()
    };
    let torque = SteeringSweep {
        input: SweepInput::Torque,
        amplitude_rad: 1.5,
        ..angle
    };
    let (_, a) = steering_frf(&scene, &parts, &angle, &mut |_| {}).unwrap();
    let (_, t) = steering_frf(&scene, &parts, &torque, &mut |_| {}).unwrap();
    let (mut dg, mut dp) = (0.0f64, 0.0f64);
    for k in 0..a.freq_hz.len() {
        if a.freq_hz[k] >= 0.1 && a.freq_hz[k] <= 0.5 {
            dg = dg.max((t.gain[k] / a.gain[k] - 1.0).abs());
            dp = dp.max((t.phase_deg[k] - a.phase_deg[k]).abs());
        }
    }
    println!(
        "largest gain difference {:.2} %, phase {dp:.2} deg",
        100.0 * dg
    );
    assert!(dg < 0.03, "{dg}");
    assert!(dp < 2.5, "{dp}");
}

/// Bad steering-gear, coupling and brake declarations are refused with the file, the line, the
/// element and the value named.
#[test]
fn bad_gear_and_brake_declarations_name_the_item() {
    let dir = tempfile::tempdir().unwrap();
    let body = |extra: &str| {
        format!(
            r#"<?xml version="1.0"?>
<robot name="r" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="world"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="col" type="continuous"><parent link="world"/><child link="a"/><axis xyz="0 0 1"/></joint>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="rack" type="prismatic"><parent link="world"/><child link="b"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="0" velocity="0"/></joint>
  {extra}
</robot>"#
        )
    };
    for (extra, want) in [
        (
            r#"<truckdyn:steering_gear name="g" input="col" output="pinion" ratio="0.01" torsion_stiffness="100"/>"#,
            r#"output="pinion": no joint of that name"#,
        ),
        (
            r#"<truckdyn:steering_gear name="g" input="rack" output="col" ratio="0.01" torsion_stiffness="100"/>"#,
            "the input must be revolute or continuous",
        ),
        (
            r#"<truckdyn:joint_coupling name="g" input="col" output="rack" ratio="0" stiffness="100"/>"#,
            r#"ratio="0" must be finite and not 0"#,
        ),
        (
            r#"<truckdyn:brake name="br" joint="rack" gain="100"/>"#,
            "a brake needs a revolute or continuous one",
        ),
        (
            r#"<truckdyn:brake name="br" joint="col" gain="-1"/>"#,
            r#"gain="-1""#,
        ),
    ] {
        let p = dir.path().join("bad.urdf");
        std::fs::write(&p, body(extra)).unwrap();
        let e = truckdyn::model::load(&p, &Default::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains(want) && e.contains("bad.urdf:8:"), "{e}");
    }
}

/// Every shipped scene loads: its model (with its `[args]`), its sections and their checks;
/// the ISO 3888 scenes' driver paths are tracks whose gates the lane-change command reads.
#[test]
fn every_shipped_scene_loads() {
    let dir = common::repo("scenes");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "toml") {
            Scene::load(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            n += 1;
        }
    }
    assert!(n >= 44, "{n} scenes");
    let s = Scene::load(&dir.join("iso3888_1_ifs.toml")).unwrap();
    let Some(truckdyn::scene::file::PathSection::Iso3888 { part, .. }) =
        s.spec.driver.as_ref().map(|d| &d.path)
    else {
        panic!("iso3888_1_ifs.toml: not an ISO 3888 path")
    };
    assert_eq!(*part, 1);
}

/// What separates the multibody's understeer gradient from the bicycle's, removed one by one:
/// the tractor on a copy of its tyre file without rolling resistance (QSY1), camber terms
/// (PKY3, PHY3, PVY3, PVY4, PDY3, PEY3, PEY4 and the aligning moment's QBZ4, QBZ5, QDZ3, QDZ4,
/// QDZ8, QDZ9, QEZ5, QHZ3, QHZ4) and offsets (ply steer and conicity PHY1, PHY2, PVY1, PVY2,
/// QHZ1, QHZ2, QDZ6, QDZ7: on mirrored tyres they give a lateral force in proportion to the
/// load transfer), fitted up to 0.3 m/s² (a slow ramp, 0.5 deg/s), against the bicycle with
/// the twin tyres' scrub and their load split (the drive axle's roll measured in the run):
/// K within 4 % (0.967 against 0.943 deg/g, 2.6 %; with the file as shipped and the default
/// fit, 1.227 against 0.942), the front axle's compliance within 1 % (0.7 %) and the rear's
/// within 0.5 % (0.3 %).
///
/// Then the same file with a load-independent rolling radius (DREFF = FREFF = 0: the twins'
/// load split has no radius difference to act on): K falls by the split's closed form within
/// 4 % (0.0559 against 0.0547 deg/g, 2.2 %) and stays within 4 % of the bicycle, which now
/// has no split (0.911 against 0.888, 2.6 %) — the issue's 5 % where the bicycle's
/// assumptions hold.
#[test]
fn without_rolling_resistance_camber_and_offsets_the_gradient_nears_the_bicycle() {
    let dir = tempfile::tempdir().unwrap();
    let copy = |from: &std::path::Path, to: &std::path::Path| {
        for entry in walk(from) {
            let rel = entry.strip_prefix(from).unwrap();
            let dest = to.join(rel);
            std::fs::create_dir_all(dest.parent().unwrap()).unwrap();
            std::fs::copy(&entry, &dest).unwrap();
        }
    };
    fn walk(p: &std::path::Path) -> Vec<std::path::PathBuf> {
        let mut out = Vec::new();
        for e in std::fs::read_dir(p).unwrap() {
            let path = e.unwrap().path();
            if path.is_dir() {
                out.extend(walk(&path));
            } else {
                out.push(path);
            }
        }
        out
    }
    copy(&common::repo("urdf"), &dir.path().join("urdf"));
    std::fs::create_dir_all(dir.path().join("scenes")).unwrap();
    std::fs::copy(
        common::repo("scenes/handling_solo_rigid.toml"),
        dir.path().join("scenes/handling_solo_rigid.toml"),
    )
    .unwrap();
    let tir = dir.path().join("urdf/tyres/CityBus_Pac02Tire.tir");
    let strip = |zero: &[&str]| {
        let mut hits = 0;
        let text: String = std::fs::read_to_string(&tir)
            .unwrap()
            .lines()
            .map(|line| {
                let key = line.split('=').next().unwrap_or("").trim();
                if zero.contains(&key) {
                    hits += 1;
                    let comment = line.find('$').map(|i| &line[i..]).unwrap_or("");
                    format!("{key} = 0 {comment}\n")
                } else {
                    format!("{line}\n")
                }
            })
            .collect();
        assert_eq!(hits, zero.len());
        std::fs::write(&tir, text).unwrap();
    };
    let ramp = RampSteer {
        rate_rad_s: 0.5f64.to_radians(),
        start_s: 3.0,
        duration_s: 40.0,
        max_ay_m_s2: 0.3,
        servo: Servo::default(),
    };
    let run = || {
        let scene = Scene::load(&dir.path().join("scenes/handling_solo_rigid.toml")).unwrap();
        let parts = VehicleParts::tractor().resolve(&scene).unwrap();
        ramp_steer(&scene, &parts, &ramp, &mut |_| {}).unwrap().1
    };
    let rel = |a: f64, b: f64| a / b - 1.0;
    strip(&[
        "QSY1", "PKY3", "PHY3", "PVY3", "PVY4", "PDY3", "PEY3", "PEY4", "QBZ4", "QBZ5", "QDZ3",
        "QDZ4", "QDZ8", "QDZ9", "QEZ5", "QHZ3", "QHZ4", "PHY1", "PHY2", "PVY1", "PVY2", "QHZ1",
        "QHZ2", "QDZ6", "QDZ7",
    ]);
    let u = run();
    let (k, front, rear) = (
        rel(
            u.understeer_gradient_deg_g,
            u.bicycle_split_understeer_gradient_deg_g,
        ),
        rel(
            u.front_compliance_deg_g,
            u.bicycle_split_front_compliance_deg_g,
        ),
        rel(
            u.rear_compliance_deg_g,
            u.bicycle_split_rear_compliance_deg_g,
        ),
    );
    println!(
        "K {:.4} against {:.4} ({:+.1} %), front {:+.2} %, rear {:+.2} %",
        u.understeer_gradient_deg_g,
        u.bicycle_split_understeer_gradient_deg_g,
        100.0 * k,
        100.0 * front,
        100.0 * rear
    );
    assert!(k.abs() < 0.04 && front.abs() < 0.01 && rear.abs() < 0.005);
    // The rolling radius without its load dependence.
    strip(&["DREFF", "FREFF"]);
    let v = run();
    let split =
        u.bicycle_split_understeer_gradient_deg_g - u.bicycle_scrub_understeer_gradient_deg_g;
    let fall = u.understeer_gradient_deg_g - v.understeer_gradient_deg_g;
    let k_v = rel(
        v.understeer_gradient_deg_g,
        v.bicycle_split_understeer_gradient_deg_g,
    );
    println!(
        "K falls by {fall:.4} (split {split:.4}, {:+.1} %) to {:.4} against {:.4} ({:+.1} %)",
        100.0 * rel(fall, split),
        v.understeer_gradient_deg_g,
        v.bicycle_split_understeer_gradient_deg_g,
        100.0 * k_v
    );
    assert_eq!(
        v.bicycle_split_understeer_gradient_deg_g,
        v.bicycle_scrub_understeer_gradient_deg_g
    );
    assert!(rel(fall, split).abs() < 0.04 && k_v.abs() < 0.04);
}
