//! The roll-plane model of the front axle derived from the multibody tractor-semitrailer
//! (urdf/tractor_semitrailer.urdf.xacro, `front_suspension:=rigid` or `ifs`), so that its
//! numbers exist once. Every figure is taken at the design pose:
//!
//! - **Front sprung mass** `m_chassis`: the front axle's static load by the lever rule — the
//!   tractor's sprung bodies (the frame and everything on it that is not an axle or the
//!   semitrailer) and the kingpin load (the semitrailer's sprung mass by the lever rule between
//!   the kingpin and the mean x of its `trailer_axle_N`) between the front wheels' and the
//!   drive wheels' x — less the front unsprung mass.
//! - **Roll inertia** `i_chassis`: the tractor's sprung bodies' moment of inertia about the
//!   longitudinal axis through their combined centre of mass, in proportion to mass
//!   (`m_chassis` / the tractor's sprung mass): the front share of the sprung body.
//! - **Driver position** `y_driver`: the `driver_seat` frame's y.
//! - **Track and tyres**: the two foremost tyre elements' wheel centres and the .tir vertical
//!   stiffness.
//! - **Rigid axle**: the `front_axle` link's subtree (axle, knuckles, wheels, tie rod) for the
//!   mass and roll inertia; the `front_leaf_*` leaf rate (mean of loading and unloading) and
//!   their y for the spring track; the `front_shock_*` y for the damper track; the roll rate of
//!   the `front_anti_roll_bar` bushing.
//! - **IFS**: the wheel mass = the knuckle and wheel and half of each arm and tie rod; the wheel
//!   rate from the compliance rig ([`crate::kinematics::compliance`]: the slope of the vertical
//!   wheel-centre force against travel at the design load, the frame held); the anti-roll bar
//!   `front_anti_roll_bar` (a `truckdyn:joint_coupling` on the lower arms): K = k (a − b)² t²,
//!   a and b the derivatives of its twist with respect to the left and right wheel travel
//!   (the kinematic solver, central differences), t half the track — the roll stiffness the
//!   coupling gives at the wheels.

use super::roll::{RollPlane, RollVariant};
use crate::error::{Error, Result};
use crate::kinematics::characteristics::Axle;
use crate::kinematics::compliance::{sweep_on, ComplianceKind, ComplianceRig};
use crate::kinematics::solver::Solver;
use crate::model::{ElementKind, Model, Pose};
use nalgebra::{Matrix3, Vector3};

const G: f64 = 9.81;

struct Body {
    m: f64,
    c: Vector3<f64>,
    /// Inertia about the own centre of mass, world axes.
    i: Matrix3<f64>,
}

fn combine(parts: &[Body]) -> Body {
    let m: f64 = parts.iter().map(|p| p.m).sum();
    if m <= 0.0 {
        return Body {
            m: 0.0,
            c: Vector3::zeros(),
            i: Matrix3::zeros(),
        };
    }
    let c = parts.iter().map(|p| p.c * p.m).sum::<Vector3<f64>>() / m;
    let mut i = Matrix3::zeros();
    for p in parts {
        let r = p.c - c;
        i += p.i + p.m * (Matrix3::identity() * r.norm_squared() - r * r.transpose());
    }
    Body { m, c, i }
}

struct Vehicle<'m> {
    m: &'m Model,
    poses: Vec<Pose>,
}

impl Vehicle<'_> {
    fn link(&self, name: &str) -> Result<usize> {
        super::derive::vehicle_link(self.m, name, "the roll-plane model")
    }

    fn body(&self, l: usize) -> Body {
        match self.m.links[l].inertial {
            Some(i) => {
                let p = self.poses[l] * i.origin;
                let r = p.rotation.to_rotation_matrix();
                Body {
                    m: i.mass,
                    c: p.translation.vector,
                    i: r.matrix() * i.inertia * r.matrix().transpose(),
                }
            }
            None => Body {
                m: 0.0,
                c: self.poses[l].translation.vector,
                i: Matrix3::zeros(),
            },
        }
    }

    fn bodies(&self, links: &[usize]) -> Body {
        combine(&links.iter().map(|&l| self.body(l)).collect::<Vec<_>>())
    }

    fn subtree(&self, root: usize) -> Vec<usize> {
        self.m.subtree(root)
    }

    fn element(&self, name: &str) -> Option<&crate::model::ElementSpec> {
        self.m.elements.iter().find(|e| e.name == name)
    }

    fn point_a(&self, e: &crate::model::ElementSpec) -> Vector3<f64> {
        (self.poses[e.a.link] * e.a.pose).translation.vector
    }

    /// (wheel link, world wheel-centre position, vertical stiffness) of every tyre element.
    fn tyres(&self) -> Vec<(usize, Vector3<f64>, f64)> {
        self.m
            .elements
            .iter()
            .filter_map(|e| match &e.kind {
                ElementKind::Tyre(t) => {
                    let n = if t.twin_spacing_m > 0.0 { 2.0 } else { 1.0 };
                    Some((
                        e.b.link,
                        self.poses[e.b.link].translation.vector,
                        n * t.params.vertical_stiffness(),
                    ))
                }
                _ => None,
            })
            .collect()
    }
}

fn missing(m: &Model, what: &str) -> Error {
    Error::Input(format!("{}: the roll-plane model needs {what}", m.source))
}

impl RollPlane {
    /// The roll-plane model of the shipped tractor-semitrailer ([`super::half::VEHICLE`], found
    /// from the working directory or this crate's source folder) with the front suspension of
    /// `variant`: [`RollPlane::from_vehicle`].
    pub fn shipped(variant: RollVariant) -> Result<RollPlane> {
        let path = super::shipped_file(super::half::VEHICLE, "the roll-plane model")?;
        Self::from_file(&path, variant)
    }

    /// The roll-plane model of a tractor-semitrailer model file, loaded with
    /// `front_suspension:=rigid` or `ifs` after `variant`.
    pub fn from_file(path: &std::path::Path, variant: RollVariant) -> Result<RollPlane> {
        let model = crate::model::load(
            path,
            &crate::model::LoadOptions {
                args: vec![crate::model::Arg {
                    name: "front_suspension".into(),
                    value: match variant {
                        RollVariant::RigidAxle => "rigid",
                        RollVariant::Ifs => "ifs",
                    }
                    .into(),
                }],
                ..Default::default()
            },
        )?;
        Self::from_vehicle(&model, variant)
    }

    /// The roll-plane model of the multibody tractor-semitrailer `model` (loaded with the
    /// `front_suspension` of `variant`; see the module documentation).
    pub fn from_vehicle(model: &Model, variant: RollVariant) -> Result<RollPlane> {
        let v = Vehicle {
            m: model,
            poses: model.design_poses(),
        };
        // The front wheels: the two foremost tyres.
        let mut tyres = v.tyres();
        tyres.sort_by(|a, b| b.1.x.total_cmp(&a.1.x));
        if tyres.len() < 4 {
            return Err(missing(model, "front and rear tyre elements"));
        }
        let (front, rest) = tyres.split_at(2);
        let (left, right) = if front[0].1.y > front[1].1.y {
            (&front[0], &front[1])
        } else {
            (&front[1], &front[0])
        };
        let track = left.1.y - right.1.y;
        let x_front = 0.5 * (left.1.x + right.1.x);
        // The drive axle: the next tyres behind the front ones on the tractor (the `drive_axle`
        // link's wheels).
        let drive = v.subtree(v.link("drive_axle")?);
        let x_drive = {
            let xs: Vec<f64> = rest
                .iter()
                .filter(|t| drive.contains(&t.0))
                .map(|t| t.1.x)
                .collect();
            if xs.is_empty() {
                return Err(missing(model, "tyres on the `drive_axle` link's wheels"));
            }
            xs.iter().sum::<f64>() / xs.len() as f64
        };
        // Bodies of their own: the axles (with what hangs on them) and the semitrailer.
        let frame = v.link("frame")?;
        let front_unsprung: Vec<usize> = match variant {
            RollVariant::RigidAxle => v.subtree(v.link("front_axle").map_err(|_| {
                missing(
                    model,
                    "the rigid front axle's `front_axle` link (load with --arg front_suspension=rigid)",
                )
            })?),
            RollVariant::Ifs => Vec::new(),
        };
        let trailer = model.link_index("semitrailer");
        let mut own = drive.clone();
        own.extend(&front_unsprung);
        if let Some(t) = trailer {
            own.extend(v.subtree(t));
        }
        // IFS: knuckle + wheel per side, and half of each arm and tie rod; the arms' other
        // halves ride with the frame (in the statics, not in the roll inertia).
        let mut ifs_wheel = [0.0; 2];
        let mut half_arms = Vec::new();
        if variant == RollVariant::Ifs {
            for (k, side) in ["left", "right"].iter().enumerate() {
                for (name, share) in [
                    (format!("knuckle_{side}"), 1.0),
                    (format!("wheel_{side}"), 1.0),
                    (format!("lower_arm_{side}"), 0.5),
                    (format!("upper_arm_{side}"), 0.5),
                    (format!("tie_rod_{side}"), 0.5),
                ] {
                    let l = v.link(&name).map_err(|_| {
                        missing(
                            model,
                            &format!(
                                "the IFS link `{name}` (load with --arg front_suspension=ifs)"
                            ),
                        )
                    })?;
                    let b = v.body(l);
                    ifs_wheel[k] += share * b.m;
                    if share < 1.0 {
                        half_arms.push(((1.0 - share) * b.m, b.c.x));
                    }
                    own.push(l);
                }
            }
        }
        let sprung_links: Vec<usize> = v
            .subtree(frame)
            .into_iter()
            .filter(|l| !own.contains(l))
            .collect();
        let sprung = v.bodies(&sprung_links);
        // The kingpin load (N) and where it acts.
        let mut kingpin = (0.0, 0.0);
        if let Some(t) = trailer {
            let (mut xs, mut axle_links) = (Vec::new(), Vec::new());
            for n in 1.. {
                let Some(l) = model.link_index(&format!("trailer_axle_{n}")) else {
                    break;
                };
                xs.push(v.poses[l].translation.x);
                axle_links.extend(v.subtree(l));
            }
            if xs.is_empty() {
                return Err(missing(model, "the semitrailer's `trailer_axle_N` links"));
            }
            let x_axles = xs.iter().sum::<f64>() / xs.len() as f64;
            let body: Vec<usize> = v
                .subtree(t)
                .into_iter()
                .filter(|l| !axle_links.contains(l))
                .collect();
            let tb = v.bodies(&body);
            let x_kp = v.poses[t].translation.x;
            kingpin = (tb.m * G * (x_axles - tb.c.x) / (x_axles - x_kp), x_kp);
        }
        // The front sprung mass: what the front springs carry at the design pose (the rigid
        // axle's and the IFS wheels' own weight goes straight to the tyres).
        let wb = x_front - x_drive;
        let front_load = sprung.m * G * (sprung.c.x - x_drive) / wb
            + half_arms
                .iter()
                .map(|(m, x)| m * G * (x - x_drive) / wb)
                .sum::<f64>()
            + kingpin.0 * (kingpin.1 - x_drive) / wb;
        let m_chassis = front_load / G;
        let i_chassis = sprung.i[(0, 0)] * m_chassis / sprung.m;
        let seat = model
            .frames
            .iter()
            .find(|f| f.name == "driver_seat")
            .ok_or_else(|| missing(model, "a `driver_seat` frame"))?;
        let y_driver = (v.poses[seat.link] * seat.pose).translation.y;
        let kt = 0.5 * (left.2 + right.2);
        let mut p = RollPlane {
            m_chassis,
            i_chassis,
            y_driver,
            track,
            kt,
            ..RollPlane::default()
        };
        match variant {
            RollVariant::RigidAxle => {
                let leaf = |side: &str| -> Result<(f64, f64)> {
                    let e = v.element(&format!("front_leaf_{side}")).ok_or_else(|| {
                        missing(model, "the `front_leaf_left/right` leaf springs")
                    })?;
                    match &e.kind {
                        ElementKind::LeafSpring(s) => {
                            Ok((0.5 * (s.loading.0 + s.unloading.0), v.point_a(e).y))
                        }
                        _ => Err(missing(model, "`front_leaf_*` to be leaf springs")),
                    }
                };
                let (kl, yl) = leaf("left")?;
                let (kr, yr) = leaf("right")?;
                let shock_y = |side: &str| -> Result<f64> {
                    v.element(&format!("front_shock_{side}"))
                        .map(|e| v.point_a(e).y)
                        .ok_or_else(|| missing(model, "the `front_shock_left/right` dampers"))
                };
                let axle = v.bodies(&front_unsprung);
                p.k_spring = 0.5 * (kl + kr);
                p.axle = (
                    axle.m,
                    axle.i[(0, 0)],
                    yl - yr,
                    shock_y("left")? - shock_y("right")?,
                );
                p.k_arb = match v.element("front_anti_roll_bar").map(|e| &e.kind) {
                    Some(ElementKind::Bushing { stiffness, .. }) => stiffness[3],
                    _ => 0.0,
                };
            }
            RollVariant::Ifs => {
                let axle = Axle::new(
                    model,
                    &model.links[left.0].name,
                    &model.links[right.0].name,
                    "rack",
                )?;
                let rig = ComplianceRig::new(model, &axle)?;
                let f0 = 0.5 * (rig.design_load[0] + rig.design_load[1]);
                let t = sweep_on(
                    model,
                    &axle,
                    &rig,
                    ComplianceKind::Bump,
                    &[f0 - 500.0, f0 + 500.0],
                )?;
                let rate = |c: &str| t.gradient(c).map(|g| 1.0 / g);
                p.k_spring = match (rate("travel_left_m"), rate("travel_right_m")) {
                    (Some(a), Some(b)) if (a + b).is_finite() => 0.5 * (a + b),
                    _ => return Err(missing(model, "a finite IFS wheel rate")),
                };
                p.m_wheel = 0.5 * (ifs_wheel[0] + ifs_wheel[1]);
                p.k_arb = match v.element("front_anti_roll_bar").map(|e| &e.kind) {
                    Some(ElementKind::JointCoupling {
                        input,
                        output,
                        ratio,
                        stiffness,
                        ..
                    }) => {
                        let twist = |dz: [f64; 2]| -> Result<f64> {
                            let mut s = Solver::new(model);
                            s.solve(&axle.targets(dz, 0.0)).map_err(|e| {
                                Error::Computation(format!(
                                    "{}: anti-roll bar twist: {e}",
                                    model.source
                                ))
                            })?;
                            let q = |j: usize| s.coordinate(j).unwrap_or(0.0);
                            Ok(q(*input) - q(*output) / ratio)
                        };
                        let h = 1e-4;
                        let a = (twist([h, 0.0])? - twist([-h, 0.0])?) / (2.0 * h);
                        let b = (twist([0.0, h])? - twist([0.0, -h])?) / (2.0 * h);
                        stiffness * (a - b).powi(2) * (0.5 * track).powi(2)
                    }
                    _ => 0.0,
                };
            }
        }
        Ok(p)
    }
}
