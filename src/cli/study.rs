//! `truckdyn study`: design studies over xacro properties with a Pareto front, kinematic
//! (`--urdf`: K&C objectives) or dynamic (`--scene`: comfort, frequency-response and transient
//! objectives of scene runs); `study merge`.

use crate::error::{Error, Result};
use crate::kinematics::study::{self, Study, Variant, Vary};
use crate::model::Override;
use crate::plot::{self, Panel, Series};
use clap::{Args, Subcommand};
use std::path::{Path, PathBuf};

/// `truckdyn study` flags.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct StudyArgs {
    /// `merge` combines shard outputs.
    #[command(subcommand)]
    pub merge: Option<StudyTool>,
    /// Model file (.urdf.xacro): a kinematic study (K&C sweeps of every variant).
    #[arg(long, conflicts_with = "scene")]
    pub urdf: Option<PathBuf>,
    /// Scene file (repeatable): a dynamic study, every variant runs every scene (in parallel
    /// over the variants) and the objectives come from the runs' [comfort], [frf] and
    /// [transient] figures.
    #[arg(long)]
    pub scene: Vec<PathBuf>,
    /// A varied property NAME=FROM:TO:COUNT (SI; endpoints included; repeatable).
    #[arg(long)]
    pub vary: Vec<Vary>,
    /// A fixed override for every variant: --set name=value (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<Override>,
    /// With --urdf: a hardpoint table (CSV name, x_m, y_m, z_m) fixed for every variant, as
    /// --set NAME_x=... for each row (before --set and --vary).
    #[arg(long, value_name = "FILE.csv", requires = "urdf")]
    pub hardpoints: Option<PathBuf>,
    /// Objective to minimise (repeatable). With --urdf: roll_steer (deg/deg), toe_variation
    /// (deg), bump_steer (deg/m), camber_variation (deg), track_variation (m), ackermann_error
    /// (deg); default roll_steer and toe_variation. With --scene: [SCENE/]COLUMN[:FIGURE], terms
    /// joined by + are summed; SCENE is a scene file's stem (needed with several scenes);
    /// FIGURE: weighted_rms (default, m/s²), above_4hz (m/s²), vdv (m/s^1.75), mtvv (m/s²), rms
    /// (m/s²) from [comfort]; frf_weighted_rms, frf_peak, frf_weighted_peak (column unit per
    /// reference unit) from [frf]; peak_dev (column unit), settling_s (s) from [transient];
    /// stat_rms, stat_max, stat_rms_above, stat_max_above (column unit) from [statistics].
    #[arg(long)]
    pub objective: Vec<String>,
    /// With --scene: run every scene for this long instead of its run.duration_s, s.
    #[arg(long, value_name = "SECONDS")]
    pub duration: Option<f64>,
    /// With --scene: threads for the runs (default: the machine's cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Wheel links LEFT,RIGHT.
    #[arg(long, default_value = "wheel_left,wheel_right")]
    pub wheels: String,
    /// The rack joint.
    #[arg(long, default_value = "rack")]
    pub rack: String,
    /// Evaluate shard I of N (variants with index % N == I), e.g. 0/4.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Instead of the grid, minimise the first objective over the box of the --vary ranges
    /// (FROM and TO bound each property, the start is its middle grid value): with --scene by
    /// Nelder–Mead, with --urdf by COBYLA subject to the --constraint windows; prints the
    /// start and the optimum with every objective; --out writes optimize.csv (every
    /// evaluation).
    #[arg(long)]
    pub optimize: bool,
    /// With --urdf --optimize: keep a quantity within LO:HI (repeatable; any objective name,
    /// e.g. roll_centre_height=0.15:0.30 in m, kpi=7:9 in deg).
    #[arg(long, value_name = "NAME=LO:HI", requires = "optimize")]
    pub constraint: Vec<String>,
    /// With --urdf: instead of the grid, the sensitivity of every objective to every hardpoint
    /// coordinate of the model (or to the --vary properties at their middle grid values):
    /// central differences of ±--step; prints property, value and d(objective)/d(property)
    /// (objective unit per property unit: per m for hardpoints); --out writes
    /// sensitivity.csv.
    #[arg(long, requires = "urdf", conflicts_with = "optimize")]
    pub sensitivity: bool,
    /// With --sensitivity: the finite-difference step, in the properties' unit (m for
    /// hardpoints).
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    /// With --optimize: the largest number of scene evaluations.
    #[arg(long, default_value_t = 200)]
    pub max_evals: usize,
    /// Output folder: study.csv, effects.csv (each objective's mean at each value of each
    /// property) and study.png with two or more objectives.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `truckdyn study merge`.
#[derive(Debug, Subcommand)]
pub enum StudyTool {
    /// Merge shard folders (their study.csv) into one study with the Pareto front recomputed.
    Merge {
        /// Shard folders or CSV files.
        inputs: Vec<PathBuf>,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
    },
}

fn write(dir: &Path, params: &[String], objectives: &[String], vs: &[Variant]) -> Result<()> {
    super::create_dir(dir)?;
    let csv = study::to_csv(params, objectives, vs);
    super::emit(&csv, Some(&dir.join("study.csv")))?;
    if !params.is_empty() && !vs.is_empty() {
        let means = study::level_means(params.len(), vs);
        let path = dir.join("effects.csv");
        super::emit(&study::effects_csv(params, objectives, &means), Some(&path))?;
        eprintln!(
            "wrote {} (each objective's mean at each value of each property)",
            path.display()
        );
    }
    if objectives.len() >= 2 {
        let (ok, front): (Vec<&Variant>, Vec<&Variant>) = (
            vs.iter().filter(|v| v.status == "ok").collect(),
            vs.iter().filter(|v| v.pareto).collect(),
        );
        // One panel per pair of objectives (1–2, 3–4, …); with more than two objectives the
        // front is over all of them, so each panel shows a projection and no front line.
        let n = objectives.len();
        let mut panels = Vec::new();
        for i in (0..n).step_by(2) {
            let j = if i + 1 < n { i + 1 } else { 0 };
            let cloud = |set: &[&Variant], name: &str, hollow: bool| Series {
                name: name.into(),
                x: set.iter().map(|v| v.objectives[i]).collect(),
                y: set.iter().map(|v| v.objectives[j]).collect(),
                dashed: hollow,
            };
            let mut series = Vec::new();
            if n == 2 {
                let mut sorted = front.clone();
                sorted.sort_by(|a, b| a.objectives[0].total_cmp(&b.objectives[0]));
                series.push(Series {
                    name: String::new(),
                    x: sorted.iter().map(|v| v.objectives[0]).collect(),
                    y: sorted.iter().map(|v| v.objectives[1]).collect(),
                    dashed: false,
                });
            }
            panels.push(Panel {
                title: if n == 2 {
                    format!(
                        "Design study: {} variants, {} on the Pareto front",
                        vs.len(),
                        front.len()
                    )
                } else {
                    format!(
                        "Design study: {} variants, {} on the front of all {n} objectives (objectives {} and {})",
                        vs.len(),
                        front.len(),
                        i + 1,
                        j + 1
                    )
                },
                x_label: objectives[i].clone(),
                y_label: objectives[j].clone(),
                series,
                points: vec![
                    cloud(&ok, "variants", false),
                    cloud(&front, "Pareto front", true),
                ],
                ..Default::default()
            });
        }
        let h = 750 * panels.len() as u32;
        plot::draw(&dir.join("study.png"), &panels, 1000, h.min(2250))?;
    }
    if let Some(panels) = grid_lines(params, objectives, vs) {
        let h = 500 * panels.len() as u32;
        plot::draw(&dir.join("study_lines.png"), &panels, 1000, h.min(2500))?;
        eprintln!("wrote {}", dir.join("study_lines.png").display());
    }
    eprintln!("wrote {}", dir.join("study.csv").display());
    Ok(())
}

/// For a complete grid of two properties: one panel per objective (up to five), the objective
/// against the second property, one line per value of the first (at most seven, evenly
/// picked), log scale when the objective spans more than two decades.
fn grid_lines(params: &[String], objectives: &[String], vs: &[Variant]) -> Option<Vec<Panel>> {
    if params.len() != 2 || vs.is_empty() {
        return None;
    }
    let uniq = |k: usize| {
        let mut v: Vec<f64> = vs.iter().map(|x| x.params[k]).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    let (a, b) = (uniq(0), uniq(1));
    if b.len() < 2 || a.len() * b.len() != vs.len() || vs.iter().any(|v| v.status != "ok") {
        return None;
    }
    let picks: Vec<usize> = if a.len() <= 7 {
        (0..a.len()).collect()
    } else {
        (0..7).map(|i| i * (a.len() - 1) / 6).collect()
    };
    let mut panels = Vec::new();
    for (k, o) in objectives.iter().enumerate().take(5) {
        let all: Vec<f64> = vs.iter().map(|v| v.objectives[k]).collect();
        let (lo, hi) = all.iter().fold((f64::INFINITY, 0.0f64), |(l, h), &x| {
            (if x > 0.0 { l.min(x) } else { l }, h.max(x))
        });
        let log = lo.is_finite() && lo > 0.0 && hi / lo > 100.0 && all.iter().all(|&x| x > 0.0);
        let series = picks
            .iter()
            .map(|&i| {
                let mut pts: Vec<(f64, f64)> = vs
                    .iter()
                    .filter(|v| v.params[0] == a[i])
                    .map(|v| (v.params[1], v.objectives[k]))
                    .collect();
                pts.sort_by(|x, y| x.0.total_cmp(&y.0));
                Series {
                    name: format!("{} = {}", params[0], a[i]),
                    x: pts.iter().map(|p| p.0).collect(),
                    y: pts.iter().map(|p| p.1).collect(),
                    dashed: false,
                }
            })
            .collect();
        panels.push(Panel {
            title: format!("{o} over {}, one line per {}", params[1], params[0]),
            x_label: params[1].clone(),
            y_label: o.clone(),
            log_y: log,
            series,
            ..Default::default()
        });
    }
    Some(panels)
}

pub(super) fn run(a: &StudyArgs) -> Result<()> {
    if let Some(StudyTool::Merge { inputs, out }) = &a.merge {
        let mut texts = Vec::new();
        for p in inputs {
            let f = if p.is_dir() {
                p.join("study.csv")
            } else {
                p.clone()
            };
            texts.push((f.display().to_string(), crate::error::read_file(&f)?));
        }
        let (params, objectives, vs) = study::merge(&texts)?;
        eprintln!("merged {} variants from {} shard(s)", vs.len(), texts.len());
        return write(out, &params, &objectives, &vs);
    }
    let (shard, count) = shard_of(a.shard.as_deref())?;
    if !a.scene.is_empty() {
        return run_scenes(a, shard, count);
    }
    let urdf = a
        .urdf
        .as_ref()
        .ok_or_else(|| Error::Input("study: --urdf FILE or --scene FILE is required".into()))?;
    let (l, r) = a
        .wheels
        .split_once(',')
        .ok_or_else(|| Error::Input(format!("--wheels {}: expected LEFT,RIGHT", a.wheels)))?;
    let objectives = if a.objective.is_empty() {
        vec!["roll_steer".to_string(), "toe_variation".to_string()]
    } else {
        a.objective.clone()
    };
    let st = Study {
        text: crate::error::read_file(urdf)?,
        file: urdf.display().to_string(),
        fixed: super::load_args::overrides(a.hardpoints.as_deref(), &a.set)?,
        vary: a.vary.clone(),
        objectives,
        wheels: (l.trim().into(), r.trim().into(), a.rack.clone()),
    };
    if a.sensitivity {
        return sensitivity(a, &st);
    }
    if a.optimize {
        return optimize_kinematic(a, &st);
    }
    st.check()?;
    let total = (0..st.size()).filter(|i| i % count == shard).count();
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(total as u64),
        indicatif::ProgressDrawTarget::stderr(),
    );
    let start = std::time::Instant::now();
    let vs = st.run(shard, count, &|d| {
        if start.elapsed().as_millis() > 1500 {
            bar.set_position(d as u64);
        }
    });
    bar.finish_and_clear();
    let failed = vs.iter().filter(|v| v.status != "ok").count();
    eprintln!(
        "{} variants in {:.2} s ({failed} failed), {} on the Pareto front",
        vs.len(),
        start.elapsed().as_secs_f64(),
        vs.iter().filter(|v| v.pareto).count()
    );
    let names: Vec<String> = st.vary.iter().map(|v| v.name.clone()).collect();
    match &a.out {
        Some(dir) => write(dir, &names, &st.objectives, &vs),
        None => super::emit(&study::to_csv(&names, &st.objectives, &vs), None),
    }
}

/// `--sensitivity`: the gradient table.
fn sensitivity(a: &StudyArgs, st: &Study) -> Result<()> {
    st.check_objectives()?;
    if !(a.step > 0.0 && a.step.is_finite()) {
        return Err(Error::Input(format!("--step {} must be positive", a.step)));
    }
    let params: Vec<(String, f64)> = if st.vary.is_empty() {
        let m = st.base_model()?;
        if m.hardpoints.is_empty() {
            return Err(Error::Input(format!(
                "{}: no <truckdyn:hardpoint> to perturb; name the properties with --vary",
                m.source
            )));
        }
        m.hardpoints
            .iter()
            .flat_map(|h| {
                ["x", "y", "z"]
                    .into_iter()
                    .zip([h.point.x, h.point.y, h.point.z])
                    .map(|(ax, v)| (format!("{}_{ax}", h.name), v))
                    .collect::<Vec<_>>()
            })
            .collect()
    } else {
        st.vary
            .iter()
            .map(|v| (v.name.clone(), v.values[v.values.len() / 2]))
            .collect()
    };
    let t0 = std::time::Instant::now();
    let rows = st.sensitivity(&params, a.step);
    eprintln!(
        "sensitivity of {} objective(s) to {} properties (±{} central differences) in {:.2} s",
        st.objectives.len(),
        rows.len(),
        a.step,
        t0.elapsed().as_secs_f64()
    );
    let mut csv = String::from("property,value");
    for o in &st.objectives {
        csv.push_str(&format!(",d_{o}"));
    }
    csv.push_str(",status\n");
    for r in &rows {
        csv.push_str(&format!("{},{}", r.property, r.value));
        for g in &r.gradient {
            if g.is_finite() {
                csv.push_str(&format!(",{g:.6e}"));
            } else {
                csv.push(',');
            }
        }
        csv.push_str(&format!(",{}\n", r.status));
    }
    match &a.out {
        Some(dir) => {
            super::create_dir(dir)?;
            super::emit(&csv, Some(&dir.join("sensitivity.csv")))?;
            eprintln!("wrote {}", dir.join("sensitivity.csv").display());
            Ok(())
        }
        None => super::emit(&csv, None),
    }
}

/// `--urdf --optimize`: COBYLA with the constraint windows.
fn optimize_kinematic(a: &StudyArgs, st: &Study) -> Result<()> {
    let mut cons = Vec::new();
    for c in &a.constraint {
        let bad = || Error::Input(format!("--constraint {c}: expected NAME=LO:HI"));
        let (n, r) = c.split_once('=').ok_or_else(bad)?;
        let (lo, hi) = r.split_once(':').ok_or_else(bad)?;
        let (lo, hi): (f64, f64) = (
            lo.trim().parse().map_err(|_| bad())?,
            hi.trim().parse().map_err(|_| bad())?,
        );
        if !(lo.is_finite() && hi.is_finite()) {
            return Err(bad());
        }
        cons.push((n.trim().to_string(), lo, hi));
    }
    let t0 = std::time::Instant::now();
    let opt = st.optimize(&cons, a.max_evals)?;
    eprintln!(
        "COBYLA on `{}` with {} constraint(s): {} evaluations in {:.2} s ({})",
        st.objectives[0],
        cons.len(),
        opt.history.len(),
        t0.elapsed().as_secs_f64(),
        opt.status
    );
    let params: Vec<String> = st.vary.iter().map(|v| v.name.clone()).collect();
    let Some(best) = &opt.best else {
        return Err(Error::Computation(format!(
            "no evaluated variant meets the constraints ({} evaluations)",
            opt.history.len()
        )));
    };
    let mut t = String::new();
    use std::fmt::Write;
    let w = params
        .iter()
        .chain(&opt.names)
        .map(|n| n.len())
        .max()
        .unwrap_or(8)
        .max(8);
    let _ = writeln!(t, "{:<w$}  {:>14}  {:>14}", "", "start", "optimum");
    for (i, n) in params.iter().chain(&opt.names).enumerate() {
        let (s0, s1) = if i < params.len() {
            (opt.start.params[i], best.params[i])
        } else {
            let k = i - params.len();
            (opt.start.objectives[k], best.objectives[k])
        };
        let _ = writeln!(t, "{n:<w$}  {s0:>14.6e}  {s1:>14.6e}");
    }
    print!("{t}");
    if let Some(dir) = &a.out {
        super::create_dir(dir)?;
        let csv = study::to_csv(&params, &opt.names, &opt.history);
        super::emit(&csv, Some(&dir.join("optimize.csv")))?;
        eprintln!("wrote {}", dir.join("optimize.csv").display());
    }
    Ok(())
}

/// `--shard I/N` → (I, N); (0, 1) without it.
fn shard_of(s: Option<&str>) -> Result<(usize, usize)> {
    let Some(s) = s else {
        return Ok((0, 1));
    };
    let bad = || Error::Input(format!("--shard {s}: expected I/N with 0 ≤ I < N"));
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

/// The dynamic study of `--scene`.
fn run_scenes(a: &StudyArgs, shard: usize, count: usize) -> Result<()> {
    use crate::scene::study::{Objective, SceneStudy};
    let stems = SceneStudy::stems(&a.scene);
    if a.objective.is_empty() {
        return Err(Error::Input(
            "study --scene: name at least one --objective [SCENE/]COLUMN[:FIGURE]".into(),
        ));
    }
    let objectives = a
        .objective
        .iter()
        .map(|o| Objective::parse(o, &stems))
        .collect::<Result<Vec<_>>>()?;
    let st = SceneStudy {
        scenes: a.scene.clone(),
        fixed: super::load_args::overrides(a.hardpoints.as_deref(), &a.set)?,
        vary: a.vary.clone(),
        objectives,
        duration_s: a.duration,
    };
    if a.optimize {
        return optimize(a, &st);
    }
    st.check()?;
    let total = (0..st.size()).filter(|i| i % count == shard).count();
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(total as u64),
        indicatif::ProgressDrawTarget::stderr(),
    );
    let start = std::time::Instant::now();
    let vs = st.run(shard, count, a.jobs, &|d| bar.set_position(d as u64))?;
    bar.finish_and_clear();
    let failed = vs.iter().filter(|v| v.status != "ok").count();
    eprintln!(
        "{} variants x {} scene(s) in {:.1} s ({failed} failed), {} on the Pareto front",
        vs.len(),
        st.scenes.len(),
        start.elapsed().as_secs_f64(),
        vs.iter().filter(|v| v.pareto).count()
    );
    let names: Vec<String> = st.vary.iter().map(|v| v.name.clone()).collect();
    let objectives: Vec<String> = st.objectives.iter().map(|o| o.name.clone()).collect();
    match &a.out {
        Some(dir) => write(dir, &names, &objectives, &vs),
        None => super::emit(&study::to_csv(&names, &objectives, &vs), None),
    }
}

/// `study --scene ... --optimize`.
fn optimize(a: &StudyArgs, st: &crate::scene::study::SceneStudy) -> Result<()> {
    let t0 = std::time::Instant::now();
    let opt = st.optimize(a.max_evals)?;
    let names: Vec<String> = st.vary.iter().map(|v| v.name.clone()).collect();
    let objectives: Vec<String> = st.objectives.iter().map(|o| o.name.clone()).collect();
    eprintln!(
        "Nelder–Mead on `{}`: {} evaluations in {:.1} s",
        objectives[0],
        opt.history.len(),
        t0.elapsed().as_secs_f64()
    );
    let mut t = String::new();
    use std::fmt::Write;
    let w = names
        .iter()
        .chain(&objectives)
        .map(|n| n.len())
        .max()
        .unwrap_or(8)
        .max(8);
    let _ = writeln!(
        t,
        "{:<w$}  {:>14}  {:>14}  {:>8}",
        "", "start", "optimum", "change %"
    );
    for (i, n) in names.iter().enumerate() {
        let _ = writeln!(
            t,
            "{n:<w$}  {:>14.6e}  {:>14.6e}",
            opt.start.params[i], opt.best.params[i]
        );
    }
    for (i, n) in objectives.iter().enumerate() {
        let (s0, s1) = (opt.start.objectives[i], opt.best.objectives[i]);
        let _ = writeln!(
            t,
            "{n:<w$}  {s0:>14.6e}  {s1:>14.6e}  {:>8.2}",
            (s1 - s0) / s0 * 100.0
        );
    }
    print!("{t}");
    if let Some(dir) = &a.out {
        super::create_dir(dir)?;
        let mut csv = String::from("evaluation");
        for n in names.iter().chain(&objectives) {
            csv.push(',');
            csv.push_str(n);
        }
        csv.push('\n');
        for (k, e) in opt.history.iter().enumerate() {
            csv.push_str(&k.to_string());
            for v in e.params.iter().chain(&e.objectives) {
                csv.push_str(&format!(",{v}"));
            }
            csv.push('\n');
        }
        super::emit(&csv, Some(&dir.join("optimize.csv")))?;
        eprintln!("wrote {}", dir.join("optimize.csv").display());
    }
    Ok(())
}
