//! `truckdyn mount sd | plot | identify | fit-leaf | kv`: engine-mount characterisation and
//! parameter identification.

use crate::elements::mount::MountParams;
use crate::error::{Error, Result};
use crate::mounts::identify::{self, Bounds, IdentifyOptions, Measurement};
use crate::mounts::{characterise, Characterisation};
use crate::numerics::least_squares::Options;
use crate::plot;
use clap::{Args, Subcommand};
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use std::path::{Path, PathBuf};

/// The thesis's measurement grid: 13 frequencies, Hz.
pub const THESIS_FREQS: &str = "5,10,15,20,25,30,40,50,60,70,80,90,100";
/// The thesis's measurement grid: 7 amplitudes, m.
pub const THESIS_AMPS: &str = "0.000025,0.00005,0.0001,0.0002,0.0005,0.001,0.002";

/// `truckdyn mount ...`.
#[derive(Debug, Subcommand)]
pub enum MountTool {
    /// Stiffness S = F0/x0 (N/m) and damping D = E/(F0 x0) under x = x0 sin(2π f t), by time
    /// stepping to the steady state; CSV `freq_hz,amp_m,stiffness_n_per_m,damping,energy_j`.
    Sd(SdArgs),
    /// Plots S and D over frequency × amplitude (surfaces), against frequency for several
    /// amplitudes, and force–displacement loops, into a folder of PNG files.
    Plot(PlotArgs),
    /// Identifies model parameters from measured S and D (CSV `freq_hz,amp_m,
    /// stiffness_n_per_m,damping`); prints the parameter TOML, the fit report on stderr.
    Identify(IdentifyArgs),
    /// Leaf-spring friction (k_f, k_u, beta) matching a Berg model's friction force amplitude
    /// and energy per cycle over 0.025–2 mm; prints the leaf-model TOML.
    FitLeaf(FitLeafArgs),
    /// The Kelvin–Voigt mount (k, c) with the same S and D at one frequency and amplitude:
    /// c = D S / (π ω), k = S √(1 − (D/π)²); prints the kelvin-voigt TOML.
    Kv(KvArgs),
}

/// `mount kv` flags.
#[derive(Debug, Args)]
pub struct KvArgs {
    /// A mount parameter file (berg, leaf or kelvin-voigt).
    pub params: PathBuf,
    /// Frequency at which S and D are matched, Hz.
    #[arg(long)]
    pub freq_hz: f64,
    /// Amplitude x0 at which S and D are matched, m.
    #[arg(long)]
    pub amplitude_m: f64,
    /// Write the TOML here instead of stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `mount sd` flags.
#[derive(Debug, Args)]
pub struct SdArgs {
    /// Parameter file (TOML: `model` = berg | leaf | kelvin-voigt and its keys, SI).
    #[arg(long)]
    pub params: PathBuf,
    /// Frequencies, Hz (comma-separated).
    #[arg(long, default_value = THESIS_FREQS)]
    pub freq: String,
    /// Amplitudes x0, m (comma-separated).
    #[arg(long, default_value = THESIS_AMPS)]
    pub amp: String,
    /// Samples per cycle (multiple of 4).
    #[arg(long, default_value_t = 4096)]
    pub steps_per_cycle: usize,
    /// Add Gaussian noise of this many percent (1 σ) to S and D: a synthetic measurement
    /// (energy_j stays noise-free).
    #[arg(long, default_value_t = 0.0)]
    pub noise_pct: f64,
    /// Seed of the noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write the CSV here instead of stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `mount plot` flags.
#[derive(Debug, Args)]
pub struct PlotArgs {
    /// Parameter file.
    #[arg(long)]
    pub params: PathBuf,
    /// Output folder (created).
    #[arg(long)]
    pub out: PathBuf,
}

/// `mount identify` flags.
#[derive(Debug, Args)]
pub struct IdentifyArgs {
    /// Measurements: CSV `freq_hz,amp_m,stiffness_n_per_m,damping` (Hz, m, N/m, -).
    #[arg(long)]
    pub data: PathBuf,
    /// Model to identify: berg, leaf or kelvin-voigt.
    #[arg(long, default_value = "berg")]
    pub model: String,
    /// Frequency-based decomposition: one set for f ≤ split, one for f > split (Hz).
    #[arg(long)]
    pub split_hz: Option<f64>,
    /// Weight w_S of the relative stiffness errors.
    #[arg(long, default_value_t = 1.0)]
    pub weight_s: f64,
    /// Weight w_D of the relative damping errors.
    #[arg(long, default_value_t = 1.0)]
    pub weight_d: f64,
    /// Bounds file: TOML tables `[lower]` and `[upper]` keyed by parameter (SI).
    #[arg(long)]
    pub bounds: Option<PathBuf>,
    /// Initial parameters (TOML of the same model, e.g. from `mount fit-leaf`).
    #[arg(long)]
    pub init: Option<PathBuf>,
    /// Random starts in addition to the first guess.
    #[arg(long, default_value_t = 6)]
    pub starts: usize,
    /// Seed of the random starts.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write the TOML here (with --split-hz: FILE.below.toml and FILE.above.toml).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `mount fit-leaf` flags.
#[derive(Debug, Args)]
pub struct FitLeafArgs {
    /// A berg parameter file.
    #[arg(long)]
    pub params: PathBuf,
    /// Write the leaf TOML here instead of stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

fn list(flag: &str, s: &str) -> Result<Vec<f64>> {
    s.split(',')
        .map(|v| {
            let x: f64 = v
                .trim()
                .parse()
                .map_err(|_| Error::Input(format!("--{flag} {s}: `{v}` is not a number")))?;
            if !(x > 0.0 && x.is_finite()) {
                return Err(Error::Input(format!("--{flag} {s}: {x} must be positive")));
            }
            Ok(x)
        })
        .collect()
}

pub(super) fn run(tool: &MountTool) -> Result<()> {
    match tool {
        MountTool::Sd(a) => sd(a),
        MountTool::Plot(a) => plot_cmd(a),
        MountTool::Identify(a) => identify_cmd(a),
        MountTool::FitLeaf(a) => fit_leaf(a),
        MountTool::Kv(a) => kv(a),
    }
}

fn gauss(rng: &mut ChaCha8Rng) -> f64 {
    // Box–Muller.
    let u1 = (rng.next_u64() as f64 + 1.0) / (u64::MAX as f64 + 2.0);
    let u2 = rng.next_u64() as f64 / (u64::MAX as f64 + 1.0);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

fn sd(a: &SdArgs) -> Result<()> {
    let p = MountParams::read(&a.params)?;
    let (freqs, amps) = (list("freq", &a.freq)?, list("amp", &a.amp)?);
    if !(a.noise_pct >= 0.0 && a.noise_pct.is_finite()) {
        return Err(Error::Input(format!(
            "--noise-pct {}: must be ≥ 0",
            a.noise_pct
        )));
    }
    if !(16..=1 << 20).contains(&a.steps_per_cycle) {
        return Err(Error::Input(format!(
            "--steps-per-cycle {}: use 16 … 1048576",
            a.steps_per_cycle
        )));
    }
    let settings = Characterisation {
        steps_per_cycle: a.steps_per_cycle,
        ..Default::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(a.seed);
    let mut out = String::from("freq_hz,amp_m,stiffness_n_per_m,damping,energy_j\n");
    for f in &freqs {
        for x0 in &amps {
            let r = characterise(&p, *f, *x0, &settings);
            let (mut s, mut d) = (r.stiffness, r.damping);
            if a.noise_pct > 0.0 {
                s *= 1.0 + a.noise_pct / 100.0 * gauss(&mut rng);
                d *= 1.0 + a.noise_pct / 100.0 * gauss(&mut rng);
            }
            if !(s.is_finite() && d.is_finite()) {
                return Err(Error::Computation(format!(
                    "{f} Hz, {x0} m: S or D is not finite"
                )));
            }
            out.push_str(&format!("{f},{x0},{s:.9e},{d:.9e},{:.9e}\n", r.energy_j));
        }
    }
    super::emit(&out, a.out.as_deref())
}

fn plot_cmd(a: &PlotArgs) -> Result<()> {
    let p = MountParams::read(&a.params)?;
    super::create_dir(&a.out)?;
    let amps = list("amp", THESIS_AMPS)?;
    let files = plot::mount::figures(&p, &a.params.display().to_string(), &amps, &a.out)?;
    eprintln!("wrote {} in {}", files.join(", "), a.out.display());
    Ok(())
}

fn report(label: &str, r: &identify::Identified, n: usize) {
    eprintln!(
        "{label}{n} points: S max {:.3} % rms {:.3} %; D max {:.3} % rms {:.3} % ({} model evaluations)",
        100.0 * r.max_rel_s,
        100.0 * r.rms_rel_s,
        100.0 * r.max_rel_d,
        100.0 * r.rms_rel_d,
        r.evaluations
    );
}

fn identify_cmd(a: &IdentifyArgs) -> Result<()> {
    let data = identify::read_measurements(&a.data)?;
    if MountParams::keys(&a.model).is_none() {
        return Err(Error::Input(format!(
            "--model {}: use berg, leaf or kelvin-voigt",
            a.model
        )));
    }
    let init = a.init.as_deref().map(MountParams::read).transpose()?;
    let opts = IdentifyOptions {
        weight_s: a.weight_s,
        weight_d: a.weight_d,
        optimiser: Options {
            starts: a.starts,
            seed: a.seed,
            ..Options::default()
        },
        ..Default::default()
    };
    if !(a.weight_s >= 0.0
        && a.weight_d >= 0.0
        && a.weight_s.is_finite()
        && a.weight_d.is_finite()
        && a.weight_s + a.weight_d > 0.0)
    {
        return Err(Error::Input(
            "--weight-s and --weight-d must be ≥ 0 and not both 0".into(),
        ));
    }
    let bounds_for = |d: &[Measurement]| -> Result<Bounds> {
        let s_mean = d.iter().map(|m| m.stiffness).sum::<f64>() / d.len().max(1) as f64;
        let mut b = Bounds::default_for(&a.model, s_mean).expect("model checked");
        if let Some(f) = &a.bounds {
            b.apply_file(&a.model, f)?;
        }
        Ok(b)
    };
    let run = |d: &[Measurement]| -> Result<identify::Identified> {
        identify::identify(&a.model, d, Some(bounds_for(d)?), init.as_ref(), &opts)
    };
    match a.split_hz {
        None => {
            let r = run(&data)?;
            report("", &r, data.len());
            let text = r.params.to_toml();
            super::emit(&text, a.out.as_deref())
        }
        Some(split) => {
            let (lo, hi): (Vec<Measurement>, Vec<Measurement>) =
                data.iter().partition(|m| m.freq_hz <= split);
            if lo.is_empty() || hi.is_empty() {
                return Err(Error::Input(format!(
                    "--split-hz {split}: both sides need measurements"
                )));
            }
            let (rl, rh) = (run(&lo)?, run(&hi)?);
            report(&format!("f ≤ {split} Hz: "), &rl, lo.len());
            report(&format!("f > {split} Hz: "), &rh, hi.len());
            match &a.out {
                Some(p) => {
                    let stem = p.with_extension("");
                    let below = PathBuf::from(format!("{}.below.toml", stem.display()));
                    let above = PathBuf::from(format!("{}.above.toml", stem.display()));
                    super::emit(&rl.params.to_toml(), Some(&below))?;
                    super::emit(&rh.params.to_toml(), Some(&above))?;
                    eprintln!("wrote {} and {}", below.display(), above.display());
                    Ok(())
                }
                None => super::emit(
                    &format!(
                        "# frequencies up to {split} Hz\n{}\n# frequencies above {split} Hz\n{}",
                        rl.params.to_toml(),
                        rh.params.to_toml()
                    ),
                    None,
                ),
            }
        }
    }
}

fn fit_leaf(a: &FitLeafArgs) -> Result<()> {
    let berg = MountParams::read(&a.params)?;
    let (leaf, ef, ee) = identify::fit_leaf(&berg, &Options::default())?;
    eprintln!(
        "leaf friction vs Berg friction over 0.025–2 mm: force amplitude within {:.2} %, energy per cycle within {:.2} %",
        100.0 * ef,
        100.0 * ee
    );
    super::emit(&leaf.to_toml(), a.out.as_deref().map(Path::new))
}

fn kv(a: &KvArgs) -> Result<()> {
    let p = MountParams::read(&a.params)?;
    let kv = crate::mounts::kelvin_voigt_equivalent(&p, a.freq_hz, a.amplitude_m)
        .map_err(|e| Error::Input(format!("{}: {e}", a.params.display())))?;
    let sd = characterise(&p, a.freq_hz, a.amplitude_m, &Characterisation::default());
    let name = a
        .params
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let text = format!(
        "# Kelvin–Voigt equivalent of {name} at {} Hz and {} m (truckdyn mount kv):\n\
         # S = {:.6e} N/m and D = {:.6e} there, matched by c = D S/(π ω), k = S √(1 − (D/π)²).\n{}",
        a.freq_hz,
        a.amplitude_m,
        sd.stiffness,
        sd.damping,
        kv.to_toml()
    );
    super::emit(&text, a.out.as_deref())
}
