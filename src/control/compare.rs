//! Passive vs semi-active comparison (the thesis's chapter 5 headline): every controller drives
//! the same ride model over the same road; ISO-weighted cab acceleration, dynamic front tyre
//! force and front suspension deflection per controller, with the Eq. (12) differences against
//! passive.

use super::lqr::{self, ClippedLq};
use super::mpc::{Mpc, MpcConfig};
use super::passivity::Passivity;
use super::plants::RideModel;
use super::simulate::{discretise, simulate, Discrete, Run};
use super::skyhook::{Hybrid, Mode};
use super::{Controller, Measurements, Passive};
use crate::analysis::metrics::{percentage_difference, rms};
use crate::analysis::weighting::Weighting;
use crate::road::Profile;
use nalgebra::{DMatrix, DVector};

/// The truck damper's passivity set: Eq. (13) with the shape of the thesis's Figure 30
/// (v_width / v_max = 29.9 / 30) scaled to u_max = 20 kN and v_max = 2 m/s, which admits
/// damping rates from about 5 kN s/m upwards and the 15 kN s/m passive damper up to 1.26 m/s.
pub const TRUCK_DAMPER: Passivity = Passivity {
    u_max: 20e3,
    v_width: 1.99,
    v_max: 2.0,
    p_t: 0.0,
};

/// Passive reference damping per damper, N s/m.
pub const PASSIVE_C: f64 = 15e3;

/// Controller names `compare` knows.
pub const CONTROLLERS: &[&str] = &[
    "passive",
    "skyhook",
    "groundhook",
    "hybrid",
    "skyhook-onoff",
    "groundhook-onoff",
    "hybrid-onoff",
    "lq",
    "mpc",
];

/// On-off switching between the damper's softest useful setting and a hard one, N s/m.
const ON_OFF: Mode = Mode::OnOff {
    c_min: 5e3,
    c_max: 30e3,
};

/// Controller settings shared by the model-based controllers.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// Controller sample rate, Hz (the plant is simulated at the same rate or an integer
    /// multiple of it, at least 1 kHz).
    pub sample_hz: f64,
    /// MPC horizon, samples.
    pub horizon: usize,
    /// Acceleration that costs as much as `tyre_force_scale` and `defl_scale`, m/s².
    pub accel_scale: f64,
    /// Tyre force scale, N.
    pub tyre_force_scale: f64,
    /// Deflection scale, m.
    pub defl_scale: f64,
    /// Weight of the damper force relative to (u_max)⁻².
    pub force_weight: f64,
    /// Passive damping (the reference and the LQ's design point), N s/m.
    pub passive_c: f64,
    /// The damper.
    pub damper: Passivity,
    /// Gains K of skyhook, groundhook and hybrid (Eq. 14), N s/m.
    pub gains: [f64; 3],
    /// The hybrid's blend α.
    pub alpha: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            sample_hz: 1000.0,
            horizon: 20,
            accel_scale: 1.0,
            tyre_force_scale: 5e3,
            defl_scale: 0.05,
            force_weight: 0.1,
            passive_c: PASSIVE_C,
            damper: TRUCK_DAMPER,
            gains: [25e3, 10e3, 20e3],
            alpha: 0.5,
        }
    }
}

impl Config {
    /// Checks the values.
    pub fn check(&self) -> Result<(), String> {
        let pos = [
            ("sample rate (Hz)", self.sample_hz),
            ("acceleration scale (m/s²)", self.accel_scale),
            ("tyre force scale (N)", self.tyre_force_scale),
            ("deflection scale (m)", self.defl_scale),
            ("force weight", self.force_weight),
            ("passive damping (N s/m)", self.passive_c),
        ];
        for (what, v) in pos {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{what} = {v} must be positive"));
            }
        }
        for (what, scale) in [
            ("acceleration scale", self.accel_scale),
            ("tyre force scale", self.tyre_force_scale),
            ("deflection scale", self.defl_scale),
        ] {
            let w = scale.powi(-2);
            if !(w.is_finite() && w > 0.0) {
                return Err(format!(
                    "{what} = {scale} gives the weight {w}: use a scale between 1e-100 and 1e100"
                ));
            }
        }
        if !((self.force_weight / self.damper.u_max.powi(2)).is_finite()
            && self.force_weight <= 1e12)
        {
            return Err(format!("force weight = {} is too large", self.force_weight));
        }
        if !(1e-3..=1e7).contains(&self.passive_c) {
            return Err(format!(
                "passive damping = {} N s/m must be in [1e-3, 1e7]",
                self.passive_c
            ));
        }
        if !self.gains.iter().all(|g| (0.0..=1e7).contains(g)) {
            return Err(format!(
                "skyhook/groundhook/hybrid gains = {:?} N s/m must be in [0, 1e7]",
                self.gains
            ));
        }
        if !(0.0..=1.0).contains(&self.alpha) {
            return Err(format!("hybrid alpha = {} must be in [0, 1]", self.alpha));
        }
        if !(10.0..=20_000.0).contains(&self.sample_hz) {
            return Err(format!(
                "sample rate = {} Hz must be in [10, 20000]",
                self.sample_hz
            ));
        }
        if !(1..=200).contains(&self.horizon) {
            return Err(format!("horizon = {} must be 1…200 samples", self.horizon));
        }
        Ok(())
    }

    /// Simulation step (s) and the number of steps per controller sample.
    pub fn steps(&self) -> (f64, usize) {
        let period = 1.0 / self.sample_hz;
        let every = (period / 1e-3 - 1e-9).ceil().max(1.0) as usize;
        (period / every as f64, every)
    }

    /// The outputs the controllers weigh (cab acceleration, front tyre forces, front
    /// deflections) and their weights.
    fn design(&self, model: &RideModel) -> (Vec<usize>, Vec<f64>) {
        let mut rows = vec![model.cab_accel];
        let mut w = vec![self.accel_scale.powi(-2)];
        for &i in &model.tyre_front {
            rows.push(i);
            w.push(self.tyre_force_scale.powi(-2));
        }
        for &i in &model.defl_front {
            rows.push(i);
            w.push(self.defl_scale.powi(-2));
        }
        (rows, w)
    }
}

fn select_rows(m: &DMatrix<f64>, rows: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), m.ncols(), |i, j| m[(rows[i], j)])
}

/// A row of the comparison.
#[derive(Debug, Clone)]
pub struct Row {
    /// Controller name.
    pub controller: String,
    /// RMS of the Wk-weighted cab vertical acceleration, m/s².
    pub cab_iso_rms: f64,
    /// Peak of it, m/s².
    pub cab_iso_max: f64,
    /// RMS of the dynamic front tyre force (mean over the front wheels), N.
    pub tyre_rms: f64,
    /// RMS front suspension deflection (mean over the front dampers), m.
    pub defl_rms: f64,
    /// Peak front suspension deflection, m.
    pub defl_max: f64,
    /// Samples where the MPC's QP failed and the passive fallback acted.
    pub fallbacks: usize,
    /// The weighted cab acceleration and the front tyre forces, one vector per front wheel
    /// (for spectra).
    pub signals: (Vec<f64>, Vec<Vec<f64>>),
    /// The first damper's velocity (m/s), realised force (N) and desired force (N), for the
    /// scatter plot.
    pub damper: (Vec<f64>, Vec<f64>, Vec<f64>),
}

/// Builds a controller by name for `model` (`d`: the plant discretised at the controller's
/// sample rate).
pub fn controller(
    name: &str,
    model: &RideModel,
    d: &Discrete,
    cfg: &Config,
) -> Result<Box<dyn Controller>, String> {
    let (rows, w) = cfg.design(model);
    let nd = model.dampers.len();
    let r_weight = cfg.force_weight / cfg.damper.u_max.powi(2);
    Ok(match name {
        "passive" => Box::new(Passive { c: cfg.passive_c }),
        "skyhook" => Box::new(Hybrid::new(cfg.gains[0], 1.0, Mode::Continuous)),
        "groundhook" => Box::new(Hybrid::new(cfg.gains[1], 0.0, Mode::Continuous)),
        "hybrid" => Box::new(Hybrid::new(cfg.gains[2], cfg.alpha, Mode::Continuous)),
        "skyhook-onoff" => Box::new(Hybrid::new(cfg.gains[0], 1.0, ON_OFF)),
        "groundhook-onoff" => Box::new(Hybrid::new(cfg.gains[1], 0.0, ON_OFF)),
        "hybrid-onoff" => Box::new(Hybrid::new(cfg.gains[2], cfg.alpha, ON_OFF)),
        "lq" => {
            // Designed on the passively damped plant; u = c v − K x is the total force.
            let ss = model.with_passive(cfg.passive_c);
            let qy = DMatrix::from_diagonal(&DVector::from_vec(w));
            let r = DMatrix::identity(nd, nd) * r_weight;
            let n = DMatrix::zeros(rows.len(), nd);
            let s = lqr::solve_output(
                &ss.a,
                &ss.b_u,
                &select_rows(&ss.c, &rows),
                &select_rows(&ss.d_u, &rows),
                &qy,
                &r,
                &n,
            )?;
            Box::new(LqAroundPassive {
                inner: ClippedLq {
                    k: s.k,
                    passivity: cfg.damper,
                },
                c: cfg.passive_c,
                x: DVector::zeros(model.ss.a.nrows()),
                u: DVector::zeros(nd),
            })
        }
        "mpc" => {
            let mc = MpcConfig {
                q_y: w,
                q_u: r_weight,
                horizon: cfg.horizon,
                passivity: cfg.damper,
                fallback_c: cfg.passive_c,
            };
            Box::new(Mpc::new(
                d,
                &select_rows(&model.ss.c, &rows),
                &select_rows(&model.ss.d_u, &rows),
                mc,
            )?)
        }
        o => {
            return Err(format!(
                "unknown controller `{o}` ({})",
                CONTROLLERS.join(", ")
            ))
        }
    })
}

/// LQ about the passive damper: total desired force c·v − K x (no matrix allocation per sample).
pub struct LqAroundPassive {
    inner: ClippedLq,
    c: f64,
    x: DVector<f64>,
    u: DVector<f64>,
}

impl Controller for LqAroundPassive {
    fn name(&self) -> &str {
        "lq"
    }
    fn command(&mut self, m: &Measurements) -> Vec<f64> {
        self.x.copy_from_slice(&m.state);
        self.u.gemv(-1.0, &self.inner.k, &self.x, 0.0);
        m.v_body
            .iter()
            .zip(&m.v_wheel)
            .zip(self.u.iter())
            .map(|((b, w), ui)| self.c * (b - w) + ui)
            .collect()
    }
}

/// The road velocity inputs of `model` over step k of length `dt` on `profile` at `speed`
/// (front axle at x = 0 at t = 0; each input delayed by its offset), the exact mean over the step
/// of the piecewise-linear profile, times `scale`.
pub fn road_inputs<'a>(
    model: &'a RideModel,
    profile: &'a Profile,
    speed: f64,
    dt: f64,
    scale: f64,
) -> impl Fn(usize, &mut [f64]) + 'a {
    move |k, out| {
        let (t0, t1) = (k as f64 * dt, (k + 1) as f64 * dt);
        for (o, r) in out.iter_mut().zip(&model.road) {
            let h0 = profile.under_axle(r.track, t0, speed, r.offset_m);
            let h1 = profile.under_axle(r.track, t1, speed, r.offset_m);
            *o = scale * (h1 - h0) / dt;
        }
    }
}

/// Runs one controller (by name) on `model` over the road; `scale` multiplies the road heights.
/// Returns the run and the controller's fallback count.
pub fn run_one(
    model: &RideModel,
    profile: &Profile,
    speed: f64,
    duration: f64,
    scale: f64,
    name: &str,
    cfg: &Config,
) -> Result<(Run, usize), String> {
    cfg.check()?;
    let (dt, every) = cfg.steps();
    let d = discretise(&model.ss, dt);
    // The controller's plant is the simulation's when both run at the same rate.
    let d_ctrl = if every == 1 {
        d.clone()
    } else {
        discretise(&model.ss, dt * every as f64)
    };
    let mut c = controller(name, model, &d_ctrl, cfg)?;
    let run = run_discrete(model, &d, profile, speed, duration, scale, c.as_mut(), cfg)
        .map_err(|e| format!("{name} on {}: {e}", model.name))?;
    Ok((run, c.failures()))
}

/// Runs a built controller on `model` over the road (the plant at the step of `cfg.steps()`).
pub fn run_with(
    model: &RideModel,
    profile: &Profile,
    speed: f64,
    duration: f64,
    scale: f64,
    controller: &mut dyn Controller,
    cfg: &Config,
) -> Result<Run, String> {
    let d = discretise(&model.ss, cfg.steps().0);
    run_discrete(model, &d, profile, speed, duration, scale, controller, cfg)
}

/// [`run_with`] on the plant already discretised at the simulation step.
#[allow(clippy::too_many_arguments)]
fn run_discrete(
    model: &RideModel,
    d: &Discrete,
    profile: &Profile,
    speed: f64,
    duration: f64,
    scale: f64,
    controller: &mut dyn Controller,
    cfg: &Config,
) -> Result<Run, String> {
    let (dt, every) = cfg.steps();
    let steps = (duration / dt).round() as usize;
    let road = road_inputs(model, profile, speed, dt, scale);
    simulate(
        &model.ss,
        d,
        &model.dampers,
        &cfg.damper,
        controller,
        every,
        steps,
        &road,
    )
}

/// Runs every controller on the road at `speed` m/s for `duration` s (in parallel, one run per
/// controller; `done` is called with each finished controller's name). The first `skip` seconds
/// are not evaluated (start-up of the weighting filter and of the plant).
#[allow(clippy::too_many_arguments)]
pub fn compare(
    model: &RideModel,
    profile: &Profile,
    speed: f64,
    duration: f64,
    scale: f64,
    skip: f64,
    names: &[String],
    cfg: &Config,
    done: &(dyn Fn(&str) + Sync),
) -> Result<Vec<Row>, String> {
    use rayon::prelude::*;
    cfg.check()?;
    for n in names {
        if !CONTROLLERS.contains(&n.as_str()) {
            return Err(format!(
                "unknown controller `{n}` ({})",
                CONTROLLERS.join(", ")
            ));
        }
    }
    let (dt, _) = cfg.steps();
    let wk = Weighting::Wk.digital(1.0 / dt)?;
    names
        .par_iter()
        .map(|name| {
            let (run, fallbacks) = run_one(model, profile, speed, duration, scale, name, cfg)?;
            done(name);
            let skip = ((skip / dt) as usize).min(run.t.len().saturating_sub(1));
            let acc = wk.apply(&run.y[model.cab_accel]);
            let acc = &acc[skip..];
            let peak = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let mean_rms = |idx: &[usize]| {
                idx.iter().map(|&i| rms(&run.y[i][skip..])).sum::<f64>() / idx.len().max(1) as f64
            };
            let tyres: Vec<Vec<f64>> = model
                .tyre_front
                .iter()
                .map(|&i| run.y[i][skip..].to_vec())
                .collect();
            let row = Row {
                controller: name.clone(),
                cab_iso_rms: rms(acc),
                cab_iso_max: peak(acc),
                tyre_rms: mean_rms(&model.tyre_front),
                defl_rms: mean_rms(&model.defl_front),
                defl_max: model
                    .defl_front
                    .iter()
                    .map(|&i| peak(&run.y[i][skip..]))
                    .fold(0.0, f64::max),
                fallbacks,
                signals: (acc.to_vec(), tyres),
                damper: (
                    run.v[0][skip..].to_vec(),
                    run.u[0][skip..].to_vec(),
                    run.u_des[0][skip..].to_vec(),
                ),
            };
            let metrics = [
                row.cab_iso_rms,
                row.cab_iso_max,
                row.tyre_rms,
                row.defl_rms,
                row.defl_max,
            ];
            if !metrics.iter().all(|m| m.is_finite()) {
                return Err(format!(
                    "{name} on {}: the metrics are not finite (the road or the response \
                     overflowed)",
                    model.name
                ));
            }
            Ok(row)
        })
        .collect()
}

/// The CSV table with Eq. (12) differences against the `passive` row (empty cells when there
/// is no passive row).
pub fn table(rows: &[Row]) -> String {
    let passive = rows.iter().find(|r| r.controller == "passive");
    let mut s = String::from(
        "controller,cab_accel_z_iso_rms_m_s2,cab_accel_z_iso_max_m_s2,tyre_force_front_rms_n,susp_defl_front_rms_m,susp_defl_front_max_m,delta_cab_accel_iso_rms_pct,delta_tyre_force_rms_pct,delta_susp_defl_rms_pct,qp_fallbacks\n",
    );
    for r in rows {
        let deltas = match passive {
            Some(p) => format!(
                "{:.3},{:.3},{:.3}",
                percentage_difference(r.cab_iso_rms, p.cab_iso_rms),
                percentage_difference(r.tyre_rms, p.tyre_rms),
                percentage_difference(r.defl_rms, p.defl_rms)
            ),
            None => ",,".to_string(),
        };
        s.push_str(&format!(
            "{},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{deltas},{}\n",
            r.controller,
            r.cab_iso_rms,
            r.cab_iso_max,
            r.tyre_rms,
            r.defl_rms,
            r.defl_max,
            r.fallbacks
        ));
    }
    s
}
