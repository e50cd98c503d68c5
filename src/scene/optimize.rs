//! A derivative-free optimum of a scene study: Nelder–Mead (argmin) on the first objective
//! over the box of the `--vary` ranges (the adaptronic mount's a, b, c, d of thesis Eq. 10,
//! minimising the transmitted force).
//!
//! The search runs in coordinates scaled to the box, u ∈ [0, 1]ⁿ (x = lo + u (hi − lo)); a
//! point outside is clamped to the box before the run. The start is each `--vary`'s middle
//! value, the initial simplex steps a quarter of the box along each axis; the cost is the
//! first objective divided by its value at the start, so the stopping tolerance (the standard
//! deviation of the simplex's costs below 1e-4) is relative. A run that fails (diverges) costs
//! +∞. Every evaluation is kept (the history), with all objectives.

use super::study::SceneStudy;
use crate::error::{Error, Result};
use argmin::core::{CostFunction, Executor};
use argmin::solver::neldermead::NelderMead;
use std::sync::Mutex;

/// One evaluated design.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Property values, as the `--vary` order.
    pub params: Vec<f64>,
    /// All objectives (NaN when the run failed).
    pub objectives: Vec<f64>,
}

/// The optimiser's result.
#[derive(Debug, Clone)]
pub struct Optimum {
    /// The best design found.
    pub best: Evaluation,
    /// The start design.
    pub start: Evaluation,
    /// Every evaluation in order.
    pub history: Vec<Evaluation>,
}

struct Problem<'a> {
    study: &'a SceneStudy,
    lo: Vec<f64>,
    hi: Vec<f64>,
    scale: f64,
    max_evals: usize,
    history: &'a Mutex<Vec<Evaluation>>,
}

impl Problem<'_> {
    fn design(&self, u: &[f64]) -> Vec<f64> {
        u.iter()
            .enumerate()
            .map(|(i, &v)| self.lo[i] + v.clamp(0.0, 1.0) * (self.hi[i] - self.lo[i]))
            .collect()
    }
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Self::Param) -> std::result::Result<f64, argmin::core::Error> {
        let params = self.design(u);
        let mut h = self
            .history
            .lock()
            .map_err(|_| argmin::core::Error::msg("history lock"))?;
        if h.len() >= self.max_evals {
            // Out of budget: report the worst so the simplex stops moving.
            return Ok(f64::INFINITY);
        }
        drop(h);
        let objectives = self
            .study
            .objectives_at(&params)
            .unwrap_or_else(|_| vec![f64::NAN; self.study.objectives.len()]);
        let c = objectives[0] / self.scale;
        h = self
            .history
            .lock()
            .map_err(|_| argmin::core::Error::msg("history lock"))?;
        h.push(Evaluation { params, objectives });
        Ok(if c.is_finite() { c } else { f64::INFINITY })
    }
}

impl SceneStudy {
    /// Minimises the first objective over the box of the `--vary` ranges with at most
    /// `max_evals` runs (see the module documentation).
    pub fn optimize(&self, max_evals: usize) -> Result<Optimum> {
        self.check()?;
        if max_evals < self.vary.len() + 2 {
            return Err(Error::Input(format!(
                "--max-evals {max_evals}: needs at least {} (the initial simplex)",
                self.vary.len() + 2
            )));
        }
        let lo: Vec<f64> = self
            .vary
            .iter()
            .map(|v| v.values.iter().copied().fold(f64::INFINITY, f64::min))
            .collect();
        let hi: Vec<f64> = self
            .vary
            .iter()
            .map(|v| v.values.iter().copied().fold(f64::NEG_INFINITY, f64::max))
            .collect();
        let start: Vec<f64> = self
            .vary
            .iter()
            .map(|v| v.values[v.values.len() / 2])
            .collect();
        let start_obj = self.objectives_at(&start)?;
        let scale = start_obj[0].abs();
        if !(scale > 0.0 && scale.is_finite()) {
            return Err(Error::Computation(format!(
                "the first objective at the start design is {}: nothing to scale by",
                start_obj[0]
            )));
        }
        let n = self.vary.len();
        let u0: Vec<f64> = (0..n)
            .map(|i| {
                if hi[i] > lo[i] {
                    (start[i] - lo[i]) / (hi[i] - lo[i])
                } else {
                    0.0
                }
            })
            .collect();
        let mut simplex = vec![u0.clone()];
        for i in 0..n {
            let mut p = u0.clone();
            p[i] = if p[i] + 0.25 <= 1.0 {
                p[i] + 0.25
            } else {
                p[i] - 0.25
            };
            simplex.push(p);
        }
        let history = Mutex::new(vec![Evaluation {
            params: start.clone(),
            objectives: start_obj.clone(),
        }]);
        let problem = Problem {
            study: self,
            lo,
            hi,
            scale,
            max_evals,
            history: &history,
        };
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(1e-4)
            .map_err(|e| Error::Computation(format!("Nelder–Mead: {e}")))?;
        Executor::new(problem, solver)
            .configure(|s| s.max_iters(max_evals as u64))
            .run()
            .map_err(|e| Error::Computation(format!("Nelder–Mead: {e}")))?;
        let history = history
            .into_inner()
            .map_err(|_| Error::Computation("history lock".into()))?;
        let best = history
            .iter()
            .filter(|e| e.objectives[0].is_finite())
            .min_by(|a, b| a.objectives[0].total_cmp(&b.objectives[0]))
            .cloned()
            .ok_or_else(|| Error::Computation("no design could be evaluated".into()))?;
        Ok(Optimum {
            best,
            start: Evaluation {
                params: start,
                objectives: start_obj,
            },
            history,
        })
    }
}
