//! Compliance (elasto-kinematic) K&C, as Adams/Car's static analyses: the pose of a suspension
//! under given wheel-centre and contact-patch loads with its springs and rubber bushings
//! deflecting.
//!
//! **Release.** A `truckdyn:bushing` between two bodies that a tree joint (revolute, universal,
//! ball, prismatic) or a `drake:ball_constraint` connects *releases* that joint: in the
//! compliance model ([`release`]) the joint becomes a six-freedom joint (the closure is dropped)
//! and the bushings between the two bodies carry what the joint carried. Every other joint and
//! closure stays rigid (ball joints, the rack's slide, the wheel spin). The kinematic sweeps and
//! Rapier use the rigid joints, so one file serves both.
//!
//! **Equilibrium.** Unknowns q (the solver's coordinates) and multipliers λ of the remaining
//! closures and the targets (held joints, prescribed heights) solve
//! Q(q) + G(q)ᵀ λ = 0, c(q) = 0, Q the generalised forces of the elements and loads
//! ([`super::forces`]), by Newton's method on the KKT system with the Jacobian ∂(Q + Gᵀλ)/∂q
//! from forward differences (kept while the residual falls tenfold per step, rebuilt
//! otherwise); the Newton matrix carries a 1e-6 relative stiffness on every coordinate so
//! that idle freedoms (a tie rod's spin between two ball ends) do not move (the equations are
//! unchanged: the solution stays exact), with a truncated SVD for redundant constraints. Converged when every generalised force is below
//! 1e-9 of the largest force in the problem and every constraint below 1e-12 m.
//!
//! **Axle sweeps** ([`compliance_sweep`]): the chassis fixed, the rack and the wheel spins held
//! (steering wheel locked, brakes on), gravity off. The *design load* of each wheel is the
//! vertical wheel-centre force that holds it at its design height (the springs' preloads at the
//! design pose, through the compliant linkage): the thesis's "fully loaded truck at driving
//! height". Sweeps: `bump` (the vertical force on each wheel centre, absolute), `roll` (the
//! design loads ∓ F left/right: positive lifts the left wheel relative to the chassis, as the
//! kinematic roll), and, at the design loads, `lateral` (+y at both contact patches), `braking`
//! (−x at both contact patches) and `aligning` (a torque about the vertical on both wheels).
//! Every row also has the rigid linkage's toe and camber at the same wheel-centre heights
//! (`kinematic_*`) and the difference (`compliance_*`): the elasto-kinematic part.

use super::characteristics::{contact_point, toe_camber, Axle};
use super::forces::{generalised_forces, Load};
use super::solver::{Solver, Target};
use super::sweep::SweepTable;
use crate::elements::{instantiate_all, Environment, ForceElement};
use crate::error::{Error, Result};
use crate::model::{ElementKind, JointKind, Model};
use nalgebra::{DMatrix, DVector, Point3, Vector3};

/// A model with the joints its bushings span released.
#[derive(Debug, Clone)]
pub struct Released {
    /// The compliance model.
    pub model: Model,
    /// Names of the tree joints made six-freedom joints.
    pub joints: Vec<String>,
    /// Names of the closures dropped.
    pub closures: Vec<String>,
}

/// The compliance model of `model`: each tree joint or ball constraint between two bodies that
/// a `truckdyn:bushing` connects is released (see the module documentation).
pub fn release(model: &Model) -> Released {
    let mut m = model.clone();
    let mut joints = Vec::new();
    let mut closures = Vec::new();
    let pairs: Vec<(usize, usize)> = model
        .elements
        .iter()
        .filter(|e| matches!(e.kind, ElementKind::Bushing { .. }))
        .map(|e| (e.a.link, e.b.link))
        .collect();
    let spans = |a: usize, b: usize| {
        pairs
            .iter()
            .any(|&(x, y)| (x, y) == (a, b) || (x, y) == (b, a))
    };
    for j in m.joints.iter_mut() {
        let movable = !matches!(j.kind, JointKind::Fixed | JointKind::Floating);
        if movable && spans(j.parent, j.child) {
            j.kind = JointKind::Floating;
            j.mimic = None;
            joints.push(j.name.clone());
        }
    }
    m.closures.retain(|c| {
        let keep = !spans(c.body_a, c.body_b);
        if !keep {
            closures.push(c.name.clone());
        }
        keep
    });
    Released {
        model: m,
        joints,
        closures,
    }
}

/// Why a static equilibrium was not found.
fn not_found(model: &Model, what: &str) -> Error {
    Error::Computation(format!("{}: static equilibrium: {what}", model.source))
}

/// Q + Gᵀλ, the constraint residuals c and their Jacobian G at configuration `s`.
fn residual(
    model: &Model,
    elements: &mut [Box<dyn ForceElement>],
    s: &Solver,
    loads: &[(Load, f64)],
    targets: &[Target],
    lambda: &DVector<f64>,
) -> (DVector<f64>, DVector<f64>, DMatrix<f64>) {
    let (c, g) = s.constraints(targets);
    (
        force_residual(model, elements, s, loads, targets, lambda),
        c,
        g,
    )
}

/// Q + Gᵀλ alone (for the finite differences: no constraint Jacobian is formed).
fn force_residual(
    model: &Model,
    elements: &mut [Box<dyn ForceElement>],
    s: &Solver,
    loads: &[(Load, f64)],
    targets: &[Target],
    lambda: &DVector<f64>,
) -> DVector<f64> {
    let n = s.dofs();
    let mut q = generalised_forces(
        model,
        s,
        elements,
        &Vector3::zeros(),
        &DVector::zeros(n),
        loads,
        false,
    );
    s.add_constraint_forces(&s.frames(), targets, lambda, &mut q);
    q
}

/// A static-equilibrium solver on a (compliance) model.
pub struct StaticSolver<'m> {
    model: &'m Model,
    solver: Solver<'m>,
    elements: Vec<Box<dyn ForceElement>>,
    lambda: DVector<f64>,
    jacobian: Option<DMatrix<f64>>,
    /// Newton iteration limit.
    pub max_iterations: usize,
}

/// What [`StaticSolver::solve`] found.
#[derive(Debug, Clone)]
pub struct Equilibrium {
    /// Newton iterations used.
    pub iterations: usize,
    /// Multipliers of the targets, in their order: the generalised force each target exerts
    /// (N for a height, N or N m for a held joint), positive along the coordinate.
    pub target_forces: Vec<f64>,
}

impl<'m> StaticSolver<'m> {
    /// A solver at the design configuration of `model`, its elements unloaded as declared.
    pub fn new(model: &'m Model) -> Self {
        let elements = instantiate_all(model, &Environment::default());
        StaticSolver {
            model,
            solver: Solver::new(model),
            elements,
            lambda: DVector::zeros(0),
            jacobian: None,
            max_iterations: 100,
        }
    }

    /// The configuration.
    pub fn solver(&self) -> &Solver<'m> {
        &self.solver
    }

    /// Solves for the equilibrium under `loads` with `targets` held, from the current
    /// configuration (a previous solution is a good start). On failure the configuration is
    /// restored.
    pub fn solve(&mut self, loads: &[(Load, f64)], targets: &[Target]) -> Result<Equilibrium> {
        let n = self.solver.dofs();
        let m = self.solver.constraints(targets).0.len();
        if self.lambda.len() != m {
            self.lambda = DVector::zeros(m);
            self.jacobian = None;
        }
        let saved = (self.solver.clone(), self.lambda.clone());
        // Force scale: the loads and the element forces at the start.
        let q0 = generalised_forces(
            self.model,
            &self.solver,
            &mut self.elements,
            &Vector3::zeros(),
            &DVector::zeros(n),
            &[],
            false,
        );
        let load_scale = loads.iter().fold(0.0f64, |a, (_, u)| a.max(u.abs()));
        let tol_f = 1e-9 * q0.amax().max(load_scale).max(1.0);
        let mut last = f64::INFINITY;
        for it in 0..=self.max_iterations {
            let (r, c, g) = residual(
                self.model,
                &mut self.elements,
                &self.solver,
                loads,
                targets,
                &self.lambda,
            );
            let (rf, rc) = (r.amax(), c.amax());
            if !(rf.is_finite() && rc.is_finite()) {
                break;
            }
            if rf <= tol_f && rc <= 1e-12 {
                return Ok(Equilibrium {
                    iterations: it,
                    target_forces: {
                        // One value per target: the multiplier of its first row.
                        let total: usize = targets.iter().map(|t| t.rows(self.model)).sum();
                        let mut row = m - total;
                        targets
                            .iter()
                            .map(|t| {
                                let v = self.lambda[row];
                                row += t.rows(self.model);
                                v
                            })
                            .collect()
                    },
                });
            }
            if it == self.max_iterations {
                break;
            }
            // The constraint rows G are exact at every step; the force Jacobian is kept while
            // the force residual falls tenfold per step.
            let norm = rf;
            if self.jacobian.is_none() || norm > 0.1 * last {
                self.jacobian = Some(self.jacobian_at(loads, targets, &r));
            }
            last = norm;
            let h = self.jacobian.as_ref().expect("just built");
            // KKT system with the constraint rows scaled to the stiffness (s = the largest
            // diagonal stiffness; λ = s λ'), so that the SVD's truncation sees comparable
            // singular values.
            let sc = (0..n).map(|i| h[(i, i)].abs()).fold(1.0f64, f64::max);
            let mut kkt = DMatrix::zeros(n + m, n + m);
            kkt.view_mut((0, 0), (n, n)).copy_from(h);
            kkt.view_mut((0, n), (n, m))
                .copy_from(&(g.transpose() * sc));
            kkt.view_mut((n, 0), (m, n)).copy_from(&(&g * sc));
            let mut rhs = DVector::zeros(n + m);
            rhs.rows_mut(0, n).copy_from(&(-&r));
            rhs.rows_mut(n, m).copy_from(&(-&c * sc));
            // A 1e-6 relative stiffness on every coordinate keeps idle freedoms (a tie rod's
            // spin) from taking the residual's noise as a step; it changes the Newton matrix,
            // not the equations, so the solution is exact. LU first; a truncated SVD (minimum
            // norm) when the constraints are redundant.
            let reg = 1e-6 * sc;
            for i in 0..n {
                kkt[(i, i)] -= reg;
            }
            let solved = kkt.clone().lu().solve(&rhs).filter(|x| {
                x.iter().all(|v| v.is_finite())
                    && (&kkt * x - &rhs).amax() <= 1e-8 * rhs.amax().max(1e-300)
            });
            let step = solved
                .or_else(|| {
                    let svd = kkt.svd(true, true);
                    let tol = 1e-10 * svd.singular_values.max().max(1e-300);
                    svd.solve(&rhs, tol).ok()
                })
                .map(|mut x| {
                    for k in 0..m {
                        x[n + k] *= sc;
                    }
                    x
                });
            let Some(step) = step else { break };
            let dq = step.rows(0, n).into_owned();
            let big = dq.amax();
            let scale = if big > 0.1 { 0.1 / big } else { 1.0 };
            self.solver.displace(&dq, scale);
            self.lambda += step.rows(n, m) * scale;
        }
        (self.solver, self.lambda) = saved;
        self.jacobian = None;
        Err(not_found(
            self.model,
            "Newton did not converge (a free body without support, a mechanism that cannot \
             carry the load, or a load too large for the linkage)",
        ))
    }

    /// ∂(Q + Gᵀλ)/∂q by forward differences.
    fn jacobian_at(
        &mut self,
        loads: &[(Load, f64)],
        targets: &[Target],
        r: &DVector<f64>,
    ) -> DMatrix<f64> {
        let n = self.solver.dofs();
        let h = 1e-7;
        let lambda = self.lambda.clone();
        let mut jac = DMatrix::zeros(n, n);
        let mut e = DVector::zeros(n);
        for i in 0..n {
            let mut s = self.solver.clone();
            e[i] = h;
            s.displace(&e, 1.0);
            e[i] = 0.0;
            let ri = force_residual(self.model, &mut self.elements, &s, loads, targets, &lambda);
            jac.set_column(i, &((ri - r) / h));
        }
        jac
    }
}

/// Which compliance sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ComplianceKind {
    /// Vertical force on each wheel centre (absolute), `force_n`.
    Bump,
    /// Design loads ∓ F (left, right), `roll_force_n`.
    Roll,
    /// Lateral force +y at both contact patches, `lateral_force_n`.
    Lateral,
    /// Braking force −x at both contact patches, `braking_force_n`.
    Braking,
    /// Torque about the vertical on both wheels, `aligning_torque_n_m`.
    Aligning,
}

impl ComplianceKind {
    /// The driver column's name.
    pub fn driver(&self) -> &'static str {
        match self {
            ComplianceKind::Bump => "force_n",
            ComplianceKind::Roll => "roll_force_n",
            ComplianceKind::Lateral => "lateral_force_n",
            ComplianceKind::Braking => "braking_force_n",
            ComplianceKind::Aligning => "aligning_torque_n_m",
        }
    }

    /// Default sweep (from, to, step) for design loads `f0` (N, mean of the two wheels).
    pub fn default_range(&self, f0: f64) -> (f64, f64, f64) {
        match self {
            ComplianceKind::Bump => (0.5 * f0, 1.5 * f0, 0.05 * f0),
            ComplianceKind::Roll | ComplianceKind::Lateral => (-0.5 * f0, 0.5 * f0, 0.05 * f0),
            ComplianceKind::Braking => (0.0, 0.8 * f0, 0.04 * f0),
            ComplianceKind::Aligning => (-2000.0, 2000.0, 200.0),
        }
    }
}

/// The columns of a compliance sweep, after the driver.
pub const COLUMNS: &[&str] = &[
    "travel_left_m",
    "travel_right_m",
    "toe_left_deg",
    "toe_right_deg",
    "total_toe_deg",
    "camber_left_deg",
    "camber_right_deg",
    "track_change_m",
    "kinematic_toe_left_deg",
    "kinematic_toe_right_deg",
    "kinematic_camber_left_deg",
    "kinematic_camber_right_deg",
    "compliance_toe_left_deg",
    "compliance_toe_right_deg",
    "compliance_camber_left_deg",
    "compliance_camber_right_deg",
    "wheel_load_left_n",
    "wheel_load_right_n",
];

/// The set-up of an axle's compliance sweeps: the released model, the held joints, the design
/// loads.
pub struct ComplianceRig {
    /// The compliance model.
    pub released: Released,
    /// Design load of each wheel (left, right), N.
    pub design_load: [f64; 2],
    targets: Vec<Target>,
    contact_in_wheel: [Point3<f64>; 2],
    vertical_in_wheel: [Vector3<f64>; 2],
}

impl ComplianceRig {
    /// Releases `model`, holds the rack and the wheel spins, and finds the design loads.
    pub fn new(model: &Model, axle: &Axle) -> Result<ComplianceRig> {
        let mut released = release(model);
        // The rig's wheel pads replace the road under the swept wheels: their tyre elements go
        // (a vehicle model's tyres carry its static load at the design pose; the rig applies
        // that load itself). Other tyres keep carrying their axles.
        released.model.elements.retain(|e| {
            !(matches!(e.kind, crate::model::ElementKind::Tyre(_))
                && (axle.wheels.contains(&e.a.link) || axle.wheels.contains(&e.b.link)))
        });
        let mut targets = vec![Target::Joint {
            joint: axle.rack,
            q: 0.0,
        }];
        for w in axle.wheels {
            if let Some(j) = model.parent_joint(w) {
                if model.joints[j].kind.dofs() == 1
                    && !released.joints.contains(&model.joints[j].name)
                {
                    targets.push(Target::Joint { joint: j, q: 0.0 });
                }
            }
        }
        targets.extend(axle.holds());
        let design = model.design_poses();
        let contact_in_wheel = [0, 1].map(|i| {
            let p = &design[axle.wheels[i]];
            p.inverse() * Point3::from(contact_point(p, axle.radius[i]))
        });
        let vertical_in_wheel =
            [0, 1].map(|i| design[axle.wheels[i]].rotation.inverse() * Vector3::z());
        let mut rig = ComplianceRig {
            released,
            design_load: [0.0; 2],
            targets,
            contact_in_wheel,
            vertical_in_wheel,
        };
        let mut st = StaticSolver::new(&rig.released.model);
        let mut t = rig.targets.clone();
        t.extend(axle.targets([0.0, 0.0], 0.0).into_iter().take(2)); // the wheel heights
        let eq = st.solve(&[], &t)?;
        let k = eq.target_forces.len();
        rig.design_load = [eq.target_forces[k - 2], eq.target_forces[k - 1]];
        Ok(rig)
    }

    /// The loads of sweep `kind` at driver value `v`.
    pub fn loads(&self, axle: &Axle, kind: ComplianceKind, v: f64) -> Vec<(Load, f64)> {
        let up = |i: usize| Load::Force {
            link: axle.wheels[i],
            point: Point3::origin(),
            direction: Vector3::z(),
        };
        let at_contact = |i: usize, d: Vector3<f64>| Load::Force {
            link: axle.wheels[i],
            point: self.contact_in_wheel[i],
            direction: d,
        };
        let f0 = self.design_load;
        let mut l = match kind {
            ComplianceKind::Bump => return vec![(up(0), v), (up(1), v)],
            ComplianceKind::Roll => return vec![(up(0), f0[0] - v), (up(1), f0[1] + v)],
            _ => vec![(up(0), f0[0]), (up(1), f0[1])],
        };
        for i in 0..2 {
            l.push(match kind {
                ComplianceKind::Lateral => (at_contact(i, Vector3::y()), v),
                ComplianceKind::Braking => (at_contact(i, -Vector3::x()), v),
                _ => (
                    Load::LinkTorque {
                        link: axle.wheels[i],
                        axis: self.vertical_in_wheel[i],
                    },
                    v,
                ),
            });
        }
        l
    }
}

/// Runs a compliance sweep of `axle` (on `model`, the rigid file) over `values` of the driver.
pub fn compliance_sweep(
    model: &Model,
    axle: &Axle,
    kind: ComplianceKind,
    values: &[f64],
) -> Result<(SweepTable, ComplianceRig)> {
    let rig = ComplianceRig::new(model, axle)?;
    let table = sweep_on(model, axle, &rig, kind, values)?;
    Ok((table, rig))
}

/// [`compliance_sweep`] on a rig already set up.
pub fn sweep_on(
    model: &Model,
    axle: &Axle,
    rig: &ComplianceRig,
    kind: ComplianceKind,
    values: &[f64],
) -> Result<SweepTable> {
    let mut st = StaticSolver::new(&rig.released.model);
    let mut kin = Solver::new(model);
    kin.solve(&axle.targets([0.0, 0.0], 0.0))
        .map_err(|e| Error::Computation(format!("{}: design position: {e}", model.source)))?;
    let design_track = {
        let p = kin.poses();
        contact_point(&p[axle.wheels[0]], axle.radius[0]).y
            - contact_point(&p[axle.wheels[1]], axle.radius[1]).y
    };
    let mut columns = vec![kind.driver().to_string()];
    columns.extend(COLUMNS.iter().map(|s| s.to_string()));
    let mut rows = Vec::with_capacity(values.len());
    let sides = [1.0, -1.0];
    for &v in values {
        if !v.is_finite() {
            return Err(Error::Input(format!(
                "{} = {v} is not finite",
                kind.driver()
            )));
        }
        let loads = rig.loads(axle, kind, v);
        st.solve(&loads, &rig.targets)
            .map_err(|e| Error::Computation(format!("{} = {v}: {e}", kind.driver())))?;
        let poses = st.solver().poses();
        let mut travel = [0.0; 2];
        let mut tc = [(0.0, 0.0); 2];
        let mut contact_y = [0.0; 2];
        for i in 0..2 {
            let p = &poses[axle.wheels[i]];
            travel[i] = p.translation.z - axle.design_z[i];
            tc[i] = toe_camber(p, sides[i]);
            contact_y[i] = contact_point(p, axle.radius[i]).y;
        }
        kin.solve(&axle.targets(travel, 0.0)).map_err(|e| {
            Error::Computation(format!(
                "{}: {} = {v}: the rigid linkage at the same wheel travel: {e}",
                model.source,
                kind.driver()
            ))
        })?;
        let kp = kin.poses();
        let kc = [0, 1].map(|i| toe_camber(&kp[axle.wheels[i]], sides[i]));
        let wheel_load = match kind {
            ComplianceKind::Bump => [v, v],
            ComplianceKind::Roll => [rig.design_load[0] - v, rig.design_load[1] + v],
            _ => rig.design_load,
        };
        let row = vec![
            v,
            travel[0],
            travel[1],
            tc[0].0,
            tc[1].0,
            tc[0].0 + tc[1].0,
            tc[0].1,
            tc[1].1,
            (contact_y[0] - contact_y[1]) - design_track,
            kc[0].0,
            kc[1].0,
            kc[0].1,
            kc[1].1,
            tc[0].0 - kc[0].0,
            tc[1].0 - kc[1].0,
            tc[0].1 - kc[0].1,
            tc[1].1 - kc[1].1,
            wheel_load[0],
            wheel_load[1],
        ];
        if let Some(bad) = row.iter().position(|x| !x.is_finite()) {
            return Err(Error::Computation(format!(
                "{} = {v}: {} is not finite",
                kind.driver(),
                columns[bad]
            )));
        }
        rows.push(row);
    }
    Ok(SweepTable {
        columns,
        rows,
        warnings: Vec::new(),
    })
}
