//! The Kelvin–Voigt mount equivalent to a nonlinear one at one frequency and amplitude.
//!
//! A Kelvin–Voigt mount F = k x + c ẋ under x = x0 sin(ωt) has S = F0/x0 = √(k² + (cω)²) and
//! D = E/(F0 x0) = π c ω / S (thesis Eq. 2 and 9). Given S and D of the developed model at
//! (f, x0), the equivalent is therefore
//!
//! c = D S / (π ω),   k = S √(1 − (D/π)²),
//!
//! which reproduces both measures exactly at that point (and only there: the Kelvin–Voigt S
//! rises with frequency and does not depend on amplitude, thesis Figure 12).

use super::{characterise, Characterisation};
use crate::error::{Error, Result};
use crate::model::{ElementKind, Model, MountParams};

/// The Kelvin–Voigt parameters (k N/m, c N s/m) with the S and D of `params` at `freq_hz` and
/// amplitude `amp_m` (a Kelvin–Voigt `params` is returned as it is).
pub fn kelvin_voigt_equivalent(
    params: &MountParams,
    freq_hz: f64,
    amp_m: f64,
) -> Result<MountParams> {
    if let MountParams::KelvinVoigt { .. } = params {
        return Ok(*params);
    }
    if !(freq_hz > 0.0 && freq_hz.is_finite() && amp_m > 0.0 && amp_m.is_finite()) {
        return Err(Error::Input(format!(
            "Kelvin–Voigt equivalent: frequency {freq_hz} Hz and amplitude {amp_m} m must be positive"
        )));
    }
    let sd = characterise(params, freq_hz, amp_m, &Characterisation::default());
    let (s, d) = (sd.stiffness, sd.damping);
    if !(s.is_finite() && d.is_finite() && s > 0.0 && (0.0..std::f64::consts::PI).contains(&d)) {
        return Err(Error::Computation(format!(
            "Kelvin–Voigt equivalent at {freq_hz} Hz, {amp_m} m: S = {s}, D = {d} have no \
             Kelvin–Voigt counterpart (needs S > 0 and 0 ≤ D < π)"
        )));
    }
    let w = std::f64::consts::TAU * freq_hz;
    let cw = d * s / std::f64::consts::PI;
    Ok(MountParams::KelvinVoigt {
        k: (s * s - cw * cw).sqrt(),
        c: cw / w,
    })
}

/// A copy of `model` with every mount direction replaced by its Kelvin–Voigt equivalent at
/// `freq_hz` and `amp_m` ([`kelvin_voigt_equivalent`]); the linearisation of a nonlinear mount.
pub fn with_equivalent_mounts(model: &Model, freq_hz: f64, amp_m: f64) -> Result<Model> {
    let mut m = model.clone();
    for e in &mut m.elements {
        if let ElementKind::Mount { params, .. } = &mut e.kind {
            for p in params.iter_mut() {
                *p = kelvin_voigt_equivalent(p, freq_hz, amp_m)
                    .map_err(|err| Error::Computation(format!("element `{}`: {err}", e.name)))?;
            }
        }
    }
    Ok(m)
}
