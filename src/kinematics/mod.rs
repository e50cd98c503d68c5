//! Kinematics on the engine-agnostic [`crate::model::Model`]: the loop-closure solver, axle
//! characteristics, sweeps, design studies and the slider rig, all on the model's one tree
//! walk ([`crate::model::forward`]).

pub mod characteristics;
pub mod compliance;
pub mod forces;
pub mod hardpoints;
pub mod mobility;
pub mod rig;
pub mod solver;
pub mod study;
pub mod sweep;
