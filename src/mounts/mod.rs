//! Experiments on the engine-mount models (thesis §3.1, Paper A): the stiffness/damping
//! characterisation of Eq. (2) and the parameter identification of Eq. (3) from measured S and D.
//! The models themselves are force elements ([`crate::elements::mount`]); this room holds what
//! is done *with* them on a virtual test rig.

mod characterise;
mod equivalent;
pub mod identify;

pub use characterise::{
    characterise, steady_sd, steady_sd_with, Characterisation, PhaseTable, SdPoint,
};
pub use equivalent::{kelvin_voigt_equivalent, with_equivalent_mounts};
