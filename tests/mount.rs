//! 1-D mount models against closed forms: Berg friction's initial stiffness, limits and loop
//! area; Maxwell branches' complex stiffness; Kelvin–Voigt's Eq. (9); step-size independence of
//! the leaf model; steady S and D; a 3-D mount in a Rapier world against statics.
mod common;

use std::f64::consts::PI;
use truckdyn::elements::mount::{BergFriction, Maxwell, MountParams};
use truckdyn::mounts::{characterise, Characterisation};

fn berg(v: [f64; 7]) -> MountParams {
    MountParams::from_values("berg", &v).unwrap()
}

#[test]
fn berg_friction_initial_stiffness_half_force_and_limits() {
    let (f_max, x_2) = (300.0, 2e-4);
    let mut f = BergFriction::new(f_max, x_2);
    let d = 1e-9;
    let k0 = f.force(d, false) / d;
    assert!((k0 / (f_max / x_2) - 1.0).abs() < 1e-4, "{k0}");
    assert!((f.force(x_2, false) - f_max / 2.0).abs() < 1e-9);
    assert!((f.force(1.0, false) - f_max).abs() < 0.001 * f_max);
    assert!((f.force(-1.0, false) + f_max).abs() < 0.001 * f_max);
    // Monotone loading to 1 mm, then unloading: the force never leaves ±f_max.
    let mut g = BergFriction::new(f_max, x_2);
    for i in 0..=1000 {
        let x = 1e-3 * (i as f64 / 1000.0 * 6.0 * PI).sin();
        let v = g.force(x, true);
        assert!(v.abs() <= f_max * (1.0 + 1e-12));
    }
}

#[test]
fn berg_friction_energy_per_cycle_matches_the_analytic_loop_area() {
    let (f_max, x_2) = (300.0, 2e-4);
    for x0 in [2.5e-5, 2e-4, 2e-3] {
        let p = berg([0.0, 0.0, 0.0, 0.0, 0.0, f_max, x_2]);
        // From the virgin state (not primed): the loop converges to the analytic steady loop.
        let r = characterise(
            &p,
            10.0,
            x0,
            &Characterisation {
                prime: false,
                ..Default::default()
            },
        );
        // Steady symmetric loop: top force a·f_max with a (x_2 (1+a) + 2 x0) = x0 (1+a);
        // E = 2 f_max [−2 a x0 + (1+a)(2 x0 − b ln(1 + 2 x0 / b))], b = x_2 (1+a).
        let (qa, qb, qc) = (x_2, x_2 + 2.0 * x0 - x0, -x0);
        let a = (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        let b = x_2 * (1.0 + a);
        let e =
            2.0 * f_max * (-2.0 * a * x0 + (1.0 + a) * (2.0 * x0 - b * (1.0 + 2.0 * x0 / b).ln()));
        eprintln!(
            "x0 {x0:.1e}: E {:.6e} J (analytic {e:.6e}), F0 {:.4} N (analytic {:.4}), {} cycles",
            r.energy_j,
            r.f0_n,
            a * f_max,
            r.cycles
        );
        assert!((r.energy_j / e - 1.0).abs() < 1e-4, "{} vs {e}", r.energy_j);
        assert!((r.f0_n / (a * f_max) - 1.0).abs() < 1e-5);
    }
}

#[test]
fn maxwell_branches_match_their_complex_stiffness() {
    let (k_e, k_1, c_1, k_2, c_2) = (1.0e6, 5.0e5, 400.0, 2.0e5, 40.0);
    let p = berg([k_e, k_1, c_1, k_2, c_2, 0.0, 1e-4]);
    for f in [5.0, 30.0, 100.0] {
        let w = 2.0 * PI * f;
        let (s1, l1) = Maxwell::new(k_1, c_1).complex_stiffness(w);
        let (s2, l2) = Maxwell::new(k_2, c_2).complex_stiffness(w);
        let (re, im) = (k_e + s1 + s2, l1 + l2);
        let s_ref = (re * re + im * im).sqrt();
        let d_ref = PI * im / s_ref;
        let r = characterise(&p, f, 1e-3, &Characterisation::default());
        assert!(
            (r.stiffness / s_ref - 1.0).abs() < 1e-5,
            "{f} Hz: S {} vs {s_ref}",
            r.stiffness
        );
        assert!(
            (r.damping / d_ref - 1.0).abs() < 1e-5,
            "{f} Hz: D {} vs {d_ref}",
            r.damping
        );
    }
}

#[test]
fn kelvin_voigt_matches_eq_9_to_1e6() {
    // The thesis's example: k = 3000 N/mm, c = 1 N s/mm.
    let p = MountParams::KelvinVoigt { k: 3.0e6, c: 1.0e3 };
    for f in [5.0, 50.0, 100.0] {
        for x0 in [2.5e-5, 2e-3] {
            let w = 2.0 * PI * f;
            let s_ref = (3.0e6f64.powi(2) + (1.0e3 * w).powi(2)).sqrt();
            let d_ref = PI * 1.0e3 * w / s_ref;
            let r = characterise(&p, f, x0, &Characterisation::default());
            assert!(
                (r.stiffness / s_ref - 1.0).abs() < 1e-6,
                "{} vs {s_ref}",
                r.stiffness
            );
            assert!(
                (r.damping / d_ref - 1.0).abs() < 1e-6,
                "{} vs {d_ref}",
                r.damping
            );
        }
    }
}

fn leaf() -> MountParams {
    MountParams::from_values(
        "leaf",
        &[1.0e6, 5.0e5, 400.0, 2.0e5, 40.0, 3.0e5, 60.0, 1.5e-4],
    )
    .unwrap()
}

#[test]
fn leaf_and_berg_results_do_not_depend_on_the_step() {
    for p in [
        leaf(),
        berg([1.0e6, 5.0e5, 400.0, 2.0e5, 40.0, 300.0, 2e-4]),
    ] {
        for (f, x0) in [(5.0, 2.5e-5), (100.0, 2e-3), (30.0, 2e-4)] {
            let coarse = characterise(
                &p,
                f,
                x0,
                &Characterisation {
                    steps_per_cycle: 1024,
                    ..Default::default()
                },
            );
            let fine = characterise(
                &p,
                f,
                x0,
                &Characterisation {
                    steps_per_cycle: 2048,
                    ..Default::default()
                },
            );
            let ds = (coarse.stiffness / fine.stiffness - 1.0).abs();
            let dd = (coarse.damping / fine.damping - 1.0).abs();
            assert!(
                ds < 1e-3 && dd < 1e-3,
                "{} {f} Hz {x0}: ΔS {ds:.2e} ΔD {dd:.2e}",
                p.model_name()
            );
            // The default resolution is converged far inside 0.1 %.
            let def = characterise(&p, f, x0, &Characterisation::default());
            let finest = characterise(
                &p,
                f,
                x0,
                &Characterisation {
                    steps_per_cycle: 8192,
                    ..Default::default()
                },
            );
            assert!((def.stiffness / finest.stiffness - 1.0).abs() < 1e-5);
            assert!((def.damping / finest.damping - 1.0).abs() < 1e-5);
        }
    }
}

#[test]
fn steady_s_and_d_do_not_depend_on_the_number_of_cycles() {
    for p in [
        leaf(),
        berg([1.0e6, 5.0e5, 400.0, 2.0e5, 40.0, 300.0, 2e-4]),
    ] {
        let base = characterise(&p, 20.0, 1e-4, &Characterisation::default());
        let more = characterise(
            &p,
            20.0,
            1e-4,
            &Characterisation {
                tol: 0.0,
                max_cycles: base.cycles + 20,
                ..Default::default()
            },
        );
        assert_eq!(more.cycles, base.cycles + 20);
        assert!(
            (more.stiffness / base.stiffness - 1.0).abs() < 1e-7,
            "{}",
            p.model_name()
        );
        assert!(
            (more.damping / base.damping - 1.0).abs() < 1e-7,
            "{}",
            p.model_name()
        );
    }
}

#[test]
fn parameter_files_are_checked() {
    let ok = "model = \"berg\"\nk_e = 1e6\nk_1 = 5e5\nc_1 = 400\nk_2 = 2e5\nc_2 = 40\nf_max = 300\nx_2 = 2e-4\n";
    let p = MountParams::parse(ok, "m.toml").unwrap();
    assert_eq!(MountParams::parse(&p.to_toml(), "again.toml").unwrap(), p);
    let cases = [
        (ok.replace("x_2 = 2e-4", "x_2 = 0"), "x_2 = 0 must be positive"),
        (ok.replace("k_e = 1e6", "k_e = -1"), "k_e = -1 must not be negative"),
        (ok.replace("c_2 = 40\n", ""), "missing key `c_2`"),
        (ok.to_string() + "k_f = 1\n", "unknown key `k_f`"),
        (ok.replace("berg", "maxwell"), "model = \"maxwell\""),
        ("model = \"leaf\"\nk_e = 1\nk_1 = 1\nc_1 = 1\nk_2 = 1\nc_2 = 1\nk_f = 1\nk_u = 1\nbeta = 0\n".into(), "beta = 0 must be positive"),
    ];
    for (text, want) in cases {
        let e = MountParams::parse(&text, "m.toml").unwrap_err().to_string();
        assert!(e.contains("m.toml") && e.contains(want), "{e}");
    }
}

#[test]
fn a_block_on_a_3d_mount_settles_at_m_g_over_k() {
    use truckdyn::sim::{Simulation, SolverSettings};
    let m = common::load("tests/data/mount_hang.urdf");
    let block = m.link_index("block").unwrap();
    let mut s = Simulation::new(m, SolverSettings::default(), vec![], vec![], &[]).unwrap();
    for _ in 0..4000 {
        s.step().unwrap();
    }
    let dz = s.link_pose(block).translation.z - 1.0;
    let expected = -50.0 * 9.81 / 1.0e6; // Kelvin–Voigt z: k = 1e6 N/m
    assert!((dz / expected - 1.0).abs() < 1e-3, "{dz} vs {expected}");
    let out = s.element_outputs(0);
    // Channel fz_n is the mount law F = k d (spring sign): stretched by the weight, −m g.
    assert!((out[2] + 50.0 * 9.81).abs() < 0.5, "{out:?}");
}

#[test]
fn superposition_steady_state_matches_time_stepping_from_the_virgin_state() {
    // The time-stepped model starts virgin (no priming with the closed-form steady state the
    // reference uses) and is cycled until it converges: an independent path to the same loop.
    let ps = [
        leaf(),
        berg([1.0e6, 5.0e5, 400.0, 2.0e5, 40.0, 300.0, 2e-4]),
        MountParams::KelvinVoigt { k: 3.0e6, c: 1.0e3 },
    ];
    for p in ps {
        for (f, x0) in [(5.0, 2.5e-5), (25.0, 1e-4), (100.0, 2e-3)] {
            let virgin = Characterisation {
                prime: false,
                tol: 1e-11,
                max_cycles: 3000,
                ..Default::default()
            };
            let a = characterise(&p, f, x0, &virgin);
            let b = truckdyn::mounts::steady_sd(&p, f, x0, 512);
            eprintln!(
                "{} {f} Hz {x0} m: {} cycles, S {:.2e}, D {:.2e}",
                p.model_name(),
                a.cycles,
                a.stiffness / b.stiffness - 1.0,
                a.damping / b.damping - 1.0
            );
            assert!(a.cycles < virgin.max_cycles, "not converged");
            assert!(
                (a.stiffness / b.stiffness - 1.0).abs() < 2e-6,
                "{} S {} vs {}",
                p.model_name(),
                a.stiffness,
                b.stiffness
            );
            assert!(
                (a.damping / b.damping - 1.0).abs() < 2e-6,
                "{} D {} vs {}",
                p.model_name(),
                a.damping,
                b.damping
            );
        }
    }
}

fn shipped(p: &str) -> MountParams {
    MountParams::read(&common::repo(p)).unwrap()
}

#[test]
fn identification_reproduces_model_generated_data() {
    use truckdyn::mounts::identify::{errors, identify, read_measurements, IdentifyOptions};
    // tests/data/mount_front_z_sd.csv: `truckdyn mount sd --params urdf/mounts/front_z.toml`
    // on the thesis grid (13 frequencies 5–100 Hz × 7 amplitudes 0.025–2 mm).
    let data = read_measurements(&common::repo("tests/data/mount_front_z_sd.csv")).unwrap();
    assert_eq!(data.len(), 91);
    let r = identify("berg", &data, None, None, &IdentifyOptions::default()).unwrap();
    eprintln!(
        "exact data: S max {:.4} %, D max {:.4} %",
        100.0 * r.max_rel_s,
        100.0 * r.max_rel_d
    );
    for (es, ed) in errors(&r.params, &data, 1024) {
        assert!(es.abs() < 0.01 && ed.abs() < 0.02, "{es} {ed}");
    }
    // The same with 2 % noise (seed 42): `mount sd ... --noise-pct 2 --seed 42`.
    let noisy = read_measurements(&common::repo("tests/data/mount_front_z_sd_noise2.csv")).unwrap();
    let r = identify("berg", &noisy, None, None, &IdentifyOptions::default()).unwrap();
    eprintln!(
        "2 % noise: S rms {:.3} %, D rms {:.3} %",
        100.0 * r.rms_rel_s,
        100.0 * r.rms_rel_d
    );
    assert!(r.rms_rel_s < 0.05 && r.rms_rel_d < 0.05);
    // Against the noise-free truth, the identified model is closer than the noise.
    let truth = errors(&r.params, &data, 1024);
    let rms =
        (truth.iter().map(|(s, d)| s * s + d * d).sum::<f64>() / (2.0 * truth.len() as f64)).sqrt();
    assert!(rms < 0.02, "{rms}");
}

#[test]
fn shipped_default_mounts_follow_the_thesis_trends() {
    // Mount 2 / Direction 3 of the thesis: S −6 % over amplitude, +28 % over frequency;
    // D +79 % over amplitude, +489 % over frequency.
    for f in ["front", "rear"] {
        for ax in ["x", "y", "z"] {
            let p = shipped(&format!("urdf/mounts/{f}_{ax}.toml"));
            let sd = |fr, a| characterise(&p, fr, a, &Characterisation::default());
            let base = sd(5.0, 2.5e-5);
            let (s_amp, d_amp) = (sd(5.0, 2e-3), sd(5.0, 2e-3));
            let s_f = sd(100.0, 2.5e-5);
            let trend = |a: f64, b: f64| 100.0 * (a / b - 1.0);
            let (sa, sf) = (
                trend(s_amp.stiffness, base.stiffness),
                trend(s_f.stiffness, base.stiffness),
            );
            let (da, df) = (
                trend(d_amp.damping, base.damping),
                trend(s_f.damping, base.damping),
            );
            assert!(
                (sa + 6.0).abs() < 0.5 && (sf - 28.0).abs() < 0.5,
                "{f}_{ax}: S {sa:.2} % {sf:.2} %"
            );
            assert!(
                (da - 79.0).abs() < 1.0 && (df - 489.0).abs() < 2.0,
                "{f}_{ax}: D {da:.2} % {df:.2} %"
            );
        }
    }
}

#[test]
fn fit_leaf_approximates_the_berg_friction() {
    use truckdyn::mounts::identify::fit_leaf;
    let berg = shipped("urdf/mounts/front_z.toml");
    let (leaf, ef, ee) = fit_leaf(&berg, &Default::default()).unwrap();
    eprintln!(
        "fit-leaf: force amplitude within {:.2} %, energy within {:.2} %",
        100.0 * ef,
        100.0 * ee
    );
    assert_eq!(leaf.model_name(), "leaf");
    assert_eq!(&leaf.values()[..5], &berg.values()[..5]);
    // A three-parameter leaf law follows the Berg loop over two decades of amplitude to ~20 %.
    assert!(ef < 0.25 && ee < 0.25, "{ef} {ee}");
}

#[test]
fn the_kelvin_voigt_equivalent_reproduces_s_and_d_at_its_point_only() {
    // Eq. (9): a Kelvin–Voigt mount has S = √(k² + (cω)²) and D = π c ω / S; the equivalent of
    // the shipped front z mount at 60 Hz and 0.1 mm must give the Berg model's S and D there
    // (both measured by the same time-stepping characterisation) and differ elsewhere.
    let berg = MountParams::read(&common::repo("urdf/mounts/front_z.toml")).unwrap();
    let (f, a) = (60.0, 1e-4);
    let kv = truckdyn::mounts::kelvin_voigt_equivalent(&berg, f, a).unwrap();
    let set = Characterisation::default();
    let (want, got) = (
        characterise(&berg, f, a, &set),
        characterise(&kv, f, a, &set),
    );
    let (es, ed) = (
        (got.stiffness / want.stiffness - 1.0).abs(),
        (got.damping / want.damping - 1.0).abs(),
    );
    assert!(es < 1e-6 && ed < 1e-6, "S error {es:.2e}, D error {ed:.2e}");
    let MountParams::KelvinVoigt { k, c } = kv else {
        panic!("not Kelvin–Voigt: {kv:?}")
    };
    let w = 2.0 * PI * f;
    assert!(((k * k + c * c * w * w).sqrt() / want.stiffness - 1.0).abs() < 1e-6);
    // At ten times the amplitude the Berg friction softens the mount (S −3 %) and dissipates
    // more (D +9 %); the equivalent does neither.
    let (b10, k10) = (
        characterise(&berg, f, 10.0 * a, &set),
        characterise(&kv, f, 10.0 * a, &set),
    );
    assert!(
        k10.stiffness > 1.02 * b10.stiffness && k10.damping < 0.95 * b10.damping,
        "{k10:?} vs {b10:?}"
    );
    assert!(truckdyn::mounts::kelvin_voigt_equivalent(&berg, -1.0, a).is_err());
}
