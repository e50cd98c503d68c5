//! Read-only measurements of a running simulation: poses, velocities, joint coordinates,
//! element outputs, reactions, closure gaps and energies.

use super::build::joint_axis_frame;
use super::convert::{from_rapier, pose_from_rapier, to_rapier};
use super::world::{BodyKind, Simulation};
use crate::elements::{AttachmentState, Wrench};
use crate::model::forward;
use crate::model::{Attachment, Pose};
use nalgebra::{Point3, Vector3};
use rapier3d_f64::prelude::*;

impl Simulation {
    /// Simulation time, s.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// World pose of a link frame.
    pub fn link_pose(&self, link: usize) -> Pose {
        let b = &self.rigid_bodies[self.bodies[self.link_body[link]].handle];
        pose_from_rapier(b.position()) * self.link_offset[link]
    }

    /// World position and velocity of a point given in a link's frame.
    pub fn point_state(&self, link: usize, p: &Point3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let b = &self.rigid_bodies[self.bodies[self.link_body[link]].handle];
        let w = (pose_from_rapier(b.position()) * self.link_offset[link] * p).coords;
        let mut v = from_rapier(b.velocity_at_point(to_rapier(&w)));
        if let Some((c, spin)) = self.relative_spin(link) {
            v += spin.cross(&(w - c));
        }
        (w, v)
    }

    /// Angular velocity of a link, rad/s (world).
    pub fn link_angvel(&self, link: usize) -> Vector3<f64> {
        let w = from_rapier(self.rigid_bodies[self.bodies[self.link_body[link]].handle].angvel());
        match self.relative_spin(link) {
            Some((_, spin)) => w + spin,
            None => w,
        }
    }

    /// Kinematics of an element attachment frame.
    pub fn attachment_state(&self, a: &Attachment) -> AttachmentState {
        let b = &self.rigid_bodies[self.bodies[self.link_body[a.link]].handle];
        let pose = pose_from_rapier(b.position()) * self.link_offset[a.link] * a.pose;
        let mut st = AttachmentState {
            pose,
            linvel: from_rapier(b.velocity_at_point(to_rapier(&pose.translation.vector))),
            angvel: from_rapier(b.angvel()),
        };
        if let Some((c, spin)) = self.relative_spin(a.link) {
            st.angvel += spin;
            st.linvel += spin.cross(&(pose.translation.vector - c));
        }
        st
    }

    /// The coordinate(s) of joint `j` now.
    pub fn joint_coordinates(&self, j: usize) -> Vec<f64> {
        let jt = &self.model.joints[j];
        forward::joint_coordinates(jt, &self.link_pose(jt.parent), &self.link_pose(jt.child))
    }

    /// The rate of a one-DoF joint (m/s or rad/s) from its bodies' velocities; `None` for other
    /// joints.
    pub fn joint_rate(&self, j: usize) -> Option<f64> {
        let jt = &self.model.joints[j];
        if jt.kind.dofs() != 1 {
            return None;
        }
        let frame = self.link_pose(jt.parent) * jt.origin;
        let axis = frame.rotation * jt.axis;
        let pc = self.link_pose(jt.child).translation.vector;
        let (_, vc) = self.point_state(jt.child, &Point3::origin());
        let pb = &self.rigid_bodies[self.bodies[self.link_body[jt.parent]].handle];
        let vp = from_rapier(pb.velocity_at_point(to_rapier(&pc)));
        let (wc, wp) = (self.link_angvel(jt.child), self.link_angvel(jt.parent));
        Some(match jt.kind {
            crate::model::JointKind::Prismatic => (vc - vp).dot(&axis),
            _ => (wc - wp).dot(&axis),
        })
    }

    /// The latest outputs of element `e` (see [`ForceElement::channels`]).
    pub fn element_outputs(&self, e: usize) -> Vec<f64> {
        self.elements[e].outputs()
    }

    /// Channel names of element `e`.
    pub fn element_channels(&self, e: usize) -> Vec<String> {
        self.elements[e].channels()
    }

    /// The force of element `e` along the line between its attachment points, N, positive in
    /// compression (pushing the points apart); the wrench's magnitude when the points coincide
    /// (a bushing).
    pub fn element_line_force(&self, e: usize) -> f64 {
        let spec = &self.model.elements[e];
        let a = self.attachment_state(&spec.a).pose.translation.vector;
        let b = self.attachment_state(&spec.b).pose.translation.vector;
        let f = self.wrenches[e].force;
        let d = b - a;
        if d.norm() > 1e-9 {
            f.dot(&d) / d.norm()
        } else {
            f.norm()
        }
    }

    /// A link's world pose when the element forces were last evaluated (the start of the last
    /// sub-step, or with `ForceEvaluation::Predicted` the predicted pose; the current pose
    /// before the first step).
    pub fn link_pose_at_forces(&self, link: usize) -> crate::model::Pose {
        match self.snap.get(self.link_body[link]) {
            Some(b) => {
                // a folded wheel has turned since: its offset of that time
                let offset = match self.fold_of_link[link] {
                    Some(k) => &self.folded[k].offset_at_forces,
                    None => &self.link_offset[link],
                };
                b.pose * offset
            }
            None => self.link_pose(link),
        }
    }

    /// The latest wrench of element `e` on its body B (world, at B's point).
    pub fn element_wrench(&self, e: usize) -> Wrench {
        self.wrenches[e]
    }

    fn impulse_reaction(&self, h: ImpulseJointHandle) -> [f64; 6] {
        let imp = self
            .impulse_joints
            .get(h)
            .expect("handle from this world")
            .impulses;
        let s = self.params.num_solver_iterations as f64 / self.params.dt;
        let mut out = [0.0; 6];
        for i in 0..6 {
            out[i] = imp[i] * s;
        }
        out
    }

    /// Reaction force (N) and torque (N m) that a closure transmits to body A, in world axes.
    pub fn closure_reaction(&self, c: usize) -> (Vector3<f64>, Vector3<f64>) {
        let r = self.impulse_reaction(self.closure_joints[c]);
        // Impulses are in joint frame 1, which has the body-A orientation (anchors only).
        let rot = pose_from_rapier(
            self.rigid_bodies[self.bodies[self.link_body[self.model.closures[c].body_a]].handle]
                .position(),
        )
        .rotation;
        (
            rot * Vector3::new(r[0], r[1], r[2]),
            rot * Vector3::new(r[3], r[4], r[5]),
        )
    }

    /// Reaction force and torque of a tree joint on its parent (world axes), available when the
    /// joint is an impulse joint (`solver.joints = "impulse"`, or a universal joint).
    pub fn joint_reaction(&self, j: usize) -> Option<(Vector3<f64>, Vector3<f64>)> {
        let h = self.tree_impulse[j]?;
        let r = self.impulse_reaction(h);
        let jt = &self.model.joints[j];
        let frame1 = self.link_pose(jt.parent) * jt.origin * joint_axis_frame(jt);
        let rot = frame1.rotation;
        Some((
            rot * Vector3::new(r[0], r[1], r[2]),
            rot * Vector3::new(r[3], r[4], r[5]),
        ))
    }

    /// Distance between the two points of closure `c`, m.
    pub fn closure_error(&self, c: usize) -> f64 {
        let cl = &self.model.closures[c];
        let (pa, _) = self.point_state(cl.body_a, &cl.p_a);
        let (pb, _) = self.point_state(cl.body_b, &cl.p_b);
        (pa - pb).norm()
    }

    /// Translational error of tree joint `j`, m: how far the child's joint point has drifted
    /// from the parent's (across the axis for a prismatic joint). Zero for fixed joints (one
    /// Rapier body), `None` for floating joints. With multibody joints it is zero up to
    /// round-off; with impulse joints it is the solver's residual, like a closure gap.
    pub fn joint_gap(&self, j: usize) -> Option<f64> {
        use crate::model::JointKind;
        let jt = &self.model.joints[j];
        let anchor = self.link_pose(jt.parent) * jt.origin;
        let d = self.link_pose(jt.child).translation.vector - anchor.translation.vector;
        match jt.kind {
            JointKind::Floating => None,
            JointKind::Fixed => Some(0.0),
            JointKind::Prismatic => {
                let a = anchor.rotation * jt.axis;
                Some((d - a * d.dot(&a)).norm())
            }
            _ => Some(d.norm()),
        }
    }

    /// Elastic energy stored in the force elements at their latest evaluation, J.
    pub fn elastic_energy(&self) -> f64 {
        self.elements.iter().map(|e| e.potential_energy()).sum()
    }

    /// Kinetic energy of all dynamic bodies and of the folded wheels, J: a wheel folded into
    /// a dynamic carrier adds its spin's ½ I_s w² (its mass and the rest of its inertia move
    /// with the carrier's body); one on a fixed or kinematic carrier, a dynamic body when not
    /// folded, adds all of its own, ½ m v² + ½ ωᵀ I ω at its centre of mass.
    pub fn kinetic_energy(&self) -> f64 {
        let folded = |f: &super::wheel_spin::FoldedWheel| {
            if self.bodies[self.link_body[f.link]].kind == BodyKind::Dynamic {
                return 0.5 * f.inertia * f.spin * f.spin;
            }
            let Some(i) = self.model.links[f.link].inertial else {
                return 0.0;
            };
            let (_, v) = self.point_state(f.link, &Point3::from(i.origin.translation.vector));
            let w = self.link_angvel(f.link);
            let r = (self.link_pose(f.link) * i.origin).rotation;
            let inertia = r.to_rotation_matrix() * i.inertia * r.to_rotation_matrix().transpose();
            0.5 * i.mass * v.norm_squared() + 0.5 * w.dot(&(inertia * w))
        };
        self.bodies
            .iter()
            .filter(|b| b.kind == BodyKind::Dynamic)
            .map(|b| self.rigid_bodies[b.handle].kinetic_energy())
            .sum::<f64>()
            + self.folded.iter().map(folded).sum::<f64>()
    }

    /// Gravitational potential energy of the dynamic links (and of the folded wheels, which
    /// are dynamic bodies when not folded) relative to the world origin, J.
    pub fn potential_energy(&self) -> f64 {
        let g = Vector3::from(self.settings.gravity);
        (0..self.model.links.len())
            .filter(|&l| {
                self.bodies[self.link_body[l]].kind == BodyKind::Dynamic
                    || self.fold_of_link[l].is_some()
            })
            .filter_map(|l| {
                let i = self.model.links[l].inertial?;
                let com = (self.link_pose(l) * i.origin).translation.vector;
                Some(-i.mass * g.dot(&com))
            })
            .sum()
    }
}
