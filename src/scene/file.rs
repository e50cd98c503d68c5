//! The scene file's schema as written (TOML, serde, unknown keys rejected). Every key is
//! documented in `docs/scenes.md`.

use crate::sim::{JointMode, Signal};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The scene file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// Model file (`.urdf` or `.urdf.xacro`), relative to the scene file.
    pub model: PathBuf,
    /// xacro property overrides.
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
    /// xacro arguments (as `--arg name:=value`).
    #[serde(default)]
    pub args: BTreeMap<String, String>,
    /// Run length and output.
    pub run: RunSection,
    /// Solver settings.
    #[serde(default)]
    pub solver: SolverSection,
    /// Initial joint coordinates.
    #[serde(default)]
    pub initial: Vec<InitialSection>,
    /// Prescribed motions and loads.
    #[serde(default)]
    pub inputs: Vec<InputSection>,
    /// Probes to record.
    #[serde(default)]
    pub probes: Vec<ProbeSection>,
    /// The road the tyres roll on (default: flat at z = 0).
    pub road: Option<super::road::RoadSection>,
    /// Controllers commanding semi-active dampers.
    #[serde(default)]
    pub controllers: Vec<super::control::ControllerSection>,
    /// Which probe columns the controllers weigh and `control compare --scene` reports.
    pub control: Option<super::control::ControlSection>,
    /// A free vehicle's initial speed and its speed controller.
    pub vehicle: Option<VehicleSection>,
    /// ISO 2631-1 comfort figures `truckdyn run` prints after the run.
    pub comfort: Option<ComfortSection>,
    /// Transient figures (peak, settling time) of columns after an event.
    pub transient: Option<TransientSection>,
    /// Frequency responses of recorded columns to one of the inputs.
    pub frf: Option<FrfSection>,
    /// `[statistics]`.
    pub statistics: Option<StatisticsSection>,
    /// A closed-loop path-following driver on the steering wheel.
    pub driver: Option<DriverSection>,
}

/// `[driver]`: pure pursuit on a preview point or MacAdam's optimal preview control
/// (sim::driver::PathDriver).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriverSection {
    /// The steering law: `pure_pursuit` (default) or `preview` (MacAdam).
    #[serde(default = "default_law")]
    pub law: String,
    /// `preview` only: instants over the preview window (default 10, at most 200).
    pub preview_points: Option<usize>,
    /// `preview` only: the internal model's yaw-rate lag, s (default 0.35: longer lags make a
    /// stiffer feedback of the measured yaw rate, which with the rigid axle's steering
    /// linkage oscillates at 4 Hz; docs/handling.md).
    pub yaw_lag_s: Option<f64>,
    /// `preview` only: weight of the steering sequence's changes (default 20).
    pub smoothing: Option<f64>,
    /// The steering-wheel joint (default `steering_wheel`).
    #[serde(default = "default_steering_joint")]
    pub joint: String,
    /// The vehicle body link (default `frame`).
    #[serde(default = "default_body")]
    pub body: String,
    /// The reference point ahead of the body frame's origin, m (e.g. −wheelbase: the drive
    /// axle).
    #[serde(default)]
    pub reference_m: f64,
    /// Preview time, s.
    pub preview_s: f64,
    /// Shortest preview distance, m.
    #[serde(default = "default_min_preview")]
    pub min_preview_m: f64,
    /// Wheelbase of the kinematic steering law, m.
    pub wheelbase_m: f64,
    /// Overall steering ratio (steering-wheel per road-wheel angle).
    pub steering_ratio: f64,
    /// Understeer compensation, rad per m/s² of lateral acceleration.
    #[serde(default)]
    pub understeer_rad_m_s2: f64,
    /// Largest steering-wheel angle, deg.
    #[serde(default = "default_max_sw")]
    pub max_deg: f64,
    /// Servo stiffness, N m/rad.
    #[serde(default = "default_servo_k")]
    pub servo_n_m_rad: f64,
    /// Servo damping, N m s/rad.
    #[serde(default = "default_servo_c")]
    pub servo_n_m_s_rad: f64,
    /// Sample interval, s (a multiple of the step; default 0.01).
    #[serde(default = "default_driver_sample")]
    pub sample_s: f64,
    /// The path.
    pub path: PathSection,
}

/// `[driver.path]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum PathSection {
    /// A straight lane along world x (a ride run's lane keeping).
    Straight {
        /// Its lateral position, m (positive left; default 0).
        #[serde(default)]
        y_m: f64,
    },
    /// A single or double lane change along world x (half-cosine transitions).
    LaneChange {
        /// Where the first transition starts, m (world x).
        start_m: f64,
        /// Lateral offset, m (positive left).
        offset_m: f64,
        /// Length of each transition, m.
        transition_m: f64,
        /// Length held at the offset, m.
        #[serde(default)]
        hold_m: f64,
        /// Return to the start lane (default true).
        #[serde(default = "yes")]
        double: bool,
    },
    /// The centre line of an ISO 3888 cone track (sim::cone_track): part 1 the double lane
    /// change, part 2 obstacle avoidance; its gates sized for the vehicle's width.
    Iso3888 {
        /// 1 (ISO 3888-1) or 2 (ISO 3888-2).
        part: u8,
        /// Where the first gate begins, m (world x).
        start_m: f64,
        /// The vehicle width b the lane widths follow, m.
        vehicle_width_m: f64,
        /// The side of the lane change: `left` (default) or `right`.
        #[serde(default = "default_side")]
        side: String,
    },
}

fn default_law() -> String {
    "pure_pursuit".into()
}

fn default_side() -> String {
    "left".into()
}

fn default_steering_joint() -> String {
    "steering_wheel".into()
}
fn default_body() -> String {
    "frame".into()
}
fn default_min_preview() -> f64 {
    5.0
}
fn default_max_sw() -> f64 {
    720.0
}
fn default_servo_k() -> f64 {
    1.0e4
}
fn default_servo_c() -> f64 {
    20.0
}
fn default_driver_sample() -> f64 {
    0.01
}

/// `[statistics]`: r.m.s. and maximum of columns' deviations from their mean over a window,
/// and of the magnitudes of vector columns (the engine study's table, thesis §3.4).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StatisticsSection {
    /// Rows before this time are left out (start-up transient), s.
    #[serde(default)]
    pub from_s: f64,
    /// Recorded columns.
    #[serde(default)]
    pub columns: Vec<String>,
    /// Vector probes by name: the magnitude of the deviation of `NAME_x_U`, `NAME_y_U`,
    /// `NAME_z_U`, reported as `NAME_U`.
    #[serde(default)]
    pub magnitudes: Vec<String>,
    /// Also report the r.m.s. and maximum of the part above this frequency (ideal high-pass
    /// over the window), Hz: e.g. 30 for the engine-induced band.
    pub above_hz: Option<f64>,
}

/// `[transient]`: the response of columns to an event (a bump): peak deviation from the final
/// value, its time, the settling time into a band, the r.m.s. deviation.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransientSection {
    /// Any recorded columns (e.g. `cab_roll_rad`).
    pub columns: Vec<String>,
    /// Time of the event, s: figures from here on.
    #[serde(default)]
    pub from_s: f64,
    /// Settling band as a fraction of the peak deviation (default 0.1).
    #[serde(default = "default_band")]
    pub band: f64,
    /// Window at the end of the run whose mean is the final value, s (default 1).
    #[serde(default = "default_final_window")]
    pub final_window_s: f64,
}

/// `[frf]`: frequency responses (H1, Welch-averaged) of recorded columns to the signal of one
/// of the scene's `[[inputs]]` (a sine sweep: `{ type = "chirp", ... }`), e.g. the cab-point
/// acceleration spectra of the thesis's bounce and roll load cases (Table 1).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrfSection {
    /// Index of the `[[inputs]]` entry whose signal is the reference (default 0, the first).
    #[serde(default)]
    pub input: usize,
    /// The reference is that signal divided by `per` (default 1). With `per` = the sweep's
    /// amplitude, a gain is the response amplitude to the whole load case.
    #[serde(default = "default_per")]
    pub per: f64,
    /// Recorded columns (acceleration columns `NAME_{x,y,z}_m_s2` also get their ISO 2631-1
    /// weighted gain, Wd or Wk by the axis).
    pub columns: Vec<String>,
    /// Reported band, Hz.
    pub from_hz: f64,
    /// Reported band, Hz.
    pub to_hz: f64,
    /// Welch segment length, s (default 10; the frequency resolution is its inverse); 0 takes
    /// the whole record after `from_s` as one segment.
    #[serde(default = "default_segment")]
    pub segment_s: f64,
    /// Segment window: `hann` (default, for random or long inputs) or `rect` (for a sweep that
    /// starts and ends inside the record, with `segment_s = 0`: the ratio of the record's
    /// transforms, free of the bias a sweep's short windowed segments carry).
    #[serde(default = "default_window")]
    pub window: String,
    /// Samples before this time are left out (the vehicle settling), s.
    #[serde(default)]
    pub from_s: f64,
    /// The frequency of each response's `delay_s` figure (the thesis's yaw-rate time delay at
    /// 0.2 Hz), Hz; none: NaN.
    #[serde(default)]
    pub delay_at_hz: Option<f64>,
}

fn default_per() -> f64 {
    1.0
}
fn default_window() -> String {
    "hann".into()
}
fn default_segment() -> f64 {
    10.0
}

fn default_band() -> f64 {
    0.1
}
fn default_final_window() -> f64 {
    1.0
}

/// `[comfort]`: acceleration columns whose ISO 2631-1 figures `truckdyn run` reports.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComfortSection {
    /// Acceleration columns (`NAME_x_m_s2` ...; the axis picks Wd or Wk).
    pub columns: Vec<String>,
    /// Seconds at the start left out (the vehicle settling), s.
    #[serde(default)]
    pub settle_s: f64,
    /// A short name for the run's condition (e.g. `smooth`), the column heading `truckdyn
    /// compare` gives it; default: the scene file's stem.
    #[serde(default)]
    pub label: Option<String>,
}

/// `[vehicle]`: a road vehicle on free bodies.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSection {
    /// Initial forward speed, m/s: every free body moves at it along x, every wheel with a
    /// tyre rolls at it (ω = v / the tyre's effective rolling radius at nominal load).
    pub speed_m_s: Option<f64>,
    /// A PI controller on the drive torque holding a speed.
    pub speed_control: Option<SpeedControlSection>,
}

/// `[vehicle.speed_control]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedControlSection {
    /// Target speed, m/s (default: `vehicle.speed_m_s`).
    pub target_m_s: Option<f64>,
    /// The driven spin joints; the torque is shared equally.
    pub joints: Vec<String>,
    /// The link whose forward speed (its x axis, at its origin) is controlled.
    pub link: String,
    /// Proportional gain, N m per m/s (all joints together).
    pub kp_n_m_s: f64,
    /// Integral gain, N m per m (all joints together).
    #[serde(default)]
    pub ki_n_m: f64,
    /// Largest drive torque, N m (all joints together; braking allowed down to −max).
    pub max_torque_n_m: f64,
}

/// `[run]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSection {
    /// Simulated time, s.
    pub duration_s: f64,
    /// Output sample interval, s (default: every step). Must be a multiple of the step.
    pub output_dt_s: Option<f64>,
    /// Output folder, relative to the scene file (overridden by `--out`).
    pub out: Option<PathBuf>,
}

/// `[solver]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverSection {
    /// Step, s.
    #[serde(default = "default_dt")]
    pub dt_s: f64,
    /// Rapier solver iterations per Rapier step.
    #[serde(default = "default_iterations")]
    pub iterations: usize,
    /// Rapier steps per step, element forces refreshed before each.
    #[serde(default = "default_iterations")]
    pub substeps: usize,
    /// `multibody` or `impulse`.
    #[serde(default = "default_joints")]
    pub joints: JointMode,
    /// Gauss–Seidel sweeps in each solver iteration (Rapier's internal PGS iterations).
    #[serde(default = "default_iterations")]
    pub pgs_iterations: usize,
    /// Position-stabilisation sweeps in each solver iteration (close loop-closure gaps).
    #[serde(default = "default_iterations")]
    pub stabilization_iterations: usize,
    /// Warm-start impulse joints with the previous step's impulses.
    #[serde(default)]
    pub warmstart_joints: bool,
    /// Tree joints that are impulse joints even with `joints = "multibody"`.
    #[serde(default)]
    pub impulse_joints: Vec<String>,
    /// `bodies` (default) or `folded`: tyred wheels merged into their carriers, their spin
    /// integrated beside Rapier (src/sim/wheel_spin.rs).
    #[serde(default)]
    pub wheels: crate::sim::WheelMode,
    /// `step_start` (default) or `predicted`: when in the step the force elements see the
    /// bodies (src/sim/settings.rs).
    #[serde(default)]
    pub force_evaluation: crate::sim::ForceEvaluation,
    /// Gravity vector, m/s².
    #[serde(default = "default_gravity")]
    pub gravity_m_s2: [f64; 3],
}

fn default_dt() -> f64 {
    1e-3
}
fn default_iterations() -> usize {
    1
}
fn default_joints() -> JointMode {
    JointMode::Multibody
}
fn default_gravity() -> [f64; 3] {
    [0.0, 0.0, -9.81]
}

impl Default for SolverSection {
    fn default() -> Self {
        SolverSection {
            dt_s: default_dt(),
            iterations: default_iterations(),
            substeps: default_iterations(),
            joints: default_joints(),
            pgs_iterations: default_iterations(),
            stabilization_iterations: default_iterations(),
            warmstart_joints: false,
            impulse_joints: Vec::new(),
            wheels: crate::sim::WheelMode::Bodies,
            force_evaluation: crate::sim::ForceEvaluation::StepStart,
            gravity_m_s2: default_gravity(),
        }
    }
}

/// `[[initial]]`: a one-DoF joint's initial coordinate and rate.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialSection {
    /// Joint name.
    pub joint: String,
    /// Coordinate, m or rad.
    #[serde(default)]
    pub q: f64,
    /// Rate, m/s or rad/s.
    #[serde(default)]
    pub qdot: f64,
    /// Instead of `qdot` on a wheel's spin joint: the rolling speed, m/s; the rate is this
    /// speed over the effective rolling radius of the wheel's tyre at its nominal load.
    pub rolling_speed_m_s: Option<f64>,
}

/// `[[inputs]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum InputSection {
    /// The joint coordinate follows `signal` (m or rad); the child link becomes kinematic.
    JointMotion {
        /// Joint name.
        joint: String,
        /// q(t).
        signal: Signal,
    },
    /// A torque `signal(t)` (N m) about a revolute or continuous joint's axis, on its child
    /// link with the reaction on the parent (drive or brake torque).
    JointTorque {
        /// Joint name.
        joint: String,
        /// Torque, N m.
        signal: Signal,
    },
    /// A force `signal(t) · direction` (N, world axes) at `point` of `link`.
    Force {
        /// Link name.
        link: String,
        /// Point in the link frame, m.
        #[serde(default)]
        point: [f64; 3],
        /// Direction (world axes), normalised.
        direction: [f64; 3],
        /// Magnitude, N.
        signal: Signal,
    },
    /// A torque `signal(t)` (N m) on `link` about `axis` (link frame, normalised), without a
    /// reaction (an engine's gas-torque fluctuation on its block).
    Torque {
        /// Link name.
        link: String,
        /// Axis in the link frame.
        axis: [f64; 3],
        /// Torque, N m.
        signal: Signal,
    },
    /// A compliant servo: Rapier's joint motor pulls the one-DoF joint's coordinate towards
    /// `signal(t)` (m or rad) as a spring of `stiffness` (N/m or N m/rad) with `damping` (N s/m
    /// or N m s/rad) on its rate; unlike `joint_motion` the parent may move (a steering gear on
    /// the frame: the rack towards the steering-wheel angle × the gear ratio).
    JointServo {
        /// Joint name.
        joint: String,
        /// Target coordinate.
        signal: Signal,
        /// Servo stiffness.
        stiffness: f64,
        /// Damping on the joint rate.
        #[serde(default)]
        damping: f64,
    },
    /// The brake pressure `signal(t)` (bar) of the `truckdyn:brake` elements of some circuits
    /// (default: every brake of the model).
    BrakePressure {
        /// Pressure, bar.
        signal: Signal,
        /// Brake circuits (the elements' `circuit` attribute).
        #[serde(default)]
        circuits: Option<Vec<String>>,
    },
    /// The model's root link follows a recorded rigid motion (a `pose` probe's columns
    /// `PREFIX_x_m … PREFIX_qz` against `t_s` in a CSV file, e.g. the tractor frame of a ride
    /// run): the root becomes a kinematic body. The motion is taken relative to the first row
    /// used (from `from_s`), in that row's axes, so the world starts at its design pose.
    BodyMotion {
        /// CSV file (relative to the scene).
        file: std::path::PathBuf,
        /// Column prefix (the pose probe's name).
        prefix: String,
        /// First time of the file used, s (default its first row).
        #[serde(default)]
        from_s: Option<f64>,
        /// Remove the straight line through the first and last positions used (the steady
        /// forward drive: a Galilean change of frame, accelerations unchanged). Default true.
        #[serde(default = "yes")]
        detrend: bool,
    },
}

fn yes() -> bool {
    true
}

/// `[[probes]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProbeSection {
    /// Column prefix.
    pub name: String,
    /// position, velocity, acceleration, pose, attitude, joint, element, closure_gap,
    /// closure_reaction, joint_reaction, joint_gap, transmitted_force, gate_clearance (the
    /// clearance of the outline of the model's visuals to the gates of the `[driver]`'s ISO
    /// 3888 track; it reads no other key).
    #[serde(rename = "type")]
    pub kind: String,
    /// Link (point probes).
    pub link: Option<String>,
    /// Point in the link frame (point probes), m.
    pub point: Option<[f64; 3]>,
    /// Joint (joint, joint_reaction).
    pub joint: Option<String>,
    /// Element (element).
    pub element: Option<String>,
    /// Elements (transmitted_force).
    pub elements: Option<Vec<String>>,
    /// Closure (closure_gap, closure_reaction).
    pub closure: Option<String>,
    /// Axes of vector probes, e.g. "z" (default "xyz").
    pub axes: Option<String>,
    /// Velocity, acceleration and angular-velocity probes: `world` (default) or `link` (the
    /// vector in the link's axes, e.g. a lateral acceleration in vehicle axes).
    pub frame: Option<String>,
    /// Attitude probes: the angles relative to this link's frame (default: the world).
    pub relative_to: Option<String>,
}
