//! `truckdyn handling ...`: the steering frequency response and the ramp-steer understeer test.

use crate::error::{create_file, Error, Result};
use crate::handling::braking::{brake_test, BrakeTest};
use crate::handling::lane_change::lane_change;
use crate::handling::steering_frf::{steering_frf, Response, SteeringFrf, SteeringSweep};
use crate::handling::understeer::{ramp_steer, RampSteer};
use crate::handling::{Servo, VehicleParts};
use crate::plot::{draw, Panel, Series};
use crate::scene::Scene;
use clap::Subcommand;
use rayon::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};

/// `truckdyn handling ...`.
#[derive(Debug, Subcommand)]
pub enum HandlingTool {
    /// Steering frequency response (the thesis's Figure 27): a logarithmic sine sweep of the
    /// steering-wheel angle at each scene's speed (the scenes run in parallel), reduced as the
    /// ratio of the record's transforms. Prints per scene the yaw-rate time delay at 0.2 Hz (s),
    /// the largest delay, the steady and peak gains and the largest knuckle steer over 0–1 Hz
    /// (deg per steering-wheel deg); with --out: frf_<scene>.csv (freq_hz, gain, phase_deg,
    /// time_delay_s, coherence, knuckle gains, bicycle-model columns), frf.json and frf.png.
    Frf(FrfArgs),
    /// Steady-state cornering by a constant-speed ramp steer: understeer gradient (deg/g) from
    /// the road-wheel angles, each axle's cornering compliance, steering-wheel, roll and
    /// steering-torque gradients, beside the linear bicycle model of the same vehicle (two-axle
    /// vehicles); with --out: ramp.csv (the record) and understeer.json.
    Understeer(UndersteerArgs),
    /// Braking (straight or in a curve): a brake-pressure step on each scene's vehicle (its
    /// speed controller removed), the steering wheel held; prints the stopping distance (m) and
    /// time (s), the mean fully developed deceleration (ECE R13, m/s²), the peak deceleration,
    /// the cab and frame pitch (deg, nose down positive), the brake steer of each knuckle
    /// (deg), the heading change (deg) and lateral deviation (m), and whether a wheel locked;
    /// with --out: brake_<scene>.csv (the record) and braking.json.
    Brake(BrakeArgs),
    /// Closed-loop lane change (ISO 14791 for articulated vehicles): each scene's [driver]
    /// (pure pursuit or preview control on its path) steers while the speed controller holds
    /// the speed (scenes in parallel). Prints the largest path error of the tractor's front axle and of the
    /// semitrailer's rearmost axle (m), the peak lateral accelerations at the tractor's and
    /// semitrailer's centres of mass (m/s²) and the rearward amplification, the peak yaw rate
    /// (deg/s), the largest articulation (deg), steering-wheel angle (deg) and torque (N m),
    /// each unit's peak load transfer ratio (1: a side's wheels lifted) and the least tyre
    /// load (N), and on an ISO 3888 cone track (`path = { type = "iso3888", ... }`) the least
    /// clearance of the vehicle's outline to the cone lines (m, negative: over a line) and the
    /// numbers of gates hit and completed (a warning when the run ends before the last); with
    /// --out: lane_change_<scene>.csv and lane_change.json (per-gate clearances).
    LaneChange(LaneChangeArgs),
}

/// `truckdyn handling lane-change`.
#[derive(Debug, clap::Args)]
pub struct LaneChangeArgs {
    /// Scene files with a [driver] section.
    #[arg(required = true)]
    pub scenes: Vec<PathBuf>,
    /// The semitrailer's rearmost axle link (off-tracking).
    #[arg(long, default_value = "trailer_axle_3")]
    pub trailer_axle: String,
    /// The vehicle's parts.
    #[command(flatten)]
    pub parts: PartsArgs,
    /// Vehicle speed, km/h, for every scene: [vehicle] speed_m_s and the speed controller's
    /// target.
    #[arg(long, value_name = "KM_H")]
    pub speed_kmh: Option<f64>,
    /// Simulated time, s, for every scene (instead of run.duration_s).
    #[arg(long, value_name = "SECONDS")]
    pub duration: Option<f64>,
    /// Output folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `truckdyn handling brake`.
#[derive(Debug, clap::Args)]
pub struct BrakeArgs {
    /// Scene files (each a vehicle at its initial speed; run in parallel).
    #[arg(required = true)]
    pub scenes: Vec<PathBuf>,
    /// Brake pressure after the step, bar.
    #[arg(long, default_value_t = 8.0)]
    pub pressure_bar: f64,
    /// Time of the pressure step, s.
    #[arg(long, default_value_t = 2.0)]
    pub start_s: f64,
    /// Pressure rise time, s.
    #[arg(long, default_value_t = 0.3)]
    pub rise_s: f64,
    /// Run length, s.
    #[arg(long, default_value_t = 12.0)]
    pub duration_s: f64,
    /// Steering-wheel angle held (braking in a curve), deg; reached over the first second.
    #[arg(long, default_value_t = 0.0)]
    pub steer_deg: f64,
    /// Brake circuits, comma-separated (default: every brake; the tractor's model has
    /// `tractor` and `trailer`).
    #[arg(long)]
    pub circuits: Option<String>,
    /// The vehicle's parts.
    #[command(flatten)]
    pub parts: PartsArgs,
    /// Output folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The vehicle's parts (defaults: urdf/tractor_semitrailer.urdf.xacro's names).
#[derive(Debug, clap::Args)]
pub struct PartsArgs {
    /// The steering-wheel joint (driven by the servo).
    #[arg(long, default_value = "steering_wheel")]
    pub steering_joint: String,
    /// The vehicle body link (yaw rate, speed, roll).
    #[arg(long, default_value = "frame")]
    pub body: String,
    /// The front knuckles LEFT,RIGHT (road-wheel steer angles).
    #[arg(long, default_value = "knuckle_left,knuckle_right")]
    pub knuckles: String,
    /// The front tyre elements LEFT,RIGHT.
    #[arg(long, default_value = "tyre_front_left,tyre_front_right")]
    pub front_tyres: String,
    /// The rear tyre elements LEFT,RIGHT.
    #[arg(long, default_value = "tyres_drive_left,tyres_drive_right")]
    pub rear_tyres: String,
    /// Steering-wheel servo stiffness (the driver's hands), N m/rad.
    #[arg(long, default_value_t = 1.0e4)]
    pub servo_n_m_rad: f64,
    /// Steering-wheel servo damping, N m s/rad.
    #[arg(long, default_value_t = 20.0)]
    pub servo_n_m_s_rad: f64,
}

impl PartsArgs {
    fn parts(&self, scene: &Scene) -> Result<VehicleParts> {
        let pair = |s: &str, what: &str| -> Result<[String; 2]> {
            let v: Vec<&str> = s.split(',').map(str::trim).collect();
            match v.as_slice() {
                [a, b] => Ok([a.to_string(), b.to_string()]),
                _ => Err(Error::Input(format!("--{what} {s}: give LEFT,RIGHT"))),
            }
        };
        VehicleParts {
            steering_joint: self.steering_joint.clone(),
            body: self.body.clone(),
            knuckles: pair(&self.knuckles, "knuckles")?,
            front_tyres: pair(&self.front_tyres, "front-tyres")?,
            rear_tyres: pair(&self.rear_tyres, "rear-tyres")?,
            ..VehicleParts::tractor()
        }
        .resolve(scene)
    }

    /// Loads the scenes and resolves each one's parts.
    fn load_all(&self, paths: &[PathBuf]) -> Result<(Vec<Scene>, Vec<VehicleParts>)> {
        let scenes: Vec<Scene> = paths
            .iter()
            .map(|p| Scene::load(p))
            .collect::<Result<_>>()?;
        let parts = scenes
            .iter()
            .map(|s| self.parts(s))
            .collect::<Result<_>>()?;
        Ok((scenes, parts))
    }

    fn servo(&self) -> Result<Servo> {
        if !(self.servo_n_m_rad > 0.0 && self.servo_n_m_s_rad >= 0.0) {
            return Err(Error::Input(format!(
                "--servo-n-m-rad {} must be positive and --servo-n-m-s-rad {} not negative",
                self.servo_n_m_rad, self.servo_n_m_s_rad
            )));
        }
        Ok(Servo {
            stiffness: self.servo_n_m_rad,
            damping: self.servo_n_m_s_rad,
        })
    }
}

/// `truckdyn handling frf`.
#[derive(Debug, clap::Args)]
pub struct FrfArgs {
    /// Scene files (each a vehicle at speed; e.g. the IFS and the rigid-axle truck).
    #[arg(required = true)]
    pub scenes: Vec<PathBuf>,
    /// The input: steering_wheel_angle (the servo holds the commanded angle) or
    /// steering_wheel_torque (a torque on the free steering wheel, as the thesis's input on the
    /// steering gear; the figures are then per measured steering-wheel angle).
    #[arg(long, default_value = "steering_wheel_angle")]
    pub input: String,
    /// The response: cab_yaw_rate, yaw_rate (the body's) or lateral_acceleration.
    #[arg(long, default_value = "cab_yaw_rate")]
    pub output: String,
    /// Lowest frequency of the sweep and the band, Hz.
    #[arg(long, default_value_t = 0.05)]
    pub from_hz: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 2.0)]
    pub to_hz: f64,
    /// Steering-wheel amplitude (angle input), deg.
    #[arg(long, default_value_t = 20.0)]
    pub amplitude_deg: f64,
    /// Steering-wheel torque amplitude (torque input), N m.
    #[arg(long, default_value_t = 1.5)]
    pub amplitude_n_m: f64,
    /// Sweep duration, s.
    #[arg(long, default_value_t = 30.0)]
    pub sweep_s: f64,
    /// Settling time before the sweep, s.
    #[arg(long, default_value_t = 3.0)]
    pub start_s: f64,
    /// Recorded time after the sweep, s.
    #[arg(long, default_value_t = 5.0)]
    pub tail_s: f64,
    /// The vehicle's parts.
    #[command(flatten)]
    pub parts: PartsArgs,
    /// Output folder for the CSV, JSON and plot files.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `truckdyn handling understeer`.
#[derive(Debug, clap::Args)]
pub struct UndersteerArgs {
    /// Scene file (a two-axle vehicle at speed for the bicycle comparison).
    pub scene: PathBuf,
    /// Steering-wheel rate of the ramp, deg/s.
    #[arg(long, default_value_t = 1.5)]
    pub rate_deg_s: f64,
    /// Ramp start (the vehicle settles before), s.
    #[arg(long, default_value_t = 3.0)]
    pub start_s: f64,
    /// Run length, s.
    #[arg(long, default_value_t = 30.0)]
    pub duration_s: f64,
    /// Largest lateral acceleration of the fit, m/s².
    #[arg(long, default_value_t = 1.0)]
    pub max_ay_m_s2: f64,
    /// The vehicle's parts.
    #[command(flatten)]
    pub parts: PartsArgs,
    /// Output folder for ramp.csv and understeer.json.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub(super) fn run(tool: &HandlingTool) -> Result<()> {
    match tool {
        HandlingTool::Frf(a) => frf(a),
        HandlingTool::Understeer(a) => understeer(a),
        HandlingTool::Brake(a) => brake(a),
        HandlingTool::LaneChange(a) => lane_change_cmd(a),
    }
}

fn lane_change_cmd(a: &LaneChangeArgs) -> Result<()> {
    let (mut scenes, parts) = a.parts.load_all(&a.scenes)?;
    for s in &mut scenes {
        if let Some(v) = a.speed_kmh {
            super::run::set_speed(s, v)?;
        }
        if let Some(d) = a.duration {
            super::run::set_duration(s, d)?;
        }
    }
    let t0 = std::time::Instant::now();
    let results: Vec<_> = scenes
        .par_iter()
        .zip(parts.par_iter())
        .map(|(s, p)| {
            let axle = p.semitrailer.as_ref().map(|_| a.trailer_axle.as_str());
            lane_change(s, p, axle, &mut |_| {})
        })
        .collect::<Result<_>>()?;
    eprintln!(
        "{} lane change(s) simulated in {:.2} s wall",
        results.len(),
        t0.elapsed().as_secs_f64()
    );
    println!("scene,speed_m_s,max_path_error_m,max_trailer_path_error_m,tractor_peak_ay_m_s2,trailer_peak_ay_m_s2,rearward_amplification,tractor_peak_yaw_rate_deg_s,max_articulation_deg,max_steering_wheel_deg,max_steering_torque_n_m,tractor_peak_ltr,trailer_peak_ltr,min_tyre_load_n,min_gate_clearance_m,gates_hit,gates_completed");
    for (p, (_, f)) in a.scenes.iter().zip(&results) {
        println!(
            "{},{:.3},{:.4},{:.4},{:.4},{:.4},{:.4},{:.3},{:.3},{:.2},{:.3},{:.3},{:.3},{:.0},{:.4},{},{}",
            stem(p),
            f.speed_m_s,
            f.max_path_error_m,
            f.max_trailer_path_error_m,
            f.tractor_peak_ay_m_s2,
            f.trailer_peak_ay_m_s2,
            f.rearward_amplification,
            f.tractor_peak_yaw_rate_deg_s,
            f.max_articulation_deg,
            f.max_steering_wheel_deg,
            f.max_steering_torque_n_m,
            f.tractor_peak_ltr,
            f.trailer_peak_ltr,
            f.min_tyre_load_n,
            f.min_gate_clearance_m,
            f.gates_hit,
            f.gates_completed
        );
        if f.gate_clearance_m.len() > f.gates_completed {
            eprintln!(
                "warning: {}: the vehicle passed {} of the track's {} gates before the run ended \
                 (lengthen run.duration_s): the clearances of the others are not final",
                p.display(),
                f.gates_completed,
                f.gate_clearance_m.len()
            );
        }
    }
    if let Some(dir) = &a.out {
        for (p, (rec, _)) in a.scenes.iter().zip(&results) {
            write_record(&dir.join(format!("lane_change_{}.csv", stem(p))), rec)?;
        }
        let figures: Vec<_> = results.iter().map(|r| &r.1).collect();
        write_json(&dir.join("lane_change.json"), &figures)?;
        eprintln!(
            "wrote lane_change_*.csv and lane_change.json in {}",
            dir.display()
        );
    }
    Ok(())
}

fn brake(a: &BrakeArgs) -> Result<()> {
    let test = BrakeTest {
        pressure_bar: a.pressure_bar,
        start_s: a.start_s,
        rise_s: a.rise_s,
        duration_s: a.duration_s,
        steer_rad: a.steer_deg.to_radians(),
        circuits: a
            .circuits
            .as_ref()
            .map(|c| c.split(',').map(|s| s.trim().to_string()).collect()),
        servo: a.parts.servo()?,
    };
    let (scenes, parts) = a.parts.load_all(&a.scenes)?;
    let t0 = std::time::Instant::now();
    let results: Vec<_> = scenes
        .par_iter()
        .zip(parts.par_iter())
        .map(|(s, p)| brake_test(s, p, &test, &mut |_| {}))
        .collect::<Result<_>>()?;
    eprintln!(
        "{} braking run(s) of {} s simulated in {:.2} s wall",
        results.len(),
        a.duration_s,
        t0.elapsed().as_secs_f64()
    );
    println!("scene,speed_at_brake_m_s,stopping_distance_m,stopping_time_s,mfdd_m_s2,peak_deceleration_m_s2,max_cab_pitch_deg,max_frame_pitch_deg,brake_steer_left_deg,brake_steer_right_deg,heading_change_deg,lateral_deviation_m,wheel_locked");
    for (p, (_, b)) in a.scenes.iter().zip(&results) {
        println!(
            "{},{:.3},{:.3},{:.3},{:.3},{:.3},{:.3},{:.3},{:.4},{:.4},{:.3},{:.3},{}",
            stem(p),
            b.speed_at_brake_m_s,
            b.stopping_distance_m,
            b.stopping_time_s,
            b.mfdd_m_s2,
            b.peak_deceleration_m_s2,
            b.max_cab_pitch_deg,
            b.max_frame_pitch_deg,
            b.brake_steer_deg[0],
            b.brake_steer_deg[1],
            b.heading_change_deg,
            b.lateral_deviation_m,
            b.wheel_locked
        );
    }
    if let Some(dir) = &a.out {
        for (p, (rec, _)) in a.scenes.iter().zip(&results) {
            write_record(&dir.join(format!("brake_{}.csv", stem(p))), rec)?;
        }
        let figures: Vec<_> = results.iter().map(|r| &r.1).collect();
        write_json(&dir.join("braking.json"), &figures)?;
        eprintln!("wrote brake_*.csv and braking.json in {}", dir.display());
    }
    Ok(())
}

/// Writes a run's record as CSV.
fn write_record(path: &Path, rec: &crate::sim::probes::Recorder) -> Result<()> {
    rec.write_csv(create_file(path)?)
        .map_err(|e| Error::Input(format!("{}: {e}", path.display())))
}

/// Writes a value as pretty JSON.
fn write_json<T: serde::Serialize + ?Sized>(path: &Path, value: &T) -> Result<()> {
    let text =
        serde_json::to_string_pretty(value).map_err(|e| Error::Computation(e.to_string()))?;
    create_file(path)?
        .write_all(text.as_bytes())
        .map_err(|e| Error::Input(format!("{}: {e}", path.display())))
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "scene".into())
}

fn frf(a: &FrfArgs) -> Result<()> {
    let (input, amplitude) = match a.input.as_str() {
        "steering_wheel_angle" => (
            crate::handling::steering_frf::SweepInput::Angle,
            a.amplitude_deg.to_radians(),
        ),
        "steering_wheel_torque" => (
            crate::handling::steering_frf::SweepInput::Torque,
            a.amplitude_n_m,
        ),
        other => {
            return Err(Error::Input(format!(
                "--input {other}: choose steering_wheel_angle or steering_wheel_torque"
            )))
        }
    };
    let sweep = SteeringSweep {
        input,
        from_hz: a.from_hz,
        to_hz: a.to_hz,
        amplitude_rad: amplitude,
        start_s: a.start_s,
        sweep_s: a.sweep_s,
        tail_s: a.tail_s,
        response: a.output.parse::<Response>()?,
        servo: a.parts.servo()?,
    };
    let (scenes, parts) = a.parts.load_all(&a.scenes)?;
    let t0 = std::time::Instant::now();
    let results: Vec<SteeringFrf> = scenes
        .par_iter()
        .zip(parts.par_iter())
        .map(|(s, p)| steering_frf(s, p, &sweep, &mut |_| {}).map(|r| r.1))
        .collect::<Result<_>>()?;
    eprintln!(
        "{} steering sweep(s) of {:.0} s simulated in {:.2} s wall",
        results.len(),
        sweep.start_s + sweep.sweep_s + sweep.tail_s,
        t0.elapsed().as_secs_f64()
    );
    let unit = sweep.response.gain_unit();
    let mut out = String::new();
    out.push_str(&format!(
        "scene,speed_m_s,delay_at_0_2_hz_s,max_delay_s,max_delay_freq_hz,steady_gain ({unit}),peak_gain ({unit}),peak_gain_freq_hz,max_knuckle_steer_0_1_hz_deg_deg,steering_ratio,mean_coherence\n"
    ));
    for (p, r) in a.scenes.iter().zip(&results) {
        let f = &r.figures;
        out.push_str(&format!(
            "{},{:.3},{:.4},{:.4},{:.3},{:.5},{:.5},{:.3},{:.5},{:.2},{:.4}\n",
            stem(p),
            r.speed_m_s,
            f.delay_at_0_2_hz_s,
            f.max_delay_s,
            f.max_delay_freq_hz,
            f.steady_gain,
            f.peak_gain,
            f.peak_gain_freq_hz,
            f.max_knuckle_steer_0_1_hz,
            r.steering_ratio,
            f.mean_coherence
        ));
    }
    print!("{out}");
    if let Some(dir) = &a.out {
        for (p, r) in a.scenes.iter().zip(&results) {
            let path = dir.join(format!("frf_{}.csv", stem(p)));
            create_file(&path)?
                .write_all(r.to_csv().as_bytes())
                .map_err(|e| Error::Input(format!("{}: {e}", path.display())))?;
        }
        write_json(&dir.join("frf.json"), &results)?;
        let mut gain = Panel {
            title: "Steering frequency response: gain".into(),
            x_label: "frequency (Hz)".into(),
            y_label: format!("{} per steering-wheel angle ({unit})", sweep_label(&sweep)),
            ..Default::default()
        };
        let mut delay = Panel {
            title: "Time delay −phase/(360 f)".into(),
            x_label: "frequency (Hz)".into(),
            y_label: "time delay (s)".into(),
            ..Default::default()
        };
        for (p, r) in a.scenes.iter().zip(&results) {
            gain.series.push(Series {
                name: stem(p),
                x: r.freq_hz.clone(),
                y: r.gain.clone(),
                dashed: false,
            });
            delay.series.push(Series {
                name: stem(p),
                x: r.freq_hz.clone(),
                y: r.time_delay_s.clone(),
                dashed: false,
            });
            if let (Some(g), Some(d)) = (&r.bicycle_gain, &r.bicycle_delay_s) {
                gain.series.push(Series {
                    name: format!("{} bicycle model", stem(p)),
                    x: r.freq_hz.clone(),
                    y: g.clone(),
                    dashed: true,
                });
                delay.series.push(Series {
                    name: format!("{} bicycle model", stem(p)),
                    x: r.freq_hz.clone(),
                    y: d.clone(),
                    dashed: true,
                });
            }
        }
        draw(&dir.join("frf.png"), &[gain, delay], 900, 800)?;
        eprintln!("wrote frf_*.csv, frf.json and frf.png in {}", dir.display());
    }
    Ok(())
}

fn sweep_label(s: &SteeringSweep) -> &'static str {
    match s.response {
        Response::CabYawRate => "cab yaw rate",
        Response::YawRate => "yaw rate",
        Response::LateralAcceleration => "lateral acceleration",
    }
}

fn understeer(a: &UndersteerArgs) -> Result<()> {
    let scene = Scene::load(&a.scene)?;
    let parts = a.parts.parts(&scene)?;
    let ramp = RampSteer {
        rate_rad_s: a.rate_deg_s.to_radians(),
        start_s: a.start_s,
        duration_s: a.duration_s,
        max_ay_m_s2: a.max_ay_m_s2,
        servo: a.parts.servo()?,
    };
    let t0 = std::time::Instant::now();
    let (rec, u) = ramp_steer(&scene, &parts, &ramp, &mut |_| {})?;
    eprintln!(
        "ramp steer of {} s simulated in {:.2} s wall; {} samples up to {:.2} m/s²",
        a.duration_s,
        t0.elapsed().as_secs_f64(),
        u.samples,
        u.ay_range_m_s2[1]
    );
    let rows = [
        (
            "understeer gradient (deg/g)",
            u.understeer_gradient_deg_g,
            u.bicycle_understeer_gradient_deg_g,
            u.bicycle_scrub_understeer_gradient_deg_g,
            u.bicycle_split_understeer_gradient_deg_g,
        ),
        (
            "front axle cornering compliance (deg/g)",
            u.front_compliance_deg_g,
            u.bicycle_front_compliance_deg_g,
            u.bicycle_scrub_front_compliance_deg_g,
            u.bicycle_split_front_compliance_deg_g,
        ),
        (
            "rear axle cornering compliance (deg/g)",
            u.rear_compliance_deg_g,
            u.bicycle_rear_compliance_deg_g,
            u.bicycle_scrub_rear_compliance_deg_g,
            u.bicycle_split_rear_compliance_deg_g,
        ),
        (
            "steering-wheel gradient (deg/g)",
            u.steering_wheel_gradient_deg_g,
            f64::NAN,
            f64::NAN,
            f64::NAN,
        ),
        (
            "effective steering ratio",
            u.steering_ratio,
            f64::NAN,
            f64::NAN,
            f64::NAN,
        ),
        (
            "rear axle steer (deg/g)",
            u.rear_axle_steer_deg_g,
            f64::NAN,
            f64::NAN,
            f64::NAN,
        ),
        (
            "rear axle roll relative to the road (deg/g)",
            u.axle_roll_gradients_deg_g[1],
            f64::NAN,
            f64::NAN,
            f64::NAN,
        ),
        (
            "roll gradient (deg/g)",
            u.roll_gradient_deg_g,
            f64::NAN,
            f64::NAN,
            f64::NAN,
        ),
        (
            "steering-wheel torque (N m/g)",
            u.steering_torque_n_m_g,
            f64::NAN,
            f64::NAN,
            f64::NAN,
        ),
    ];
    // bicycle: cornering stiffnesses and trails alone; bicycle_dual_scrub: with the twin
    // tyres' scrub moment at the run's speed; bicycle_dual_split: also the twins' load split on
    // the axle rolling as measured in the run (src/handling/bicycle.rs)
    println!("figure,multibody,bicycle,bicycle_dual_scrub,bicycle_dual_split");
    let cell = |x: f64| {
        if x.is_nan() {
            String::new()
        } else {
            format!("{x:.5}")
        }
    };
    for (name, m, b, s, p) in rows {
        println!("{name},{m:.5},{},{},{}", cell(b), cell(s), cell(p));
    }
    if let Some(dir) = &a.out {
        let (csv, json) = (dir.join("ramp.csv"), dir.join("understeer.json"));
        write_record(&csv, &rec)?;
        write_json(&json, &u)?;
        eprintln!("wrote {} and {}", csv.display(), json.display());
    }
    Ok(())
}
