//! The steering frequency response (Adams/Car's "steering frequency response", ISO 7401's
//! frequency-response method; the thesis's Figure 27): a logarithmic sine sweep of the
//! steering-wheel angle at the scene's speed, with every nonlinearity of the model, reduced as
//! the ratio of the record's Fourier transforms (`[frf]` with a rectangular window over the whole
//! record: the sweep starts and ends inside it).
//!
//! Outputs per frequency: the response's gain per steering-wheel angle, its phase, the time
//! delay −phase/(360 f) (phase in degrees, unwrapped), the coherence; the knuckles' steer angles
//! per steering-wheel angle. Figures: the delay at 0.2 Hz (the thesis's yaw-rate time delay),
//! the largest delay in the band, the largest knuckle steer over 0–1 Hz (the thesis's
//! knuckle-induced steer), the steady-state and peak gains.

use super::bicycle::Bicycle;
use super::{instrument, Servo, VehicleParts, PREFIX};

use crate::analysis::frf::{interpolate, time_delays, unwrap_deg};
use crate::error::{Error, Result};
use crate::scene::file::FrfSection;
use crate::scene::Scene;
use crate::sim::probes::Recorder;
use crate::sim::signal::{Signal, Sweep};
use serde::Serialize;

/// The response the delay figures are read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Response {
    /// The cab's yaw rate (its own z axis), the thesis's output.
    CabYawRate,
    /// The body's (tractor frame's) yaw rate.
    YawRate,
    /// The body's lateral acceleration at its origin (body axes).
    LateralAcceleration,
}

impl std::str::FromStr for Response {
    type Err = Error;
    fn from_str(s: &str) -> Result<Response> {
        match s {
            "cab_yaw_rate" => Ok(Response::CabYawRate),
            "yaw_rate" => Ok(Response::YawRate),
            "lateral_acceleration" => Ok(Response::LateralAcceleration),
            _ => Err(Error::Input(format!(
                "--output {s}: choose cab_yaw_rate, yaw_rate or lateral_acceleration"
            ))),
        }
    }
}

impl Response {
    fn column(&self) -> String {
        match self {
            Response::CabYawRate => format!("{PREFIX}_cab_z_rad_s"),
            Response::YawRate => format!("{PREFIX}_yaw_z_rad_s"),
            Response::LateralAcceleration => format!("{PREFIX}_ay_y_m_s2"),
        }
    }

    /// The gain's unit.
    pub fn gain_unit(&self) -> &'static str {
        match self {
            Response::LateralAcceleration => "m/s² per rad",
            _ => "1/s",
        }
    }
}

/// What the sweep drives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SweepInput {
    /// The steering-wheel angle through the servo (the driver's hands), amplitude rad.
    Angle,
    /// A torque on the steering wheel (the thesis's input on the steering gear), amplitude
    /// N m, the wheel otherwise free; the responses are then divided by the measured
    /// steering-wheel angle's, so that the figures stay per steering-wheel angle.
    Torque,
}

/// The sweep.
#[derive(Debug, Clone, Copy)]
pub struct SteeringSweep {
    /// The input.
    pub input: SweepInput,
    /// Lowest frequency, Hz.
    pub from_hz: f64,
    /// Highest frequency, Hz.
    pub to_hz: f64,
    /// Amplitude: steering-wheel angle (rad) or torque (N m).
    pub amplitude_rad: f64,
    /// Sweep start, s (the vehicle settles at speed before).
    pub start_s: f64,
    /// Sweep duration, s.
    pub sweep_s: f64,
    /// Recorded time after the sweep (the response dies out), s.
    pub tail_s: f64,
    /// The response of the delay figures.
    pub response: Response,
    /// The steering-wheel servo.
    pub servo: Servo,
}

impl Default for SteeringSweep {
    /// 0.05–2 Hz in 30 s after 3 s of settling, 5 s tail, 20° at the steering wheel (about 1°
    /// at the road wheels, as the thesis's input), the cab's yaw rate.
    fn default() -> Self {
        SteeringSweep {
            input: SweepInput::Angle,
            from_hz: 0.05,
            to_hz: 2.0,
            amplitude_rad: 20f64.to_radians(),
            start_s: 3.0,
            sweep_s: 30.0,
            tail_s: 5.0,
            response: Response::CabYawRate,
            servo: Servo::default(),
        }
    }
}

/// One scene's steering frequency response.
#[derive(Debug, Clone, Serialize)]
pub struct SteeringFrf {
    /// The scene file.
    pub scene: String,
    /// Forward speed (mean over the sweep), m/s.
    pub speed_m_s: f64,
    /// The response column.
    pub response: String,
    /// Frequencies, Hz.
    pub freq_hz: Vec<f64>,
    /// |response / steering-wheel angle|.
    pub gain: Vec<f64>,
    /// Phase, degrees (unwrapped from the lowest frequency).
    pub phase_deg: Vec<f64>,
    /// −phase/(360 f), s.
    pub time_delay_s: Vec<f64>,
    /// Coherence γ².
    pub coherence: Vec<f64>,
    /// |knuckle steer / steering-wheel angle|, left and right.
    pub knuckle_gain: [Vec<f64>; 2],
    /// The bicycle model's yaw-rate gain per steering-wheel angle (through `steering_ratio`),
    /// when the vehicle has two axles.
    pub bicycle_gain: Option<Vec<f64>>,
    /// The bicycle model's delay, s.
    pub bicycle_delay_s: Option<Vec<f64>>,
    /// Steering-wheel angle per road-wheel angle used for the bicycle curves (the
    /// lowest-frequency knuckle gain's inverse).
    pub steering_ratio: f64,
    /// The figures.
    pub figures: FrfFigures,
}

/// The thesis's figures and the usual ones.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FrfFigures {
    /// Time delay at 0.2 Hz (interpolated), s.
    pub delay_at_0_2_hz_s: f64,
    /// Largest delay in the band, s.
    pub max_delay_s: f64,
    /// Its frequency, Hz.
    pub max_delay_freq_hz: f64,
    /// Gain at the lowest frequency.
    pub steady_gain: f64,
    /// Largest gain.
    pub peak_gain: f64,
    /// Its frequency, Hz.
    pub peak_gain_freq_hz: f64,
    /// Largest knuckle steer per steering-wheel angle over 0–1 Hz (either side), deg/deg.
    pub max_knuckle_steer_0_1_hz: f64,
    /// Mean coherence over the band.
    pub mean_coherence: f64,
}

/// Runs the sweep on `scene` and reduces it.
pub fn steering_frf(
    scene: &Scene,
    parts: &VehicleParts,
    sweep: &SteeringSweep,
    progress: &mut dyn FnMut(f64),
) -> Result<(Recorder, SteeringFrf)> {
    if !(sweep.from_hz > 0.0
        && sweep.to_hz > sweep.from_hz
        && sweep.amplitude_rad > 0.0
        && sweep.sweep_s > 0.0
        && sweep.start_s >= 0.0
        && sweep.tail_s >= 0.0)
    {
        return Err(Error::Input(format!(
            "steering sweep: need 0 < from_hz ({}) < to_hz ({}), a positive amplitude ({} rad) and \
             sweep time ({} s), non-negative start and tail",
            sweep.from_hz, sweep.to_hz, sweep.amplitude_rad, sweep.sweep_s
        )));
    }
    if sweep.response == Response::CabYawRate && parts.cab.is_none() {
        return Err(Error::Input(
            "--output cab_yaw_rate: the model has no cab link; use yaw_rate".into(),
        ));
    }
    let mut sc = scene.clone();
    sc.spec.run.duration_s = sweep.start_s + sweep.sweep_s + sweep.tail_s;
    let dt = sc.spec.solver.dt_s;
    // Rows at 10 ms (or the step): 50 Hz Nyquist, far above the band.
    let k = (0.01 / dt).round().max(1.0);
    sc.spec.run.output_dt_s = Some(k * dt);
    let chirp = Signal::Chirp {
        amplitude: sweep.amplitude_rad,
        from_hz: sweep.from_hz,
        to_hz: sweep.to_hz,
        start_s: sweep.start_s,
        duration_s: sweep.sweep_s,
        sweep: Sweep::Log,
        fade_s: (0.1 * sweep.sweep_s)
            .min(1.0 / sweep.from_hz)
            .min(0.5 * sweep.sweep_s),
    };
    let input = match sweep.input {
        SweepInput::Angle => instrument(&mut sc, parts, chirp, sweep.servo),
        SweepInput::Torque => {
            sc.spec
                .inputs
                .push(crate::scene::file::InputSection::JointTorque {
                    joint: parts.steering_joint.clone(),
                    signal: chirp,
                });
            crate::handling::add_probes(&mut sc, parts);
            sc.spec.inputs.len() - 1
        }
    };
    let response = sweep.response.column();
    let knuckles = [
        format!("{PREFIX}_knuckle_left_yaw_rad"),
        format!("{PREFIX}_knuckle_right_yaw_rad"),
    ];
    sc.spec.frf = Some(FrfSection {
        input,
        per: 1.0,
        columns: vec![
            response.clone(),
            knuckles[0].clone(),
            knuckles[1].clone(),
            format!("{PREFIX}_steering_wheel_rad"),
        ],
        from_hz: sweep.from_hz,
        to_hz: sweep.to_hz,
        segment_s: 0.0,
        window: "rect".into(),
        from_s: 0.0,
        delay_at_hz: Some(0.2),
    });
    let rec = sc.run(progress)?;
    let table = sc
        .frf(&rec)?
        .ok_or_else(|| Error::Computation("steering sweep: no frequency response".into()))?;
    let f = table.freq_hz.clone();
    // With the torque input every response is divided by the steering-wheel angle's (gain
    // ratio, phase difference): the figures stay per steering-wheel angle.
    let mut table = table;
    if sweep.input == SweepInput::Torque {
        let sw = table.responses[3].clone();
        for r in table.responses.iter_mut().take(3) {
            for k in 0..r.gain.len() {
                r.gain[k] /= sw.gain[k];
                r.phase_deg[k] =
                    (r.phase_deg[k] - sw.phase_deg[k] + 180.0).rem_euclid(360.0) - 180.0;
            }
            r.figures.mean_coherence =
                r.coherence.iter().sum::<f64>() / r.coherence.len().max(1) as f64;
        }
    }
    let main = &table.responses[0];
    let phase = unwrap_deg(&main.phase_deg);
    let delay = time_delays(&f, &phase);
    let knuckle_gain = [
        table.responses[1].gain.clone(),
        table.responses[2].gain.clone(),
    ];
    let mean_steer: Vec<f64> = knuckle_gain[0]
        .iter()
        .zip(&knuckle_gain[1])
        .map(|(a, b)| 0.5 * (a + b))
        .collect();
    let steering_ratio = 1.0 / mean_steer[0];
    let u = crate::handling::column(&rec, &format!("{PREFIX}_speed_x_m_s"))?;
    let t = crate::handling::column(&rec, "t_s")?;
    let during: Vec<f64> = t
        .iter()
        .zip(&u)
        .filter(|(ti, _)| **ti >= sweep.start_s && **ti <= sweep.start_s + sweep.sweep_s)
        .map(|(_, v)| *v)
        .collect();
    let speed = during.iter().sum::<f64>() / during.len().max(1) as f64;
    // The bicycle reference (two-axle vehicles, yaw-rate responses).
    let g = sc.spec.solver.gravity_m_s2[2].abs();
    let bicycle = match sweep.response {
        Response::LateralAcceleration => None,
        _ => Bicycle::from_model(&sc.model, if g > 0.0 { g } else { 9.81 }, speed).ok(),
    };
    let (bicycle_gain, bicycle_delay_s) = match bicycle {
        Some(b) => {
            let h: Vec<_> = f
                .iter()
                .map(|&fr| b.yaw_rate_response(speed, fr) / steering_ratio)
                .collect();
            let ph = unwrap_deg(&h.iter().map(|z| z.arg().to_degrees()).collect::<Vec<_>>());
            (
                Some(h.iter().map(|z| z.norm()).collect()),
                Some(ph.iter().zip(&f).map(|(p, fr)| -p / (360.0 * fr)).collect()),
            )
        }
        None => (None, None),
    };
    let (kmax, kdelay) =
        delay.iter().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |b, (k, &d)| if d > b.1 { (k, d) } else { b },
        );
    let (gmax, gpeak) =
        main.gain.iter().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |b, (k, &g)| if g > b.1 { (k, g) } else { b },
        );
    let max_knuckle = f
        .iter()
        .enumerate()
        .filter(|(_, fr)| **fr <= 1.0)
        .map(|(k, _)| knuckle_gain[0][k].max(knuckle_gain[1][k]))
        .fold(0.0, f64::max);
    let figures = FrfFigures {
        delay_at_0_2_hz_s: interpolate(&f, &delay, 0.2),
        max_delay_s: kdelay,
        max_delay_freq_hz: f[kmax],
        steady_gain: main.gain[0],
        peak_gain: gpeak,
        peak_gain_freq_hz: f[gmax],
        max_knuckle_steer_0_1_hz: max_knuckle,
        mean_coherence: main.figures.mean_coherence,
    };
    Ok((
        rec,
        SteeringFrf {
            scene: scene.file.clone(),
            speed_m_s: speed,
            response,
            freq_hz: f,
            gain: main.gain.clone(),
            phase_deg: phase,
            time_delay_s: delay,
            coherence: main.coherence.clone(),
            knuckle_gain,
            bicycle_gain,
            bicycle_delay_s,
            steering_ratio,
            figures,
        },
    ))
}

impl SteeringFrf {
    /// CSV: `freq_hz, gain, phase_deg, time_delay_s, coherence, knuckle_left_gain,
    /// knuckle_right_gain` and, for two-axle vehicles, `bicycle_gain, bicycle_time_delay_s`.
    pub fn to_csv(&self) -> String {
        use std::fmt::Write;
        let mut s = String::from(
            "freq_hz,gain,phase_deg,time_delay_s,coherence,knuckle_left_gain,knuckle_right_gain",
        );
        if self.bicycle_gain.is_some() {
            s.push_str(",bicycle_gain,bicycle_time_delay_s");
        }
        s.push('\n');
        for k in 0..self.freq_hz.len() {
            let _ = write!(
                s,
                "{:.6},{:.6e},{:.4},{:.6e},{:.5},{:.6e},{:.6e}",
                self.freq_hz[k],
                self.gain[k],
                self.phase_deg[k],
                self.time_delay_s[k],
                self.coherence[k],
                self.knuckle_gain[0][k],
                self.knuckle_gain[1][k]
            );
            if let (Some(g), Some(d)) = (&self.bicycle_gain, &self.bicycle_delay_s) {
                let _ = write!(s, ",{:.6e},{:.6e}", g[k], d[k]);
            }
            s.push('\n');
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phase_unwraps_and_interpolates() {
        let p = unwrap_deg(&[-10.0, -170.0, 170.0, 100.0]);
        assert_eq!(p, vec![-10.0, -170.0, -190.0, -260.0]);
        assert!((interpolate(&[0.1, 0.3], &[1.0, 3.0], 0.2) - 2.0).abs() < 1e-12);
        assert!(interpolate(&[0.1, 0.3], &[1.0, 3.0], 0.5).is_nan());
    }
}
