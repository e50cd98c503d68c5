//! A kinematic test rig for interactive use (the viewer's sliders): wheel travel, chassis roll
//! and rack displacement drive one wheel (a corner model) or two (an axle) through the exact
//! loop-closure solver; toe, camber and track change are read back.
//!
//! Conventions as in [`super::sweep`]: travel positive in jounce; roll positive right-hand about
//! +x (left side up), so the left wheel rebounds and the right one jounces by (T/2) tan φ, T the
//! design wheel-centre track (twice the lateral offset for a single corner).

use super::characteristics::{contact_point, rack_joint, toe_camber, wheel_link, wheel_radius};
use super::solver::{Solver, Target};
use crate::error::{Error, Result};
use crate::model::{Model, Pose};

/// One wheel of the rig.
#[derive(Debug, Clone)]
pub struct RigWheel {
    /// Wheel link.
    pub link: usize,
    /// +1 left (y > 0), −1 right.
    pub side: f64,
    /// Wheel radius, m.
    pub radius: f64,
    /// Design wheel-centre height, m.
    pub design_z: f64,
    /// Design contact-point y, m.
    pub design_contact_y: f64,
}

/// Slider values.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sliders {
    /// Wheel travel, m (jounce positive).
    pub travel_m: f64,
    /// Chassis roll, deg (left side up positive).
    pub roll_deg: f64,
    /// Rack displacement, m.
    pub rack_m: f64,
}

/// What the rig reads back.
#[derive(Debug, Clone, PartialEq)]
pub struct Readout {
    /// Toe per wheel (rig order), deg, toe-in positive.
    pub toe_deg: Vec<f64>,
    /// Camber per wheel, deg, top outboard positive.
    pub camber_deg: Vec<f64>,
    /// Track change of the contact points, m: Δ(y_left − y_right) for an axle, twice the
    /// outward shift for a single corner.
    pub track_change_m: f64,
}

/// The rig.
#[derive(Debug, Clone)]
pub struct Rig {
    /// The wheels (one or two).
    pub wheels: Vec<RigWheel>,
    /// The rack joint, when the model has one.
    pub rack: Option<usize>,
    /// Design wheel-centre track, m.
    pub track: f64,
    /// Floating joints above the wheels (the chassis), held.
    pub chassis: Vec<usize>,
}

impl Rig {
    /// A rig on the named wheel links (one or two) and optional rack joint.
    pub fn new(model: &Model, wheels: &[&str], rack: Option<&str>) -> Result<Rig> {
        if wheels.is_empty() || wheels.len() > 2 {
            return Err(Error::Input(format!(
                "{}: a kinematic rig needs one or two wheels, got {}",
                model.source,
                wheels.len()
            )));
        }
        let poses = model.design_poses();
        let mut out = Vec::new();
        for name in wheels {
            let link = wheel_link(model, name)?;
            let radius = wheel_radius(model, link)?;
            let p = &poses[link];
            let side = if p.translation.y >= 0.0 { 1.0 } else { -1.0 };
            out.push(RigWheel {
                link,
                side,
                radius,
                design_z: p.translation.z,
                design_contact_y: contact_point(p, radius).y,
            });
        }
        let rack = rack.map(|r| rack_joint(model, r)).transpose()?;
        let track = match out.as_slice() {
            [a, b] => (poses[a.link].translation.y - poses[b.link].translation.y).abs(),
            [a] => 2.0 * poses[a.link].translation.y.abs(),
            _ => 0.0,
        };
        let links: Vec<usize> = out.iter().map(|w| w.link).collect();
        Ok(Rig {
            wheels: out,
            rack,
            track,
            chassis: super::characteristics::chassis_joints(model, &links),
        })
    }

    /// The usual wheel link names `wheel_left`, `wheel_right` that exist in `model`.
    pub fn default_wheels(model: &Model) -> Vec<&'static str> {
        ["wheel_left", "wheel_right"]
            .into_iter()
            .filter(|w| model.link_index(w).is_some())
            .collect()
    }

    /// The rig of a model by the usual names: wheels `wheel_left`/`wheel_right` (those that
    /// exist) and the joint `rack` if present; `None` when the model has no such wheel.
    pub fn find(model: &Model) -> Option<Rig> {
        let wheels = Rig::default_wheels(model);
        if wheels.is_empty() {
            return None;
        }
        let rack = model.joint_index("rack").map(|_| "rack");
        Rig::new(model, &wheels, rack).ok()
    }

    /// The solver targets for slider values.
    pub fn targets(&self, s: &Sliders) -> Vec<Target> {
        let d = 0.5 * self.track * s.roll_deg.to_radians().tan();
        let mut t: Vec<Target> = self
            .wheels
            .iter()
            .map(|w| Target::LinkZ {
                link: w.link,
                z: w.design_z + s.travel_m - w.side * d,
            })
            .collect();
        if let Some(j) = self.rack {
            t.push(Target::Joint {
                joint: j,
                q: s.rack_m,
            });
        }
        t.extend(self.chassis.iter().map(|&joint| Target::Hold { joint }));
        t
    }

    /// Toe, camber and track change at link poses `poses`.
    pub fn readout(&self, poses: &[Pose]) -> Readout {
        let mut r = Readout {
            toe_deg: Vec::new(),
            camber_deg: Vec::new(),
            track_change_m: 0.0,
        };
        for w in &self.wheels {
            let p = &poses[w.link];
            let (toe, camber) = toe_camber(p, w.side);
            r.toe_deg.push(toe);
            r.camber_deg.push(camber);
            r.track_change_m += w.side * (contact_point(p, w.radius).y - w.design_contact_y);
        }
        if self.wheels.len() == 1 {
            r.track_change_m *= 2.0;
        }
        r
    }

    /// Solves the linkage for the slider values and reads back.
    pub fn solve(&self, solver: &mut Solver, s: &Sliders) -> Result<Readout> {
        if ![s.travel_m, s.roll_deg, s.rack_m]
            .iter()
            .all(|v| v.is_finite())
        {
            return Err(Error::Input(format!("slider values must be finite: {s:?}")));
        }
        solver.solve(&self.targets(s)).map_err(|e| {
            Error::Computation(format!(
                "{}: travel {} m, roll {}°, rack {} m: {e}",
                solver.model().source,
                s.travel_m,
                s.roll_deg,
                s.rack_m
            ))
        })?;
        Ok(self.readout(&solver.poses()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::characteristics::Axle;
    use crate::kinematics::sweep::{sweep, SweepKind};

    fn load(file: &str) -> Model {
        crate::model::load(std::path::Path::new(file), &Default::default()).unwrap()
    }

    #[test]
    fn rig_reads_what_the_bump_and_roll_sweeps_compute() {
        // The IFS axle: the rig's toe, camber and track change at a slider position equal the
        // sweep tables' rows. Both use the same solver and characteristics, so this checks the
        // rig's slider-to-target mapping, not the solver; the solved pose itself is checked
        // against the equations directly (closure gaps, travel target) and the toe against the
        // wheel's spin axis read off the pose here.
        let m = load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/urdf/ifs_front_axle.urdf.xacro"
        ));
        let rig = Rig::find(&m).unwrap();
        assert_eq!(rig.wheels.len(), 2);
        let axle = Axle::new(&m, "wheel_left", "wheel_right", "rack").unwrap();
        let mut solver = Solver::new(&m);
        for (kind, v, sl) in [
            (
                SweepKind::Bump,
                0.06,
                Sliders {
                    travel_m: 0.06,
                    ..Default::default()
                },
            ),
            (
                SweepKind::Roll,
                2.5,
                Sliders {
                    roll_deg: 2.5,
                    ..Default::default()
                },
            ),
        ] {
            let table = sweep(&m, &axle, kind, &[v], 3.8).unwrap();
            let col = |c: &str| table.column(c).unwrap()[0];
            let r = rig.solve(&mut solver, &sl).unwrap();
            assert!((r.toe_deg[0] - col("toe_left_deg")).abs() < 1e-9);
            let poses = solver.poses();
            for c in &m.closures {
                let gap = (poses[c.body_a] * c.p_a - poses[c.body_b] * c.p_b).norm();
                assert!(
                    gap < 1e-10,
                    "{kind:?}: closure {} open by {gap:e} m",
                    c.name
                );
            }
            if kind == SweepKind::Bump {
                let w = &rig.wheels[0];
                assert!((poses[w.link].translation.z - (w.design_z + v)).abs() < 1e-10);
            }
            // Toe-in of the left wheel from its spin axis a (the wheel frame's y): the heading
            // a × z turned towards −y is toe-in.
            let a = poses[rig.wheels[0].link].rotation * nalgebra::Vector3::y();
            let h = a.cross(&nalgebra::Vector3::z());
            let toe_in_left = (-h.y).atan2(h.x).to_degrees();
            assert!(
                (toe_in_left - r.toe_deg[0]).abs() < 1e-9,
                "{kind:?}: {toe_in_left} vs {}",
                r.toe_deg[0]
            );
            assert!((r.toe_deg[1] - col("toe_right_deg")).abs() < 1e-9);
            assert!((r.camber_deg[0] - col("camber_left_deg")).abs() < 1e-9);
            assert!(
                (r.track_change_m - col("track_change_m")).abs() < 1e-12,
                "{kind:?}: {} vs {}",
                r.track_change_m,
                col("track_change_m")
            );
        }
    }

    #[test]
    fn a_single_corner_gets_travel_and_rack_sliders() {
        let m = load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/urdf/double_wishbone_corner.urdf.xacro"
        ));
        let rig = Rig::find(&m).unwrap();
        assert_eq!(rig.wheels.len(), 1);
        assert!(rig.rack.is_some());
        let mut solver = Solver::new(&m);
        let r0 = rig.solve(&mut solver, &Sliders::default()).unwrap();
        assert!(r0.track_change_m.abs() < 1e-12 && r0.toe_deg[0].is_finite());
        let up = rig
            .solve(
                &mut solver,
                &Sliders {
                    travel_m: 0.05,
                    ..Default::default()
                },
            )
            .unwrap();
        let poses = solver.poses();
        let w = &rig.wheels[0];
        assert!((poses[w.link].translation.z - (w.design_z + 0.05)).abs() < 1e-9);
        assert!(up.camber_deg[0] != r0.camber_deg[0]);
        // The rack steers the wheel: toe changes, the wheel centre stays at its height.
        let steered = rig
            .solve(
                &mut solver,
                &Sliders {
                    rack_m: 0.02,
                    ..Default::default()
                },
            )
            .unwrap();
        assert!(
            (steered.toe_deg[0] - r0.toe_deg[0]).abs() > 0.5,
            "{steered:?}"
        );
        assert!((solver.poses()[w.link].translation.z - w.design_z).abs() < 1e-9);
        assert!(rig
            .solve(
                &mut solver,
                &Sliders {
                    travel_m: f64::NAN,
                    ..Default::default()
                }
            )
            .is_err());
    }
}
