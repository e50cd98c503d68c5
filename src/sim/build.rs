//! Building the Rapier world from a model (see the mapping in [`super::world`]).

use super::convert::{from_rapier, pose_from_rapier, pose_to_rapier, to_rapier};
use super::world::{Body, BodyKind, Simulation};
use super::{Driver, InitialJoint, JointMode, Load, Setup, SolverSettings, WheelMode};
use crate::elements::Wrench;
use crate::error::{Error, Result};
use crate::model::forward::{self, JointCoords};
use crate::model::{JointKind, Model, Pose};
use nalgebra::Vector3;
use rapier3d_f64::prelude::*;

/// The rotation that takes Rapier's joint axis (local x) onto the URDF axis of a one-axis
/// joint (identity for the others), as a pose to append to the URDF joint frame.
pub(super) fn joint_axis_frame(j: &crate::model::Joint) -> Pose {
    let rot = match j.kind {
        JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => {
            nalgebra::UnitQuaternion::rotation_between(&Vector3::x(), &j.axis).unwrap_or_else(
                || {
                    // axis = −x: half turn about z.
                    nalgebra::UnitQuaternion::from_axis_angle(
                        &Vector3::z_axis(),
                        std::f64::consts::PI,
                    )
                },
            )
        }
        _ => nalgebra::UnitQuaternion::identity(),
    };
    Pose::from_parts(nalgebra::Translation3::identity(), rot)
}

fn mass_props(model: &Model, link: usize, offset: &Pose) -> Option<MassProperties> {
    let i = model.links[link].inertial?;
    mass_props_with(model, link, offset, &i.inertia)
}

/// Mass properties of `link` at `offset` in its body with `inertia` (about the centre of mass,
/// in the inertial frame) in place of its own.
fn mass_props_with(
    model: &Model,
    link: usize,
    offset: &Pose,
    inertia: &nalgebra::Matrix3<f64>,
) -> Option<MassProperties> {
    let i = model.links[link].inertial?;
    let local = offset * i.origin;
    // Inertia about the COM in the body frame: R I Rᵀ.
    let r = local.rotation.to_rotation_matrix();
    let ib = r.matrix() * inertia * r.matrix().transpose();
    let m = rapier3d_f64::math::Matrix::from_cols_array(&[
        ib[(0, 0)],
        ib[(1, 0)],
        ib[(2, 0)],
        ib[(0, 1)],
        ib[(1, 1)],
        ib[(2, 1)],
        ib[(0, 2)],
        ib[(1, 2)],
        ib[(2, 2)],
    ]);
    Some(MassProperties::with_inertia_matrix(
        to_rapier(&local.translation.vector),
        i.mass,
        m,
    ))
}

impl Simulation {
    /// Builds the world at the design pose on a flat road at z = 0, then applies `initial`
    /// joint coordinates.
    pub fn new(
        model: Model,
        settings: SolverSettings,
        drivers: Vec<Driver>,
        loads: Vec<Load>,
        initial: &[InitialJoint],
    ) -> Result<Simulation> {
        Self::with_setup(
            model,
            settings,
            Setup {
                drivers,
                loads,
                initial: initial.to_vec(),
                ..Setup::default()
            },
        )
    }

    /// Builds the world at the design pose with its inputs and surroundings, then applies the
    /// initial joint coordinates.
    pub fn with_setup(model: Model, settings: SolverSettings, setup: Setup) -> Result<Simulation> {
        let Setup {
            drivers,
            loads,
            torques,
            link_torques,
            servos,
            brakes,
            driver,
            root_motion,
            initial,
            environment,
            controllers,
            initial_speed_m_s,
            speed_control,
        } = setup;
        for sv in &servos {
            let j = &model.joints[sv.joint];
            let ok = sv.stiffness >= 0.0
                && sv.damping >= 0.0
                && sv.stiffness.is_finite()
                && sv.damping.is_finite();
            if j.kind.dofs() != 1 || !ok {
                return Err(Error::Input(format!(
                    "servo on joint \"{}\": needs a revolute, continuous or prismatic joint and a finite, non-negative stiffness and damping",
                    j.name
                )));
            }
        }
        if let Some(t) = link_torques.iter().find(|t| {
            t.link >= model.links.len()
                || !(t.axis.norm() > 1e-12)
                || !t.axis.iter().all(|x| x.is_finite())
        }) {
            return Err(Error::Input(format!(
                "torque on link {}: needs a link of the model and a non-zero axis",
                t.link
            )));
        }
        if let Some(sc) = &speed_control {
            for &j in &sc.joints {
                let jt = &model.joints[j];
                if !matches!(jt.kind, JointKind::Revolute | JointKind::Continuous) {
                    return Err(Error::Input(format!(
                        "speed control on joint \"{}\": only revolute and continuous joints take a torque",
                        jt.name
                    )));
                }
            }
            let ok = [sc.target_m_s, sc.kp, sc.ki, sc.max_torque]
                .iter()
                .all(|x| x.is_finite())
                && sc.max_torque > 0.0
                && sc.kp >= 0.0
                && sc.ki >= 0.0
                && !sc.joints.is_empty();
            if !ok {
                return Err(Error::Input(
                    "speed control: target, gains and the torque limit must be finite, the gains non-negative, the limit positive, and at least one joint given".into(),
                ));
            }
        }
        for t in &torques {
            let j = &model.joints[t.joint];
            if !matches!(j.kind, JointKind::Revolute | JointKind::Continuous) {
                return Err(Error::Input(format!(
                    "torque on joint \"{}\": only revolute and continuous joints take a torque",
                    j.name
                )));
            }
        }
        let initial = &initial[..];
        if !(settings.dt > 0.0 && settings.dt.is_finite()) {
            return Err(Error::Input(format!(
                "time step dt = {} s must be positive",
                settings.dt
            )));
        }
        if settings.iterations == 0 || settings.substeps == 0 {
            return Err(Error::Input(
                "solver iterations and substeps must be at least 1".into(),
            ));
        }
        let nl = model.links.len();
        // Initial coordinates.
        let mut q: JointCoords = forward::zero_coords(&model);
        for ij in initial {
            let j = &model.joints[ij.joint];
            if j.kind.dofs() != 1 {
                return Err(Error::Input(format!(
                    "initial condition on joint \"{}\": only one-DoF joints take an initial value",
                    j.name
                )));
            }
            q[ij.joint][0] = ij.q;
        }
        for d in &drivers {
            let j = &model.joints[d.joint];
            if j.kind.dofs() != 1 {
                return Err(Error::Input(format!(
                    "prescribed motion on joint \"{}\": only revolute, continuous and prismatic joints can be driven",
                    j.name
                )));
            }
            q[d.joint][0] = (d.q)(0.0);
        }
        if let Some(j) = model.joints.iter().find(|j| j.mimic.is_some()) {
            return Err(Error::model(
                j.at.clone(),
                format!("joint \"{}\"", j.name),
                "<mimic> couplings are not enforced in the Rapier world yet: remove the <mimic> to simulate the joint as free (the kinematic tools enforce it)",
            ));
        }
        let world_poses = forward::link_poses(&model, &q);
        let fold = if settings.wheels == WheelMode::Folded {
            super::wheel_spin::foldable_wheels(
                &model,
                &drivers,
                &servos,
                &brakes,
                &settings.impulse_joints,
            )
        } else {
            vec![false; model.joints.len()]
        };

        // Group links joined by fixed joints (and folded wheels) into bodies.
        let mut link_body = vec![usize::MAX; nl];
        let mut link_offset = vec![Pose::identity(); nl];
        let mut heads: Vec<usize> = Vec::new();
        let mut folded = Vec::new();
        for &l in &model.order {
            match model.parent_joint(l) {
                Some(ji) if model.joints[ji].kind == JointKind::Fixed => {
                    let j = &model.joints[ji];
                    link_body[l] = link_body[j.parent];
                    link_offset[l] = link_offset[j.parent] * j.origin;
                }
                Some(ji) if fold[ji] => {
                    let j = &model.joints[ji];
                    link_body[l] = link_body[j.parent];
                    let base = link_offset[j.parent] * j.origin;
                    link_offset[l] = base * forward::joint_motion(j, &q[ji]);
                    let (inertia, _) = super::wheel_spin::spin_inertia(&model, l, &j.axis);
                    folded.push(super::wheel_spin::FoldedWheel::new(
                        ji, l, base, j, inertia, q[ji][0],
                    ));
                }
                _ => {
                    link_body[l] = heads.len();
                    heads.push(l);
                }
            }
        }
        let driven: Vec<usize> = drivers.iter().map(|d| d.joint).collect();
        for d in &drivers {
            let j = &model.joints[d.joint];
            if link_body[j.parent] != link_body[model.root] {
                return Err(Error::Input(format!(
                    "prescribed motion on joint \"{}\": its parent link \"{}\" must be fixed to the ground",
                    j.name, model.links[j.parent].name
                )));
            }
        }

        let mut rigid_bodies = RigidBodySet::new();
        let mut bodies = Vec::with_capacity(heads.len());
        // each body's inertia about its centre of mass in its frame (folded wheels' carriers)
        let mut body_inertia = vec![nalgebra::Matrix3::<f64>::zeros(); heads.len()];
        for (bi, &head) in heads.iter().enumerate() {
            let kind = if bi == link_body[model.root] {
                if root_motion.is_some() {
                    BodyKind::Kinematic
                } else {
                    BodyKind::Fixed
                }
            } else if model
                .parent_joint(head)
                .is_some_and(|ji| driven.contains(&ji))
            {
                BodyKind::Kinematic
            } else {
                BodyKind::Dynamic
            };
            let builder = match kind {
                BodyKind::Fixed => RigidBodyBuilder::fixed(),
                BodyKind::Kinematic => RigidBodyBuilder::kinematic_position_based(),
                BodyKind::Dynamic => RigidBodyBuilder::dynamic(),
            };
            let mut mp: Option<MassProperties> = None;
            for l in (0..nl).filter(|&l| link_body[l] == bi) {
                let props = match model.parent_joint(l) {
                    Some(ji) if fold[ji] => {
                        let (_, transverse) =
                            super::wheel_spin::spin_inertia(&model, l, &model.joints[ji].axis);
                        mass_props_with(&model, l, &link_offset[l], &transverse)
                    }
                    _ => mass_props(&model, l, &link_offset[l]),
                };
                if let Some(m) = props {
                    mp = Some(match mp {
                        Some(acc) => acc + m,
                        None => m,
                    });
                }
            }
            if kind == BodyKind::Dynamic {
                let ok = mp.as_ref().is_some_and(|m| {
                    let i = m.principal_inertia();
                    m.mass() > 0.0 && i.x > 0.0 && i.y > 0.0 && i.z > 0.0
                });
                if !ok {
                    let link = &model.links[head];
                    let joint = model
                        .parent_joint(head)
                        .map(|j| format!(" (it moves on joint \"{}\")", model.joints[j].name))
                        .unwrap_or_default();
                    return Err(Error::model(
                        link.at.clone(),
                        format!("link \"{}\"", link.name),
                        format!(
                            "a dynamic run needs a positive mass and inertia for every moving body{joint}: give the link (or a link fixed to it) an <inertial>"
                        ),
                    ));
                }
            }
            let mut builder = builder
                .pose(pose_to_rapier(&world_poses[head]))
                .can_sleep(false)
                .enabled_rotations(true, true, true);
            if let Some(m) = mp {
                let im = m.reconstruct_inertia_matrix();
                body_inertia[bi] = nalgebra::Matrix3::from_fn(|r, c| im.col(c)[r]);
                builder = builder.additional_mass_properties(m);
            }
            let handle = rigid_bodies.insert(builder.build());
            bodies.push(Body {
                handle,
                kind,
                link: head,
            });
        }

        let mut params = IntegrationParameters {
            dt: settings.dt / settings.substeps as f64,
            num_solver_iterations: settings.iterations,
            num_internal_pgs_iterations: settings.pgs_iterations.max(1),
            num_internal_stabilization_iterations: settings.stabilization_iterations,
            warmstart_joints: settings.warmstart_joints,
            // Rapier caps body speeds at 400 m/s by default; a diverging run would then creep
            // on at the cap instead of failing the divergence check. No cap: physics decides.
            normalized_max_linear_velocity: f64::MAX,
            ..IntegrationParameters::default()
        };
        params.normalized_allowed_linear_error = settings.allowed_error_m;

        let mut impulse_joints = ImpulseJointSet::new();
        let mut multibody_joints = MultibodyJointSet::new();
        let mut tree_impulse = vec![None; model.joints.len()];
        for &l in &model.order {
            let Some(ji) = model.parent_joint(l) else {
                continue;
            };
            let j = &model.joints[ji];
            if matches!(j.kind, JointKind::Fixed | JointKind::Floating) || fold[ji] {
                continue;
            }
            let (bp, bc) = (link_body[j.parent], link_body[j.child]);
            if driven.contains(&ji) {
                continue; // kinematic body, moved by its driver
            }
            let rot_pose = joint_axis_frame(j);
            let frame1 = link_offset[j.parent] * j.origin * rot_pose;
            let frame2 = link_offset[j.child] * rot_pose;
            let locked = match j.kind {
                JointKind::Revolute | JointKind::Continuous => JointAxesMask::LOCKED_REVOLUTE_AXES,
                JointKind::Prismatic => JointAxesMask::LOCKED_PRISMATIC_AXES,
                JointKind::Ball => JointAxesMask::LOCKED_SPHERICAL_AXES,
                JointKind::Universal => JointAxesMask::LIN_AXES | JointAxesMask::ANG_Z,
                JointKind::Fixed | JointKind::Floating => unreachable!(),
            };
            let mut g = GenericJointBuilder::new(locked)
                .local_frame1(pose_to_rapier(&frame1))
                .local_frame2(pose_to_rapier(&frame2))
                .contacts_enabled(false)
                .build();
            if let Some([lo, hi]) = j.limits {
                let axis = if j.kind == JointKind::Prismatic {
                    JointAxis::LinX
                } else {
                    JointAxis::AngX
                };
                g.set_limits(axis, [lo, hi]);
            }
            let (h1, h2) = (bodies[bp].handle, bodies[bc].handle);
            // Impulse joints where a multibody cannot go: Rapier's multibody has no two-angle
            // joint, and a multibody rooted on a kinematic (driven) body does not follow it.
            let use_impulse = settings.joints == JointMode::Impulse
                || settings.impulse_joints.iter().any(|n| n == &j.name)
                || j.kind == JointKind::Universal
                || bodies[bp].kind == BodyKind::Kinematic;
            if use_impulse {
                tree_impulse[ji] = Some(impulse_joints.insert(h1, h2, g, true));
            } else if multibody_joints.insert(h1, h2, g, true).is_none() {
                return Err(Error::Computation(format!(
                    "Rapier refused multibody joint \"{}\"; try solver.joints = \"impulse\"",
                    j.name
                )));
            }
        }
        // Rapier multibody joints carry default damping; the model's joints are ideal.
        let mb_indices: Vec<_> = multibody_joints
            .multibodies()
            .map(|m| m.root().rigid_body_handle())
            .collect();
        for h in mb_indices {
            if let Some(id) = multibody_joints.rigid_body_link(h).copied() {
                if let Some(mb) = multibody_joints.get_multibody_mut(id.multibody) {
                    mb.damping_mut().fill(0.0);
                }
            }
        }

        let mut closure_joints = Vec::new();
        for c in &model.closures {
            let (ba, bb) = (link_body[c.body_a], link_body[c.body_b]);
            if ba == bb {
                return Err(Error::model(
                    c.at.clone(),
                    format!("ball constraint \"{}\"", c.name),
                    format!(
                        "links \"{}\" and \"{}\" are one rigid body (joined by fixed joints): the constraint closes no loop",
                        model.links[c.body_a].name, model.links[c.body_b].name
                    ),
                ));
            }
            let pa = link_offset[c.body_a] * c.p_a;
            let pb = link_offset[c.body_b] * c.p_b;
            let g = GenericJointBuilder::new(JointAxesMask::LOCKED_SPHERICAL_AXES)
                .local_anchor1(to_rapier(&pa.coords))
                .local_anchor2(to_rapier(&pb.coords))
                .contacts_enabled(false)
                .build();
            closure_joints.push(impulse_joints.insert(
                bodies[ba].handle,
                bodies[bb].handle,
                g,
                true,
            ));
        }

        // Element defaults (free lengths) refer to the design pose, not the initial one.
        let elements = crate::elements::instantiate_all(&model, &environment);
        let nel = elements.len();

        let mut sim = Simulation {
            gravity: Vector::new(
                settings.gravity[0],
                settings.gravity[1],
                settings.gravity[2],
            ),
            settings,
            params,
            pipeline: PhysicsPipeline::new(),
            islands: IslandManager::new(),
            broad_phase: DefaultBroadPhase::default(),
            narrow_phase: NarrowPhase::new(),
            rigid_bodies,
            colliders: ColliderSet::new(),
            impulse_joints,
            multibody_joints,
            soft_bodies: SoftBodySet::new(),
            ccd: CCDSolver::new(),
            bodies,
            fold_of_link: (0..nl)
                .map(|l| folded.iter().position(|f| f.link == l))
                .collect(),
            fold_of_joint: (0..model.joints.len())
                .map(|j| folded.iter().position(|f| f.joint == j))
                .collect(),
            folded,
            link_body,
            link_offset,
            elements,
            wrenches: vec![Wrench::default(); nel],
            closure_joints,
            tree_impulse,
            drivers,
            loads,
            torques,
            link_torques,
            servos,
            brake_inputs: brakes,
            driver,
            brake_engaged: vec![false; model.joints.len()],
            root_motion,
            controllers,
            speed_control,
            snap: Vec::new(),
            prev_vel: Vec::new(),
            is_tyre: model
                .elements
                .iter()
                .map(|e| matches!(e.kind, crate::model::ElementKind::Tyre(_)))
                .collect(),
            timings: super::StepTimings::default(),
            profiling: false,
            t: 0.0,
            steps: 0,
            model,
        };
        if let Some(v) = initial_speed_m_s {
            if !v.is_finite() {
                return Err(Error::Input(format!("initial speed {v} m/s is not finite")));
            }
            // Free bodies (children of floating joints) move at v along x; the bodies below them
            // follow through set_initial's propagation.
            for (ji, j) in sim.model.joints.iter().enumerate() {
                let _ = ji;
                if j.kind == JointKind::Floating {
                    let h = sim.bodies[sim.link_body[j.child]].handle;
                    sim.rigid_bodies[h].set_linvel(to_rapier(&Vector3::new(v, 0.0, 0.0)), true);
                }
            }
        }
        sim.set_initial(initial, &q)?;
        sim.start_folded_wheels(initial, &body_inertia);
        sim.apply_forces(0.0)?;
        Ok(sim)
    }

    fn set_initial(&mut self, initial: &[InitialJoint], q: &JointCoords) -> Result<()> {
        // Multibody coordinates: Rapier recomputes body poses from them. First let Rapier
        // settle each multibody's root type (fixed root: no free root DoFs), which renumbers
        // the generalised coordinates.
        let roots: Vec<RigidBodyHandle> = self
            .multibody_joints
            .multibodies()
            .map(|m| m.root().rigid_body_handle())
            .collect();
        for h in roots {
            if let Some(id) = self.multibody_joints.rigid_body_link(h).copied() {
                if let Some(mb) = self.multibody_joints.get_multibody_mut(id.multibody) {
                    mb.forward_kinematics(&self.rigid_bodies, true);
                }
            }
        }
        let mut touched = Vec::new();
        for (ji, j) in self.model.joints.iter().enumerate() {
            if self.tree_impulse[ji].is_some()
                || j.kind.dofs() != 1
                || self.fold_of_joint[ji].is_some()
            {
                continue;
            }
            let h = self.bodies[self.link_body[j.child]].handle;
            let Some(id) = self.multibody_joints.rigid_body_link(h).copied() else {
                continue;
            };
            let qdot = initial
                .iter()
                .find(|i| i.joint == ji)
                .map(|i| i.qdot)
                .unwrap_or(0.0);
            let Some(mb) = self.multibody_joints.get_multibody_mut(id.multibody) else {
                continue;
            };
            let Some(link) = mb.link(id.id) else { continue };
            let dof = link.assembly_id();
            let ndofs = mb.ndofs();
            let mut disp = vec![0.0; ndofs];
            disp[dof] = q[ji][0];
            if q[ji][0] != 0.0 {
                mb.apply_displacements(&disp);
            }
            mb.generalized_velocity_mut()[dof] = qdot;
            touched.push(id.multibody);
        }
        touched.sort_by_key(|m| m.0);
        touched.dedup();
        for m in touched {
            if let Some(mb) = self.multibody_joints.get_multibody_mut(m) {
                mb.forward_kinematics(&self.rigid_bodies, true);
                mb.update_rigid_bodies(&mut self.rigid_bodies, true);
            }
        }
        // Impulse-joint children: rigid-body velocities propagated down the tree from the
        // parents' (joint rates default to 0), about the bodies' centres of mass.
        let com_of = |rb: &RigidBody| {
            pose_from_rapier(rb.position())
                * nalgebra::Point3::from(from_rapier(rb.local_center_of_mass()))
        };
        for &l in &self.model.order {
            let Some(ji) = self.model.parent_joint(l) else {
                continue;
            };
            let j = &self.model.joints[ji];
            if self.link_body[l] == self.link_body[j.parent] || self.tree_impulse[ji].is_none() {
                continue;
            }
            let qdot = initial
                .iter()
                .find(|i| i.joint == ji)
                .map(|i| i.qdot)
                .unwrap_or(0.0);
            let parent = &self.rigid_bodies[self.bodies[self.link_body[j.parent]].handle];
            let (pv, pw) = (from_rapier(parent.linvel()), from_rapier(parent.angvel()));
            let pcom = com_of(parent).coords;
            let ppos = pose_from_rapier(parent.position());
            let child_h = self.bodies[self.link_body[l]].handle;
            let com = com_of(&self.rigid_bodies[child_h]).coords;
            let frame = ppos * self.link_offset[j.parent] * j.origin;
            let axis_w = frame.rotation * j.axis;
            let (mut v, mut w) = (pv + pw.cross(&(com - pcom)), pw);
            match j.kind {
                JointKind::Prismatic => v += axis_w * qdot,
                JointKind::Revolute | JointKind::Continuous => {
                    w += axis_w * qdot;
                    v += (axis_w * qdot).cross(&(com - frame.translation.vector));
                }
                _ => {}
            }
            let child = &mut self.rigid_bodies[child_h];
            child.set_linvel(to_rapier(&v), true);
            child.set_angvel(to_rapier(&w), true);
        }
        Ok(())
    }
}
