//! The Rapier f64 world built from a [`Model`], stepped with force elements applied.
//!
//! Mapping (documented in docs/simulation.md):
//! - Links joined by fixed joints are merged into one rigid body (their mass properties added).
//!   The root's body is fixed to the ground.
//! - Tree joints become Rapier *multibody* joints (reduced coordinates, exact tree constraints,
//!   joint damping zeroed) in [`JointMode::Multibody`], or *impulse* joints in
//!   [`JointMode::Impulse`] (needed for reaction-force probes on tree joints). Universal joints
//!   are always impulse joints (Rapier's multibody has no two-angle joint), floating joints
//!   are free bodies.
//! - Loop closures (`drake:ball_constraint`) are impulse spherical joints; their reaction force
//!   is `impulses × num_solver_iterations / (dt / substeps)`.
//! - A joint driven by a prescribed motion makes its child body kinematic (position based);
//!   its parent must be the ground.

use super::convert::{from_rapier, pose_from_rapier, pose_to_rapier, to_rapier};
use super::{Driver, ForceEvaluation, JointTorque, Load, SolverSettings};
use crate::elements::{AttachmentState, ForceElement, Wrench};
use crate::error::{Error, Result};
use crate::model::forward;
use crate::model::{Attachment, Model, Pose};
use nalgebra::Vector3;
use rapier3d_f64::prelude::*;

/// How a rigid body moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyKind {
    /// Fixed to the ground.
    Fixed,
    /// Moved by a prescribed joint motion.
    Kinematic,
    /// Free to move under forces and joints.
    Dynamic,
}

/// One Rapier rigid body: a link and the links fixed to it.
#[derive(Debug, Clone)]
pub struct Body {
    /// Rapier handle.
    pub handle: RigidBodyHandle,
    /// Fixed, kinematic or dynamic.
    pub kind: BodyKind,
    /// The link whose frame is the body frame.
    pub link: usize,
}

/// Pose and (time-corrected) velocities of a body for element evaluation.
pub(super) struct BodySnap {
    pub(super) pose: Pose,
    pub(super) com: Vector3<f64>,
    pub(super) v: Vector3<f64>,
    pub(super) w: Vector3<f64>,
    /// The centre of mass now less the predicted one (0 unless the pose is predicted): a force
    /// of the evaluation applied at its point plus this shift has, on the body as it is, the
    /// moment about the centre of mass it has at the evaluation.
    pub(super) shift: Vector3<f64>,
}

/// Damping of the brakes' velocity motor, N m s/rad: a locked wheel creeps at about 1e-4 rad/s
/// under the tyre's locked-wheel torque.
const BRAKE_DAMPING: f64 = 1.0e8;

/// A running simulation of a model in Rapier.
pub struct Simulation {
    /// The model simulated.
    pub model: Model,
    /// The settings it was built with.
    pub settings: SolverSettings,
    pub(super) params: IntegrationParameters,
    pub(super) gravity: Vector,
    pub(super) pipeline: PhysicsPipeline,
    pub(super) islands: IslandManager,
    pub(super) broad_phase: DefaultBroadPhase,
    pub(super) narrow_phase: NarrowPhase,
    /// Rapier bodies.
    pub rigid_bodies: RigidBodySet,
    pub(super) colliders: ColliderSet,
    pub(super) impulse_joints: ImpulseJointSet,
    pub(super) multibody_joints: MultibodyJointSet,
    pub(super) soft_bodies: SoftBodySet,
    pub(super) ccd: CCDSolver,
    /// Bodies; `link_body[l]` indexes this.
    pub bodies: Vec<Body>,
    /// Body of each link.
    pub link_body: Vec<usize>,
    /// Pose of each link frame in its body frame.
    pub link_offset: Vec<Pose>,
    /// Folded wheels (`wheels = "folded"`), their spin states.
    pub(super) folded: Vec<super::wheel_spin::FoldedWheel>,
    /// Per link: its folded wheel.
    pub(super) fold_of_link: Vec<Option<usize>>,
    /// Per joint: its folded wheel.
    pub(super) fold_of_joint: Vec<Option<usize>>,
    pub(super) elements: Vec<Box<dyn ForceElement>>,
    pub(super) wrenches: Vec<Wrench>,
    pub(super) closure_joints: Vec<ImpulseJointHandle>,
    pub(super) tree_impulse: Vec<Option<ImpulseJointHandle>>,
    pub(super) drivers: Vec<Driver>,
    pub(super) loads: Vec<Load>,
    pub(super) torques: Vec<JointTorque>,
    pub(super) link_torques: Vec<super::inputs::LinkTorque>,
    pub(super) servos: Vec<super::inputs::JointServo>,
    pub(super) brake_inputs: Vec<super::inputs::BrakeInput>,
    pub(super) driver: Option<super::driver::PathDriver>,
    /// Per joint: whether a brake's motor has been set on it.
    pub(super) brake_engaged: Vec<bool>,
    pub(super) root_motion: Option<super::inputs::RootMotion>,
    pub(super) controllers: Vec<super::control::ControlLoop>,
    pub(super) speed_control: Option<super::inputs::SpeedControl>,
    pub(super) snap: Vec<BodySnap>,
    pub(super) prev_vel: Vec<(Vector3<f64>, Vector3<f64>)>,
    pub(super) t: f64,
    pub(super) steps: u64,
    /// Whether element `i` is a tyre (timed apart).
    pub(super) is_tyre: Vec<bool>,
    pub(super) timings: super::StepTimings,
    pub(super) profiling: bool,
}

impl Simulation {
    /// Wall time spent so far per phase of the step loop (zeros unless profiling is on).
    pub fn timings(&self) -> super::StepTimings {
        self.timings
    }

    /// Turns the per-phase clock on or off (off by default; on, it costs about 25 ns per force
    /// element and step).
    pub fn set_profiling(&mut self, on: bool) {
        self.profiling = on;
    }

    /// Whether the per-phase clock runs.
    pub fn profiling(&self) -> bool {
        self.profiling
    }

    /// Adds probe time measured by a run loop.
    pub fn add_probe_time(&mut self, s: f64) {
        self.timings.probes_s += s;
    }

    /// The speed controller's last total drive torque, N m (`None` without one).
    pub fn drive_torque(&self) -> Option<f64> {
        self.speed_control.as_ref().map(|s| s.torque)
    }

    /// Advances the world by one step `dt`: `substeps` times prescribed motions, element
    /// forces, loads and a Rapier step of `dt / substeps`.
    pub fn step(&mut self) -> Result<()> {
        let t0 = self.profiling.then(std::time::Instant::now);
        self.run_controllers();
        self.run_driver();
        if let Some(t0) = t0 {
            self.timings.other_s += t0.elapsed().as_secs_f64();
        }
        for _ in 0..self.settings.substeps {
            self.substep()?;
        }
        self.steps += 1;
        self.timings.steps += 1;
        // No drift from summing sub-steps: the time is the step count times the step.
        self.t = self.steps as f64 * self.settings.dt;
        self.check_state()
    }

    fn substep(&mut self) -> Result<()> {
        let h = self.params.dt;
        let t_next = self.t + h;
        // 1. Prescribed motions for the end of the sub-step: the root's recorded motion first
        //    (the drivers' parents are fixed to it).
        if let Some(m) = &self.root_motion {
            let root = self.model.root;
            let pose = m.pose(t_next) * self.link_offset[root].inverse();
            let hd = self.bodies[self.link_body[root]].handle;
            self.rigid_bodies[hd].set_next_kinematic_position(pose_to_rapier(&pose));
        }
        for k in 0..self.brake_inputs.len() {
            let p = (self.brake_inputs[k].pressure)(t_next);
            for n in 0..self.brake_inputs[k].elements.len() {
                let e = self.brake_inputs[k].elements[n];
                self.elements[e].set_command(p);
            }
        }
        if let Some(d) = &self.driver {
            let p = &d.params;
            let (j, target, (k, c)) = (p.joint, d.command_rad, p.servo);
            self.set_joint_motor(j, target, 0.0, k, c, f64::MAX);
        }
        for k in 0..self.servos.len() {
            let sv = &self.servos[k];
            let (joint, target, stiffness, damping) =
                (sv.joint, (sv.target)(t_next), sv.stiffness, sv.damping);
            self.set_joint_motor(joint, target, 0.0, stiffness, damping, f64::MAX);
        }
        for d in &self.drivers {
            let j = &self.model.joints[d.joint];
            let qv = (d.q)(t_next);
            let pose = self.link_pose(j.parent)
                * j.origin
                * forward::joint_motion(j, &[qv])
                * self.link_offset[j.child].inverse();
            let hd = self.bodies[self.link_body[j.child]].handle;
            self.rigid_bodies[hd].set_next_kinematic_position(pose_to_rapier(&pose));
        }
        // 2. Forces.
        self.apply_forces(h)?;
        // 3. Rapier.
        let t0 = self.profiling.then(std::time::Instant::now);
        self.pipeline.step(
            self.gravity,
            &self.params,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.rigid_bodies,
            &mut self.colliders,
            &mut self.impulse_joints,
            &mut self.multibody_joints,
            &mut self.soft_bodies,
            &mut self.ccd,
            &(),
            &(),
        );
        if let Some(t0) = t0 {
            self.timings.rapier_s += t0.elapsed().as_secs_f64();
        }
        self.turn_folded_wheels(h);
        self.t = t_next;
        Ok(())
    }

    /// Resets body forces and applies element forces and loads for the current state; element
    /// internal states advance by `dt` (0 at start-up: outputs refreshed, state unchanged).
    pub(super) fn apply_forces(&mut self, dt: f64) -> Result<()> {
        let mut clock = self.profiling.then(std::time::Instant::now);
        for b in &self.bodies {
            if b.kind == BodyKind::Dynamic {
                let rb = &mut self.rigid_bodies[b.handle];
                rb.reset_forces(false);
                rb.reset_torques(false);
            }
        }
        for f in &mut self.folded {
            f.torque = 0.0;
        }
        let extrapolate = dt > 0.0 && (self.steps > 0 || self.t > 0.0);
        // Body states for the elements. Rapier integrates with symplectic Euler, whose
        // velocities after a step of one sub-step belong half a step earlier than the
        // positions; the elements see the velocity extrapolated by half a step, v + (v −
        // v_prev)/2, which makes the damping forces second-order accurate (quarter car at
        // 1.5 Hz, impulse joints: 0.37 % → 0.001 % error).
        //
        // Rapier holds these forces over its k sub-steps of h/k. Its symplectic Euler then moves
        // the positions by h v + (k + 1)/(2k) h² a, the velocities by h a: the step of a
        // second-order scheme whose velocities lag the positions by h/(2k), exact to second
        // order when the force is that of h (k − 1)/(2k) into the step. With
        // `ForceEvaluation::Predicted` the poses are advanced there with the velocities above
        // (which, extrapolated by h/2 from their time h/(2k) before the step's start, belong to
        // it already); with one sub-step the lead is 0.
        let k = self.params.num_solver_iterations.max(1) as f64;
        let lead = match self.settings.force_evaluation {
            ForceEvaluation::Predicted if dt > 0.0 => dt * (k - 1.0) / (2.0 * k),
            _ => 0.0,
        };
        self.snap.clear();
        for (bi, b) in self.bodies.iter().enumerate() {
            let rb = &self.rigid_bodies[b.handle];
            let (v, w) = (from_rapier(rb.linvel()), from_rapier(rb.angvel()));
            let (vc, wc) = match (dt > 0.0, self.prev_vel.get(bi)) {
                (true, Some((pv, pw))) if self.steps > 0 || self.t > 0.0 => {
                    (1.5 * v - 0.5 * pv, 1.5 * w - 0.5 * pw)
                }
                _ => (v, w),
            };
            if dt > 0.0 {
                if self.prev_vel.len() <= bi {
                    self.prev_vel.push((v, w));
                } else {
                    self.prev_vel[bi] = (v, w);
                }
            }
            let (pose, com) = (
                pose_from_rapier(rb.position()),
                from_rapier(rb.center_of_mass()),
            );
            let (pose_e, com_e) = if lead > 0.0 && b.kind != BodyKind::Fixed {
                // the centre of mass moves on, the body turns about it
                let com_p = com + lead * vc;
                let rot = nalgebra::UnitQuaternion::from_scaled_axis(lead * wc) * pose.rotation;
                let arm = rot * (pose.rotation.inverse() * (com - pose.translation.vector));
                (Pose::from_parts((com_p - arm).into(), rot), com_p)
            } else {
                (pose, com)
            };
            self.snap.push(BodySnap {
                pose: pose_e,
                com: com_e,
                v: vc,
                w: wc,
                shift: com - com_e,
            });
        }
        if let Some(c) = clock.as_mut() {
            let now = std::time::Instant::now();
            self.timings.other_s += (now - *c).as_secs_f64();
            *c = now;
        }
        for (i, spec) in self.model.elements.iter().enumerate() {
            if matches!(
                spec.kind,
                crate::model::ElementKind::JointCoupling { .. }
                    | crate::model::ElementKind::Brake { .. }
            ) {
                continue; // joint-space elements: apply_joint_elements
            }
            let state = |a: &Attachment| {
                let bi = self.link_body[a.link];
                let bs = &self.snap[bi];
                let pose = bs.pose * self.link_offset[a.link] * a.pose;
                let mut st = AttachmentState {
                    pose,
                    linvel: bs.v + bs.w.cross(&(pose.translation.vector - bs.com)),
                    angvel: bs.w,
                };
                if let Some(k) = self.fold_of_link[a.link] {
                    // the wheel spins about its axis relative to the carrier
                    let (c, ax) = self.folded[k].centre_axis(&bs.pose);
                    let extra = ax * (self.spin_at_forces(k, extrapolate) - bs.w.dot(&ax));
                    st.angvel += extra;
                    st.linvel += extra.cross(&(pose.translation.vector - c));
                }
                st
            };
            let (sa, sb) = (state(&spec.a), state(&spec.b));
            let w = self.elements[i].evaluate(&sa, &sb, dt);
            if !(w.force.iter().all(|x| x.is_finite()) && w.torque.iter().all(|x| x.is_finite())) {
                return Err(Error::Diverged {
                    t: self.t,
                    what: format!(
                        "force element \"{}\" returned a non-finite force",
                        spec.name
                    ),
                });
            }
            self.wrenches[i] = w;
            let pa = sa.pose.translation.vector;
            let pb = sb.pose.translation.vector;
            let r = w.reaction(&pa, &pb);
            for (link, wr, p) in [(spec.b.link, w, pb), (spec.a.link, r, pa)] {
                let bi = self.link_body[link];
                let torque = match self.fold_of_link[link] {
                    Some(k) => {
                        self.folded[k].take_axial(&self.snap[bi].pose, &wr.force, &p, &wr.torque)
                    }
                    None => wr.torque,
                };
                let b = &self.bodies[bi];
                if b.kind != BodyKind::Dynamic {
                    continue;
                }
                let p = p + self.snap[bi].shift;
                let rb = &mut self.rigid_bodies[b.handle];
                rb.add_force_at_point(to_rapier(&wr.force), to_rapier(&p), true);
                rb.add_torque(to_rapier(&torque), true);
            }
            if let Some(c) = clock.as_mut() {
                let now = std::time::Instant::now();
                let spent = (now - *c).as_secs_f64();
                *c = now;
                if self.is_tyre[i] {
                    self.timings.tyres_s += spent;
                } else {
                    self.timings.elements_s += spent;
                }
            }
        }
        self.apply_joint_elements(dt)?;
        // The scene's time-dependent inputs at the time the elements were evaluated.
        let t_f = self.t + lead;
        for k in 0..self.torques.len() {
            let (j, tau) = (self.torques[k].joint, (self.torques[k].torque)(t_f));
            self.add_joint_torque(j, tau);
        }
        for k in 0..self.link_torques.len() {
            let lt = &self.link_torques[k];
            let link = lt.link;
            let tau = self.link_pose(link).rotation * lt.axis * (lt.torque)(t_f);
            let zero = Vector3::zeros();
            self.add_link_wrench(link, &zero, &zero, &tau);
        }
        if let Some(mut sc) = self.speed_control.take() {
            let l = sc.link;
            let bs = &self.snap[self.link_body[l]];
            let pose = bs.pose * self.link_offset[l];
            let v = (bs.v + bs.w.cross(&(pose.translation.vector - bs.com)))
                .dot(&(pose.rotation * Vector3::x()));
            let tau = sc.update(v, dt) / sc.joints.len() as f64;
            for &ji in &sc.joints {
                self.add_joint_torque(ji, tau);
            }
            self.speed_control = Some(sc);
        }
        for k in 0..self.loads.len() {
            let l = &self.loads[k];
            let link = l.link;
            let f = (l.force)(t_f);
            let p = (self.link_pose(link) * l.point).coords;
            self.add_link_wrench(link, &f, &p, &Vector3::zeros());
        }
        if dt > 0.0 {
            self.advance_spins(dt);
        }
        if let Some(c) = clock {
            self.timings.other_s += c.elapsed().as_secs_f64();
        }
        Ok(())
    }

    /// The joint-space elements: a joint coupling's input effort explicitly and its output's
    /// (1 + A) T/ρ as Rapier's implicit joint motor towards ρ θ (the stiff gear would make an
    /// explicit force unstable on a light pitman arm: ω dt ≈ 5 at 1 ms); a brake as a velocity
    /// motor towards rest whose torque is limited to its capacity (Coulomb friction, implicit:
    /// exact lock-up). Internal states advance by `dt`.
    fn apply_joint_elements(&mut self, dt: f64) -> Result<()> {
        use crate::model::ElementKind;
        for i in 0..self.model.elements.len() {
            match self.model.elements[i].kind {
                ElementKind::JointCoupling {
                    input,
                    output,
                    ratio,
                    stiffness,
                    damping,
                    assist,
                    ..
                } => {
                    let (si, so) = (
                        self.joint_state_at_forces(input),
                        self.joint_state_at_forces(output),
                    );
                    let Some((qi, qo)) = self.elements[i].evaluate_joints(si, so, dt) else {
                        continue;
                    };
                    if !(qi.is_finite() && qo.is_finite()) {
                        return Err(Error::Diverged {
                            t: self.t,
                            what: format!(
                                "joint coupling \"{}\" returned a non-finite effort",
                                self.model.elements[i].name
                            ),
                        });
                    }
                    self.apply_joint_effort(input, qi);
                    let theta = self.elements[i].outputs()[2];
                    let s = (1.0 + assist) / (ratio * ratio);
                    self.set_joint_motor(
                        output,
                        ratio * theta,
                        ratio * si.1,
                        s * stiffness,
                        s * damping,
                        f64::MAX,
                    );
                }
                ElementKind::Brake { joint, .. } => {
                    let st = self.joint_state_at_forces(joint);
                    self.elements[i].evaluate_joints(st, (0.0, 0.0), dt);
                    let capacity = self.elements[i].outputs()[1];
                    if self.fold_of_joint[joint].is_some() {
                        // (only an uncommanded brake's wheel folds: nothing to apply)
                        continue;
                    }
                    // A released brake that never acted adds no motor row to Rapier's solver.
                    if capacity > 0.0 || self.brake_engaged[joint] {
                        self.brake_engaged[joint] = true;
                        self.set_joint_motor(joint, 0.0, 0.0, 0.0, BRAKE_DAMPING, capacity);
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// Samples the path-following driver (every `every` steps): the body's position, heading
    /// and forward speed give the steering-wheel command held until the next sample.
    fn run_driver(&mut self) {
        let Some(d) = &self.driver else { return };
        if self.steps % d.params.every.max(1) != 0 {
            return;
        }
        let body = d.params.body;
        let pose = self.link_pose(body);
        let x_axis = pose.rotation * Vector3::x();
        let psi = x_axis.y.atan2(x_axis.x);
        let (_, v) = self.point_state(body, &nalgebra::Point3::origin());
        let (_, v_ref) =
            self.point_state(body, &nalgebra::Point3::new(d.params.reference_m, 0.0, 0.0));
        let c = d.command(&super::driver::Observation {
            x: pose.translation.x,
            y: pose.translation.y,
            psi,
            u: v.dot(&x_axis),
            vy_ref: v_ref.y,
            yaw_rate: self.link_angvel(body).z,
        });
        if let Some(d) = self.driver.as_mut() {
            d.command_rad = c;
        }
    }

    /// The path-following driver's last steering-wheel command, rad (`None` without one).
    pub fn driver_command(&self) -> Option<f64> {
        self.driver.as_ref().map(|d| d.command_rad)
    }

    /// Sets Rapier's force-based motor on one-DoF joint `j` (impulse joint or multibody link):
    /// F = stiffness (target − q) + damping (target_rate − q̇), solved implicitly by Rapier.
    fn set_joint_motor(
        &mut self,
        j: usize,
        target: f64,
        rate: f64,
        stiffness: f64,
        damping: f64,
        max_force: f64,
    ) {
        use rapier3d_f64::prelude::{JointAxis, MotorModel};
        if self.fold_of_joint[j].is_some() {
            // (no Rapier joint: folding leaves out joints that servos and couplings drive)
            return;
        }
        let jt = &self.model.joints[j];
        let axis = if jt.kind == crate::model::JointKind::Prismatic {
            JointAxis::LinX
        } else {
            JointAxis::AngX
        };
        if let Some(h) = self.tree_impulse[j] {
            if let Some(ij) = self.impulse_joints.get_mut(h, true) {
                ij.data
                    .set_motor_model(axis, MotorModel::ForceBased)
                    .set_motor(axis, target, rate, stiffness, damping)
                    .set_motor_max_force(axis, max_force);
            }
        } else {
            let h = self.bodies[self.link_body[jt.child]].handle;
            if let Some(id) = self.multibody_joints.rigid_body_link(h).copied() {
                if let Some(mb) = self.multibody_joints.get_multibody_mut(id.multibody) {
                    if let Some(link) = mb.link_mut(id.id) {
                        link.joint
                            .data
                            .set_motor_model(axis, MotorModel::ForceBased)
                            .set_motor(axis, target, rate, stiffness, damping)
                            .set_motor_max_force(axis, max_force);
                    }
                }
            }
        }
    }

    /// The coordinate and rate of one-DoF joint `j` from the bodies' states at force
    /// evaluation (the rates extrapolated as the elements see them).
    fn joint_state_at_forces(&self, j: usize) -> (f64, f64) {
        let jt = &self.model.joints[j];
        let body = |l: usize| &self.snap[self.link_body[l]];
        let (bp, bc) = (body(jt.parent), body(jt.child));
        let (pp, pc) = (
            bp.pose * self.link_offset[jt.parent],
            bc.pose * self.link_offset[jt.child],
        );
        let q = forward::joint_coordinates(jt, &pp, &pc)[0];
        let axis = (pp * jt.origin).rotation * jt.axis;
        if let Some(k) = self.fold_of_joint[j] {
            let extrapolate = self.steps > 0 || self.t > 0.0;
            return (q, self.spin_at_forces(k, extrapolate) - bp.w.dot(&axis));
        }
        let rate = if jt.kind == crate::model::JointKind::Prismatic {
            let x = pc.translation.vector;
            let vc = bc.v + bc.w.cross(&(x - bc.com));
            let vp = bp.v + bp.w.cross(&(x - bp.com));
            (vc - vp).dot(&axis)
        } else {
            (bc.w - bp.w).dot(&axis)
        };
        (q, rate)
    }

    /// A generalised force on one-DoF joint `j`: a torque about a revolute joint's axis or a
    /// force along a prismatic one (at the child's origin), on the child with the reaction on
    /// the parent.
    fn apply_joint_effort(&mut self, j: usize, effort: f64) {
        if self.fold_of_joint[j].is_some() {
            self.add_joint_torque(j, effort);
            return;
        }
        let jt = &self.model.joints[j];
        let axis = (self.link_pose(jt.parent) * jt.origin).rotation * jt.axis;
        let at = self.link_pose(jt.child).translation.vector;
        for (link, sign) in [(jt.child, 1.0), (jt.parent, -1.0)] {
            let b = &self.bodies[self.link_body[link]];
            if b.kind != BodyKind::Dynamic {
                continue;
            }
            let rb = &mut self.rigid_bodies[b.handle];
            if jt.kind == crate::model::JointKind::Prismatic {
                rb.add_force_at_point(to_rapier(&(axis * effort * sign)), to_rapier(&at), true);
            } else {
                rb.add_torque(to_rapier(&(axis * effort * sign)), true);
            }
        }
    }

    /// Fails with [`Error::Diverged`] when a body's state is not finite or runs away (a speed
    /// above 1000 m/s, a rate above 10⁴ rad/s or a position 1000 km out, of a dynamic body).
    pub(super) fn check_state(&self) -> Result<()> {
        for f in &self.folded {
            let name = &self.model.links[f.link].name;
            if !(f.spin.is_finite() && f.angle.is_finite()) {
                return Err(Error::Diverged {
                    t: self.t,
                    what: format!("folded wheel \"{name}\" has a non-finite spin"),
                });
            }
            if f.spin.abs() > 1e4 {
                return Err(Error::Diverged {
                    t: self.t,
                    what: format!(
                        "folded wheel \"{name}\" runs away (spin {:.3e} rad/s); try a smaller step",
                        f.spin
                    ),
                });
            }
        }
        for b in &self.bodies {
            let rb = &self.rigid_bodies[b.handle];
            let p = from_rapier(rb.translation());
            let v = from_rapier(rb.linvel());
            let w = from_rapier(rb.angvel());
            let name = &self.model.links[b.link].name;
            if !rb.is_enabled() {
                return Err(Error::Diverged {
                    t: self.t,
                    what: format!("Rapier disabled body \"{name}\" (non-finite state)"),
                });
            }
            if !(p
                .iter()
                .chain(v.iter())
                .chain(w.iter())
                .all(|x| x.is_finite()))
            {
                return Err(Error::Diverged {
                    t: self.t,
                    what: format!("link \"{name}\" has a non-finite position or velocity"),
                });
            }
            // Runaway: beyond anything a road vehicle's part does (1 km/s, 10^4 rad/s, 1000 km
            // from the origin), long before the state overflows; prescribed motion is the
            // scene's, not a divergence.
            if matches!(b.kind, BodyKind::Dynamic)
                && (p.norm() > 1e6 || v.norm() > 1e3 || w.norm() > 1e4)
            {
                return Err(Error::Diverged {
                    t: self.t,
                    what: format!(
                        "link \"{name}\" runs away (|x| = {:.3e} m, |v| = {:.3e} m/s, |ω| = {:.3e} rad/s); \
                         try a smaller step",
                        p.norm(),
                        v.norm(),
                        w.norm()
                    ),
                });
            }
        }
        Ok(())
    }
}
