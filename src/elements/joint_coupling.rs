//! A torsion spring between two joints' coordinates through a gear: the steering gear (with
//! power assist) and the IFS anti-roll bar.

use super::{AttachmentState, ForceElement, Wrench};

/// A coupling of two one-DoF joints. As a steering gear (`truckdyn:steering_gear`): the
/// steering column (input, revolute: angle θ, positive turning left seen by the driver) and
/// the gear's output (the rack's prismatic
/// joint or the pitman arm's revolute joint: coordinate q), through a torsion bar of stiffness
/// k and damping c, a rigid gear of ratio ρ = dq/dθ_pinion (m/rad or rad/rad) and a linear power
/// assist of gain A:
///
/// T = k (θ − q/ρ) + c (θ̇ − q̇/ρ)      (the torsion-bar torque: the driver's steering torque),
///
/// −T on the column and (1 + A) T / ρ on the output (a force along the rack, a torque about the
/// pitman shaft), each with the reaction on its joint's parent. With A = 0 the element is a
/// plain spring through a gear (conservative); the assist adds the energy of the pump (the
/// hydraulic valve opens with the torsion bar's twist). The thesis models the steering gear
/// as a torsional spring to the rack and pinion (Section 4.2). As `truckdyn:joint_coupling`
/// (A = 0) with ρ = −1 between the two lower-arm pivots of an IFS it is the anti-roll bar: a
/// spring on the sum of the arms' angles (their roll-wise difference), free in bounce.
///
/// It acts on joint coordinates, not between two attachment frames: the simulator and the
/// linearisation call [`ForceElement::evaluate_joints`]; [`ForceElement::evaluate`] returns no
/// wrench.
#[derive(Debug, Clone)]
pub struct JointCoupling {
    ratio: f64,
    stiffness: f64,
    damping: f64,
    assist: f64,
    /// Whether the output is a prismatic joint (a rack: m and N) or revolute (rad and N m).
    prismatic: bool,
    /// The column angle, unwrapped across ±π (the wheel turns more than half a turn).
    theta: Option<f64>,
    last: [f64; 5],
}

impl JointCoupling {
    /// A gear of ratio `ratio` (output per pinion radian), torsion-bar stiffness (N m/rad) and
    /// damping (N m s/rad) and assist gain; `prismatic` when the output is a rack.
    pub fn new(ratio: f64, stiffness: f64, damping: f64, assist: f64, prismatic: bool) -> Self {
        JointCoupling {
            ratio,
            stiffness,
            damping,
            assist,
            prismatic,
            theta: None,
            last: [0.0; 5],
        }
    }

    /// The torsion-bar torque T (N m) at column angle and rate `(θ, θ̇)` and output coordinate
    /// and rate `(q, q̇)`.
    pub fn torque(&self, input: (f64, f64), output: (f64, f64)) -> f64 {
        self.stiffness * (input.0 - output.0 / self.ratio)
            + self.damping * (input.1 - output.1 / self.ratio)
    }

    /// The generalised force on the output for a torsion-bar torque `t`: (1 + A) T / ρ.
    pub fn effort(&self, t: f64) -> f64 {
        (1.0 + self.assist) * t / self.ratio
    }
}

impl ForceElement for JointCoupling {
    fn channels(&self) -> Vec<String> {
        let (q, e) = if self.prismatic {
            ("output_m", "effort_n")
        } else {
            ("output_rad", "effort_n_m")
        };
        ["torque_n_m", "twist_rad", "input_rad", q, e]
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    fn evaluate(&mut self, _a: &AttachmentState, _b: &AttachmentState, _dt: f64) -> Wrench {
        Wrench::default()
    }

    fn evaluate_joints(
        &mut self,
        input: (f64, f64),
        output: (f64, f64),
        dt: f64,
    ) -> Option<(f64, f64)> {
        // The joint reading wraps at ±π (2 atan2 of the quaternion: ±2π); follow the turns.
        let tau = std::f64::consts::TAU;
        let theta = match self.theta {
            Some(prev) => input.0 + tau * ((prev - input.0) / tau).round(),
            None => input.0,
        };
        if dt > 0.0 || self.theta.is_none() {
            self.theta = Some(theta);
        }
        let t = self.torque((theta, input.1), output);
        let e = self.effort(t);
        self.last = [t, theta - output.0 / self.ratio, theta, output.0, e];
        Some((-t, e))
    }

    fn outputs(&self) -> Vec<f64> {
        self.last.to_vec()
    }

    fn potential_energy(&self) -> f64 {
        0.5 * self.stiffness * self.last[1] * self.last[1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Virtual work without assist: the column's and the output's generalised forces are
    /// those of one spring on the twist θ − q/ρ (Q_in = −∂V/∂θ, Q_out = −∂V/∂q).
    #[test]
    fn without_assist_the_gear_is_a_spring_on_the_twist() {
        let mut g = JointCoupling::new(-0.0125, 115.0, 0.0, 0.0, true);
        let (theta, q) = (0.3, -0.002);
        let (qi, qo) = g.evaluate_joints((theta, 0.0), (q, 0.0), 0.0).unwrap();
        let v = |th: f64, q: f64| 0.5 * 115.0 * (th - q / -0.0125f64).powi(2);
        let h = 1e-7;
        let dv_dth = (v(theta + h, q) - v(theta - h, q)) / (2.0 * h);
        let dv_dq = (v(theta, q + h) - v(theta, q - h)) / (2.0 * h);
        assert!((qi + dv_dth).abs() < 1e-6 * dv_dth.abs(), "{qi} {dv_dth}");
        assert!((qo + dv_dq).abs() < 1e-6 * dv_dq.abs(), "{qo} {dv_dq}");
    }

    /// The column angle is followed through ±π: a reading that jumps by 2π is the same turn.
    #[test]
    fn the_column_angle_unwraps() {
        let mut g = JointCoupling::new(1.0, 1.0, 0.0, 0.0, false);
        g.evaluate_joints((3.1, 0.0), (0.0, 0.0), 1e-3);
        g.evaluate_joints((3.2 - std::f64::consts::TAU, 0.0), (0.0, 0.0), 1e-3);
        assert!((g.outputs()[2] - 3.2).abs() < 1e-12);
    }
}
