//! Pure post-processing with no model or world: statistics, ISO 2631-1 frequency weighting and
//! comfort metrics, Welch spectra, H1 frequency responses, transient (bump) response figures.

pub mod comfort;
pub mod frf;
pub mod metrics;
pub mod psd;
pub mod stats;
pub mod transient;
pub mod weighting;
