//! Probes: named measurements sampled every step (point kinematics, joint coordinates,
//! element outputs, closure gaps and reactions).

use super::Simulation;
use crate::error::{Error, Result};
use nalgebra::{Point3, Vector3};

/// What a probe measures.
#[derive(Debug, Clone, PartialEq)]
pub enum ProbeKind {
    /// World position of a point in a link frame, m.
    Position {
        /// Link index.
        link: usize,
        /// Point in the link frame.
        point: Point3<f64>,
    },
    /// World velocity of a link point, m/s.
    Velocity {
        /// Link index.
        link: usize,
        /// Point in the link frame.
        point: Point3<f64>,
    },
    /// World acceleration of a link point, m/s² (difference of the point's velocity over a step).
    Acceleration {
        /// Link index.
        link: usize,
        /// Point in the link frame.
        point: Point3<f64>,
    },
    /// Angular velocity of a link, rad/s (world axes, or the link's with
    /// [`Probe::in_link_axes`]).
    AngularVelocity {
        /// Link index.
        link: usize,
    },
    /// Joint coordinate(s), rad or m.
    Joint {
        /// Joint index.
        joint: usize,
    },
    /// Outputs of a force element (force, length, ...).
    Element {
        /// Element index.
        element: usize,
    },
    /// Gap of a loop closure, m.
    ClosureGap {
        /// Closure index.
        closure: usize,
    },
    /// Translational error of a tree joint, m (see [`Simulation::joint_gap`]).
    JointGap {
        /// Joint index.
        joint: usize,
    },
    /// Force and torque a loop closure transmits to its body A (world axes), N and N m.
    ClosureReaction {
        /// Closure index.
        closure: usize,
    },
    /// Reaction of a tree joint on its parent (world axes); needs impulse joints.
    JointReaction {
        /// Joint index.
        joint: usize,
    },
    /// World pose of a link frame: position (m) and unit quaternion (w, x, y, z); what
    /// `poses.csv` records for replay.
    Pose {
        /// Link index.
        link: usize,
    },
    /// Roll, pitch and yaw of a link frame (ISO 8855 Cardan angles: yaw about z, then pitch
    /// about the new y, then roll about the new x; pitch positive nose down), rad, in the world
    /// or relative to another link's frame.
    Attitude {
        /// Link index.
        link: usize,
        /// Reference link (`None`: the world).
        relative_to: Option<usize>,
    },
    /// Force of an element along the line between its attachment points, N (compression
    /// positive); `poses.csv` records it so that a replay colours the elements.
    LineForce {
        /// Element index.
        element: usize,
    },
    /// The dynamic force some elements transmit to a link (thesis Eq. 11): the sum of their
    /// forces on the link, in the link's axes, less its value at the first sample (the static
    /// preloads when the run starts at the design pose); columns x, y, z and the magnitude
    /// `total` = F_T.
    TransmittedForce {
        /// Link index.
        link: usize,
        /// Elements with the sign of their force on the link: +1 when the link is the element's
        /// body B, −1 when it is A.
        elements: Vec<(usize, f64)>,
    },
    /// Clearance of a vehicle's outline to a cone track's gates, m: one column per gate
    /// (`NAME_gate_K_m`, K from 1), the least [`Gate::clearance_m`](super::cone_track::Gate)
    /// over the outline points now within that gate's length (negative: a point is over a cone
    /// line), NaN while no point is.
    GateClearance {
        /// The track.
        track: super::cone_track::ConeTrack,
        /// Outline points: (link index, point in the link frame).
        points: Vec<(usize, Point3<f64>)>,
    },
}

/// A named probe with the axes it reports.
#[derive(Debug, Clone)]
pub struct Probe {
    /// Name; column prefix.
    pub name: String,
    /// What it measures.
    pub kind: ProbeKind,
    /// For vector quantities, which of x, y, z to report (default all).
    pub axes: Vec<usize>,
    /// Velocity, acceleration and angular-velocity probes: the vector in the link's axes (at
    /// the row's time) instead of the world's.
    pub in_link_axes: bool,
    prev_vel: Option<(Vector3<f64>, nalgebra::UnitQuaternion<f64>)>,
    base: Option<Vector3<f64>>,
}

impl Probe {
    /// A probe reporting all axes.
    pub fn new(name: impl Into<String>, kind: ProbeKind) -> Self {
        Probe {
            name: name.into(),
            kind,
            axes: vec![0, 1, 2],
            in_link_axes: false,
            prev_vel: None,
            base: None,
        }
    }

    /// Restricts a vector probe to some of the axes ("z", "xy", ...).
    pub fn with_axes(mut self, axes: &str) -> Result<Self> {
        let mut v = Vec::new();
        for c in axes.chars() {
            v.push(match c {
                'x' => 0,
                'y' => 1,
                'z' => 2,
                _ => {
                    return Err(Error::Input(format!(
                        "axes = \"{axes}\": `{c}` is not x, y or z"
                    )))
                }
            });
        }
        if v.is_empty() {
            return Err(Error::Input("axes is empty".into()));
        }
        self.axes = v;
        Ok(self)
    }

    /// Column names with unit suffixes.
    pub fn columns(&self, sim: &Simulation) -> Vec<String> {
        const XYZ: [&str; 3] = ["x", "y", "z"];
        let vec_cols = |unit: &str| -> Vec<String> {
            self.axes
                .iter()
                .map(|&a| format!("{}_{}_{unit}", self.name, XYZ[a]))
                .collect()
        };
        match &self.kind {
            ProbeKind::Position { .. } => vec_cols("m"),
            ProbeKind::Velocity { .. } => vec_cols("m_s"),
            ProbeKind::Acceleration { .. } => vec_cols("m_s2"),
            ProbeKind::AngularVelocity { .. } => vec_cols("rad_s"),
            ProbeKind::Joint { joint } => {
                let j = &sim.model.joints[*joint];
                let unit = |i: usize| match j.kind {
                    crate::model::JointKind::Prismatic => "m",
                    crate::model::JointKind::Floating if i < 3 => "m",
                    _ => "rad",
                };
                match j.kind.dofs() {
                    1 => vec![format!("{}_{}", self.name, unit(0))],
                    n => (0..n)
                        .map(|i| format!("{}_{i}_{}", self.name, unit(i)))
                        .collect(),
                }
            }
            ProbeKind::Element { element } => sim
                .element_channels(*element)
                .iter()
                .map(|c| format!("{}_{c}", self.name))
                .collect(),
            ProbeKind::ClosureGap { .. } | ProbeKind::JointGap { .. } => {
                vec![format!("{}_gap_m", self.name)]
            }
            ProbeKind::LineForce { .. } => vec![format!("{}_line_force_n", self.name)],
            ProbeKind::TransmittedForce { .. } => ["x_n", "y_n", "z_n", "total_n"]
                .iter()
                .map(|c| format!("{}_{c}", self.name))
                .collect(),
            ProbeKind::Pose { .. } => ["x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"]
                .iter()
                .map(|c| format!("{}_{c}", self.name))
                .collect(),
            ProbeKind::Attitude { .. } => ["roll_rad", "pitch_rad", "yaw_rad"]
                .iter()
                .map(|c| format!("{}_{c}", self.name))
                .collect(),
            ProbeKind::GateClearance { track, .. } => (1..=track.gates.len())
                .map(|k| format!("{}_gate_{k}_m", self.name))
                .collect(),
            ProbeKind::ClosureReaction { .. } | ProbeKind::JointReaction { .. } => {
                ["fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm"]
                    .iter()
                    .map(|c| format!("{}_{c}", self.name))
                    .collect()
            }
        }
    }

    /// Checks that the probe can be measured in this simulation.
    pub fn check(&self, sim: &Simulation) -> Result<()> {
        if let ProbeKind::JointGap { joint } = self.kind {
            if sim.joint_gap(joint).is_none() {
                return Err(Error::Input(format!(
                    "probe \"{}\": joint \"{}\" is floating: it has no gap",
                    self.name, sim.model.joints[joint].name
                )));
            }
        }
        if let ProbeKind::JointReaction { joint } = self.kind {
            if sim.fold_of_joint[joint].is_some() {
                return Err(Error::Input(format!(
                    "probe \"{}\": joint \"{}\" is a folded wheel's spin joint (solver.wheels = \"folded\"), \
                     which reports no reaction; set wheels = \"bodies\"",
                    self.name, sim.model.joints[joint].name
                )));
            }
            if sim.joint_reaction(joint).is_none() {
                return Err(Error::Input(format!(
                    "probe \"{}\": joint \"{}\" is a multibody joint, which reports no reaction; \
                     set [solver] joints = \"impulse\"",
                    self.name, sim.model.joints[joint].name
                )));
            }
        }
        Ok(())
    }

    /// Whether the probe's columns may hold NaN without the run having diverged (a gate
    /// clearance while no point is within the gate).
    pub fn may_be_nan(&self) -> bool {
        matches!(self.kind, ProbeKind::GateClearance { .. })
    }

    /// Samples the probe (call once per step, after the step), appending to `out`.
    pub fn sample(&mut self, sim: &Simulation, out: &mut Vec<f64>) {
        let pick = |v: Vector3<f64>, out: &mut Vec<f64>| {
            for &a in &self.axes {
                out.push(v[a]);
            }
        };
        match &self.kind {
            ProbeKind::Position { link, point } => pick(sim.point_state(*link, point).0, out),
            ProbeKind::Velocity { link, point } => {
                let v = sim.point_state(*link, point).1;
                let r = sim.link_pose(*link).rotation;
                pick(
                    if self.in_link_axes {
                        r.inverse() * v
                    } else {
                        v
                    },
                    out,
                )
            }
            ProbeKind::AngularVelocity { link } => {
                let w = sim.link_angvel(*link);
                let r = sim.link_pose(*link).rotation;
                pick(
                    if self.in_link_axes {
                        r.inverse() * w
                    } else {
                        w
                    },
                    out,
                )
            }
            ProbeKind::Acceleration { link, point } => {
                let v = sim.point_state(*link, point).1;
                let r = sim.link_pose(*link).rotation;
                let a = match self.prev_vel {
                    // In the link's axes at the time of the earlier velocity (the row's).
                    Some((p, rp)) if self.in_link_axes => rp.inverse() * (v - p) / sim.settings.dt,
                    Some((p, _)) => (v - p) / sim.settings.dt,
                    None => Vector3::zeros(),
                };
                self.prev_vel = Some((v, r));
                pick(a, out)
            }
            ProbeKind::Joint { joint } => out.extend(sim.joint_coordinates(*joint)),
            ProbeKind::Element { element } => out.extend(sim.element_outputs(*element)),
            ProbeKind::ClosureGap { closure } => out.push(sim.closure_error(*closure)),
            ProbeKind::JointGap { joint } => out.push(sim.joint_gap(*joint).unwrap_or(0.0)),
            ProbeKind::ClosureReaction { closure } => {
                let (f, m) = sim.closure_reaction(*closure);
                out.extend(f.iter().chain(m.iter()));
            }
            ProbeKind::JointReaction { joint } => {
                let (f, m) = sim.joint_reaction(*joint).unwrap_or_default();
                out.extend(f.iter().chain(m.iter()));
            }
            ProbeKind::LineForce { element } => out.push(sim.element_line_force(*element)),
            ProbeKind::TransmittedForce { link, elements } => {
                let mut f = Vector3::zeros();
                for &(e, sign) in elements {
                    f += sim.element_wrench(e).force * sign;
                }
                // In the link's axes at the time the forces were evaluated.
                let f = sim.link_pose_at_forces(*link).rotation.inverse() * f;
                let base = *self.base.get_or_insert(f);
                let d = f - base;
                out.extend([d.x, d.y, d.z, d.norm()]);
            }
            ProbeKind::Attitude { link, relative_to } => {
                let mut r = sim.link_pose(*link).rotation;
                if let Some(b) = relative_to {
                    r = sim.link_pose(*b).rotation.inverse() * r;
                }
                let (roll, pitch, yaw) = r.euler_angles();
                out.extend([roll, pitch, yaw]);
            }
            ProbeKind::GateClearance { track, points } => {
                let first = out.len();
                out.extend(std::iter::repeat_n(f64::NAN, track.gates.len()));
                for (link, p) in points {
                    let w = sim.link_pose(*link) * p;
                    if let Some((k, g)) = track.gate_at(w.x) {
                        let c = g.clearance_m(w.y);
                        let v = &mut out[first + k];
                        if v.is_nan() || c < *v {
                            *v = c;
                        }
                    }
                }
            }
            ProbeKind::Pose { link } => {
                let p = sim.link_pose(*link);
                let q = p.rotation.quaternion();
                out.extend(p.translation.vector.iter());
                out.extend([q.w, q.i, q.j, q.k]);
            }
        }
    }
}

/// Time series of probe values with per-column statistics.
#[derive(Debug, Clone, Default)]
pub struct Recorder {
    /// Column names, `t_s` first.
    pub columns: Vec<String>,
    /// Rows of values.
    pub rows: Vec<Vec<f64>>,
}

impl Recorder {
    /// Writes CSV with a header row.
    pub fn write_csv<W: std::io::Write>(&self, w: W) -> std::result::Result<(), csv::Error> {
        let mut wr = csv::Writer::from_writer(w);
        wr.write_record(&self.columns)?;
        // Every value at full round-trip precision (the shortest digits that read back to
        // the same f64: a replay or a reread gives the recorded run bit for bit). `ryu` is
        // several times faster than `{:.9e}`'s exact-precision formatting, which took 12 % of
        // a ride run's wall time.
        let mut buf = ryu::Buffer::new();
        for r in &self.rows {
            for v in r {
                wr.write_field(buf.format(*v))?;
            }
            wr.write_record(None::<&[u8]>)?;
        }
        wr.flush()?;
        Ok(())
    }

    /// Values of the named column.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }

    /// Statistics of every column but `t_s`, over its values that are not NaN.
    pub fn stats(&self) -> Vec<(String, crate::analysis::stats::ColumnStats)> {
        (1..self.columns.len())
            .map(|i| {
                // NaN marks a sample without a value (a gate clearance while nothing is in
                // the gate), not a value
                let v: Vec<f64> = self
                    .rows
                    .iter()
                    .map(|r| r[i])
                    .filter(|x| !x.is_nan())
                    .collect();
                (
                    self.columns[i].clone(),
                    crate::analysis::stats::column_stats(&v),
                )
            })
            .collect()
    }
}
