//! The road as a surface z(x, y) in world axes, which the tyres sample every step: flat, or a
//! [`Profile`] of one or two wheel tracks laid along the world x axis (linear in x between the
//! samples, linear in y between the left and the right track, held beyond them).

use super::Profile;

/// A road surface: height (m) and slopes at a world point (x, y).
pub trait Surface: Send + Sync + std::fmt::Debug {
    /// Height z at (x, y), m.
    fn height(&self, x: f64, y: f64) -> f64;
    /// Height and slopes (z, ∂z/∂x, ∂z/∂y) at (x, y).
    fn height_slope(&self, x: f64, y: f64) -> (f64, f64, f64);
    /// Heights along a line: `out[k]` = the height at (px + s hx, py + s hy) with
    /// s = (k − `centre`) · `step` (what the tandem cams sample every step; `centre` may lie
    /// outside the slice). The default calls
    /// [`Surface::height`] at each point; surfaces may walk the line faster, with the same values.
    fn heights_along(
        &self,
        (px, py): (f64, f64),
        (hx, hy): (f64, f64),
        centre: isize,
        step: f64,
        out: &mut [f64],
    ) {
        for (k, z) in out.iter_mut().enumerate() {
            let s = (k as f64 - centre as f64) * step;
            *z = self.height(px + s * hx, py + s * hy);
        }
    }
    /// An upper bound (m) of the height on the line (px + s hx, py + s hy), `s0` ≤ s ≤ `s1`:
    /// what lets the tandem cams skip the part of their contour that cannot reach the road
    /// (their ends stand up to a cam height above it). The default, +∞, bounds nothing.
    fn max_height_along(&self, _p: (f64, f64), _h: (f64, f64), _s0: f64, _s1: f64) -> f64 {
        f64::INFINITY
    }
}

/// Slack added to an upper bound of the height (m): it covers the rounding of the
/// interpolation (a fraction may round to just above 1), far below any road feature.
const BOUND_SLACK_M: f64 = 1e-9;

/// A flat road at height `z`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flat {
    /// Height, m.
    pub z: f64,
}

impl Surface for Flat {
    fn height(&self, _x: f64, _y: f64) -> f64 {
        self.z
    }
    fn height_slope(&self, _x: f64, _y: f64) -> (f64, f64, f64) {
        (self.z, 0.0, 0.0)
    }
    fn max_height_along(&self, _p: (f64, f64), _h: (f64, f64), _s0: f64, _s1: f64) -> f64 {
        self.z
    }
}

/// A profile laid along the world x axis: profile distance s = x − `x0`, the left track at
/// y = `y_left`, the right one at y = `y_right` (a one-track profile is the same on both).
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileSurface {
    profile: Profile,
    x0: f64,
    y_left: f64,
    y_right: f64,
    /// 1/dx for uniformly sampled profiles (direct indexing), else 0.
    inv_dx: f64,
    /// 1/(x[i+1] − x[i]) of each segment: the fraction along a segment is a product (the
    /// tandem cams interpolate hundreds of times a step; a division costs several products).
    inv_len: Vec<f64>,
    /// 1/(y_left − y_right).
    inv_width: f64,
}

impl ProfileSurface {
    /// The profile with its start at world x = `x0` and its tracks at `y_left` > `y_right`.
    pub fn new(profile: Profile, x0: f64, y_left: f64, y_right: f64) -> Self {
        let inv_dx = profile.uniform_dx().map(|d| 1.0 / d).unwrap_or(0.0);
        let inv_len = profile.x.windows(2).map(|w| 1.0 / (w[1] - w[0])).collect();
        ProfileSurface {
            profile,
            x0,
            y_left,
            y_right,
            inv_dx,
            inv_len,
            inv_width: 1.0 / (y_left - y_right),
        }
    }

    /// The profile.
    pub fn profile(&self) -> &Profile {
        &self.profile
    }

    /// World x at which the profile starts and ends.
    pub fn x_range(&self) -> (f64, f64) {
        let x = &self.profile.x;
        match (x.first(), x.last()) {
            (Some(a), Some(b)) => (self.x0 + a, self.x0 + b),
            _ => (self.x0, self.x0),
        }
    }

    /// Segment index and fraction at profile distance s (held at the ends: fraction 0 or 1).
    fn locate(&self, s: f64) -> (usize, f64, bool) {
        let x = &self.profile.x;
        let n = x.len();
        if n < 2 || !(s > x[0]) {
            return (0, 0.0, false);
        }
        if s >= x[n - 1] {
            return (n - 2, 1.0, false);
        }
        let i = if self.inv_dx > 0.0 {
            (((s - x[0]) * self.inv_dx) as usize).min(n - 2)
        } else {
            x.partition_point(|&xi| xi <= s) - 1
        };
        // Guard rounding at sample boundaries of the direct index.
        let i = if s < x[i] { i.saturating_sub(1) } else { i };
        let i = if i + 1 < n - 1 && s >= x[i + 1] {
            i + 1
        } else {
            i
        };
        (i, (s - x[i]) * self.inv_len[i], true)
    }

    fn track(&self, k: usize, i: usize, f: f64, inside: bool) -> (f64, f64) {
        let z = &self.profile.tracks[k.min(self.profile.tracks.len() - 1)];
        if z.len() < 2 {
            return (z.first().copied().unwrap_or(0.0), 0.0);
        }
        let (z0, z1) = (z[i], z[i + 1]);
        let slope = if inside {
            (z1 - z0) * self.inv_len[i]
        } else {
            0.0
        };
        (z0 + f * (z1 - z0), slope)
    }
}

impl ProfileSurface {
    /// The height in segment `i` at fraction `f` and lateral position `y`.
    #[inline(always)]
    fn height_at(&self, i: usize, f: f64, y: f64) -> f64 {
        let tracks = &self.profile.tracks;
        let at = |z: &[f64]| match z.len() {
            0 => 0.0,
            1 => z[0],
            _ => z[i] + f * (z[i + 1] - z[i]),
        };
        let zl = at(&tracks[0]);
        if tracks.len() == 1 {
            return zl;
        }
        let zr = at(&tracks[1]);
        let u = (y - self.y_right) * self.inv_width;
        if u <= 0.0 {
            zr
        } else if u >= 1.0 {
            zl
        } else {
            zr + u * (zl - zr)
        }
    }
}

impl Surface for ProfileSurface {
    fn height(&self, x: f64, y: f64) -> f64 {
        // height_slope without the slopes: the tandem cams sample heights only, tens of
        // times per tyre and step.
        if self.profile.tracks.is_empty() || self.profile.x.is_empty() {
            return 0.0;
        }
        let (i, f, _) = self.locate(x - self.x0);
        self.height_at(i, f, y)
    }

    fn heights_along(
        &self,
        (px, py): (f64, f64),
        (hx, hy): (f64, f64),
        centre: isize,
        step: f64,
        out: &mut [f64],
    ) {
        let x = &self.profile.x;
        let n = x.len();
        let tracks = &self.profile.tracks;
        let d_at = |k: usize| (px + (k as f64 - centre as f64) * step * hx) - self.x0;
        let (d_0, d_end) = (d_at(0), d_at(out.len().saturating_sub(1)));
        // Short or odd profiles (more than two tracks or tracks of another length are not
        // built by the profile readers), and lines that leave the profile, sample by `height`.
        let regular =
            n >= 3 && (1..=2).contains(&tracks.len()) && tracks.iter().all(|t| t.len() == n);
        if !(regular && d_0.min(d_end) > x[0] && d_0.max(d_end) < x[n - 1]) {
            for (k, z) in out.iter_mut().enumerate() {
                let s = (k as f64 - centre as f64) * step;
                *z = self.height(px + s * hx, py + s * hy);
            }
            return;
        }
        // The whole line inside the profile (the tyres' every step): the samples' distances are
        // monotone in k, so every one lies inside, and the segment i walked from the last one
        // keeps x[i] ≤ d < x[i + 1] without range checks: the segment and the arithmetic of
        // `height`, hence its values, without locating every sample.
        let (mut i, _, _) = self.locate(d_0);
        for (k, z) in out.iter_mut().enumerate() {
            let s = (k as f64 - centre as f64) * step;
            let (xw, yw) = (px + s * hx, py + s * hy);
            let d = xw - self.x0;
            while d >= x[i + 1] {
                i += 1;
            }
            while d < x[i] {
                i -= 1;
            }
            *z = self.height_at(i, (d - x[i]) * self.inv_len[i], yw);
        }
    }

    fn max_height_along(&self, (px, _): (f64, f64), (hx, _): (f64, f64), s0: f64, s1: f64) -> f64 {
        // The heights interpolate the samples linearly in x and between the tracks in y (and
        // hold them beyond the ends), so none exceeds the highest sample of the segments the
        // line's x range touches, on either track.
        let tracks = &self.profile.tracks;
        let n = self.profile.x.len();
        if tracks.is_empty() || n == 0 {
            return 0.0;
        }
        let (d0, d1) = (px + s0 * hx - self.x0, px + s1 * hx - self.x0);
        if !(d0.is_finite() && d1.is_finite()) {
            return f64::INFINITY;
        }
        let (i0, _, _) = self.locate(d0.min(d1));
        let (i1, _, _) = self.locate(d0.max(d1));
        let top = tracks
            .iter()
            .filter_map(|z| z.get(i0.min(z.len())..(i1 + 2).min(z.len())))
            .flatten()
            .fold(f64::NEG_INFINITY, |a, &b| a.max(b));
        top + BOUND_SLACK_M * (1.0 + top.abs())
    }

    fn height_slope(&self, x: f64, y: f64) -> (f64, f64, f64) {
        if self.profile.tracks.is_empty() || self.profile.x.is_empty() {
            return (0.0, 0.0, 0.0);
        }
        let (i, f, inside) = self.locate(x - self.x0);
        let (zl, sl) = self.track(0, i, f, inside);
        if self.profile.tracks.len() == 1 {
            return (zl, sl, 0.0);
        }
        let (zr, sr) = self.track(1, i, f, inside);
        let u = (y - self.y_right) * self.inv_width;
        if u <= 0.0 {
            (zr, sr, 0.0)
        } else if u >= 1.0 {
            (zl, sl, 0.0)
        } else {
            (
                zr + u * (zl - zr),
                sr + u * (sl - sr),
                (zl - zr) * self.inv_width,
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_tracks_interpolate_in_x_and_y_and_hold_beyond() {
        let p = Profile {
            x: vec![0.0, 1.0, 2.0],
            tracks: vec![vec![0.0, 0.1, 0.1], vec![0.0, 0.0, 0.2]],
        };
        let s = ProfileSurface::new(p, 10.0, 1.0, -1.0);
        // Half way along the first segment, on the centre line: mean of 0.05 and 0.
        let (z, dx, dy) = s.height_slope(10.5, 0.0);
        assert!((z - 0.025).abs() < 1e-15 && (dx - 0.05).abs() < 1e-15);
        assert!((dy - 0.025).abs() < 1e-15);
        assert!((s.height(11.5, 1.0) - 0.1).abs() < 1e-15);
        assert!((s.height(11.5, -3.0) - 0.1).abs() < 1e-15);
        // Held before the start and after the end, with zero slope.
        assert_eq!(s.height_slope(0.0, 2.0), (0.0, 0.0, 0.0));
        assert_eq!(s.height_slope(50.0, 1.0), (0.1, 0.0, 0.0));
        // Sample points exactly.
        for (x, zl) in [(10.0, 0.0), (11.0, 0.1), (12.0, 0.1)] {
            assert!((s.height(x, 1.0) - zl).abs() < 1e-15, "{x}");
        }
    }

    #[test]
    fn height_is_the_height_of_height_slope() {
        // The fast path gives bit for bit the same heights, inside, between the tracks, on
        // them, beyond them and beyond the ends, for one and for two tracks.
        let x: Vec<f64> = (0..200).map(|i| i as f64 * 0.05).collect();
        let zl: Vec<f64> = x.iter().map(|v| (3.0 * v).sin() * 0.01).collect();
        let zr: Vec<f64> = x.iter().map(|v| (2.0 * v).cos() * 0.01).collect();
        for tracks in [vec![zl.clone()], vec![zl, zr]] {
            let s = ProfileSurface::new(
                Profile {
                    x: x.clone(),
                    tracks,
                },
                -3.0,
                1.0,
                -1.0,
            );
            for k in 0..5000 {
                let px = -4.0 + k as f64 * 0.00291;
                let py = -1.5 + (k % 31) as f64 * 0.1;
                assert_eq!(s.height(px, py), s.height_slope(px, py).0, "{px} {py}");
            }
        }
    }

    #[test]
    fn the_bound_along_a_line_holds_every_height_on_it() {
        // max_height_along is the highest sample of the segments each line touches (the
        // bound's design), and bounds the height at 2000 points of each line, on both tracks,
        // between them, across the profile's ends.
        let x: Vec<f64> = (0..200).map(|i| i as f64 * 0.05).collect();
        let zl: Vec<f64> = x.iter().map(|v| (3.0 * v).sin() * 0.01).collect();
        let zr: Vec<f64> = x.iter().map(|v| (2.0 * v).cos() * 0.02).collect();
        // The bound it should be: the highest sample of either track over the segments from
        // the one holding the line's lowest x to the one after its highest (held at the ends).
        let expected = |d0: f64, d1: f64| {
            let seg = |d: f64| {
                x.iter()
                    .rposition(|&xi| xi <= d)
                    .unwrap_or(0)
                    .min(x.len() - 2)
            };
            let (i0, i1) = (seg(d0.min(d1)), seg(d0.max(d1)) + 1);
            (i0..=i1)
                .map(|i| zl[i].max(zr[i]))
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let s = ProfileSurface::new(
            Profile {
                x: x.clone(),
                tracks: vec![zl.clone(), zr.clone()],
            },
            -3.0,
            1.0,
            -1.0,
        );
        for (p, h, s0, s1) in [
            ((-3.2, 0.2), (1.0, 0.0), 0.0, 0.8),
            ((1.0, -0.5), (-0.6, 0.8), -0.3, 0.3),
            ((6.9, 1.2), (0.995, 0.0998), -5.0, 0.01),
            ((-5.0, 0.0), (1.0, 0.0), 0.0, 1.0),
            ((8.0, 0.0), (1.0, 0.0), -0.1, 5.0),
        ] {
            let bound = s.max_height_along(p, h, s0, s1);
            // x0 = −3 m
            let want = expected(p.0 + s0 * h.0 + 3.0, p.0 + s1 * h.0 + 3.0);
            // the highest sample of the touched segments, to the slack
            assert!((bound - want).abs() < 2e-9, "{p:?}: {bound} against {want}");
            let top = (0..=2000)
                .map(|k| {
                    let t = s0 + (s1 - s0) * k as f64 / 2000.0;
                    s.height(p.0 + t * h.0, p.1 + t * h.1)
                })
                .fold(f64::NEG_INFINITY, f64::max);
            assert!(bound >= top, "{p:?}: {bound} against {top}");
        }
        // Along a whole track the bound is its highest sample (with the slack).
        let b = s.max_height_along((-3.0, -1.0), (1.0, 0.0), 0.0, 9.95);
        assert!((b - 0.02).abs() < 1e-8, "{b}");
        assert_eq!(
            Flat { z: 0.3 }.max_height_along((0.0, 0.0), (1.0, 0.0), -1.0, 1.0),
            0.3
        );
    }

    #[test]
    fn heights_along_a_line_are_the_heights_at_its_points() {
        // The walked segment index gives bit for bit `height` at every sample: forwards,
        // backwards, across the tracks, over the ends, on a uniform and a non-uniform profile
        // of one and of two tracks.
        let uniform: Vec<f64> = (0..200).map(|i| i as f64 * 0.05).collect();
        let ragged: Vec<f64> = (0..200)
            .map(|i| i as f64 * 0.05 + 0.01 * (i % 3) as f64)
            .collect();
        for (x, two) in [(uniform.clone(), true), (ragged, true), (uniform, false)] {
            let zl: Vec<f64> = x.iter().map(|v| (3.0 * v).sin() * 0.01).collect();
            let zr: Vec<f64> = x.iter().map(|v| (2.0 * v).cos() * 0.01).collect();
            let tracks = if two { vec![zl, zr] } else { vec![zl] };
            let s = ProfileSurface::new(Profile { x, tracks }, -3.0, 1.0, -1.0);
            let mut out = vec![0.0; 131];
            for (p, h) in [
                ((-3.2, 0.2), (1.0, 0.0)),
                ((1.0, -0.5), (-0.6, 0.8)),
                ((6.9, 1.2), (0.995, 0.0998)),
                ((2.0, 0.0), (0.0, 1.0)),
            ] {
                s.heights_along(p, h, 65, 0.0123, &mut out);
                let mut tail = vec![0.0; 40];
                s.heights_along(p, h, -20, 0.0123, &mut tail);
                assert_eq!(
                    &tail[..],
                    &out[85..125],
                    "{p:?} {h:?}: a slice after its centre"
                );
                for (k, z) in out.iter().enumerate() {
                    let d = (k as f64 - 65.0) * 0.0123;
                    assert_eq!(
                        *z,
                        s.height(p.0 + d * h.0, p.1 + d * h.1),
                        "{p:?} {h:?} {k}"
                    );
                }
            }
        }
    }
}
