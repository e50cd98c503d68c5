//! `truckdyn study --scene`: every variant's objective is the figure a separate run of that
//! variant gives (the overrides reach the model, runs are deterministic), a sum objective is the
//! sum of its terms, the Pareto flags are the non-dominated rows, and a bad objective is named.
mod common;

use truckdyn::kinematics::study::Vary;
use truckdyn::model::Override;
use truckdyn::scene::study::{Objective, SceneStudy};
use truckdyn::scene::Scene;

fn scene_file(dir: &std::path::Path) -> std::path::PathBuf {
    let text = std::fs::read_to_string(common::repo("scenes/quarter_truck_road_c.toml")).unwrap();
    let model = common::repo("urdf/quarter_truck_tyre.urdf.xacro");
    let text = text.replace(
        "model = \"../urdf/quarter_truck_tyre.urdf.xacro\"",
        &format!("model = \"{}\"", model.display()),
    ) + "\n[comfort]\nsettle_s = 0.5\ncolumns = [\"sprung_accel_z_m_s2\"]\n";
    let path = dir.join("qt.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_scene_studys_objectives_are_the_runs_figures() {
    let dir = tempfile::tempdir().unwrap();
    let path = scene_file(dir.path());
    let stems = SceneStudy::stems(std::slice::from_ref(&path));
    let st = SceneStudy {
        scenes: vec![path.clone()],
        fixed: vec![],
        vary: vec!["c_susp=5000:30000:3".parse::<Vary>().unwrap()],
        objectives: vec![
            Objective::parse("sprung_accel_z_m_s2", &stems).unwrap(),
            Objective::parse(
                "qt/sprung_accel_z_m_s2:vdv+sprung_accel_z_m_s2:mtvv",
                &stems,
            )
            .unwrap(),
        ],
        duration_s: Some(3.0),
    };
    st.check().unwrap();
    let vs = st.run(0, 1, Some(2), &|_| {}).unwrap();
    assert_eq!(vs.len(), 3);
    for v in &vs {
        assert_eq!(v.status, "ok");
        let mut scene = Scene::load_with(
            &path,
            &[Override {
                name: "c_susp".into(),
                value: format!("{}", v.params[0]),
            }],
        )
        .unwrap();
        scene.spec.run.duration_s = 3.0;
        let rec = scene.run(&mut |_| {}).unwrap();
        let f = &scene.comfort(&rec).unwrap()[0].2;
        assert_eq!(v.objectives[0], f.weighted_rms_m_s2, "variant {}", v.index);
        assert_eq!(v.objectives[1], f.vdv_m_s1_75 + f.mtvv_m_s2);
    }
    assert_eq!(
        vs.iter().map(|v| v.params[0]).collect::<Vec<_>>(),
        vec![5000.0, 17500.0, 30000.0]
    );
    // the damping reaches the model: three different figures
    assert!(
        vs[0].objectives[0] != vs[1].objectives[0] && vs[1].objectives[0] != vs[2].objectives[0]
    );
    for a in &vs {
        let dominated = vs.iter().any(|b| {
            b.objectives.iter().zip(&a.objectives).all(|(x, y)| x <= y)
                && b.objectives.iter().zip(&a.objectives).any(|(x, y)| x < y)
        });
        assert_eq!(a.pareto, !dominated, "variant {}", a.index);
    }
    // a column no section lists is refused before any run, naming it
    let bad = SceneStudy {
        objectives: vec![Objective::parse("chassis_z_m:peak_dev", &stems).unwrap()],
        ..st.clone()
    };
    let e = bad.check().unwrap_err().to_string();
    assert!(
        e.contains("[transient]") && e.contains("chassis_z_m"),
        "{e}"
    );
    assert!(Objective::parse("x:nonsense", &stems).is_err());
    assert!(Objective::parse("other/x", &stems).is_err());
    // Two shards' CSVs merge back into the same study (scene objectives are `column:figure`).
    let names = vec!["c_susp".to_string()];
    let objectives: Vec<String> = st.objectives.iter().map(|o| o.name.clone()).collect();
    let (first, second) = vs.split_at(1);
    let texts = vec![
        (
            "a.csv".to_string(),
            truckdyn::kinematics::study::to_csv(&names, &objectives, first),
        ),
        (
            "b.csv".to_string(),
            truckdyn::kinematics::study::to_csv(&names, &objectives, second),
        ),
    ];
    let (p, o, merged) = truckdyn::kinematics::study::merge(&texts).unwrap();
    assert_eq!((p, o.len(), merged.len()), (names, 2, 3));
    for (m, v) in merged.iter().zip(&vs) {
        assert_eq!((m.index, m.pareto), (v.index, v.pareto));
        for (a, b) in m.objectives.iter().zip(&v.objectives) {
            assert!(
                (a / b - 1.0).abs() < 1e-9,
                "{a} vs {b} (10 digits in the CSV)"
            );
        }
    }
}
