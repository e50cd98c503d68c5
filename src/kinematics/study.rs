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
    (
        "lateral_force_steer",
        "|left wheel's lateral-force compliance steer| at the design load, deg/kN",
    ),
    (
        "brake_steer",
        "|left wheel's braking-force compliance steer| at the design load, deg/kN",
    ),
    (
        "roll_centre_height",
        "roll-centre height above the road at design, m (for --constraint)",
    ),
    (
        "kpi",
        "left kingpin inclination at design, deg (for --constraint)",
    ),
    ("caster", "left caster at design, deg (for --constraint)"),
    (
        "scrub_radius",
        "left scrub radius at design, m (for --constraint)",
    ),
];

/// Sweeps used by the objectives: bump −0.1…0.1 m by 0.02 m, roll −3…3° by 1°, steer
/// −0.08…0.08 m by 0.02 m; the compliance steers from a compliance sweep (lateral or
/// braking force ±2 kN at the design load); the design figures from the characteristics at
/// the design pose.
/// With `signed`, the gradient objectives (bump, roll and compliance steer) keep their sign
/// (for sensitivities: the derivative of an absolute value is undefined at its zero).
fn objective(
    name: &str,
    model: &crate::model::Model,
    axle: &Axle,
    cache: &mut Vec<(SweepKind, super::sweep::SweepTable)>,
    signed: bool,
) -> Result<f64> {
    let abs = |v: f64| if signed { v } else { v.abs() };
    use super::compliance::{compliance_sweep, ComplianceKind};
    match name {
        "lateral_force_steer" | "brake_steer" => {
            let kind = if name == "brake_steer" {
                ComplianceKind::Braking
            } else {
                ComplianceKind::Lateral
            };
            let (t, _) = compliance_sweep(model, axle, kind, &[-2000.0, 2000.0])?;
            return Ok(abs(t.gradient("toe_left_deg").unwrap_or(0.0) * 1000.0));
        }
        "roll_centre_height" | "kpi" | "caster" | "scrub_radius" => {
            let mut s = super::solver::Solver::new(model);
            s.solve(&axle.targets([0.0, 0.0], 0.0)).map_err(|e| {
                Error::Computation(format!("{}: design position: {e}", model.source))
            })?;
            let c = super::characteristics::evaluate(&s, axle, [0.0, 0.0], 0.0)?;
            return Ok(match name {
                "roll_centre_height" => c.roll_centre_z,
                "kpi" => c.kpi[0],
                "caster" => c.caster[0],
                _ => c.scrub[0],
            });
        }
        _ => {}
    }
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
        "roll_steer" => abs(t.gradient("roll_steer_deg").unwrap_or(0.0)),
        "toe_variation" => range("total_toe_deg"),
        "bump_steer" => abs(t.gradient("toe_left_deg").unwrap_or(0.0)),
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

/// A COBYLA constraint function (non-negative when met).
type Constraint<'a> = dyn Fn(&[f64], &mut ()) -> f64 + 'a;

/// The finite-difference gradients of the objectives with respect to one property.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivity {
    /// The property.
    pub property: String,
    /// Its value.
    pub value: f64,
    /// d(objective)/d(property), per objective.
    pub gradient: Vec<f64>,
    /// `ok` or why a perturbed variant failed.
    pub status: String,
}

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
            .map(|o| objective(o, m, &axle, &mut cache, signed))
            .collect()
    }

    /// The objectives with the property overrides `extra` (after the fixed ones); with
    /// `signed`, bump, roll and compliance steer keep their sign.
    pub fn evaluate_with(&self, extra: &[Override], signed: bool) -> Result<Vec<f64>> {
        let m = self.load_with(extra)?;
        self.values_of(&m, &self.objectives, signed)
    }

    /// Finite-difference sensitivities: for each property (name, value) the central
    /// difference (f(x + h) − f(x − h)) / 2h of every objective, in parallel — of the signed
    /// bump, roll and compliance steer (the gradient of their absolute values is undefined
    /// where they vanish, at a good design). A property whose perturbed variants fail gets
    /// NaNs and the reason.
    pub fn sensitivity(&self, params: &[(String, f64)], h: f64) -> Vec<Sensitivity> {
        params
            .par_iter()
            .map(|(name, x)| {
                let at = |v: f64| {
                    self.evaluate_with(
                        &[Override {
                            name: name.clone(),
                            value: format!("{v:?}"),
                        }],
                        true,
                    )
                };
                let r = at(x + h).and_then(|p| Ok((p, at(x - h)?)));
                match r {
                    Ok((p, m)) => Sensitivity {
                        property: name.clone(),
                        value: *x,
                        gradient: p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect(),
                        status: "ok".into(),
                    },
                    Err(e) => Sensitivity {
                        property: name.clone(),
                        value: *x,
                        gradient: vec![f64::NAN; self.objectives.len()],
                        status: e.to_string().replace([',', '\n'], ";"),
                    },
                }
            })
            .collect()
    }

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
