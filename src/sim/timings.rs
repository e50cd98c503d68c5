//! Where a run's time goes: wall-clock seconds accumulated per phase of the step loop.

/// Accumulated wall time per phase of [`super::Simulation::step`], s (and the probes', which
/// the run loop adds). `truckdyn run` prints it; the vehicle bench reports it.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct StepTimings {
    /// Steps taken.
    pub steps: u64,
    /// Rapier's pipeline step (joints, closures, integration), s.
    pub rapier_s: f64,
    /// Tyre elements (contact, slip, Magic Formula, relaxation) and applying their forces, s.
    pub tyres_s: f64,
    /// All other force elements (springs, dampers, bushings, mounts, leaf springs), s.
    pub elements_s: f64,
    /// Body-state snapshot, controllers, prescribed motions, drive torques and loads, s.
    pub other_s: f64,
    /// Probe sampling and recording (added by the run loop), s.
    pub probes_s: f64,
}

impl StepTimings {
    /// Total accounted time, s.
    pub fn total_s(&self) -> f64 {
        self.rapier_s + self.tyres_s + self.elements_s + self.other_s + self.probes_s
    }

    /// One line: µs per step in total and per phase with its share.
    pub fn summary(&self) -> String {
        let n = self.steps.max(1) as f64;
        let tot = self.total_s().max(1e-12);
        let part =
            |name: &str, s: f64| format!("{name} {:.1} µs ({:.0} %)", s / n * 1e6, s / tot * 100.0);
        format!(
            "{:.1} µs a step: {}, {}, {}, {}, {}",
            tot / n * 1e6,
            part("Rapier", self.rapier_s),
            part("tyres", self.tyres_s),
            part("elements", self.elements_s),
            part("probes", self.probes_s),
            part("other", self.other_s)
        )
    }
}
