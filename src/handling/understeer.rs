//! Steady-state cornering from a constant-speed ramp steer (ISO 4138's "constant speed,
//! variable steer" method; SAE J266's understeer gradient).
//!
//! The steering-wheel angle rises at a constant slow rate while the speed controller holds
//! the speed; every recorded sample is taken as a steady state. With a_y = u r (forward speed
//! times yaw rate: the steady lateral acceleration), κ = r/u the path curvature, δ_f the mean
//! front road-wheel angle and δ_r the rear axle's steer (both relative to the body), the
//! figures are least-squares slopes over the samples with 0 < a_y ≤ the limit (the linear
//! range):
//!
//! - understeer gradient K = d(δ_f − δ_r − L κ)/d(a_y) (road-wheel angles: the tyres' part,
//!   = the front less the rear cornering compliance),
//! - each axle's cornering compliance D = d(mean slip angle)/d(a_y),
//! - the steering-wheel gradient dδ_sw/d(a_y) (what the driver adds per g, all compliances
//!   and roll steer included), the effective steering ratio dδ_sw/dδ_f, the roll gradient and
//!   the steering-torque gradient;
//!
//! beside the [`Bicycle`] model of the same vehicle.

use super::bicycle::Bicycle;
use super::{column, instrument, slope, Servo, VehicleParts, PREFIX};
use crate::error::{Error, Result};
use crate::scene::Scene;
use crate::sim::probes::Recorder;
use crate::sim::signal::Signal;
use serde::Serialize;

/// The ramp steer.
#[derive(Debug, Clone, Copy)]
pub struct RampSteer {
    /// Steering-wheel rate, rad/s.
    pub rate_rad_s: f64,
    /// Start of the ramp, s (the vehicle settles before).
    pub start_s: f64,
    /// Run length, s.
    pub duration_s: f64,
    /// Largest lateral acceleration of the fit, m/s².
    pub max_ay_m_s2: f64,
    /// The steering-wheel servo.
    pub servo: Servo,
}

/// Gradients per g (9.81 m/s²) as engineers quote them, multibody and bicycle.
#[derive(Debug, Clone, Serialize)]
pub struct Understeer {
    /// Samples in the fit.
    pub samples: usize,
    /// Their lateral-acceleration range, m/s².
    pub ay_range_m_s2: [f64; 2],
    /// Forward speed (mean over the fit), m/s.
    pub speed_m_s: f64,
    /// K from the road-wheel angles, deg/g.
    pub understeer_gradient_deg_g: f64,
    /// Front axle cornering compliance, deg/g.
    pub front_compliance_deg_g: f64,
    /// Rear axle cornering compliance, deg/g.
    pub rear_compliance_deg_g: f64,
    /// dδ_sw/d(a_y), steering-wheel deg per g.
    pub steering_wheel_gradient_deg_g: f64,
    /// dδ_sw/dδ_f.
    pub steering_ratio: f64,
    /// The rear axle's steer relative to the body per g, deg/g (its roll steer; positive to
    /// the left).
    pub rear_axle_steer_deg_g: f64,
    /// Body roll per g, deg/g (positive: left side up).
    pub roll_gradient_deg_g: f64,
    /// Steering-wheel torque per g, N m/g (NaN without a steering gear).
    pub steering_torque_n_m_g: f64,
    /// The bicycle model's K from the cornering stiffnesses and trails alone, deg/g.
    pub bicycle_understeer_gradient_deg_g: f64,
    /// The bicycle model's front compliance, deg/g.
    pub bicycle_front_compliance_deg_g: f64,
    /// The bicycle model's rear compliance, deg/g.
    pub bicycle_rear_compliance_deg_g: f64,
    /// The bicycle model's K with the twin tyres' scrub at the run's speed, deg/g.
    pub bicycle_scrub_understeer_gradient_deg_g: f64,
    /// Its front compliance with the scrub, deg/g.
    pub bicycle_scrub_front_compliance_deg_g: f64,
    /// Its rear compliance with the scrub, deg/g.
    pub bicycle_scrub_rear_compliance_deg_g: f64,
    /// The front and rear axles' roll relative to the road per g, deg/g (positive: the
    /// right-hand side down; the front's as the knuckles' mean roll, which on a steered axle
    /// includes their steer camber, the rear's as the rear axle link's; 0 without one): what
    /// the twin tyres' load split takes from the run.
    pub axle_roll_gradients_deg_g: [f64; 2],
    /// The bicycle model's K with the scrub and the twin tyres' load split at the run's axle
    /// roll gradients, deg/g.
    pub bicycle_split_understeer_gradient_deg_g: f64,
    /// Its front compliance, deg/g.
    pub bicycle_split_front_compliance_deg_g: f64,
    /// Its rear compliance, deg/g.
    pub bicycle_split_rear_compliance_deg_g: f64,
    /// The bicycle model itself (mass, inertia, axle positions, cornering stiffnesses, trails).
    pub bicycle: Option<Bicycle>,
}

/// Degrees per g of a gradient in rad/(m/s²).
fn deg_g(x: f64, g: f64) -> f64 {
    x.to_degrees() * g
}

/// Runs the ramp steer on `scene` (its vehicle, speed and road) and reduces it.
pub fn ramp_steer(
    scene: &Scene,
    parts: &VehicleParts,
    ramp: &RampSteer,
    progress: &mut dyn FnMut(f64),
) -> Result<(Recorder, Understeer)> {
    if !(ramp.rate_rad_s > 0.0 && ramp.duration_s > ramp.start_s && ramp.max_ay_m_s2 > 0.0) {
        return Err(Error::Input(format!(
            "ramp steer: the rate ({} rad/s) and the lateral-acceleration limit ({} m/s²) must be \
             positive and the duration ({} s) longer than the start ({} s)",
            ramp.rate_rad_s, ramp.max_ay_m_s2, ramp.duration_s, ramp.start_s
        )));
    }
    let mut sc = scene.clone();
    sc.spec.run.duration_s = ramp.duration_s;
    instrument(
        &mut sc,
        parts,
        Signal::Ramp {
            rate: ramp.rate_rad_s,
            start_s: ramp.start_s,
        },
        ramp.servo,
    );
    let rec = sc.run(progress)?;
    let g = sc.spec.solver.gravity_m_s2[2].abs();
    let g = if g > 0.0 { g } else { 9.81 };
    let speed = sc
        .spec
        .vehicle
        .as_ref()
        .and_then(|v| v.speed_m_s)
        .unwrap_or(20.0);
    let bicycle = Bicycle::from_model(&sc.model, g, speed).ok();
    let u = understeer(&rec, parts, ramp, g, bicycle)?;
    Ok((rec, u))
}

/// Reduces a recorded ramp steer (columns of [`instrument`]).
pub fn understeer(
    rec: &Recorder,
    parts: &VehicleParts,
    ramp: &RampSteer,
    g: f64,
    bicycle: Option<Bicycle>,
) -> Result<Understeer> {
    let c = |n: &str| column(rec, &format!("{PREFIX}_{n}"));
    let t = column(rec, "t_s")?;
    let u = c("speed_x_m_s")?;
    let r = c("yaw_z_rad_s")?;
    let kl = c("knuckle_left_yaw_rad")?;
    let kr = c("knuckle_right_yaw_rad")?;
    let sw = c("steering_wheel_rad")?;
    let roll = c("body_roll_rad")?;
    let (rear, rear_roll) = match parts.rear_axle {
        Some(_) => (c("rear_axle_yaw_rad")?, Some(c("rear_axle_roll_rad")?)),
        None => (vec![0.0; t.len()], None),
    };
    let (kl_roll, kr_roll) = (c("knuckle_left_roll_rad")?, c("knuckle_right_roll_rad")?);
    let slip = |n: &str| c(&format!("tyre_{n}_slip_angle_rad"));
    let (sfl, sfr, srl, srr) = (
        slip("front_left")?,
        slip("front_right")?,
        slip("rear_left")?,
        slip("rear_right")?,
    );
    let torque = match parts.steering_gear {
        Some(_) => Some(c("gear_torque_n_m")?),
        None => None,
    };
    let l = bicycle.map(|b| b.wheelbase()).unwrap_or(f64::NAN);
    // The static offsets (toe, ply steer) at the ramp's start.
    let i0 = t.iter().position(|&x| x >= ramp.start_s).unwrap_or(0);
    let at = |v: &[f64], i: usize| v[i];
    let pick: Vec<usize> = (0..t.len())
        .filter(|&i| {
            let ay = u[i] * r[i];
            t[i] > ramp.start_s + 1.0 && ay > 0.0 && ay <= ramp.max_ay_m_s2
        })
        .collect();
    if pick.len() < 10 {
        return Err(Error::Computation(format!(
            "ramp steer: only {} samples between 0 and {} m/s² of lateral acceleration after \
             the ramp's first second; lengthen the run or raise the rate",
            pick.len(),
            ramp.max_ay_m_s2
        )));
    }
    let ay: Vec<f64> = pick.iter().map(|&i| u[i] * r[i]).collect();
    let series = |f: &dyn Fn(usize) -> f64| -> Vec<f64> { pick.iter().map(|&i| f(i)).collect() };
    let df = |i: usize| 0.5 * (kl[i] + kr[i]) - 0.5 * (at(&kl, i0) + at(&kr, i0));
    let dr = |i: usize| rear[i] - rear[i0];
    let k_path = series(&|i| df(i) - dr(i) - l * r[i] / u[i]);
    // Slip angles in the vehicle convention (positive for a force to the left).
    let af = series(&|i| -0.5 * (sfl[i] + sfr[i] - sfl[i0] - sfr[i0]));
    let ar = series(&|i| -0.5 * (srl[i] + srr[i] - srl[i0] - srr[i0]));
    let sws = series(&|i| sw[i] - sw[i0]);
    let dfs = series(&|i| df(i));
    let k = slope(&ay, &k_path);
    let bic = bicycle.map(|b| (b.understeer_gradient(), b.axle_compliances()));
    let speed = pick.iter().map(|&i| u[i]).sum::<f64>() / pick.len() as f64;
    let scrub = bicycle.map(|b| {
        (
            b.understeer_gradient_at(speed),
            b.axle_compliances_at(speed),
        )
    });
    // Relative to the road (flat under a ramp steer): the body's roll plus the axle's relative
    // to the body (small angles).
    let body_roll = |i: usize| roll[i] - roll[i0];
    let axle_roll = [
        slope(
            &ay,
            &series(&|i| {
                body_roll(i) + 0.5 * (kl_roll[i] + kr_roll[i] - kl_roll[i0] - kr_roll[i0])
            }),
        ),
        match &rear_roll {
            Some(r) => slope(&ay, &series(&|i| body_roll(i) + r[i] - r[i0])),
            None => 0.0,
        },
    ];
    let split = bicycle.map(|b| {
        (
            b.understeer_gradient_with(speed, axle_roll),
            b.axle_compliances_with(speed, axle_roll),
        )
    });
    Ok(Understeer {
        samples: pick.len(),
        ay_range_m_s2: [
            ay.iter().cloned().fold(f64::INFINITY, f64::min),
            ay.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        ],
        speed_m_s: speed,
        understeer_gradient_deg_g: deg_g(k, g),
        front_compliance_deg_g: deg_g(slope(&ay, &af), g),
        rear_compliance_deg_g: deg_g(slope(&ay, &ar), g),
        steering_wheel_gradient_deg_g: deg_g(slope(&ay, &sws), g),
        steering_ratio: slope(&dfs, &sws),
        rear_axle_steer_deg_g: deg_g(slope(&ay, &series(&|i| dr(i))), g),
        roll_gradient_deg_g: deg_g(slope(&ay, &series(&|i| roll[i] - roll[i0])), g),
        steering_torque_n_m_g: match &torque {
            Some(tq) => slope(&ay, &series(&|i| tq[i] - tq[i0])) * g,
            None => f64::NAN,
        },
        bicycle_understeer_gradient_deg_g: bic.map(|b| deg_g(b.0, g)).unwrap_or(f64::NAN),
        bicycle_front_compliance_deg_g: bic.map(|b| deg_g(b.1 .0, g)).unwrap_or(f64::NAN),
        bicycle_rear_compliance_deg_g: bic.map(|b| deg_g(b.1 .1, g)).unwrap_or(f64::NAN),
        bicycle_scrub_understeer_gradient_deg_g: scrub.map(|b| deg_g(b.0, g)).unwrap_or(f64::NAN),
        bicycle_scrub_front_compliance_deg_g: scrub.map(|b| deg_g(b.1 .0, g)).unwrap_or(f64::NAN),
        bicycle_scrub_rear_compliance_deg_g: scrub.map(|b| deg_g(b.1 .1, g)).unwrap_or(f64::NAN),
        axle_roll_gradients_deg_g: axle_roll.map(|x| deg_g(x, g)),
        bicycle_split_understeer_gradient_deg_g: split.map(|b| deg_g(b.0, g)).unwrap_or(f64::NAN),
        bicycle_split_front_compliance_deg_g: split.map(|b| deg_g(b.1 .0, g)).unwrap_or(f64::NAN),
        bicycle_split_rear_compliance_deg_g: split.map(|b| deg_g(b.1 .1, g)).unwrap_or(f64::NAN),
        bicycle,
    })
}
