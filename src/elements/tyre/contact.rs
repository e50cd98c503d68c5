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
            .collect();
        Cams {
            offsets,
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
    fn effective(&mut self, road: &dyn Surface, p: &Vector3<f64>, h: &Vector3<f64>) -> (f64, f64) {
        let n = self.half + self.m;
        road.heights_along((p.x, p.y), (h.x, h.y), n, self.delta, &mut self.z);
        let cam = |centre: usize, z: &[f64]| -> f64 {
            self.offsets
                .iter()
                .enumerate()
                .map(|(j, o)| z[centre + j - self.half] + o)
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let rear = cam(n - self.m, &self.z);
        let front = cam(n + self.m, &self.z);
        (0.5 * (front + rear), (front - rear) / self.separation())
    }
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
        // A cambered wheel meets the road along its own plane.
        let g: f64 = 0.1;
        let a = Vector3::new(0.0, g.cos(), g.sin());
        let k = locate(&road, ContactModel::Point, None, 0.1, &w, &a).unwrap();
        assert!((k.radius - 0.5 / g.cos()).abs() < 1e-12);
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
