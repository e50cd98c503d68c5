//! Generalised forces of a model at a solver configuration: gravity, every force element and
//! applied loads mapped onto the solver's unknowns through the point and angular Jacobians
//! (Q = Σ Jᵥᵀ F + J_ωᵀ T). Shared by the static compliance solver ([`super::compliance`]) and
//! the linearisation ([`crate::linear`]).

use super::solver::{Frames, Solver};
use crate::elements::{AttachmentState, ForceElement};
use crate::model::{ElementKind, JointKind, Model, Pose};
use nalgebra::{DVector, Point3, Vector3};

/// An applied load of unit magnitude (scaled by the value it is paired with).
#[derive(Debug, Clone, PartialEq)]
pub enum Load {
    /// A force along `direction` (world, unit) at `point` of `link` (link frame), N.
    Force {
        /// Link index.
        link: usize,
        /// Point in the link frame.
        point: Point3<f64>,
        /// Unit direction, world.
        direction: Vector3<f64>,
    },
    /// A torque about a revolute or continuous joint's axis on its child (reaction on the
    /// parent), N m.
    JointTorque(usize),
    /// A torque on a link about a link-fixed unit axis, N m (no reaction).
    LinkTorque {
        /// Link index.
        link: usize,
        /// Unit axis in the link frame.
        axis: Vector3<f64>,
    },
    /// A force between an element's two attachment points, positive resisting extension (a
    /// damper's force), N.
    ElementForce(usize),
}

/// The state of an element end at solver rates `qd`.
pub fn attachment(
    solver: &Solver,
    f: &Frames,
    link: usize,
    pose: &Pose,
    qd: &DVector<f64>,
) -> AttachmentState {
    let p = f.link[link] * pose;
    if qd.iter().all(|v| *v == 0.0) {
        return AttachmentState::at_rest(p);
    }
    let jv = solver.linear_jacobian(f, link, &p.translation.vector);
    let jw = solver.angular_jacobian(f, link);
    let v = &jv * qd;
    let w = &jw * qd;
    AttachmentState {
        pose: p,
        linvel: Vector3::new(v[0], v[1], v[2]),
        angvel: Vector3::new(w[0], w[1], w[2]),
    }
}

/// The coordinate and rate of joint `j` along its axis at solver rates `qd`: a one-DoF joint's
/// own coordinate, or — for a joint a compliance model released to six freedoms — the rotation
/// about (or translation along) the axis it had.
pub fn joint_state(solver: &Solver, f: &Frames, j: usize, qd: &DVector<f64>) -> (f64, f64) {
    let model = solver.model();
    let jt = &model.joints[j];
    let prismatic = jt.kind == JointKind::Prismatic;
    let q = if jt.kind == JointKind::Floating {
        let rel = (f.link[jt.parent] * jt.origin).inverse() * f.link[jt.child];
        rel.rotation.scaled_axis().dot(&jt.axis)
    } else {
        crate::model::forward::joint_coordinates(jt, &f.link[jt.parent], &f.link[jt.child])[0]
    };
    let axis = f.joint[j].rotation * jt.axis;
    let rel = if prismatic {
        let x = f.link[jt.child].translation.vector;
        solver.linear_jacobian(f, jt.child, &x) - solver.linear_jacobian(f, jt.parent, &x)
    } else {
        solver.angular_jacobian(f, jt.child) - solver.angular_jacobian(f, jt.parent)
    };
    let v = rel * qd;
    (q, axis.dot(&Vector3::new(v[0], v[1], v[2])))
}

/// Generalised forces Q (one per solver unknown) at the solver's configuration, rates `qd`,
/// gravity `gravity` and the loads `loads` (each scaled by its value). Elements are evaluated
/// with `dt = 0` (their internal state is left as it is); semi-active dampers are left out
/// when `skip_commanded` (the linearisation takes their force as an input).
pub fn generalised_forces(
    model: &Model,
    solver: &Solver,
    elements: &mut [Box<dyn ForceElement>],
    gravity: &Vector3<f64>,
    qd: &DVector<f64>,
    loads: &[(Load, f64)],
    skip_commanded: bool,
) -> DVector<f64> {
    let f = solver.frames();
    let mut q = DVector::zeros(solver.dofs());
    let add = |q: &mut DVector<f64>,
               link: usize,
               p: &Vector3<f64>,
               force: &Vector3<f64>,
               torque: &Vector3<f64>| {
        solver.add_wrench(&f, link, p, force, torque, q);
    };
    if gravity.norm() > 0.0 {
        for (l, link) in model.links.iter().enumerate() {
            if let Some(i) = link.inertial {
                let com = (f.link[l] * i.origin).translation.vector;
                add(&mut q, l, &com, &(gravity * i.mass), &Vector3::zeros());
            }
        }
    }
    let joint_effort = |q: &mut DVector<f64>, j: usize, effort: f64| {
        let jt = &model.joints[j];
        let axis = f.joint[j].rotation * jt.axis * effort;
        let at = f.link[jt.child].translation.vector;
        let (force, torque) = if jt.kind == JointKind::Prismatic {
            (axis, Vector3::zeros())
        } else {
            (Vector3::zeros(), axis)
        };
        add(q, jt.child, &at, &force, &torque);
        add(q, jt.parent, &at, &(-force), &(-torque));
    };
    for (e, spec) in model.elements.iter().enumerate() {
        if skip_commanded && matches!(spec.kind, ElementKind::SemiActiveDamper(_)) {
            continue;
        }
        if let ElementKind::JointCoupling { input, output, .. } = spec.kind {
            let si = joint_state(solver, &f, input, qd);
            let so = joint_state(solver, &f, output, qd);
            if let Some((ei, eo)) = elements[e].evaluate_joints(si, so, 0.0) {
                joint_effort(&mut q, input, ei);
                joint_effort(&mut q, output, eo);
            }
            continue;
        }
        let sa = attachment(solver, &f, spec.a.link, &spec.a.pose, qd);
        let sb = attachment(solver, &f, spec.b.link, &spec.b.pose, qd);
        let w = elements[e].evaluate(&sa, &sb, 0.0);
        let (pa, pb) = (sa.pose.translation.vector, sb.pose.translation.vector);
        let r = w.reaction(&pa, &pb);
        add(&mut q, spec.b.link, &pb, &w.force, &w.torque);
        add(&mut q, spec.a.link, &pa, &r.force, &r.torque);
    }
    for (load, u) in loads {
        if *u == 0.0 {
            continue;
        }
        match load {
            Load::ElementForce(e) => {
                let spec = &model.elements[*e];
                let pa = (f.link[spec.a.link] * spec.a.pose).translation.vector;
                let pb = (f.link[spec.b.link] * spec.b.pose).translation.vector;
                let d = pb - pa;
                let e_ab = d / d.norm().max(1e-12);
                // The force u (positive as c·v) resists extension: −u e on B.
                add(&mut q, spec.b.link, &pb, &(-e_ab * *u), &Vector3::zeros());
                add(&mut q, spec.a.link, &pa, &(e_ab * *u), &Vector3::zeros());
            }
            Load::Force {
                link,
                point,
                direction,
            } => {
                let p = (f.link[*link] * point).coords;
                add(&mut q, *link, &p, &(direction * *u), &Vector3::zeros());
            }
            Load::JointTorque(j) => {
                let jt = &model.joints[*j];
                let t = f.joint[*j].rotation * jt.axis * *u;
                add(&mut q, jt.child, &Vector3::zeros(), &Vector3::zeros(), &t);
                add(
                    &mut q,
                    jt.parent,
                    &Vector3::zeros(),
                    &Vector3::zeros(),
                    &(-t),
                );
            }
            Load::LinkTorque { link, axis } => {
                let t = f.link[*link].rotation * axis * *u;
                add(&mut q, *link, &Vector3::zeros(), &Vector3::zeros(), &t);
            }
        }
    }
    q
}
