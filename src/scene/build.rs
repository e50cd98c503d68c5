//! A checked scene → the Rapier world ([`Simulation`]) and its probes.

use super::{InputSection, Scene};
use crate::elements::tyre::{mf52, vertical};
use crate::error::Result;
use crate::model::ElementKind;
use crate::road::Surface;
use crate::sim::probes::{Probe, ProbeKind};
use crate::sim::Signal;
use crate::sim::{
    Driver, InitialJoint, JointTorque, LinkTorque, Load, RootMotion, Setup, Simulation,
    SolverSettings,
};
use nalgebra::{Point3, Vector3};
use std::sync::Arc;

impl Scene {
    /// The relative motion of a `body_motion` input (see [`InputSection::BodyMotion`]).
    fn root_motion(
        &self,
        file: &std::path::Path,
        prefix: &str,
        from_s: Option<f64>,
        detrend: bool,
    ) -> Result<RootMotion> {
        use nalgebra::{Quaternion, UnitQuaternion};
        let table = crate::table::Table::read(&self.dir.join(file))?;
        let t = table.column("t_s")?;
        let col = |c: &str| table.column(&format!("{prefix}_{c}"));
        let (x, y, z) = (col("x_m")?, col("y_m")?, col("z_m")?);
        let (qw, qx, qy, qz) = (col("qw")?, col("qx")?, col("qy")?, col("qz")?);
        let first = match from_s {
            Some(f) => t.iter().position(|&v| v >= f).ok_or_else(|| {
                crate::Error::Input(format!("{}: no row at or after from_s = {f} s", table.file))
            })?,
            None => 0,
        };
        if t.len() < first + 2 {
            return Err(crate::Error::Input(format!(
                "{}: fewer than two rows from the first one used",
                table.file
            )));
        }
        let pose = |i: usize| -> Result<crate::model::Pose> {
            let q = Quaternion::new(qw[i], qx[i], qy[i], qz[i]);
            let finite = [x[i], y[i], z[i]].iter().all(|v| v.is_finite());
            if !(q.norm() > 0.5 && q.norm() < 2.0 && finite) {
                return Err(crate::Error::Input(format!(
                    "{}: row {} ({} = {} s) is not a pose (quaternion norm {})",
                    table.file,
                    i + 2,
                    "t_s",
                    t[i],
                    q.norm()
                )));
            }
            Ok(crate::model::Pose::from_parts(
                Vector3::new(x[i], y[i], z[i]).into(),
                UnitQuaternion::from_quaternion(q),
            ))
        };
        let last = t.len() - 1;
        let (p0, pn) = (pose(first)?, pose(last)?);
        let (t0, tn) = (t[first], t[last]);
        let drift = if detrend {
            (pn.translation.vector - p0.translation.vector) / (tn - t0)
        } else {
            Vector3::zeros()
        };
        let r0 = p0.rotation.inverse();
        let mut times = Vec::with_capacity(last - first + 1);
        let mut poses = Vec::with_capacity(last - first + 1);
        for (i, &ti) in t.iter().enumerate().skip(first) {
            let p = pose(i)?;
            let tr = ti - t0;
            let d = p.translation.vector - p0.translation.vector - drift * tr;
            times.push(tr);
            poses.push(crate::model::Pose::from_parts(
                (r0 * d).into(),
                r0 * p.rotation,
            ));
        }
        RootMotion::new(times, poses).map_err(|e| e.context(table.file.clone()))
    }

    pub(super) fn joint(&self, key: &str, name: &str) -> Result<usize> {
        self.model
            .joint_index(name)
            .ok_or_else(|| self.err(key, format!("no joint \"{name}\" in {}", self.model.source)))
    }

    pub(super) fn link(&self, key: &str, name: &str) -> Result<usize> {
        self.model
            .link_index(name)
            .ok_or_else(|| self.err(key, format!("no link \"{name}\" in {}", self.model.source)))
    }

    /// The scene's road surface (flat at z = 0 without a `[road]`).
    pub(super) fn road(&self) -> Result<Arc<dyn Surface>> {
        match &self.spec.road {
            Some(r) => r
                .surface(&self.dir)
                .map_err(|e| self.err("road", e.to_string())),
            None => Ok(Arc::new(crate::road::Flat { z: 0.0 })),
        }
    }

    /// An input's signal: CSV data read, the road attached, the values checked.
    pub(super) fn signal(&self, key: &str, s: &Signal, road: &Arc<dyn Surface>) -> Result<Signal> {
        let s = s
            .resolve(&self.dir)
            .map_err(|m| self.err(format!("{key}.signal"), m.to_string()))?
            .attach_road(road);
        s.check()
            .map_err(|m| self.err(format!("{key}.signal"), m.to_string()))?;
        Ok(s)
    }

    /// The effective rolling radius at nominal load of the tyre on the child link of `joint`.
    fn rolling_radius(&self, key: &str, joint: usize) -> Result<f64> {
        let link = self.model.joints[joint].child;
        let tyre = self
            .model
            .elements
            .iter()
            .find_map(|e| match &e.kind {
                ElementKind::Tyre(t) if e.b.link == link => Some(t),
                _ => None,
            })
            .ok_or_else(|| {
                self.err(
                    key,
                    format!(
                        "rolling_speed_m_s: no tyre on link \"{}\"",
                        self.model.links[link].name
                    ),
                )
            })?;
        let p = &tyre.params;
        let rho = vertical::deflection_at(p, p.c.fnomin);
        Ok(mf52::rolling_radius(&p.c, p.vertical_stiffness(), rho, 0.0))
    }

    /// Builds the simulation with its controllers and its probes.
    pub fn build(&self) -> Result<(Simulation, Vec<Probe>)> {
        self.build_with(Some(None))
    }

    /// Builds the simulation and its probes; `controllers`: `None` without the controllers,
    /// `Some(None)` with the scene's, `Some(Some(kind))` with every `[[controllers]]` section
    /// running `kind`.
    pub fn build_with(
        &self,
        controllers: Option<Option<&str>>,
    ) -> Result<(Simulation, Vec<Probe>)> {
        let s = &self.spec.solver;
        let settings = SolverSettings {
            dt: s.dt_s,
            gravity: s.gravity_m_s2,
            iterations: s.iterations,
            substeps: s.substeps,
            joints: s.joints,
            pgs_iterations: s.pgs_iterations,
            stabilization_iterations: s.stabilization_iterations,
            warmstart_joints: s.warmstart_joints,
            impulse_joints: s.impulse_joints.clone(),
            wheels: s.wheels,
            force_evaluation: s.force_evaluation,
            ..SolverSettings::default()
        };
        for (i, n) in s.impulse_joints.iter().enumerate() {
            self.joint(&format!("solver.impulse_joints[{i}]"), n)?;
        }
        let mut initial = Vec::new();
        for (i, ic) in self.spec.initial.iter().enumerate() {
            let key = format!("initial[{i}]");
            let joint = self.joint(&key, &ic.joint)?;
            if !(ic.q.is_finite() && ic.qdot.is_finite()) {
                return Err(self.err(key, "q and qdot must be finite"));
            }
            let qdot = match ic.rolling_speed_m_s {
                None => ic.qdot,
                Some(v) => {
                    if !v.is_finite() || ic.qdot != 0.0 {
                        return Err(
                            self.err(key, "rolling_speed_m_s must be finite and replaces qdot")
                        );
                    }
                    v / self.rolling_radius(&key, joint)?
                }
            };
            initial.push(InitialJoint {
                joint,
                q: ic.q,
                qdot,
            });
        }
        // [vehicle]: every free body at the speed, every tyre's wheel rolling at it.
        let vehicle = self.spec.vehicle.clone();
        let speed = vehicle.as_ref().and_then(|v| v.speed_m_s);
        if let Some(v) = speed {
            if !v.is_finite() {
                return Err(self.err("vehicle.speed_m_s", "must be finite"));
            }
            for e in &self.model.elements {
                if !matches!(e.kind, ElementKind::Tyre(_)) {
                    continue;
                }
                let Some(ji) = self.model.parent_joint(e.b.link) else {
                    continue;
                };
                if self.model.joints[ji].kind.dofs() != 1
                    || initial.iter().any(|i: &InitialJoint| i.joint == ji)
                {
                    continue;
                }
                let key = format!("vehicle (tyre \"{}\")", e.name);
                initial.push(InitialJoint {
                    joint: ji,
                    q: 0.0,
                    qdot: v / self.rolling_radius(&key, ji)?,
                });
            }
        }
        let speed_control = match vehicle.as_ref().and_then(|v| v.speed_control.clone()) {
            None => None,
            Some(sc) => {
                let key = "vehicle.speed_control";
                let target = sc
                    .target_m_s
                    .or(speed)
                    .ok_or_else(|| self.err(key, "needs target_m_s (or vehicle.speed_m_s)"))?;
                let joints = sc
                    .joints
                    .iter()
                    .map(|j| self.joint(key, j))
                    .collect::<Result<Vec<_>>>()?;
                Some(crate::sim::SpeedControl {
                    joints,
                    link: self.link(key, &sc.link)?,
                    target_m_s: target,
                    kp: sc.kp_n_m_s,
                    ki: sc.ki_n_m,
                    max_torque: sc.max_torque_n_m,
                    integral: 0.0,
                    torque: 0.0,
                })
            }
        };
        let driver = self.path_driver()?;
        let road = self.road()?;
        let mut drivers = Vec::new();
        let mut loads = Vec::new();
        let mut torques = Vec::new();
        let mut link_torques = Vec::new();
        let mut servos = Vec::new();
        let mut brakes = Vec::new();
        let mut root_motion = None;
        for (i, inp) in self.spec.inputs.iter().enumerate() {
            let key = format!("inputs[{i}]");
            match inp {
                InputSection::JointMotion { joint, signal } => {
                    let signal = self.signal(&key, signal, &road)?;
                    let j = self.joint(&key, joint)?;
                    let sig = signal.clone();
                    drivers.push(Driver {
                        joint: j,
                        q: Box::new(move |t| sig.value(t)),
                    });
                }
                InputSection::JointTorque { joint, signal } => {
                    let signal = self.signal(&key, signal, &road)?;
                    let j = self.joint(&key, joint)?;
                    torques.push(JointTorque {
                        joint: j,
                        torque: Box::new(move |t| signal.value(t)),
                    });
                }
                InputSection::Force {
                    link,
                    point,
                    direction,
                    signal,
                } => {
                    let signal = self.signal(&key, signal, &road)?;
                    let l = self.link(&key, link)?;
                    let d = Vector3::from(*direction);
                    if !(d.norm() > 1e-12) || !d.iter().all(|x| x.is_finite()) {
                        return Err(
                            self.err(format!("{key}.direction"), "must be a non-zero vector")
                        );
                    }
                    let d = d.normalize();
                    let sig = signal.clone();
                    loads.push(Load {
                        link: l,
                        point: Point3::from(*point),
                        force: Box::new(move |t| d * sig.value(t)),
                    });
                }
                InputSection::Torque { link, axis, signal } => {
                    let signal = self.signal(&key, signal, &road)?;
                    let l = self.link(&key, link)?;
                    let a = Vector3::from(*axis);
                    if !(a.norm() > 1e-12) || !a.iter().all(|x| x.is_finite()) {
                        return Err(self.err(format!("{key}.axis"), "must be a non-zero vector"));
                    }
                    link_torques.push(LinkTorque {
                        link: l,
                        axis: a.normalize(),
                        torque: Box::new(move |t| signal.value(t)),
                    });
                }
                InputSection::JointServo {
                    joint,
                    signal,
                    stiffness,
                    damping,
                } => {
                    let signal = self.signal(&key, signal, &road)?;
                    servos.push(crate::sim::JointServo {
                        joint: self.joint(&key, joint)?,
                        target: Box::new(move |t| signal.value(t)),
                        stiffness: *stiffness,
                        damping: *damping,
                    });
                }
                InputSection::BrakePressure { signal, circuits } => {
                    let signal = self.signal(&key, signal, &road)?;
                    let elements: Vec<usize> = self
                        .model
                        .elements
                        .iter()
                        .enumerate()
                        .filter(|(_, e)| match &e.kind {
                            ElementKind::Brake { circuit, .. } => circuits
                                .as_ref()
                                .is_none_or(|cs| cs.iter().any(|c| c == circuit)),
                            _ => false,
                        })
                        .map(|(i, _)| i)
                        .collect();
                    if elements.is_empty() {
                        return Err(self.err(
                            &key,
                            match circuits {
                                Some(c) => format!(
                                    "no truckdyn:brake of circuit {} in the model",
                                    c.join(", ")
                                ),
                                None => "the model has no truckdyn:brake".to_string(),
                            },
                        ));
                    }
                    brakes.push(crate::sim::BrakeInput {
                        elements,
                        pressure: Box::new(move |t| signal.value(t)),
                    });
                }
                InputSection::BodyMotion {
                    file,
                    prefix,
                    from_s,
                    detrend,
                } => {
                    if root_motion.is_some() {
                        return Err(self.err(&key, "only one body_motion input per scene"));
                    }
                    root_motion = Some(
                        self.root_motion(file, prefix, *from_s, *detrend)
                            .map_err(|e| self.err(&key, e.to_string()))?,
                    );
                }
            }
        }
        // The surface built once for the inputs' road signals and the tyres.
        let environment = crate::elements::Environment { road: road.clone() };
        let sim = Simulation::with_setup(
            self.model.clone(),
            settings,
            Setup {
                drivers,
                loads,
                torques,
                link_torques,
                servos,
                brakes,
                driver,
                root_motion,
                initial,
                environment,
                controllers: match controllers {
                    Some(kind) => self.control_loops(kind)?,
                    None => Vec::new(),
                },
                initial_speed_m_s: speed,
                speed_control,
            },
        )?;
        let mut probes = Vec::new();
        for (i, p) in self.spec.probes.iter().enumerate() {
            let key = format!("probes[{i}]");
            let need = |v: &Option<String>, what: &str| -> Result<String> {
                v.clone()
                    .ok_or_else(|| self.err(&key, format!("type \"{}\" needs `{what}`", p.kind)))
            };
            let point = Point3::from(p.point.unwrap_or([0.0; 3]));
            let kind = match p.kind.as_str() {
                "attitude" => {
                    let link = self.link(&key, &need(&p.link, "link")?)?;
                    let relative_to = match &p.relative_to {
                        Some(n) => Some(self.link(&key, n)?),
                        None => None,
                    };
                    ProbeKind::Attitude { link, relative_to }
                }
                "angular_velocity" => ProbeKind::AngularVelocity {
                    link: self.link(&key, &need(&p.link, "link")?)?,
                },
                "position" | "velocity" | "acceleration" | "pose" => {
                    let link = self.link(&key, &need(&p.link, "link")?)?;
                    match p.kind.as_str() {
                        "position" => ProbeKind::Position { link, point },
                        "velocity" => ProbeKind::Velocity { link, point },
                        "pose" => ProbeKind::Pose { link },
                        _ => ProbeKind::Acceleration { link, point },
                    }
                }
                "joint" | "joint_reaction" | "joint_gap" => {
                    let joint = self.joint(&key, &need(&p.joint, "joint")?)?;
                    match p.kind.as_str() {
                        "joint" => ProbeKind::Joint { joint },
                        "joint_gap" => ProbeKind::JointGap { joint },
                        _ => ProbeKind::JointReaction { joint },
                    }
                }
                "element" => {
                    let n = need(&p.element, "element")?;
                    let element = self.model.element_index(&n).ok_or_else(|| {
                        self.err(
                            &key,
                            format!("no force element \"{n}\" in {}", self.model.source),
                        )
                    })?;
                    ProbeKind::Element { element }
                }
                "closure_gap" | "closure_reaction" => {
                    let n = need(&p.closure, "closure")?;
                    let closure = self
                        .model
                        .closures
                        .iter()
                        .position(|c| c.name == n)
                        .ok_or_else(|| {
                            self.err(
                                &key,
                                format!("no ball constraint \"{n}\" in {}", self.model.source),
                            )
                        })?;
                    if p.kind == "closure_gap" {
                        ProbeKind::ClosureGap { closure }
                    } else {
                        ProbeKind::ClosureReaction { closure }
                    }
                }
                "gate_clearance" => {
                    let Some(track) = self.cone_track()? else {
                        return Err(self.err(
                            &key,
                            "type \"gate_clearance\" needs a [driver] whose path is an ISO 3888 track (type = \"iso3888\")",
                        ));
                    };
                    let (points, skipped) = crate::sim::cone_track::outline_points(&self.model);
                    if points.is_empty() {
                        return Err(self.err(
                            &key,
                            "the model has no box, cylinder, capsule or sphere visuals to take its outline from",
                        ));
                    }
                    if !skipped.is_empty() {
                        eprintln!(
                            "note: {key} (gate_clearance): the outline leaves out the mesh visuals of {}",
                            skipped.join(", ")
                        );
                    }
                    ProbeKind::GateClearance { track, points }
                }
                "transmitted_force" => {
                    let link = self.link(&key, &need(&p.link, "link")?)?;
                    let names = p.elements.clone().unwrap_or_default();
                    if names.is_empty() {
                        return Err(self.err(&key, "type \"transmitted_force\" needs `elements`"));
                    }
                    let mut elements = Vec::new();
                    for n in &names {
                        let e = self.model.element_index(n).ok_or_else(|| {
                            self.err(
                                format!("{key}.elements"),
                                format!("no force element \"{n}\" in {}", self.model.source),
                            )
                        })?;
                        let spec = &self.model.elements[e];
                        let sign = if spec.a.link == link {
                            -1.0
                        } else if spec.b.link == link {
                            1.0
                        } else {
                            return Err(self.err(
                                format!("{key}.elements"),
                                format!(
                                    "element \"{n}\" does not act on link \"{}\"",
                                    self.model.links[link].name
                                ),
                            ));
                        };
                        elements.push((e, sign));
                    }
                    ProbeKind::TransmittedForce { link, elements }
                }
                other => {
                    return Err(self.err(
                        format!("{key}.type"),
                        format!(
                        "unknown probe type \"{other}\" (position, velocity, acceleration, angular_velocity, pose, attitude, \
                             joint, element, closure_gap, closure_reaction, joint_reaction, joint_gap, \
                             transmitted_force, gate_clearance)"
                    ),
                    ))
                }
            };
            let vector = matches!(
                kind,
                ProbeKind::Velocity { .. }
                    | ProbeKind::Acceleration { .. }
                    | ProbeKind::AngularVelocity { .. }
            );
            let in_link_axes = match p.frame.as_deref() {
                None | Some("world") => false,
                Some("link") if vector => true,
                Some("link") => {
                    return Err(self.err(
                        format!("{key}.frame"),
                        format!(
                            "\"link\" applies to velocity, acceleration and angular_velocity probes, not \"{}\"",
                            p.kind
                        ),
                    ))
                }
                Some(o) => {
                    return Err(self.err(
                        format!("{key}.frame"),
                        format!("\"{o}\" is not world or link"),
                    ))
                }
            };
            let mut probe = Probe::new(&p.name, kind);
            probe.in_link_axes = in_link_axes;
            if let Some(a) = &p.axes {
                probe = probe
                    .with_axes(a)
                    .map_err(|m| self.err(format!("{key}.axes"), m.to_string()))?;
            }
            probe.check(&sim)?;
            probes.push(probe);
        }
        Ok((sim, probes))
    }
}
