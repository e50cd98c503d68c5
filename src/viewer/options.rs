//! The viewer's options (compiled without the `viewer` feature too, so that the CLI can check
//! them and report that the feature is missing).

use crate::error::{Error, Result};
use crate::model::Override;
use clap::Args;
use std::path::PathBuf;

/// The viewer's kinematic slider ranges (±): wheel travel (m), roll (deg), rack (m); the start
/// flags are checked against them.
pub const SLIDER_RANGES: (f64, f64, f64) = (0.2, 8.0, 0.15);

/// What the viewer shows and how: the `truckdyn view` flags (the CLI flattens this type;
/// code builds it directly).
#[derive(Debug, Clone, Args)]
pub struct ViewOptions {
    /// Scene file (TOML): its model, live simulation and probes. Omit it with --urdf.
    pub scene: Option<PathBuf>,
    /// A model file (.urdf or .urdf.xacro) to view without a scene (kinematics mode).
    #[arg(long, conflicts_with = "scene")]
    pub urdf: Option<PathBuf>,
    /// Override a xacro property of the --urdf model: --set name=value (repeatable; SI units;
    /// a scene has its own [set]).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<Override>,
    /// Start mode: live (simulate the scene), kinematics (sliders through the exact solver) or
    /// replay (needs --replay). Default: replay with --replay, live with a scene, else
    /// kinematics.
    #[arg(long)]
    pub mode: Option<String>,
    /// Folder of a recorded run (`truckdyn run` output: poses.csv, timeseries.csv) to replay.
    #[arg(long)]
    pub replay: Option<PathBuf>,
    /// Kinematics: initial wheel travel, m (jounce positive; within ±0.2).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub travel: f64,
    /// Kinematics: initial chassis roll, deg (left side up positive; within ±8).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub roll: f64,
    /// Kinematics: initial rack displacement, m (within ±0.15).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub rack: f64,
    /// Kinematics: wheel links LEFT[,RIGHT] (default wheel_left,wheel_right where present).
    #[arg(long)]
    pub wheels: Option<String>,
    /// Kinematics: the rack joint (default `rack` where present).
    #[arg(long = "rack-joint")]
    pub rack_joint: Option<String>,
    /// Playback speed of the live simulation or the replay (1 = real time; 0.05 to 4).
    #[arg(long, default_value_t = 1.0)]
    pub speed: f64,
    /// Start paused.
    #[arg(long)]
    pub paused: bool,
    /// Replay: start at this time, s.
    #[arg(long)]
    pub time: Option<f64>,
    /// Hide the panel (clean screenshots).
    #[arg(long)]
    pub hide_panel: bool,
    /// The camera follows this link along the road (x, y; `C` toggles). Default: the root link
    /// of a scene with a [vehicle] section.
    #[arg(long, value_name = "LINK")]
    pub follow: Option<String>,
    /// Render this many frames, write the window to --screenshot (PNG) and exit.
    #[arg(long, default_value_t = 0)]
    pub frames: u32,
    /// PNG file for the screenshot taken after --frames frames.
    #[arg(long)]
    pub screenshot: Option<PathBuf>,
    /// Window width, pixels.
    #[arg(long, default_value_t = 1280)]
    pub width: u32,
    /// Window height, pixels.
    #[arg(long, default_value_t = 720)]
    pub height: u32,
}

impl ViewOptions {
    /// Checks the flags that do not need a file.
    pub fn check(&self) -> Result<()> {
        if self.scene.is_none() && self.urdf.is_none() {
            return Err(Error::Input(
                "view: give a scene file or --urdf FILE".into(),
            ));
        }
        if !self.set.is_empty() && self.urdf.is_none() {
            return Err(Error::Input(
                "--set applies to an --urdf model; a scene sets its properties in [set]".into(),
            ));
        }
        let (t, r, q) = SLIDER_RANGES;
        for (flag, v, lim) in [
            ("--travel", self.travel, t),
            ("--roll", self.roll, r),
            ("--rack", self.rack, q),
        ] {
            if !(v.abs() <= lim) {
                return Err(Error::Input(format!(
                    "{flag} = {v} must be within ±{lim} (the slider's range)"
                )));
            }
        }
        if !(self.speed >= 0.05 && self.speed <= 4.0) {
            return Err(Error::Input(format!(
                "--speed = {} must be in [0.05, 4]",
                self.speed
            )));
        }
        if let Some(t) = self.time {
            if self.replay.is_none() || !t.is_finite() {
                return Err(Error::Input(format!(
                    "--time = {t} s needs --replay DIR and a finite value"
                )));
            }
        }
        if let Some(p) = &self.screenshot {
            if p.extension().and_then(|e| e.to_str()) != Some("png") {
                return Err(Error::Input(format!(
                    "--screenshot {}: the file must end in .png",
                    p.display()
                )));
            }
            if let Some(dir) = p.parent().filter(|d| !d.as_os_str().is_empty()) {
                if !dir.is_dir() {
                    return Err(Error::Input(format!(
                        "--screenshot {}: the folder {} does not exist",
                        p.display(),
                        dir.display()
                    )));
                }
            }
        }
        if !(64..=8192).contains(&self.width) || !(64..=8192).contains(&self.height) {
            return Err(Error::Input(format!(
                "--width {} / --height {} must be in 64…8192 pixels",
                self.width, self.height
            )));
        }
        if self.screenshot.is_some() != (self.frames > 0) {
            return Err(Error::Input(
                "--screenshot FILE and --frames N go together (N ≥ 1)".into(),
            ));
        }
        if let Some(m) = &self.mode {
            if !["live", "kinematics", "replay"].contains(&m.as_str()) {
                return Err(Error::Input(format!(
                    "--mode {m}: use live, kinematics or replay"
                )));
            }
            if m == "replay" && self.replay.is_none() {
                return Err(Error::Input("--mode replay needs --replay DIR".into()));
            }
            if m == "live" && self.scene.is_none() {
                return Err(Error::Input("--mode live needs a scene file".into()));
            }
        }
        Ok(())
    }
}
