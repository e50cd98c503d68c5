//! Integration and solver settings.

/// How tree joints are mapped into Rapier.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JointMode {
    /// Reduced-coordinate multibody joints (default: exact tree, closures as impulse joints).
    Multibody,
    /// Impulse joints everywhere (joint reactions available for every joint).
    Impulse,
}

/// How tyred wheels are mapped into Rapier.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WheelMode {
    /// Every wheel a Rapier body on its revolute joint (default).
    #[default]
    Bodies,
    /// Wheels that only spin merged into their carriers, the spin integrated beside Rapier
    /// (`sim::wheel_spin`): fewer bodies and joint rows, the same dynamics for axisymmetric
    /// wheels.
    Folded,
}

/// When in the step the force elements see the bodies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ForceEvaluation {
    /// At the step's start: poses as they are, velocities extrapolated by half a step
    /// (default). Exact to second order with one Rapier sub-step; with k sub-steps the held
    /// forces lag the positions and the error is first order in the step (and pumps energy
    /// into stiff springs).
    #[default]
    StepStart,
    /// At the time the held forces are exact to second order for Rapier's k sub-steps,
    /// h (k − 1)/(2k) into the step: poses advanced there with the elements' velocities
    /// (`sim::world`). Identical to `StepStart` with one sub-step.
    Predicted,
}

/// Integration and solver settings.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverSettings {
    /// Time step, s.
    pub dt: f64,
    /// Gravity, m/s² (world frame, z up).
    pub gravity: [f64; 3],
    /// Rapier solver iterations (sub-steps) per step. Element forces are evaluated once per
    /// step and held over Rapier's sub-steps, which with `force_evaluation = StepStart` pumps
    /// energy into stiff springs when this is above 1 (measured: the double-wishbone corner's
    /// peak kinetic energy 29 J with 1, 113 J with 4); `Predicted` evaluates them where the
    /// held force is right.
    pub iterations: usize,
    /// Rapier steps per step (each of `dt / substeps`, element forces refreshed before each):
    /// the accurate way to tighten closures when the model has springs.
    pub substeps: usize,
    /// Tree joint mapping.
    pub joints: JointMode,
    /// Allowed constraint error before position correction kicks in, m.
    pub allowed_error_m: f64,
    /// Rapier's Gauss–Seidel sweeps inside each solver iteration (its
    /// `num_internal_pgs_iterations`, default 1).
    pub pgs_iterations: usize,
    /// Rapier's position-stabilisation sweeps inside each solver iteration (its
    /// `num_internal_stabilization_iterations`, default 1): what closes loop-closure gaps
    /// between bodies of very different masses without refreshing the force elements.
    pub stabilization_iterations: usize,
    /// Warm-start the impulse joints with the previous step's impulses (Rapier's
    /// `warmstart_joints`, default off): faster convergence of stiff joint assemblies.
    pub warmstart_joints: bool,
    /// Tree joints mapped to Rapier impulse joints whatever `joints` says (by name): with
    /// `joints = Multibody`, multibodies only where they pay (e.g. a suspension linkage) and
    /// impulse joints between heavy subsystems (fifth wheel, kingpin).
    pub impulse_joints: Vec<String>,
    /// Tyred wheels as bodies or folded into their carriers.
    pub wheels: WheelMode,
    /// When in the step the force elements see the bodies.
    pub force_evaluation: ForceEvaluation,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            dt: 1e-3,
            gravity: [0.0, 0.0, -9.81],
            iterations: 1,
            substeps: 1,
            joints: JointMode::Multibody,
            allowed_error_m: 1e-9,
            pgs_iterations: 1,
            stabilization_iterations: 1,
            warmstart_joints: false,
            impulse_joints: Vec::new(),
            wheels: WheelMode::Bodies,
            force_evaluation: ForceEvaluation::StepStart,
        }
    }
}
