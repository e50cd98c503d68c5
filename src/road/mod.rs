//! Road inputs: ISO 8608 random profiles with correlated left/right tracks, discrete events
//! (bumps, potholes, steps) and measured profiles, as height tables over distance; the surface
//! z(x, y) the tyres sample and its triangle grid (mesh.rs) the viewer draws.

pub mod coherence;
pub mod events;
pub mod iso8608;
pub mod mesh;
mod profile;
pub mod surface;

pub use coherence::Coherence;
pub use events::{Event, Side};
pub use iso8608::{RandomRoad, RoadClass};
pub use profile::Profile;
pub use surface::{Flat, ProfileSurface, Surface};
