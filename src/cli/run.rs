//! `truckdyn run SCENE.toml`.

use crate::error::{Error, Result};
use crate::scene::Scene;
use crate::sim::probes::Recorder;
use std::path::Path;
use std::time::{Duration, Instant};

pub(super) fn run(scene_path: &Path, out: Option<&Path>) -> Result<()> {
    let scene = Scene::load(scene_path)?;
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
    });
    let mut comfort_table =
        comfort_table(&comfort, scene.spec.comfort.as_ref().map(|c| c.settle_s));
    if let Some(tr) = &scene.spec.transient {
        let t = transient_table(&transient, tr.from_s, tr.band);
        comfort_table = Some(comfort_table.unwrap_or_default() + &t);
    }
    match scene.out_dir(out) {
        Some(dir) => {
            super::create_dir(&dir)?;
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
