//! A scene's `[driver]`: its path (a straight lane, a lane change or an ISO 3888 cone track's
//! centre line) and
//! the path-following driver with its steering law, checked.

use super::Scene;
use crate::error::Result;

impl Scene {
    /// A `[driver.path]` section as a path.
    pub(crate) fn path(
        &self,
        section: &super::file::PathSection,
    ) -> Result<Box<dyn crate::sim::driver::Path>> {
        use super::file::PathSection;
        Ok(match section {
            PathSection::Straight { y_m } => {
                if !y_m.is_finite() {
                    return Err(self.err(
                        "driver.path",
                        format!("a straight lane needs a finite y_m (got {y_m})"),
                    ));
                }
                Box::new(crate::sim::driver::Straight { y_m: *y_m })
            }
            PathSection::LaneChange {
                start_m,
                offset_m,
                transition_m,
                hold_m,
                double,
            } => {
                if !(*transition_m > 0.0
                    && *hold_m >= 0.0
                    && start_m.is_finite()
                    && offset_m.is_finite())
                {
                    return Err(self.err(
                        "driver.path",
                        "a lane change needs a positive transition_m, hold_m ≥ 0 and finite start_m, offset_m",
                    ));
                }
                Box::new(crate::sim::driver::LaneChange {
                    start_m: *start_m,
                    offset_m: *offset_m,
                    transition_m: *transition_m,
                    hold_m: *hold_m,
                    double: *double,
                })
            }
            PathSection::Iso3888 { .. } => Box::new(
                self.cone_track()?
                    .ok_or_else(|| self.err("driver.path", "no ISO 3888 track"))?,
            ),
        })
    }

    /// The `[driver]`'s ISO 3888 cone track, if its path is one.
    pub(crate) fn cone_track(&self) -> Result<Option<crate::sim::cone_track::ConeTrack>> {
        use crate::sim::cone_track::{ConeTrack, Iso3888};
        let Some(super::file::PathSection::Iso3888 {
            part,
            start_m,
            vehicle_width_m,
            side,
        }) = self.spec.driver.as_ref().map(|d| &d.path)
        else {
            return Ok(None);
        };
        let which = match part {
            1 => Iso3888::DoubleLaneChange,
            2 => Iso3888::ObstacleAvoidance,
            p => {
                return Err(self.err(
                    "driver.path.part",
                    format!(
                        "{p}: ISO 3888 has parts 1 (double lane change) and 2 (obstacle avoidance)"
                    ),
                ))
            }
        };
        let left = match side.as_str() {
            "left" => true,
            "right" => false,
            o => return Err(self.err("driver.path.side", format!("\"{o}\": `left` or `right`"))),
        };
        ConeTrack::iso3888(which, *start_m, *vehicle_width_m, left)
            .map(Some)
            .map_err(|e| self.err("driver.path", e.to_string()))
    }

    /// The `[driver]` section as the world's path-following driver.
    pub(super) fn path_driver(&self) -> Result<Option<crate::sim::driver::PathDriver>> {
        let Some(d) = &self.spec.driver else {
            return Ok(None);
        };
        let key = "driver";
        let joint = self.joint("driver.joint", &d.joint)?;
        if !matches!(
            self.model.joints[joint].kind,
            crate::model::JointKind::Revolute | crate::model::JointKind::Continuous
        ) {
            return Err(self.err(
                "driver.joint",
                format!("\"{}\" is not a revolute joint", d.joint),
            ));
        }
        let body = self.link("driver.body", &d.body)?;
        for (name, v) in [
            ("preview_s", d.preview_s),
            ("min_preview_m", d.min_preview_m),
            ("wheelbase_m", d.wheelbase_m),
            ("max_deg", d.max_deg),
            ("servo_n_m_rad", d.servo_n_m_rad),
            ("sample_s", d.sample_s),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(self.err(format!("{key}.{name}"), format!("{v} must be positive")));
            }
        }
        if !(d.steering_ratio.is_finite() && d.steering_ratio != 0.0) {
            return Err(self.err(
                "driver.steering_ratio",
                format!("{} must be finite and not 0", d.steering_ratio),
            ));
        }
        if !(d.servo_n_m_s_rad >= 0.0
            && d.reference_m.is_finite()
            && d.understeer_rad_m_s2.is_finite())
        {
            return Err(self.err(
                key,
                "servo_n_m_s_rad must not be negative; reference_m and understeer_rad_m_s2 finite",
            ));
        }
        let dt = self.spec.solver.dt_s;
        let every = (d.sample_s / dt).round();
        if (every * dt - d.sample_s).abs() > 1e-9 * d.sample_s.max(1.0) || every < 1.0 {
            return Err(self.err(
                "driver.sample_s",
                format!("{} must be a multiple of solver.dt_s = {dt}", d.sample_s),
            ));
        }
        use crate::sim::driver::SteeringLaw;
        let preview_keys = [
            ("preview_points", d.preview_points.is_some()),
            ("yaw_lag_s", d.yaw_lag_s.is_some()),
            ("smoothing", d.smoothing.is_some()),
        ];
        let law = match d.law.as_str() {
            "pure_pursuit" => {
                if let Some((k, _)) = preview_keys.iter().find(|(_, set)| *set) {
                    return Err(self.err(
                        format!("driver.{k}"),
                        "belongs to law = \"preview\" (this [driver] is pure pursuit)",
                    ));
                }
                SteeringLaw::PurePursuit
            }
            "preview" => {
                let points = d.preview_points.unwrap_or(10);
                let yaw_lag_s = d.yaw_lag_s.unwrap_or(0.35);
                let smoothing = d.smoothing.unwrap_or(20.0);
                if !(1..=200).contains(&points) {
                    return Err(self.err(
                        "driver.preview_points",
                        format!("{points} must be 1 to 200"),
                    ));
                }
                if !(yaw_lag_s >= 0.0 && yaw_lag_s.is_finite()) {
                    return Err(self.err(
                        "driver.yaw_lag_s",
                        format!("{yaw_lag_s} must be finite and not negative"),
                    ));
                }
                if !(smoothing >= 0.0 && smoothing.is_finite()) {
                    return Err(self.err(
                        "driver.smoothing",
                        format!("{smoothing} must be finite and not negative"),
                    ));
                }
                if d.understeer_rad_m_s2 < 0.0 {
                    return Err(self.err(
                        "driver.understeer_rad_m_s2",
                        format!(
                            "{}: the preview model's yaw-rate gain u / (L + K u²) needs K ≥ 0 \
                             (with K < 0 it is infinite at the critical speed)",
                            d.understeer_rad_m_s2
                        ),
                    ));
                }
                SteeringLaw::Preview {
                    points,
                    yaw_lag_s,
                    smoothing,
                }
            }
            o => {
                return Err(self.err(
                    "driver.law",
                    format!("\"{o}\": `pure_pursuit` or `preview`"),
                ))
            }
        };
        let path = self.path(&d.path)?;
        Ok(Some(crate::sim::driver::PathDriver {
            params: crate::sim::driver::DriverParams {
                joint,
                body,
                reference_m: d.reference_m,
                law,
                preview_s: d.preview_s,
                min_preview_m: d.min_preview_m,
                wheelbase_m: d.wheelbase_m,
                understeer_rad_m_s2: d.understeer_rad_m_s2,
                steering_ratio: d.steering_ratio,
                max_rad: d.max_deg.to_radians(),
                servo: (d.servo_n_m_rad, d.servo_n_m_s_rad),
                every: every as u64,
            },
            path,
            command_rad: 0.0,
        }))
    }
}
