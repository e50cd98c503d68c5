//! Straight-line and in-curve braking: a brake-pressure step on the scene's vehicle (no speed
//! controller), the steering wheel held at a fixed angle by the servo.
//!
//! Figures: the stopping distance and time from the pressure step to standstill (the body
//! origin's horizontal speed below 0.1 m/s; distances along its path), the mean fully developed deceleration (ECE R13: between 0.8 and 0.1 of the
//! speed at the step, d = (v_b² − v_e²)/(2 (s_e − s_b))), the peak deceleration, the largest cab
//! (and frame) pitch change (nose down positive, ISO 8855), the brake steer (the largest change
//! of each knuckle's steer relative to the frame with the steering wheel held), the heading
//! change and the lateral deviation of the frame's origin from its path at the step, and whether
//! a front or rear wheel locked.

use super::{column, instrument, probe, Servo, VehicleParts, PREFIX};
use crate::error::{Error, Result};
use crate::scene::file::InputSection;
use crate::scene::Scene;
use crate::sim::probes::Recorder;
use crate::sim::signal::Signal;
use serde::Serialize;

/// The braking manoeuvre.
#[derive(Debug, Clone)]
pub struct BrakeTest {
    /// Brake pressure after the step, bar.
    pub pressure_bar: f64,
    /// Time of the step, s.
    pub start_s: f64,
    /// Rise time of the pressure (half-cosine), s.
    pub rise_s: f64,
    /// Run length, s.
    pub duration_s: f64,
    /// Steering-wheel angle held throughout (braking in a curve), rad; reached over the first
    /// second.
    pub steer_rad: f64,
    /// Brake circuits (None: every brake).
    pub circuits: Option<Vec<String>>,
    /// The steering-wheel servo.
    pub servo: Servo,
}

/// The braking figures.
#[derive(Debug, Clone, Serialize)]
pub struct Braking {
    /// Speed at the pressure step, m/s.
    pub speed_at_brake_m_s: f64,
    /// Distance from the step to standstill, m (NaN if the run ends before).
    pub stopping_distance_m: f64,
    /// Time from the step to standstill, s (NaN if the run ends before).
    pub stopping_time_s: f64,
    /// Mean fully developed deceleration (ECE R13), m/s².
    pub mfdd_m_s2: f64,
    /// Peak deceleration (of the speed along the path, 0.1 s mean), m/s².
    pub peak_deceleration_m_s2: f64,
    /// Largest cab pitch change from the step, deg (nose down positive; NaN without a cab).
    pub max_cab_pitch_deg: f64,
    /// Largest frame pitch change, deg.
    pub max_frame_pitch_deg: f64,
    /// Largest change of the left and right knuckle steer relative to the frame, deg.
    pub brake_steer_deg: [f64; 2],
    /// Heading change from the step to standstill (or the end), deg.
    pub heading_change_deg: f64,
    /// Lateral deviation of the frame origin from the straight line of its heading at the
    /// step, at standstill (or the end), m (positive left).
    pub lateral_deviation_m: f64,
    /// A front or rear tyre's wheel stood still while the vehicle moved faster than 1 m/s.
    pub wheel_locked: bool,
}

/// Runs the braking manoeuvre on `scene` (its speed controller removed) and reduces it.
pub fn brake_test(
    scene: &Scene,
    parts: &VehicleParts,
    test: &BrakeTest,
    progress: &mut dyn FnMut(f64),
) -> Result<(Recorder, Braking)> {
    if !(test.pressure_bar > 0.0
        && test.start_s >= 0.0
        && test.rise_s >= 0.0
        && test.duration_s > test.start_s + test.rise_s)
    {
        return Err(Error::Input(format!(
            "braking: the pressure ({} bar) must be positive and the run ({} s) longer than the \
             step ({} s) and its rise ({} s)",
            test.pressure_bar, test.duration_s, test.start_s, test.rise_s
        )));
    }
    let mut sc = scene.clone();
    sc.spec.run.duration_s = test.duration_s;
    if let Some(v) = sc.spec.vehicle.as_mut() {
        v.speed_control = None;
    }
    sc.spec.inputs.push(InputSection::BrakePressure {
        signal: Signal::Step {
            time_s: test.start_s,
            value: test.pressure_bar,
            before: 0.0,
            rise_s: test.rise_s,
        },
        circuits: test.circuits.clone(),
    });
    instrument(
        &mut sc,
        parts,
        Signal::Step {
            time_s: 0.0,
            value: test.steer_rad,
            before: 0.0,
            rise_s: 1.0,
        },
        test.servo,
    );
    sc.spec.probes.push(probe(
        &format!("{PREFIX}_position"),
        "position",
        &parts.body,
    ));
    let mut v = probe(&format!("{PREFIX}_velocity"), "velocity", &parts.body);
    v.axes = Some("xy".into());
    sc.spec.probes.push(v);
    if let Some(c) = &parts.cab {
        sc.spec
            .probes
            .push(probe(&format!("{PREFIX}_cab"), "attitude", c));
    }
    let rec = sc.run(progress)?;
    let b = braking(&rec, parts, test)?;
    Ok((rec, b))
}

/// Reduces a recorded braking run (columns of [`brake_test`]).
pub fn braking(rec: &Recorder, parts: &VehicleParts, test: &BrakeTest) -> Result<Braking> {
    let c = |n: &str| column(rec, &format!("{PREFIX}_{n}"));
    let t = column(rec, "t_s")?;
    // The speed along the path (the horizontal velocity's magnitude: a jack-knifing tractor's
    // forward speed in its own axes falls faster than the vehicle slows).
    let (vx, vy) = (c("velocity_x_m_s")?, c("velocity_y_m_s")?);
    let u: Vec<f64> = vx.iter().zip(&vy).map(|(a, b)| a.hypot(*b)).collect();
    let (px, py) = (c("position_x_m")?, c("position_y_m")?);
    let yaw = c("body_yaw_rad")?;
    let pitch = c("body_pitch_rad")?;
    let cab_pitch = match parts.cab {
        Some(_) => Some(c("cab_pitch_rad")?),
        None => None,
    };
    let (kl, kr) = (c("knuckle_left_yaw_rad")?, c("knuckle_right_yaw_rad")?);
    let omegas = [
        c("tyre_front_left_omega_rad_s")?,
        c("tyre_front_right_omega_rad_s")?,
        c("tyre_rear_left_omega_rad_s")?,
        c("tyre_rear_right_omega_rad_s")?,
    ];
    let i0 = t
        .iter()
        .position(|&x| x >= test.start_s)
        .ok_or_else(|| Error::Computation("braking: the run ends before the brake step".into()))?;
    let v0 = u[i0];
    let stop = (i0..t.len()).find(|&i| u[i] < 0.1);
    let end = stop.unwrap_or(t.len() - 1);
    // Distance along the path: the integral of the forward speed.
    let mut s = vec![0.0; t.len()];
    for i in i0 + 1..t.len() {
        s[i] = s[i - 1] + 0.5 * (u[i] + u[i - 1]) * (t[i] - t[i - 1]);
    }
    let cross = |frac: f64| (i0..=end).find(|&i| u[i] <= frac * v0);
    let mfdd = match (cross(0.8), cross(0.1)) {
        (Some(b), Some(e)) if s[e] > s[b] => (u[b] * u[b] - u[e] * u[e]) / (2.0 * (s[e] - s[b])),
        _ => f64::NAN,
    };
    // Peak deceleration from the speed's 0.1 s differences.
    let dt = if t.len() > 1 { t[1] - t[0] } else { 1.0 };
    let w = ((0.1 / dt).round() as usize).max(1);
    let peak = (i0..end.saturating_sub(w))
        .map(|i| -(u[i + w] - u[i]) / (t[i + w] - t[i]))
        .fold(0.0, f64::max);
    let max_change = |v: &[f64]| {
        (i0..=end)
            .map(|i| v[i] - v[i0])
            .fold(0.0f64, |m, x| if x.abs() > m.abs() { x } else { m })
    };
    let heading = yaw[end] - yaw[i0];
    let (dx, dy) = (px[end] - px[i0], py[end] - py[i0]);
    let lateral = -yaw[i0].sin() * dx + yaw[i0].cos() * dy;
    let locked = (i0..=end).any(|i| u[i] > 1.0 && omegas.iter().any(|w| w[i].abs() < 0.05));
    Ok(Braking {
        speed_at_brake_m_s: v0,
        stopping_distance_m: stop.map(|e| s[e]).unwrap_or(f64::NAN),
        stopping_time_s: stop.map(|e| t[e] - t[i0]).unwrap_or(f64::NAN),
        mfdd_m_s2: mfdd,
        peak_deceleration_m_s2: peak,
        max_cab_pitch_deg: cab_pitch
            .map(|p| max_change(&p).to_degrees())
            .unwrap_or(f64::NAN),
        max_frame_pitch_deg: max_change(&pitch).to_degrees(),
        brake_steer_deg: [max_change(&kl).to_degrees(), max_change(&kr).to_degrees()],
        heading_change_deg: heading.to_degrees(),
        lateral_deviation_m: lateral,
        wheel_locked: locked,
    })
}
