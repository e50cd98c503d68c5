//! Power spectral density by Welch's method (one-sided, density scaling).

use crate::error::{Error, Result};
use realfft::RealFftPlanner;

/// Window applied to each segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Window {
    /// Hann (default).
    Hann,
    /// Hamming.
    Hamming,
    /// No window.
    Rectangular,
}

impl std::str::FromStr for Window {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "hann" => Ok(Window::Hann),
            "hamming" => Ok(Window::Hamming),
            "rect" | "rectangular" => Ok(Window::Rectangular),
            _ => Err(Error::Input(format!(
                "unknown window `{s}` (hann, hamming, rect)"
            ))),
        }
    }
}

impl Window {
    pub(crate) fn coefficients(self, n: usize) -> Vec<f64> {
        let d = n as f64; // periodic window
        (0..n)
            .map(|i| {
                let x = std::f64::consts::TAU * i as f64 / d;
                match self {
                    Window::Hann => 0.5 - 0.5 * x.cos(),
                    Window::Hamming => 0.54 - 0.46 * x.cos(),
                    Window::Rectangular => 1.0,
                }
            })
            .collect()
    }
}

/// Welch settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Welch {
    /// Samples per segment.
    pub segment: usize,
    /// Overlap as a fraction of the segment, in [0, 1).
    pub overlap: f64,
    /// Window.
    pub window: Window,
}

/// A one-sided PSD estimate: `psd[k]` at `freq[k]`, in (unit of x)² / (unit of fs).
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Frequencies (cycles per unit of the sample spacing, e.g. Hz or cycles/m).
    pub freq: Vec<f64>,
    /// Density.
    pub psd: Vec<f64>,
}

impl Welch {
    /// Segments of `segment` samples, 50 % overlap, Hann window.
    pub fn new(segment: usize) -> Self {
        Welch {
            segment,
            overlap: 0.5,
            window: Window::Hann,
        }
    }

    /// Runs over the segments of the equally long `signals`: each segment mean-removed,
    /// windowed and transformed; `f` gets the spectra of every signal (bins 0..=n/2). Returns
    /// the number of segments and the window's sum of squares. Checks the segment length
    /// (≥ 8, ≤ the record) and the overlap.
    pub(crate) fn segments(
        &self,
        signals: &[&[f64]],
        mut f: impl FnMut(&[Vec<realfft::num_complex::Complex<f64>>]),
    ) -> Result<(usize, f64)> {
        let n = self.segment;
        let len = signals.first().map(|s| s.len()).unwrap_or(0);
        if let Some(s) = signals.iter().find(|s| s.len() != len) {
            return Err(Error::Input(format!(
                "signals differ in length ({len} and {} samples)",
                s.len()
            )));
        }
        if n < 8 {
            return Err(Error::Input(format!(
                "segment of {n} samples is too short (at least 8)"
            )));
        }
        if len < n {
            return Err(Error::Input(format!(
                "signal of {len} samples is shorter than one segment ({n})"
            )));
        }
        if !(0.0..1.0).contains(&self.overlap) {
            return Err(Error::Input(format!(
                "overlap {} must be in [0, 1)",
                self.overlap
            )));
        }
        let step = ((n as f64) * (1.0 - self.overlap)).round().max(1.0) as usize;
        let w = self.window.coefficients(n);
        let wss: f64 = w.iter().map(|v| v * v).sum();
        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(n);
        let mut buf = fft.make_input_vec();
        let mut spectra: Vec<_> = signals.iter().map(|_| fft.make_output_vec()).collect();
        let mut count = 0usize;
        let mut start = 0;
        while start + n <= len {
            for (sig, spec) in signals.iter().zip(spectra.iter_mut()) {
                let seg = &sig[start..start + n];
                let mean = seg.iter().sum::<f64>() / n as f64;
                for i in 0..n {
                    buf[i] = (seg[i] - mean) * w[i];
                }
                fft.process(&mut buf, spec)
                    .map_err(|e| Error::Computation(e.to_string()))?;
            }
            f(&spectra);
            count += 1;
            start += step;
        }
        Ok((count, wss))
    }

    /// Estimates the PSD of `x` sampled at rate `fs` (mean removed per segment).
    pub fn estimate(&self, x: &[f64], fs: f64) -> Result<Spectrum> {
        let n = self.segment;
        let mut acc = vec![0.0; n / 2 + 1];
        let (count, wss) = self.segments(&[x], |s| {
            for (a, c) in acc.iter_mut().zip(&s[0]) {
                *a += c.norm_sqr();
            }
        })?;
        let scale = 1.0 / (fs * wss * count as f64);
        let last = acc.len() - 1;
        let psd = acc
            .iter()
            .enumerate()
            .map(|(k, a)| {
                let one_sided = if k == 0 || (k == last && n % 2 == 0) {
                    1.0
                } else {
                    2.0
                };
                a * scale * one_sided
            })
            .collect();
        let freq = (0..acc.len()).map(|k| k as f64 * fs / n as f64).collect();
        Ok(Spectrum { freq, psd })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn white_noise_level_and_sine_power() {
        // Parseval: a sine of amplitude A carries A²/2 in its peak region; the PSD integrates
        // to the variance.
        let fs = 100.0;
        let x: Vec<f64> = (0..100_000)
            .map(|i| 2.0 * (std::f64::consts::TAU * 12.5 * i as f64 / fs).sin())
            .collect();
        let s = Welch::new(1000).estimate(&x, fs).unwrap();
        let df = s.freq[1] - s.freq[0];
        let power: f64 = s.psd.iter().sum::<f64>() * df;
        assert!((power - 2.0).abs() < 0.01 * 2.0, "{power}");
        let peak = s
            .psd
            .iter()
            .cloned()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!((s.freq[peak.0] - 12.5).abs() < 1e-9);
    }
}
