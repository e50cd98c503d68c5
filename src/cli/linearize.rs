//! `truckdyn linearize` and `truckdyn modes`: a scene's state space and normal modes about its
//! static equilibrium.

use crate::error::Result;
use crate::scene::Scene;
use clap::Args;
use std::path::PathBuf;

/// `linearize` flags.
#[derive(Debug, Args)]
pub struct LinearizeArgs {
    /// Scene file (TOML).
    pub scene: PathBuf,
    /// Inputs to keep (comma-separated names; default all: `<damper>_command_n`, driven joints
    /// `<joint>_m`/`_rad`, `force_<i>_n`, `<joint>_torque_nm`).
    #[arg(long, value_delimiter = ',')]
    pub inputs: Vec<String>,
    /// Outputs to keep (probe column names; default all).
    #[arg(long, value_delimiter = ',')]
    pub outputs: Vec<String>,
    /// Output folder: linear.json (names, A, B, B_rate, C, D, D_rate, the equilibrium) and
    /// a.csv … d.csv. Without it, the JSON goes to stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub(super) fn run(a: &LinearizeArgs) -> Result<()> {
    let scene = Scene::load(&a.scene)?;
    for n in &scene.model.notes {
        eprintln!("note: {n}");
    }
    let t0 = std::time::Instant::now();
    let lin = scene.linearize(&a.inputs, &a.outputs)?;
    eprintln!(
        "{}: {} states, {} inputs, {} outputs; static equilibrium residual {:.3e} N after {} Newton steps; {:.3} s",
        scene.file,
        lin.states.len(),
        lin.inputs.len(),
        lin.outputs.len(),
        lin.equilibrium_residual,
        lin.equilibrium_iterations,
        t0.elapsed().as_secs_f64()
    );
    let mut ev = lin.eigenvalues();
    ev.sort_by(|x, y| x.im.abs().total_cmp(&y.im.abs()));
    for e in ev.iter().filter(|e| e.im >= 0.0) {
        let w = (e.re * e.re + e.im * e.im).sqrt();
        eprintln!(
            "  eigenvalue {:+.6e} {:+.6e}i: {:.4} Hz, damping ratio {:.4}",
            e.re,
            e.im,
            w / std::f64::consts::TAU,
            if w > 0.0 { -e.re / w } else { 0.0 }
        );
    }
    match &a.out {
        Some(dir) => {
            lin.write(dir)?;
            eprintln!(
                "wrote linear.json and a.csv, b.csv, c.csv, d.csv in {}",
                dir.display()
            );
            Ok(())
        }
        None => {
            let json = serde_json::to_string_pretty(&lin)
                .map_err(|e| crate::error::Error::Computation(e.to_string()))?;
            super::emit(&json, None)
        }
    }
}

/// `modes` flags.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// Scene file (TOML).
    pub scene: PathBuf,
    /// The link whose kinetic-energy fractions are tabulated (x, y, z, rx, ry, rz at its centre
    /// of mass, in its own axes).
    #[arg(long)]
    pub body: String,
    /// Frequency at which nonlinear mounts are replaced by their Kelvin–Voigt equivalent (same
    /// S and D, `truckdyn mount kv`), Hz.
    #[arg(long, default_value_t = 10.0)]
    pub mount_freq_hz: f64,
    /// Amplitude at which nonlinear mounts are replaced by their Kelvin–Voigt equivalent, m.
    #[arg(long, default_value_t = 1e-4)]
    pub mount_amplitude_m: f64,
    /// Write the CSV here instead of stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub(super) fn modes(a: &ModesArgs) -> Result<()> {
    let scene = Scene::load(&a.scene)?;
    for n in &scene.model.notes {
        eprintln!("note: {n}");
    }
    let t0 = std::time::Instant::now();
    let modes = scene.modes(&a.body, a.mount_freq_hz, a.mount_amplitude_m)?;
    eprintln!(
        "{}: {} modes of the linearised model (mounts as Kelvin–Voigt equivalents at {} Hz, {} m); {:.3} s",
        scene.file,
        modes.len(),
        a.mount_freq_hz,
        a.mount_amplitude_m,
        t0.elapsed().as_secs_f64()
    );
    let mut s = String::from("mode,freq_hz,damping_ratio,ke_x,ke_y,ke_z,ke_rx,ke_ry,ke_rz\n");
    for (i, m) in modes.iter().enumerate() {
        s.push_str(&format!(
            "{},{:.6},{:.6}",
            i + 1,
            m.freq_hz,
            m.damping_ratio
        ));
        for v in m.ke {
            s.push_str(&format!(",{v:.6}"));
        }
        s.push('\n');
    }
    super::emit(&s, a.out.as_deref())
}
