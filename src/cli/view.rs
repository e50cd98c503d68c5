//! `truckdyn view`: the Bevy scene viewer (built with the cargo feature `viewer`).

use crate::error::{Error, Result};
use crate::model::Override;
use clap::Args;
use std::path::PathBuf;

/// `view` flags.
#[derive(Debug, Clone, Args)]
pub struct ViewArgs {
    /// Scene file (TOML): its model, live simulation and probes. Omit it with --urdf.
    pub scene: Option<PathBuf>,
    /// A model file (.urdf or .urdf.xacro) to view without a scene (kinematics mode).
    #[arg(long, conflicts_with = "scene")]
    pub urdf: Option<PathBuf>,
    /// Override a xacro property of the --urdf model: --set name=value (repeatable; SI units).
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
    /// Kinematics: initial wheel travel, m (jounce positive).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub travel: f64,
    /// Kinematics: initial chassis roll, deg (left side up positive).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub roll: f64,
    /// Kinematics: initial rack displacement, m.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub rack: f64,
    /// Kinematics: wheel links LEFT[,RIGHT] (default wheel_left,wheel_right where present).
    #[arg(long)]
    pub wheels: Option<String>,
    /// Kinematics: the rack joint (default `rack` where present).
    #[arg(long = "rack-joint")]
    pub rack_joint: Option<String>,
    /// Playback speed of the live simulation or the replay (1 = real time).
    #[arg(long, default_value_t = 1.0)]
    pub speed: f64,
    /// Start paused.
    #[arg(long)]
    pub paused: bool,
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

impl ViewArgs {
    /// Checks the flags that do not need a file.
    pub fn check(&self) -> Result<()> {
        if self.scene.is_none() && self.urdf.is_none() {
            return Err(Error::Input(
                "view: give a scene file or --urdf FILE".into(),
            ));
        }
        for (flag, v) in [
            ("--travel", self.travel),
            ("--roll", self.roll),
            ("--rack", self.rack),
        ] {
            if !v.is_finite() {
                return Err(Error::Input(format!("{flag} = {v} must be finite")));
            }
        }
        if !(self.speed > 0.0 && self.speed <= 100.0) {
            return Err(Error::Input(format!(
                "--speed = {} must be in (0, 100]",
                self.speed
            )));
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

pub(super) fn run(a: &ViewArgs) -> Result<()> {
    a.check()?;
    #[cfg(feature = "viewer")]
    {
        crate::viewer::run(a)
    }
    #[cfg(not(feature = "viewer"))]
    {
        Err(Error::Input(
            "this truckdyn was built without the viewer: build it with \
             `cargo build --release --features viewer` (see README)"
                .into(),
        ))
    }
}
