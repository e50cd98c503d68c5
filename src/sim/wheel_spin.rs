//! Folded wheels (`[solver] wheels = "folded"`): a tyred wheel's spin as a state of its own
//! instead of a Rapier body on a revolute joint.
//!
//! A wheel on a continuous joint whose only business is spinning (a leaf link carrying a tyre,
//! axisymmetric with its centre of mass on the axis, no servo, prescribed motion, coupling or
//! commanded brake on the joint, not named in `solver.impulse_joints`; [`foldable_wheels`]) is
//! merged into its carrier's Rapier body
//! with its mass and its inertia less the spin component, P I P with P = 1 − a aᵀ (a the spin
//! axis). What the merged body lacks is the spin degree of freedom, integrated here with the
//! same symplectic Euler step Rapier takes:
//!
//! I_s ẇ = M_a + T_drive,  q̇ = w − Ω·a (q by the trapezoid of the rates),
//!
//! with w the wheel's absolute rate about a, Ω the carrier's angular velocity, M_a the axial
//! moment of every force on the wheel link (the tyre's F_x R and M_y) about the joint's origin,
//! T_drive the joint torques (speed control, joint-torque inputs; their reactions on the
//! carrier). The carrier takes the rest of each wrench on the wheel, the drive's reactions and
//! the gyroscopic moment −I_s w (Ω × a) of the spinning wheel (exact for an axisymmetric wheel:
//! the spin separates from the carrier's motion). The wheel link's pose is the carrier's with
//! the joint's rotation by q, so tyres, probes and recorded poses see a spinning wheel. A
//! commanded brake keeps its wheel a body: Rapier's solver locks it together with the carrier's
//! joints.
//!
//! Each folded wheel removes a body and the five constraint rows of its revolute joint from
//! Rapier's solver: the tractor-semitrailer's ten wheels are about a third of its joint
//! rows (docs/vehicle.md, performance).

use super::convert::to_rapier;
use crate::model::{forward, Joint, Model, Pose};
use nalgebra::Vector3;

/// One folded wheel's spin state.
#[derive(Debug, Clone)]
pub struct FoldedWheel {
    /// The spin joint.
    pub joint: usize,
    /// The wheel link (the joint's child).
    pub link: usize,
    /// The joint's frame in the carrier body's frame.
    pub base: Pose,
    /// The spin axis in the joint's frame (unit).
    pub axis: Vector3<f64>,
    /// Spin inertia I_s about the axis, kg m².
    pub inertia: f64,
    /// The carrier body's inertia tensor about its centre of mass, in its frame, kg m² (zero
    /// for a fixed or kinematic carrier).
    pub carrier_tensor: nalgebra::Matrix3<f64>,
    /// Joint coordinate q, rad.
    pub angle: f64,
    /// Absolute rate w about the axis, rad/s.
    pub spin: f64,
    /// The rate before the last step, rad/s (for the mid-step extrapolation).
    pub spin_prev: f64,
    /// The relative rate w − Ω·a at the start of the step, rad/s.
    pub rel_before: f64,
    /// Axial torque accumulated for the coming step, N m.
    pub torque: f64,
    /// The wheel link's pose in the carrier when the forces were last evaluated (before the
    /// last step's turn): what [`Simulation::link_pose_at_forces`] combines with the carrier's
    /// pose of that time.
    pub offset_at_forces: Pose,
}

impl FoldedWheel {
    /// Wheel `link` on spin joint `joint` (index `ji`) at angle `angle`, the joint's frame at
    /// `base` in the carrier body, spin inertia `inertia`; at rest until started.
    pub fn new(
        ji: usize,
        link: usize,
        base: Pose,
        joint: &Joint,
        inertia: f64,
        angle: f64,
    ) -> Self {
        FoldedWheel {
            joint: ji,
            link,
            base,
            axis: joint.axis.normalize(),
            inertia,
            carrier_tensor: nalgebra::Matrix3::zeros(),
            angle,
            spin: 0.0,
            spin_prev: 0.0,
            rel_before: 0.0,
            offset_at_forces: base * forward::joint_motion(joint, &[angle]),
            torque: 0.0,
        }
    }

    /// The joint's world origin and spin axis for the carrier body at `carrier`.
    pub fn centre_axis(&self, carrier: &Pose) -> (Vector3<f64>, Vector3<f64>) {
        let f = carrier * self.base;
        (f.translation.vector, f.rotation * self.axis)
    }

    /// Takes the axial moment about the joint of a force at world `point` and a torque on
    /// the wheel into the spin's torque; returns the torque left for the carrier (with the
    /// force at the point), for the carrier body at `carrier`.
    pub fn take_axial(
        &mut self,
        carrier: &Pose,
        force: &Vector3<f64>,
        point: &Vector3<f64>,
        torque: &Vector3<f64>,
    ) -> Vector3<f64> {
        let (c, a) = self.centre_axis(carrier);
        let axial = (torque + (point - c).cross(force)).dot(&a);
        self.torque += axial;
        torque - a * axial
    }

    /// The spinning wheel's moment on its carrier over the next step `h` (s), for the carrier
    /// at `carrier` turning at `omega` (world): −I_s w (Ω × a), with Ω the midpoint of the
    /// carrier's rate now and its rate after the step under this moment alone (the implicit
    /// midpoint rule: I_c ΔΩ = h K (Ω + Ω')/2, K Ω = I_s w a × Ω). The explicit moment would
    /// grow the nutation by √(1 + (h I_s w / I_c)²) a step: unstable on a light carrier.
    pub fn gyroscopic_moment(&self, carrier: &Pose, omega: &Vector3<f64>, h: f64) -> Vector3<f64> {
        let (_, a) = self.centre_axis(carrier);
        let k = (a * (self.inertia * self.spin)).cross_matrix();
        let r = carrier.rotation.to_rotation_matrix();
        let ic = r.matrix() * self.carrier_tensor * r.matrix().transpose();
        let next = (ic - k * (0.5 * h))
            .lu()
            .solve(&((ic + k * (0.5 * h)) * omega))
            .filter(|_| ic.norm() > 0.0)
            .unwrap_or(*omega);
        k * (omega + next) * 0.5
    }

    /// The wheel link's pose in the carrier body's frame at the current angle.
    pub fn link_offset(&self, joint: &Joint) -> Pose {
        self.base * forward::joint_motion(joint, &[self.angle])
    }

    /// Advances the spin over `h` (s) under the accumulated torque (symplectic Euler), the
    /// carrier turning at `omega_a` about the axis.
    pub fn advance(&mut self, omega_a: f64, h: f64) {
        self.rel_before = self.spin - omega_a;
        self.spin_prev = self.spin;
        self.spin += h * self.torque / self.inertia;
    }

    /// Turns the wheel over the step `h` (s) just taken, the carrier now turning at `omega_a`
    /// about the axis: by the trapezoid of the relative rates before and after the step
    /// (exact under constant torques).
    pub fn turn(&mut self, omega_a: f64, h: f64) {
        self.angle += 0.5 * h * (self.rel_before + (self.spin - omega_a));
    }
}

impl super::Simulation {
    /// The folded wheel `k`'s rate as the force elements see it: extrapolated to the
    /// positions' time like the bodies' velocities (`extrapolate`), w + (w − w_prev)/2.
    pub(super) fn spin_at_forces(&self, k: usize, extrapolate: bool) -> f64 {
        let f = &self.folded[k];
        if extrapolate {
            1.5 * f.spin - 0.5 * f.spin_prev
        } else {
            f.spin
        }
    }

    /// A folded wheel link's spin relative to its carrier now: the joint's world origin and
    /// the angular velocity (w − Ω·a) a it adds to the carrier's (`None` for other links).
    pub(super) fn relative_spin(&self, link: usize) -> Option<(Vector3<f64>, Vector3<f64>)> {
        use super::convert::{from_rapier, pose_from_rapier};
        let f = &self.folded[self.fold_of_link[link]?];
        let rb = &self.rigid_bodies[self.bodies[self.link_body[link]].handle];
        let (c, a) = f.centre_axis(&pose_from_rapier(rb.position()));
        Some((c, a * (f.spin - from_rapier(rb.angvel()).dot(&a))))
    }

    /// Adds a force at world `point` and a torque to `link`'s body; on a folded wheel the axial
    /// moment about the joint goes to the spin, the rest to the carrier.
    pub(super) fn add_link_wrench(
        &mut self,
        link: usize,
        force: &Vector3<f64>,
        point: &Vector3<f64>,
        torque: &Vector3<f64>,
    ) {
        let bi = self.link_body[link];
        let mut torque = *torque;
        if let Some(k) = self.fold_of_link[link] {
            // the point is on the carrier as it is now (not as the elements saw it)
            let pose = super::convert::pose_from_rapier(
                self.rigid_bodies[self.bodies[bi].handle].position(),
            );
            torque = self.folded[k].take_axial(&pose, force, point, &torque);
        }
        let b = &self.bodies[bi];
        if b.kind != super::world::BodyKind::Dynamic {
            return;
        }
        let rb = &mut self.rigid_bodies[b.handle];
        if force.iter().any(|x| *x != 0.0) {
            rb.add_force_at_point(to_rapier(force), to_rapier(point), true);
        }
        rb.add_torque(to_rapier(&torque), true);
    }

    /// A torque `tau` (N m) about one-DoF joint `j`'s axis on its child, the reaction on its
    /// parent; on a folded wheel's joint the child's share drives the spin.
    pub(super) fn add_joint_torque(&mut self, j: usize, tau: f64) {
        let jt = &self.model.joints[j];
        let (parent, child) = (jt.parent, jt.child);
        let axis = (self.link_pose(parent) * jt.origin).rotation * jt.axis;
        let zero = Vector3::zeros();
        match self.fold_of_joint[j] {
            // the child's share drives the spin; the parent is the wheel's carrier
            Some(k) => {
                self.folded[k].torque += tau;
                let b = &self.bodies[self.link_body[parent]];
                if b.kind == super::world::BodyKind::Dynamic {
                    self.rigid_bodies[b.handle].add_torque(to_rapier(&(axis * -tau)), true);
                }
            }
            None => {
                self.add_link_wrench(child, &zero, &zero, &(axis * tau));
                self.add_link_wrench(parent, &zero, &zero, &(axis * -tau));
            }
        }
    }

    /// Advances every folded wheel's spin over `h` (s) and applies the gyroscopic moment to
    /// the carrier; clears the accumulated torques.
    pub(super) fn advance_spins(&mut self, h: f64) {
        use super::convert::{from_rapier, pose_from_rapier};
        for k in 0..self.folded.len() {
            let bi = self.link_body[self.folded[k].link];
            let b = &self.bodies[bi];
            let rb = &self.rigid_bodies[b.handle];
            let carrier = pose_from_rapier(rb.position());
            let omega = from_rapier(rb.angvel());
            let dynamic = b.kind == super::world::BodyKind::Dynamic;
            let handle = b.handle;
            let f = &mut self.folded[k];
            let (_, a) = f.centre_axis(&carrier);
            let gyro = f.gyroscopic_moment(&carrier, &omega, h);
            f.advance(omega.dot(&a), h);
            f.torque = 0.0;
            if dynamic {
                self.rigid_bodies[handle].add_torque(to_rapier(&gyro), true);
            }
        }
    }
}

impl super::Simulation {
    /// At the start: each folded wheel spins at its carrier's rate about the axis plus the
    /// joint's initial rate, and knows its carrier's inertia (`body_inertia`, per body, about
    /// its centre of mass in its frame) for the gyroscopic moment.
    pub(super) fn start_folded_wheels(
        &mut self,
        initial: &[super::InitialJoint],
        body_inertia: &[nalgebra::Matrix3<f64>],
    ) {
        use super::convert::{from_rapier, pose_from_rapier};
        for k in 0..self.folded.len() {
            let bi = self.link_body[self.folded[k].link];
            let carrier = &self.rigid_bodies[self.bodies[bi].handle];
            let f = &self.folded[k];
            let (_, a) = f.centre_axis(&pose_from_rapier(carrier.position()));
            let omega = from_rapier(carrier.angvel()).dot(&a);
            let qdot = initial
                .iter()
                .find(|i| i.joint == f.joint)
                .map_or(0.0, |i| i.qdot);
            let dynamic = self.bodies[bi].kind == super::world::BodyKind::Dynamic;
            let f = &mut self.folded[k];
            f.spin = omega + qdot;
            f.spin_prev = f.spin;
            if dynamic {
                f.carrier_tensor = body_inertia[bi];
            }
        }
    }

    /// After Rapier's step of `h` (s): each folded wheel's angle from the carrier's new rate,
    /// and its link's pose in the carrier.
    pub(super) fn turn_folded_wheels(&mut self, h: f64) {
        use super::convert::{from_rapier, pose_from_rapier};
        for k in 0..self.folded.len() {
            let f = &self.folded[k];
            let rb = &self.rigid_bodies[self.bodies[self.link_body[f.link]].handle];
            let (_, a) = f.centre_axis(&pose_from_rapier(rb.position()));
            let omega_a = from_rapier(rb.angvel()).dot(&a);
            let f = &mut self.folded[k];
            f.offset_at_forces = self.link_offset[f.link];
            f.turn(omega_a, h);
            let offset = f.link_offset(&self.model.joints[f.joint]);
            self.link_offset[f.link] = offset;
        }
    }
}

/// Which joints carry a wheel that `wheels = "folded"` merges into its carrier: continuous
/// joints whose child is a leaf link (no child joints, in no closure) with a tyre, an inertia
/// axisymmetric about the axis and its centre of mass on it (within 1 µm), and on which no
/// prescribed motion, servo,
/// joint coupling or commanded brake acts, and which the scene does not name in
/// `solver.impulse_joints` (a joint asked for in Rapier stays there). Other joints stay as
/// they are. (A commanded brake
/// keeps its wheel a body: Rapier's solver locks it together with the carrier's joints; a
/// lock solved beside them chattered on a light knuckle held by ball joints.)
pub(super) fn foldable_wheels(
    model: &Model,
    drivers: &[super::Driver],
    servos: &[super::JointServo],
    brakes: &[super::BrakeInput],
    impulse_joints: &[String],
) -> Vec<bool> {
    use crate::model::ElementKind;
    // joints whose brake a scene commands
    let braked: Vec<usize> = brakes
        .iter()
        .flat_map(|b| b.elements.iter())
        .filter_map(|&e| match model.elements.get(e).map(|s| &s.kind) {
            Some(ElementKind::Brake { joint, .. }) => Some(*joint),
            _ => None,
        })
        .collect();
    model
        .joints
        .iter()
        .enumerate()
        .map(|(ji, j)| {
            let c = j.child;
            let Some(i) = model.links[c].inertial else {
                return false;
            };
            let com = i.origin.translation.vector;
            let a = j.axis.normalize();
            let off_axis = (com - a * com.dot(&a)).norm();
            let (spin, _) = spin_inertia(model, c, &j.axis);
            // axisymmetric about the axis: I a = I_s a, equal transverse inertias (1e-6)
            let ai = i.origin.rotation.inverse() * a;
            let ia = i.inertia * ai;
            let scale = i.inertia.norm().max(f64::MIN_POSITIVE);
            let eig = i.inertia.symmetric_eigenvalues();
            let mut others: Vec<f64> = eig.iter().copied().collect();
            if let Some(k) = others
                .iter()
                .enumerate()
                .min_by(|x, y| (x.1 - spin).abs().total_cmp(&(y.1 - spin).abs()))
                .map(|(k, _)| k)
            {
                others.remove(k);
            }
            let axisymmetric = (ia - ai * spin).norm() < 1e-6 * scale
                && others.len() == 2
                && (others[0] - others[1]).abs() < 1e-6 * scale;
            axisymmetric
                && j.kind == crate::model::JointKind::Continuous
                && c != model.root
                && off_axis < 1e-6
                && spin > 0.0
                && !model.joints.iter().any(|k| k.parent == c)
                && !model.closures.iter().any(|k| k.body_a == c || k.body_b == c)
                && model.elements.iter().any(|e| {
                    matches!(e.kind, ElementKind::Tyre(_)) && (e.a.link == c || e.b.link == c)
                })
                && !model.elements.iter().any(|e| {
                    matches!(e.kind, ElementKind::JointCoupling { input, output, .. } if input == ji || output == ji)
                })
                && !drivers.iter().any(|d| d.joint == ji)
                && !servos.iter().any(|s| s.joint == ji)
                && !braked.contains(&ji)
                && !impulse_joints.iter().any(|n| n == &j.name)
        })
        .collect()
}

/// A folded wheel's spin inertia aᵀ I a about its joint axis `axis` (the link frame) and its
/// inertia less the spin, P I P with P = 1 − a aᵀ, in the inertial frame (both 0 without an
/// inertial).
pub(super) fn spin_inertia(
    model: &Model,
    link: usize,
    axis: &Vector3<f64>,
) -> (f64, nalgebra::Matrix3<f64>) {
    let Some(i) = model.links[link].inertial else {
        return (0.0, nalgebra::Matrix3::zeros());
    };
    // the axis in the inertial frame
    let a = i.origin.rotation.inverse() * axis.normalize();
    let p = nalgebra::Matrix3::identity() - a * a.transpose();
    ((a.transpose() * i.inertia * a)[0], p * i.inertia * p)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wheel(spin: f64) -> FoldedWheel {
        FoldedWheel {
            joint: 0,
            link: 0,
            base: Pose::identity(),
            axis: Vector3::y(),
            inertia: 20.0,
            carrier_tensor: nalgebra::Matrix3::zeros(),
            angle: 0.0,
            spin,
            spin_prev: spin,
            rel_before: 0.0,
            torque: 0.0,
            offset_at_forces: Pose::identity(),
        }
    }

    /// Under a constant torque T the rate grows by T h / I a step (symplectic Euler) and the
    /// angle by the trapezoid of the rates: after n steps w = n T h / I, q = T (n h)²/(2 I).
    #[test]
    fn a_constant_torque_spins_the_wheel_up_as_symplectic_euler() {
        let mut w = wheel(0.0);
        let (t, h, n) = (100.0, 1e-3, 1000);
        for _ in 0..n {
            w.torque = t;
            w.advance(0.0, h);
            w.turn(0.0, h);
        }
        let nf = n as f64;
        assert!((w.spin - nf * t * h / 20.0).abs() < 1e-12, "{}", w.spin);
        let q = t * (h * nf).powi(2) / (2.0 * 20.0);
        assert!((w.angle - q).abs() < 1e-12, "{} vs {q}", w.angle);
    }
}
