//! ISO 2631-1 comfort figures of acceleration signals at named points: the frequency-weighted
//! r.m.s. (Wk vertical, Wd horizontal), its part above 4 Hz (the thesis's Table 2 columns),
//! VDV and MTVV, after a settling time is cut off.

use super::metrics;
use super::weighting::Weighting;
use crate::error::{Error, Result};

/// One acceleration signal and its axis.
#[derive(Debug, Clone)]
pub struct ComfortSignal<'a> {
    /// Name (a time-series column, e.g. `b_pillar_z_m_s2`).
    pub name: String,
    /// `x`, `y` or `z` (selects Wd or Wk).
    pub axis: char,
    /// Samples, m/s².
    pub samples: &'a [f64],
}

/// The comfort figures of one signal.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ComfortFigures {
    /// R.m.s. of the (de-meaned) signal, m/s².
    pub rms_m_s2: f64,
    /// ISO 2631-1 weighted r.m.s., m/s².
    pub weighted_rms_m_s2: f64,
    /// Weighted r.m.s. of the part above 4 Hz, m/s².
    pub weighted_rms_above_4hz_m_s2: f64,
    /// Vibration dose value of the weighted signal, m/s^1.75.
    pub vdv_m_s1_75: f64,
    /// Maximum transient vibration value (1 s running r.m.s.), m/s².
    pub mtvv_m_s2: f64,
}

/// The weighting ISO 2631-1 gives an axis for comfort (seated: Wk vertical, Wd horizontal).
pub fn weighting_for(axis: char) -> Weighting {
    if axis == 'z' {
        Weighting::Wk
    } else {
        Weighting::Wd
    }
}

/// The axis a unit-suffixed column names: `..._x_m_s2` → `x`.
pub fn axis_of(column: &str) -> Option<char> {
    let stem = column.strip_suffix("_m_s2")?;
    match stem.chars().last()? {
        c @ ('x' | 'y' | 'z') if stem.ends_with(&format!("_{c}")) => Some(c),
        _ => None,
    }
}

/// The comfort figures of `signal` sampled at `fs` Hz, from `settle_s` on.
pub fn figures(signal: &ComfortSignal, fs: f64, settle_s: f64) -> Result<ComfortFigures> {
    let skip = (settle_s * fs).round().max(0.0) as usize;
    if skip + (fs as usize).max(8) > signal.samples.len() {
        return Err(Error::Input(format!(
            "{}: {} samples at {fs} Hz leave less than a second after the settling time of {settle_s} s",
            signal.name,
            signal.samples.len()
        )));
    }
    let raw = &signal.samples[skip..];
    let mean = raw.iter().sum::<f64>() / raw.len() as f64;
    let x: Vec<f64> = raw.iter().map(|v| v - mean).collect();
    let y = weighting_for(signal.axis)
        .digital(fs)
        .map_err(|e| e.context(signal.name.clone()))?
        .apply(&x);
    Ok(ComfortFigures {
        rms_m_s2: metrics::rms(&x),
        weighted_rms_m_s2: metrics::rms(&y),
        weighted_rms_above_4hz_m_s2: metrics::band_rms_max(&y, fs, 4.0, f64::INFINITY).0,
        vdv_m_s1_75: metrics::vdv(&y, fs),
        mtvv_m_s2: metrics::mtvv(&y, fs),
    })
}

/// Eq. (12) of the thesis: Δ = (X_a − X_b) / (½ (X_a + X_b)) × 100 %.
pub fn percentage_difference(a: f64, b: f64) -> f64 {
    (a - b) / (0.5 * (a + b)) * 100.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn a_sine_above_and_below_4_hz() {
        // 2 Hz and 8 Hz sines, 1 m/s² amplitude each, vertical: the weighted r.m.s. is
        // (|Wk(2)|² + |Wk(8)|²)^½ / √2, the > 4 Hz part |Wk(8)| / √2 (weighting gains from the
        // analog definition, which the digital filter follows to 0.05 % here).
        let fs = 1000.0;
        let x: Vec<f64> = (0..60_000)
            .map(|i| {
                let t = i as f64 / fs;
                (TAU * 2.0 * t).sin() + (TAU * 8.0 * t).sin()
            })
            .collect();
        let s = ComfortSignal {
            name: "p_z_m_s2".into(),
            axis: 'z',
            samples: &x,
        };
        let f = figures(&s, fs, 5.0).unwrap();
        let (w2, w8) = (Weighting::Wk.magnitude(2.0), Weighting::Wk.magnitude(8.0));
        let want = ((w2 * w2 + w8 * w8) / 2.0).sqrt();
        assert!(
            (f.weighted_rms_m_s2 / want - 1.0).abs() < 2e-3,
            "{} {want}",
            f.weighted_rms_m_s2
        );
        let want4 = w8 / 2f64.sqrt();
        assert!(
            (f.weighted_rms_above_4hz_m_s2 / want4 - 1.0).abs() < 1e-2,
            "{} {want4}",
            f.weighted_rms_above_4hz_m_s2
        );
        assert_eq!(axis_of("b_pillar_y_m_s2"), Some('y'));
        assert_eq!(axis_of("speed_x_m_s"), None);
        assert!((percentage_difference(0.8, 1.2) + 40.0).abs() < 1e-12);
    }
}
