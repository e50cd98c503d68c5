//! The study objectives: what a variant is judged by, from the kinematic and compliance
//! sweeps and the design-pose characteristics.

use crate::error::{Error, Result};
use crate::kinematics::characteristics::Axle;
use crate::kinematics::sweep::{points, sweep_with, SweepKind, SweepTable};

/// Objectives (all minimised).
pub const OBJECTIVES: &[(&str, &str)] = &[
    (
        "roll_steer",
        "|roll-steer gradient| over the roll sweep, deg/deg",
    ),
    (
        "toe_variation",
        "max − min total toe over the bump sweep, deg",
    ),
    (
        "bump_steer",
        "|left bump-steer gradient| over the bump sweep, deg/m",
    ),
    (
        "camber_variation",
        "max − min left camber over the bump sweep, deg",
    ),
    (
        "track_variation",
        "max |track change| over the bump sweep, m",
    ),
    (
        "ackermann_error",
        "max |Ackermann error| over the steer sweep, deg",
    ),
    (
        "lateral_force_steer",
        "|left wheel's lateral-force compliance steer| at the design load, deg/kN",
    ),
    (
        "brake_steer",
        "|left wheel's braking-force compliance steer| at the design load, deg/kN",
    ),
    (
        "roll_centre_height",
        "roll-centre height above the road at design, m (for --constraint)",
    ),
    (
        "kpi",
        "left kingpin inclination at design, deg (for --constraint)",
    ),
    ("caster", "left caster at design, deg (for --constraint)"),
    (
        "scrub_radius",
        "left scrub radius at design, m (for --constraint)",
    ),
];

/// Sweeps used by the objectives: bump −0.1…0.1 m by 0.02 m, roll −3…3° by 1°, steer
/// −0.08…0.08 m by 0.02 m; the compliance steers from a compliance sweep (lateral or
/// braking force ±2 kN at the design load); the design figures from the characteristics at
/// the design pose.
/// With `signed`, the gradient objectives (bump, roll and compliance steer) keep their sign
/// (for sensitivities: the derivative of an absolute value is undefined at its zero).
pub(super) fn objective(
    name: &str,
    model: &crate::model::Model,
    axle: &Axle,
    cache: &mut Vec<(SweepKind, SweepTable)>,
    signed: bool,
) -> Result<f64> {
    let abs = |v: f64| if signed { v } else { v.abs() };
    use crate::kinematics::compliance::{compliance_sweep, ComplianceKind};
    match name {
        "lateral_force_steer" | "brake_steer" => {
            let kind = if name == "brake_steer" {
                ComplianceKind::Braking
            } else {
                ComplianceKind::Lateral
            };
            let (t, _) = compliance_sweep(model, axle, kind, &[-2000.0, 2000.0])?;
            return Ok(abs(t.gradient("toe_left_deg").unwrap_or(0.0) * 1000.0));
        }
        "roll_centre_height" | "kpi" | "caster" | "scrub_radius" => {
            let mut s = crate::kinematics::solver::Solver::new(model);
            s.solve(&axle.targets([0.0, 0.0], 0.0)).map_err(|e| {
                Error::Computation(format!("{}: design position: {e}", model.source))
            })?;
            let c = crate::kinematics::characteristics::evaluate(&s, axle, [0.0, 0.0], 0.0)?;
            return Ok(match name {
                "roll_centre_height" => c.roll_centre_z,
                "kpi" => c.kpi[0],
                "caster" => c.caster[0],
                _ => c.scrub[0],
            });
        }
        _ => {}
    }
    let kind = match name {
        "roll_steer" => SweepKind::Roll,
        "ackermann_error" => SweepKind::Steer,
        _ => SweepKind::Bump,
    };
    if !cache.iter().any(|(k, _)| *k == kind) {
        let pts = match kind {
            SweepKind::Bump => points(-0.1, 0.1, 0.02)?,
            SweepKind::Roll => points(-3.0, 3.0, 1.0)?,
            SweepKind::Steer => points(-0.08, 0.08, 0.02)?,
        };
        cache.push((kind, sweep_with(model, axle, kind, &pts, 3.8, false)?));
    }
    let t = &cache
        .iter()
        .find(|(k, _)| *k == kind)
        .expect("just added")
        .1;
    let range = |c: &str| {
        let v = t.column(c).unwrap_or_default();
        v.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - v.iter().cloned().fold(f64::INFINITY, f64::min)
    };
    let max_abs = |c: &str| {
        t.column(c)
            .unwrap_or_default()
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()))
    };
    Ok(match name {
        "roll_steer" => abs(t.gradient("roll_steer_deg").unwrap_or(0.0)),
        "toe_variation" => range("total_toe_deg"),
        "bump_steer" => abs(t.gradient("toe_left_deg").unwrap_or(0.0)),
        "camber_variation" => range("camber_left_deg"),
        "track_variation" => max_abs("track_change_m"),
        "ackermann_error" => max_abs("ackermann_error_deg"),
        other => return Err(Error::Input(format!("unknown objective `{other}`"))),
    })
}
