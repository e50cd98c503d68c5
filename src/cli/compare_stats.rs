//! `truckdyn compare --statistics A1 B1 [A2 B2 ...]`: the `[statistics]` figures of pairs of
//! runs side by side with A's difference from B in % of B.

use super::compare::{
    by_extension, folder_label, pairs_and_jobs, read_summary, stem, write_cells, CompareArgs,
};
use crate::error::{Error, Result};
use crate::scene::statistics::Statistic;
use crate::scene::Scene;
use std::path::{Path, PathBuf};

/// One run's statistics.
#[derive(Debug, Clone)]
struct RunStats {
    file: String,
    label: String,
    rows: Vec<(String, Statistic)>,
    /// Recorded columns to draw: (column, t, values) over the plot window.
    series: Vec<(String, Vec<f64>, Vec<f64>)>,
}

fn from_scene(path: &Path, plot: &[String], plot_s: f64) -> Result<RunStats> {
    let scene = Scene::load(path)?;
    if scene.spec.statistics.is_none() {
        return Err(Error::Scene {
            file: scene.file.clone(),
            key: "statistics".into(),
            msg: "`truckdyn compare --statistics` needs a [statistics] section".into(),
        });
    }
    let rec = scene.run(&mut |_| {})?;
    let from = scene
        .spec
        .statistics
        .as_ref()
        .map(|s| s.from_s)
        .unwrap_or(0.0);
    let t = rec.column("t_s").unwrap_or_default();
    let series = plot
        .iter()
        .filter_map(|c| {
            let v = rec.column(c)?;
            let (tt, vv): (Vec<f64>, Vec<f64>) = t
                .iter()
                .zip(&v)
                .filter(|(t, _)| **t >= from && **t <= from + plot_s)
                .map(|(t, v)| (*t, *v))
                .unzip();
            Some((c.clone(), tt, vv))
        })
        .collect();
    Ok(RunStats {
        file: scene.file.clone(),
        label: stem(path),
        rows: scene.statistics(&rec)?,
        series,
    })
}

fn from_summary(path: &Path) -> Result<RunStats> {
    let file = path.display().to_string();
    let bad = |msg: String| Error::Input(format!("{file}: {msg}"));
    let v = read_summary(path)?;
    let rows = v
        .get("statistics")
        .and_then(|c| c.as_array())
        .filter(|a| !a.is_empty())
        .ok_or_else(|| bad("no `statistics` (was the scene run with [statistics]?)".into()))?;
    let mut out = Vec::new();
    for (i, r) in rows.iter().enumerate() {
        let f = r.get("figures");
        let num = |k: &str| f.and_then(|f| f.get(k)).and_then(|x| x.as_f64());
        let col = r.get("column").and_then(|c| c.as_str());
        match (col, num("rms"), num("max"), num("mean")) {
            (Some(c), Some(rms), Some(max), Some(mean)) => out.push((
                c.to_string(),
                Statistic {
                    rms,
                    max,
                    mean,
                    dominant_hz: num("dominant_hz").unwrap_or(0.0),
                    rms_above: num("rms_above"),
                    max_above: num("max_above"),
                },
            )),
            _ => {
                return Err(bad(format!(
                    "statistics[{i}] lacks column, rms, max or mean"
                )))
            }
        }
    }
    let label = folder_label(path);
    Ok(RunStats {
        file,
        label,
        rows: out,
        series: Vec::new(),
    })
}

fn load(path: &Path, plot: &[String], plot_s: f64) -> Result<RunStats> {
    by_extension(path, from_summary, |p| from_scene(p, plot, plot_s))
}

/// A's difference from B in % of B.
fn rel(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        if a == 0.0 {
            0.0
        } else {
            f64::NAN
        }
    } else {
        (a - b) / b * 100.0
    }
}

/// One pair's result for one column.
#[derive(Debug, Clone, serde::Serialize)]
struct Cell {
    column: String,
    pair: usize,
    a_label: String,
    b_label: String,
    a_rms: f64,
    b_rms: f64,
    delta_rms_pct: f64,
    a_max: f64,
    b_max: f64,
    delta_max_pct: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    delta_rms_above_pct: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    delta_max_above_pct: Option<f64>,
}

fn table(runs: &[RunStats]) -> Result<Vec<Cell>> {
    let mut cells = Vec::new();
    for (i, p) in runs.chunks(2).enumerate() {
        let (a, b) = (&p[0], &p[1]);
        for (col, fa) in &a.rows {
            let Some((_, fb)) = b.rows.iter().find(|(c, _)| c == col) else {
                continue;
            };
            let both = |x: Option<f64>, y: Option<f64>| x.zip(y).map(|(x, y)| rel(x, y));
            cells.push(Cell {
                column: col.clone(),
                pair: i + 1,
                a_label: a.label.clone(),
                b_label: b.label.clone(),
                a_rms: fa.rms,
                b_rms: fb.rms,
                delta_rms_pct: rel(fa.rms, fb.rms),
                a_max: fa.max,
                b_max: fb.max,
                delta_max_pct: rel(fa.max, fb.max),
                delta_rms_above_pct: both(fa.rms_above, fb.rms_above),
                delta_max_above_pct: both(fa.max_above, fb.max_above),
            });
        }
    }
    if cells.is_empty() {
        return Err(Error::Input(
            "the runs of a pair have no [statistics] column in common".into(),
        ));
    }
    Ok(cells)
}

fn render(runs: &[RunStats], cells: &[Cell]) -> String {
    use std::fmt::Write;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Δ = (A − B) / B × 100 % of the r.m.s. and max of each column's deviation from its mean"
    );
    let above = cells.iter().any(|c| c.delta_rms_above_pct.is_some());
    let w = cells
        .iter()
        .map(|c| c.column.len())
        .max()
        .unwrap_or(6)
        .max(6);
    for (i, p) in runs.chunks(2).enumerate() {
        let _ = writeln!(t, "pair {}: A = {}, B = {}", i + 1, p[0].file, p[1].file);
        let _ = write!(
            t,
            "{:<w$}  {:>11}  {:>11}  {:>7}  {:>11}  {:>11}  {:>7}",
            "column", "A rms", "B rms", "Δrms %", "A max", "B max", "Δmax %"
        );
        let _ = writeln!(
            t,
            "{}",
            if above {
                "  Δrms_above %  Δmax_above %"
            } else {
                ""
            }
        );
        for c in cells.iter().filter(|c| c.pair == i + 1) {
            let _ = write!(
                t,
                "{:<w$}  {:>11.4e}  {:>11.4e}  {:>7.1}  {:>11.4e}  {:>11.4e}  {:>7.1}",
                c.column, c.a_rms, c.b_rms, c.delta_rms_pct, c.a_max, c.b_max, c.delta_max_pct
            );
            match (c.delta_rms_above_pct, c.delta_max_above_pct) {
                (Some(r), Some(m)) => {
                    let _ = writeln!(t, "  {r:>12.1}  {m:>12.1}");
                }
                _ => {
                    let _ = writeln!(t);
                }
            }
        }
    }
    t
}

fn to_csv(cells: &[Cell]) -> String {
    let mut s = String::from(
        "column,pair,a_label,b_label,a_rms,b_rms,delta_rms_pct,a_max,b_max,delta_max_pct,delta_rms_above_pct,delta_max_above_pct\n",
    );
    let o = |v: Option<f64>| v.map(|x| x.to_string()).unwrap_or_default();
    for c in cells {
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{}\n",
            c.column,
            c.pair,
            c.a_label,
            c.b_label,
            c.a_rms,
            c.b_rms,
            c.delta_rms_pct,
            c.a_max,
            c.b_max,
            c.delta_max_pct,
            o(c.delta_rms_above_pct),
            o(c.delta_max_above_pct)
        ));
    }
    s
}

fn load_all(paths: &[PathBuf], jobs: usize, plot: &[String], plot_s: f64) -> Result<Vec<RunStats>> {
    use rayon::prelude::*;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| Error::Computation(format!("thread pool: {e}")))?;
    pool.install(|| {
        paths
            .par_iter()
            .map(|p| {
                let r = load(p, plot, plot_s);
                if let Ok(r) = &r {
                    eprintln!("{}: done", r.file);
                }
                r
            })
            .collect()
    })
}

pub(super) fn run(a: &CompareArgs) -> Result<()> {
    let jobs = pairs_and_jobs(a)?;
    if !(a.plot_s > 0.0 && a.plot_s.is_finite()) {
        return Err(Error::Input(format!(
            "--plot-s {}: must be positive",
            a.plot_s
        )));
    }
    let runs = load_all(&a.runs, jobs, &a.plot, a.plot_s)?;
    let cells = table(&runs)?;
    print!("{}", render(&runs, &cells));
    if let Some(dir) = &a.out {
        write_cells(dir, &to_csv(&cells), &cells)?;
        if !a.plot.is_empty() {
            plots(&runs, &cells, &a.plot, dir)?;
        }
    }
    Ok(())
}

/// normalised.png (A/B per pair) and timeseries_pair<N>.png (A and B over time).
fn plots(runs: &[RunStats], cells: &[Cell], cols: &[String], dir: &Path) -> Result<()> {
    use crate::plot::{Panel, Series};
    let npairs = runs.len() / 2;
    let mut panels = Vec::new();
    for c in cols {
        let of: Vec<&Cell> = cells.iter().filter(|x| &x.column == c).collect();
        if of.is_empty() {
            continue;
        }
        let pts = |f: &dyn Fn(&Cell) -> f64, name: &str, hollow: bool| Series {
            name: name.into(),
            x: of.iter().map(|x| x.pair as f64).collect(),
            y: of.iter().map(|x| f(x)).collect(),
            dashed: hollow,
        };
        panels.push(Panel {
            title: format!("{c}: A / B"),
            x_label: format!(
                "pair ({})",
                runs.chunks(2)
                    .enumerate()
                    .map(|(i, p)| format!("{} = {} / {}", i + 1, p[0].label, p[1].label))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            y_label: "A / B".into(),
            series: vec![Series {
                name: "1 (equal)".into(),
                x: vec![0.5, npairs as f64 + 0.5],
                y: vec![1.0, 1.0],
                dashed: true,
            }],
            points: vec![
                pts(&|x| x.a_rms / x.b_rms, "r.m.s.", false),
                pts(&|x| x.a_max / x.b_max, "max", true),
            ],
            ..Default::default()
        });
    }
    let mut files = Vec::new();
    if !panels.is_empty() {
        let h = 420 * panels.len() as u32;
        crate::plot::draw(&dir.join("normalised.png"), &panels, 1000, h)?;
        files.push("normalised.png".to_string());
    }
    for (i, p) in runs.chunks(2).enumerate() {
        let mut panels = Vec::new();
        for (c, ta, va) in &p[0].series {
            let Some((_, tb, vb)) = p[1].series.iter().find(|s| &s.0 == c) else {
                continue;
            };
            panels.push(Panel {
                title: c.clone(),
                x_label: "time (s)".into(),
                y_label: c.clone(),
                series: vec![
                    Series {
                        name: p[0].label.clone(),
                        x: ta.clone(),
                        y: va.clone(),
                        dashed: false,
                    },
                    Series {
                        name: p[1].label.clone(),
                        x: tb.clone(),
                        y: vb.clone(),
                        dashed: true,
                    },
                ],
                ..Default::default()
            });
        }
        if !panels.is_empty() {
            let name = format!("timeseries_pair{}.png", i + 1);
            let h = 330 * panels.len() as u32;
            crate::plot::draw(&dir.join(&name), &panels, 1000, h)?;
            files.push(name);
        }
    }
    if !files.is_empty() {
        eprintln!("wrote {} in {}", files.join(", "), dir.display());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn differences_are_in_percent_of_b() {
        let st = |rms: f64, max: f64| Statistic {
            rms,
            max,
            mean: 0.0,
            dominant_hz: 0.0,
            rms_above: None,
            max_above: None,
        };
        let runs = vec![
            RunStats {
                file: "a".into(),
                label: "a".into(),
                rows: vec![("f_n".into(), st(1.2, 3.0))],
                series: Vec::new(),
            },
            RunStats {
                file: "b".into(),
                label: "b".into(),
                rows: vec![("f_n".into(), st(1.0, 4.0)), ("g_n".into(), st(1.0, 1.0))],
                series: Vec::new(),
            },
        ];
        let cells = table(&runs).unwrap();
        assert_eq!(cells.len(), 1);
        assert!((cells[0].delta_rms_pct - 20.0).abs() < 1e-12);
        assert!((cells[0].delta_max_pct + 25.0).abs() < 1e-12);
        assert!(render(&runs, &cells).contains("20.0"));
    }
}
