//! The numbers of docs/engine.md still come out: the modes table (frequencies to 0.005 Hz,
//! damping ratios and energy fractions to 0.0005, as printed), the developed-vs-Kelvin–Voigt
//! table (every percentage within 0.05 points of the printed one-decimal value) and the
//! adaptronic optimum's rows (its shipped scenes against the passive ones).
mod common;

use truckdyn::scene::statistics::Statistic;
use truckdyn::scene::Scene;

fn doc() -> String {
    std::fs::read_to_string(common::repo("docs/engine.md")).unwrap()
}

/// The cells of the table row starting with `| {label} |`.
fn row(label: &str) -> Vec<String> {
    let d = doc();
    let line = d
        .lines()
        .find(|l| l.starts_with(&format!("| {label} |")))
        .unwrap_or_else(|| panic!("no row `{label}` in docs/engine.md"));
    line.split('|')
        .skip(2)
        .map(|c| c.trim().to_string())
        .filter(|c| !c.is_empty())
        .collect()
}

/// A printed percentage (`−1.8 %`, `+5.6 %`, `0.0 %`).
fn pct(cell: &str) -> f64 {
    cell.replace('−', "-")
        .trim_end_matches('%')
        .trim()
        .parse()
        .unwrap()
}

fn stats(name: &str) -> Vec<(String, Statistic)> {
    let s = Scene::load(&common::repo(&format!("scenes/{name}.toml"))).unwrap();
    let rec = s.run(&mut |_| {}).unwrap();
    s.statistics(&rec).unwrap()
}

fn get(st: &[(String, Statistic)], c: &str) -> Statistic {
    st.iter().find(|(n, _)| n == c).unwrap().1
}

fn delta(a: f64, b: f64) -> f64 {
    (a - b) / b * 100.0
}

#[test]
fn the_documented_modes_table_comes_out() {
    let modes = Scene::load(&common::repo("scenes/engine_smooth_berg.toml"))
        .unwrap()
        .modes("powertrain", 10.0, 1e-4)
        .unwrap();
    for (i, m) in modes.iter().enumerate() {
        let cells: Vec<f64> = row(&(i + 1).to_string())
            .iter()
            .map(|c| c.parse().unwrap())
            .collect();
        assert!(
            (m.freq_hz - cells[0]).abs() <= 0.005,
            "mode {}: {m:?} vs {cells:?}",
            i + 1
        );
        assert!(
            (m.damping_ratio - cells[1]).abs() <= 0.0005,
            "mode {}",
            i + 1
        );
        for j in 0..6 {
            assert!(
                (m.ke[j] - cells[2 + j]).abs() <= 0.0005,
                "mode {} ke {j}",
                i + 1
            );
        }
    }
}

#[test]
fn the_documented_developed_vs_kelvin_voigt_table_comes_out() {
    let mut got = Vec::new();
    for case in ["smooth", "rough", "idle"] {
        let (a, b) = (
            stats(&format!("engine_{case}_berg")),
            stats(&format!("engine_{case}_kv")),
        );
        got.push((a, b));
    }
    for (label, col) in [
        ("CM displacement", "engine_cm_m"),
        ("CM acceleration", "engine_cm_acc_m_s2"),
        ("F_T", "transmitted_n"),
    ] {
        let cells = row(label);
        for (k, (a, b)) in got.iter().enumerate() {
            let (fa, fb) = (get(a, col), get(b, col));
            for (j, (x, y)) in [(fa.rms, fb.rms), (fa.max, fb.max)].iter().enumerate() {
                let want = pct(&cells[2 * k + j]);
                let d = delta(*x, *y);
                assert!(
                    (d - want).abs() <= 0.05,
                    "{label} case {k} figure {j}: {d:.3} vs {want}"
                );
            }
        }
    }
}

#[test]
fn the_documented_adaptronic_optimum_comes_out() {
    for (road, label) in [("smooth", "smooth"), ("rough", "rough")] {
        // Cells after the road: objective, RMS, Max, ...
        let cells = row(&format!("{label} | RMS"));
        let (a, p) = (
            get(
                &stats(&format!("engine_{road}_adaptronic_optimum")),
                "transmitted_n",
            ),
            get(&stats(&format!("engine_{road}_berg")), "transmitted_n"),
        );
        assert!(
            (delta(a.rms, p.rms) - pct(&cells[1])).abs() <= 0.05,
            "{road} RMS"
        );
        assert!(
            (delta(a.max, p.max) - pct(&cells[2])).abs() <= 0.05,
            "{road} Max"
        );
    }
}
