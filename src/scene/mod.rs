//! Scene files (`scenes/*.toml`): a model with property overrides, solver settings, initial
//! conditions, inputs and probes, turned into a configured [`Simulation`] and run.
//!
//! - [`file`]: the TOML schema;
//! - this file: loading and checking a scene, its output folder, running it;
//! - `build.rs`: the Rapier world and the probes from a checked scene.
//!
//! Every key is documented in `docs/scenes.md`. Paths are relative to the scene file.

mod build;
mod compare;
pub mod control;
mod driver;
pub mod file;
pub mod frf;
mod linearize;
pub mod optimize;
pub mod road;
pub mod statistics;
pub mod study;

pub use file::{InitialSection, InputSection, ProbeSection, RunSection, SceneFile, SolverSection};

use crate::error::{read_file, Error, Result};
use crate::model::{self, LoadOptions, Model, Override};
use crate::sim::probes::Recorder;
use crate::sim::run::{run_simulation, run_with_poses};
use std::path::{Path, PathBuf};

/// A scene ready to run.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The scene file name.
    pub file: String,
    /// Folder the scene's relative paths start from.
    pub dir: PathBuf,
    /// Parsed contents.
    pub spec: SceneFile,
    /// The loaded model.
    pub model: Model,
}

impl Scene {
    /// Reads and checks a scene file and loads its model.
    pub fn load(path: &Path) -> Result<Scene> {
        Self::load_with(path, &[])
    }

    /// [`Scene::load`] with more xacro property overrides, applied after the scene's `[set]`
    /// (a design study's variant).
    pub fn load_with(path: &Path, extra: &[Override]) -> Result<Scene> {
        let file = path.display().to_string();
        let text = read_file(path)?;
        let spec: SceneFile = toml::from_str(&text).map_err(|e| Error::Scene {
            file: file.clone(),
            key: e
                .span()
                .map(|s| format!("line {}", text[..s.start].matches('\n').count() + 1))
                .unwrap_or_else(|| "-".into()),
            msg: e.message().to_string(),
        })?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let overrides = spec
            .set
            .iter()
            .map(|(k, v)| Override {
                name: k.clone(),
                value: match v {
                    toml::Value::String(s) => s.clone(),
                    other => other.to_string(),
                },
            })
            .chain(extra.iter().cloned())
            .collect();
        let args = spec
            .args
            .iter()
            .map(|(k, v)| model::Arg {
                name: k.clone(),
                value: v.clone(),
            })
            .collect();
        let model = model::load(
            &dir.join(&spec.model),
            &LoadOptions {
                overrides,
                args,
                ..Default::default()
            },
        )?;
        let scene = Scene {
            file,
            dir,
            spec,
            model,
        };
        scene.check()?;
        Ok(scene)
    }

    pub(crate) fn err(&self, key: impl Into<String>, msg: impl Into<String>) -> Error {
        Error::Scene {
            file: self.file.clone(),
            key: key.into(),
            msg: msg.into(),
        }
    }

    fn check(&self) -> Result<()> {
        let r = &self.spec.run;
        if !(r.duration_s > 0.0 && r.duration_s.is_finite()) {
            return Err(self.err(
                "run.duration_s",
                format!("{} must be positive", r.duration_s),
            ));
        }
        let s = &self.spec.solver;
        if !(s.dt_s > 0.0 && s.dt_s.is_finite()) {
            return Err(self.err("solver.dt_s", format!("{} must be positive", s.dt_s)));
        }
        if s.iterations == 0 {
            return Err(self.err("solver.iterations", "must be at least 1"));
        }
        if s.substeps == 0 {
            return Err(self.err("solver.substeps", "must be at least 1"));
        }
        if let Some(o) = r.output_dt_s {
            let k = o / s.dt_s;
            if !(o > 0.0 && o.is_finite() && k >= 1.0 - 1e-6) || (k - k.round()).abs() > 1e-6 {
                return Err(self.err(
                    "run.output_dt_s",
                    format!(
                        "{o} must be a positive multiple of solver.dt_s = {}",
                        s.dt_s
                    ),
                ));
            }
        }
        if s.gravity_m_s2.iter().any(|g| !g.is_finite()) {
            return Err(self.err("solver.gravity_m_s2", "must be finite"));
        }
        Ok(())
    }

    /// The output folder: `--out` if given, else `run.out` relative to the scene file.
    pub fn out_dir(&self, cli: Option<&Path>) -> Option<PathBuf> {
        cli.map(Path::to_path_buf)
            .or_else(|| self.spec.run.out.as_ref().map(|o| self.dir.join(o)))
    }

    /// Runs the scene to its end, calling `progress(fraction)` now and then.
    pub fn run(&self, progress: &mut dyn FnMut(f64)) -> Result<Recorder> {
        let (mut sim, mut probes) = self.build()?;
        run_simulation(
            &mut sim,
            &mut probes,
            self.spec.run.duration_s,
            self.spec.run.output_dt_s,
            progress,
        )
    }

    /// The `[transient]` figures of a recorded run: (column, figures) per column.
    pub fn transient(
        &self,
        rec: &Recorder,
    ) -> Result<Vec<(String, crate::analysis::transient::TransientFigures)>> {
        let Some(c) = &self.spec.transient else {
            return Ok(Vec::new());
        };
        let t = rec.column("t_s").unwrap_or_default();
        let mut out = Vec::new();
        for (i, col) in c.columns.iter().enumerate() {
            let key = format!("transient.columns[{i}]");
            let x = self.column_of(rec, &key, col)?;
            let f = crate::analysis::transient::figures(
                col,
                &t,
                &x,
                c.from_s,
                c.band,
                c.final_window_s,
            )
            .map_err(|e| self.err(&key, e.to_string()))?;
            out.push((col.clone(), f));
        }
        Ok(out)
    }

    /// The `[comfort]` figures of a recorded run: (column, axis, figures) per column.
    pub fn comfort(
        &self,
        rec: &Recorder,
    ) -> Result<Vec<(String, char, crate::analysis::comfort::ComfortFigures)>> {
        use crate::analysis::comfort::{axis_of, figures, ComfortSignal};
        let Some(c) = &self.spec.comfort else {
            return Ok(Vec::new());
        };
        let t = rec.column("t_s").unwrap_or_default();
        if t.len() < 2 {
            return Err(Error::Scene {
                file: self.file.clone(),
                key: "comfort".into(),
                msg: "the run recorded fewer than two rows".into(),
            });
        }
        let fs = (t.len() - 1) as f64 / (t[t.len() - 1] - t[0]);
        let mut out = Vec::new();
        for (i, col) in c.columns.iter().enumerate() {
            let key = format!("comfort.columns[{i}]");
            let bad = |msg: String| Error::Scene {
                file: self.file.clone(),
                key: key.clone(),
                msg,
            };
            let axis = axis_of(col).ok_or_else(|| {
                bad(format!("`{col}` is not an acceleration column (NAME_x_m_s2, NAME_y_m_s2 or NAME_z_m_s2)"))
            })?;
            let data = self.column_of(rec, &key, col)?;
            let f = figures(
                &ComfortSignal {
                    name: col.clone(),
                    axis,
                    samples: &data,
                },
                fs,
                c.settle_s,
            )
            .map_err(|e| bad(e.to_string()))?;
            out.push((col.clone(), axis, f));
        }
        Ok(out)
    }

    /// [`Scene::run`], also recording every link's world pose at the output times (what
    /// `truckdyn view --replay` plays back): (probe table, pose table with columns
    /// `t_s, <link>_x_m, <link>_y_m, <link>_z_m, <link>_qw, <link>_qx, <link>_qy, <link>_qz`
    /// for every link, then `<element>_line_force_n` for every force element).
    pub fn run_with_poses(&self, progress: &mut dyn FnMut(f64)) -> Result<(Recorder, Recorder)> {
        self.run_profiled(progress).map(|(r, p, _)| (r, p))
    }

    /// [`Scene::run_with_poses`] with the step loop's clock on: also where the time went.
    pub fn run_profiled(
        &self,
        progress: &mut dyn FnMut(f64),
    ) -> Result<(Recorder, Recorder, crate::sim::StepTimings)> {
        let (mut sim, mut probes) = self.build()?;
        sim.set_profiling(true);
        let (rec, poses) = run_with_poses(
            &mut sim,
            &mut probes,
            self.spec.run.duration_s,
            self.spec.run.output_dt_s,
            progress,
        )?;
        Ok((rec, poses, sim.timings()))
    }
}
