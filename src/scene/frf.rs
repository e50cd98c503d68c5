//! The `[frf]` section: frequency responses of a run's columns to one of its inputs.

use super::Scene;
use crate::analysis::comfort::{axis_of, weighting_for};
use crate::analysis::psd::Welch;
use crate::error::Result;
use crate::sim::probes::Recorder;
use serde::Serialize;

/// The frequency response of one column over the `[frf]` band.
#[derive(Debug, Clone, Serialize)]
pub struct ColumnResponse {
    /// The recorded column.
    pub column: String,
    /// |H| per bin (column unit per reference unit).
    pub gain: Vec<f64>,
    /// arg H per bin, degrees.
    pub phase_deg: Vec<f64>,
    /// Coherence γ² per bin.
    pub coherence: Vec<f64>,
    /// |W(f)| |H| per bin for acceleration columns (ISO 2631-1 Wd or Wk by the axis).
    pub weighted_gain: Option<Vec<f64>>,
    /// Summary figures.
    pub figures: ResponseFigures,
}

/// Figures of one response over the band.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ResponseFigures {
    /// Largest |H|.
    pub peak_gain: f64,
    /// Its frequency, Hz.
    pub peak_freq_hz: f64,
    /// Largest weighted gain (NaN for columns that are not accelerations).
    pub weighted_peak_gain: f64,
    /// Its frequency, Hz.
    pub weighted_peak_freq_hz: f64,
    /// √(mean over the band's bins of (|W| |H|)²): the r.m.s. over frequency of the weighted
    /// spectrum, the load-case comfort figure a damper study minimises (NaN if not an
    /// acceleration).
    pub weighted_spectrum_rms: f64,
    /// Mean coherence over the band.
    pub mean_coherence: f64,
    /// Time delay −phase/(360 f) at `[frf] delay_at_hz` (phase unwrapped over the band,
    /// interpolated), s; NaN without it.
    pub delay_s: f64,
    /// Largest time delay over the band, s.
    pub max_delay_s: f64,
}

/// The `[frf]` result: the band's frequencies and one response per column.
#[derive(Debug, Clone, Serialize)]
pub struct FrfTable {
    /// Frequencies, Hz.
    pub freq_hz: Vec<f64>,
    /// Responses in the order of `[frf] columns`.
    pub responses: Vec<ColumnResponse>,
}

impl FrfTable {
    /// CSV: `freq_hz`, then per column `COL_gain, COL_phase_deg, COL_coherence` and, for
    /// accelerations, `COL_weighted_gain`.
    pub fn to_csv(&self) -> String {
        use std::fmt::Write;
        let mut s = String::from("freq_hz");
        for r in &self.responses {
            let c = &r.column;
            let _ = write!(s, ",{c}_gain,{c}_phase_deg,{c}_coherence");
            if r.weighted_gain.is_some() {
                let _ = write!(s, ",{c}_weighted_gain");
            }
        }
        s.push('\n');
        for (k, f) in self.freq_hz.iter().enumerate() {
            let _ = write!(s, "{f}");
            for r in &self.responses {
                let _ = write!(
                    s,
                    ",{:.6e},{:.3},{:.4}",
                    r.gain[k], r.phase_deg[k], r.coherence[k]
                );
                if let Some(w) = &r.weighted_gain {
                    let _ = write!(s, ",{:.6e}", w[k]);
                }
            }
            s.push('\n');
        }
        s
    }
}

impl Scene {
    /// The `[frf]` responses of a recorded run (`None` without an `[frf]` section).
    pub fn frf(&self, rec: &Recorder) -> Result<Option<FrfTable>> {
        let Some(c) = &self.spec.frf else {
            return Ok(None);
        };
        let input = self.spec.inputs.get(c.input).ok_or_else(|| {
            self.err(
                "frf.input",
                format!(
                    "{} names no input (the scene has {} [[inputs]])",
                    c.input,
                    self.spec.inputs.len()
                ),
            )
        })?;
        let signal =
            match input {
                super::file::InputSection::JointMotion { signal, .. }
                | super::file::InputSection::JointTorque { signal, .. }
                | super::file::InputSection::Force { signal, .. }
                | super::file::InputSection::Torque { signal, .. }
                | super::file::InputSection::JointServo { signal, .. }
                | super::file::InputSection::BrakePressure { signal, .. } => signal,
                super::file::InputSection::BodyMotion { .. } => return Err(self.err(
                    "frf.input",
                    "a recorded body motion is not a reference signal: use a chirp (sine sweep)",
                )),
            };
        if matches!(signal, crate::sim::signal::Signal::Road { .. }) {
            return Err(self.err(
                "frf.input",
                "a road-following input is not a reference: use a chirp (sine sweep)",
            ));
        }
        let signal = signal
            .resolve(&self.dir)
            .map_err(|e| self.err(format!("inputs[{}].signal", c.input), e.to_string()))?;
        if !(c.per.is_finite() && c.per != 0.0) {
            return Err(self.err("frf.per", format!("{} must be finite and non-zero", c.per)));
        }
        if !(c.from_hz > 0.0 && c.to_hz > c.from_hz && c.to_hz.is_finite()) {
            return Err(self.err(
                "frf.from_hz",
                format!(
                    "the band {} – {} Hz must satisfy 0 < from_hz < to_hz",
                    c.from_hz, c.to_hz
                ),
            ));
        }
        let t = rec.column("t_s").unwrap_or_default();
        let first = t.iter().position(|&ti| ti >= c.from_s).unwrap_or(t.len());
        let t = &t[first..];
        if t.len() < 16 {
            return Err(self.err("frf", "fewer than 16 recorded rows after from_s"));
        }
        let fs = (t.len() - 1) as f64 / (t[t.len() - 1] - t[0]);
        if c.to_hz > 0.5 * fs {
            return Err(self.err(
                "frf.to_hz",
                format!(
                    "{} Hz lies above the Nyquist frequency {:.1} Hz of the recorded rows (run.output_dt_s)",
                    c.to_hz,
                    0.5 * fs
                ),
            ));
        }
        let segment = if c.segment_s == 0.0 {
            t.len()
        } else {
            (c.segment_s * fs).round() as usize
        };
        if !(c.segment_s.is_finite() && segment >= 16 && segment <= t.len()) {
            return Err(self.err(
                "frf.segment_s",
                format!(
                    "{} s must hold at least 16 rows and fit the record ({:.1} s)",
                    c.segment_s,
                    t[t.len() - 1] - t[0]
                ),
            ));
        }
        let x: Vec<f64> = t.iter().map(|&ti| signal.value(ti) / c.per).collect();
        let window: crate::analysis::psd::Window = c
            .window
            .parse()
            .map_err(|e: crate::error::Error| self.err("frf.window", e.to_string()))?;
        let welch = Welch {
            window,
            ..Welch::new(segment)
        };
        let mut freq_hz = Vec::new();
        let mut responses = Vec::new();
        for (i, col) in c.columns.iter().enumerate() {
            let key = format!("frf.columns[{i}]");
            let y = self.column_of(rec, &key, col)?;
            let h = welch
                .frequency_response(&x, &y[first..], fs)
                .map_err(|e| self.err(&key, e.to_string()))?;
            let bins: Vec<usize> = (0..h.freq.len())
                .filter(|&k| h.freq[k] >= c.from_hz && h.freq[k] <= c.to_hz)
                .collect();
            if bins.is_empty() {
                return Err(self.err(
                    "frf.segment_s",
                    "no frequency bin in the band: lengthen the segment",
                ));
            }
            freq_hz = bins.iter().map(|&k| h.freq[k]).collect();
            let gain: Vec<f64> = bins.iter().map(|&k| h.gain(k)).collect();
            let weighted_gain = axis_of(col).map(|a| {
                let w = weighting_for(a);
                bins.iter()
                    .map(|&k| w.magnitude(h.freq[k]) * h.gain(k))
                    .collect::<Vec<f64>>()
            });
            let peak = |v: &[f64]| {
                let (k, g) = v
                    .iter()
                    .enumerate()
                    .fold(
                        (0, f64::NEG_INFINITY),
                        |b, (k, &g)| if g > b.1 { (k, g) } else { b },
                    );
                (g, freq_hz[k])
            };
            let (peak_gain, peak_freq_hz) = peak(&gain);
            let (weighted_peak_gain, weighted_peak_freq_hz, weighted_spectrum_rms) =
                match &weighted_gain {
                    Some(w) => {
                        let (g, f) = peak(w);
                        let ms = w.iter().map(|v| v * v).sum::<f64>() / w.len() as f64;
                        (g, f, ms.sqrt())
                    }
                    None => (f64::NAN, f64::NAN, f64::NAN),
                };
            let coherence: Vec<f64> = bins.iter().map(|&k| h.coherence[k]).collect();
            let phase: Vec<f64> = bins.iter().map(|&k| h.phase_deg(k)).collect();
            let delays = crate::analysis::frf::time_delays(
                &freq_hz,
                &crate::analysis::frf::unwrap_deg(&phase),
            );
            let delay_s = c
                .delay_at_hz
                .map(|f0| crate::analysis::frf::interpolate(&freq_hz, &delays, f0))
                .unwrap_or(f64::NAN);
            let max_delay_s = delays.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            let mean_coherence = coherence.iter().sum::<f64>() / coherence.len() as f64;
            responses.push(ColumnResponse {
                column: col.clone(),
                phase_deg: bins.iter().map(|&k| h.phase_deg(k)).collect(),
                gain,
                coherence,
                weighted_gain,
                figures: ResponseFigures {
                    peak_gain,
                    peak_freq_hz,
                    weighted_peak_gain,
                    weighted_peak_freq_hz,
                    weighted_spectrum_rms,
                    mean_coherence,
                    delay_s,
                    max_delay_s,
                },
            });
        }
        Ok(Some(FrfTable { freq_hz, responses }))
    }
}
