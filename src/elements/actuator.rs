//! The adaptronic mount's actuator of thesis Eq. (10).

use super::{AttachmentState, ForceElement, Wrench};
use nalgebra::{Unit, Vector3};

/// A force generator in parallel with a mount, acting along a unit axis `e` fixed in frame A:
/// with x the displacement of B's point relative to A's point along e from the design pose and
/// ẋ its rate (the displacement and velocity over the actuator),
///
/// F_a = clamp(a x + b x² + c ẋ + d ẋ², −f_max, f_max)   (thesis Eq. 10, |F_a| ≤ 500 N there),
///
/// applied as −F_a e on B and F_a e on A (positive a and c resist the motion, as a spring and
/// a damper would). `truckdyn:actuator`.
///
/// Beyond Eq. (10), an optional skyhook term s v_B (before the clamp) uses B's absolute
/// velocity along e (an accelerometer on the engine, integrated): the force then resists the
/// engine's motion in space rather than relative to the chassis.
#[derive(Debug, Clone)]
pub struct Actuator {
    coeffs: [f64; 4],
    skyhook: f64,
    f_max: f64,
    axis: Unit<Vector3<f64>>,
    x0: f64,
    last: [f64; 3],
}

impl Actuator {
    /// An actuator with Eq. (10)'s a (N/m), b (N/m²), c (N s/m), d (N s²/m²), the force limit
    /// `f_max` (N), the axis in frame A and B's design offset along it `x0` (m).
    pub fn new(coeffs: [f64; 4], f_max: f64, axis: Unit<Vector3<f64>>, x0: f64) -> Self {
        Actuator {
            coeffs,
            skyhook: 0.0,
            f_max,
            axis,
            x0,
            last: [0.0; 3],
        }
    }

    /// With the skyhook gain `s` (N s/m) on B's absolute velocity along the axis.
    pub fn with_skyhook(mut self, s: f64) -> Self {
        self.skyhook = s;
        self
    }

    /// F_a for displacement `x` (m) and velocity `v` (m/s), saturated (no skyhook term).
    pub fn force(&self, x: f64, v: f64) -> f64 {
        self.force_with(x, v, 0.0)
    }

    /// F_a with B's absolute velocity `vb` (m/s) along the axis for the skyhook term.
    pub fn force_with(&self, x: f64, v: f64, vb: f64) -> f64 {
        let [a, b, c, d] = self.coeffs;
        (a * x + b * x * x + c * v + d * v * v + self.skyhook * vb).clamp(-self.f_max, self.f_max)
    }
}

impl ForceElement for Actuator {
    fn channels(&self) -> Vec<String> {
        vec!["force_n".into(), "x_m".into(), "velocity_m_s".into()]
    }

    fn evaluate(&mut self, a: &AttachmentState, b: &AttachmentState, _dt: f64) -> Wrench {
        let e = a.pose.rotation * self.axis.into_inner();
        let r = b.pose.translation.vector - a.pose.translation.vector;
        let x = r.dot(&e) - self.x0;
        // Rate seen in the rotating frame A.
        let v = (b.linvel - a.linvel - a.angvel.cross(&r)).dot(&e);
        let f = self.force_with(x, v, b.linvel.dot(&e));
        self.last = [f, x, v];
        Wrench {
            force: -f * e,
            torque: Vector3::zeros(),
        }
    }

    fn outputs(&self) -> Vec<f64> {
        self.last.to_vec()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Isometry3;

    #[test]
    fn eq_10_with_saturation() {
        let act = Actuator::new([1e5, 2e7, 300.0, 1e4], 500.0, Vector3::z_axis(), 0.0);
        // 1 mm and 0.1 m/s: 100 + 20 + 30 + 100 = 250 N.
        assert!((act.force(1e-3, 0.1) - 250.0).abs() < 1e-9);
        assert_eq!(act.force(0.1, 0.0), 500.0);
        // b x² outweighs a x at −0.1 m (2e5 against −1e4 N): saturated positive.
        assert_eq!(act.force(-0.1, 0.0), 500.0);
        let linear = Actuator::new([1e5, 0.0, 0.0, 0.0], 500.0, Vector3::z_axis(), 0.0);
        assert_eq!(linear.force(-0.1, 0.0), -500.0);
        // On B, against the motion along z.
        let mut act = act;
        let a = AttachmentState::at_rest(Isometry3::identity());
        let b = AttachmentState::at_rest(Isometry3::translation(0.0, 0.0, 1e-3));
        let w = act.evaluate(&a, &b, 1e-3);
        assert!((w.force.z + 120.0).abs() < 1e-9, "{:?}", w.force);
    }
}
