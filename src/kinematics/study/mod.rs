//! Design studies: a grid of xacro property values, objectives from the kinematic sweeps of
//! every variant (evaluated in parallel), and the Pareto front. Variants that cannot be
//! assembled are reported per row, not fatal. Shards (`index % count`) split a study across
//! jobs; [`merge`] recombines them.
//!
//! The room for a change: [`objectives`] (what a variant is judged by), [`sensitivity`]
//! (finite-difference gradients), [`optimize`] (the COBYLA constrained optimum), [`table`]
//! (the grid, the Pareto front, the CSV and the merge of shards), [`effects`] (the mean of each
//! objective at each value of each property).

mod effects;
mod objectives;
mod optimize;
mod sensitivity;
mod table;

pub use effects::{effects_csv, level_means, LevelMean};
pub use objectives::OBJECTIVES;
pub use optimize::Optimum;
pub use sensitivity::Sensitivity;
pub use table::{grid_params, grid_size, mark_pareto, merge, to_csv};

use super::characteristics::Axle;
use crate::error::{Error, Result};
use crate::model::{load_str, LoadOptions, Override};
use rayon::prelude::*;

/// A varied property: `name=from:to:count`.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// Property name.
    pub name: String,
    /// Values (evenly spaced, endpoints included).
    pub values: Vec<f64>,
}

impl std::str::FromStr for Vary {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        let bad = || Error::Input(format!("--vary {s}: expected NAME=FROM:TO:COUNT"));
        let (name, range) = s.split_once('=').ok_or_else(bad)?;
        let parts: Vec<&str> = range.split(':').collect();
        if parts.len() != 3 {
            return Err(bad());
        }
        let (a, b): (f64, f64) = (
            parts[0].trim().parse().map_err(|_| bad())?,
            parts[1].trim().parse().map_err(|_| bad())?,
        );
        let n: usize = parts[2].trim().parse().map_err(|_| bad())?;
        if !(a.is_finite() && b.is_finite()) || n == 0 || n > 100_000 {
            return Err(bad());
        }
        let values = if n == 1 {
            vec![a]
        } else {
            (0..n)
                .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
                .collect()
        };
        Ok(Vary {
            name: name.trim().to_string(),
            values,
        })
    }
}

/// One evaluated variant.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    /// Index in the full grid.
    pub index: usize,
    /// Parameter values, in the order of the varied properties.
    pub params: Vec<f64>,
    /// Objective values (NaN when failed).
    pub objectives: Vec<f64>,
    /// `ok`, or why the variant failed.
    pub status: String,
    /// Not dominated by any other ok variant.
    pub pareto: bool,
}

impl Variant {
    /// The variant of an evaluation: its objectives, or NaNs and the reason (commas and line
    /// breaks replaced, so that it stays one CSV field) when it failed.
    pub fn from_result(index: usize, params: Vec<f64>, n: usize, r: Result<Vec<f64>>) -> Variant {
        match r {
            Ok(objectives) => Variant {
                index,
                params,
                objectives,
                status: "ok".into(),
                pareto: false,
            },
            Err(e) => Variant {
                index,
                params,
                objectives: vec![f64::NAN; n],
                status: e.to_string().replace([',', '\n'], ";"),
                pareto: false,
            },
        }
    }
}

/// Study settings.
#[derive(Debug, Clone)]
pub struct Study {
    /// The model file's text.
    pub text: String,
    /// Its name (decides xacro expansion, names it in messages).
    pub file: String,
    /// Fixed overrides applied to every variant.
    pub fixed: Vec<Override>,
    /// Varied properties.
    pub vary: Vec<Vary>,
    /// Objective names.
    pub objectives: Vec<String>,
    /// Wheel links and rack joint.
    pub wheels: (String, String, String),
}

impl Study {
    /// Number of variants in the full grid.
    pub fn size(&self) -> usize {
        grid_size(&self.vary)
    }

    /// Parameter values of variant `index` (last property varies fastest).
    pub fn params(&self, index: usize) -> Vec<f64> {
        grid_params(&self.vary, index)
    }

    /// Checks names before any work.
    pub fn check(&self) -> Result<()> {
        if self.vary.is_empty() {
            return Err(Error::Input("a study needs at least one --vary".into()));
        }
        self.check_objectives()?;
        // The design variant must load: catches unknown property names early.
        let p = self.params(0);
        self.load(&p).map(|_| ())
    }

    /// The model with the fixed overrides only.
    pub fn base_model(&self) -> Result<crate::model::Model> {
        self.load_with(&[])
    }

    /// Checks the objective names.
    pub fn check_objectives(&self) -> Result<()> {
        if self.objectives.is_empty() {
            return Err(Error::Input(
                "a study needs at least one --objective".into(),
            ));
        }
        for o in &self.objectives {
            if !OBJECTIVES.iter().any(|(n, _)| n == o) {
                let names: Vec<_> = OBJECTIVES.iter().map(|(n, _)| *n).collect();
                return Err(Error::Input(format!(
                    "--objective {o}: use one of {}",
                    names.join(", ")
                )));
            }
        }
        Ok(())
    }

    fn load(&self, params: &[f64]) -> Result<crate::model::Model> {
        let ov: Vec<Override> = self
            .vary
            .iter()
            .zip(params)
            .map(|(v, x)| Override {
                name: v.name.clone(),
                value: format!("{x:?}"),
            })
            .collect();
        self.load_with(&ov)
    }

    /// The model with the fixed overrides and then `extra`.
    fn load_with(&self, extra: &[Override]) -> Result<crate::model::Model> {
        let mut ov = self.fixed.clone();
        ov.retain(|o| !extra.iter().any(|e| e.name == o.name));
        ov.extend(extra.iter().cloned());
        load_str(
            &self.text,
            &self.file,
            &LoadOptions {
                overrides: ov,
                ..Default::default()
            },
        )
    }

    fn evaluate(&self, index: usize) -> Variant {
        let params = self.params(index);
        let r = self
            .load(&params)
            .and_then(|m| self.objectives_of(&m, &self.objectives));
        Variant::from_result(index, params, self.objectives.len(), r)
    }

    /// The values of `names` (objective names) for a loaded variant.
    fn objectives_of(&self, m: &crate::model::Model, names: &[String]) -> Result<Vec<f64>> {
        self.values_of(m, names, false)
    }

    fn values_of(
        &self,
        m: &crate::model::Model,
        names: &[String],
        signed: bool,
    ) -> Result<Vec<f64>> {
        let axle = Axle::new(m, &self.wheels.0, &self.wheels.1, &self.wheels.2)?;
        let mut cache = Vec::new();
        names
            .iter()
            .map(|o| objectives::objective(o, m, &axle, &mut cache, signed))
            .collect()
    }

    /// The objectives with the property overrides `extra` (after the fixed ones); with
    /// `signed`, bump, roll and compliance steer keep their sign.
    pub fn evaluate_with(&self, extra: &[Override], signed: bool) -> Result<Vec<f64>> {
        let m = self.load_with(extra)?;
        self.values_of(&m, &self.objectives, signed)
    }

    /// Evaluates the variants of shard `shard` of `count` (all when `count` = 1), in parallel,
    /// calling `progress` with the number done.
    pub fn run(
        &self,
        shard: usize,
        count: usize,
        progress: &(dyn Fn(usize) + Sync),
    ) -> Vec<Variant> {
        let indices: Vec<usize> = (0..self.size()).filter(|i| i % count == shard).collect();
        let done = std::sync::atomic::AtomicUsize::new(0);
        let mut out: Vec<Variant> = indices
            .par_iter()
            .map(|&i| {
                let v = self.evaluate(i);
                let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                progress(d);
                v
            })
            .collect();
        mark_pareto(&mut out);
        out
    }
}
