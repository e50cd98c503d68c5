//! Controllers in the world's step loop: every `every` steps each control loop reads its
//! sensors (the vertical velocities of its dampers' body and wheel points, with optional
//! Gaussian noise, and for model-based controllers the plant state), asks its controller for
//! the dampers' forces and holds them (zero-order hold) until its next sample. The same
//! [`Controller`] trait and [`Measurements`] serve the lumped plants.
//!
//! The state of a model-based controller is mapped exactly from the multibody coordinates: the
//! linear model's states are independent joint coordinates and their rates (`truckdyn
//! linearize`), read from the world as deviations from the equilibrium, and shifted by the
//! static response to the road inputs (x̃ = x − S z_r) as the lumped plants are.

use super::Simulation;
use crate::control::{Controller, Measurements};
use nalgebra::{DMatrix, DVector};
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};

/// The exact state of a linearised model read from the world.
#[derive(Debug, Clone)]
pub struct StateMap {
    /// Independent coordinates: (joint index, value at the equilibrium).
    pub coordinates: Vec<(usize, f64)>,
    /// Road inputs: (driven joint index, its value at the linearisation point).
    pub roads: Vec<(usize, f64)>,
    /// The static response S to the road inputs (states × roads).
    pub shift: DMatrix<f64>,
}

/// One controller driving some semi-active dampers.
pub struct ControlLoop {
    /// The controller.
    pub controller: Box<dyn Controller>,
    /// The dampers it commands (element indices, in the controller's order).
    pub dampers: Vec<usize>,
    /// Steps between samples (≥ 1).
    pub every: u64,
    /// Standard deviation of the velocity sensors' noise, m/s.
    pub noise_m_s: f64,
    /// The plant state for model-based controllers.
    pub state: Option<StateMap>,
    rng: ChaCha8Rng,
    meas: Measurements,
    /// Samples taken.
    pub samples: u64,
}

impl ControlLoop {
    /// A loop sampling every `every` steps with sensor noise `noise_m_s` (seeded).
    pub fn new(
        controller: Box<dyn Controller>,
        dampers: Vec<usize>,
        every: u64,
        noise_m_s: f64,
        seed: u64,
        state: Option<StateMap>,
    ) -> Self {
        let n = dampers.len();
        ControlLoop {
            controller,
            dampers,
            every: every.max(1),
            noise_m_s,
            state,
            rng: ChaCha8Rng::seed_from_u64(seed),
            meas: Measurements {
                t: 0.0,
                v_body: vec![0.0; n],
                v_wheel: vec![0.0; n],
                state: Vec::new(),
            },
            samples: 0,
        }
    }

    /// A standard normal sample (Box–Muller).
    fn normal(&mut self) -> f64 {
        let u1 = ((self.rng.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
        let u2 = ((self.rng.next_u64() >> 11) as f64) / (1u64 << 53) as f64;
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

impl Simulation {
    /// Samples at which a controller fell back to a safe damping (an MPC whose QP failed),
    /// summed over the control loops.
    pub fn controller_failures(&self) -> usize {
        self.controllers
            .iter()
            .map(|c| c.controller.failures())
            .sum()
    }

    /// The world velocity of a link point at the positions' time: Rapier's symplectic-Euler
    /// velocities belong half a step before the positions, so the sensors see them
    /// extrapolated, v + (v − v_prev)/2 — what the force elements see.
    fn sensed_velocity(&self, link: usize, p: &nalgebra::Vector3<f64>) -> nalgebra::Vector3<f64> {
        let bi = self.link_body[link];
        let rb = &self.rigid_bodies[self.bodies[bi].handle];
        let (v, w) = (
            super::convert::from_rapier(rb.linvel()),
            super::convert::from_rapier(rb.angvel()),
        );
        let (v, w) = match self.prev_vel.get(bi) {
            Some((pv, pw)) if self.steps > 0 => (1.5 * v - 0.5 * pv, 1.5 * w - 0.5 * pw),
            _ => (v, w),
        };
        let pose = self.link_pose(link);
        let com = super::convert::from_rapier(rb.center_of_mass());
        let x = (pose * nalgebra::Point3::from(*p)).coords;
        // a folded wheel's spin relative to the carrier, extrapolated alike
        let spin = match self.fold_of_link[link] {
            Some(k) => {
                let f = &self.folded[k];
                let (c, a) = f.centre_axis(&super::convert::pose_from_rapier(rb.position()));
                let rel = a * (self.spin_at_forces(k, self.steps > 0) - w.dot(&a));
                rel.cross(&(x - c))
            }
            None => nalgebra::Vector3::zeros(),
        };
        v + w.cross(&(x - com)) + spin
    }

    /// Samples every control loop due at this step and commands its dampers.
    pub(super) fn run_controllers(&mut self) {
        if self.controllers.is_empty() {
            return;
        }
        let mut loops = std::mem::take(&mut self.controllers);
        for cl in &mut loops {
            if self.steps % cl.every != 0 {
                continue;
            }
            cl.meas.t = self.t;
            for i in 0..cl.dampers.len() {
                let spec = &self.model.elements[cl.dampers[i]];
                let vb = self.sensed_velocity(spec.b.link, &spec.b.pose.translation.vector);
                let va = self.sensed_velocity(spec.a.link, &spec.a.pose.translation.vector);
                let (nb, na) = if cl.noise_m_s > 0.0 {
                    (cl.normal() * cl.noise_m_s, cl.normal() * cl.noise_m_s)
                } else {
                    (0.0, 0.0)
                };
                cl.meas.v_body[i] = vb.z + nb;
                cl.meas.v_wheel[i] = va.z + na;
            }
            if let Some(map) = &cl.state {
                let n = map.coordinates.len();
                let mut x = DVector::zeros(2 * n);
                for (k, &(j, q0)) in map.coordinates.iter().enumerate() {
                    x[k] = self.joint_coordinates(j).first().copied().unwrap_or(0.0) - q0;
                    x[n + k] = self.joint_rate(j).unwrap_or(0.0);
                }
                if !map.roads.is_empty() {
                    let z = DVector::from_iterator(
                        map.roads.len(),
                        map.roads.iter().map(|&(j, q0)| {
                            self.joint_coordinates(j).first().copied().unwrap_or(0.0) - q0
                        }),
                    );
                    x -= &map.shift * z;
                }
                cl.meas.state.clear();
                cl.meas.state.extend(x.iter());
            }
            let u = cl.controller.command(&cl.meas);
            for (&e, f) in cl.dampers.iter().zip(u) {
                self.elements[e].set_command(f);
            }
            cl.samples += 1;
        }
        self.controllers = loops;
    }
}
