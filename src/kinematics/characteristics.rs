//! Suspension characteristics of an axle (two wheels and a rack) at a solved configuration,
//! in the chassis (root) frame, ISO 8855 axes, angles in degrees.
//!
//! - Wheel frames: origin at the wheel centre, y axis the spin axis (either sense).
//! - Steer angle δ: heading of the wheel (spin axis × z, forward) from +x, positive to the left.
//!   Toe (toe-in positive): left −δ_L, right +δ_R; total toe = sum.
//! - Camber: tilt of the wheel plane from vertical, positive with the top leaning outboard.
//! - Steering axis: the instantaneous screw axis of the wheel carrier (the wheel's parent link)
//!   when the rack moves with every other one-DoF joint held (ball and universal joints free):
//!   for a double wishbone, exactly the line through the ball joints. Caster: its rearward tilt
//!   (x–z plane), KPI: its inward tilt (y–z plane). Scrub radius: lateral distance from the
//!   axis's intersection with the ground plane (the contact point's height) to the contact point,
//!   positive when the contact point is outboard.
//! - Contact point: the lowest point of the wheel circle (radius from the collision cylinder).
//! - Roll centre: intersection, in the front view, of the lines through each contact point
//!   perpendicular to its velocity under symmetric bump (through the wheel's instantaneous
//!   centre).

use super::solver::{Solver, Target};
use crate::error::{Error, Result};
use crate::model::{Geometry, JointKind, Model, Pose};
use nalgebra::Vector3;

/// The axle a sweep works on.
#[derive(Debug, Clone)]
pub struct Axle {
    /// Wheel links (left, right).
    pub wheels: [usize; 2],
    /// Wheel radii from the collision cylinders, m.
    pub radius: [f64; 2],
    /// Wheel carriers (the wheels' parent links).
    pub carriers: [usize; 2],
    /// The rack joint.
    pub rack: usize,
    /// Design wheel-centre heights, m.
    pub design_z: [f64; 2],
    /// Design wheel-centre track, m.
    pub track: f64,
    /// One-DoF joints held when the steering axis is measured (all but the rack).
    held: Vec<usize>,
    /// Floating joints above the wheels (a vehicle's chassis on its free joint), held in every
    /// sweep: the wheels move, not the body they hang on.
    pub chassis: Vec<usize>,
}

/// The floating joints on the tree paths from `links` to the root: the free joints of the body
/// (or bodies) a suspension hangs on, which a K&C sweep holds.
pub fn chassis_joints(model: &Model, links: &[usize]) -> Vec<usize> {
    let mut out = Vec::new();
    for &l in links {
        let mut cur = l;
        let mut steps = 0;
        while let Some(j) = model.parent_joint(cur) {
            if model.joints[j].kind == JointKind::Floating && !out.contains(&j) {
                out.push(j);
            }
            cur = model.joints[j].parent;
            steps += 1;
            if steps > model.joints.len() {
                break;
            }
        }
    }
    out
}

/// A wheel's radius from its first <collision> cylinder.
pub fn wheel_radius(model: &Model, link: usize) -> Result<f64> {
    let l = &model.links[link];
    l.collisions
        .iter()
        .find_map(|s| match s.geometry {
            Geometry::Cylinder { radius, .. } => Some(radius),
            _ => None,
        })
        .ok_or_else(|| {
            Error::Input(format!(
                "{}: wheel link \"{}\" has no <collision> cylinder to take the wheel radius from",
                model.source, l.name
            ))
        })
}

/// The wheel link called `name` (`--wheels`).
pub(crate) fn wheel_link(model: &Model, name: &str) -> Result<usize> {
    model.link_index(name).ok_or_else(|| {
        Error::Input(format!(
            "{}: --wheels: no link named \"{name}\"",
            model.source
        ))
    })
}

/// The rack joint called `name` (`--rack`): it must exist and have one degree of freedom.
pub(crate) fn rack_joint(model: &Model, name: &str) -> Result<usize> {
    let j = model.joint_index(name).ok_or_else(|| {
        Error::Input(format!(
            "{}: --rack: no joint named \"{name}\"",
            model.source
        ))
    })?;
    if model.joints[j].kind.dofs() != 1 {
        return Err(Error::Input(format!(
            "{}: --rack: joint \"{name}\" is {}, not a one-DoF joint",
            model.source,
            model.joints[j].kind.as_str()
        )));
    }
    Ok(j)
}

impl Axle {
    /// Finds the wheels and the rack by name.
    pub fn new(model: &Model, left: &str, right: &str, rack: &str) -> Result<Axle> {
        let wheels = [wheel_link(model, left)?, wheel_link(model, right)?];
        let rack_j = rack_joint(model, rack)?;
        let carriers = [0, 1].map(|i| {
            model
                .parent_joint(wheels[i])
                .map(|j| model.joints[j].parent)
        });
        let [Some(cl), Some(cr)] = carriers else {
            return Err(Error::Input(format!(
                "{}: a wheel link has no parent joint",
                model.source
            )));
        };
        let poses = model.design_poses();
        let radius = [
            wheel_radius(model, wheels[0])?,
            wheel_radius(model, wheels[1])?,
        ];
        let held = model
            .joints
            .iter()
            .enumerate()
            .filter(|(j, jt)| {
                *j != rack_j
                    && matches!(
                        jt.kind,
                        JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
                    )
            })
            .map(|(j, _)| j)
            .collect();
        Ok(Axle {
            wheels,
            radius,
            carriers: [cl, cr],
            rack: rack_j,
            design_z: [
                poses[wheels[0]].translation.z,
                poses[wheels[1]].translation.z,
            ],
            track: (poses[wheels[0]].translation.vector - poses[wheels[1]].translation.vector)
                .norm(),
            held,
            chassis: chassis_joints(model, &wheels),
        })
    }

    /// The targets holding the chassis ([`Axle::chassis`]).
    pub fn holds(&self) -> impl Iterator<Item = Target> + '_ {
        self.chassis.iter().map(|&joint| Target::Hold { joint })
    }

    /// Targets: wheel-centre heights (left, right, relative to design) and the rack coordinate,
    /// then the chassis holds.
    pub fn targets(&self, dz: [f64; 2], rack: f64) -> Vec<Target> {
        let mut t = vec![
            Target::LinkZ {
                link: self.wheels[0],
                z: self.design_z[0] + dz[0],
            },
            Target::LinkZ {
                link: self.wheels[1],
                z: self.design_z[1] + dz[1],
            },
            Target::Joint {
                joint: self.rack,
                q: rack,
            },
        ];
        t.extend(self.holds());
        t
    }
}

/// Characteristics at one configuration.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Characteristics {
    /// Steer angles (left, right), deg, positive to the left.
    pub steer: [f64; 2],
    /// Toe (left, right), deg, toe-in positive.
    pub toe: [f64; 2],
    /// Camber (left, right), deg, top outboard positive.
    pub camber: [f64; 2],
    /// Caster (left, right), deg.
    pub caster: [f64; 2],
    /// Kingpin inclination (left, right), deg.
    pub kpi: [f64; 2],
    /// Scrub radius (left, right), m.
    pub scrub: [f64; 2],
    /// Distance between the contact points, m.
    pub contact_distance: f64,
    /// Lateral distance between the contact points (left y − right y), m: the track.
    pub contact_track: f64,
    /// Roll-centre height above the ground (the mean contact-point height), m.
    pub roll_centre_z: f64,
}

fn spin_axis(p: &Pose) -> Vector3<f64> {
    p.rotation * Vector3::y()
}

fn steer_angle(a: &Vector3<f64>) -> f64 {
    let mut h = a.cross(&Vector3::z());
    if h.x < 0.0 {
        h = -h;
    }
    h.y.atan2(h.x)
}

/// Side sign: +1 left (y > 0), −1 right.
fn outboard(a: &Vector3<f64>, side: f64) -> Vector3<f64> {
    if a.y * side >= 0.0 {
        *a
    } else {
        -a
    }
}

/// Toe and camber (deg) of a wheel from its pose; `side` +1 for a left, −1 for a right wheel.
pub fn toe_camber(p: &Pose, side: f64) -> (f64, f64) {
    let a = spin_axis(p);
    let d = steer_angle(&a);
    (
        (-side * d).to_degrees(),
        (-outboard(&a, side).z).asin().to_degrees(),
    )
}

/// The tyre contact point of a wheel of radius `r` at pose `p` (y the spin axis): the lowest point
/// of the wheel's rim circle.
pub fn contact_point(p: &Pose, r: f64) -> Vector3<f64> {
    let a = spin_axis(p);
    let down = (-Vector3::z() + a * a.z).normalize();
    p.translation.vector + down * r
}

/// Evaluates the characteristics at the solver's current (solved) configuration; `dz`, `rack`
/// are the current targets (used for the perturbations that give the steering axis and the
/// roll centre).
pub fn evaluate(solver: &Solver, axle: &Axle, dz: [f64; 2], rack: f64) -> Result<Characteristics> {
    evaluate_with(solver, axle, dz, rack, true)
}

/// [`evaluate`]; with `detail = false` only steer, toe, camber and the contact distance are
/// computed (caster, KPI, scrub and roll centre stay 0), for design studies.
pub fn evaluate_with(
    solver: &Solver,
    axle: &Axle,
    dz: [f64; 2],
    rack: f64,
    detail: bool,
) -> Result<Characteristics> {
    let poses = solver.poses();
    let mut c = Characteristics::default();
    let sides = [1.0, -1.0];
    let mut contacts = [Vector3::zeros(); 2];
    for i in 0..2 {
        let p = &poses[axle.wheels[i]];
        c.steer[i] = steer_angle(&spin_axis(p)).to_degrees();
        (c.toe[i], c.camber[i]) = toe_camber(p, sides[i]);
        contacts[i] = contact_point(p, axle.radius[i]);
    }
    c.contact_distance = (contacts[0] - contacts[1]).norm();
    c.contact_track = contacts[0].y - contacts[1].y;
    if !detail {
        return Ok(c);
    }
    // Steering axes: rack perturbation with the other one-DoF joints held.
    let h = 1e-6;
    let mut s2 = solver.clone();
    let mut held: Vec<Target> = axle
        .held
        .iter()
        .filter_map(|&j| solver.coordinate(j).map(|q| Target::Joint { joint: j, q }))
        .collect();
    held.push(Target::Joint {
        joint: axle.rack,
        q: rack + h,
    });
    held.extend(axle.holds());
    // One linearised step from the solved state: second-order accurate for the 1e-6 change.
    if !s2.linear_step(&held) {
        return Err(Error::Computation("steering axis: singular linkage".into()));
    }
    let poses2 = s2.poses();
    for i in 0..2 {
        let (k1, k2) = (&poses[axle.carriers[i]], &poses2[axle.carriers[i]]);
        let rel = k2.rotation * k1.rotation.inverse();
        let w = rel.scaled_axis() / h;
        let wn = w.norm();
        if wn < 1e-9 {
            return Err(Error::Computation(format!(
                "the rack does not steer wheel carrier \"{}\"",
                solver.model().links[axle.carriers[i]].name
            )));
        }
        let t1 = k1.translation.vector;
        let v_o = (k2.translation.vector - t1) / h - w.cross(&t1);
        let mut u = w / wn;
        if u.z < 0.0 {
            u = -u;
        }
        let p_axis = w.cross(&v_o) / (wn * wn);
        c.caster[i] = (-u.x).atan2(u.z).to_degrees();
        c.kpi[i] = (-sides[i] * u.y).atan2(u.z).to_degrees();
        let s = (contacts[i].z - p_axis.z) / u.z;
        let ground = p_axis + u * s;
        c.scrub[i] = sides[i] * (contacts[i].y - ground.y);
    }
    // Roll centre: contact-point velocities under symmetric bump, rack held.
    let mut s3 = solver.clone();
    if !s3.linear_step(&axle.targets([dz[0] + h, dz[1] + h], rack)) {
        return Err(Error::Computation("roll centre: singular linkage".into()));
    }
    let poses3 = s3.poses();
    let mut lines = [(Vector3::zeros(), Vector3::zeros()); 2];
    for i in 0..2 {
        let v = (contact_point(&poses3[axle.wheels[i]], axle.radius[i]) - contacts[i]) / h;
        lines[i] = (contacts[i], Vector3::new(0.0, v.z, -v.y)); // ⊥ to (v_y, v_z) in y–z
    }
    let ((p1, d1), (p2, d2)) = (lines[0], lines[1]);
    let den = d1.y * d2.z - d1.z * d2.y;
    let z_at_centre = |p: &Vector3<f64>, d: &Vector3<f64>| {
        if d.y.abs() > 1e-12 {
            p.z + (0.0 - p.y) * d.z / d.y
        } else {
            p.z
        }
    };
    c.roll_centre_z = if den.abs() > 1e-12 * (d1.norm() * d2.norm()).max(1e-300) {
        let t = ((p2.y - p1.y) * d2.z - (p2.z - p1.z) * d2.y) / den;
        p1.z + t * d1.z
    } else {
        0.5 * (z_at_centre(&p1, &d1) + z_at_centre(&p2, &d2))
    };
    c.roll_centre_z -= 0.5 * (contacts[0].z + contacts[1].z);
    Ok(c)
}
