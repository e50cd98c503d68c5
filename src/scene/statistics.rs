//! A scene's `[statistics]`: r.m.s. and maximum absolute deviation from the mean of recorded
//! columns over a window, and of vector magnitudes (the engine study's table, thesis §3.4).

use super::Scene;
use crate::analysis::metrics::band_pass;
use crate::analysis::stats::column_stats;
use crate::error::Result;
use crate::sim::probes::Recorder;
use serde::Serialize;

/// The figures of one column.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Statistic {
    /// √(mean (x − x̄)²) over the window, in the column's unit.
    pub rms: f64,
    /// max |x − x̄| over the window.
    pub max: f64,
    /// x̄, the window's mean.
    pub mean: f64,
    /// The frequency of the largest power spectral density (Welch, 2 s Hann segments, 50 %
    /// overlap; 0.5 Hz resolution, DC left out), Hz; 0 for a magnitude or a too-short window.
    pub dominant_hz: f64,
    /// R.m.s. of the part above `[statistics] above_hz`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rms_above: Option<f64>,
    /// Maximum absolute value of the part above `above_hz`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_above: Option<f64>,
}

/// The dominant frequency of `x` sampled every `dt` s (see [`Statistic::dominant_hz`]).
fn dominant_hz(x: &[f64], dt: f64) -> f64 {
    let seg = ((2.0 / dt).round() as usize).min(x.len());
    if seg < 16 || !(dt > 0.0) {
        return 0.0;
    }
    match crate::analysis::psd::Welch::new(seg).estimate(x, 1.0 / dt) {
        Ok(sp) => {
            sp.freq
                .iter()
                .zip(&sp.psd)
                .skip(1)
                .fold(
                    (0.0, f64::NEG_INFINITY),
                    |b, (&f, &p)| if p > b.1 { (f, p) } else { b },
                )
                .0
        }
        Err(_) => 0.0,
    }
}

/// The figures of `w`'s deviation from its mean (no band, no dominant frequency).
fn deviation_stats(w: &[f64]) -> Statistic {
    let m = column_stats(w).mean;
    let d: Vec<f64> = w.iter().map(|v| v - m).collect();
    let cs = column_stats(&d);
    Statistic {
        rms: cs.rms,
        max: cs.max_abs,
        mean: m,
        dominant_hz: 0.0,
        rms_above: None,
        max_above: None,
    }
}

impl Scene {
    /// A recorded column by name, or an error naming `key` and the columns there are.
    pub(super) fn column_of(&self, rec: &Recorder, key: &str, col: &str) -> Result<Vec<f64>> {
        rec.column(col).ok_or_else(|| {
            self.err(
                key,
                format!(
                    "no column `{col}` (the probes give: {})",
                    rec.columns.join(", ")
                ),
            )
        })
    }

    /// The `[statistics]` figures of a recorded run: (column, figures), the columns first, then
    /// the magnitudes.
    pub fn statistics(&self, rec: &Recorder) -> Result<Vec<(String, Statistic)>> {
        let Some(c) = &self.spec.statistics else {
            return Ok(Vec::new());
        };
        let t = rec.column("t_s").unwrap_or_default();
        let first = t
            .iter()
            .position(|&v| v >= c.from_s - 1e-12)
            .unwrap_or(t.len());
        if t.len() < first + 2 {
            return Err(self.err(
                "statistics.from_s",
                format!(
                    "{} s leaves fewer than two rows of the run ({} rows)",
                    c.from_s,
                    t.len()
                ),
            ));
        }
        let dt = t[first + 1] - t[first];
        if let Some(f) = c.above_hz {
            if !(f > 0.0 && f < 0.5 / dt) {
                return Err(self.err(
                    "statistics.above_hz",
                    format!(
                        "{f} Hz must be positive and below the Nyquist frequency {} Hz",
                        0.5 / dt
                    ),
                ));
            }
        }
        // The high-passed part: the line through the end samples removed first (a continuous
        // periodic extension for the FFT), then the ends trimmed by 0.25 s where the ideal
        // filter still rings.
        let trim = ((0.25 / dt) as usize).min((t.len() - first) / 10);
        let high = |w: &[f64]| {
            c.above_hz.map(|f| {
                let n = w.len();
                let (a, b) = (w[0], w[n - 1]);
                let line: Vec<f64> = (0..n)
                    .map(|k| w[k] - a - (b - a) * k as f64 / (n - 1).max(1) as f64)
                    .collect();
                let h = band_pass(&line, 1.0 / dt, f, f64::INFINITY);
                h[trim..n - trim].to_vec()
            })
        };
        let mut out = Vec::new();
        for (i, col) in c.columns.iter().enumerate() {
            let x = self.column_of(rec, &format!("statistics.columns[{i}]"), col)?;
            let w = &x[first..];
            let mut st = deviation_stats(w);
            st.dominant_hz = dominant_hz(w, dt);
            if let Some(h) = high(w) {
                let cs = column_stats(&h);
                st.rms_above = Some(cs.rms);
                st.max_above = Some(cs.max_abs);
            }
            out.push((col.clone(), st));
        }
        for (i, name) in c.magnitudes.iter().enumerate() {
            let key = format!("statistics.magnitudes[{i}]");
            let prefix = format!("{name}_x_");
            let unit = rec
                .columns
                .iter()
                .find_map(|c| c.strip_prefix(&prefix))
                .ok_or_else(|| {
                    self.err(
                        &key,
                        format!("no column `{name}_x_<unit>` (a vector probe's)"),
                    )
                })?
                .to_string();
            let mut comps = Vec::new();
            let mut highs = Vec::new();
            for ax in ["x", "y", "z"] {
                let x = self.column_of(rec, &key, &format!("{name}_{ax}_{unit}"))?;
                let w = &x[first..];
                let m = column_stats(w).mean;
                highs.extend(high(w));
                comps.push(w.iter().map(|v| v - m).collect::<Vec<f64>>());
            }
            let length = |c: &[Vec<f64>]| -> Vec<f64> {
                (0..c[0].len())
                    .map(|k| (c[0][k].powi(2) + c[1][k].powi(2) + c[2][k].powi(2)).sqrt())
                    .collect()
            };
            // The magnitude of the deviation vector: its r.m.s. is √(Σ rms²), its max the
            // largest length; `mean` is that of the magnitude.
            let mag = column_stats(&length(&comps));
            let above = (highs.len() == 3).then(|| column_stats(&length(&highs)));
            let st = Statistic {
                rms: mag.rms,
                max: mag.max_abs,
                mean: mag.mean,
                dominant_hz: 0.0,
                rms_above: above.as_ref().map(|h| h.rms),
                max_above: above.as_ref().map(|h| h.max_abs),
            };
            out.push((format!("{name}_{unit}"), st));
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deviations_give_rms_and_max() {
        // A sine of amplitude 2 about 5, sampled over whole periods: r.m.s. √2, max 2, mean 5.
        let x: Vec<f64> = (0..400)
            .map(|i| 5.0 + 2.0 * (std::f64::consts::TAU * i as f64 / 100.0).sin())
            .collect();
        let s = deviation_stats(&x);
        assert!((s.rms - 2f64.sqrt()).abs() < 1e-12);
        assert!((s.max - 2.0).abs() < 1e-12);
        assert!((s.mean - 5.0).abs() < 1e-12);
    }
}
