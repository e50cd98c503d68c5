//! `truckdyn run SCENE.toml`.

use crate::error::{Error, Result};
use crate::model::Override;
use crate::scene::Scene;
use crate::sim::probes::Recorder;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// `truckdyn run` flags: the scene, and changes to it for one run.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// Scene file (TOML), see docs/scenes.md.
    pub scene: PathBuf,
    /// Output folder (default: the scene's `run.out`; without either, the CSV goes to stdout).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Override a xacro property of the scene's model after its [set]: --set name=value (SI
    /// units; repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<Override>,
    /// Vehicle speed, km/h: [vehicle] speed_m_s and the speed controller's target.
    #[arg(long, value_name = "KM_H")]
    pub speed_kmh: Option<f64>,
    /// ISO 8608 road class A–H: the scene's [road] becomes a generated random road of that
    /// class (its length, tracks and start kept; 2000 m if it had none).
    #[arg(long, value_name = "CLASS")]
    pub road_class: Option<String>,
    /// Seed of the random road.
    #[arg(long, value_name = "N")]
    pub road_seed: Option<u64>,
    /// A measured road profile, CSV with columns x_m,z_m or x_m,z_left_m,z_right_m (m): the
    /// scene's [road] becomes that profile (relative to the working directory).
    #[arg(long, value_name = "CSV", conflicts_with = "road_class")]
    pub road_file: Option<PathBuf>,
    /// Simulated time, s (instead of run.duration_s).
    #[arg(long, value_name = "SECONDS")]
    pub duration: Option<f64>,
}

impl RunArgs {
    /// The scene with this run's changes applied.
    pub fn scene(&self) -> Result<Scene> {
        let mut scene = Scene::load_with(&self.scene, &self.set)?;
        let bad = |flag: &str, msg: String| Error::Input(format!("{flag}: {msg}"));
        if let Some(v) = self.speed_kmh {
            set_speed(&mut scene, v)?;
        }
        if self.road_class.is_some() || self.road_seed.is_some() || self.road_file.is_some() {
            let road = scene.spec.road.get_or_insert_with(|| {
                toml::from_str("type = \"flat\"").expect("a flat road section parses")
            });
            if let Some(c) = &self.road_class {
                road.kind = "iso8608".into();
                road.class = Some(c.clone());
                road.length_m = road.length_m.or(Some(2000.0));
                road.file = None;
            }
            if let Some(f) = &self.road_file {
                road.kind = "csv".into();
                road.file = Some(std::env::current_dir().unwrap_or_default().join(f));
                road.class = None;
            }
            if let Some(s) = self.road_seed {
                if road.kind != "iso8608" {
                    return Err(bad(
                        "--road-seed",
                        "needs a random road (--road-class or an iso8608 [road])".into(),
                    ));
                }
                road.seed = s;
            }
            road.surface(&scene.dir)
                .map_err(|e| Error::Input(format!("{}: {e}", scene.file)))?;
        }
        if let Some(d) = self.duration {
            set_duration(&mut scene, d)?;
        }
        Ok(scene)
    }
}

/// `--speed-kmh`: the scene's [vehicle] initial speed and its speed controller's target.
pub(super) fn set_speed(scene: &mut Scene, v: f64) -> Result<()> {
    let bad = |msg: String| Error::Input(format!("--speed-kmh: {msg}"));
    if !(v.is_finite() && (0.0..=250.0).contains(&v)) {
        return Err(bad(format!("{v} must be in [0, 250] km/h")));
    }
    let veh = scene
        .spec
        .vehicle
        .as_mut()
        .ok_or_else(|| bad(format!("{} has no [vehicle] section", scene.file)))?;
    veh.speed_m_s = Some(v / 3.6);
    if let Some(c) = veh.speed_control.as_mut() {
        c.target_m_s = Some(v / 3.6);
    }
    Ok(())
}

/// `--duration`: the scene's simulated time.
pub(super) fn set_duration(scene: &mut Scene, d: f64) -> Result<()> {
    if !(d > 0.0 && d.is_finite()) {
        return Err(Error::Input(format!("--duration: {d} must be positive")));
    }
    scene.spec.run.duration_s = d;
    Ok(())
}

pub(super) fn run(a: &RunArgs) -> Result<()> {
    let out = a.out.as_deref();
    let scene = a.scene()?;
    for n in &scene.model.notes {
        eprintln!("note: {n}");
    }
    let start = Instant::now();
    let mut bar: Option<indicatif::ProgressBar> = None;
    let mut progress = |f: f64| {
        // Only runs longer than a couple of seconds get a bar.
        if bar.is_none() && start.elapsed() > Duration::from_millis(1500) && f < 1.0 {
            let b = indicatif::ProgressBar::with_draw_target(
                Some(1000),
                indicatif::ProgressDrawTarget::stderr(),
            );
            b.set_style(
                indicatif::ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:40}] {percent}% eta {eta}",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            bar = Some(b);
        }
        if let Some(b) = &bar {
            b.set_position((f * 1000.0) as u64);
        }
    };
    let rec = scene.run_profiled(&mut progress);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let (rec, poses, timings) = rec?;
    let wall = start.elapsed().as_secs_f64();
    let sim_t = scene.spec.run.duration_s;
    eprintln!(
        "simulated {sim_t} s in {wall:.3} s wall ({:.0}x real time), {} rows",
        sim_t / wall.max(1e-9),
        rec.rows.len()
    );
    eprintln!("{}", timings.summary());
    let stats: serde_json::Map<String, serde_json::Value> = rec
        .stats()
        .into_iter()
        .map(|(k, v)| (k, serde_json::to_value(v).unwrap_or_default()))
        .collect();
    let comfort = scene.comfort(&rec)?;
    let transient = scene.transient(&rec)?;
    let frf = scene.frf(&rec)?;
    let statistics = scene.statistics(&rec)?;
    let summary = serde_json::json!({
        "scene": scene.file,
        "label": scene.spec.comfort.as_ref().and_then(|c| c.label.clone()),
        "model": scene.model.source,
        "duration_s": sim_t,
        "dt_s": scene.spec.solver.dt_s,
        "steps": (sim_t / scene.spec.solver.dt_s).round() as u64,
        "wall_time_s": wall,
        "timings": timings,
        "columns": stats,
        "comfort": comfort
            .iter()
            .map(|(c, a, f)| serde_json::json!({"column": c, "axis": a.to_string(), "weighting": crate::analysis::comfort::weighting_for(*a).name(), "figures": f}))
            .collect::<Vec<_>>(),
        "transient": transient
            .iter()
            .map(|(c, f)| serde_json::json!({"column": c, "figures": f}))
            .collect::<Vec<_>>(),
        "frf": frf.as_ref().map(|t| t
            .responses
            .iter()
            .map(|r| serde_json::json!({"column": r.column, "figures": r.figures}))
            .collect::<Vec<_>>()),
        "statistics": statistics
            .iter()
            .map(|(c, f)| serde_json::json!({"column": c, "figures": f}))
            .collect::<Vec<_>>(),
    });
    let mut comfort_table =
        comfort_table(&comfort, scene.spec.comfort.as_ref().map(|c| c.settle_s));
    if let Some(tr) = &scene.spec.transient {
        let t = transient_table(&transient, tr.from_s, tr.band);
        comfort_table = Some(comfort_table.unwrap_or_default() + &t);
    }
    if let Some(t) = &frf {
        comfort_table = Some(comfort_table.unwrap_or_default() + &frf_table(t));
    }
    if let Some(st) = &scene.spec.statistics {
        let t = statistics_table(&statistics, st.from_s);
        comfort_table = Some(comfort_table.unwrap_or_default() + &t);
    }
    match scene.out_dir(out) {
        Some(dir) => {
            super::create_dir(&dir)?;
            if let Some(t) = &frf {
                super::emit(&t.to_csv(), Some(&dir.join("frf.csv")))?;
                frf_plot(t, &dir.join("frf.png"))?;
                eprintln!("wrote {} and frf.png", dir.join("frf.csv").display());
            }
            let csv_path = dir.join("timeseries.csv");
            write_table(&rec, &csv_path)?;
            let pose_path = dir.join("poses.csv");
            write_table(&poses, &pose_path)?;
            let sum_path = dir.join("summary.json");
            let text = serde_json::to_string_pretty(&summary).unwrap_or_default();
            super::emit(&(text + "\n"), Some(&sum_path))?;
            eprintln!(
                "wrote {}, {} and {}",
                csv_path.display(),
                pose_path.display(),
                sum_path.display()
            );
            if let Some(t) = &comfort_table {
                print!("{t}");
            }
        }
        None => {
            rec.write_csv(std::io::stdout().lock())
                .map_err(|e| Error::Input(format!("stdout: {e}")))?;
            if let Some(t) = &comfort_table {
                eprint!("{t}");
            }
        }
    }
    Ok(())
}

/// The `[statistics]` table `truckdyn run` prints after the run.
fn statistics_table(rows: &[(String, crate::scene::statistics::Statistic)], from_s: f64) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Statistics from {from_s} s (deviation from the window's mean; the column's unit; \
         *_above: the part above [statistics] above_hz)"
    );
    let w = rows.iter().map(|r| r.0.len()).max().unwrap_or(6).max(6);
    let above = rows.iter().any(|r| r.1.rms_above.is_some());
    let _ = write!(
        s,
        "{:<w$}  {:>12}  {:>12}  {:>12}  {:>11}",
        "column", "rms", "max", "mean", "dominant_hz"
    );
    let _ = writeln!(
        s,
        "{}",
        if above {
            "     rms_above     max_above"
        } else {
            ""
        }
    );
    for (c, f) in rows {
        let _ = write!(
            s,
            "{c:<w$}  {:>12.4e}  {:>12.4e}  {:>12.4e}  {:>11.2}",
            f.rms, f.max, f.mean, f.dominant_hz
        );
        match (f.rms_above, f.max_above) {
            (Some(r), Some(m)) => {
                let _ = writeln!(s, "  {r:>12.4e}  {m:>12.4e}");
            }
            _ => {
                let _ = writeln!(s);
            }
        }
    }
    s
}

/// The `[frf]` figures `truckdyn run` prints after the comfort table.
fn frf_table(t: &crate::scene::frf::FrfTable) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let (lo, hi) = (
        t.freq_hz.first().copied().unwrap_or(0.0),
        t.freq_hz.last().copied().unwrap_or(0.0),
    );
    let _ = writeln!(
        s,
        "Frequency response {lo:.2} – {hi:.2} Hz (H1; gains per reference unit; weighted = ISO 2631-1 Wd/Wk)"
    );
    let w = t
        .responses
        .iter()
        .map(|r| r.column.len())
        .max()
        .unwrap_or(6)
        .max(6);
    let _ = writeln!(
        s,
        "{:<w$}  peak_gain  peak_hz  weighted_peak  weighted_hz  weighted_spectrum_rms  coherence  delay_s  max_delay_s",
        "column"
    );
    for r in &t.responses {
        let f = &r.figures;
        let _ = writeln!(
            s,
            "{:<w$}  {:>9.3e}  {:>7.2}  {:>13.3e}  {:>11.2}  {:>21.3e}  {:>9.3}  {:>7.4}  {:>11.4}",
            r.column,
            f.peak_gain,
            f.peak_freq_hz,
            f.weighted_peak_gain,
            f.weighted_peak_freq_hz,
            f.weighted_spectrum_rms,
            f.mean_coherence,
            f.delay_s,
            f.max_delay_s
        );
    }
    s
}

/// frf.png: the gains (top) and the weighted gains (bottom) against frequency.
fn frf_plot(t: &crate::scene::frf::FrfTable, path: &Path) -> Result<()> {
    use crate::plot::{Panel, Series};
    let series = |weighted: bool| -> Vec<Series> {
        t.responses
            .iter()
            .filter_map(|r| {
                let y = if weighted {
                    r.weighted_gain.clone()?
                } else {
                    r.gain.clone()
                };
                Some(Series {
                    name: r.column.clone(),
                    x: t.freq_hz.clone(),
                    y,
                    dashed: false,
                })
            })
            .collect()
    };
    let mut panels = vec![Panel {
        title: "Frequency response (H1)".into(),
        x_label: "frequency (Hz)".into(),
        y_label: "gain (column unit per reference unit)".into(),
        log_x: true,
        series: series(false),
        ..Default::default()
    }];
    let weighted = series(true);
    if !weighted.is_empty() {
        panels.push(Panel {
            title: "ISO 2631-1 weighted acceleration spectrum".into(),
            x_label: "frequency (Hz)".into(),
            y_label: "weighted gain (m/s² per reference unit)".into(),
            log_x: true,
            series: weighted,
            ..Default::default()
        });
    }
    let h = 520 * panels.len() as u32;
    crate::plot::draw(path, &panels, 1000, h)
}

/// The transient table `truckdyn run` prints after the comfort table.
fn transient_table(
    rows: &[(String, crate::analysis::transient::TransientFigures)],
    from_s: f64,
    band: f64,
) -> String {
    use std::fmt::Write;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Transient response from t = {from_s} s (settling into ±{:.0} % of the peak deviation around the final value)",
        band * 100.0
    );
    let w = rows.iter().map(|r| r.0.len()).max().unwrap_or(6).max(6);
    let _ = writeln!(
        t,
        "{:<w$}  final_value   peak_dev  peak_time_s  settling_s  rms_dev",
        "column"
    );
    for (c, f) in rows {
        let _ = writeln!(
            t,
            "{c:<w$}  {:>11.4e}  {:>9.3e}  {:>11.3}  {:>10.3}  {:>7.2e}",
            f.final_value, f.peak_deviation, f.peak_time_s, f.settling_time_s, f.rms_deviation
        );
    }
    t
}

/// The comfort table `truckdyn run` prints (stdout with `--out`, else stderr after the CSV).
fn comfort_table(
    rows: &[(String, char, crate::analysis::comfort::ComfortFigures)],
    settle: Option<f64>,
) -> Option<String> {
    use std::fmt::Write;
    if rows.is_empty() {
        return None;
    }
    let mut t = String::new();
    let _ = writeln!(
        t,
        "ISO 2631-1 comfort (after {} s of settling; weighted r.m.s. in m/s², VDV in m/s^1.75)",
        settle.unwrap_or(0.0)
    );
    let w = rows.iter().map(|r| r.0.len()).max().unwrap_or(6).max(6);
    let _ = writeln!(
        t,
        "{:<w$}  weighting  weighted_rms  above_4hz  vdv     mtvv    rms",
        "column"
    );
    for (c, a, f) in rows {
        let _ = writeln!(
            t,
            "{c:<w$}  {:<9}  {:>12.4}  {:>9.4}  {:>6.3}  {:>6.3}  {:>6.3}",
            crate::analysis::comfort::weighting_for(*a).name(),
            f.weighted_rms_m_s2,
            f.weighted_rms_above_4hz_m_s2,
            f.vdv_m_s1_75,
            f.mtvv_m_s2,
            f.rms_m_s2
        );
    }
    Some(t)
}

/// Writes a recorded table as CSV to `path`.
fn write_table(rec: &Recorder, path: &Path) -> Result<()> {
    let f = crate::error::create_file(path)?;
    rec.write_csv(std::io::BufWriter::new(f))
        .map_err(|e| Error::Input(format!("{}: {e}", path.display())))
}
