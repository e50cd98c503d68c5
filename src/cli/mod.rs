//! The command-line interface: flags in, library calls, tables and files out.
//!
//! Conventions for every subcommand: tables and documents go to stdout unless `--out` names a
//! file or folder; progress, warnings and diagnostics go to stderr; exit code 0 on success, 2 on
//! bad input or an invalid model, 1 on a failed computation (e.g. divergence).

mod comfort;
mod compare;
mod compare_stats;
mod control;
mod handling;
mod linearize;
pub mod load_args;
mod model;
mod mount;
mod road;
mod run;
mod study;
mod sweep;
mod tyre;
mod view;

use crate::error::Result;
use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// truckdyn: heavy-truck multibody dynamics on Rapier (f64). SI units throughout.
#[derive(Debug, Parser)]
#[command(name = "truckdyn", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Inspect model files (like ROS's check_urdf and xacro).
    Model {
        /// Model tool.
        #[command(subcommand)]
        tool: ModelTool,
    },
    /// Run a scene file: writes the time series `timeseries.csv` (t_s first, unit-suffixed
    /// columns) and `summary.json` (rms/min/max/max_abs/mean of every column) into the output
    /// folder.
    Run(run::RunArgs),
    /// Compare pairs of runs as the thesis's Table 2: Δ of Eq. (12), (A − B) / ½(A + B) × 100 %,
    /// of the ISO 2631-1 weighted r.m.s. (m/s²) and its part above 4 Hz at every `[comfort]`
    /// column, e.g. `compare ride_smooth_ifs.toml ride_smooth_rigid.toml ride_rough_ifs.toml
    /// ride_rough_rigid.toml`.
    Compare(compare::CompareArgs),
    /// Generate an ISO 8608 random road (one or two tracks) with bumps, potholes and steps:
    /// CSV `x_m,z_m` or `x_m,z_left_m,z_right_m` (m).
    Road(road::RoadArgs),
    /// ISO 2631-1 comfort metrics of acceleration columns (m/s²) in a CSV file, as JSON:
    /// rms, weighted_rms (no factor k), vdv (m/s^1.75), mtvv (1 s running rms), crest_factor;
    /// several columns also give the vibration total value.
    Comfort(comfort::ComfortArgs),
    /// Welch power spectral density of a CSV column (optionally frequency weighted).
    Psd(comfort::PsdArgs),
    /// Exact kinematic sweep of an axle (loop-closure solver): CSV with the driver first, then
    /// toe, camber, caster, KPI (deg), scrub radius, track change, roll-centre height (m).
    Sweep(sweep::SweepArgs),
    /// Design study over xacro properties: objectives from the sweeps of every variant (in
    /// parallel), a Pareto flag, study.csv and study.png; `study merge` joins shards.
    Study(study::StudyArgs),
    /// Semi-active damper control: passive vs skyhook/groundhook/hybrid/clipped LQ.
    Control {
        /// Control tool.
        #[command(subcommand)]
        tool: control::ControlTool,
    },
    /// Open the 3-D viewer (cargo feature `viewer`): the model from its URDF visuals, a live
    /// Rapier simulation of a scene, kinematic sliders through the exact solver, or the replay of
    /// a recorded run; `--screenshot F --frames N` renders N frames to a PNG and exits.
    View(crate::viewer::ViewOptions),
    /// Linearise a scene about its static equilibrium (as Adams/Linear): the state space
    /// A, B, C, D with named states (independent joint coordinates and rates), inputs (damper
    /// commands N, driven joints m or rad, forces N, torques N m) and outputs (probe columns).
    Linearize(linearize::LinearizeArgs),
    /// Normal modes of a scene about its static equilibrium (the linearisation's K, C, M):
    /// CSV `mode, freq_hz, damping_ratio, ke_x … ke_rz`, ascending frequency, with the
    /// kinetic-energy fractions of one body (the engine-mount decoupling table).
    Modes(linearize::ModesArgs),
    /// Handling analyses: the steering frequency response (yaw-rate gain and time delay, the
    /// thesis's Figure 27) and the ramp-steer understeer test, beside the linear bicycle model.
    Handling {
        /// Handling tool.
        #[command(subcommand)]
        tool: handling::HandlingTool,
    },
    /// Tyre property files (.tir): steady-state Magic Formula curves.
    Tyre {
        /// Tyre tool.
        #[command(subcommand)]
        tool: tyre::TyreTool,
    },
    /// Engine-mount models: stiffness/damping characterisation, plots, identification.
    Mount {
        /// Mount tool.
        #[command(subcommand)]
        tool: mount::MountTool,
    },
}

/// `truckdyn model ...`.
#[derive(Debug, Subcommand)]
pub enum ModelTool {
    /// Validate a .urdf or .urdf.xacro file and print its tree: links, joints, closures, force
    /// elements, total mass (kg) and degrees of freedom before and after closures.
    Check {
        /// Model file; names ending in .xacro (or declaring xmlns:xacro) are expanded first.
        file: PathBuf,
        /// How the model file is read.
        #[command(flatten)]
        load: load_args::ModelArgs,
    },
    /// Print the URDF that a .urdf.xacro file expands to (as ROS xacro expands it; one
    /// element per line).
    Expand {
        /// The .urdf.xacro file.
        file: PathBuf,
        /// How the model file is read.
        #[command(flatten)]
        load: load_args::ModelArgs,
        /// Write to this file instead of stdout.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Print the suspension hardpoint table of a model (CSV: name, link, x_m, y_m, z_m; the
    /// left side, in the named link's frame, m): the `<truckdyn:hardpoint>` points of its
    /// templates. The table is read back by --hardpoints FILE.csv.
    Hardpoints {
        /// Model file.
        file: PathBuf,
        /// How the model file is read.
        #[command(flatten)]
        load: load_args::ModelArgs,
        /// Write to this file instead of stdout.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

/// Runs the parsed command.
pub fn dispatch(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Model { tool } => match tool {
            ModelTool::Check { file, load } => model::check(&file, &load.options()?),
            ModelTool::Expand { file, load, out } => {
                model::expand(&file, &load.options()?, out.as_deref())
            }
            ModelTool::Hardpoints { file, load, out } => {
                model::hardpoints(&file, &load.options()?, out.as_deref())
            }
        },
        Command::Run(a) => run::run(&a),
        Command::Road(a) => road::run(&a),
        Command::Compare(a) => compare::run(&a),
        Command::Comfort(a) => comfort::comfort(&a),
        Command::Psd(a) => comfort::psd(&a),
        Command::Mount { tool } => mount::run(&tool),
        Command::Tyre { tool } => tyre::run(&tool),
        Command::Handling { tool } => handling::run(&tool),
        Command::Linearize(a) => linearize::run(&a),
        Command::Modes(a) => linearize::modes(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Control { tool } => control::run(&tool),
        Command::Study(a) => study::run(&a),
        Command::View(a) => view::run(&a),
    }
}

/// Parses `std::env::args`, runs, prints any error on stderr and returns the exit code.
pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return code;
        }
    };
    match dispatch(cli) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            e.exit_code()
        }
    }
}

/// Writes `text` to `out`, or to stdout when `out` is `None`.
/// Creates an output folder (and its parents), naming it in the error.
pub(crate) fn create_dir(dir: &std::path::Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|source| crate::Error::Io {
        path: dir.to_path_buf(),
        source,
    })
}

pub(crate) fn emit(text: &str, out: Option<&std::path::Path>) -> Result<()> {
    match out {
        Some(p) => {
            use std::io::Write;
            crate::error::create_file(p)?
                .write_all(text.as_bytes())
                .map_err(|source| crate::Error::Io {
                    path: p.to_path_buf(),
                    source,
                })
        }
        None => {
            use std::io::Write;
            let mut so = std::io::stdout().lock();
            let _ = so.write_all(text.as_bytes());
            Ok(())
        }
    }
}
