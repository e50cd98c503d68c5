//! Simulation: the Rapier f64 world built from a model, signals, probes and recording.

mod build;
pub mod cone_track;
pub mod control;
pub mod convert;
pub mod driver;
mod inputs;
mod measure;
pub mod probes;
pub mod replay;
pub mod run;
mod settings;
pub mod signal;
mod timings;
pub mod wheel_spin;
pub mod world;

pub use inputs::{
    BrakeInput, Driver, InitialJoint, JointServo, JointTorque, LinkTorque, Load, RootMotion, Setup,
    SpeedControl,
};
pub use settings::{ForceEvaluation, JointMode, SolverSettings, WheelMode};
pub use signal::Signal;
pub use timings::StepTimings;
pub use world::Simulation;
