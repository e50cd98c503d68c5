//! Design studies: a grid of xacro property values, objectives from the kinematic sweeps of
//! every variant (evaluated in parallel), and the Pareto front. Variants that cannot be
//! assembled are reported per row, not fatal. Shards (`index % count`) split a study across
//! jobs; [`merge`] recombines them.

use super::characteristics::Axle;
use super::sweep::{points, sweep_with, SweepKind};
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

/// Objectives (all minimised).
pub const OBJECTIVES: &[(&str, &str)] = &[
    (
        "roll_steer",
        "|roll-steer gradient| over the roll sweep, deg/deg",
    ),
    (
        "toe_variation",
        "max − min total toe over the bump sweep, deg",
    ),
    (
        "bump_steer",
        "|left bump-steer gradient| over the bump sweep, deg/m",
    ),
    (
        "camber_variation",
        "max − min left camber over the bump sweep, deg",
    ),
    (
        "track_variation",
        "max |track change| over the bump sweep, m",
    ),
    (
        "ackermann_error",
        "max |Ackermann error| over the steer sweep, deg",
    ),
];

/// Sweeps used by the objectives: bump −0.1…0.1 m by 0.02 m, roll −3…3° by 1°, steer
/// −0.08…0.08 m by 0.02 m.
fn objective(
    name: &str,
    model: &crate::model::Model,
    axle: &Axle,
    cache: &mut Vec<(SweepKind, super::sweep::SweepTable)>,
) -> Result<f64> {
    let kind = match name {
        "roll_steer" => SweepKind::Roll,
        "ackermann_error" => SweepKind::Steer,
        _ => SweepKind::Bump,
    };
    if !cache.iter().any(|(k, _)| *k == kind) {
        let pts = match kind {
            SweepKind::Bump => points(-0.1, 0.1, 0.02)?,
            SweepKind::Roll => points(-3.0, 3.0, 1.0)?,
            SweepKind::Steer => points(-0.08, 0.08, 0.02)?,
        };
        cache.push((kind, sweep_with(model, axle, kind, &pts, 3.8, false)?));
    }
    let t = &cache
        .iter()
        .find(|(k, _)| *k == kind)
        .expect("just added")
        .1;
    let range = |c: &str| {
        let v = t.column(c).unwrap_or_default();
        v.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - v.iter().cloned().fold(f64::INFINITY, f64::min)
    };
    let max_abs = |c: &str| {
        t.column(c)
            .unwrap_or_default()
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()))
    };
    Ok(match name {
        "roll_steer" => t.gradient("roll_steer_deg").unwrap_or(0.0).abs(),
        "toe_variation" => range("total_toe_deg"),
        "bump_steer" => t.gradient("toe_left_deg").unwrap_or(0.0).abs(),
        "camber_variation" => range("camber_left_deg"),
        "track_variation" => max_abs("track_change_m"),
        "ackermann_error" => max_abs("ackermann_error_deg"),
        other => return Err(Error::Input(format!("unknown objective `{other}`"))),
    })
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
        // The design variant must load: catches unknown property names early.
        let p = self.params(0);
        self.load(&p).map(|_| ())
    }

    fn load(&self, params: &[f64]) -> Result<crate::model::Model> {
        let mut ov = self.fixed.clone();
        for (v, x) in self.vary.iter().zip(params) {
            ov.push(Override {
                name: v.name.clone(),
                value: format!("{x}"),
            });
        }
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
        let run = || -> Result<Vec<f64>> {
            let m = self.load(&params)?;
            let axle = Axle::new(&m, &self.wheels.0, &self.wheels.1, &self.wheels.2)?;
            let mut cache = Vec::new();
            self.objectives
                .iter()
                .map(|o| objective(o, &m, &axle, &mut cache))
                .collect()
        };
        let r = run();
        Variant::from_result(index, params, self.objectives.len(), r)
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

/// Number of variants in the full grid of `vary`.
pub fn grid_size(vary: &[Vary]) -> usize {
    vary.iter().map(|v| v.values.len()).product()
}

/// Parameter values of grid variant `index` (last property varies fastest).
pub fn grid_params(vary: &[Vary], mut index: usize) -> Vec<f64> {
    let mut out = vec![0.0; vary.len()];
    for (k, v) in vary.iter().enumerate().rev() {
        out[k] = v.values[index % v.values.len()];
        index /= v.values.len();
    }
    out
}

/// Sets `pareto` on the ok variants no other ok variant dominates (all objectives minimised).
pub fn mark_pareto(vs: &mut [Variant]) {
    let ok: Vec<usize> = (0..vs.len()).filter(|&i| vs[i].status == "ok").collect();
    let dominated = |a: &[f64], b: &[f64]| {
        b.iter().zip(a).all(|(x, y)| x <= y) && b.iter().zip(a).any(|(x, y)| x < y)
    };
    let flags: Vec<bool> = ok
        .iter()
        .map(|&i| {
            !ok.iter()
                .any(|&j| j != i && dominated(&vs[i].objectives, &vs[j].objectives))
        })
        .collect();
    for v in vs.iter_mut() {
        v.pareto = false;
    }
    for (k, &i) in ok.iter().enumerate() {
        vs[i].pareto = flags[k];
    }
}

/// CSV of a study: `variant`, the parameters, the objectives, `status`, `pareto`.
pub fn to_csv(names: &[String], objectives: &[String], vs: &[Variant]) -> String {
    let mut s = String::from("variant");
    for n in names.iter().chain(objectives) {
        s.push(',');
        s.push_str(n);
    }
    s.push_str(",status,pareto\n");
    for v in vs {
        s.push_str(&v.index.to_string());
        for x in v.params.iter().chain(&v.objectives) {
            if x.is_finite() {
                s.push_str(&format!(",{x:.9e}"));
            } else {
                s.push(',');
            }
        }
        s.push_str(&format!(",{},{}\n", v.status, if v.pareto { 1 } else { 0 }));
    }
    s
}

/// Reads shard CSVs written by [`to_csv`] and merges them (sorted by variant, Pareto flags
/// recomputed over the union). Returns the parameter and objective names and the variants.
pub fn merge(texts: &[(String, String)]) -> Result<(Vec<String>, Vec<String>, Vec<Variant>)> {
    let mut header: Option<Vec<String>> = None;
    let mut vs = Vec::new();
    for (file, text) in texts {
        let mut lines = text.lines();
        let h: Vec<String> = lines
            .next()
            .unwrap_or("")
            .split(',')
            .map(str::to_string)
            .collect();
        if h.len() < 4
            || h[0] != "variant"
            || h[h.len() - 2] != "status"
            || h[h.len() - 1] != "pareto"
        {
            return Err(Error::Input(format!(
                "{file}: not a study CSV (header `{}`)",
                h.join(",")
            )));
        }
        match &header {
            None => header = Some(h.clone()),
            Some(prev) if *prev != h => {
                return Err(Error::Input(format!(
                    "{file}: columns differ from the first shard's"
                )))
            }
            _ => {}
        }
        for (ln, line) in lines.enumerate() {
            let c: Vec<&str> = line.split(',').collect();
            if c.len() != h.len() {
                return Err(Error::Input(format!(
                    "{file}: line {}: {} fields, expected {}",
                    ln + 2,
                    c.len(),
                    h.len()
                )));
            }
            let num = |x: &str| {
                if x.is_empty() {
                    Ok(f64::NAN)
                } else {
                    x.parse::<f64>()
                }
            };
            let values: std::result::Result<Vec<f64>, _> =
                c[1..c.len() - 2].iter().map(|x| num(x)).collect();
            let values = values
                .map_err(|_| Error::Input(format!("{file}: line {}: not a number", ln + 2)))?;
            let index: usize = c[0].parse().map_err(|_| {
                Error::Input(format!("{file}: line {}: variant `{}`", ln + 2, c[0]))
            })?;
            vs.push((index, values, c[c.len() - 2].to_string()));
        }
    }
    let h = header.ok_or_else(|| Error::Input("no shard files".into()))?;
    split_columns(&h, vs)
}

/// Splits the value columns into parameters and objectives (the objectives are the names in
/// [`OBJECTIVES`] or, for scene studies, `[scene/]column:figure` — a property name has no
/// colon) and rebuilds the variants.
fn split_columns(
    h: &[String],
    vs: Vec<(usize, Vec<f64>, String)>,
) -> Result<(Vec<String>, Vec<String>, Vec<Variant>)> {
    let cols = &h[1..h.len() - 2];
    let first_obj = cols
        .iter()
        .position(|c| OBJECTIVES.iter().any(|(n, _)| n == c) || c.contains(':'))
        .ok_or_else(|| Error::Input("no objective columns in the shard files".into()))?;
    let (params, objectives) = (cols[..first_obj].to_vec(), cols[first_obj..].to_vec());
    let mut out: Vec<Variant> = vs
        .into_iter()
        .map(|(index, values, status)| Variant {
            index,
            params: values[..first_obj].to_vec(),
            objectives: values[first_obj..].to_vec(),
            status,
            pareto: false,
        })
        .collect();
    out.sort_by_key(|v| v.index);
    out.dedup_by_key(|v| v.index);
    mark_pareto(&mut out);
    Ok((params, objectives, out))
}
