//! `[frf]` against a closed form: the Rapier quarter car driven by a road chirp (one segment, the
//! ratio of the record's transforms) gives the sprung-mass acceleration response of its 2-DoF
//! linear model within 1 % in gain and phase over 0.6–20 Hz (6.8e-3 measured; the acceleration
//! columns are forward differences, so no step of lag), H(ω) = −ω² e₁ᵀ (K − ω² M +
//! iω C)⁻¹ (k_t + iω c_t) e₂, with the parameters of urdf/quarter_car.urdf.
mod common;

use nalgebra::{Complex, Matrix2, Vector2};
use truckdyn::scene::Scene;

#[test]
fn the_quarter_cars_road_response_matches_its_transfer_function() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("qc_chirp.toml");
    let model = common::repo("urdf/quarter_car.urdf");
    std::fs::write(
        &path,
        format!(
            r#"model = "{}"
[run]
duration_s = 44.0
output_dt_s = 0.005
[solver]
dt_s = 0.001
iterations = 1
joints = "impulse"
[[inputs]]
type = "joint_motion"
joint = "road_z"
signal = {{ type = "chirp", amplitude = 0.005, from_hz = 0.5, to_hz = 25.0, start_s = 2.0, duration_s = 40.0, fade_s = 1.0 }}
[[probes]]
name = "sprung"
type = "acceleration"
link = "sprung"
axes = "z"
[frf]
per = 0.005
from_s = 1.0
from_hz = 0.6
to_hz = 20.0
segment_s = 0.0
window = "rect"
columns = ["sprung_z_m_s2"]
delay_at_hz = 1.5
"#,
            model.display()
        ),
    )
    .unwrap();
    let scene = Scene::load(&path).unwrap();
    let rec = scene.run(&mut |_| {}).unwrap();
    let table = scene.frf(&rec).unwrap().unwrap();
    let r = &table.responses[0];
    let (ms, mu, ks, cs, kt, ct) = (3000.0, 350.0, 300e3, 15e3, 1e6, 500.0);
    let mut worst: f64 = 0.0;
    let mut exact_peak = (0.0, 0.0);
    let mut exact_phase = Vec::new();
    for (k, f) in table.freq_hz.iter().enumerate() {
        let w = std::f64::consts::TAU * f;
        let c = |re: f64, im: f64| Complex::new(re, im);
        let d = Matrix2::new(
            c(ks - w * w * ms, w * cs),
            c(-ks, -w * cs),
            c(-ks, -w * cs),
            c(ks + kt - w * w * mu, w * (cs + ct)),
        );
        let q = d.try_inverse().unwrap() * Vector2::new(c(0.0, 0.0), c(kt, w * ct));
        // the reference is the road displacement per 5 mm: the sprung acceleration per metre
        let exact = -w * w * q[0] * 0.005;
        if exact.norm() > exact_peak.1 {
            exact_peak = (*f, exact.norm());
        }
        exact_phase.push(exact.arg().to_degrees());
        let got = Complex::from_polar(r.gain[k], r.phase_deg[k].to_radians());
        let rel = (got - exact).norm() / exact.norm();
        worst = worst.max(rel);
        assert!(
            rel < 0.01,
            "{f} Hz: |H| {} vs {} , phase {} vs {} deg",
            r.gain[k],
            exact.norm(),
            r.phase_deg[k],
            exact.arg().to_degrees()
        );
    }
    eprintln!("worst relative error of H1 over 0.6–20 Hz: {worst:.2e}");
    // The delay figure: −phase/(360 f) at 1.5 Hz, the closed form's phase unwrapped over the
    // same bins and interpolated the same way (a phase error of 0.4° is 0.7 ms at 1.5 Hz).
    let unwrapped = truckdyn::analysis::frf::unwrap_deg(&exact_phase);
    let delays = truckdyn::analysis::frf::time_delays(&table.freq_hz, &unwrapped);
    let want = truckdyn::analysis::frf::interpolate(&table.freq_hz, &delays, 1.5);
    eprintln!(
        "delay at 1.5 Hz: {:.5} s, closed form {want:.5} s",
        r.figures.delay_s
    );
    assert!(
        (r.figures.delay_s - want).abs() < 1e-3,
        "{} vs {want}",
        r.figures.delay_s
    );
    // the peak (the wheel hop, ≈ 9.3 Hz in the sprung acceleration) lies in the closed form's bin
    assert_eq!(r.figures.peak_freq_hz, exact_peak.0, "{:?}", r.figures);
    assert!((r.figures.peak_gain / exact_peak.1 - 1.0).abs() < 0.01);
}
