//! Handling analyses of a scene's vehicle (ISO 8855 axes: x forward, y left, z up; a positive
//! steering-wheel angle turns left): steady-state cornering from a constant-speed ramp steer
//! ([`understeer`]), the steering frequency response from a sine sweep of the steering-wheel
//! angle ([`steering_frf`]), and the linear single-track model derived from the same model data
//! that both are compared with ([`bicycle`]).
//!
//! Both analyses take a scene that describes the vehicle, its speed (`[vehicle]` with a speed
//! controller), the road and the solver, add the steering input (Rapier's joint motor on the
//! steering-wheel joint as a stiff servo: the driver's hands) and the probes they need, run it
//! and reduce the record. Scenes should load the model with the driver's grip off
//! (`[args] hands = "false"` for urdf/tractor_semitrailer.urdf.xacro).

pub mod bicycle;
pub mod braking;
pub mod lane_change;
pub mod steering_frf;
pub mod understeer;

use crate::error::{Error, Result};
use crate::scene::file::{InputSection, ProbeSection};
use crate::scene::Scene;
use crate::sim::signal::Signal;

/// The names of the vehicle's parts the analyses read.
#[derive(Debug, Clone)]
pub struct VehicleParts {
    /// The steering-wheel (column) joint.
    pub steering_joint: String,
    /// The steering gear element (its torque channel is the steering-wheel torque).
    pub steering_gear: Option<String>,
    /// The body whose yaw rate, speed, roll and lateral acceleration are the vehicle's.
    pub body: String,
    /// The cab (its yaw rate is the thesis's output), if any.
    pub cab: Option<String>,
    /// The left and right front knuckles (their yaw relative to the body is the road-wheel
    /// steer angle).
    pub knuckles: [String; 2],
    /// The rear axle (its yaw relative to the body is the rear axle's steer), if it is a link.
    pub rear_axle: Option<String>,
    /// Front tyre elements, left and right.
    pub front_tyres: [String; 2],
    /// Rear tyre elements, left and right.
    pub rear_tyres: [String; 2],
    /// The semitrailer link (its yaw relative to the body is the articulation angle), if any.
    pub semitrailer: Option<String>,
}

impl VehicleParts {
    /// The names used by urdf/tractor_semitrailer.urdf.xacro (both front axles; the IFS's
    /// knuckles and tyres are `knuckle_left`/`tyre_front_left`, the rigid axle's the same).
    pub fn tractor() -> VehicleParts {
        VehicleParts {
            steering_joint: "steering_wheel".into(),
            steering_gear: Some("steering_gear".into()),
            body: "frame".into(),
            cab: Some("cab".into()),
            knuckles: ["knuckle_left".into(), "knuckle_right".into()],
            rear_axle: Some("drive_axle".into()),
            front_tyres: ["tyre_front_left".into(), "tyre_front_right".into()],
            rear_tyres: ["tyres_drive_left".into(), "tyres_drive_right".into()],
            semitrailer: Some("semitrailer".into()),
        }
    }

    /// Checks the names against the scene's model; optional parts the model lacks are dropped.
    pub fn resolve(mut self, scene: &Scene) -> Result<VehicleParts> {
        let m = &scene.model;
        let link = |n: &str| m.link_index(n).is_some();
        let need = |ok: bool, what: &str, n: &str| {
            if ok {
                Ok(())
            } else {
                Err(Error::Input(format!(
                    "{}: the model has no {what} \"{n}\" (handling analyses need the steering \
                     wheel joint, the body, both knuckles and the front and rear tyres)",
                    scene.file
                )))
            }
        };
        let joint = m.joints.iter().any(|j| j.name == self.steering_joint);
        need(joint, "joint", &self.steering_joint)?;
        need(link(&self.body), "link", &self.body)?;
        for k in &self.knuckles {
            need(link(k), "link", k)?;
        }
        let element = |n: &str| m.elements.iter().any(|e| e.name == n);
        for t in self.front_tyres.iter().chain(&self.rear_tyres) {
            need(element(t), "tyre element", t)?;
        }
        self.cab = self.cab.filter(|c| link(c));
        self.rear_axle = self.rear_axle.filter(|c| link(c));
        self.semitrailer = self.semitrailer.filter(|c| link(c));
        self.steering_gear = self.steering_gear.filter(|c| element(c));
        Ok(self)
    }
}

/// The steering-wheel servo: stiffness (N m/rad) and damping (N m s/rad) of the driver's hands
/// holding the commanded angle.
#[derive(Debug, Clone, Copy)]
pub struct Servo {
    /// N m/rad.
    pub stiffness: f64,
    /// N m s/rad.
    pub damping: f64,
}

impl Default for Servo {
    /// 10 kN m/rad and 20 N m s/rad: the commanded angle within 0.1 mrad under the steering
    /// torques of these manoeuvres (a few N m).
    fn default() -> Self {
        Servo {
            stiffness: 1.0e4,
            damping: 20.0,
        }
    }
}

/// A probe section of `kind` on `link` with every optional key unset.
pub(crate) fn probe(name: &str, kind: &str, link: &str) -> ProbeSection {
    ProbeSection {
        name: name.into(),
        kind: kind.into(),
        link: Some(link.into()),
        point: None,
        joint: None,
        element: None,
        elements: None,
        closure: None,
        axes: None,
        frame: None,
        relative_to: None,
    }
}

/// Column names of the probes [`instrument`] adds.
pub(crate) const PREFIX: &str = "hdl";

/// Adds the steering-wheel servo on `signal` and the handling probes to a scene (prefix
/// `hdl_`; columns `hdl_speed_x_m_s`, `hdl_yaw_z_rad_s`, `hdl_ay_y_m_s2`, `hdl_body_roll_rad`,
/// `hdl_cab_z_rad_s`, `hdl_knuckle_left_yaw_rad`, `hdl_rear_axle_yaw_rad`,
/// `hdl_semitrailer_yaw_rad`, `hdl_tyre_front_left_slip_angle_rad`, `hdl_steering_wheel_rad`,
/// `hdl_gear_torque_n_m` …): the body's forward speed, yaw rate, lateral acceleration (body axes) and attitude,
/// the cab's yaw rate, the knuckles' and the rear axle's attitude relative to the body, the
/// semitrailer's, the tyres, the steering-wheel joint and gear. Returns the index of the
/// servo input.
pub(crate) fn instrument(
    scene: &mut Scene,
    parts: &VehicleParts,
    signal: Signal,
    servo: Servo,
) -> usize {
    scene.spec.inputs.push(InputSection::JointServo {
        joint: parts.steering_joint.clone(),
        signal,
        stiffness: servo.stiffness,
        damping: servo.damping,
    });
    add_probes(scene, parts);
    scene.spec.inputs.len() - 1
}

/// The probes of [`instrument`] without the servo (a scene whose `[driver]` steers).
pub(crate) fn add_probes(scene: &mut Scene, parts: &VehicleParts) {
    let s = &mut scene.spec;
    let body = &parts.body;
    let mut add = |p: ProbeSection| s.probes.push(p);
    let mut v = probe(&format!("{PREFIX}_speed"), "velocity", body);
    v.frame = Some("link".into());
    v.axes = Some("x".into());
    add(v);
    let mut r = probe(&format!("{PREFIX}_yaw"), "angular_velocity", body);
    r.frame = Some("link".into());
    r.axes = Some("z".into());
    add(r);
    let mut a = probe(&format!("{PREFIX}_ay"), "acceleration", body);
    a.frame = Some("link".into());
    a.axes = Some("y".into());
    add(a);
    add(probe(&format!("{PREFIX}_body"), "attitude", body));
    if let Some(c) = &parts.cab {
        let mut r = probe(&format!("{PREFIX}_cab"), "angular_velocity", c);
        r.frame = Some("link".into());
        r.axes = Some("z".into());
        add(r);
    }
    for (side, k) in ["left", "right"].iter().zip(&parts.knuckles) {
        let mut p = probe(&format!("{PREFIX}_knuckle_{side}"), "attitude", k);
        p.relative_to = Some(body.clone());
        add(p);
    }
    if let Some(ra) = &parts.rear_axle {
        let mut p = probe(&format!("{PREFIX}_rear_axle"), "attitude", ra);
        p.relative_to = Some(body.clone());
        add(p);
    }
    if let Some(st) = &parts.semitrailer {
        let mut p = probe(&format!("{PREFIX}_semitrailer"), "attitude", st);
        p.relative_to = Some(body.clone());
        add(p);
    }
    for (name, e) in ["front_left", "front_right", "rear_left", "rear_right"]
        .iter()
        .zip(parts.front_tyres.iter().chain(&parts.rear_tyres))
    {
        let mut p = probe(&format!("{PREFIX}_tyre_{name}"), "element", body);
        p.link = None;
        p.element = Some(e.clone());
        add(p);
    }
    let mut j = probe(&format!("{PREFIX}_steering_wheel"), "joint", body);
    j.link = None;
    j.joint = Some(parts.steering_joint.clone());
    add(j);
    if let Some(g) = &parts.steering_gear {
        let mut p = probe(&format!("{PREFIX}_gear"), "element", body);
        p.link = None;
        p.element = Some(g.clone());
        add(p);
    }
}

/// A recorded column, or an error naming it.
pub(crate) fn column(rec: &crate::sim::probes::Recorder, name: &str) -> Result<Vec<f64>> {
    rec.column(name)
        .ok_or_else(|| Error::Computation(format!("handling: the run recorded no column {name}")))
}

/// Least-squares slope of y on x.
pub(crate) fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}
