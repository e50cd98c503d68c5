//! The compliance (elasto-kinematic) solver against linear spring networks solved by hand, and
//! the IFS's compliance sweeps: symmetry, the design load, the rigid limit.
mod common;

use nalgebra::{Point3, Vector3};
use truckdyn::kinematics::characteristics::Axle;
use truckdyn::kinematics::compliance::{compliance_sweep, release, ComplianceKind, StaticSolver};
use truckdyn::kinematics::forces::Load;
use truckdyn::model::{load, LoadOptions, Model, Override};

fn model(file: &str) -> Model {
    common::load(file)
}

/// The displacement of a point of `link` (link frame) under `loads`, from the unloaded pose.
fn displacement(m: &Model, link: &str, point: Point3<f64>, loads: &[(Load, f64)]) -> Vector3<f64> {
    let r = release(m);
    let l = r.model.link_index(link).unwrap();
    let mut st = StaticSolver::new(&r.model);
    let before = st.solver().poses()[l] * point;
    st.solve(loads, &[]).unwrap_or_else(|e| panic!("{e}"));
    st.solver().poses()[l] * point - before
}

#[test]
fn a_wishbone_on_two_bushings_deflects_as_the_hand_solution() {
    // tests/data/urdf/compliance_wishbone.urdf: arm along y from the pivot (0, 0, 0.4), bushings
    // at x = ±a (a = 0.2 m; axial k_a, radial k_r, conical k_c each, no torsion), a vertical
    // spring k_s at s = 0.3 m; loads F at the tip, L = 0.5 m. Linear statics (F = 10 N: the arm
    // turns 6e-4 rad, so the geometric terms are below 1e-6 of the result):
    // - vertical F: moments about the pivot F L = k_s u_s s, forces F − k_s u_s − 2 k_r δz = 0:
    //   u_s = F L/(k_s s), δz = F (1 − L/s)/(2 k_r), θ = (u_s − δz)/s, tip δz + L θ;
    // - lateral F (through the pivot axis): the bushings alone, δy = F/(2 k_r);
    // - axial F: δx = F/(2 k_a), and the yaw moment −F L about z against the bushings' radial
    //   rates on the lever a and their conical rates: ψ = −F L/(2 k_r a² + 2 k_c), tip
    //   δx − L ψ.
    let m = model("tests/data/urdf/compliance_wishbone.urdf");
    assert_eq!(release(&m).joints, ["pivot"]);
    let (ka, kr, kc, ks, a, s, l, f) = (2e5, 1e6, 500.0, 1e5, 0.2, 0.3, 0.5, 10.0);
    let arm = m.link_index("arm").unwrap();
    let tip = Point3::new(0.0, l, 0.0);
    let at_tip = |d: Vector3<f64>| Load::Force {
        link: arm,
        point: tip,
        direction: d,
    };
    let u_s = f * l / (ks * s);
    let dz = f * (1.0 - l / s) / (2.0 * kr);
    let theta = (u_s - dz) / s;
    let vertical = dz + l * theta;
    let d = displacement(&m, "arm", tip, &[(at_tip(Vector3::z()), f)]);
    assert!((d.z / vertical - 1.0).abs() < 1e-6, "{} vs {vertical}", d.z);
    assert!(d.x.abs() < 1e-12, "{d:?}");
    let d = displacement(&m, "arm", tip, &[(at_tip(Vector3::y()), f)]);
    let lateral = f / (2.0 * kr);
    assert!((d.y / lateral - 1.0).abs() < 1e-6, "{} vs {lateral}", d.y);
    let d = displacement(&m, "arm", tip, &[(at_tip(Vector3::x()), f)]);
    let psi = -f * l / (2.0 * kr * a * a + 2.0 * kc);
    let axial = f / (2.0 * ka) - l * psi;
    assert!((d.x / axial - 1.0).abs() < 1e-6, "{} vs {axial}", d.x);
}

#[test]
fn a_tie_rod_bushing_gives_the_lever_rule_compliance_steer() {
    // tests/data/urdf/compliance_tie_rod.urdf: a carrier on a rigid vertical kingpin, its
    // steering arm d = 0.2 m behind it, the tie rod (a two-force member: ball at the arm,
    // bushing k_t at the chassis) along y. A lateral force F at a point t = 0.05 m behind the
    // kingpin (a caster trail; on the kingpin's y, so that turning does not change the lever
    // to first order) turns the carrier by ψ with −t F − k_t d² ψ = 0 (the arm's end moves
    // −d ψ along the rod): ψ = −t F/(k_t d²) — the lateral-force compliance steer.
    let m = model("tests/data/urdf/compliance_tie_rod.urdf");
    let r = release(&m);
    assert_eq!(r.joints, ["tie_rod_inner"]);
    assert!(
        r.closures.is_empty(),
        "the ball end stays a constraint: {:?}",
        r.closures
    );
    let (kt, d, t, f) = (1e6, 0.2, 0.05, 100.0);
    let k = r.model.link_index("knuckle").unwrap();
    let mut st = StaticSolver::new(&r.model);
    let load = Load::Force {
        link: k,
        point: Point3::new(-t, 0.0, -0.3),
        direction: Vector3::y(),
    };
    st.solve(&[(load, f)], &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let rot = st.solver().poses()[k].rotation;
    let psi = rot.scaled_axis().z;
    let expected = -t * f / (kt * d * d);
    assert!((psi / expected - 1.0).abs() < 1e-6, "{psi} vs {expected}");
}

fn ifs(set: &[&str]) -> Model {
    let opts = LoadOptions {
        overrides: set.iter().map(|s| s.parse::<Override>().unwrap()).collect(),
        ..Default::default()
    };
    load(&common::repo("urdf/ifs_front_axle.urdf.xacro"), &opts).unwrap()
}

#[test]
fn the_ifs_compliance_sweeps_are_symmetric_and_vanish_with_rigid_bushings() {
    let m = ifs(&[]);
    let axle = Axle::new(&m, "wheel_left", "wheel_right", "rack").unwrap();
    let (bump, rig) =
        compliance_sweep(&m, &axle, ComplianceKind::Bump, &[25e3, 30e3, 35e3]).unwrap();
    let f0 = rig.design_load[0];
    assert!((rig.design_load[1] - f0).abs() < 1e-6 * f0);
    // The design load holds the wheels at the design height (about 31 kN: the 55 kN coil-over
    // preload through the motion ratio).
    assert!(f0 > 25e3 && f0 < 35e3, "{f0}");
    let (at_f0, _) = compliance_sweep(&m, &axle, ComplianceKind::Bump, &[f0]).unwrap();
    let col = |t: &truckdyn::kinematics::sweep::SweepTable, c: &str| t.column(c).unwrap();
    assert!(col(&at_f0, "travel_left_m")[0].abs() < 1e-9);
    // Left and right mirror each other in bump; more load, more jounce.
    let (tl, tr) = (col(&bump, "travel_left_m"), col(&bump, "travel_right_m"));
    for k in 0..3 {
        assert!((tl[k] - tr[k]).abs() < 1e-9);
    }
    assert!(tl[0] < 0.0 && tl[2] > 0.0);
    // Lateral force: the mirror image of +F on the left wheel is −F on the right one (the
    // same force pushes one wheel outboard and the other inboard, and jacks them differently).
    let (lat, _) = compliance_sweep(&m, &axle, ComplianceKind::Lateral, &[-5e3, 5e3]).unwrap();
    let (l, r) = (col(&lat, "toe_left_deg"), col(&lat, "toe_right_deg"));
    let (cl, cr) = (col(&lat, "camber_left_deg"), col(&lat, "camber_right_deg"));
    assert!(
        (l[1] - r[0]).abs() < 1e-9 && (cl[1] - cr[0]).abs() < 1e-9,
        "{l:?} {r:?}"
    );
    let l0 = col(&at_f0, "toe_left_deg")[0];
    assert!(
        (l[1] - l0).abs() > 1e-3,
        "lateral compliance steer {}",
        l[1] - l0
    );
    // Stiff bushings (100 and 1000 times the shipped rates): the compliance part (toe and
    // camber minus the rigid linkage's at the same travel) is linear in the bushings'
    // compliance and vanishes with it — tenfold stiffer, a tenth (the shipped rates are
    // beyond the linear range for toe: 10 times stiffer gives 0.116 of it, not 0.1).
    let stiff = |f: f64| {
        let set = [
            format!("arm_bushing_radial_k={}", 2e7 * f),
            format!("arm_bushing_axial_k={}", 4e6 * f),
            format!("arm_bushing_conical_k={}", 2e3 * f),
            format!("tierod_end_k={}", 1.5e7 * f),
        ];
        let m = ifs(&set.iter().map(|s| s.as_str()).collect::<Vec<_>>());
        compliance_sweep(&m, &axle, ComplianceKind::Lateral, &[5e3])
            .unwrap()
            .0
    };
    let (a, b) = (stiff(100.0), stiff(1000.0));
    for c in ["compliance_toe_left_deg", "compliance_camber_left_deg"] {
        let (x, y) = (col(&a, c)[0], col(&b, c)[0]);
        println!("{c}: {x:.6e} -> {y:.6e} (ratio {:.5})", y / x);
        assert!((y / x / 0.1 - 1.0).abs() < 3e-3, "{c}: {x} -> {y}");
    }
}

/// The K&C axle with its chassis on a floating joint (as the tractor's frame is), tyres on its
/// wheels: the file's text with a world link, a free joint and two tyre elements added.
fn ifs_on_a_floating_chassis() -> Model {
    let path = common::repo("urdf/ifs_front_axle.urdf.xacro");
    let text = std::fs::read_to_string(&path).unwrap();
    let at = text.find("<link name=\"chassis\">").unwrap();
    let added = r#"<link name="world"/>
  <joint name="chassis_free" type="floating"><parent link="world"/><child link="chassis"/></joint>
  <truckdyn:tyre name="tyre_left" link="wheel_left" tir="tyres/CityBus_Pac02Tire.tir" contact="point"/>
  <truckdyn:tyre name="tyre_right" link="wheel_right" tir="tyres/CityBus_Pac02Tire.tir" contact="point"/>
  "#;
    let text = format!("{}{added}{}", &text[..at], &text[at..]);
    truckdyn::model::load_str(&text, &path.display().to_string(), &LoadOptions::default())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// A K&C rig holds the body the suspension hangs on: on a floating chassis (a vehicle model)
/// the kinematic sweeps and the compliance sweep (whose rig replaces the swept wheels' tyres)
/// give what they give on the fixed chassis, to the solvers' tolerance. Without the hold the
/// least-norm solver moved the chassis with the wheels (roll centre 6 mm instead of 0.22 m).
#[test]
fn sweeps_hold_a_floating_chassis() {
    let fixed = ifs(&[]);
    let free = ifs_on_a_floating_chassis();
    let axle_fixed = Axle::new(&fixed, "wheel_left", "wheel_right", "rack").unwrap();
    let axle_free = Axle::new(&free, "wheel_left", "wheel_right", "rack").unwrap();
    assert!(axle_fixed.chassis.is_empty());
    assert_eq!(axle_free.chassis.len(), 1);
    use truckdyn::kinematics::sweep::{points, sweep, SweepKind};
    for (kind, pts) in [
        (SweepKind::Bump, points(-0.1, 0.1, 0.05).unwrap()),
        (SweepKind::Roll, points(-3.0, 3.0, 1.5).unwrap()),
        (SweepKind::Steer, points(-0.06, 0.06, 0.03).unwrap()),
    ] {
        let a = sweep(&fixed, &axle_fixed, kind, &pts, 3.8).unwrap();
        let b = sweep(&free, &axle_free, kind, &pts, 3.8).unwrap();
        assert_eq!(a.columns, b.columns);
        for (ra, rb) in a.rows.iter().zip(&b.rows) {
            for (k, (x, y)) in ra.iter().zip(rb).enumerate() {
                // Caster, KPI, scrub and roll centre come from 1e-6 finite differences of the
                // solved pose: their round-off differs with the size of the solver's system.
                let c = &a.columns[k];
                let fd = ["caster", "kpi", "scrub", "roll_centre"]
                    .iter()
                    .any(|n| c.contains(n));
                let tol = if fd { 5e-8 } else { 1e-11 };
                assert!(
                    (x - y).abs() <= tol,
                    "{kind:?} {}: fixed {x}, floating {y}",
                    a.columns[k]
                );
            }
        }
    }
    for (kind, loads) in [
        (ComplianceKind::Bump, [25e3, 31e3, 37e3]),
        (ComplianceKind::Lateral, [-3e3, 0.0, 3e3]),
    ] {
        let (a, ra) = compliance_sweep(&fixed, &axle_fixed, kind, &loads).unwrap();
        let (b, rb) = compliance_sweep(&free, &axle_free, kind, &loads).unwrap();
        assert!((ra.design_load[0] - rb.design_load[0]).abs() < 1e-9 * ra.design_load[0].abs());
        for (x_row, y_row) in a.rows.iter().zip(&b.rows) {
            for (k, (x, y)) in x_row.iter().zip(y_row).enumerate() {
                assert!(
                    (x - y).abs() <= 1e-11 * x.abs().max(1.0),
                    "{kind:?} compliance {}: fixed {x}, floating {y}",
                    a.columns[k]
                );
            }
        }
    }
}
