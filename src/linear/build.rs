//! The linearisation itself (see the module documentation).

use super::output::{self, Eval};
use super::{rows_of, LinearModel};
use crate::elements::{instantiate_all, Environment, ForceElement};
use crate::error::{Error, Result};
use crate::kinematics::forces::{self, Load};
use crate::kinematics::solver::{Frames, Solver, Target};
use crate::model::{JointKind, Model};
use nalgebra::{DMatrix, DVector, Point3, Vector3};

/// An input of the linear model.
#[derive(Debug, Clone, PartialEq)]
pub enum LinearInput {
    /// The commanded force of a semi-active damper (element index), N.
    Command(usize),
    /// The coordinate of a driven joint, m or rad (its rate enters B_rate).
    Joint(usize),
    /// A force of unit magnitude along `direction` (world) at `point` of `link`, N.
    Force {
        /// Link index.
        link: usize,
        /// Point in the link frame.
        point: Point3<f64>,
        /// Unit direction, world.
        direction: Vector3<f64>,
    },
    /// A torque about a revolute or continuous joint's axis, N m.
    Torque(usize),
    /// A torque on a link about a link-fixed unit axis, N m (no reaction).
    LinkTorque {
        /// Link index.
        link: usize,
        /// Unit axis in the link frame.
        axis: Vector3<f64>,
    },
}

/// An output of the linear model.
#[derive(Debug, Clone, PartialEq)]
pub enum LinearOutput {
    /// World position of a link point, one axis (0 = x).
    Position(usize, Point3<f64>, usize),
    /// World velocity of a link point, one axis.
    Velocity(usize, Point3<f64>, usize),
    /// World acceleration of a link point, one axis.
    Acceleration(usize, Point3<f64>, usize),
    /// A scalar joint's coordinate.
    Joint(usize),
    /// Channel `k` of an element.
    Element(usize, usize),
}

/// What to linearise.
#[derive(Debug, Clone)]
pub struct LinearizeSpec {
    /// Gravity, m/s².
    pub gravity: [f64; 3],
    /// Driven joints and their coordinates at the linearisation point (t = 0).
    pub driven: Vec<(usize, f64)>,
    /// Inputs, with names.
    pub inputs: Vec<(String, LinearInput)>,
    /// Outputs, with names.
    pub outputs: Vec<(String, LinearOutput)>,
    /// Largest reduced force accepted at the equilibrium, N (or N m).
    pub tolerance: f64,
}

/// The reduced model's configuration machinery.
pub(super) struct Reducer<'m> {
    pub model: &'m Model,
    pub solver: Solver<'m>,
    pub elements: Vec<Box<dyn ForceElement>>,
    pub gravity: Vector3<f64>,
    /// Driven joints and their current coordinates.
    pub driven: Vec<(usize, f64)>,
    /// Independent coordinates: (joint, solver column).
    pub indep: Vec<(usize, usize)>,
    /// Dependent columns.
    pub dep: Vec<usize>,
    /// Driven columns.
    pub driven_cols: Vec<usize>,
    pub n: usize,
}

impl<'m> Reducer<'m> {
    fn targets(&self) -> Vec<Target> {
        let mut t: Vec<Target> = self
            .driven
            .iter()
            .map(|&(joint, q)| Target::Joint { joint, q })
            .collect();
        for &(j, _) in &self.indep {
            if let Some(q) = self.solver.coordinate(j) {
                t.push(Target::Joint { joint: j, q });
            }
        }
        t
    }

    /// Closure rows only.
    fn closure_jacobian(&self) -> DMatrix<f64> {
        self.solver.constraints(&[]).1
    }

    /// T (n × m) and t_r (n × driven) at the current configuration.
    pub fn bases(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let g = self.closure_jacobian();
        let n = self.n;
        let m = self.indep.len();
        let mut t = DMatrix::zeros(n, m);
        let mut tr = DMatrix::zeros(n, self.driven_cols.len());
        for (k, &(_, c)) in self.indep.iter().enumerate() {
            t[(c, k)] = 1.0;
        }
        for (k, &c) in self.driven_cols.iter().enumerate() {
            tr[(c, k)] = 1.0;
        }
        if !self.dep.is_empty() && g.nrows() > 0 {
            let gd = DMatrix::from_fn(g.nrows(), self.dep.len(), |i, j| g[(i, self.dep[j])]);
            let gi = DMatrix::from_fn(g.nrows(), m, |i, j| g[(i, self.indep[j].1)]);
            let gr = DMatrix::from_fn(g.nrows(), self.driven_cols.len(), |i, j| {
                g[(i, self.driven_cols[j])]
            });
            let svd = gd.svd(true, true);
            let tol = 1e-12 * svd.singular_values.max().max(1e-300);
            let td = svd
                .solve(&(-gi), tol)
                .unwrap_or_else(|_| DMatrix::zeros(self.dep.len(), m));
            let trd = svd
                .solve(&(-gr), tol)
                .unwrap_or_else(|_| DMatrix::zeros(self.dep.len(), self.driven_cols.len()));
            for (r, &c) in self.dep.iter().enumerate() {
                for k in 0..m {
                    t[(c, k)] = td[(r, k)];
                }
                for k in 0..self.driven_cols.len() {
                    tr[(c, k)] = trd[(r, k)];
                }
            }
        }
        (t, tr)
    }

    /// Moves by δz (independent) and δr (driven) and re-assembles.
    pub fn move_by(&mut self, dz: &DVector<f64>, dr: &DVector<f64>) -> Result<()> {
        let (t, tr) = self.bases();
        let d = &t * dz + &tr * dr;
        self.solver.displace(&d, 1.0);
        for (k, v) in self.driven.iter_mut().enumerate() {
            v.1 += dr[k];
        }
        let targets = self.targets();
        self.solver
            .solve(&targets)
            .map_err(|e| Error::Computation(format!("linearisation: {e}")))?;
        Ok(())
    }

    /// The coordinate and rate of one-DoF joint `j` at solver rates `qd`.
    pub(super) fn joint_state(&self, f: &Frames, j: usize, qd: &DVector<f64>) -> (f64, f64) {
        forces::joint_state(&self.solver, f, j, qd)
    }

    /// Generalised forces Q (n) at the current configuration, rates `qd` and inputs `u`.
    pub fn forces(&mut self, qd: &DVector<f64>, inputs: &[(LinearInput, f64)]) -> DVector<f64> {
        let loads: Vec<(Load, f64)> = inputs
            .iter()
            .filter_map(|(inp, u)| {
                let l = match inp {
                    LinearInput::Command(e) => Load::ElementForce(*e),
                    LinearInput::Force {
                        link,
                        point,
                        direction,
                    } => Load::Force {
                        link: *link,
                        point: *point,
                        direction: *direction,
                    },
                    LinearInput::Torque(j) => Load::JointTorque(*j),
                    LinearInput::LinkTorque { link, axis } => Load::LinkTorque {
                        link: *link,
                        axis: *axis,
                    },
                    LinearInput::Joint(_) => return None,
                };
                Some((l, *u))
            })
            .collect();
        forces::generalised_forces(
            self.model,
            &self.solver,
            &mut self.elements,
            &self.gravity,
            qd,
            &loads,
            true,
        )
    }

    /// The reduced forces Tᵀ Q at rates `qd` and inputs `u`.
    pub fn reduced(&mut self, qd: &DVector<f64>, inputs: &[(LinearInput, f64)]) -> DVector<f64> {
        let (t, _) = self.bases();
        t.transpose() * self.forces(qd, inputs)
    }

    /// The mass matrix M (n × n) at the current configuration.
    pub fn mass(&self) -> DMatrix<f64> {
        let f = self.solver.frames();
        let mut m = DMatrix::zeros(self.n, self.n);
        for (l, link) in self.model.links.iter().enumerate() {
            let Some(i) = link.inertial else { continue };
            let pose = f.link[l] * i.origin;
            let jv = self.solver.linear_jacobian(&f, l, &pose.translation.vector);
            let jw = self.solver.angular_jacobian(&f, l);
            let r = pose.rotation.to_rotation_matrix();
            let iw = r.matrix() * i.inertia * r.matrix().transpose();
            let iw = DMatrix::from_fn(3, 3, |a, b| iw[(a, b)]);
            m += jv.transpose() * &jv * i.mass + jw.transpose() * iw * &jw;
        }
        m
    }
}

/// The reduced model at its static equilibrium: stiffness K, damping C and mass M_z in the
/// independent coordinates, the velocity bases T and T_r there, and the reducer (for
/// Jacobians of outputs).
pub(super) struct Equilibrium<'m> {
    pub red: Reducer<'m>,
    pub k: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub mz: DMatrix<f64>,
    pub t: DMatrix<f64>,
    pub tr: DMatrix<f64>,
    pub residual: f64,
    pub iterations: usize,
}

/// Finds the static equilibrium of `model` (Newton on the reduced forces) and linearises its
/// forces there: the core shared by [`linearize`] and [`super::modes`].
pub(super) fn equilibrium<'m>(
    model: &'m Model,
    env: &Environment,
    spec: &LinearizeSpec,
) -> Result<Equilibrium<'m>> {
    let mut solver = Solver::new(model);
    solver.max_iterations = 100;
    let n = solver.dofs();
    let pins: Vec<Target> = spec
        .driven
        .iter()
        .map(|&(joint, q)| Target::Joint { joint, q })
        .collect();
    solver.solve(&pins).map_err(|e| {
        Error::Computation(format!("{}: assembling the design pose: {e}", model.source))
    })?;
    // Elements at their design configuration.
    let elements: Vec<Box<dyn ForceElement>> = instantiate_all(model, env);
    // Coordinate partition.
    let driven_cols: Vec<usize> = spec.driven.iter().map(|&(j, _)| solver.offset(j)).collect();
    let g = solver.constraints(&[]).1;
    let mut order: Vec<(usize, usize, bool)> = Vec::new(); // (joint, column, scalar)
    for (j, jt) in model.joints.iter().enumerate() {
        let o = solver.offset(j);
        for k in 0..jt.kind.dofs() {
            if !driven_cols.contains(&(o + k)) {
                order.push((j, o + k, jt.kind.dofs() == 1));
            }
        }
    }
    order.sort_by_key(|&(_, c, scalar)| (scalar, c));
    let mut dep = Vec::new();
    let mut rank = 0;
    if g.nrows() > 0 {
        for &(_, c, _) in &order {
            let mut cols = dep.clone();
            cols.push(c);
            let sub = DMatrix::from_fn(g.nrows(), cols.len(), |i, k| g[(i, cols[k])]);
            let r = sub
                .clone()
                .svd(false, false)
                .rank(1e-9 * sub.amax().max(1e-300));
            if r > rank {
                rank = r;
                dep.push(c);
            }
        }
    }
    let mut indep: Vec<(usize, usize)> = order
        .iter()
        .filter(|(_, c, _)| !dep.contains(c))
        .map(|&(j, c, _)| (j, c))
        .collect();
    indep.sort_by_key(|&(_, c)| c);
    let mut red = Reducer {
        model,
        solver,
        elements,
        gravity: Vector3::from(spec.gravity),
        driven: spec.driven.clone(),
        indep,
        dep,
        driven_cols,
        n,
    };
    let m = red.indep.len();
    if m == 0 {
        return Err(Error::Input(format!(
            "{}: the model has no degree of freedom left to linearise",
            model.source
        )));
    }
    let zero_in: Vec<(LinearInput, f64)> = Vec::new();
    let zeros_n = DVector::zeros(n);
    let zeros_r = DVector::zeros(red.driven.len());
    // Stiffness by central differences of the reduced forces.
    let h = H;
    let stiffness = |red: &mut Reducer| -> Result<DMatrix<f64>> {
        let mut k = DMatrix::zeros(m, m);
        let saved = red.solver.clone();
        for c in 0..m {
            let mut dz = DVector::zeros(m);
            dz[c] = h;
            red.move_by(&dz, &zeros_r)?;
            let fp = red.reduced(&DVector::zeros(n), &[]);
            red.solver = saved.clone();
            red.move_by(&(-dz), &zeros_r)?;
            let fm = red.reduced(&DVector::zeros(n), &[]);
            red.solver = saved.clone();
            k.set_column(c, &(-(fp - fm) / (2.0 * h)));
        }
        Ok(k)
    };
    // Static equilibrium: Newton on Tᵀ Q(q(z)) = 0.
    let mut iterations = 0;
    let mut residual = red.reduced(&zeros_n, &zero_in).amax();
    let scale = red.forces(&zeros_n, &zero_in).amax().max(1.0);
    let tol = spec.tolerance.max(1e-9 * scale);
    while residual > tol && iterations < 50 {
        iterations += 1;
        let k = stiffness(&mut red)?;
        let q = red.reduced(&zeros_n, &zero_in);
        let svd = k.svd(true, true);
        let st = 1e-10 * svd.singular_values.max().max(1e-300);
        let step = svd
            .solve(&q, st)
            .map_err(|e| Error::Computation(format!("equilibrium: {e}")))?;
        // Damped step: halve until the residual drops.
        let saved = red.solver.clone();
        let mut alpha = 1.0;
        loop {
            red.move_by(&(&step * alpha), &zeros_r)?;
            let r = red.reduced(&zeros_n, &zero_in).amax();
            if r < residual || alpha < 1e-3 {
                residual = r;
                break;
            }
            red.solver = saved.clone();
            alpha *= 0.5;
        }
    }
    if !(residual <= tol.max(1e-6 * scale)) {
        return Err(Error::Computation(format!(
            "{}: no static equilibrium found: a reduced force of {residual:.3e} is left after \
             {iterations} Newton steps (a free body without support, or a mechanism that \
             cannot carry the load)",
            model.source
        )));
    }
    // The linear model at the equilibrium.
    let k = stiffness(&mut red)?;
    let (t, tr) = red.bases();
    let mz = t.transpose() * red.mass() * &t;
    // Damping: −Tᵀ ∂Q/∂q̇ T by central differences in the rates.
    let mut c = DMatrix::zeros(m, m);
    for col in 0..m {
        let qd = t.column(col) * HV;
        let fp = t.transpose() * red.forces(&qd, &zero_in);
        let fm = t.transpose() * red.forces(&(-&qd), &zero_in);
        c.set_column(col, &(-(fp - fm) / (2.0 * HV)));
    }
    Ok(Equilibrium {
        red,
        k,
        c,
        mz,
        t,
        tr,
        residual,
        iterations,
    })
}

/// A = [0 I; −M⁻¹K −M⁻¹C] for x = [δz; ż].
pub(super) fn state_matrix(
    minv: &DMatrix<f64>,
    k: &DMatrix<f64>,
    c: &DMatrix<f64>,
) -> DMatrix<f64> {
    let m = k.nrows();
    let mut a = DMatrix::zeros(2 * m, 2 * m);
    for i in 0..m {
        a[(i, m + i)] = 1.0;
    }
    a.view_mut((m, 0), (m, m)).copy_from(&(-minv * k));
    a.view_mut((m, m), (m, m)).copy_from(&(-minv * c));
    a
}

/// Step of the central differences in the coordinates (m or rad).
const H: f64 = 1e-6;
/// Step of the central differences in the rates (m/s or rad/s).
const HV: f64 = 1e-6;

/// Linearises `model` about its static equilibrium (see the module documentation).
pub fn linearize(model: &Model, env: &Environment, spec: &LinearizeSpec) -> Result<LinearModel> {
    let Equilibrium {
        mut red,
        k,
        c,
        mz,
        t,
        tr,
        residual,
        iterations,
    } = equilibrium(model, env, spec)?;
    let m = red.indep.len();
    let n = red.n;
    let (h, hv) = (H, HV);
    let zero_in: Vec<(LinearInput, f64)> = Vec::new();
    let zeros_n = DVector::zeros(n);
    let minv = mz.clone().try_inverse().ok_or_else(|| {
        Error::Computation(format!(
            "{}: the reduced mass matrix is singular (a coordinate without inertia)",
            model.source
        ))
    })?;
    // Inputs.
    let ni = spec.inputs.len();
    let mut bq = DMatrix::zeros(m, ni); // reduced forces per unit input
    let mut bq_rate = DMatrix::zeros(m, ni);
    let saved = red.solver.clone();
    for (col, (_, inp)) in spec.inputs.iter().enumerate() {
        match inp {
            LinearInput::Joint(j) => {
                let r =
                    red.driven.iter().position(|d| d.0 == *j).ok_or_else(|| {
                        Error::Input("a joint input must be a driven joint".into())
                    })?;
                let mut dr = DVector::zeros(red.driven.len());
                dr[r] = h;
                let driven0 = red.driven.clone();
                red.move_by(&zeros_m(m), &dr)?;
                let fp = red.reduced(&zeros_n, &zero_in);
                red.solver = saved.clone();
                red.driven = driven0.clone();
                red.move_by(&zeros_m(m), &(-dr))?;
                let fm = red.reduced(&zeros_n, &zero_in);
                red.solver = saved.clone();
                red.driven = driven0;
                bq.set_column(col, &((fp - fm) / (2.0 * h)));
                let qd = tr.column(r) * hv;
                let fp = t.transpose() * red.forces(&qd, &zero_in);
                let fm = t.transpose() * red.forces(&(-&qd), &zero_in);
                bq_rate.set_column(col, &((fp - fm) / (2.0 * hv)));
            }
            other => {
                let fp = t.transpose() * red.forces(&zeros_n, &[(other.clone(), 1.0)]);
                let f0 = t.transpose() * red.forces(&zeros_n, &zero_in);
                bq.set_column(col, &(fp - f0));
            }
        }
    }
    let nx = 2 * m;
    let a = state_matrix(&minv, &k, &c);
    let mut b = DMatrix::zeros(nx, ni);
    let mut b_rate = DMatrix::zeros(nx, ni);
    b.view_mut((m, 0), (m, ni)).copy_from(&(&minv * &bq));
    b_rate
        .view_mut((m, 0), (m, ni))
        .copy_from(&(&minv * &bq_rate));
    // Outputs.
    let eval = Eval {
        t: &t,
        tr: &tr,
        a: &a,
        b: &b,
        b_rate: &b_rate,
    };
    let mut outputs: Vec<(String, LinearOutput)> = spec.outputs.clone();
    let mut extra = Vec::new();
    for (name, inp) in &spec.inputs {
        if let LinearInput::Command(e) = inp {
            let base = name.trim_end_matches("_command_n");
            let s = &model.elements[*e];
            extra.push((
                format!("{base}_v_body_m_s"),
                LinearOutput::Velocity(s.b.link, Point3::from(s.b.pose.translation.vector), 2),
            ));
            extra.push((
                format!("{base}_v_wheel_m_s"),
                LinearOutput::Velocity(s.a.link, Point3::from(s.a.pose.translation.vector), 2),
            ));
        }
    }
    outputs.extend(extra);
    let (cm, dm, dm_rate) = output::matrices(&mut red, &eval, &outputs, &spec.inputs)?;
    let units = |j: usize| {
        if model.joints[j].kind == JointKind::Prismatic {
            "m"
        } else {
            "rad"
        }
    };
    let mut states: Vec<String> = red
        .indep
        .iter()
        .map(|&(j, c)| {
            let jt = &model.joints[j];
            if jt.kind.dofs() == 1 {
                format!("{}_{}", jt.name, units(j))
            } else {
                format!("{}_{}_rad", jt.name, c - red.solver.offset(j))
            }
        })
        .collect();
    let rates: Vec<String> = states
        .iter()
        .map(|s| {
            if let Some(b) = s.strip_suffix("_rad") {
                format!("{b}_rad_s")
            } else {
                format!("{}_s", s)
            }
        })
        .collect();
    states.extend(rates);
    let coordinates = red
        .indep
        .iter()
        .map(|&(j, _)| {
            (
                model.joints[j].name.clone(),
                red.solver.coordinate(j).unwrap_or(0.0),
            )
        })
        .collect();
    Ok(LinearModel {
        name: model.name.clone(),
        states,
        coordinates,
        inputs: spec.inputs.iter().map(|(n, _)| n.clone()).collect(),
        outputs: outputs.iter().map(|(n, _)| n.clone()).collect(),
        a: rows_of(&a),
        b: rows_of(&b),
        b_rate: rows_of(&b_rate),
        c: rows_of(&cm),
        d: rows_of(&dm),
        d_rate: rows_of(&dm_rate),
        equilibrium_residual: residual,
        equilibrium_iterations: iterations,
        cab_accel: None,
        tyre_force: Vec::new(),
        deflection: Vec::new(),
    })
}

fn zeros_m(m: usize) -> DVector<f64> {
    DVector::zeros(m)
}
