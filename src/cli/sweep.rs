//! `truckdyn sweep bump|roll|steer`: exact kinematic sweeps of an axle.

use crate::error::{Error, Result};
use crate::kinematics::characteristics::Axle;
use crate::kinematics::compliance::{sweep_on, ComplianceKind, ComplianceRig};
use crate::kinematics::sweep::{points, sweep, SweepKind, SweepTable};
use crate::model;
use crate::plot::{self, Panel, Series};
use clap::Args;
use std::path::PathBuf;

/// `truckdyn sweep` flags.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// bump (travel_m, m, positive = jounce), roll (roll_deg, deg, left side up positive) or
    /// steer (rack_m, m); with --force: bump (force_n: vertical force on each wheel centre, N),
    /// roll (roll_force_n: the design loads minus/plus F on the left/right wheel centre, N),
    /// lateral (lateral_force_n: +y at both contact patches, N), braking (braking_force_n: −x
    /// at both contact patches, N) or aligning (aligning_torque_n_m: about the vertical on
    /// both wheels, N m).
    pub kind: String,
    /// Model file (.urdf or .urdf.xacro).
    #[arg(long)]
    pub urdf: PathBuf,
    #[command(flatten)]
    pub load: super::load_args::ModelArgs,
    /// Compliance (elasto-kinematic) sweep: the static equilibrium under wheel forces with the
    /// model's truckdyn:bushing elements releasing the joints they span (the rack and the
    /// wheel spins held); columns beside the rigid linkage's (docs/kinematics.md).
    #[arg(long)]
    pub force: bool,
    /// First driver value (default bump −0.1 m, roll −3°, steer −0.1 m; with --force: from the
    /// design load F0 of the wheels, bump F0/2, roll and lateral −F0/2, braking 0, aligning
    /// −2000 N m).
    #[arg(long, allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// Last driver value, inclusive (default bump 0.1 m, roll 3°, steer 0.1 m; with --force:
    /// bump 3 F0/2, roll and lateral F0/2, braking 0.8 F0, aligning 2000 N m).
    #[arg(long, allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// Step of the driver (default bump 0.01 m, roll 0.5°, steer 0.01 m; with --force: 21
    /// points).
    #[arg(long)]
    pub step: Option<f64>,
    /// Wheel links LEFT,RIGHT (frame origin at the wheel centre, y the spin axis).
    #[arg(long, default_value = "wheel_left,wheel_right")]
    pub wheels: String,
    /// The rack joint (prismatic).
    #[arg(long, default_value = "rack")]
    pub rack: String,
    /// Wheelbase for the Ackermann error of steer sweeps, m.
    #[arg(long, default_value_t = 3.8)]
    pub wheelbase: f64,
    /// Write the CSV here (and the gradients as JSON beside it, same name .json).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Draw toe, camber, track change and roll centre against the driver (.png or .svg).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

pub(super) fn run(a: &SweepArgs) -> Result<()> {
    let kind = if a.force {
        None
    } else {
        Some(
            a.kind
                .parse::<SweepKind>()
                .map_err(|e| match a.kind.as_str() {
                    "lateral" | "braking" | "aligning" => Error::Input(format!(
                        "sweep `{}` is a compliance sweep: add --force",
                        a.kind
                    )),
                    _ => e,
                })?,
        )
    };
    let m = model::load(&a.urdf, &a.load.options()?)?;
    let (l, r) = a
        .wheels
        .split_once(',')
        .ok_or_else(|| Error::Input(format!("--wheels {}: expected LEFT,RIGHT", a.wheels)))?;
    let axle = Axle::new(&m, l.trim(), r.trim(), &a.rack)?;
    let Some(kind) = kind else {
        return run_force(a, &m, &axle);
    };
    let (d_from, d_to, d_step) = match kind {
        SweepKind::Bump | SweepKind::Steer => (-0.1, 0.1, 0.01),
        SweepKind::Roll => (-3.0, 3.0, 0.5),
    };
    let values = points(
        a.from.unwrap_or(d_from),
        a.to.unwrap_or(d_to),
        a.step.unwrap_or(d_step),
    )?;
    if !(a.wheelbase > 0.0) {
        return Err(Error::Input(format!(
            "--wheelbase {} must be positive",
            a.wheelbase
        )));
    }
    let t = sweep(&m, &axle, kind, &values, a.wheelbase)?;
    for w in &t.warnings {
        eprintln!("warning: {w}");
    }
    // A single-point sweep has no gradient: null in the JSON.
    let per = |c: &str| t.gradient(c);
    let summary = match kind {
        SweepKind::Bump => serde_json::json!({
            "sweep": "bump",
            "points": t.rows.len(),
            "bump_steer_left_deg_per_m": per("toe_left_deg"),
            "bump_steer_right_deg_per_m": per("toe_right_deg"),
            "camber_gain_left_deg_per_m": per("camber_left_deg"),
            "camber_gain_right_deg_per_m": per("camber_right_deg"),
            "track_change_gradient_m_per_m": per("track_change_m"),
        }),
        SweepKind::Roll => serde_json::json!({
            "sweep": "roll",
            "points": t.rows.len(),
            "roll_steer_deg_per_deg": per("roll_steer_deg"),
            "camber_left_deg_per_deg": per("camber_left_deg"),
            "camber_right_deg_per_deg": per("camber_right_deg"),
        }),
        SweepKind::Steer => serde_json::json!({
            "sweep": "steer",
            "points": t.rows.len(),
            "steer_left_deg_per_m": per("steer_left_deg"),
            "steer_right_deg_per_m": per("steer_right_deg"),
            "max_abs_ackermann_error_deg": t.column("ackermann_error_deg").unwrap_or_default().iter().fold(0.0f64, |m, v| m.max(v.abs())),
        }),
    };
    write_table(a, &t, &summary)?;
    if let Some(path) = &a.plot {
        let panels = vec![
            toe_panel(&t),
            camber_panel(&t),
            one(
                &t,
                "Track change (contact points)",
                "track change [m]",
                "track_change_m",
            ),
            one(
                &t,
                "Roll-centre height",
                "height [m]",
                "roll_centre_height_m",
            ),
        ];
        plot::draw(path, &panels, 1000, 1200)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

/// The CSV on stdout or --out, the summary JSON on stderr or beside the CSV.
fn write_table(a: &SweepArgs, t: &SweepTable, summary: &serde_json::Value) -> Result<()> {
    let mut csv = t.columns.join(",") + "\n";
    for row in &t.rows {
        csv.push_str(
            &row.iter()
                .map(|v| format!("{v:.9e}"))
                .collect::<Vec<_>>()
                .join(","),
        );
        csv.push('\n');
    }
    let json = serde_json::to_string_pretty(summary).unwrap_or_default() + "\n";
    match &a.out {
        Some(p) => {
            super::emit(&csv, Some(p))?;
            let jp = p.with_extension("json");
            super::emit(&json, Some(&jp))?;
            eprintln!("wrote {} and {}", p.display(), jp.display());
        }
        None => {
            super::emit(&csv, None)?;
            eprint!("{json}");
        }
    }
    Ok(())
}

/// A left/right pair of columns against the driver.
fn pair(t: &SweepTable, title: &str, unit: &str, l: &str, r: &str) -> Panel {
    let x = t.column(&t.columns[0]).unwrap_or_default();
    Panel {
        title: title.into(),
        x_label: t.columns[0].clone(),
        y_label: unit.into(),
        series: vec![
            Series {
                name: "left".into(),
                x: x.clone(),
                y: t.column(l).unwrap_or_default(),
                dashed: false,
            },
            Series {
                name: "right".into(),
                x,
                y: t.column(r).unwrap_or_default(),
                dashed: true,
            },
        ],
        ..Default::default()
    }
}

/// Toe of both wheels against the driver.
fn toe_panel(t: &SweepTable) -> Panel {
    pair(
        t,
        "Toe (toe-in positive)",
        "toe [deg]",
        "toe_left_deg",
        "toe_right_deg",
    )
}

/// Camber of both wheels against the driver.
fn camber_panel(t: &SweepTable) -> Panel {
    pair(
        t,
        "Camber",
        "camber [deg]",
        "camber_left_deg",
        "camber_right_deg",
    )
}

/// One column against the driver.
fn one(t: &SweepTable, title: &str, unit: &str, c: &str) -> Panel {
    Panel {
        title: title.into(),
        x_label: t.columns[0].clone(),
        y_label: unit.into(),
        series: vec![Series {
            name: String::new(),
            x: t.column(&t.columns[0]).unwrap_or_default(),
            y: t.column(c).unwrap_or_default(),
            dashed: false,
        }],
        ..Default::default()
    }
}

/// `--force`: a compliance sweep.
fn run_force(a: &SweepArgs, m: &model::Model, axle: &Axle) -> Result<()> {
    let kind = match a.kind.as_str() {
        "bump" => ComplianceKind::Bump,
        "roll" => ComplianceKind::Roll,
        "lateral" => ComplianceKind::Lateral,
        "braking" => ComplianceKind::Braking,
        "aligning" => ComplianceKind::Aligning,
        other => {
            return Err(Error::Input(format!(
                "sweep `{other}` --force: use bump, roll, lateral, braking or aligning"
            )))
        }
    };
    let rig = ComplianceRig::new(m, axle)?;
    if rig.released.joints.is_empty() && rig.released.closures.is_empty() {
        eprintln!(
            "note: {}: no truckdyn:bushing spans a joint; the linkage stays rigid (springs only)",
            m.source
        );
    } else {
        eprintln!(
            "released by bushings: joints {}; closures {}",
            rig.released.joints.join(", "),
            rig.released.closures.join(", ")
        );
    }
    let f0 = 0.5 * (rig.design_load[0] + rig.design_load[1]);
    let (d_from, d_to, d_step) = kind.default_range(f0);
    let values = points(
        a.from.unwrap_or(d_from),
        a.to.unwrap_or(d_to),
        a.step.unwrap_or(d_step),
    )?;
    let t = sweep_on(m, axle, &rig, kind, &values)?;
    let per = |c: &str| t.gradient(c);
    let per_k = |c: &str| t.gradient(c).map(|g| g * 1000.0);
    let mut summary = serde_json::json!({
        "sweep": format!("{} --force", a.kind),
        "points": t.rows.len(),
        "design_load_left_n": rig.design_load[0],
        "design_load_right_n": rig.design_load[1],
    });
    let extra = match kind {
        ComplianceKind::Bump => serde_json::json!({
            "wheel_rate_left_n_per_m": per("travel_left_m").map(|g| 1.0 / g),
            "wheel_rate_right_n_per_m": per("travel_right_m").map(|g| 1.0 / g),
            "compliance_toe_left_deg_per_kn": per_k("compliance_toe_left_deg"),
            "compliance_camber_left_deg_per_kn": per_k("compliance_camber_left_deg"),
        }),
        ComplianceKind::Roll => serde_json::json!({
            "toe_left_deg_per_kn": per_k("toe_left_deg"),
            "toe_right_deg_per_kn": per_k("toe_right_deg"),
            "compliance_toe_left_deg_per_kn": per_k("compliance_toe_left_deg"),
            "compliance_toe_right_deg_per_kn": per_k("compliance_toe_right_deg"),
        }),
        ComplianceKind::Lateral => serde_json::json!({
            "lateral_force_steer_left_deg_per_kn": per_k("toe_left_deg").map(|g| -g),
            "lateral_force_steer_right_deg_per_kn": per_k("toe_right_deg"),
            "lateral_force_camber_left_deg_per_kn": per_k("camber_left_deg"),
            "lateral_force_camber_right_deg_per_kn": per_k("camber_right_deg"),
        }),
        ComplianceKind::Braking => serde_json::json!({
            "brake_steer_left_deg_per_kn": per_k("toe_left_deg").map(|g| -g),
            "brake_steer_right_deg_per_kn": per_k("toe_right_deg"),
            "braking_toe_left_deg_per_kn": per_k("toe_left_deg"),
            "braking_toe_right_deg_per_kn": per_k("toe_right_deg"),
        }),
        ComplianceKind::Aligning => serde_json::json!({
            "aligning_torque_steer_left_deg_per_knm": per_k("toe_left_deg").map(|g| -g),
            "aligning_torque_steer_right_deg_per_knm": per_k("toe_right_deg"),
        }),
    };
    if let (Some(o), serde_json::Value::Object(e)) = (summary.as_object_mut(), extra) {
        o.extend(e);
    }
    write_table(a, &t, &summary)?;
    if let Some(path) = &a.plot {
        let panels = vec![
            toe_panel(&t),
            pair(
                &t,
                "Compliance toe (toe minus the rigid linkage's)",
                "toe [deg]",
                "compliance_toe_left_deg",
                "compliance_toe_right_deg",
            ),
            camber_panel(&t),
            pair(
                &t,
                "Wheel travel",
                "travel [m]",
                "travel_left_m",
                "travel_right_m",
            ),
        ];
        plot::draw(path, &panels, 1000, 1200)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
