//! Semi-active control against the thesis's qualitative results (chapter 5, Papers F and G),
//! on the quarter truck, the 11-DoF half truck and the roll-plane models, over a random class-C
//! road at 80 km/h; and the half truck's time simulation against its frequency response.
//!
//! Where our models disagree with the thesis, the test states it and does not tune for it
//! (see docs/control.md).

use truckdyn::analysis::psd::Welch;
use truckdyn::control::compare::{compare, table, Config, Row, TRUCK_DAMPER};
use truckdyn::control::passivity::Passivity;
use truckdyn::control::plants::RideModel;
use truckdyn::control::simulate::{discretise, simulate};
use truckdyn::control::Passive;
use truckdyn::road::{Profile, RandomRoad, RoadClass};

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

fn run(model: &str, duration: f64, controllers: &[&str]) -> Vec<Row> {
    let m = RideModel::by_name(model).unwrap();
    let speed = 80.0 / 3.6;
    let road = RandomRoad::class(RoadClass::C)
        .generate(
            speed * duration + 30.0,
            0.05,
            1,
            m.tracks(),
            m.track_width_m,
            &[],
        )
        .unwrap();
    let rows = compare(
        &m,
        &road,
        speed,
        duration,
        1.0,
        2.0,
        &names(controllers),
        &Config::default(),
        &|_| {},
    )
    .unwrap();
    eprintln!("{model}:\n{}", table(&rows));
    rows
}

fn get<'a>(rows: &'a [Row], n: &str) -> &'a Row {
    rows.iter().find(|r| r.controller == n).unwrap()
}

/// Mean-square of a signal between `f0` and `f1` Hz from its Welch spectrum (1 kHz samples).
fn band_ms(x: &[f64], f0: f64, f1: f64) -> f64 {
    let s = Welch::new(4096).estimate(x, 1000.0).unwrap();
    let df = s.freq[1] - s.freq[0];
    s.freq
        .iter()
        .zip(&s.psd)
        .filter(|(f, _)| **f >= f0 && **f <= f1)
        .map(|(_, p)| p * df)
        .sum()
}

#[test]
fn quarter_truck_semi_active_beats_passive_where_the_thesis_says() {
    let rows = run(
        "quarter",
        20.0,
        &["passive", "skyhook", "groundhook", "hybrid", "lq", "mpc"],
    );
    let (p, sky, lq, mpc) = (
        get(&rows, "passive"),
        get(&rows, "skyhook"),
        get(&rows, "lq"),
        get(&rows, "mpc"),
    );
    assert!(sky.cab_iso_rms < p.cab_iso_rms);
    // The thesis's headline: comfort and road holding improve at once.
    assert!(lq.cab_iso_rms < p.cab_iso_rms && lq.tyre_rms < p.tyre_rms);
    assert!(mpc.cab_iso_rms < p.cab_iso_rms);
    assert_eq!(mpc.fallbacks, 0);
}

/// Eq. (13) written out here, independently of `Passivity::margin`.
fn eq13(u: f64, v: f64) -> f64 {
    let p = TRUCK_DAMPER;
    let s = u / p.u_max;
    s * s - s.powi(4) - (v / p.v_width - u * p.v_max / (p.v_width * p.u_max)).powi(2)
        + p.p_t.powi(2)
}

/// The admissible force nearest to `desired` at velocity `v` by a brute-force scan of Eq. (13)
/// over 200,001 forces in [−u_max, u_max]; `None` when no scanned force is admissible.
fn nearest_by_scan(desired: f64, v: f64) -> Option<f64> {
    let n = 200_000;
    let u_max = TRUCK_DAMPER.u_max;
    (0..=n)
        .map(|i| -u_max + 2.0 * u_max * i as f64 / n as f64)
        .filter(|&u| eq13(u, v) >= 0.0)
        .min_by(|a, b| (a - desired).abs().total_cmp(&(b - desired).abs()))
}

#[test]
fn realised_damper_forces_are_the_nearest_admissible_ones_even_beyond_the_velocity_limit() {
    // A class-C road scaled ×6 at 80 km/h drives the quarter truck's damper past the velocity
    // at which Eq. (13) admits no force (≈ 2.8 m/s for the truck damper). Every realised force of
    // the clipped LQ and of skyhook must then be (a) admissible by Eq. (13) and the admissible
    // force nearest to the controller's desired force, found by a brute-force scan; (b) beyond
    // the limit, the nearest force of the set at the limit velocity (the damper saturates).
    let m = RideModel::by_name("quarter").unwrap();
    let speed = 80.0 / 3.6;
    let road = RandomRoad::class(RoadClass::C)
        .generate(speed * 6.0 + 30.0, 0.05, 3, 1, 0.0, &[])
        .unwrap();
    let rows = compare(
        &m,
        &road,
        speed,
        6.0,
        6.0,
        0.5,
        &names(&["lq", "skyhook"]),
        &Config::default(),
        &|_| {},
    )
    .unwrap();
    let v_lim = TRUCK_DAMPER.velocity_limit();
    let step = 2.0 * TRUCK_DAMPER.u_max / 200_000.0;
    let mut beyond = 0;
    for r in &rows {
        let (v, u, des) = &r.damper;
        for i in (0..v.len()).step_by(7) {
            let (v, u, des) = (v[i], u[i], des[i]);
            let v_eff = if v.abs() > v_lim {
                beyond += 1;
                v.signum() * v_lim
            } else {
                v
            };
            assert!(
                eq13(u, v_eff) >= -1e-9,
                "{}: u {u} N at v {v} m/s is outside Eq. (13)",
                r.controller
            );
            // At (and beyond) the limit velocity the set shrinks to a point the scan's grid
            // misses; there the admissibility above is the whole check.
            let Some(best) = nearest_by_scan(des, v_eff) else {
                continue;
            };
            assert!(
                (u - des).abs() <= (best - des).abs() + step,
                "{}: realised {u} N for desired {des} N at v {v} m/s; the scan finds {best} N",
                r.controller
            );
        }
    }
    assert!(
        beyond > 10,
        "the road must drive the damper beyond its velocity limit {v_lim} m/s ({beyond} samples)"
    );
}

#[test]
fn half_truck_mpc_and_skyhook_improve_comfort_on_a_class_c_road() {
    // Issue 7's expectations on the 11-DoF half truck, class C, 80 km/h:
    // MPC lowers the ISO-weighted cab acceleration RMS without raising the front tyre-force RMS
    // by more than 1 %;
    // continuous skyhook lowers the cab acceleration below wheel hop (0.5–8 Hz band).
    let rows = run(
        "half",
        20.0,
        &["passive", "skyhook", "groundhook", "lq", "mpc"],
    );
    let (p, sky, ground, lq, mpc) = (
        get(&rows, "passive"),
        get(&rows, "skyhook"),
        get(&rows, "groundhook"),
        get(&rows, "lq"),
        get(&rows, "mpc"),
    );
    // Disagreement with the thesis, stated, not tuned away: groundhook does not lower the total
    // front tyre-force RMS below the 15 kN s/m passive damper here (for no gain from 5 to
    // 80 kN s/m; docs/control.md) — between its switching phases only the damper's minimum
    // damping acts on the body mode, which dominates the tyre force on a class-C road. What it
    // does, as groundhook should, is hold the wheel: around wheel hop (8–14 Hz) its tyre force
    // is well below skyhook's.
    let hop = |r: &Row| band_ms(&r.signals.1[0], 8.0, 14.0).sqrt();
    assert!(
        hop(ground) < 0.85 * hop(sky),
        "wheel-hop tyre force: groundhook {} vs skyhook {}",
        hop(ground),
        hop(sky)
    );
    assert!(lq.cab_iso_rms < p.cab_iso_rms && lq.tyre_rms < p.tyre_rms);
    assert!(
        mpc.cab_iso_rms < p.cab_iso_rms,
        "mpc {} vs passive {}",
        mpc.cab_iso_rms,
        p.cab_iso_rms
    );
    // On the half truck derived from the multibody tractor (plants/derive.rs) MPC's front
    // tyre force is 0.4 % above passive over these 20 s (+1 % over 60 s, docs/control.md): it
    // buys comfort at no real cost in road holding, but not the thesis's gain in both.
    assert!(
        mpc.tyre_rms <= 1.01 * p.tyre_rms,
        "mpc tyre {} vs passive {}",
        mpc.tyre_rms,
        p.tyre_rms
    );
    assert_eq!(mpc.fallbacks, 0, "every QP solved");
    let (sky_lo, p_lo) = (
        band_ms(&sky.signals.0, 0.5, 8.0),
        band_ms(&p.signals.0, 0.5, 8.0),
    );
    assert!(
        sky_lo < 0.8 * p_lo,
        "skyhook below wheel hop {sky_lo} vs {p_lo}"
    );
    // The realised forces stay inside the passivity set.
    for (v, u) in mpc.damper.0.iter().zip(&mpc.damper.1).step_by(97) {
        assert!(TRUCK_DAMPER.margin(*u, *v) >= -1e-9, "u {u} at v {v}");
    }
}

#[test]
fn roll_plane_models_clipped_lq_lowers_the_tyre_force() {
    // Rigid axle and IFS: the clipped LQ lowers the front tyre-force RMS, skyhook the cab
    // (driver-side chassis) acceleration.
    for model in ["roll", "roll-ifs"] {
        let rows = run(model, 15.0, &["passive", "skyhook", "lq"]);
        let (p, sky, lq) = (
            get(&rows, "passive"),
            get(&rows, "skyhook"),
            get(&rows, "lq"),
        );
        assert!(
            lq.tyre_rms < p.tyre_rms,
            "{model}: {} vs {}",
            lq.tyre_rms,
            p.tyre_rms
        );
        assert!(sky.cab_iso_rms < p.cab_iso_rms, "{model}");
    }
}

#[test]
fn half_truck_time_simulation_matches_its_frequency_response_with_wheelbase_delays() {
    // A sinusoidal road (2 Hz at 80 km/h) under all three axles, each delayed by its distance
    // behind the front axle: after the transient the simulated amplitude of every output
    // equals |H(jω)| z0 of the frequency response (a different method: complex linear algebra
    // with the delays e^{−jωτ}). The wide passivity set keeps the passive damper linear.
    let m = RideModel::by_name("half").unwrap();
    let speed = 80.0 / 3.6;
    let (f, z0) = (2.0, 0.004);
    let dt = 1e-3;
    let x: Vec<f64> = (0..12_000).map(|i| -30.0 + i as f64 * 0.01 * 7.0).collect();
    let z: Vec<f64> = x
        .iter()
        .map(|x| z0 * (std::f64::consts::TAU * f * x / speed).sin())
        .collect();
    let road = Profile { x, tracks: vec![z] };
    let c = 15e3;
    let wide = Passivity {
        u_max: 1e9,
        v_width: 1e9,
        v_max: 1e9,
        p_t: 1.0,
    };
    let d = discretise(&m.ss, dt);
    let inputs = truckdyn::control::compare::road_inputs(&m, &road, speed, dt, 1.0);
    let steps = 30_000;
    let run = simulate(
        &m.ss,
        &d,
        &m.dampers,
        &wide,
        &mut Passive { c },
        1,
        steps,
        &inputs,
    )
    .unwrap();
    let h = m
        .frequency_response(&m.with_passive(c), f, speed, false)
        .unwrap();
    for (i, name) in m.ss.outputs.iter().enumerate() {
        let tail = &run.y[i][20_000..];
        let amp = 0.5
            * (tail.iter().cloned().fold(f64::MIN, f64::max)
                - tail.iter().cloned().fold(f64::MAX, f64::min));
        let want = h[i].norm() * z0;
        assert!(
            (amp / want - 1.0).abs() < 5e-3,
            "{name}: simulated {amp} vs frequency response {want}"
        );
    }
}

#[test]
fn half_truck_riccati_residual_is_below_1e_9() {
    // The clipped LQ's design on the 22-state half truck: the CARE with the cross term holds to
    // an absolute residual below 1e-9 (max entry of AᵀX + XA − (XB + N̄)R̄⁻¹(BᵀX + N̄ᵀ) + Q̄).
    use nalgebra::{DMatrix, DVector};
    use truckdyn::control::lqr;
    let m = RideModel::by_name("half").unwrap();
    let ss = m.with_passive(15e3);
    let rows = [m.cab_accel, m.tyre_front[0], m.defl_front[0]];
    let pick = |x: &DMatrix<f64>| DMatrix::from_fn(3, x.ncols(), |i, j| x[(rows[i], j)]);
    let (c, d) = (pick(&ss.c), pick(&ss.d_u));
    let q = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 1.0 / 25e6, 1.0 / 0.0025]));
    let r = DMatrix::from_element(1, 1, 0.1 / 4e8);
    let n = DMatrix::zeros(3, 1);
    let sol = lqr::solve_output(&ss.a, &ss.b_u, &c, &d, &q, &r, &n).unwrap();
    let (qb, rb, nb) = lqr::state_weights(&c, &d, &q, &r, &n);
    let res = lqr::care_residual(&ss.a, &ss.b_u, &qb, &rb, &nb, &sol.x);
    assert!(res < 1e-9, "residual {res:e}");
    // The closed loop is stable.
    let acl = &ss.a - &ss.b_u * &sol.k;
    assert!(acl.complex_eigenvalues().iter().all(|e| e.re < 0.0));
}
