//! Inputs to a simulation: prescribed joint motions, external loads, initial conditions.

use crate::elements::Environment;
use crate::error::{Error, Result};
use crate::model::Pose;
use nalgebra::{Point3, UnitQuaternion, Vector3};

/// A prescribed joint motion: the joint coordinate follows `q(t)`.
pub struct Driver {
    /// Joint index.
    pub joint: usize,
    /// Coordinate as a function of time (rad or m).
    pub q: Box<dyn Fn(f64) -> f64 + Send>,
}

/// An external force on a link point.
pub struct Load {
    /// Link index.
    pub link: usize,
    /// Application point in the link frame, m.
    pub point: Point3<f64>,
    /// Force (N, world frame) as a function of time.
    pub force: Box<dyn Fn(f64) -> Vector3<f64> + Send>,
}

/// A torque (N m) about a revolute or continuous joint's axis: on the child, the reaction on
/// the parent (a drive or brake torque on a wheel).
pub struct JointTorque {
    /// Joint index.
    pub joint: usize,
    /// Torque as a function of time, N m (positive about the joint axis).
    pub torque: Box<dyn Fn(f64) -> f64 + Send>,
}

/// A torque (N m) on a link about an axis fixed in the link, without a reaction on another
/// body (e.g. the gas-torque fluctuation on an engine block whose crankshaft reaction leaves
/// through the driveline).
pub struct LinkTorque {
    /// Link index.
    pub link: usize,
    /// Unit axis in the link frame.
    pub axis: Vector3<f64>,
    /// Torque as a function of time, N m.
    pub torque: Box<dyn Fn(f64) -> f64 + Send>,
}

/// A recorded rigid motion that the model's root link follows (the root becomes a kinematic
/// body): poses at sample times, positions interpolated linearly and rotations by slerp, held
/// at the ends.
#[derive(Debug, Clone)]
pub struct RootMotion {
    times: Vec<f64>,
    poses: Vec<Pose>,
}

impl RootMotion {
    /// A motion from samples (times strictly increasing, starting at 0 with the identity pose,
    /// so that the world starts at its design pose).
    pub fn new(times: Vec<f64>, poses: Vec<Pose>) -> Result<RootMotion> {
        if times.len() < 2 || times.len() != poses.len() {
            return Err(Error::Input(format!(
                "a root motion needs at least two samples with one pose each ({} times, {} poses)",
                times.len(),
                poses.len()
            )));
        }
        if let Some(i) = (1..times.len()).find(|&i| !(times[i] > times[i - 1])) {
            return Err(Error::Input(format!(
                "root motion: times must increase (row {}: {} after {})",
                i + 1,
                times[i],
                times[i - 1]
            )));
        }
        let p0 = &poses[0];
        if times[0] != 0.0 || p0.translation.vector.norm() > 1e-12 || p0.rotation.angle() > 1e-12 {
            return Err(Error::Input(
                "root motion: the first sample must be the identity pose at t = 0".into(),
            ));
        }
        Ok(RootMotion { times, poses })
    }

    /// The root's world pose at time `t`.
    pub fn pose(&self, t: f64) -> Pose {
        let n = self.times.len();
        if t <= self.times[0] {
            return self.poses[0];
        }
        if t >= self.times[n - 1] {
            return self.poses[n - 1];
        }
        let i = self.times.partition_point(|&x| x <= t) - 1;
        let s = (t - self.times[i]) / (self.times[i + 1] - self.times[i]);
        let (a, b) = (&self.poses[i], &self.poses[i + 1]);
        let p = a.translation.vector.lerp(&b.translation.vector, s);
        let r: UnitQuaternion<f64> = a.rotation.slerp(&b.rotation, s);
        Pose::from_parts(p.into(), r)
    }

    /// The last sample time, s.
    pub fn duration(&self) -> f64 {
        self.times[self.times.len() - 1]
    }
}

/// A compliant servo on a one-DoF joint (any parent): Rapier's joint motor pulls the joint
/// coordinate towards `target(t)` as a spring `stiffness` (N/m or N m/rad) with `damping`
/// (N s/m or N m s/rad) on the joint rate — e.g. a steering gear whose torsion bar, referred to
/// the rack, is the stiffness and whose input is the steering-wheel angle × the gear ratio.
pub struct JointServo {
    /// Joint index.
    pub joint: usize,
    /// Target coordinate as a function of time (m or rad).
    pub target: Box<dyn Fn(f64) -> f64 + Send>,
    /// Spring stiffness of the servo.
    pub stiffness: f64,
    /// Damping on the joint rate.
    pub damping: f64,
}

/// A brake pressure (bar) as a function of time, commanded to some brake elements (a circuit).
pub struct BrakeInput {
    /// The brake elements.
    pub elements: Vec<usize>,
    /// Pressure, bar.
    pub pressure: Box<dyn Fn(f64) -> f64 + Send>,
}

/// Initial coordinate and rate of a one-DoF joint.
#[derive(Debug, Clone, Copy)]
pub struct InitialJoint {
    /// Joint index.
    pub joint: usize,
    /// Coordinate, rad or m.
    pub q: f64,
    /// Rate, rad/s or m/s.
    pub qdot: f64,
}

/// A PI controller on the drive torque of some spin joints holding a link's forward speed:
/// τ = clamp(kp e + ki ∫e dt, ±max), e = target − v·x̂ (the link's x axis), shared equally over
/// the joints (on each child, the reaction on its parent). The integral stops growing while
/// the torque is saturated (anti-windup).
#[derive(Debug, Clone)]
pub struct SpeedControl {
    /// Driven joints (revolute or continuous).
    pub joints: Vec<usize>,
    /// The link whose speed is held.
    pub link: usize,
    /// Target speed, m/s.
    pub target_m_s: f64,
    /// Proportional gain, N m per m/s.
    pub kp: f64,
    /// Integral gain, N m per m.
    pub ki: f64,
    /// Torque limit, N m.
    pub max_torque: f64,
    /// The integral of the speed error, m.
    pub integral: f64,
    /// The last total torque, N m.
    pub torque: f64,
}

impl SpeedControl {
    /// The torque for speed `v` (m/s); advances the integral by `dt`.
    pub fn update(&mut self, v: f64, dt: f64) -> f64 {
        let e = self.target_m_s - v;
        let raw = self.kp * e + self.ki * (self.integral + e * dt);
        let tau = raw.clamp(-self.max_torque, self.max_torque);
        if raw == tau {
            self.integral += e * dt;
        }
        self.torque = tau;
        tau
    }
}

/// Everything a simulation is built with besides the model and the solver settings.
#[derive(Default)]
pub struct Setup {
    /// Prescribed joint motions.
    pub drivers: Vec<Driver>,
    /// External loads.
    pub loads: Vec<Load>,
    /// Torques about joint axes.
    pub torques: Vec<JointTorque>,
    /// Torques on links about link-fixed axes.
    pub link_torques: Vec<LinkTorque>,
    /// Compliant servos on joints.
    pub servos: Vec<JointServo>,
    /// Brake pressures.
    pub brakes: Vec<BrakeInput>,
    /// A closed-loop path-following driver on the steering wheel.
    pub driver: Option<super::driver::PathDriver>,
    /// A recorded motion of the root link (then a kinematic body instead of the fixed ground).
    pub root_motion: Option<RootMotion>,
    /// Initial joint coordinates and rates.
    pub initial: Vec<InitialJoint>,
    /// The road and other surroundings of the force elements.
    pub environment: Environment,
    /// Controllers commanding semi-active dampers.
    pub controllers: Vec<super::control::ControlLoop>,
    /// Initial forward speed of every free body (floating-joint child), m/s along world x.
    pub initial_speed_m_s: Option<f64>,
    /// A speed controller on the drive torque.
    pub speed_control: Option<SpeedControl>,
}
