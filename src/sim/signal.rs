//! Time signals for prescribed motions and loads.

use crate::error::{Error, Result};
use serde::Deserialize;

/// A scalar function of time, declared in a scene file.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Signal {
    /// A constant `value`.
    Constant {
        /// The value.
        value: f64,
    },
    /// `offset + amplitude · sin(2π f t + phase)`.
    Sine {
        /// Amplitude (unit of the driven quantity).
        amplitude: f64,
        /// Frequency, Hz.
        frequency_hz: f64,
        /// Phase, degrees.
        #[serde(default)]
        phase_deg: f64,
        /// Offset.
        #[serde(default)]
        offset: f64,
    },
    /// `before` until `time_s`, then `value`, with a half-cosine blend over `rise_s`.
    Step {
        /// Switch time, s.
        time_s: f64,
        /// Value after the step.
        value: f64,
        /// Value before the step.
        #[serde(default)]
        before: f64,
        /// Blend duration, s (0 = sharp).
        #[serde(default)]
        rise_s: f64,
    },
    /// `rate · (t − start_s)` after `start_s`, 0 before.
    Ramp {
        /// Slope per second.
        rate: f64,
        /// Start time, s.
        #[serde(default)]
        start_s: f64,
    },
    /// A sine sweep `amplitude · w(τ) · sin φ(τ)`, τ = t − `start_s`, over 0 ≤ τ ≤ `duration_s`
    /// (0 outside), whose instantaneous frequency φ'/2π runs from `from_hz` to `to_hz`:
    /// linearly, f = f₀ + (f₁ − f₀) τ/T, φ = 2π (f₀ τ + (f₁ − f₀) τ²/2T), or logarithmically
    /// (`sweep = "log"`, the default: equal time per octave), f = f₀ (f₁/f₀)^(τ/T),
    /// φ = 2π f₀ (e^{kτ} − 1)/k with k = ln(f₁/f₀)/T. w is a half-cosine fade over `fade_s` at
    /// both ends (1 in between). The excitation of frequency-response runs (`[frf]`).
    Chirp {
        /// Amplitude (unit of the driven quantity).
        amplitude: f64,
        /// Start frequency, Hz (> 0).
        from_hz: f64,
        /// End frequency, Hz (> 0).
        to_hz: f64,
        /// Sweep start, s.
        #[serde(default)]
        start_s: f64,
        /// Sweep duration T, s (> 0).
        duration_s: f64,
        /// `log` (default) or `linear`.
        #[serde(default)]
        sweep: Sweep,
        /// Fade-in and fade-out duration, s (≥ 0, at most T/2).
        #[serde(default)]
        fade_s: f64,
    },
    /// Band-limited random noise of r.m.s. `rms`, starting at `start_s` (0 before): a
    /// random-phase multisine, `rms` √(2/N) Σ sin(2π k Δf τ + φ_k) over the N multiples of
    /// Δf = `resolution_hz` in [`from_hz`, `to_hz`], τ = t − `start_s`, the phases φ_k uniform
    /// from `seed` (deterministic). Flat in its band, nothing outside it, periodic in 1/Δf
    /// (over one period its r.m.s. is `rms` exactly).
    Random {
        /// R.m.s. value (unit of the driven quantity).
        rms: f64,
        /// Lowest frequency, Hz (> 0).
        from_hz: f64,
        /// Highest frequency, Hz.
        to_hz: f64,
        /// Frequency spacing Δf, Hz (default 0.01: a 100 s period).
        #[serde(default = "default_resolution")]
        resolution_hz: f64,
        /// Seed of the phases.
        #[serde(default)]
        seed: u64,
        /// Start, s.
        #[serde(default)]
        start_s: f64,
    },
    /// Linear interpolation in a table of (time s, value) points, held at the ends.
    Table {
        /// Points `[[t, v], ...]` with increasing t.
        points: Vec<[f64; 2]>,
    },
    /// The height of the scene's `[road]` under a point travelling along x at `speed_m_s` from
    /// `x0_m` (at t = 0), `offset_m` behind it, at lateral position `y_m`: a road-following
    /// joint (the quarter car's road slide), m.
    Road {
        /// Travel speed, m/s.
        speed_m_s: f64,
        /// Position at t = 0, m.
        #[serde(default)]
        x0_m: f64,
        /// Distance behind the travelling point, m (wheelbase delays).
        #[serde(default)]
        offset_m: f64,
        /// Lateral position on the road, m (+y left).
        #[serde(default)]
        y_m: f64,
        /// The surface once attached ([`Signal::attach_road`]).
        #[serde(skip)]
        surface: SurfaceCell,
    },
    /// A column of a CSV file (relative to the scene file) against its time column, linearly
    /// interpolated and held at the ends: `{ type = "csv", file = "...", column = "..." }`.
    Csv {
        /// The file.
        file: std::path::PathBuf,
        /// The value column.
        column: String,
        /// The time column, s (default `t_s`).
        #[serde(default = "default_time_column")]
        time_column: String,
        /// The (t, value) points once read ([`Signal::resolve`]).
        #[serde(skip)]
        points: std::sync::Arc<Vec<[f64; 2]>>,
    },
}

/// How a [`Signal::Chirp`] runs through its band.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum Sweep {
    /// Equal time per octave: f = f₀ (f₁/f₀)^(τ/T).
    #[default]
    Log,
    /// Equal time per hertz: f = f₀ + (f₁ − f₀) τ/T.
    Linear,
}

/// The phase φ(τ) of a chirp, rad.
fn default_resolution() -> f64 {
    0.01
}

/// The multiples k of `df` in [`f0`, `f1`] (a `Random` signal's components).
fn random_components(f0: f64, f1: f64, df: f64) -> std::ops::RangeInclusive<u64> {
    let lo = (f0 / df - 1e-9).ceil().max(1.0) as u64;
    let hi = (f1 / df + 1e-9).floor() as u64;
    lo..=hi
}

/// The phase of component `k` for `seed`: splitmix64 of the pair, uniform in [0, 2π).
fn random_phase(seed: u64, k: u64) -> f64 {
    let mut z = seed ^ k.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    std::f64::consts::TAU * ((z >> 11) as f64 / (1u64 << 53) as f64)
}

fn chirp_phase(f0: f64, f1: f64, t_total: f64, sweep: Sweep, tau: f64) -> f64 {
    use std::f64::consts::TAU;
    match sweep {
        Sweep::Linear => {
            let rate = (f1 - f0) / t_total;
            TAU * (f0 * tau + 0.5 * rate * tau * tau)
        }
        Sweep::Log => {
            let k = (f1 / f0).ln() / t_total;
            if k.abs() < 1e-12 {
                TAU * f0 * tau
            } else {
                TAU * f0 * (k * tau).exp_m1() / k
            }
        }
    }
}

/// The scene's road surface as a signal holds it (compares equal always; not serialised).
#[derive(Clone, Default)]
pub struct SurfaceCell(pub Option<std::sync::Arc<dyn crate::road::Surface>>);

impl std::fmt::Debug for SurfaceCell {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", if self.0.is_some() { "road" } else { "no road" })
    }
}

impl PartialEq for SurfaceCell {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

fn default_time_column() -> String {
    "t_s".into()
}

fn interpolate(points: &[[f64; 2]], t: f64) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    if t <= points[0][0] {
        return points[0][1];
    }
    let i = points.partition_point(|p| p[0] < t);
    if i >= points.len() {
        return points[points.len() - 1][1];
    }
    let (a, b) = (points[i - 1], points[i]);
    a[1] + (t - a[0]) / (b[0] - a[0]) * (b[1] - a[1])
}

impl Signal {
    /// The value at time `t` (s).
    pub fn value(&self, t: f64) -> f64 {
        match self {
            Signal::Constant { value } => *value,
            Signal::Sine {
                amplitude,
                frequency_hz,
                phase_deg,
                offset,
            } => {
                offset
                    + amplitude
                        * (std::f64::consts::TAU * frequency_hz * t + phase_deg.to_radians()).sin()
            }
            Signal::Step {
                time_s,
                value,
                before,
                rise_s,
            } => {
                if t <= *time_s {
                    *before
                } else if *rise_s > 0.0 && t < time_s + rise_s {
                    let s = (t - time_s) / rise_s;
                    before + (value - before) * 0.5 * (1.0 - (std::f64::consts::PI * s).cos())
                } else {
                    *value
                }
            }
            Signal::Ramp { rate, start_s } => {
                if t > *start_s {
                    rate * (t - start_s)
                } else {
                    0.0
                }
            }
            Signal::Chirp {
                amplitude,
                from_hz,
                to_hz,
                start_s,
                duration_s,
                sweep,
                fade_s,
            } => {
                let tau = t - start_s;
                if !(0.0..=*duration_s).contains(&tau) {
                    return 0.0;
                }
                let phase = chirp_phase(*from_hz, *to_hz, *duration_s, *sweep, tau);
                let edge = tau.min(duration_s - tau);
                let w = if *fade_s > 0.0 && edge < *fade_s {
                    0.5 * (1.0 - (std::f64::consts::PI * edge / fade_s).cos())
                } else {
                    1.0
                };
                amplitude * w * phase.sin()
            }
            Signal::Random {
                rms,
                from_hz,
                to_hz,
                resolution_hz,
                seed,
                start_s,
            } => {
                let tau = t - start_s;
                if tau < 0.0 {
                    return 0.0;
                }
                let ks = random_components(*from_hz, *to_hz, *resolution_hz);
                let n = ks.clone().count() as f64;
                let w = std::f64::consts::TAU * resolution_hz * tau;
                let sum: f64 = ks
                    .map(|k| (w * k as f64 + random_phase(*seed, k)).sin())
                    .sum();
                rms * (2.0 / n).sqrt() * sum
            }
            Signal::Table { points } => interpolate(points, t),
            Signal::Csv { points, .. } => interpolate(points, t),
            Signal::Road {
                speed_m_s,
                x0_m,
                offset_m,
                y_m,
                surface,
            } => surface
                .0
                .as_ref()
                .map(|s| s.height(x0_m + speed_m_s * t - offset_m, *y_m))
                .unwrap_or(0.0),
        }
    }

    /// Gives a road signal its surface (other signals are returned unchanged).
    pub fn attach_road(&self, road: &std::sync::Arc<dyn crate::road::Surface>) -> Signal {
        match self {
            Signal::Road {
                speed_m_s,
                x0_m,
                offset_m,
                y_m,
                ..
            } => Signal::Road {
                speed_m_s: *speed_m_s,
                x0_m: *x0_m,
                offset_m: *offset_m,
                y_m: *y_m,
                surface: SurfaceCell(Some(road.clone())),
            },
            other => other.clone(),
        }
    }

    /// Reads the data of a CSV signal (paths relative to `dir`); other signals are returned
    /// unchanged.
    pub fn resolve(&self, dir: &std::path::Path) -> Result<Signal> {
        let Signal::Csv {
            file,
            column,
            time_column,
            ..
        } = self
        else {
            return Ok(self.clone());
        };
        let table = crate::table::Table::read(&dir.join(file))?;
        let t = table.column(time_column)?;
        let v = table.column(column)?;
        let points: Vec<[f64; 2]> = t.iter().zip(v).map(|(t, v)| [*t, *v]).collect();
        let s = Signal::Csv {
            file: file.clone(),
            column: column.clone(),
            time_column: time_column.clone(),
            points: std::sync::Arc::new(points),
        };
        s.check().map_err(|e| e.context(table.file.clone()))?;
        Ok(s)
    }

    /// Checks parameters; returns a message naming the bad value.
    pub fn check(&self) -> Result<()> {
        let finite = |name: &str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(Error::Input(format!("{name} = {v} is not finite")))
            }
        };
        match self {
            Signal::Constant { value } => finite("value", *value),
            Signal::Sine {
                amplitude,
                frequency_hz,
                phase_deg,
                offset,
            } => {
                finite("amplitude", *amplitude)?;
                finite("phase_deg", *phase_deg)?;
                finite("offset", *offset)?;
                if !(*frequency_hz >= 0.0 && frequency_hz.is_finite()) {
                    return Err(Error::Input(format!(
                        "frequency_hz = {frequency_hz} must be ≥ 0"
                    )));
                }
                Ok(())
            }
            Signal::Step {
                time_s,
                value,
                before,
                rise_s,
            } => {
                finite("time_s", *time_s)?;
                finite("value", *value)?;
                finite("before", *before)?;
                if !(*rise_s >= 0.0) {
                    return Err(Error::Input(format!("rise_s = {rise_s} must be ≥ 0")));
                }
                Ok(())
            }
            Signal::Ramp { rate, start_s } => {
                finite("rate", *rate)?;
                finite("start_s", *start_s)
            }
            Signal::Random {
                rms,
                from_hz,
                to_hz,
                resolution_hz,
                start_s,
                ..
            } => {
                finite("start_s", *start_s)?;
                if !(*rms >= 0.0 && rms.is_finite()) {
                    return Err(Error::Input(format!("rms = {rms} must be ≥ 0")));
                }
                if !(*resolution_hz > 0.0 && resolution_hz.is_finite()) {
                    return Err(Error::Input(format!(
                        "resolution_hz = {resolution_hz} must be > 0"
                    )));
                }
                if !(*from_hz > 0.0 && to_hz.is_finite() && to_hz >= from_hz) {
                    return Err(Error::Input(format!(
                        "from_hz = {from_hz}, to_hz = {to_hz}: need 0 < from_hz ≤ to_hz"
                    )));
                }
                let n = random_components(*from_hz, *to_hz, *resolution_hz).count();
                if n == 0 || n > 20_000 {
                    return Err(Error::Input(format!(
                        "from_hz = {from_hz} to to_hz = {to_hz} at resolution_hz = \
                         {resolution_hz} holds {n} components (1 to 20000)"
                    )));
                }
                Ok(())
            }
            Signal::Chirp {
                amplitude,
                from_hz,
                to_hz,
                start_s,
                duration_s,
                fade_s,
                ..
            } => {
                finite("amplitude", *amplitude)?;
                finite("start_s", *start_s)?;
                for (n, v) in [
                    ("from_hz", from_hz),
                    ("to_hz", to_hz),
                    ("duration_s", duration_s),
                ] {
                    if !(*v > 0.0 && v.is_finite()) {
                        return Err(Error::Input(format!("{n} = {v} must be positive")));
                    }
                }
                if !(*fade_s >= 0.0 && *fade_s <= 0.5 * duration_s) {
                    return Err(Error::Input(format!(
                        "fade_s = {fade_s} must lie in [0, duration_s/2 = {}]",
                        0.5 * duration_s
                    )));
                }
                Ok(())
            }
            Signal::Csv { points, file, .. } if points.is_empty() => Err(Error::Input(format!(
                "{}: the CSV signal holds no rows (or was not read)",
                file.display()
            ))),
            Signal::Road {
                speed_m_s,
                x0_m,
                offset_m,
                y_m,
                surface,
            } => {
                for (n, v) in [
                    ("speed_m_s", speed_m_s),
                    ("x0_m", x0_m),
                    ("offset_m", offset_m),
                    ("y_m", y_m),
                ] {
                    finite(n, *v)?;
                }
                if surface.0.is_none() {
                    return Err(Error::Input(
                        "a road signal needs the scene's [road] section".into(),
                    ));
                }
                Ok(())
            }
            Signal::Table { points } => check_points(points),
            Signal::Csv { points, .. } => check_points(points),
        }
    }
}

fn check_points(points: &[[f64; 2]]) -> Result<()> {
    let finite = |name: &str, v: f64| {
        if v.is_finite() {
            Ok(())
        } else {
            Err(Error::Input(format!("{name} = {v} is not finite")))
        }
    };
    if points.is_empty() {
        return Err(Error::Input("points is empty".into()));
    }
    for (i, p) in points.iter().enumerate() {
        finite(&format!("points[{i}]"), p[0])?;
        finite(&format!("points[{i}]"), p[1])?;
        if i > 0 && p[0] <= points[i - 1][0] {
            return Err(Error::Input(format!(
                "points[{i}]: time {} is not after {}",
                p[0],
                points[i - 1][0]
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    /// Band-limited random noise against its definition: over one period (1/Δf = 20 s) its
    /// r.m.s. is `rms` (to rounding), a DFT bin in its band holds the component amplitude
    /// rms √(2/N) and bins outside the band nothing; deterministic for a seed, another seed
    /// another signal; 0 before its start; bad parameters name themselves.
    #[test]
    fn random_noise_is_flat_in_its_band_and_nothing_outside() {
        let random = |seed: u64, from_hz: f64, to_hz: f64| Signal::Random {
            rms: 2.0,
            from_hz,
            to_hz,
            resolution_hz: 0.05,
            seed,
            start_s: 1.0,
        };
        let s = random(7, 0.1, 2.0);
        s.check().unwrap();
        let (dt, n) = (1e-3, 20_000);
        let x: Vec<f64> = (0..n).map(|i| s.value(1.0 + i as f64 * dt)).collect();
        let rms = (x.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
        assert!((rms / 2.0 - 1.0).abs() < 1e-9, "{rms}");
        let bin = |f: f64| {
            let (mut c, mut d) = (0.0, 0.0);
            for (i, v) in x.iter().enumerate() {
                let a = std::f64::consts::TAU * f * i as f64 * dt;
                c += v * a.cos();
                d += v * a.sin();
            }
            2.0 * (c * c + d * d).sqrt() / n as f64
        };
        let amp = 2.0 * (2.0 / 39.0f64).sqrt();
        for f in [0.1, 1.0, 2.0] {
            assert!((bin(f) / amp - 1.0).abs() < 1e-9, "{f}: {}", bin(f));
        }
        for f in [0.05, 2.05, 5.0] {
            assert!(bin(f) < 1e-9 * amp, "{f}: {}", bin(f));
        }
        let other = random(8, 0.1, 2.0);
        assert_eq!(s.value(3.3), s.clone().value(3.3));
        assert!((s.value(3.3) - other.value(3.3)).abs() > 1e-6);
        assert_eq!(s.value(0.5), 0.0);
        let bad = random(0, 2.0, 1.0);
        assert!(bad.check().unwrap_err().to_string().contains("from_hz = 2"));
    }

    use super::*;

    /// A chirp's zero crossings over its sweep count 2 ∫ f dτ: (f₀ + f₁) T for the linear
    /// sweep, 2 (f₁ − f₀)/k for the logarithmic one (closed forms of the phase).
    #[test]
    fn chirp_crosses_zero_as_its_frequency_integral() {
        for (sweep, expected) in [
            (Sweep::Linear, (1.0 + 9.0) * 10.0),
            (Sweep::Log, 2.0 * (9.0 - 1.0) / (9.0f64.ln() / 10.0)),
        ] {
            let s = Signal::Chirp {
                amplitude: 1.0,
                from_hz: 1.0,
                to_hz: 9.0,
                start_s: 2.0,
                duration_s: 10.0,
                sweep,
                fade_s: 0.0,
            };
            s.check().unwrap();
            let dt = 1e-5;
            let mut crossings = 0;
            let mut prev = s.value(2.0 + 0.5 * dt);
            let mut t = 2.0 + 1.5 * dt;
            while t < 12.0 {
                let v = s.value(t);
                if (v > 0.0) != (prev > 0.0) {
                    crossings += 1;
                }
                prev = v;
                t += dt;
            }
            assert!(
                (crossings as f64 - expected).abs() <= 1.0,
                "{sweep:?}: {crossings} crossings, expected {expected:.2}"
            );
            assert_eq!(s.value(1.9), 0.0);
            assert_eq!(s.value(12.1), 0.0);
        }
        let faded = Signal::Chirp {
            amplitude: 2.0,
            from_hz: 1.0,
            to_hz: 1.0,
            start_s: 0.0,
            duration_s: 4.0,
            sweep: Sweep::Log,
            fade_s: 1.0,
        };
        // f₀ = f₁ = 1 Hz: at τ = 0.25 s sin φ = 1 and the fade is w = ½ (1 − cos(π · 0.25 / 1)).
        let w = 0.5 * (1.0 - (std::f64::consts::PI * 0.25).cos());
        assert!((faded.value(0.25) - 2.0 * w).abs() < 1e-12);
        assert!((faded.value(2.25) - 2.0).abs() < 1e-12);
        assert!(Signal::Chirp {
            amplitude: 1.0,
            from_hz: 0.0,
            to_hz: 1.0,
            start_s: 0.0,
            duration_s: 1.0,
            sweep: Sweep::Linear,
            fade_s: 0.0
        }
        .check()
        .is_err());
    }

    #[test]
    fn values() {
        let s = Signal::Sine {
            amplitude: 2.0,
            frequency_hz: 1.0,
            phase_deg: 90.0,
            offset: 1.0,
        };
        assert!((s.value(0.0) - 3.0).abs() < 1e-12);
        let t = Signal::Table {
            points: vec![[0.0, 0.0], [1.0, 2.0]],
        };
        assert_eq!(t.value(0.25), 0.5);
        assert_eq!(t.value(5.0), 2.0);
        let st = Signal::Step {
            time_s: 1.0,
            value: 1.0,
            before: 0.0,
            rise_s: 0.2,
        };
        assert_eq!(st.value(0.9), 0.0);
        assert!((st.value(1.1) - 0.5).abs() < 1e-12);
        assert_eq!(st.value(1.3), 1.0);
        assert!(Signal::Table {
            points: vec![[1.0, 0.0], [0.5, 1.0]]
        }
        .check()
        .is_err());
    }
}
