//! A friction brake on a wheel's spin joint.

use super::{AttachmentState, ForceElement, Wrench};

/// A friction brake on a revolute or continuous (spin) joint: the brake pressure p (bar, the
/// command of its circuit's `brake_pressure` input) gives the torque capacity
/// T_b = min(g p, T_max) with the gain g (N m/bar); the brake holds the joint's rate at zero
/// with at most T_b (Coulomb friction: a sliding brake gives ∓T_b against the rotation, a
/// locked wheel whatever keeps it locked, up to T_b). `truckdyn:brake`.
///
/// The simulator realises it as Rapier's implicit velocity motor on the joint (target rate 0,
/// force limit T_b), so that lock-up is exact at any step (an explicit regularised friction
/// torque would need a creep speed of about 1 rad/s to stay stable at 1 ms on an 18 kg m²
/// wheel); the tyre then sees a locked wheel (slip −1) and gives the locked-wheel force.
/// [`ForceElement::evaluate`] returns no wrench.
#[derive(Debug, Clone)]
pub struct Brake {
    gain: f64,
    max_torque: f64,
    pressure: f64,
    last: [f64; 3],
}

impl Brake {
    /// A brake of gain `gain` (N m/bar) and largest torque `max_torque` (N m).
    pub fn new(gain: f64, max_torque: f64) -> Self {
        Brake {
            gain,
            max_torque,
            pressure: 0.0,
            last: [0.0; 3],
        }
    }

    /// The torque capacity at the commanded pressure, N m.
    pub fn capacity(&self) -> f64 {
        (self.gain * self.pressure.max(0.0)).min(self.max_torque)
    }
}

impl ForceElement for Brake {
    fn channels(&self) -> Vec<String> {
        ["pressure_bar", "capacity_n_m", "omega_rad_s"]
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    fn evaluate(&mut self, _a: &AttachmentState, _b: &AttachmentState, _dt: f64) -> Wrench {
        Wrench::default()
    }

    fn evaluate_joints(
        &mut self,
        input: (f64, f64),
        _output: (f64, f64),
        _dt: f64,
    ) -> Option<(f64, f64)> {
        self.last = [self.pressure, self.capacity(), input.1];
        // No explicit effort: the simulator's motor applies the friction.
        Some((0.0, 0.0))
    }

    fn outputs(&self) -> Vec<f64> {
        self.last.to_vec()
    }

    fn set_command(&mut self, u: f64) -> bool {
        self.pressure = u;
        true
    }
}
