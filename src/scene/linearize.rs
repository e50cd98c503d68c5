//! A scene's linearisation: its model about the static equilibrium under its gravity, with the
//! driven joints held at their t = 0 values; inputs are the scene's inputs (driven joints,
//! forces, joint torques) and the commands of its semi-active dampers; outputs its probes.

use super::{InputSection, Scene};
use crate::elements::Environment;
use crate::error::Result;
use crate::linear::{
    linearize, modes, LinearInput, LinearModel, LinearOutput, LinearizeSpec, Mode,
};
use crate::model::{ElementKind, JointKind};
use crate::mounts::with_equivalent_mounts;
use nalgebra::{Point3, Vector3};

/// The scene's road surface, shared.
type Road = std::sync::Arc<dyn crate::road::Surface>;

impl Scene {
    /// Linearises the scene; `inputs` and `outputs` select by name (all when empty).
    pub fn linearize(&self, inputs: &[String], outputs: &[String]) -> Result<LinearModel> {
        let m = &self.model;
        let (driven, road) = self.driven_joints()?;
        let mut ins: Vec<(String, LinearInput)> = Vec::new();
        for (i, e) in m.elements.iter().enumerate() {
            if matches!(e.kind, ElementKind::SemiActiveDamper(_)) {
                ins.push((format!("{}_command_n", e.name), LinearInput::Command(i)));
            }
        }
        let mut nforce = 0;
        for (i, inp) in self.spec.inputs.iter().enumerate() {
            let key = format!("inputs[{i}]");
            match inp {
                InputSection::JointMotion { joint, .. } => {
                    let j = self.joint(&key, joint)?;
                    let unit = if m.joints[j].kind == JointKind::Prismatic {
                        "m"
                    } else {
                        "rad"
                    };
                    ins.push((
                        format!("{}_{unit}", m.joints[j].name),
                        LinearInput::Joint(j),
                    ));
                }
                InputSection::JointTorque { joint, .. } => {
                    let j = self.joint(&key, joint)?;
                    ins.push((
                        format!("{}_torque_nm", m.joints[j].name),
                        LinearInput::Torque(j),
                    ));
                }
                InputSection::Force {
                    link,
                    point,
                    direction,
                    ..
                } => {
                    let l = self.link(&key, link)?;
                    let d = Vector3::from(*direction);
                    if !(d.norm() > 1e-12) {
                        return Err(
                            self.err(format!("{key}.direction"), "must be a non-zero vector")
                        );
                    }
                    ins.push((
                        format!("force_{nforce}_n"),
                        LinearInput::Force {
                            link: l,
                            point: Point3::from(*point),
                            direction: d.normalize(),
                        },
                    ));
                    nforce += 1;
                }
                InputSection::Torque { link, axis, .. } => {
                    let l = self.link(&key, link)?;
                    let a = Vector3::from(*axis);
                    if !(a.norm() > 1e-12) {
                        return Err(self.err(format!("{key}.axis"), "must be a non-zero vector"));
                    }
                    ins.push((
                        format!("{}_torque_nm", m.links[l].name),
                        LinearInput::LinkTorque {
                            link: l,
                            axis: a.normalize(),
                        },
                    ));
                }
                // The root is the ground of the linear model, held at its t = 0 pose; servos
                // are refused by driven_joints.
                InputSection::BodyMotion { .. }
                | InputSection::JointServo { .. }
                | InputSection::BrakePressure { .. } => {}
            }
        }
        if !inputs.is_empty() {
            for want in inputs {
                if !ins.iter().any(|(n, _)| n == want) {
                    return Err(self.err(
                        "--inputs",
                        format!(
                            "no input `{want}` (inputs: {})",
                            ins.iter()
                                .map(|(n, _)| n.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    ));
                }
            }
            ins.retain(|(n, _)| inputs.contains(n));
        }
        let (sim, probes) = self.build_with(None)?;
        let mut outs: Vec<(String, LinearOutput)> = Vec::new();
        for p in &probes {
            let cols = p.columns(&sim);
            use crate::sim::probes::ProbeKind as K;
            match &p.kind {
                // In the link's axes: no linear output yet (the match's last arm).
                K::Position { link, point }
                | K::Velocity { link, point }
                | K::Acceleration { link, point }
                    if !p.in_link_axes =>
                {
                    for (c, &ax) in cols.iter().zip(&p.axes) {
                        let o = match p.kind {
                            K::Position { .. } => LinearOutput::Position(*link, *point, ax),
                            K::Velocity { .. } => LinearOutput::Velocity(*link, *point, ax),
                            _ => LinearOutput::Acceleration(*link, *point, ax),
                        };
                        outs.push((c.clone(), o));
                    }
                }
                K::Joint { joint } if m.joints[*joint].kind.dofs() == 1 => {
                    outs.push((cols[0].clone(), LinearOutput::Joint(*joint)));
                }
                K::Element { element } => {
                    for (k, c) in cols.iter().enumerate() {
                        outs.push((c.clone(), LinearOutput::Element(*element, k)));
                    }
                }
                _ => {} // gaps, reactions, poses, angular velocities and link-axes vectors have no linear output
            }
        }
        if !outputs.is_empty() {
            for want in outputs {
                if !outs.iter().any(|(n, _)| n == want) {
                    return Err(self.err(
                        "--outputs",
                        format!(
                            "no output `{want}` (probe columns: {})",
                            outs.iter()
                                .map(|(n, _)| n.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    ));
                }
            }
            outs.retain(|(n, _)| outputs.contains(n));
        }
        let env = Environment { road };
        let mut lin = linearize(
            m,
            &env,
            &LinearizeSpec {
                gravity: self.spec.solver.gravity_m_s2,
                driven,
                inputs: ins,
                outputs: outs,
                tolerance: 1e-7,
            },
        )?;
        if let Some(c) = &self.spec.control {
            let keep = |n: &String| lin.outputs.contains(n);
            lin.cab_accel = Some(c.cab_accel.clone()).filter(keep);
            lin.tyre_force = c.tyre_force.iter().filter(|n| keep(n)).cloned().collect();
            lin.deflection = c.deflection.iter().filter(|n| keep(n)).cloned().collect();
        }
        Ok(lin)
    }

    /// The driven joints at their t = 0 values and the scene's road (built once); refuses the
    /// inputs the linearisation cannot hold (joint servos).
    fn driven_joints(&self) -> Result<(Vec<(usize, f64)>, Road)> {
        let road = self.road()?;
        let mut driven = Vec::new();
        for (i, inp) in self.spec.inputs.iter().enumerate() {
            let key = format!("inputs[{i}]");
            match inp {
                InputSection::JointMotion { joint, signal } => {
                    let j = self.joint(&key, joint)?;
                    driven.push((j, self.signal(&key, signal, &road)?.value(0.0)));
                }
                InputSection::JointServo { .. } => {
                    return Err(self.err(
                        &key,
                        "joint_servo inputs are not linearised yet (a servo is Rapier's joint motor, not a model force)",
                    ))
                }
                _ => {}
            }
        }
        Ok((driven, road))
    }

    /// The scene's normal modes about its static equilibrium with the kinetic-energy fractions
    /// of link `body` ([`crate::linear::modes`]). Driven joints are held at their t = 0 values;
    /// every nonlinear mount direction is replaced by its Kelvin–Voigt equivalent at
    /// `mount_freq_hz` and `mount_amp_m` ([`crate::mounts::with_equivalent_mounts`]).
    pub fn modes(&self, body: &str, mount_freq_hz: f64, mount_amp_m: f64) -> Result<Vec<Mode>> {
        let b = self.link("--body", body)?;
        for (flag, v) in [
            ("--mount-freq-hz", mount_freq_hz),
            ("--mount-amplitude-m", mount_amp_m),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(self.err(flag, format!("{v} must be a positive number")));
            }
        }
        let (driven, road) = self.driven_joints()?;
        let model = with_equivalent_mounts(&self.model, mount_freq_hz, mount_amp_m)?;
        modes(
            &model,
            &Environment { road },
            &LinearizeSpec {
                gravity: self.spec.solver.gravity_m_s2,
                driven,
                inputs: Vec::new(),
                outputs: Vec::new(),
                tolerance: 1e-7,
            },
            b,
        )
    }
}
