//! Kinematics on the engine-agnostic [`crate::model::Model`]: forward kinematics from joint
//! coordinates and joint coordinates from link poses. The loop-closure solver, sweeps and
//! design studies build on this.

pub mod characteristics;
pub mod forward;
pub mod rig;
pub mod solver;
pub mod study;
pub mod sweep;
