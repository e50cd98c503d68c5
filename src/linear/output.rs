//! The output rows (C, D, D_rate) of the linear model.

use super::build::{LinearInput, LinearOutput, Reducer};
use crate::elements::AttachmentState;
use crate::error::{Error, Result};
use crate::model::ElementKind;
use nalgebra::{DMatrix, DVector, Vector3};

/// The pieces of the linear model the outputs need.
pub(super) struct Eval<'a> {
    pub t: &'a DMatrix<f64>,
    pub tr: &'a DMatrix<f64>,
    pub a: &'a DMatrix<f64>,
    pub b: &'a DMatrix<f64>,
    pub b_rate: &'a DMatrix<f64>,
}

/// C (outputs × states), D and D_rate (outputs × inputs).
pub(super) fn matrices(
    red: &mut Reducer,
    ev: &Eval,
    outputs: &[(String, LinearOutput)],
    inputs: &[(String, LinearInput)],
) -> Result<(DMatrix<f64>, DMatrix<f64>, DMatrix<f64>)> {
    let m = ev.t.ncols();
    let (no, ni) = (outputs.len(), inputs.len());
    let mut c = DMatrix::zeros(no, 2 * m);
    let mut d = DMatrix::zeros(no, ni);
    let mut d_rate = DMatrix::zeros(no, ni);
    // The driven-joint column of each joint input.
    let driven: Vec<usize> = red.driven.iter().map(|x| x.0).collect();
    let joint_col = |j: usize| driven.iter().position(|&x| x == j);
    let f = red.solver.frames();
    for (row, (name, out)) in outputs.iter().enumerate() {
        match out {
            LinearOutput::Position(l, p, ax)
            | LinearOutput::Velocity(l, p, ax)
            | LinearOutput::Acceleration(l, p, ax) => {
                let w = (f.link[*l] * p).coords;
                let jv = red.solver.linear_jacobian(&f, *l, &w);
                let jt = jv.row(*ax) * ev.t; // 1 × m
                let jr = jv.row(*ax) * ev.tr; // 1 × driven
                match out {
                    LinearOutput::Position(..) => {
                        c.view_mut((row, 0), (1, m)).copy_from(&jt);
                        for (k, (_, inp)) in inputs.iter().enumerate() {
                            if let LinearInput::Joint(j) = inp {
                                if let Some(r) = joint_col(*j) {
                                    d[(row, k)] = jr[r];
                                }
                            }
                        }
                    }
                    LinearOutput::Velocity(..) => {
                        c.view_mut((row, m), (1, m)).copy_from(&jt);
                        for (k, (_, inp)) in inputs.iter().enumerate() {
                            if let LinearInput::Joint(j) = inp {
                                if let Some(r) = joint_col(*j) {
                                    d_rate[(row, k)] = jr[r];
                                }
                            }
                        }
                    }
                    _ => {
                        let a_low = ev.a.rows(m, m);
                        c.row_mut(row).copy_from(&(&jt * a_low));
                        d.row_mut(row).copy_from(&(&jt * ev.b.rows(m, m)));
                        d_rate.row_mut(row).copy_from(&(&jt * ev.b_rate.rows(m, m)));
                    }
                }
            }
            LinearOutput::Joint(j) => {
                let col = red.solver.offset(*j);
                c.view_mut((row, 0), (1, m)).copy_from(&ev.t.row(col));
                for (k, (_, inp)) in inputs.iter().enumerate() {
                    if let LinearInput::Joint(jj) = inp {
                        if let Some(r) = joint_col(*jj) {
                            d[(row, k)] = ev.tr[(col, r)];
                        }
                    }
                }
            }
            LinearOutput::Element(e, ch) => {
                element_row(red, ev, *e, *ch, inputs, row, &mut c, &mut d, &mut d_rate)
                    .map_err(|err| err.context(format!("linear output `{name}`")))?
            }
        }
    }
    Ok((c, d, d_rate))
}

/// One element channel, by central differences (semi-active dampers: from the line geometry,
/// their force being the command input).
#[allow(clippy::too_many_arguments)]
fn element_row(
    red: &mut Reducer,
    ev: &Eval,
    e: usize,
    ch: usize,
    inputs: &[(String, LinearInput)],
    row: usize,
    c: &mut DMatrix<f64>,
    d: &mut DMatrix<f64>,
    d_rate: &mut DMatrix<f64>,
) -> Result<()> {
    let m = ev.t.ncols();
    let spec = red.model.elements[e].clone();
    let f = red.solver.frames();
    let pa = (f.link[spec.a.link] * spec.a.pose).translation.vector;
    let pb = (f.link[spec.b.link] * spec.b.pose).translation.vector;
    if let ElementKind::SemiActiveDamper(_) = spec.kind {
        let u = (pb - pa) / (pb - pa).norm().max(1e-12);
        let ja = red.solver.linear_jacobian(&f, spec.a.link, &pa);
        let jb = red.solver.linear_jacobian(&f, spec.b.link, &pb);
        let line = DVector::from_column_slice(u.as_slice()).transpose() * (jb - ja); // 1 × n
        match ch {
            0 | 1 => {
                for (k, (_, inp)) in inputs.iter().enumerate() {
                    if *inp == LinearInput::Command(e) {
                        d[(row, k)] = 1.0;
                    }
                }
            }
            2 => c.view_mut((row, m), (1, m)).copy_from(&(&line * ev.t)),
            _ => c.view_mut((row, 0), (1, m)).copy_from(&(&line * ev.t)),
        }
        return Ok(());
    }
    // Numerical: the channel at perturbed configurations (dt = 0 keeps the element's state).
    let h = 1e-6;
    let channel = |red: &mut Reducer, qd: &DVector<f64>| -> f64 {
        let f = red.solver.frames();
        let st = |link: usize, pose: &crate::model::Pose| {
            let p = f.link[link] * pose;
            let jv = red.solver.linear_jacobian(&f, link, &p.translation.vector);
            let jw = red.solver.angular_jacobian(&f, link);
            let v = &jv * qd;
            let w = &jw * qd;
            AttachmentState {
                pose: p,
                linvel: Vector3::new(v[0], v[1], v[2]),
                angvel: Vector3::new(w[0], w[1], w[2]),
            }
        };
        if let ElementKind::JointCoupling { input, output, .. } = spec.kind {
            let (si, so) = (
                red.joint_state(&f, input, qd),
                red.joint_state(&f, output, qd),
            );
            red.elements[e].evaluate_joints(si, so, 0.0);
            return red.elements[e].outputs().get(ch).copied().unwrap_or(0.0);
        }
        let (sa, sb) = (st(spec.a.link, &spec.a.pose), st(spec.b.link, &spec.b.pose));
        red.elements[e].evaluate(&sa, &sb, 0.0);
        red.elements[e].outputs().get(ch).copied().unwrap_or(0.0)
    };
    let n = red.n;
    let saved = red.solver.clone();
    let zr = DVector::zeros(red.driven.len());
    for col in 0..m {
        let mut dz = DVector::zeros(m);
        dz[col] = h;
        red.move_by(&dz, &zr)?;
        let yp = channel(red, &DVector::zeros(n));
        red.solver = saved.clone();
        red.move_by(&(-&dz), &zr)?;
        let ym = channel(red, &DVector::zeros(n));
        red.solver = saved.clone();
        c[(row, col)] = (yp - ym) / (2.0 * h);
        let qd = ev.t.column(col) * h;
        let yp = channel(red, &qd);
        let ym = channel(red, &(-&qd));
        c[(row, m + col)] = (yp - ym) / (2.0 * h);
    }
    for (k, (_, inp)) in inputs.iter().enumerate() {
        if let LinearInput::Joint(j) = inp {
            let Some(r) = red.driven.iter().position(|x| x.0 == *j) else {
                continue;
            };
            let driven0 = red.driven.clone();
            let mut dr = DVector::zeros(red.driven.len());
            dr[r] = h;
            red.move_by(&DVector::zeros(m), &dr)?;
            let yp = channel(red, &DVector::zeros(n));
            red.solver = saved.clone();
            red.driven = driven0.clone();
            red.move_by(&DVector::zeros(m), &(-&dr))?;
            let ym = channel(red, &DVector::zeros(n));
            red.solver = saved.clone();
            red.driven = driven0;
            d[(row, k)] = (yp - ym) / (2.0 * h);
            let qd = ev.tr.column(r) * h;
            let yp = channel(red, &qd);
            let ym = channel(red, &(-&qd));
            d_rate[(row, k)] = (yp - ym) / (2.0 * h);
        }
    }
    if !c
        .row(row)
        .iter()
        .chain(d.row(row).iter())
        .all(|x| x.is_finite())
    {
        return Err(Error::Computation("a non-finite derivative".into()));
    }
    Ok(())
}
