//! Closed-loop lane changes: the scene's `[driver]` (pure pursuit or preview control) follows
//! its path while the speed controller holds the speed; the figures of ISO 14791's lane-change tests for
//! articulated vehicles.
//!
//! Figures: the largest lateral path error of the tractor's front axle centre (the body frame's
//! origin) and of the semitrailer's rearmost axle (off-tracking), the peak lateral
//! accelerations at the tractor's and the semitrailer's centres of mass and their ratio (the
//! rearward amplification), the peak yaw rates, the largest articulation angle, the largest
//! steering-wheel angle and torque; on an ISO 3888 cone track (`type = "iso3888"`) also the
//! least clearance of the vehicle's outline (the points of its visuals,
//! [`outline_points`](crate::sim::cone_track::outline_points)) to each gate's cone lines over
//! the run, and how many gates the outline crossed a line of. For rollover, each unit's
//! peak load transfer ratio LTR = |ΣF_z,left − ΣF_z,right| / ΣF_z over its tyres (1: one side's
//! wheels lifted) and the least vertical load of any tyre element.

use super::{add_probes, column, probe, VehicleParts, PREFIX};
use crate::error::{Error, Result};
use crate::model::Model;
use crate::scene::file::ProbeSection;
use crate::scene::Scene;
use crate::sim::probes::Recorder;
use serde::Serialize;

/// The lane-change figures.
#[derive(Debug, Clone, Serialize)]
pub struct LaneChangeFigures {
    /// Mean forward speed, m/s.
    pub speed_m_s: f64,
    /// Largest |lateral error| of the tractor's front axle centre from the path, m.
    pub max_path_error_m: f64,
    /// Largest |lateral error| of the semitrailer's rearmost axle from the path, m (NaN solo).
    pub max_trailer_path_error_m: f64,
    /// Peak |lateral acceleration| at the tractor's centre of mass, m/s².
    pub tractor_peak_ay_m_s2: f64,
    /// Peak |lateral acceleration| at the semitrailer's centre of mass, m/s² (NaN solo).
    pub trailer_peak_ay_m_s2: f64,
    /// Rearward amplification: the ratio of the two peaks (NaN solo).
    pub rearward_amplification: f64,
    /// Peak |yaw rate| of the tractor, deg/s.
    pub tractor_peak_yaw_rate_deg_s: f64,
    /// Largest |articulation angle|, deg (NaN solo).
    pub max_articulation_deg: f64,
    /// Largest |steering-wheel angle|, deg.
    pub max_steering_wheel_deg: f64,
    /// Largest |steering-wheel torque|, N m (NaN without a steering gear).
    pub max_steering_torque_n_m: f64,
    /// Peak load transfer ratio of the tractor's tyres.
    pub tractor_peak_ltr: f64,
    /// Peak load transfer ratio of the semitrailer's tyres (NaN solo).
    pub trailer_peak_ltr: f64,
    /// The least vertical load of any tyre element over the run, N (a twin-tyre element's is
    /// the pair's), and its name.
    pub min_tyre_load_n: f64,
    /// The tyre element that carried it.
    pub min_tyre_load_tyre: String,
    /// On an ISO 3888 track: the least clearance of the outline to each gate's cone lines
    /// over the run, m, gate by gate (negative: over a line; NaN: never reached); empty
    /// otherwise.
    pub gate_clearance_m: Vec<f64>,
    /// The least of those, m (NaN without a track).
    pub min_gate_clearance_m: f64,
    /// How many gates the outline crossed a cone line of (0 without a track).
    pub gates_hit: usize,
    /// How many gates the whole outline passed through before the run ended (a gate it never
    /// reached, or was still in at the end, does not count: its clearance is not final).
    pub gates_completed: usize,
}

/// The design-pose centre of mass of the links below `root` (itself included) in `root`'s
/// frame, leaving out the subtrees of `exclude`.
fn unit_cg(model: &Model, root: usize, exclude: &[usize]) -> nalgebra::Point3<f64> {
    let poses = model.design_poses();
    let excluded: Vec<usize> = exclude.iter().flat_map(|&e| model.subtree(e)).collect();
    let (mut m, mut c) = (0.0, nalgebra::Vector3::zeros());
    for l in model.subtree(root) {
        if excluded.contains(&l) {
            continue;
        }
        if let Some(i) = model.links[l].inertial {
            m += i.mass;
            c += i.mass * (poses[l] * i.origin).translation.vector;
        }
    }
    let c = if m > 0.0 { c / m } else { c };
    poses[root].inverse() * nalgebra::Point3::from(c)
}

/// The tyre elements of the model: (name, on the semitrailer, on the left at the design pose).
fn tyres(model: &Model, trailer: Option<usize>) -> Vec<(String, bool, bool)> {
    let poses = model.design_poses();
    let on_trailer = trailer.map(|t| model.subtree(t)).unwrap_or_default();
    model
        .elements
        .iter()
        .filter(|e| matches!(e.kind, crate::model::ElementKind::Tyre(_)))
        .map(|e| {
            let l = e.b.link;
            (
                e.name.clone(),
                on_trailer.contains(&l),
                poses[l].translation.y > 0.0,
            )
        })
        .collect()
}

/// Each unit's (tractor, semitrailer) peak load transfer ratio |ΣF_z,left − ΣF_z,right| / ΣF_z
/// over the record's rows and the least tyre load with its tyre, from the `hdl_load_*_fz_n`
/// columns of `tyres` (name, on the semitrailer, on the left). The first row is left out: the
/// tyres' outputs are zero before their first evaluation.
fn load_transfer(
    rec: &Recorder,
    tyres: &[(String, bool, bool)],
) -> Result<([f64; 2], (f64, String))> {
    let mut fz_col = Vec::with_capacity(tyres.len());
    for (name, _, _) in tyres {
        let n = format!("{PREFIX}_load_{name}_fz_n");
        let i = rec.columns.iter().position(|c| *c == n);
        fz_col.push(i.ok_or_else(|| Error::Input(format!("no column {n}")))?);
    }
    let (mut ltr, mut min_load) = ([0.0f64; 2], (f64::INFINITY, String::new()));
    for row in rec.rows.iter().skip(1) {
        let mut sums = [[0.0f64; 2]; 2];
        for ((name, on_trailer, left), &col) in tyres.iter().zip(&fz_col) {
            let f = row[col];
            sums[usize::from(*on_trailer)][usize::from(*left)] += f;
            if f < min_load.0 {
                min_load = (f, name.clone());
            }
        }
        for (l, [right, left]) in ltr.iter_mut().zip(sums) {
            if right + left > 0.0 {
                *l = l.max((left - right).abs() / (left + right));
            }
        }
    }
    Ok((ltr, min_load))
}

fn point_probe(name: &str, kind: &str, link: &str, p: nalgebra::Point3<f64>) -> ProbeSection {
    let mut pr = probe(name, kind, link);
    pr.point = Some([p.x, p.y, p.z]);
    pr.frame = Some("link".into());
    pr
}

/// Runs the scene (which must have a `[driver]`) and reduces it; `trailer_axle` names the
/// semitrailer's rearmost axle link for the off-tracking.
pub fn lane_change(
    scene: &Scene,
    parts: &VehicleParts,
    trailer_axle: Option<&str>,
    progress: &mut dyn FnMut(f64),
) -> Result<(Recorder, LaneChangeFigures)> {
    let Some(driver) = &scene.spec.driver else {
        return Err(Error::Input(format!(
            "{}: a lane change needs the scene's [driver] section (its path and steering law)",
            scene.file
        )));
    };
    let path = scene.path(&driver.path)?;
    let track = scene.cone_track()?;
    let mut sc = scene.clone();
    add_probes(&mut sc, parts);
    let m = &sc.model;
    let body = m
        .link_index(&parts.body)
        .ok_or_else(|| Error::Input(format!("no link {}", parts.body)))?;
    let trailer = parts.semitrailer.as_ref().and_then(|s| m.link_index(s));
    let tractor_cg = unit_cg(m, body, &trailer.into_iter().collect::<Vec<_>>());
    let mut probes = vec![
        point_probe(
            &format!("{PREFIX}_tractor_cg"),
            "acceleration",
            &parts.body,
            tractor_cg,
        ),
        {
            let mut p = point_probe(
                &format!("{PREFIX}_front"),
                "position",
                &parts.body,
                nalgebra::Point3::origin(),
            );
            p.frame = None;
            p
        },
    ];
    probes[0].axes = Some("y".into());
    if let (Some(t), Some(st)) = (trailer, &parts.semitrailer) {
        let mut p = point_probe(
            &format!("{PREFIX}_trailer_cg"),
            "acceleration",
            st,
            unit_cg(m, t, &[]),
        );
        p.axes = Some("y".into());
        probes.push(p);
        if let Some(a) = trailer_axle {
            if m.link_index(a).is_none() {
                return Err(Error::Input(format!("no link {a} (--trailer-axle)")));
            }
            let mut p = point_probe(
                &format!("{PREFIX}_trailer_axle"),
                "position",
                a,
                nalgebra::Point3::origin(),
            );
            p.frame = None;
            probes.push(p);
        }
    }
    let tyres = tyres(m, trailer);
    for (name, _, _) in &tyres {
        let mut p = probe(&format!("{PREFIX}_load_{name}"), "element", &parts.body);
        p.link = None;
        p.element = Some(name.clone());
        probes.push(p);
    }
    // the clearance needs an outline: a model of mesh visuals only gets the other figures
    let outline = !crate::sim::cone_track::outline_points(m).0.is_empty();
    let track = track.filter(|_| {
        if !outline {
            eprintln!(
                "note: {}: the model has no box, cylinder, capsule or sphere visuals: no clearance \
                 to the cones",
                scene.file
            );
        }
        outline
    });
    if track.is_some() {
        let mut p = probe(&format!("{PREFIX}_cones"), "gate_clearance", &parts.body);
        p.link = None;
        probes.push(p);
    }
    sc.spec.probes.extend(probes);
    let rec = sc.run(progress)?;
    let c = |n: &str| column(&rec, &format!("{PREFIX}_{n}"));
    let amax = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (fx, fy) = (c("front_x_m")?, c("front_y_m")?);
    let err = |x: &[f64], y: &[f64]| {
        x.iter()
            .zip(y)
            .fold(0.0f64, |m, (xi, yi)| m.max((yi - path.y(*xi)).abs()))
    };
    let u = c("speed_x_m_s")?;
    let ay_t = amax(&c("tractor_cg_y_m_s2")?);
    let (ay_s, art, trailer_err) = match trailer {
        Some(_) => (
            amax(&c("trailer_cg_y_m_s2")?),
            amax(&c("semitrailer_yaw_rad")?).to_degrees(),
            match trailer_axle {
                Some(_) => err(&c("trailer_axle_x_m")?, &c("trailer_axle_y_m")?),
                None => f64::NAN,
            },
        ),
        None => (f64::NAN, f64::NAN, f64::NAN),
    };
    let torque = match parts.steering_gear {
        Some(_) => amax(&c("gear_torque_n_m")?),
        None => f64::NAN,
    };
    let (ltr, min_load) = load_transfer(&rec, &tyres)?;
    let (mut gate_clearance_m, mut gates_completed) = (Vec::new(), 0);
    if let Some(t) = &track {
        for k in 1..=t.gates.len() {
            let col = c(&format!("cones_gate_{k}_m"))?;
            let least = col
                .iter()
                .copied()
                .filter(|v| !v.is_nan())
                .fold(f64::NAN, f64::min);
            // entered (a value) and left (no point in it at the end)
            if !least.is_nan() && col.last().is_some_and(|v| v.is_nan()) {
                gates_completed += 1;
            }
            gate_clearance_m.push(least);
        }
    }
    let min_gate_clearance_m = gate_clearance_m.iter().copied().fold(f64::NAN, f64::min);
    let gates_hit = gate_clearance_m.iter().filter(|v| **v < 0.0).count();
    let fig = LaneChangeFigures {
        speed_m_s: u.iter().sum::<f64>() / u.len().max(1) as f64,
        max_path_error_m: err(&fx, &fy),
        max_trailer_path_error_m: trailer_err,
        tractor_peak_ay_m_s2: ay_t,
        trailer_peak_ay_m_s2: ay_s,
        rearward_amplification: ay_s / ay_t,
        tractor_peak_yaw_rate_deg_s: amax(&c("yaw_z_rad_s")?).to_degrees(),
        max_articulation_deg: art,
        max_steering_wheel_deg: amax(&c("steering_wheel_rad")?).to_degrees(),
        max_steering_torque_n_m: torque,
        tractor_peak_ltr: ltr[0],
        trailer_peak_ltr: if trailer.is_some() { ltr[1] } else { f64::NAN },
        min_tyre_load_n: min_load.0,
        min_tyre_load_tyre: min_load.1,
        gate_clearance_m,
        min_gate_clearance_m,
        gates_hit,
        gates_completed,
    };
    Ok((rec, fig))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The load transfer ratio by hand: a tractor with 30 / 20 kN on its left / right tyres
    /// (two a side) and a semitrailer with 10 / 40 kN (LTR 0.2 and 0.6), then a row with the
    /// tractor's left front tyre lifted, 15 / 35 kN (0.4), and the semitrailer level (0): the
    /// peaks 0.4 and 0.6, the least load 0 on the lifted tyre; the all-zero first row (before
    /// any step) is left out.
    #[test]
    fn load_transfer_ratio_by_hand() {
        let tyres: Vec<(String, bool, bool)> = [
            ("fl", false, true),
            ("fr", false, false),
            ("rl", false, true),
            ("rr", false, false),
            ("tl", true, true),
            ("tr", true, false),
        ]
        .iter()
        .map(|(n, t, l)| (n.to_string(), *t, *l))
        .collect();
        let mut columns = vec!["t_s".to_string()];
        columns.extend(
            tyres
                .iter()
                .map(|(n, _, _)| format!("{PREFIX}_load_{n}_fz_n")),
        );
        let rec = Recorder {
            columns,
            rows: vec![
                vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                vec![0.01, 15e3, 10e3, 15e3, 10e3, 10e3, 40e3],
                vec![0.02, 0.0, 25e3, 15e3, 10e3, 25e3, 25e3],
            ],
        };
        let (ltr, (least, tyre)) = load_transfer(&rec, &tyres).unwrap();
        assert!((ltr[0] - 0.4).abs() < 1e-15, "{ltr:?}");
        assert!((ltr[1] - 0.6).abs() < 1e-15, "{ltr:?}");
        assert_eq!((least, tyre.as_str()), (0.0, "fl"));
    }
}
