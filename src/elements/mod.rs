//! Force elements: the small state machines that turn the kinematics of two attachment frames
//! into a force ([`ForceElement`]), built from the data the model declares
//! ([`crate::model::ElementSpec`]) by [`instantiate`].
//!
//! The same element code serves a 1-D characterisation and the 3-D Rapier world: an element
//! sees only [`AttachmentState`]s and returns a [`Wrench`] on body B (the equal and opposite
//! reaction goes to body A). Elements with internal state (friction, Maxwell branches) advance it
//! once per call of [`ForceElement::evaluate`], which the simulator calls exactly once per step.
//!
//! Adding an element kind: a variant of [`ElementKind`] (in `model/element.rs`), its XML reader
//! arm in `model/extensions.rs`, a file here implementing [`ForceElement`], and one arm in
//! [`instantiate`].

mod actuator;
mod brake;
mod bushing;
mod joint_coupling;
mod leaf_spring;
pub mod mount;
pub mod passivity;
mod semi_active_damper;
mod spring_damper;
pub mod tyre;

pub use actuator::Actuator;
pub use brake::Brake;
pub use bushing::Bushing;
pub use joint_coupling::JointCoupling;
pub use leaf_spring::LeafSpring;
pub use semi_active_damper::SemiActiveDamper;
pub use spring_damper::SpringDamper;
pub use tyre::Tyre;

use crate::model::{ElementKind, ElementSpec};
use crate::road::{Flat, Surface};
use nalgebra::{Isometry3, Vector3};
use std::sync::Arc;

/// World-frame kinematics of one attachment frame.
#[derive(Debug, Clone, Copy)]
pub struct AttachmentState {
    /// Pose of the attachment frame in the world.
    pub pose: Isometry3<f64>,
    /// Velocity of the attachment point, m/s (world).
    pub linvel: Vector3<f64>,
    /// Angular velocity of the body, rad/s (world).
    pub angvel: Vector3<f64>,
}

impl AttachmentState {
    /// A frame at rest.
    pub fn at_rest(pose: Isometry3<f64>) -> Self {
        AttachmentState {
            pose,
            linvel: Vector3::zeros(),
            angvel: Vector3::zeros(),
        }
    }
}

/// A force and a torque on body B, world frame, the force acting at B's attachment point.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Wrench {
    /// Force on B, N.
    pub force: Vector3<f64>,
    /// Torque on B, N m.
    pub torque: Vector3<f64>,
}

impl Wrench {
    /// The reaction on A, about A's attachment point: `-F` and `-(T + (pB - pA) × F)`.
    pub fn reaction(&self, p_a: &Vector3<f64>, p_b: &Vector3<f64>) -> Wrench {
        Wrench {
            force: -self.force,
            torque: -(self.torque + (p_b - p_a).cross(&self.force)),
        }
    }
}

/// The runtime behaviour of a force element.
pub trait ForceElement: Send {
    /// Names of the values [`ForceElement::outputs`] reports, with unit suffixes.
    fn channels(&self) -> Vec<String>;
    /// Computes the wrench on B from the two attachment states and advances any internal state
    /// by `dt` (called once per simulation step; `dt = 0` refreshes the outputs and must leave
    /// the internal state unchanged).
    fn evaluate(&mut self, a: &AttachmentState, b: &AttachmentState, dt: f64) -> Wrench;
    /// The latest values of [`ForceElement::channels`].
    fn outputs(&self) -> Vec<f64>;
    /// Elastic energy stored at the latest evaluation, J (0 for purely dissipative elements).
    fn potential_energy(&self) -> f64 {
        0.0
    }
    /// Takes a controller's command (a semi-active damper's desired force, N), held until the
    /// next one; false for elements that take no command.
    fn set_command(&mut self, _u: f64) -> bool {
        false
    }
    /// Elements that act on joint coordinates (a steering gear between the column and the
    /// rack): the generalised forces on the input and output joints from their coordinates and
    /// rates `(q, q̇)`, advancing internal state by `dt` as [`ForceElement::evaluate`] does;
    /// `None` for elements between two attachment frames (the default).
    fn evaluate_joints(
        &mut self,
        _input: (f64, f64),
        _output: (f64, f64),
        _dt: f64,
    ) -> Option<(f64, f64)> {
        None
    }
}

/// What elements may need from the world around them besides their two attachments.
#[derive(Debug, Clone)]
pub struct Environment {
    /// The road surface the tyres roll on.
    pub road: Arc<dyn Surface>,
}

impl Default for Environment {
    /// A flat road at z = 0.
    fn default() -> Self {
        Environment {
            road: Arc::new(Flat { z: 0.0 }),
        }
    }
}

/// The runtime elements of every element spec of `model`, their defaults (free lengths, design
/// offsets) taken at the design pose.
pub fn instantiate_all(
    model: &crate::model::Model,
    env: &Environment,
) -> Vec<Box<dyn ForceElement>> {
    let design = model.design_poses();
    model
        .elements
        .iter()
        .map(|e| {
            let pa = design[e.a.link] * e.a.pose;
            let pb = design[e.b.link] * e.b.pose;
            instantiate(e, (&pa, &pb), env)
        })
        .collect()
}

/// Creates the runtime element of a model's element spec. `design` holds the world poses of
/// A's and B's attachment frames at the design configuration (used for defaults such as the
/// free length and a tyre's side).
pub fn instantiate(
    spec: &ElementSpec,
    design: (&Isometry3<f64>, &Isometry3<f64>),
    env: &Environment,
) -> Box<dyn ForceElement> {
    match &spec.kind {
        ElementKind::SpringDamper {
            stiffness,
            damping,
            free_length,
            preload,
        } => {
            let l0 = free_length.unwrap_or_else(|| {
                (design.1.translation.vector - design.0.translation.vector).norm()
            });
            Box::new(SpringDamper::new(*stiffness, *damping, l0, *preload))
        }
        ElementKind::Bushing { stiffness, damping } => Box::new(Bushing::new(
            *stiffness,
            *damping,
            design.0.inverse() * design.1,
        )),
        ElementKind::Mount { params, preload } => {
            let d0 = design.0.rotation.inverse()
                * (design.1.translation.vector - design.0.translation.vector);
            Box::new(mount::Mount3d::new(params, d0).with_preload(Vector3::from(*preload)))
        }
        ElementKind::LeafSpring(l) => Box::new(LeafSpring::new(l, design.0.inverse() * design.1)),
        ElementKind::Actuator {
            coeffs,
            skyhook,
            f_max,
            axis,
        } => {
            let e = design.0.rotation * axis.into_inner();
            let x0 = (design.1.translation.vector - design.0.translation.vector).dot(&e);
            Box::new(Actuator::new(*coeffs, *f_max, *axis, x0).with_skyhook(*skyhook))
        }
        ElementKind::SemiActiveDamper(d) => Box::new(SemiActiveDamper::new(
            d,
            (design.1.translation.vector - design.0.translation.vector).norm(),
        )),
        ElementKind::JointCoupling {
            ratio,
            stiffness,
            damping,
            assist,
            output_prismatic,
            ..
        } => Box::new(JointCoupling::new(
            *ratio,
            *stiffness,
            *damping,
            *assist,
            *output_prismatic,
        )),
        ElementKind::Brake {
            gain, max_torque, ..
        } => Box::new(Brake::new(*gain, *max_torque)),
        ElementKind::Tyre(t) => Box::new(Tyre::new(
            t,
            env.road.clone(),
            design.1.translation.vector.y >= 0.0,
        )),
    }
}
