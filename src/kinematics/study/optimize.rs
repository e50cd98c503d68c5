//! The constrained optimum of a study (COBYLA, derivative-free).

use super::{Study, Variant, OBJECTIVES};
use crate::error::{Error, Result};

/// A COBYLA constraint function (non-negative when met).
type Constraint<'a> = dyn Fn(&[f64], &mut ()) -> f64 + 'a;

/// What [`Study::optimize`] found.
#[derive(Debug, Clone)]
pub struct Optimum {
    /// The first objective, then the constrained quantities.
    pub names: Vec<String>,
    /// The start (the middle of the grid).
    pub start: Variant,
    /// The best feasible evaluation, if any.
    pub best: Option<Variant>,
    /// Every evaluation, in order.
    pub history: Vec<Variant>,
    /// COBYLA's termination status.
    pub status: String,
}

impl Study {
    /// The constrained optimum: minimises the first objective over the box of the varied
    /// properties' ranges (from the middle grid value) subject to `constraints` (objective
    /// name, lower, upper bound) with COBYLA (derivative-free, linear approximations in a trust
    /// region), at most `max_evals` variant evaluations. A variant that fails counts as
    /// infeasible.
    pub fn optimize(
        &self,
        constraints: &[(String, f64, f64)],
        max_evals: usize,
    ) -> Result<Optimum> {
        self.check()?;
        for (c, lo, hi) in constraints {
            if !OBJECTIVES.iter().any(|(n, _)| n == c) {
                return Err(Error::Input(format!(
                    "--constraint {c}: use one of the objective names"
                )));
            }
            if !(lo <= hi) {
                return Err(Error::Input(format!(
                    "--constraint {c}={lo}:{hi}: the lower bound must not exceed the upper"
                )));
            }
        }
        let mut names = vec![self.objectives[0].clone()];
        names.extend(constraints.iter().map(|c| c.0.clone()));
        let bounds: Vec<(f64, f64)> = self
            .vary
            .iter()
            .map(|v| {
                let (a, b) = (v.values[0], v.values[v.values.len() - 1]);
                (a.min(b), a.max(b))
            })
            .collect();
        let start: Vec<f64> = self
            .vary
            .iter()
            .map(|v| v.values[v.values.len() / 2])
            .collect();
        let history = std::sync::Mutex::new(Vec::<Variant>::new());
        let outcome = {
            let eval = |x: &[f64]| -> Vec<f64> {
                let mut h = history.lock().unwrap_or_else(|e| e.into_inner());
                if let Some(v) = h.iter().rev().find(|v| v.params == x) {
                    return v.objectives.clone();
                }
                let r = self.load(x).and_then(|m| self.objectives_of(&m, &names));
                let v = Variant::from_result(h.len(), x.to_vec(), names.len(), r);
                let out = v.objectives.clone();
                h.push(v);
                out
            };
            let cost = |x: &[f64], _: &mut ()| -> f64 {
                let v = eval(x)[0];
                if v.is_finite() {
                    v
                } else {
                    f64::MAX / 4.0
                }
            };
            let mut cons: Vec<Box<Constraint<'_>>> = Vec::new();
            for (k, (_, lo, hi)) in constraints.iter().enumerate() {
                let (lo, hi) = (*lo, *hi);
                let e = &eval;
                cons.push(Box::new(move |x: &[f64], _: &mut ()| {
                    let v = e(x)[k + 1];
                    if v.is_finite() {
                        v - lo
                    } else {
                        -1e9
                    }
                }));
                cons.push(Box::new(move |x: &[f64], _: &mut ()| {
                    let v = e(x)[k + 1];
                    if v.is_finite() {
                        hi - v
                    } else {
                        -1e9
                    }
                }));
            }
            let cons_ref: Vec<&Constraint<'_>> = cons.iter().map(|c| c.as_ref()).collect();
            let rho: Vec<f64> = bounds
                .iter()
                .map(|(a, b)| 0.25 * (b - a).max(1e-9))
                .collect();
            let tol = cobyla::StopTols {
                xtol_abs: bounds
                    .iter()
                    .map(|(a, b)| 1e-6 * (b - a).max(1e-9))
                    .collect(),
                ..Default::default()
            };
            cobyla::minimize(
                cost,
                &start,
                &bounds,
                &cons_ref,
                (),
                max_evals.max(2),
                cobyla::RhoBeg::Set(rho),
                Some(tol),
            )
        };
        let status = match &outcome {
            Ok((s, _, _)) => format!("{s:?}"),
            Err((s, _, _)) => format!("failed: {s:?}"),
        };
        let history = history.into_inner().unwrap_or_else(|e| e.into_inner());
        let feasible = |v: &Variant| {
            v.status == "ok"
                && constraints
                    .iter()
                    .enumerate()
                    .all(|(k, (_, lo, hi))| (*lo..=*hi).contains(&v.objectives[k + 1]))
        };
        let best = history
            .iter()
            .filter(|v| feasible(v))
            .min_by(|a, b| a.objectives[0].total_cmp(&b.objectives[0]))
            .cloned();
        let first = history
            .first()
            .cloned()
            .ok_or_else(|| Error::Computation("the optimiser evaluated no variant".into()))?;
        Ok(Optimum {
            names,
            start: first,
            best,
            history,
            status,
        })
    }
}
