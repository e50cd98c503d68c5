//! Frequency-response estimation from a measured input and output: the H1 estimator with
//! Welch-averaged cross-spectra, and its coherence.
//!
//! H1(f) = G_yx(f) / G_xx(f) and γ²(f) = |G_yx(f)|² / (G_xx(f) G_yy(f)), where G_xx, G_yy and
//! G_yx are the Welch averages of X X*, Y Y* and Y X* over windowed, mean-removed segments (the
//! same segmenting as [`Welch::estimate`]). H1 is unbiased by noise on the output; a sweep or a
//! random input over the band is enough (the averages weight each segment by its input power, so
//! a chirp, whose band moves from segment to segment, gives the response at every frequency it
//! passes).

use super::psd::Welch;
use crate::error::{Error, Result};
use nalgebra::Complex;

/// Linear interpolation of `y(x)` at `x0` (x increasing); NaN outside.
pub fn interpolate(x: &[f64], y: &[f64], x0: f64) -> f64 {
    let k = x.partition_point(|&v| v < x0);
    if k == 0 || k >= x.len() {
        return if k < x.len() && x[k] == x0 {
            y[k]
        } else {
            f64::NAN
        };
    }
    let s = (x0 - x[k - 1]) / (x[k] - x[k - 1]);
    y[k - 1] + s * (y[k] - y[k - 1])
}

/// Unwraps a phase in degrees (steps over 180° are taken as wraps).
pub fn unwrap_deg(p: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(p.len());
    let mut shift = 0.0f64;
    for (k, &v) in p.iter().enumerate() {
        if k > 0 {
            let d = v + shift - out[k - 1];
            shift -= 360.0 * (d / 360.0).round();
        }
        out.push(v + shift);
    }
    out
}

/// Time delays −phase/(360 f), s, of phases in degrees (unwrapped) at frequencies in Hz.
pub fn time_delays(freq_hz: &[f64], phase_deg: &[f64]) -> Vec<f64> {
    phase_deg
        .iter()
        .zip(freq_hz)
        .map(|(p, f)| -p / (360.0 * f))
        .collect()
}

/// An H1 estimate: `gain[k]` (complex, output per input unit) and `coherence[k]` at `freq[k]`.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// Frequencies, Hz (or cycles per unit of the sample spacing).
    pub freq: Vec<f64>,
    /// H1 = G_yx / G_xx (0 where the input has no power).
    pub response: Vec<Complex<f64>>,
    /// Ordinary coherence γ² in [0, 1] (0 where either signal has no power).
    pub coherence: Vec<f64>,
}

impl FrequencyResponse {
    /// |H| at bin `k`.
    pub fn gain(&self, k: usize) -> f64 {
        self.response[k].norm()
    }

    /// The phase of H at bin `k`, degrees in (−180, 180].
    pub fn phase_deg(&self, k: usize) -> f64 {
        self.response[k].arg().to_degrees()
    }
}

impl Welch {
    /// The H1 estimate of the response of `y` to `x`, both sampled at `fs`.
    pub fn frequency_response(&self, x: &[f64], y: &[f64], fs: f64) -> Result<FrequencyResponse> {
        let n = self.segment;
        if x.len() != y.len() {
            return Err(Error::Input(format!(
                "input and output differ in length ({} and {} samples)",
                x.len(),
                y.len()
            )));
        }
        let bins = n / 2 + 1;
        let (mut gxx, mut gyy) = (vec![0.0; bins], vec![0.0; bins]);
        let mut gyx = vec![Complex::new(0.0, 0.0); bins];
        self.segments(&[x, y], |s| {
            let (sx, sy) = (&s[0], &s[1]);
            for k in 0..bins {
                gxx[k] += sx[k].norm_sqr();
                gyy[k] += sy[k].norm_sqr();
                gyx[k] += sy[k] * sx[k].conj();
            }
        })?;
        let top = gxx.iter().cloned().fold(0.0, f64::max);
        let mut response = Vec::with_capacity(bins);
        let mut coherence = Vec::with_capacity(bins);
        for k in 0..bins {
            // bins with no input power (below 1e-14 of the strongest) carry no response
            if gxx[k] > 1e-14 * top && gxx[k] > 0.0 {
                response.push(gyx[k] / gxx[k]);
                coherence.push(if gyy[k] > 0.0 {
                    (gyx[k].norm_sqr() / (gxx[k] * gyy[k])).min(1.0)
                } else {
                    0.0
                });
            } else {
                response.push(Complex::new(0.0, 0.0));
                coherence.push(0.0);
            }
        }
        let freq = (0..bins).map(|k| k as f64 * fs / n as f64).collect();
        Ok(FrequencyResponse {
            freq,
            response,
            coherence,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand_chacha::ChaCha8Rng;
    use rand_core::{RngCore, SeedableRng};

    /// The response of an FIR filter y[n] = Σ b_k x[n−k] to white noise is recovered within the
    /// leakage of its 3-sample memory over a 1024-sample segment, against its transfer function
    /// H(f) = Σ b_k e^{−i 2π f k / fs}; the coherence of a noise-free linear system is 1.
    #[test]
    fn h1_recovers_an_fir_filter() {
        let fs = 200.0;
        let b = [0.5, 0.3, 0.0, -0.2];
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let x: Vec<f64> = (0..65536)
            .map(|_| (rng.next_u64() as f64 / u64::MAX as f64) - 0.5)
            .collect();
        let y: Vec<f64> = (0..x.len())
            .map(|i| {
                b.iter()
                    .enumerate()
                    .filter(|(k, _)| i >= *k)
                    .map(|(k, bk)| bk * x[i - k])
                    .sum()
            })
            .collect();
        let h = Welch::new(1024).frequency_response(&x, &y, fs).unwrap();
        let mut worst: f64 = 0.0;
        for (k, f) in h.freq.iter().enumerate().skip(1) {
            let exact: Complex<f64> = b
                .iter()
                .enumerate()
                .map(|(j, bj)| Complex::from_polar(*bj, -std::f64::consts::TAU * f * j as f64 / fs))
                .sum();
            worst = worst.max((h.response[k] - exact).norm());
            assert!(h.coherence[k] > 0.99, "γ² = {} at {f} Hz", h.coherence[k]);
        }
        assert!(worst < 1e-2, "worst |H1 − H| = {worst}");
        assert!(worst > 1e-6, "a windowed estimate is never exact ({worst})");
    }

    /// A chirp input through a lightly damped second-order system (RK4 at a step 20 times
    /// finer than the samples) gives, as one rectangular segment over the whole record (the
    /// sweep and the response's decay inside it), the closed form 1/(ωn² − ω² + 2iζωnω) within
    /// 0.5 % at and around resonance; short Hann segments over a sweep are biased there (the
    /// response lags into the next segment), which is why `[frf]` offers the single segment.
    #[test]
    fn h1_from_a_chirp_matches_a_resonance() {
        use crate::sim::signal::{Signal, Sweep};
        let (wn, zeta) = (std::f64::consts::TAU * 2.0, 0.1);
        let fs = 200.0;
        let sub = 20;
        let h = 1.0 / (fs * sub as f64);
        let chirp = Signal::Chirp {
            amplitude: 1.0,
            from_hz: 0.5,
            to_hz: 10.0,
            start_s: 1.0,
            duration_s: 80.0,
            sweep: Sweep::Log,
            fade_s: 1.0,
        };
        let (mut q, mut v) = (0.0f64, 0.0f64);
        let (mut xs, mut ys) = (Vec::new(), Vec::new());
        for i in 0..(90.0 * fs) as usize {
            let t0 = i as f64 / fs;
            xs.push(chirp.value(t0));
            ys.push(q);
            for j in 0..sub {
                // classical RK4 on q'' = u − 2ζωn q' − ωn² q
                let t = t0 + j as f64 * h;
                let acc =
                    |t: f64, q: f64, v: f64| chirp.value(t) - 2.0 * zeta * wn * v - wn * wn * q;
                let (k1q, k1v) = (v, acc(t, q, v));
                let (k2q, k2v) = (
                    v + 0.5 * h * k1v,
                    acc(t + 0.5 * h, q + 0.5 * h * k1q, v + 0.5 * h * k1v),
                );
                let (k3q, k3v) = (
                    v + 0.5 * h * k2v,
                    acc(t + 0.5 * h, q + 0.5 * h * k2q, v + 0.5 * h * k2v),
                );
                let (k4q, k4v) = (v + h * k3v, acc(t + h, q + h * k3q, v + h * k3v));
                q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
                v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            }
        }
        let n = xs.len();
        let est = Welch {
            segment: n,
            overlap: 0.0,
            window: crate::analysis::psd::Window::Rectangular,
        }
        .frequency_response(&xs, &ys, fs)
        .unwrap();
        let mut worst: f64 = 0.0;
        for f_test in [0.7, 1.0, 1.8, 1.9, 2.0, 2.1, 2.2, 4.0, 8.0] {
            let k = (f_test * n as f64 / fs).round() as usize;
            let w = std::f64::consts::TAU * est.freq[k];
            let exact = 1.0 / Complex::new(wn * wn - w * w, 2.0 * zeta * wn * w);
            let rel = (est.response[k] - exact).norm() / exact.norm();
            worst = worst.max(rel);
            assert!(
                rel < 5e-3,
                "{} Hz: H1 {} vs {exact} ({rel})",
                est.freq[k],
                est.response[k]
            );
        }
        // short Hann segments over the same sweep: biased near the resonance
        let welch = Welch::new(2048).frequency_response(&xs, &ys, fs).unwrap();
        let k = (1.76 * 2048.0 / fs).round() as usize;
        let w = std::f64::consts::TAU * welch.freq[k];
        let exact = 1.0 / Complex::new(wn * wn - w * w, 2.0 * zeta * wn * w);
        let biased = (welch.response[k] - exact).norm() / exact.norm();
        assert!(biased > 10.0 * worst, "{biased} vs {worst}");
    }
}
