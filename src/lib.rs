//! truckdyn: a multibody toolkit for heavy-truck ride comfort and handling on Rapier (f64).
//!
//! Data flows one way: a URDF/xacro file is read into an engine-agnostic [`model::Model`];
//! the [`sim`] module builds a Rapier world from it, evaluates the [`elements`] every step and
//! records probes; [`analysis`] holds pure post-processing; [`scene`] turns a scene file into a
//! configured run; [`cli`] is the thin command-line layer; `viewer` (cargo feature) draws it all
//! with Bevy.
#![warn(missing_docs)]
// `!(x > 0.0)` is deliberate throughout: it rejects NaN as well as non-positive values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod analysis;
pub mod cli;
pub mod control;
pub mod elements;
pub mod error;
pub mod handling;
pub mod kinematics;
pub mod linear;
pub mod model;
pub mod mounts;
pub mod numerics;
pub mod plot;
pub mod road;
pub mod scene;
pub mod sim;
pub mod table;
pub mod tyres;
pub mod viewer;

pub use error::{Error, Result};
