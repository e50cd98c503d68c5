//! Hybrid skyhook/groundhook (thesis Eq. 14–15): F = K [α F_sky + (1 − α) F_ground] with
//! F_sky = v1 when v1·v12 > 0 (else 0) and F_ground = −v2 when −v2·v12 > 0 (else 0); v1, v2 the
//! body and wheel velocities, v12 = v1 − v2. α = 1 is skyhook, α = 0 groundhook.
//!
//! Signs: the damper force u is positive as a passive damper's c·v12 and acts −u on the body,
//! +u on the wheel. Skyhook wants −K v1 on the body, so u = K v1 (realisable when v1·v12 > 0);
//! groundhook wants −K v2 on the wheel, so u = −K v2 (realisable when −v2·v12 > 0). Eq. 15
//! writes the groundhook term as v2 with the force counted on the wheel; in this crate's damper
//! convention it is −v2.

use super::{Controller, Measurements};

/// Continuous (proportional) or on-off switching.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mode {
    /// F as in Eq. (14).
    Continuous,
    /// The damper switches between `c_min` and `c_max` times v12 on the sign of Eq. (14)'s force.
    OnOff {
        /// Low damping, N s/m.
        c_min: f64,
        /// High damping, N s/m.
        c_max: f64,
    },
}

/// The hybrid controller.
#[derive(Debug, Clone)]
pub struct Hybrid {
    /// Gain K, N s/m.
    pub gain: f64,
    /// Blend α in [0, 1].
    pub alpha: f64,
    /// Switching mode.
    pub mode: Mode,
    name: String,
}

impl Hybrid {
    /// A controller; the name follows α (skyhook, groundhook, hybrid).
    pub fn new(gain: f64, alpha: f64, mode: Mode) -> Self {
        let alpha = alpha.clamp(0.0, 1.0);
        let name = if alpha == 1.0 {
            "skyhook"
        } else if alpha == 0.0 {
            "groundhook"
        } else {
            "hybrid"
        };
        Hybrid {
            gain,
            alpha,
            mode,
            name: name.to_string(),
        }
    }

    /// Eq. (14)–(15) for one damper.
    pub fn force(&self, v1: f64, v2: f64) -> f64 {
        let v12 = v1 - v2;
        let sky = if v1 * v12 > 0.0 { v1 } else { 0.0 };
        let ground = if -v2 * v12 > 0.0 { -v2 } else { 0.0 };
        let f = self.gain * (self.alpha * sky + (1.0 - self.alpha) * ground);
        match self.mode {
            Mode::Continuous => f,
            Mode::OnOff { c_min, c_max } => {
                if f != 0.0 {
                    c_max * v12
                } else {
                    c_min * v12
                }
            }
        }
    }
}

impl Controller for Hybrid {
    fn name(&self) -> &str {
        &self.name
    }
    fn command(&mut self, m: &Measurements) -> Vec<f64> {
        m.v_body
            .iter()
            .zip(&m.v_wheel)
            .map(|(a, b)| self.force(*a, *b))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skyhook_and_groundhook_switching() {
        let sky = Hybrid::new(1000.0, 1.0, Mode::Continuous);
        // Body moving up faster than the wheel: skyhook pushes down on the body (force = K v1).
        assert_eq!(sky.force(0.5, 0.1), 500.0);
        // Body up, damper compressing (v12 < 0): cannot help, no force.
        assert_eq!(sky.force(0.5, 0.9), 0.0);
        // Groundhook: wheel moving down (v2 < 0) while the damper extends (v12 > 0): the damper
        // pulls the wheel up with +u = −K v2 > 0 — a positive (realisable) damper force.
        let ground = Hybrid::new(1000.0, 0.0, Mode::Continuous);
        assert_eq!(ground.force(0.1, -0.4), 400.0);
        // Wheel moving up while the damper compresses: u = −K v2 < 0, the sign of v12.
        assert_eq!(ground.force(0.1, 0.4), -400.0);
        // Wheel moving with the extension of the damper: no groundhook force.
        assert_eq!(ground.force(0.5, 0.1), 0.0);
        let hybrid = Hybrid::new(1000.0, 0.5, Mode::Continuous);
        assert_eq!(hybrid.force(0.5, -0.4), 0.5 * 1000.0 * (0.5 + 0.4));
        let onoff = Hybrid::new(
            1000.0,
            1.0,
            Mode::OnOff {
                c_min: 100.0,
                c_max: 5000.0,
            },
        );
        assert_eq!(onoff.force(0.5, 0.1), 5000.0 * 0.4);
        assert_eq!(onoff.force(0.5, 0.9), 100.0 * -0.4);
        assert_eq!(hybrid.name, "hybrid");
    }
}
