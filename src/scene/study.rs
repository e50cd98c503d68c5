//! Dynamic design studies: a grid of xacro property values (e.g. the five dampers of the
//! thesis's Paper D) applied to one or more scenes, every variant run in parallel, objectives
//! from the runs' `[comfort]`, `[frf]` and `[transient]` figures, and the Pareto front. The
//! grid, the CSV, the shards and the Pareto marking are those of the kinematic studies
//! ([`crate::kinematics::study`]).

use super::Scene;
use crate::error::{Error, Result};
use crate::kinematics::study::{grid_params, grid_size, mark_pareto, Variant, Vary};
use crate::model::Override;
use rayon::prelude::*;
use std::path::PathBuf;

/// The figures an objective term can take.
pub const FIGURES: &[(&str, &str)] = &[
    ("weighted_rms", "[comfort] ISO 2631-1 weighted r.m.s., m/s²"),
    ("above_4hz", "[comfort] weighted r.m.s. above 4 Hz, m/s²"),
    ("vdv", "[comfort] vibration dose value, m/s^1.75"),
    ("mtvv", "[comfort] maximum transient vibration value, m/s²"),
    ("rms", "[comfort] unweighted r.m.s., m/s²"),
    (
        "frf_weighted_rms",
        "[frf] r.m.s. over the band of the weighted spectrum",
    ),
    ("frf_peak", "[frf] largest gain"),
    ("frf_weighted_peak", "[frf] largest weighted gain"),
    ("frf_delay", "[frf] time delay at delay_at_hz, s"),
    ("frf_max_delay", "[frf] largest time delay over the band, s"),
    ("peak_dev", "[transient] peak deviation"),
    ("settling_s", "[transient] settling time, s"),
    (
        "stat_rms",
        "[statistics] r.m.s. of the deviation from the mean",
    ),
    ("stat_max", "[statistics] largest deviation from the mean"),
    (
        "stat_rms_above",
        "[statistics] r.m.s. of the part above above_hz",
    ),
    (
        "stat_max_above",
        "[statistics] largest value of the part above above_hz",
    ),
];

/// One term of an objective: a figure of a column of one scene's run.
#[derive(Debug, Clone, PartialEq)]
pub struct Term {
    /// Index of the scene (in the study's order).
    pub scene: usize,
    /// The column.
    pub column: String,
    /// The figure (a name of [`FIGURES`]).
    pub figure: String,
}

/// An objective (minimised): the sum of its terms, written
/// `[SCENE/]COLUMN[:FIGURE][+...]` (SCENE the scene file's stem, needed with more than one
/// scene; FIGURE default `weighted_rms`).
#[derive(Debug, Clone, PartialEq)]
pub struct Objective {
    /// The CSV column name: as written, with every term's figure explicit
    /// (`column` → `column:weighted_rms`), so that `study merge` tells objectives from
    /// properties by the colon.
    pub name: String,
    /// Its terms.
    pub terms: Vec<Term>,
}

impl Objective {
    /// Parses an objective against the study's scene stems.
    pub fn parse(text: &str, stems: &[String]) -> Result<Objective> {
        let bad = |msg: String| Error::Input(format!("--objective {text}: {msg}"));
        let mut terms = Vec::new();
        let mut canonical = Vec::new();
        for part in text.split('+') {
            let part = part.trim();
            let prefix = part
                .split_once('/')
                .map(|(s, _)| format!("{s}/"))
                .unwrap_or_default();
            let (scene, rest) = match part.split_once('/') {
                Some((s, r)) => {
                    let i = stems.iter().position(|x| x == s).ok_or_else(|| {
                        bad(format!("no scene `{s}` (the scenes: {})", stems.join(", ")))
                    })?;
                    (i, r)
                }
                None if stems.len() == 1 => (0, part),
                None => {
                    return Err(bad(format!(
                        "with several scenes, name one: SCENE/COLUMN (the scenes: {})",
                        stems.join(", ")
                    )))
                }
            };
            let (column, figure) = rest.split_once(':').unwrap_or((rest, "weighted_rms"));
            if column.is_empty() {
                return Err(bad("empty column".into()));
            }
            if !FIGURES.iter().any(|(n, _)| *n == figure) {
                let names: Vec<_> = FIGURES.iter().map(|(n, _)| *n).collect();
                return Err(bad(format!(
                    "unknown figure `{figure}` (use one of {})",
                    names.join(", ")
                )));
            }
            canonical.push(format!("{prefix}{column}:{figure}"));
            terms.push(Term {
                scene,
                column: column.to_string(),
                figure: figure.to_string(),
            });
        }
        Ok(Objective {
            name: canonical.join("+"),
            terms,
        })
    }
}

/// A dynamic study.
#[derive(Debug, Clone)]
pub struct SceneStudy {
    /// The scene files.
    pub scenes: Vec<PathBuf>,
    /// Overrides applied to every variant (after each scene's `[set]`).
    pub fixed: Vec<Override>,
    /// Varied properties.
    pub vary: Vec<Vary>,
    /// Objectives.
    pub objectives: Vec<Objective>,
    /// Run time of every scene instead of its `run.duration_s`, s (quick looks, tests).
    pub duration_s: Option<f64>,
}

/// The figures one run gives, by (column, figure).
type Figures = Vec<(String, String, f64)>;

impl SceneStudy {
    /// The scene files' stems (how objectives name them).
    pub fn stems(scenes: &[PathBuf]) -> Vec<String> {
        scenes
            .iter()
            .map(|p| {
                p.file_stem()
                    .map(|s| s.to_string_lossy().to_string())
                    .unwrap_or_default()
            })
            .collect()
    }

    /// Number of variants.
    pub fn size(&self) -> usize {
        grid_size(&self.vary)
    }

    /// Parameter values of variant `index` (last property varies fastest).
    pub fn params(&self, index: usize) -> Vec<f64> {
        grid_params(&self.vary, index)
    }

    fn overrides(&self, params: &[f64]) -> Vec<Override> {
        let mut ov = self.fixed.clone();
        for (v, x) in self.vary.iter().zip(params) {
            ov.push(Override {
                name: v.name.clone(),
                value: format!("{x}"),
            });
        }
        ov
    }

    fn load(&self, i: usize, params: &[f64]) -> Result<Scene> {
        let mut scene = Scene::load_with(&self.scenes[i], &self.overrides(params))?;
        if let Some(d) = self.duration_s {
            scene.spec.run.duration_s = d;
        }
        Ok(scene)
    }

    /// Checks the study before any run: every scene loads with the first variant, and every
    /// objective term names a column the scene's sections report.
    pub fn check(&self) -> Result<()> {
        if self.vary.is_empty() {
            return Err(Error::Input("a study needs at least one --vary".into()));
        }
        if self.objectives.is_empty() {
            return Err(Error::Input(
                "a study needs at least one --objective".into(),
            ));
        }
        if let Some(d) = self.duration_s {
            if !(d > 0.0 && d.is_finite()) {
                return Err(Error::Input(format!("--duration {d}: must be positive")));
            }
        }
        let p = self.params(0);
        for i in 0..self.scenes.len() {
            let s = self.load(i, &p)?;
            for o in &self.objectives {
                for t in o.terms.iter().filter(|t| t.scene == i) {
                    let stats: Option<Vec<String>> = s.spec.statistics.as_ref().map(|c| {
                        let mut v = c.columns.clone();
                        // A magnitude is reported as NAME_<unit of NAME_x_<unit>>: any suffix.
                        v.extend(c.magnitudes.iter().map(|m| format!("{m}_")));
                        v
                    });
                    if t.figure.starts_with("stat_") {
                        let ok = stats.as_ref().is_some_and(|v| {
                            v.iter().any(|c| {
                                *c == t.column
                                    || (c.ends_with('_') && t.column.starts_with(c.as_str()))
                            })
                        });
                        if !ok {
                            return Err(Error::Input(format!(
                                "--objective {}: {} has no [statistics] section reporting `{}`",
                                o.name,
                                self.scenes[i].display(),
                                t.column
                            )));
                        }
                        continue;
                    }
                    let section: Option<&[String]> = match t.figure.as_str() {
                        f if f.starts_with("frf") => {
                            s.spec.frf.as_ref().map(|c| c.columns.as_slice())
                        }
                        "peak_dev" | "settling_s" => {
                            s.spec.transient.as_ref().map(|c| c.columns.as_slice())
                        }
                        _ => s.spec.comfort.as_ref().map(|c| c.columns.as_slice()),
                    };
                    let name = match t.figure.as_str() {
                        f if f.starts_with("frf") => "[frf]",
                        "peak_dev" | "settling_s" => "[transient]",
                        _ => "[comfort]",
                    };
                    if !section.is_some_and(|c| c.contains(&t.column)) {
                        return Err(Error::Input(format!(
                            "--objective {}: {} has no {name} section listing `{}`",
                            o.name,
                            self.scenes[i].display(),
                            t.column
                        )));
                    }
                }
            }
        }
        Ok(())
    }

    fn figures(scene: &Scene) -> Result<Figures> {
        let rec = scene.run(&mut |_| {})?;
        let mut out = Vec::new();
        for (c, _, f) in scene.comfort(&rec)? {
            for (n, v) in [
                ("weighted_rms", f.weighted_rms_m_s2),
                ("above_4hz", f.weighted_rms_above_4hz_m_s2),
                ("vdv", f.vdv_m_s1_75),
                ("mtvv", f.mtvv_m_s2),
                ("rms", f.rms_m_s2),
            ] {
                out.push((c.clone(), n.to_string(), v));
            }
        }
        if let Some(t) = scene.frf(&rec)? {
            for r in t.responses {
                let f = r.figures;
                for (n, v) in [
                    ("frf_weighted_rms", f.weighted_spectrum_rms),
                    ("frf_peak", f.peak_gain),
                    ("frf_weighted_peak", f.weighted_peak_gain),
                    ("frf_delay", f.delay_s),
                    ("frf_max_delay", f.max_delay_s),
                ] {
                    out.push((r.column.clone(), n.to_string(), v));
                }
            }
        }
        for (c, f) in scene.transient(&rec)? {
            out.push((c.clone(), "peak_dev".into(), f.peak_deviation));
            out.push((c, "settling_s".into(), f.settling_time_s));
        }
        for (c, f) in scene.statistics(&rec)? {
            out.push((c.clone(), "stat_rms".into(), f.rms));
            out.push((c.clone(), "stat_max".into(), f.max));
            if let (Some(r), Some(m)) = (f.rms_above, f.max_above) {
                out.push((c.clone(), "stat_rms_above".into(), r));
                out.push((c, "stat_max_above".into(), m));
            }
        }
        Ok(out)
    }

    /// Runs one variant: every scene, then the objectives.
    pub fn evaluate(&self, index: usize) -> Variant {
        let params = self.params(index);
        let r = self.objectives_at(&params);
        Variant::from_result(index, params, self.objectives.len(), r)
    }

    /// The objectives of the design `params` (one value per --vary): every scene run once.
    pub fn objectives_at(&self, params: &[f64]) -> Result<Vec<f64>> {
        let run = || -> Result<Vec<f64>> {
            let mut figs = Vec::with_capacity(self.scenes.len());
            for i in 0..self.scenes.len() {
                figs.push(Self::figures(&self.load(i, params)?)?);
            }
            self.objectives
                .iter()
                .map(|o| {
                    let mut sum = 0.0;
                    for t in &o.terms {
                        let v = figs[t.scene]
                            .iter()
                            .find(|(c, f, _)| *c == t.column && *f == t.figure)
                            .map(|x| x.2)
                            .ok_or_else(|| {
                                Error::Input(format!(
                                    "{}: no figure {} of {}",
                                    self.scenes[t.scene].display(),
                                    t.figure,
                                    t.column
                                ))
                            })?;
                        sum += v;
                    }
                    if sum.is_finite() {
                        Ok(sum)
                    } else {
                        Err(Error::Input(format!("{} is not finite", o.name)))
                    }
                })
                .collect()
        };
        run()
    }

    /// Evaluates the variants of shard `shard` of `count` in parallel (`jobs` threads; the
    /// machine's cores when `None`), calling `progress` with the number done; marks the Pareto
    /// front. A variant that fails (diverges, cannot be built) is a row with its reason.
    pub fn run(
        &self,
        shard: usize,
        count: usize,
        jobs: Option<usize>,
        progress: &(dyn Fn(usize) + Sync),
    ) -> Result<Vec<Variant>> {
        let indices: Vec<usize> = (0..self.size()).filter(|i| i % count == shard).collect();
        let done = std::sync::atomic::AtomicUsize::new(0);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(jobs.unwrap_or(0))
            .build()
            .map_err(|e| Error::Computation(format!("thread pool: {e}")))?;
        let mut out: Vec<Variant> = pool.install(|| {
            indices
                .par_iter()
                .map(|&i| {
                    let v = self.evaluate(i);
                    let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                    progress(d);
                    v
                })
                .collect()
        });
        mark_pareto(&mut out);
        Ok(out)
    }
}
