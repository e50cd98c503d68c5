//! Inputs to a simulation: prescribed joint motions, external loads, initial conditions.

use crate::elements::Environment;
use nalgebra::{Point3, Vector3};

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
