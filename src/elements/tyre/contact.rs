//! Where a tyre meets the road: the contact point, the road normal there and the radial
//! deflection, from the wheel centre, its spin axis and the road surface.
//!
//! Two contact models (`contact="point"` or `contact="tandem_cam"`, the default):
//! - **point follower**: the road plane passes through the surface point straight below the
//!   wheel centre, tilted by the surface's mean slope over the nominal contact length (a
//!   central difference over ±a; the tangent plane itself would stand almost vertical on a
//!   sharp step). Exact on smooth roads whose wavelengths are much longer than the contact
//!   patch; a 50 mm step then jumps the deflection by 50 mm at once.
//! - **tandem elliptical cams** (Schmeitz 2004, as in MF-Swift): two cams of the shape
//!   |ξ/a_e|^c + |ζ/b_e|^c = 1 (a_e = ELLIPS_LENGTH·R0, b_e = ELLIPS_HEIGHT·R0, c =
//!   ELLIPS_ORDER) roll over the road profile along the wheel heading, `l_s` = ELLIPS_SHIFT × the
//!   nominal contact length apart (2a, with a = √(R0 ρ0) at FNOMIN). Each cam rests on the
//!   highest road point it can touch; the mean of the two cam bottoms is the effective road
//!   height w and their difference over l_s the effective slope β. The tyre then meets the
//!   effective plane (w, β, the road's cross slope): the tyre envelops a short obstacle, its
//!   vertical force rises over the cams' length and the slope tilts the force, which gives the
//!   longitudinal force pulse of a real tyre on a bump. Defaults for files without a
//!   [CONTACT_PATCH]: 0.8, 1, 1, 1.8. The belt dynamics of MF-Swift (rigid ring) are not
//!   modelled: the response is the quasi-static enveloping one.

use crate::road::Surface;
use nalgebra::Vector3;

pub use crate::model::TyreContact as ContactModel;

/// The tandem cams' shape, sampled on a grid of step `delta` along the heading.
#[derive(Debug, Clone)]
pub struct Cams {
    /// Cam shape offsets (≤ 0) at ξ = j·delta, j = −half..=half: b_e((1 − |ξ/a_e|^c)^(1/c) − 1).
    offsets: Vec<f64>,
    /// `beyond[j]`: the highest offset at ±j steps or further from the centre (−∞ past the
    /// cam's end), what bounds the cam's reach.
    beyond: Vec<f64>,
    /// Grid step, m.
    delta: f64,
    /// Half the cam separation in steps (l_s = 2 m delta).
    m: usize,
    /// Samples on each side of a cam centre.
    half: usize,
    /// Scratch: road heights on the grid.
    z: Vec<f64>,
}

impl Cams {
    /// Cams with semi-axes `a_e`, `b_e`, order `c`, centres `l_s` apart, sampled at most
    /// `max_step` apart.
    pub fn new(a_e: f64, b_e: f64, c: f64, l_s: f64, max_step: f64) -> Cams {
        let m = ((0.5 * l_s) / max_step).ceil().max(1.0) as usize;
        let delta = 0.5 * l_s / m as f64;
        let half = (a_e / delta).floor() as usize;
        let offsets = (0..=2 * half)
            .map(|j| {
                let xi = (j as f64 - half as f64) * delta;
                let r = (xi / a_e).abs().min(1.0).powf(c);
                b_e * ((1.0 - r).max(0.0).powf(1.0 / c) - 1.0)
            })
            .collect::<Vec<f64>>();
        let mut beyond = vec![f64::NEG_INFINITY; half + 2];
        for j in (0..=half).rev() {
            beyond[j] = beyond[j + 1].max(offsets[half + j]).max(offsets[half - j]);
        }
        Cams {
            offsets,
            beyond,
            delta,
            m,
            half,
            z: vec![0.0; 2 * (half + m) + 1],
        }
    }

    /// The cam separation, m.
    pub fn separation(&self) -> f64 {
        2.0 * self.m as f64 * self.delta
    }

    /// (effective height w, slope tan β along `h`) of the road line through `p` along the
    /// horizontal unit vector `h`.
    ///
    /// Each cam's bottom is the highest of z_k + offset over its samples. The road under a
    /// cam's centre (offset 0) is a lower bound of it, and a point whose offset plus the
    /// road's upper bound over the window ([`Surface::max_height_along`]) stays below that
    /// cannot be the highest: only the cams' reach (±8 cm of the 1 m cams on a class-C road)
    /// is sampled. The skipped points cannot change the maximum, so the result is that of
    /// all the samples.
    fn effective(&mut self, road: &dyn Surface, p: &Vector3<f64>, h: &Vector3<f64>) -> (f64, f64) {
        let n = self.half + self.m;
        let (pp, hh) = ((p.x, p.y), (h.x, h.y));
        // s of sample k, as heights_along computes it
        let s_of = |k: usize| (k as f64 - n as f64) * self.delta;
        let top = road.max_height_along(pp, hh, s_of(0), s_of(2 * n));
        let reach = |centre: usize| -> usize {
            if !top.is_finite() {
                return self.half;
            }
            let s = s_of(centre);
            let floor = road.height(p.x + s * h.x, p.y + s * h.y);
            if !floor.is_finite() {
                // no lower bound (a NaN sample): every sample, as the plain maximum skips it
                return self.half;
            }
            // the first j beyond which no offset can lift the road above the floor
            (0..=self.half)
                .find(|&j| self.beyond[j + 1] + top < floor)
                .unwrap_or(self.half)
        };
        let (jr, jf) = (reach(n - self.m), reach(n + self.m));
        let (rear_end, front_start) = (n - self.m + jr, n + self.m - jf);
        let (first, last) = (n - self.m - jr, n + self.m + jf);
        // the two reaches apart (a flat or smooth road): the gap between them is not sampled
        let apart = [(first, rear_end), (front_start, last)];
        let ranges: &[(usize, usize)] = if rear_end + 1 < front_start {
            &apart
        } else {
            &[(first, last)]
        };
        for &(lo, hi) in ranges {
            let centre = n as isize - lo as isize;
            road.heights_along(pp, hh, centre, self.delta, &mut self.z[lo..=hi]);
        }
        let cam = |centre: usize, j: usize| {
            highest(
                &self.z[centre - j..=centre + j],
                &self.offsets[self.half - j..=self.half + j],
            )
        };
        let rear = cam(n - self.m, jr);
        let front = cam(n + self.m, jf);
        (0.5 * (front + rear), (front - rear) / self.separation())
    }

    /// [`Cams::effective`] from every sample of both cams (what the bounded one must equal).
    #[cfg(test)]
    fn effective_full(
        &mut self,
        road: &dyn Surface,
        p: &Vector3<f64>,
        h: &Vector3<f64>,
    ) -> (f64, f64) {
        let n = self.half + self.m;
        road.heights_along((p.x, p.y), (h.x, h.y), n as isize, self.delta, &mut self.z);
        let w = self.offsets.len();
        let rear = highest(&self.z[n - self.m - self.half..][..w], &self.offsets);
        let front = highest(&self.z[n + self.m - self.half..][..w], &self.offsets);
        (0.5 * (front + rear), (front - rear) / self.separation())
    }
}

/// The cam's bottom: max over j of `z[j] + offsets[j]` (−∞ for none; NaN terms skipped, as
/// `f64::max` does). Four running maxima, so that the loop vectorises; the maximum does not
/// depend on the order, so the value is that of the plain fold.
fn highest(z: &[f64], offsets: &[f64]) -> f64 {
    let mut acc = [f64::NEG_INFINITY; 4];
    let zc = z.chunks_exact(4);
    let oc = offsets.chunks_exact(4);
    let tail = zc.remainder().iter().zip(oc.remainder());
    for (zq, oq) in zc.zip(oc) {
        for k in 0..4 {
            let v = zq[k] + oq[k];
            if v > acc[k] {
                acc[k] = v;
            }
        }
    }
    for (z, o) in tail {
        let v = z + o;
        if v > acc[0] {
            acc[0] = v;
        }
    }
    acc.into_iter().fold(f64::NEG_INFINITY, f64::max)
}

/// The contact of one tyre with the road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Contact point C, world, m.
    pub point: Vector3<f64>,
    /// Road (effective plane) normal, world, unit.
    pub normal: Vector3<f64>,
    /// The plane's slopes (∂z/∂x, ∂z/∂y), world.
    pub grad: (f64, f64),
    /// Distance from the wheel centre to the plane along the wheel plane, m (the loaded
    /// radius when in contact).
    pub radius: f64,
    /// Direction from the wheel centre to C (in the wheel plane, unit).
    pub down: Vector3<f64>,
}

/// The contact of a wheel of centre `w` and unit spin axis `a` with `road`; `None` when the
/// wheel plane is parallel to the road (no contact point). `half_length` is the nominal half
/// contact length over which the point follower averages the slope.
pub fn locate(
    road: &dyn Surface,
    model: ContactModel,
    cams: Option<&mut Cams>,
    half_length: f64,
    w: &Vector3<f64>,
    a: &Vector3<f64>,
) -> Option<Contact> {
    let (z0, gx, gy) = match (model, cams) {
        (ContactModel::TandemCam, Some(cams)) => {
            // Heading: horizontal, in the wheel plane.
            let h = a.cross(&Vector3::z());
            let h = Vector3::new(h.x, h.y, 0.0);
            let hn = h.norm();
            if hn < 1e-9 {
                return None;
            }
            let h = h / hn;
            let (w_eff, tan_b) = cams.effective(road, w, &h);
            let (_, sx, sy) = road.height_slope(w.x, w.y);
            // Cross slope from the surface, along-track slope from the cams.
            let l = Vector3::new(-h.y, h.x, 0.0);
            let cross = sx * l.x + sy * l.y;
            (w_eff, tan_b * h.x + cross * l.x, tan_b * h.y + cross * l.y)
        }
        _ => {
            let h = half_length.max(1e-3);
            let z = road.height(w.x, w.y);
            let gx = (road.height(w.x + h, w.y) - road.height(w.x - h, w.y)) / (2.0 * h);
            let gy = (road.height(w.x, w.y + h) - road.height(w.x, w.y - h)) / (2.0 * h);
            (z, gx, gy)
        }
    };
    let normal = Vector3::new(-gx, -gy, 1.0).normalize();
    let down = -normal + a * normal.dot(a);
    let dn = down.norm();
    if dn < 1e-9 {
        return None;
    }
    let down = down / dn;
    let p0 = Vector3::new(w.x, w.y, z0);
    let cos = -down.dot(&normal);
    if cos < 1e-6 {
        return None;
    }
    let radius = (w - p0).dot(&normal) / cos;
    Some(Contact {
        point: w + down * radius,
        normal,
        grad: (gx, gy),
        radius,
        down,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{Flat, Profile, ProfileSurface};

    #[test]
    fn flat_road_point_and_cams_agree() {
        let road = Flat { z: 0.1 };
        let w = Vector3::new(3.0, 1.0, 0.6);
        let a = Vector3::y();
        let mut cams = Cams::new(0.5, 0.5, 1.8, 0.2, 0.02);
        for (m, c) in [
            (ContactModel::Point, None),
            (ContactModel::TandemCam, Some(&mut cams)),
        ] {
            let k = locate(&road, m, c, 0.1, &w, &a).unwrap();
            assert!((k.radius - 0.5).abs() < 1e-12, "{m:?}");
            assert!((k.point - Vector3::new(3.0, 1.0, 0.1)).norm() < 1e-12);
        }
        // On a flat road each cam reaches its centre only: two of the 2 × 30 + 1 samples.
        cams.z.fill(f64::NAN);
        locate(&road, ContactModel::TandemCam, Some(&mut cams), 0.1, &w, &a).unwrap();
        assert_eq!(cams.z.len(), 61);
        assert_eq!(cams.z.iter().filter(|z| z.is_finite()).count(), 2);
        // A cambered wheel meets the road along its own plane.
        let g: f64 = 0.1;
        let a = Vector3::new(0.0, g.cos(), g.sin());
        let k = locate(&road, ContactModel::Point, None, 0.1, &w, &a).unwrap();
        assert!((k.radius - 0.5 / g.cos()).abs() < 1e-12);
    }

    #[test]
    fn highest_is_the_plain_fold() {
        // Every length from 0 to 13 (the remainder path), NaNs skipped as f64::max skips them.
        for n in 0..14 {
            let z: Vec<f64> = (0..n)
                .map(|j| ((j * 7919) % 13) as f64 * 0.37 - 2.0)
                .collect();
            let o: Vec<f64> = (0..n).map(|j| -((j * 31) % 5) as f64 * 0.11).collect();
            let plain = z
                .iter()
                .zip(&o)
                .map(|(z, o)| z + o)
                .fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(highest(&z, &o), plain, "{n}");
            if n > 2 {
                let mut zn = z.clone();
                zn[1] = f64::NAN;
                let plain = zn
                    .iter()
                    .zip(&o)
                    .map(|(z, o)| z + o)
                    .fold(f64::NEG_INFINITY, f64::max);
                assert_eq!(highest(&zn, &o), plain, "{n} with NaN");
            }
        }
    }

    #[test]
    fn bounded_cams_equal_the_full_ones() {
        // The cams sampled only within their reach give bit for bit the cams sampled
        // everywhere: on a class-C-like two-track road, on a 100 mm bump and a 50 mm step
        // (where the reach grows), heading forwards, backwards and at an angle, and beyond
        // the profile's ends.
        let x: Vec<f64> = (0..400).map(|i| i as f64 * 0.05).collect();
        let rough = |v: f64, k: f64| 0.008 * (k * v).sin() + 0.003 * (7.3 * k * v).cos();
        let mut zl: Vec<f64> = x.iter().map(|&v| rough(v, 1.0)).collect();
        let zr: Vec<f64> = x.iter().map(|&v| rough(v, 1.3)).collect();
        for (i, z) in zl.iter_mut().enumerate() {
            if (200..210).contains(&i) {
                *z += 0.1;
            }
            if i >= 300 {
                *z += 0.05;
            }
        }
        let road = ProfileSurface::new(
            Profile {
                x,
                tracks: vec![zl, zr],
            },
            -2.0,
            1.0,
            -1.0,
        );
        let mut cams = Cams::new(0.5, 0.5, 1.8, 0.2, 0.01);
        let (mut narrow, mut wide) = (0, 0);
        for k in 0..2200 {
            let xw = -3.0 + k as f64 * 0.0107;
            for (h, y) in [
                (Vector3::x(), 0.9),
                (-Vector3::x(), -0.3),
                (Vector3::new(0.96, 0.28, 0.0), 0.1),
            ] {
                let w = Vector3::new(xw, y, 0.5);
                let full = cams.effective_full(&road, &w, &h);
                cams.z.fill(f64::NAN);
                let bounded = cams.effective(&road, &w, &h);
                assert_eq!(full, bounded, "x = {xw}, heading {h:?}");
                // How many of the 2 × 60 + 1 samples were taken: about a third on the rough
                // road, more on the bump and the step.
                let taken = cams.z.iter().filter(|z| z.is_finite()).count();
                if taken < 45 {
                    narrow += 1;
                } else if taken > 65 {
                    wide += 1;
                }
            }
        }
        assert_eq!(cams.z.len(), 121);
        assert!(
            narrow > 3000 && wide > 100,
            "{narrow} narrow, {wide} wide windows"
        );
    }

    #[test]
    fn cams_envelope_a_step() {
        // A 50 mm step at x = 10 m: the point follower jumps at the step, the cams rise
        // smoothly over about one cam length and start before the wheel centre reaches it.
        let p = Profile {
            x: vec![0.0, 9.999, 10.0, 30.0],
            tracks: vec![vec![0.0, 0.0, 0.05, 0.05]],
        };
        let road = ProfileSurface::new(p, 0.0, 1.0, -1.0);
        let a = Vector3::y();
        let mut cams = Cams::new(0.55, 0.55, 1.8, 0.22, 0.01);
        let mut last = 0.0;
        let mut heights = Vec::new();
        for i in 0..200 {
            let x = 9.0 + i as f64 * 0.01;
            let w = Vector3::new(x, 0.0, 0.5);
            let k = locate(&road, ContactModel::TandemCam, Some(&mut cams), 0.1, &w, &a).unwrap();
            // The effective plane's height under the wheel centre.
            let h = k.point.z + k.grad.0 * (w.x - k.point.x) + k.grad.1 * (w.y - k.point.y);
            assert!(
                h >= last - 1e-12,
                "monotone rise at x = {x}: {h} after {last}"
            );
            last = h;
            heights.push((x, h, k.normal));
        }
        // Before 9.4 m the front cam has not reached the step yet; after 10.6 m both are on it.
        assert!(heights[30].1.abs() < 1e-9);
        assert!((heights[190].1 - 0.05).abs() < 1e-9);
        // Part way up the normal tilts backwards (the step pushes the tyre back).
        assert!(heights.iter().any(|(_, _, n)| n.x < -0.01));
    }
}
