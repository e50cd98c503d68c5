//! A generic loop-closure position solver for any [`Model`]: unknowns are the joint coordinates,
//! equations are the ball constraints and prescribed drivers, solved by Newton–Raphson with an
//! analytic Jacobian and minimum-norm steps (SVD), so redundant constraints (planar linkages)
//! and idle freedoms (a tie rod's spin, a wheel's spin) are handled without special cases.
//!
//! Joint states: one scalar for revolute/continuous/prismatic joints; a rotation for ball
//! joints, updated by increments about the joint frame's axes; two angles (x then y) for
//! universal joints; translation + rotation for floating joints.

use crate::model::{forward, JointKind, Model, Pose};
use nalgebra::{DMatrix, DVector, Point3, Translation3, UnitQuaternion, Vector3};

/// A prescribed condition the solver satisfies besides the closures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// The z coordinate (root frame) of a link's frame origin, m.
    LinkZ {
        /// Link index.
        link: usize,
        /// Target z, m.
        z: f64,
    },
    /// A one-DoF joint's coordinate (rad or m).
    Joint {
        /// Joint index.
        joint: usize,
        /// Target coordinate.
        q: f64,
    },
    /// Every coordinate of a joint held where it is (its increments zero; one row per degree
    /// of freedom): the floating joint of a chassis whose suspension is swept, so that the
    /// wheels move and not the body they hang on.
    Hold {
        /// Joint index.
        joint: usize,
    },
}

impl Target {
    /// The number of equations (rows) this target adds.
    pub fn rows(&self, model: &Model) -> usize {
        match *self {
            Target::Hold { joint } => model.joints[joint].kind.dofs(),
            _ => 1,
        }
    }
}

/// Why a position could not be assembled.
#[derive(Debug, Clone, PartialEq)]
pub struct AssemblyError {
    /// Largest remaining residual, m (or rad/m for joint targets).
    pub residual: f64,
    /// Which equation it belongs to (closure or target name).
    pub equation: String,
    /// Newton iterations used.
    pub iterations: usize,
}

impl std::fmt::Display for AssemblyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the linkage cannot be assembled: residual {:.3e} at {} after {} iterations \
             (links too short, a target out of reach, or a singular pose)",
            self.residual, self.equation, self.iterations
        )
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum JState {
    Scalar(f64),
    Rot(UnitQuaternion<f64>),
    Uni(f64, f64),
    Free(Vector3<f64>, UnitQuaternion<f64>),
    Fixed,
}

/// The solver's configuration of a model.
#[derive(Debug, Clone)]
pub struct Solver<'m> {
    model: &'m Model,
    state: Vec<JState>,
    offset: Vec<usize>,
    ndof: usize,
    /// Ancestor joints of each link, root first.
    chain: Vec<Vec<usize>>,
    /// Convergence tolerance on every residual (m), default 1e-12.
    pub tol: f64,
    /// Newton iteration limit.
    pub max_iterations: usize,
}

/// The world poses of every link and joint frame at one configuration.
#[derive(Debug, Clone)]
pub struct Frames {
    /// World pose of each link.
    pub link: Vec<Pose>,
    /// World pose of each joint frame (parent pose × origin).
    pub joint: Vec<Pose>,
}

impl<'m> Solver<'m> {
    /// The design configuration (all coordinates zero).
    pub fn new(model: &'m Model) -> Self {
        let mut offset = Vec::with_capacity(model.joints.len());
        let mut ndof = 0;
        let state = model
            .joints
            .iter()
            .map(|j| {
                offset.push(ndof);
                ndof += j.kind.dofs();
                match j.kind {
                    JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => {
                        JState::Scalar(0.0)
                    }
                    JointKind::Ball => JState::Rot(UnitQuaternion::identity()),
                    JointKind::Universal => JState::Uni(0.0, 0.0),
                    JointKind::Floating => {
                        JState::Free(Vector3::zeros(), UnitQuaternion::identity())
                    }
                    JointKind::Fixed => JState::Fixed,
                }
            })
            .collect();
        let mut chain = vec![Vec::new(); model.links.len()];
        for (l, c) in chain.iter_mut().enumerate() {
            let mut cur = l;
            while let Some(j) = model.parent_joint(cur) {
                c.push(j);
                cur = model.joints[j].parent;
                if c.len() > model.joints.len() {
                    break;
                }
            }
            c.reverse();
        }
        Solver {
            model,
            state,
            offset,
            ndof,
            chain,
            tol: 1e-12,
            max_iterations: 60,
        }
    }

    /// The model.
    pub fn model(&self) -> &Model {
        self.model
    }

    /// Number of scalar unknowns.
    pub fn dofs(&self) -> usize {
        self.ndof
    }

    /// The coordinate of a one-DoF joint.
    pub fn coordinate(&self, joint: usize) -> Option<f64> {
        match self.state[joint] {
            JState::Scalar(q) => Some(q),
            _ => None,
        }
    }

    /// The motion of joint `j` in its current state. Scalar, universal and fixed joints are the
    /// model's own [`forward::joint_motion`]; ball and floating joints keep a quaternion here.
    fn motion(&self, j: usize) -> Pose {
        let jt = &self.model.joints[j];
        match self.state[j] {
            JState::Scalar(q) => forward::joint_motion(jt, &[q]),
            JState::Uni(a, b) => forward::joint_motion(jt, &[a, b]),
            JState::Fixed => Pose::identity(),
            JState::Rot(r) => Pose::from_parts(Translation3::identity(), r),
            JState::Free(t, r) => Pose::from_parts(Translation3::from(t), r),
        }
    }

    /// The link and joint frames at the current configuration.
    pub fn frames(&self) -> Frames {
        let (link, joint) = forward::tree_frames(self.model, |j| self.motion(j));
        Frames { link, joint }
    }

    /// The first of the solver's unknowns that belong to `joint` (its increments: one for a
    /// scalar joint, three rotation increments about the joint frame's axes for a ball, ...).
    pub fn offset(&self, joint: usize) -> usize {
        self.offset[joint]
    }

    /// Moves the configuration by the increments `d` (in the solver's unknowns) times `scale`.
    pub fn displace(&mut self, d: &DVector<f64>, scale: f64) {
        self.apply(d, scale);
    }

    /// The residuals of the closures and `targets` and their Jacobian (rows × dofs).
    pub fn constraints(&self, targets: &[Target]) -> (DVector<f64>, DMatrix<f64>) {
        let (r, j, _) = self.residual_and_jacobian(targets);
        (r, j)
    }

    /// d(point)/d(dofs) (3 × dofs) of a world point `p` fixed to `link`, at frames `f`.
    pub fn linear_jacobian(&self, f: &Frames, link: usize, p: &Vector3<f64>) -> DMatrix<f64> {
        self.point_jacobian(f, link, p)
    }

    /// d(angular velocity of `link`)/d(dof rates) (3 × dofs), at frames `f`.
    pub fn angular_jacobian(&self, f: &Frames, link: usize) -> DMatrix<f64> {
        let mut jac = DMatrix::zeros(3, self.ndof);
        for &j in &self.chain[link] {
            let jt = &self.model.joints[j];
            let rot = f.joint[j].rotation;
            let col = self.offset[j];
            let mut put = |k: usize, w: Vector3<f64>| {
                for r in 0..3 {
                    jac[(r, col + k)] += w[r];
                }
            };
            match self.state[j] {
                JState::Scalar(_) => {
                    if jt.kind != JointKind::Prismatic {
                        put(0, rot * jt.axis);
                    }
                }
                JState::Rot(_) => {
                    for k in 0..3 {
                        put(k, rot * Vector3::ith(k, 1.0));
                    }
                }
                JState::Uni(a, _) => {
                    put(0, rot * Vector3::x());
                    put(
                        1,
                        rot * (UnitQuaternion::from_scaled_axis(Vector3::x() * a) * Vector3::y()),
                    );
                }
                JState::Free(_, _) => {
                    for k in 0..3 {
                        put(3 + k, rot * Vector3::ith(k, 1.0));
                    }
                }
                JState::Fixed => {}
            }
        }
        jac
    }

    /// Adds the generalised forces of a force `force` at world point `p` of `link` and a torque
    /// `torque` on it (both world) to `q`: Jᵥ(p)ᵀ F + J_ωᵀ T, accumulated joint by joint along
    /// the link's chain without forming the Jacobians.
    pub fn add_wrench(
        &self,
        f: &Frames,
        link: usize,
        p: &Vector3<f64>,
        force: &Vector3<f64>,
        torque: &Vector3<f64>,
        q: &mut DVector<f64>,
    ) {
        for &j in &self.chain[link] {
            let jt = &self.model.joints[j];
            let fj = &f.joint[j];
            let r = p - fj.translation.vector;
            let col = self.offset[j];
            let rot_dof = |w: Vector3<f64>, r: &Vector3<f64>| w.cross(r).dot(force) + w.dot(torque);
            match self.state[j] {
                JState::Scalar(_) => {
                    let a = fj.rotation * jt.axis;
                    q[col] += if jt.kind == JointKind::Prismatic {
                        a.dot(force)
                    } else {
                        rot_dof(a, &r)
                    };
                }
                JState::Rot(_) => {
                    for k in 0..3 {
                        q[col + k] += rot_dof(fj.rotation * Vector3::ith(k, 1.0), &r);
                    }
                }
                JState::Uni(a, _) => {
                    let w1 = fj.rotation * Vector3::x();
                    let w2 = fj.rotation
                        * (UnitQuaternion::from_scaled_axis(Vector3::x() * a) * Vector3::y());
                    q[col] += rot_dof(w1, &r);
                    q[col + 1] += rot_dof(w2, &r);
                }
                JState::Free(_, _) => {
                    let rc = p - f.link[jt.child].translation.vector;
                    for k in 0..3 {
                        let e = fj.rotation * Vector3::ith(k, 1.0);
                        q[col + k] += e.dot(force);
                        q[col + 3 + k] += rot_dof(e, &rc);
                    }
                }
                JState::Fixed => {}
            }
        }
    }

    /// Adds Gᵀ λ to `q`: the generalised forces of the multipliers `lambda` of the closures,
    /// the mimics and `targets`, in the row order of [`Solver::constraints`] (a closure's three
    /// multipliers are a force on A at its point and the opposite force on B at its point).
    pub fn add_constraint_forces(
        &self,
        f: &Frames,
        targets: &[Target],
        lambda: &DVector<f64>,
        q: &mut DVector<f64>,
    ) {
        let m = self.model;
        let zero = Vector3::zeros();
        let mut row = 0;
        for c in &m.closures {
            let l = Vector3::new(lambda[row], lambda[row + 1], lambda[row + 2]);
            let pa = (f.link[c.body_a] * Point3::from(c.p_a.coords)).coords;
            let pb = (f.link[c.body_b] * Point3::from(c.p_b.coords)).coords;
            self.add_wrench(f, c.body_a, &pa, &l, &zero, q);
            self.add_wrench(f, c.body_b, &pb, &(-l), &zero, q);
            row += 3;
        }
        for (j, jt) in m.joints.iter().enumerate() {
            if let Some(mm) = jt.mimic {
                q[self.offset[j]] += lambda[row];
                q[self.offset[mm.joint]] -= mm.multiplier * lambda[row];
                row += 1;
            }
        }
        for t in targets {
            match *t {
                Target::LinkZ { link, .. } => {
                    let p = f.link[link].translation.vector;
                    self.add_wrench(f, link, &p, &(Vector3::z() * lambda[row]), &zero, q);
                }
                Target::Joint { joint, .. } => q[self.offset[joint]] += lambda[row],
                Target::Hold { joint } => {
                    for k in 0..m.joints[joint].kind.dofs() {
                        q[self.offset[joint] + k] += lambda[row + k];
                    }
                }
            }
            row += t.rows(m);
        }
    }

    /// World (root-frame) poses of all links.
    pub fn poses(&self) -> Vec<Pose> {
        self.frames().link
    }

    /// d(point)/d(dofs) (3 × dofs) of a point `p` (world) fixed to `link`.
    fn point_jacobian(&self, f: &Frames, link: usize, p: &Vector3<f64>) -> DMatrix<f64> {
        let mut jac = DMatrix::zeros(3, self.ndof);
        for &j in &self.chain[link] {
            let jt = &self.model.joints[j];
            let fj = &f.joint[j];
            let o = fj.translation.vector;
            let col = self.offset[j];
            let mut put = |k: usize, d: Vector3<f64>| {
                for r in 0..3 {
                    jac[(r, col + k)] += d[r];
                }
            };
            match self.state[j] {
                JState::Scalar(_) => {
                    let a = fj.rotation * jt.axis;
                    if jt.kind == JointKind::Prismatic {
                        put(0, a);
                    } else {
                        put(0, a.cross(&(p - o)));
                    }
                }
                JState::Rot(_) => {
                    for k in 0..3 {
                        let w = fj.rotation * Vector3::ith(k, 1.0);
                        put(k, w.cross(&(p - o)));
                    }
                }
                JState::Uni(a, _) => {
                    let w1 = fj.rotation * Vector3::x();
                    let w2 = fj.rotation
                        * (UnitQuaternion::from_scaled_axis(Vector3::x() * a) * Vector3::y());
                    put(0, w1.cross(&(p - o)));
                    put(1, w2.cross(&(p - o)));
                }
                JState::Free(_, _) => {
                    let c = f.link[jt.child].translation.vector;
                    for k in 0..3 {
                        let e = fj.rotation * Vector3::ith(k, 1.0);
                        put(k, e);
                        put(3 + k, e.cross(&(p - c)));
                    }
                }
                JState::Fixed => {}
            }
        }
        jac
    }

    fn apply(&mut self, d: &DVector<f64>, scale: f64) {
        for (j, s) in self.state.iter_mut().enumerate() {
            let o = self.offset[j];
            match s {
                JState::Scalar(q) => *q += scale * d[o],
                JState::Rot(r) => {
                    *r = UnitQuaternion::from_scaled_axis(
                        Vector3::new(d[o], d[o + 1], d[o + 2]) * scale,
                    ) * *r;
                }
                JState::Uni(a, b) => {
                    *a += scale * d[o];
                    *b += scale * d[o + 1];
                }
                JState::Free(t, r) => {
                    *t += Vector3::new(d[o], d[o + 1], d[o + 2]) * scale;
                    *r = UnitQuaternion::from_scaled_axis(
                        Vector3::new(d[o + 3], d[o + 4], d[o + 5]) * scale,
                    ) * *r;
                }
                JState::Fixed => {}
            }
        }
    }

    fn residual_and_jacobian(
        &self,
        targets: &[Target],
    ) -> (DVector<f64>, DMatrix<f64>, Vec<String>) {
        let m = self.model;
        let f = self.frames();
        let mimics: Vec<(usize, crate::model::Mimic)> = m
            .joints
            .iter()
            .enumerate()
            .filter_map(|(j, jt)| jt.mimic.map(|mm| (j, mm)))
            .collect();
        let rows =
            3 * m.closures.len() + mimics.len() + targets.iter().map(|t| t.rows(m)).sum::<usize>();
        let mut r = DVector::zeros(rows);
        let mut jac = DMatrix::zeros(rows, self.ndof);
        let mut names = Vec::with_capacity(rows);
        for (ci, c) in m.closures.iter().enumerate() {
            let pa = (f.link[c.body_a] * Point3::from(c.p_a.coords)).coords;
            let pb = (f.link[c.body_b] * Point3::from(c.p_b.coords)).coords;
            let e = pa - pb;
            for k in 0..3 {
                r[3 * ci + k] = e[k];
                names.push(format!("ball constraint \"{}\"", c.name));
            }
            let ja = self.point_jacobian(&f, c.body_a, &pa);
            let jb = self.point_jacobian(&f, c.body_b, &pb);
            jac.rows_mut(3 * ci, 3).copy_from(&(ja - jb));
        }
        // URDF <mimic>: q = multiplier · q_followed + offset.
        let base = 3 * m.closures.len();
        for (k, (j, mm)) in mimics.iter().enumerate() {
            let row = base + k;
            r[row] = self.coordinate(*j).unwrap_or(0.0)
                - mm.multiplier * self.coordinate(mm.joint).unwrap_or(0.0)
                - mm.offset;
            jac[(row, self.offset[*j])] += 1.0;
            jac[(row, self.offset[mm.joint])] -= mm.multiplier;
            names.push(format!("the mimic of joint \"{}\"", m.joints[*j].name));
        }
        let base = base + mimics.len();
        let mut row = base;
        for t in targets {
            match *t {
                Target::LinkZ { link, z } => {
                    let p = f.link[link].translation.vector;
                    r[row] = p.z - z;
                    let jp = self.point_jacobian(&f, link, &p);
                    jac.row_mut(row).copy_from(&jp.row(2));
                    names.push(format!("the height of link \"{}\"", m.links[link].name));
                }
                Target::Joint { joint, q } => {
                    r[row] = self.coordinate(joint).unwrap_or(0.0) - q;
                    jac[(row, self.offset[joint])] = 1.0;
                    names.push(format!(
                        "the coordinate of joint \"{}\"",
                        m.joints[joint].name
                    ));
                }
                Target::Hold { joint } => {
                    for k in 0..m.joints[joint].kind.dofs() {
                        jac[(row + k, self.offset[joint] + k)] = 1.0;
                        names.push(format!("joint \"{}\" held", m.joints[joint].name));
                    }
                }
            }
            row += t.rows(m);
        }
        (r, jac, names)
    }

    /// Solves the closures and `targets` from the current configuration (minimum-norm Newton
    /// steps). On failure the configuration is restored.
    pub fn solve(&mut self, targets: &[Target]) -> Result<usize, AssemblyError> {
        for t in targets {
            if let Target::Hold { joint } = *t {
                if joint >= self.state.len() {
                    return Err(AssemblyError {
                        residual: f64::INFINITY,
                        equation: format!("hold on joint #{joint}, which does not exist"),
                        iterations: 0,
                    });
                }
            }
            if let Target::Joint { joint, .. } = *t {
                if joint >= self.state.len() || self.coordinate(joint).is_none() {
                    return Err(AssemblyError {
                        residual: f64::INFINITY,
                        equation: format!("target on joint #{joint}, which is not a one-DoF joint"),
                        iterations: 0,
                    });
                }
            }
        }
        let saved = self.state.clone();
        let mut last = (f64::INFINITY, String::new());
        for it in 0..=self.max_iterations {
            let (r, jac, names) = self.residual_and_jacobian(targets);
            let (imax, rmax) = r.iter().enumerate().fold((0, 0.0f64), |(i, m), (k, v)| {
                if v.abs() > m {
                    (k, v.abs())
                } else {
                    (i, m)
                }
            });
            if !rmax.is_finite() {
                break;
            }
            last = (rmax, names.get(imax).cloned().unwrap_or_default());
            if rmax <= self.tol {
                return Ok(it);
            }
            if it == self.max_iterations {
                break;
            }
            let Some(step) = least_norm_step(&jac, &r) else {
                break;
            };
            // Limit the step (0.2 rad or 0.2 m per coordinate) for robustness far from a solution.
            let big = step.amax();
            let scale = if big > 0.2 { 0.2 / big } else { 1.0 };
            self.apply(&step, scale);
        }
        self.state = saved;
        Err(AssemblyError {
            residual: last.0,
            equation: last.1,
            iterations: self.max_iterations,
        })
    }
}

/// The minimum-norm solution of J δ = −r: δ = −Jᵀ (J Jᵀ + ε I)⁻¹ r by Cholesky (ε relative
/// 1e-14, enough for the redundant rows of planar linkages), falling back to the SVD.
fn least_norm_step(jac: &DMatrix<f64>, r: &DVector<f64>) -> Option<DVector<f64>> {
    let mut jjt = jac * jac.transpose();
    let scale = (0..jjt.nrows())
        .map(|i| jjt[(i, i)])
        .fold(0.0f64, f64::max)
        .max(1e-300);
    for i in 0..jjt.nrows() {
        jjt[(i, i)] += 1e-14 * scale;
    }
    if let Some(ch) = jjt.cholesky() {
        let y = ch.solve(&(-r));
        let step = jac.transpose() * y;
        // Accept when it actually solves the linear system (no lost redundancy).
        let res = jac * &step + r;
        if res.amax() <= 1e-6 * r.amax().max(1e-300) || res.amax() < 1e-15 {
            return Some(step);
        }
    }
    let svd = jac.clone().svd(true, true);
    let smax = svd.singular_values.max();
    svd.solve(&(-r), 1e-10 * smax.max(1e-300)).ok()
}

impl Solver<'_> {
    /// One linearised (Newton) step towards `targets` from the current configuration: for a
    /// small change of the targets from a solved configuration this is accurate to second order
    /// (used for the finite-difference characteristics).
    pub fn linear_step(&mut self, targets: &[Target]) -> bool {
        let (r, jac, _) = self.residual_and_jacobian(targets);
        match least_norm_step(&jac, &r) {
            Some(step) => {
                self.apply(&step, 1.0);
                true
            }
            None => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{load_str, LoadOptions};

    #[test]
    fn four_bar_assembles_and_a_short_link_is_reported() {
        // Planar four-bar with revolute joints about y and a redundant ball closure.
        let urdf = |rocker: f64| {
            format!(
                r#"<robot name="fb" xmlns:drake="http://drake.mit.edu">
  <link name="g"/>
  <link name="crank"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="coupler"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="rocker"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="a" type="continuous"><parent link="g"/><child link="crank"/><axis xyz="0 1 0"/></joint>
  <joint name="b" type="continuous"><parent link="crank"/><child link="coupler"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/></joint>
  <joint name="d" type="continuous"><parent link="g"/><child link="rocker"/><origin xyz="0.8 0 0"/><axis xyz="0 1 0"/></joint>
  <drake:ball_constraint><drake:ball_constraint_body_A name="coupler"/><drake:ball_constraint_body_B name="rocker"/>
    <drake:ball_constraint_p_AP value="0.49 0 -0.4998999899979995"/><drake:ball_constraint_p_BQ value="-0.01 0 {}"/></drake:ball_constraint>
</robot>"#,
                -rocker
            )
        };
        let m = load_str(
            &urdf(0.4998999899979995),
            "fb.urdf",
            &LoadOptions::default(),
        )
        .unwrap();
        let mut s = Solver::new(&m);
        // Drive the crank to 0.4 rad: the closure is re-assembled to 1e-12 m.
        s.solve(&[Target::Joint { joint: 0, q: 0.4 }]).unwrap();
        let p = s.poses();
        let c = &m.closures[0];
        let gap = (p[c.body_a] * c.p_a - p[c.body_b] * c.p_b).norm();
        assert!(gap < 1e-11, "{gap}");
        // Rocker 0.1 m long cannot reach: a clear error.
        let short = load_str(&urdf(0.1), "fb.urdf", &LoadOptions::default()).unwrap();
        let e = Solver::new(&short)
            .solve(&[Target::Joint { joint: 0, q: 0.0 }])
            .unwrap_err();
        assert!(
            e.to_string().contains("cannot be assembled") && e.residual > 0.1,
            "{e}"
        );
    }
}
