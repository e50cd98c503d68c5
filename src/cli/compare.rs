//! `truckdyn compare A1 B1 [A2 B2 ...]`: the percentage differences of Eq. (12) of the thesis
//! between pairs of runs, in the layout of its Table 2 (rows: comfort columns; per pair two
//! columns: the weighted r.m.s. and its part above 4 Hz). With `--statistics`: the scenes'
//! `[statistics]` figures (r.m.s. and max) and A's difference from B in % of B (the engine
//! study's table, thesis §3.4).

use crate::analysis::comfort::percentage_difference;
use crate::error::{Error, Result};
use crate::scene::Scene;
use clap::Args;
use std::path::{Path, PathBuf};

/// `truckdyn compare` flags.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Runs in pairs A B (A compared with B: Δ = (A − B) / ½(A + B) × 100 %): scene files
    /// (.toml, run here, in parallel) or the summary.json of earlier `truckdyn run`s.
    #[arg(required = true, num_args = 2..)]
    pub runs: Vec<PathBuf>,
    /// Output folder: compare.csv (Δ and both runs' figures per column and pair) and
    /// compare.json; the table still goes to stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Threads for the scene runs (default: the machine's cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Compare the `[statistics]` figures instead of `[comfort]`: per column and pair the r.m.s.
    /// and maximum of both runs and (A − B)/B × 100 % (and of the part above `above_hz`).
    #[arg(long)]
    pub statistics: bool,
    /// With --statistics and --out: columns to draw (comma-separated): normalised.png, each
    /// pair's A/B of the r.m.s. and max of these statistics (thesis Figure 16), and for scene
    /// runs timeseries_pair<N>.png, A and B over time for those that are recorded columns
    /// (Figure 15).
    #[arg(long, value_delimiter = ',', requires = "statistics")]
    pub plot: Vec<String>,
    /// Length of the time histories drawn, from the [statistics] window's start, s.
    #[arg(long, default_value_t = 1.0)]
    pub plot_s: f64,
}

/// One run's comfort figures by column.
#[derive(Debug, Clone)]
struct RunFigures {
    file: String,
    label: String,
    /// (column, weighted r.m.s. m/s², weighted r.m.s. above 4 Hz m/s²).
    columns: Vec<(String, f64, f64)>,
}

pub(super) fn stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default()
}

/// Runs a scene and takes its `[comfort]` figures.
fn from_scene(path: &Path) -> Result<RunFigures> {
    let scene = Scene::load(path)?;
    let Some(c) = &scene.spec.comfort else {
        return Err(Error::Scene {
            file: scene.file.clone(),
            key: "comfort".into(),
            msg: "`truckdyn compare` needs a [comfort] section naming the columns".into(),
        });
    };
    let label = c.label.clone().unwrap_or_else(|| stem(path));
    let rec = scene.run(&mut |_| {})?;
    let figs = scene.comfort(&rec)?;
    Ok(RunFigures {
        file: scene.file.clone(),
        label,
        columns: figs
            .into_iter()
            .map(|(c, _, f)| (c, f.weighted_rms_m_s2, f.weighted_rms_above_4hz_m_s2))
            .collect(),
    })
}

/// A `truckdyn run` summary.json (at most 64 MiB).
pub(super) fn read_summary(path: &Path) -> Result<serde_json::Value> {
    let file = path.display().to_string();
    let bad = |msg: String| Error::Input(format!("{file}: {msg}"));
    if std::fs::metadata(path).is_ok_and(|m| m.len() > 64 << 20) {
        return Err(bad("larger than 64 MiB: not a run summary".into()));
    }
    let text = crate::error::read_file(path)?;
    serde_json::from_str(&text).map_err(|e| bad(format!("not JSON: {e}")))
}

/// A run's label from its summary's folder name (else the file's stem).
pub(super) fn folder_label(path: &Path) -> String {
    path.parent()
        .map(stem)
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| stem(path))
}

/// Scene (.toml, run here) or summary (.json) by the file's extension.
pub(super) fn by_extension<T>(
    path: &Path,
    summary: impl FnOnce(&Path) -> Result<T>,
    scene: impl FnOnce(&Path) -> Result<T>,
) -> Result<T> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("json") => summary(path),
        Some("toml") => scene(path),
        _ => Err(Error::Input(format!(
            "{}: expected a scene (.toml) or a run's summary.json",
            path.display()
        ))),
    }
}

/// Reads the comfort figures from a `truckdyn run` summary.json.
fn from_summary(path: &Path) -> Result<RunFigures> {
    let file = path.display().to_string();
    let bad = |msg: String| Error::Input(format!("{file}: {msg}"));
    let v = read_summary(path)?;
    let rows = v
        .get("comfort")
        .and_then(|c| c.as_array())
        .filter(|a| !a.is_empty())
        .ok_or_else(|| {
            bad("no `comfort` figures (was the scene run with a [comfort] section?)".into())
        })?;
    let mut columns = Vec::new();
    for (i, r) in rows.iter().enumerate() {
        let col = r.get("column").and_then(|c| c.as_str());
        let f = r.get("figures");
        let num = |k: &str| f.and_then(|f| f.get(k)).and_then(|x| x.as_f64());
        match (
            col,
            num("weighted_rms_m_s2"),
            num("weighted_rms_above_4hz_m_s2"),
        ) {
            (Some(c), Some(a), Some(b)) => columns.push((c.to_string(), a, b)),
            _ => return Err(bad(format!("comfort[{i}] lacks column or figures"))),
        }
    }
    let label = v
        .get("label")
        .and_then(|l| l.as_str())
        .map(str::to_string)
        .unwrap_or_else(|| folder_label(path));
    Ok(RunFigures {
        file,
        label,
        columns,
    })
}

fn load(path: &Path) -> Result<RunFigures> {
    by_extension(path, from_summary, from_scene)
}

/// One pair's result for one column.
#[derive(Debug, Clone, serde::Serialize)]
struct Cell {
    column: String,
    pair: usize,
    label: String,
    delta_pct: f64,
    delta_above_4hz_pct: f64,
    a_weighted_rms_m_s2: f64,
    b_weighted_rms_m_s2: f64,
    a_above_4hz_m_s2: f64,
    b_above_4hz_m_s2: f64,
}

/// The Δ table of pairs of runs: rows = the columns of the first pair's A run (those every pair
/// has), cells per pair.
fn table(runs: &[RunFigures]) -> Result<(Vec<String>, Vec<Cell>)> {
    let pairs: Vec<(&RunFigures, &RunFigures)> = runs.chunks(2).map(|p| (&p[0], &p[1])).collect();
    let rows: Vec<String> = pairs[0]
        .0
        .columns
        .iter()
        .map(|c| c.0.clone())
        .filter(|c| {
            runs.iter()
                .all(|r| r.columns.iter().any(|(rc, _, _)| rc == c))
        })
        .collect();
    if rows.is_empty() {
        return Err(Error::Input(
            "the runs have no comfort column in common".into(),
        ));
    }
    let mut cells = Vec::new();
    for row in &rows {
        for (i, (a, b)) in pairs.iter().enumerate() {
            let get = |r: &RunFigures| {
                r.columns
                    .iter()
                    .find(|c| &c.0 == row)
                    .map(|c| (c.1, c.2))
                    .unwrap_or((f64::NAN, f64::NAN))
            };
            let (fa, ha) = get(a);
            let (fb, hb) = get(b);
            cells.push(Cell {
                column: row.clone(),
                pair: i,
                label: a.label.clone(),
                delta_pct: percentage_difference(fa, fb),
                delta_above_4hz_pct: percentage_difference(ha, hb),
                a_weighted_rms_m_s2: fa,
                b_weighted_rms_m_s2: fb,
                a_above_4hz_m_s2: ha,
                b_above_4hz_m_s2: hb,
            });
        }
    }
    Ok((rows, cells))
}

fn render(runs: &[RunFigures], rows: &[String], cells: &[Cell]) -> String {
    use std::fmt::Write;
    let n = runs.len() / 2;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Δ = (A − B) / ½(A + B) × 100 % of the ISO 2631-1 weighted r.m.s. (thesis Eq. 12, Table 2)"
    );
    for (i, p) in runs.chunks(2).enumerate() {
        let _ = writeln!(t, "  pair {}: A = {}, B = {}", i + 1, p[0].file, p[1].file);
    }
    let w = rows.iter().map(|r| r.len()).max().unwrap_or(6).max(6);
    let heads: Vec<String> = runs
        .chunks(2)
        .flat_map(|p| {
            [
                format!("{} %", p[0].label),
                format!("{} >4Hz %", p[0].label),
            ]
        })
        .collect();
    let cw = heads.iter().map(|h| h.len()).max().unwrap_or(8).max(8);
    let _ = write!(t, "{:<w$}", "column");
    for h in &heads {
        let _ = write!(t, "  {h:>cw$}");
    }
    let _ = writeln!(t);
    for (r, row) in rows.iter().enumerate() {
        let _ = write!(t, "{row:<w$}");
        for c in &cells[r * n..(r + 1) * n] {
            let _ = write!(
                t,
                "  {:>cw$.1}  {:>cw$.1}",
                c.delta_pct, c.delta_above_4hz_pct
            );
        }
        let _ = writeln!(t);
    }
    t
}

fn to_csv(cells: &[Cell]) -> String {
    let mut s = String::from(
        "column,pair,label,delta_pct,delta_above_4hz_pct,a_weighted_rms_m_s2,b_weighted_rms_m_s2,a_above_4hz_m_s2,b_above_4hz_m_s2\n",
    );
    for c in cells {
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{},{}\n",
            c.column,
            c.pair + 1,
            c.label,
            c.delta_pct,
            c.delta_above_4hz_pct,
            c.a_weighted_rms_m_s2,
            c.b_weighted_rms_m_s2,
            c.a_above_4hz_m_s2,
            c.b_above_4hz_m_s2
        ));
    }
    s
}

/// Loads (or runs) every input on up to `jobs` threads, keeping their order.
fn load_all(paths: &[PathBuf], jobs: usize) -> Result<Vec<RunFigures>> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let next = AtomicUsize::new(0);
    let results: Vec<std::sync::Mutex<Option<Result<RunFigures>>>> =
        paths.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..jobs.clamp(1, paths.len()) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= paths.len() {
                    break;
                }
                let r = load(&paths[i]);
                if let Ok(r) = &r {
                    eprintln!("{}: done", r.file);
                }
                if let Ok(mut slot) = results[i].lock() {
                    *slot = Some(r);
                }
            });
        }
    });
    results
        .into_iter()
        .map(|m| {
            m.into_inner()
                .ok()
                .flatten()
                .unwrap_or_else(|| Err(Error::Input("a run thread failed".into())))
        })
        .collect()
}

pub(super) fn run(a: &CompareArgs) -> Result<()> {
    if a.statistics {
        return super::compare_stats::run(a);
    }
    let jobs = pairs_and_jobs(a)?;
    let runs = load_all(&a.runs, jobs)?;
    let (rows, cells) = table(&runs)?;
    print!("{}", render(&runs, &rows, &cells));
    if let Some(dir) = &a.out {
        write_cells(dir, &to_csv(&cells), &cells)?;
    }
    Ok(())
}

/// Checks that the runs come in pairs; the threads to run them on (`--jobs`, default the
/// machine's cores).
pub(super) fn pairs_and_jobs(a: &CompareArgs) -> Result<usize> {
    if a.runs.len() % 2 != 0 {
        return Err(Error::Input(format!(
            "compare takes runs in pairs A B; got {} runs",
            a.runs.len()
        )));
    }
    Ok(a.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    }))
}

/// compare.csv and compare.json in `dir`.
pub(super) fn write_cells<T: serde::Serialize>(dir: &Path, csv: &str, cells: &T) -> Result<()> {
    super::create_dir(dir)?;
    super::emit(csv, Some(&dir.join("compare.csv")))?;
    let json = serde_json::to_string_pretty(cells).unwrap_or_default();
    super::emit(&json, Some(&dir.join("compare.json")))?;
    eprintln!("wrote {}", dir.join("compare.csv").display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_pairs_runs_and_applies_eq_12() {
        let r = |label: &str, a: f64, b: f64| RunFigures {
            file: label.into(),
            label: label.into(),
            columns: vec![("p_z_m_s2".into(), a, b), ("q_y_m_s2".into(), 1.0, 1.0)],
        };
        let runs = vec![r("smooth", 0.8, 0.3), r("x", 1.0, 0.5)];
        let (rows, cells) = table(&runs).unwrap();
        assert_eq!(rows, ["p_z_m_s2", "q_y_m_s2"]);
        // (0.8 − 1.0) / 0.9 = −22.22 %; (0.3 − 0.5) / 0.4 = −50 %.
        assert!((cells[0].delta_pct + 22.222_222_222_222_22).abs() < 1e-12);
        assert!((cells[0].delta_above_4hz_pct + 50.0).abs() < 1e-12);
        assert_eq!(cells[1].delta_pct, 0.0);
        let t = render(&runs, &rows, &cells);
        assert!(t.contains("smooth >4Hz %"), "{t}");
        assert!(t.contains("-22.2"), "{t}");
    }
}
