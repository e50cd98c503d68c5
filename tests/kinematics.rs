//! The loop-closure solver and the axle sweeps: a parallelogram double wishbone against its
//! closed form, symmetry, design values, no hysteresis, and a Rapier cross-check.
mod common;

use truckdyn::kinematics::characteristics::{toe_camber, Axle};
use truckdyn::kinematics::sweep::{points, sweep, SweepKind};
use truckdyn::model::{load, LoadOptions, Model, Override};

fn ifs(overrides: &[&str]) -> Model {
    let opts = LoadOptions {
        overrides: overrides
            .iter()
            .map(|s| s.parse::<Override>().unwrap())
            .collect(),
        ..Default::default()
    };
    load(&common::repo("urdf/ifs_front_axle.urdf.xacro"), &opts).unwrap()
}

/// Parallel, equal, horizontal wishbones (0.5 m) and a parallel tie rod of the same length: the
/// wheel carrier translates without rotating.
const PARALLELOGRAM: &[&str] = &[
    "lca_front_y=0.35",
    "lca_rear_y=0.35",
    "lca_front_z=0.30",
    "lca_rear_z=0.30",
    "lbj_y=0.85",
    "lbj_z=0.30",
    "uca_front_y=0.35",
    "uca_rear_y=0.35",
    "uca_front_z=0.75",
    "uca_rear_z=0.75",
    "ubj_x=0",
    "ubj_y=0.85",
    "ubj_z=0.75",
    "rack_length=0.7",
    "tierod_inner_z=0.45",
    "steering_arm_joint_y=0.85",
    "steering_arm_joint_z=0.45",
    "static_camber_deg=0",
];

#[test]
fn parallelogram_double_wishbone_matches_its_closed_form() {
    let m = ifs(PARALLELOGRAM);
    let axle = Axle::new(&m, "wheel_left", "wheel_right", "rack").unwrap();
    let travel = points(-0.1, 0.1, 0.01).unwrap();
    let t = sweep(&m, &axle, SweepKind::Bump, &travel, 3.8).unwrap();
    let l = 0.5;
    for (i, &dz) in travel.iter().enumerate() {
        // Each wheel moves on a circle of radius L: lateral shift −L (1 − cos θ), sin θ = dz/L.
        let track = -2.0 * l * (1.0 - (1.0 - (dz / l).powi(2)).sqrt());
        let row = &t.rows[i];
        let col = |n: &str| row[t.columns.iter().position(|c| c == n).unwrap()];
        for c in [
            "toe_left_deg",
            "toe_right_deg",
            "camber_left_deg",
            "camber_right_deg",
            "kpi_left_deg",
            "caster_left_deg",
        ] {
            assert!(col(c).abs() < 1e-6, "{c} at {dz}: {}", col(c));
        }
        assert!(
            (col("track_change_m") - track).abs() < 1e-9,
            "{dz}: {} vs {track}",
            col("track_change_m")
        );
    }
}

#[test]
fn symmetric_axle_design_values_and_no_hysteresis() {
    let m = ifs(&[]);
    let axle = Axle::new(&m, "wheel_left", "wheel_right", "rack").unwrap();
    let up = sweep(
        &m,
        &axle,
        SweepKind::Bump,
        &points(-0.1, 0.1, 0.01).unwrap(),
        3.8,
    )
    .unwrap();
    let down = sweep(
        &m,
        &axle,
        SweepKind::Bump,
        &points(0.1, -0.1, 0.01).unwrap(),
        3.8,
    )
    .unwrap();
    let n = up.rows.len();
    for i in 0..n {
        let (a, b) = (&up.rows[i], &down.rows[n - 1 - i]);
        assert!((a[0] - b[0]).abs() < 1e-12);
        for k in 1..a.len() {
            // Caster, KPI, scrub and roll centre come from 1e-6 perturbations: 1e-5 resolution.
            let tol = if (6..=11).contains(&k) || k == 13 {
                1e-5
            } else {
                1e-8
            };
            assert!(
                (a[k] - b[k]).abs() < tol,
                "column {} at {}: {} vs {}",
                up.columns[k],
                a[0],
                a[k],
                b[k]
            );
        }
        // Mirror symmetry: left = right in bump.
        assert!(
            (a[1] - a[2]).abs() < 1e-8 && (a[4] - a[5]).abs() < 1e-8 && (a[6] - a[7]).abs() < 1e-5
        );
    }
    // Zero travel gives the design values (static toe 0 and camber 0.25° in this file).
    let zero = &up.rows[n / 2];
    assert!(
        zero[0].abs() < 1e-12
            && zero[1].abs() < 1e-8
            && (zero[4] - 0.25).abs() < 1e-8
            && zero[12].abs() < 1e-12
    );
    // Roll: left and right swap with the sign of the roll angle.
    let roll = sweep(
        &m,
        &axle,
        SweepKind::Roll,
        &points(-3.0, 3.0, 1.0).unwrap(),
        3.8,
    )
    .unwrap();
    let r = roll.rows.len();
    for i in 0..r {
        let (a, b) = (&roll.rows[i], &roll.rows[r - 1 - i]);
        assert!(
            (a[1] - b[2]).abs() < 1e-8 && (a[4] - b[5]).abs() < 1e-8,
            "{a:?} {b:?}"
        );
    }
    // The documented kingpin (docs/kinematics.md): the line from the lower ball joint
    // (0, 0.87, 0.32) to the upper one (−0.025, 0.815, 0.72) inclines atan(0.055/0.40) = 7.83°
    // in the front view (KPI) and atan(0.025/0.40) = 3.58° rearward in the side view (caster).
    let col = |t: &truckdyn::kinematics::sweep::SweepTable, row: &[f64], name: &str| {
        row[t.columns.iter().position(|x| x == name).unwrap()]
    };
    let kpi = (0.055f64 / 0.40).atan().to_degrees();
    let caster = (0.025f64 / 0.40).atan().to_degrees();
    for side in ["left", "right"] {
        let (k, c) = (
            col(&up, zero, &format!("kpi_{side}_deg")),
            col(&up, zero, &format!("caster_{side}_deg")),
        );
        assert!((k - kpi).abs() < 1e-4, "{side}: KPI {k} vs {kpi}");
        assert!((c - caster).abs() < 1e-4, "{side}: caster {c} vs {caster}");
    }
    // Steer: the steering arms lean inboard towards the rear axle (Ackermann trapezoid), so
    // the inner wheel turns more than the outer one — but less than the ideal Ackermann
    // difference (partial Ackermann: 0 < error < the ideal difference). The Ackermann error
    // column equals the ideal-outer formula applied here to the two steer columns.
    let st = sweep(
        &m,
        &axle,
        SweepKind::Steer,
        &points(0.0, 0.05, 0.05).unwrap(),
        3.8,
    )
    .unwrap();
    let last = st.rows.last().unwrap();
    let c = |n: &str| last[st.columns.iter().position(|x| x == n).unwrap()];
    let (l, r) = (c("steer_left_deg"), c("steer_right_deg"));
    assert!(l.abs() > 1.0 && r.abs() > 1.0 && l.signum() == r.signum());
    // Steering to the left (positive) makes the left wheel the inner one, and vice versa.
    let (inner, outer) = if l > 0.0 { (l, r) } else { (r, l) };
    let ideal = (1.0 / (1.0 / inner.abs().to_radians().tan() + 2.0 / 3.8))
        .atan()
        .to_degrees();
    assert!((c("ackermann_error_deg") - (outer.abs() - ideal)).abs() < 1e-9);
    let err = c("ackermann_error_deg");
    assert!(
        outer.abs() < inner.abs() && err > 0.0 && err < inner.abs() - ideal,
        "inner {inner}°, outer {outer}°, ideal outer {ideal}°"
    );
}

#[test]
fn unreachable_travel_is_a_clear_error() {
    let m = ifs(&[]);
    let axle = Axle::new(&m, "wheel_left", "wheel_right", "rack").unwrap();
    let e = sweep(&m, &axle, SweepKind::Bump, &[0.9], 3.8)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("travel_m = 0.9") && e.contains("cannot be assembled"),
        "{e}"
    );
    assert!(Axle::new(&m, "wheel_left", "nope", "rack")
        .unwrap_err()
        .to_string()
        .contains("no link named \"nope\""));
}

#[test]
fn rapier_agrees_with_the_solver_within_0_05_deg() {
    use truckdyn::kinematics::solver::{Solver, Target};
    use truckdyn::sim::{Driver, JointMode, Simulation, SolverSettings};
    let m = ifs(&[]);
    let (jl, jr, rack) = (
        m.joint_index("lower_arm_left_pivot").unwrap(),
        m.joint_index("lower_arm_right_pivot").unwrap(),
        m.joint_index("rack").unwrap(),
    );
    let (wl, wr) = (
        m.link_index("wheel_left").unwrap(),
        m.link_index("wheel_right").unwrap(),
    );
    // Push both lower arms slowly from 0 to −0.15 rad (left) / +0.15 rad (right): jounce.
    let q = |t: f64| -0.15 * (t / 4.0).min(1.0);
    let mode = JointMode::Multibody;
    let settings = SolverSettings {
        dt: 1e-3,
        substeps: 4,
        gravity: [0.0; 3],
        joints: mode,
        ..SolverSettings::default()
    };
    let drivers = vec![
        Driver {
            joint: jl,
            q: Box::new(q),
        },
        Driver {
            joint: jr,
            q: Box::new(move |t| -q(t)),
        },
        Driver {
            joint: rack,
            q: Box::new(|_| 0.0),
        },
    ];
    let mut sim = Simulation::new(m.clone(), settings, drivers, vec![], &[]).unwrap();
    let mut solver = Solver::new(&m);
    let mut worst = 0f64;
    for k in 1..=4000 {
        sim.step().unwrap();
        if k % 400 == 0 {
            let t = sim.time();
            solver
                .solve(&[
                    Target::Joint { joint: jl, q: q(t) },
                    Target::Joint {
                        joint: jr,
                        q: -q(t),
                    },
                    Target::Joint {
                        joint: rack,
                        q: 0.0,
                    },
                ])
                .unwrap();
            let p = solver.poses();
            for (w, side) in [(wl, 1.0), (wr, -1.0)] {
                let (t_s, c_s) = toe_camber(&p[w], side);
                let (t_r, c_r) = toe_camber(&sim.link_pose(w), side);
                worst = worst.max((t_s - t_r).abs()).max((c_s - c_r).abs());
            }
        }
    }
    eprintln!("Rapier vs solver: worst toe/camber difference {worst:.2e} deg");
    assert!(worst < 0.05, "{worst}");
}

fn small_study(vary: &[&str]) -> truckdyn::kinematics::study::Study {
    truckdyn::kinematics::study::Study {
        text: std::fs::read_to_string(common::repo("urdf/ifs_front_axle.urdf.xacro")).unwrap(),
        file: "urdf/ifs_front_axle.urdf.xacro".into(),
        fixed: vec![],
        vary: vary.iter().map(|v| v.parse().unwrap()).collect(),
        objectives: vec![
            "roll_steer".into(),
            "toe_variation".into(),
            "camber_variation".into(),
        ],
        wheels: ("wheel_left".into(), "wheel_right".into(), "rack".into()),
    }
}

#[test]
fn study_pareto_front_failures_and_shards() {
    use truckdyn::kinematics::study::{merge, to_csv};
    // rack_length 1.4 m and more puts the inner tie-rod joints outboard of the steering arms
    // (0.80 m): the short tie rods cannot follow the roll sweep, and those variants fail per
    // row.
    let st = small_study(&["rack_length=0.7:1.75:4", "steering_arm_joint_z=0.40:0.50:3"]);
    st.check().unwrap();
    let all = st.run(0, 1, &|_| {});
    assert_eq!(all.len(), 12);
    let failed: Vec<_> = all.iter().filter(|v| v.status != "ok").collect();
    assert!(
        !failed.is_empty()
            && failed.iter().all(|v| v.params[0] > 1.3
                && (v.status.contains("cannot be assembled")
                    || v.status.contains("must not be negative"))),
        "{failed:?}"
    );
    // Pareto flags against a brute-force dominance check.
    let ok: Vec<_> = all.iter().filter(|v| v.status == "ok").collect();
    for v in &ok {
        let dominated = ok.iter().any(|w| {
            w.index != v.index
                && w.objectives.iter().zip(&v.objectives).all(|(a, b)| a <= b)
                && w.objectives.iter().zip(&v.objectives).any(|(a, b)| a < b)
        });
        assert_eq!(v.pareto, !dominated, "variant {}", v.index);
    }
    assert!(ok.iter().any(|v| v.pareto));
    // Two shards merged give the full study.
    let names = vec![
        "rack_length".to_string(),
        "steering_arm_joint_z".to_string(),
    ];
    let shards: Vec<(String, String)> = (0..2)
        .map(|i| {
            (
                format!("shard{i}"),
                to_csv(&names, &st.objectives, &st.run(i, 2, &|_| {})),
            )
        })
        .collect();
    let (p, o, merged) = merge(&shards).unwrap();
    assert_eq!(p, names);
    assert_eq!(o, st.objectives);
    assert_eq!(merged.len(), all.len());
    for (a, b) in merged.iter().zip(&all) {
        assert_eq!(a.index, b.index);
        assert_eq!(a.pareto, b.pareto, "variant {}", a.index);
        assert_eq!(a.status == "ok", b.status == "ok");
        for (x, y) in a.objectives.iter().zip(&b.objectives) {
            assert!((x.is_nan() && y.is_nan()) || (x - y).abs() <= 1e-9 * y.abs().max(1e-12));
        }
    }
}
