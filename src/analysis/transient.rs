//! Transient response figures of a signal after an event (a bump): the peak deviation from
//! the final value, when it occurs, and the settling time into a band around the final value
//! (as a step-response settling time: the last time the signal is outside the band).

use crate::error::{Error, Result};

/// The transient figures of one signal.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TransientFigures {
    /// Final value: the mean over the last `final_window_s` of the record.
    pub final_value: f64,
    /// Largest |x − final| from the event on.
    pub peak_deviation: f64,
    /// Time of that peak, s (record time).
    pub peak_time_s: f64,
    /// Time from the event until |x − final| stays within `band` × peak, s.
    pub settling_time_s: f64,
    /// R.m.s. of x − final from the event on.
    pub rms_deviation: f64,
}

/// Figures of samples `x` at times `t` for an event at `from_s`, a settling `band` (fraction
/// of the peak deviation, e.g. 0.1) and the final value averaged over the last
/// `final_window_s`.
pub fn figures(
    name: &str,
    t: &[f64],
    x: &[f64],
    from_s: f64,
    band: f64,
    final_window_s: f64,
) -> Result<TransientFigures> {
    let n = t.len().min(x.len());
    let start = t[..n].partition_point(|&ti| ti < from_s);
    let end_t = if n > 0 { t[n - 1] } else { 0.0 };
    let tail = t[..n].partition_point(|&ti| ti < end_t - final_window_s);
    if start + 2 > n || tail + 1 > n || tail <= start {
        return Err(Error::Input(format!(
            "{name}: the record ({end_t} s) must extend past the event at {from_s} s by more than the final window of {final_window_s} s"
        )));
    }
    if !(band > 0.0 && band < 1.0) {
        return Err(Error::Input(format!(
            "{name}: band {band} must lie between 0 and 1"
        )));
    }
    let final_value = x[tail..n].iter().sum::<f64>() / (n - tail) as f64;
    let (mut peak, mut peak_i) = (0.0, start);
    let mut sq = 0.0;
    for (i, xi) in x.iter().enumerate().take(n).skip(start) {
        let d = (xi - final_value).abs();
        sq += d * d;
        if d > peak {
            peak = d;
            peak_i = i;
        }
    }
    let limit = band * peak;
    let last_out = (start..n)
        .rev()
        .find(|&i| (x[i] - final_value).abs() > limit)
        .unwrap_or(start);
    let settle_i = (last_out + 1).min(n - 1);
    Ok(TransientFigures {
        final_value,
        peak_deviation: peak,
        peak_time_s: t[peak_i],
        settling_time_s: t[settle_i] - from_s,
        rms_deviation: (sq / (n - start) as f64).sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_damped_oscillation_settles_when_its_envelope_enters_the_band() {
        // x = 1 + e^{−ζωt} sin(ω_d t) after t = 1 s (ζ = 0.1, f = 2 Hz), 1 kHz. The final value
        // is 1 (the oscillation has died out by the end); the peak is the first maximum, at
        // ω_d t = atan(√(1−ζ²)/ζ); the signal stays within 10 % of the peak once the envelope
        // e^{−ζωt} has fallen below 0.1 × peak, to within one half period (the last excursion
        // outside the band is near a crest).
        let (z, w) = (0.1, std::f64::consts::TAU * 2.0);
        let wd = w * (1.0f64 - z * z).sqrt();
        let t: Vec<f64> = (0..20_000).map(|i| i as f64 * 1e-3).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|&ti| {
                let s = (ti - 1.0).max(0.0);
                1.0 + (-z * w * s).exp() * (wd * s).sin()
            })
            .collect();
        let f = figures("x", &t, &x, 1.0, 0.1, 1.0).unwrap();
        let tp = ((1.0f64 - z * z).sqrt() / z).atan() / wd;
        let peak = (-z * w * tp).exp() * (wd * tp).sin();
        assert!((f.final_value - 1.0).abs() < 1e-6, "{f:?}");
        assert!((f.peak_deviation - peak).abs() < 1e-5, "{f:?} {peak}");
        assert!((f.peak_time_s - 1.0 - tp).abs() < 1.5e-3, "{f:?} {tp}");
        let t_env = (1.0 / (0.1 * peak)).ln() / (z * w);
        let half = std::f64::consts::PI / wd;
        assert!(
            f.settling_time_s <= t_env + 1e-3 && f.settling_time_s > t_env - half,
            "{f:?} envelope {t_env}"
        );
        assert!(figures("x", &t, &x, 19.5, 0.1, 1.0).is_err());
    }
}
