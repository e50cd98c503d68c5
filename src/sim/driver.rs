//! A closed-loop path-following driver: pure pursuit on a preview point, steering through the
//! steering-wheel joint's servo.

/// A path in the road plane: the lateral position y(x) (m) of its centre line against the
/// world x (m), with its slope dy/dx — small heading angles (lane changes, not U-turns).
pub trait Path: Send + Sync {
    /// y(x), m.
    fn y(&self, x: f64) -> f64;
}

/// A lane change: straight until `start_m`, then a half-cosine to `offset_m` over
/// `transition_m`, held for `hold_m`, and (double) a half-cosine back over `transition_m`.
#[derive(Debug, Clone, Copy)]
pub struct LaneChange {
    /// Where the first transition starts, m.
    pub start_m: f64,
    /// Lateral offset (positive left), m.
    pub offset_m: f64,
    /// Length of each transition, m.
    pub transition_m: f64,
    /// Length held at the offset, m.
    pub hold_m: f64,
    /// Whether the path returns to its start lane (a double lane change).
    pub double: bool,
}

impl Path for LaneChange {
    fn y(&self, x: f64) -> f64 {
        let half = |s: f64| 0.5 * (1.0 - (std::f64::consts::PI * s.clamp(0.0, 1.0)).cos());
        let out = half((x - self.start_m) / self.transition_m);
        if !self.double {
            return self.offset_m * out;
        }
        let back_start = self.start_m + self.transition_m + self.hold_m;
        let back = half((x - back_start) / self.transition_m);
        self.offset_m * (out - back)
    }
}

/// Pure pursuit (Coulter): the reference point P on the vehicle's longitudinal axis
/// (`reference_m` ahead of the body frame's origin: e.g. −wheelbase for the tractor's drive
/// axle), the preview point G on the path `max(u T_p, L_min)` ahead of P along x, α the angle
/// between the vehicle's heading and PG: the path curvature κ = 2 sin α / |PG|, the road-wheel
/// angle δ = atan(L κ) + K u² κ (L the wheelbase, K an understeer compensation, rad per m/s²)
/// and the steering-wheel angle i_s δ (i_s the overall steering ratio), limited to ±`max_rad`
/// and held between samples.
#[derive(Debug, Clone)]
pub struct PursuitParams {
    /// The steering-wheel joint.
    pub joint: usize,
    /// The vehicle body link.
    pub body: usize,
    /// P ahead of the body frame's origin, m.
    pub reference_m: f64,
    /// Preview time T_p, s.
    pub preview_s: f64,
    /// Shortest preview distance, m.
    pub min_preview_m: f64,
    /// Wheelbase L, m.
    pub wheelbase_m: f64,
    /// Understeer compensation K, rad/(m/s²).
    pub understeer_rad_m_s2: f64,
    /// Overall steering ratio i_s.
    pub steering_ratio: f64,
    /// Largest steering-wheel angle, rad.
    pub max_rad: f64,
    /// Servo stiffness (N m/rad) and damping (N m s/rad) on the steering-wheel joint.
    pub servo: (f64, f64),
    /// Steps between samples.
    pub every: u64,
}

/// The driver in the world's step loop.
pub struct PursuitDriver {
    /// Its parameters.
    pub params: PursuitParams,
    /// The path.
    pub path: Box<dyn Path>,
    /// The steering-wheel angle commanded at the last sample, rad.
    pub command_rad: f64,
}

impl PursuitDriver {
    /// The steering-wheel command for the body frame at world position (x, y) with heading ψ
    /// (rad) and forward speed u (m/s).
    pub fn command(&self, x: f64, y: f64, psi: f64, u: f64) -> f64 {
        let p = &self.params;
        let (px, py) = (x + p.reference_m * psi.cos(), y + p.reference_m * psi.sin());
        let ld = (u.abs() * p.preview_s).max(p.min_preview_m);
        let gx = px + ld;
        let gy = self.path.y(gx);
        let (dx, dy) = (gx - px, gy - py);
        let alpha = dy.atan2(dx) - psi;
        let dist = (dx * dx + dy * dy).sqrt();
        let kappa = 2.0 * alpha.sin() / dist;
        let delta = (p.wheelbase_m * kappa).atan() + p.understeer_rad_m_s2 * u * u * kappa;
        (p.steering_ratio * delta).clamp(-p.max_rad, p.max_rad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lane_change_goes_out_and_back() {
        let lc = LaneChange {
            start_m: 10.0,
            offset_m: 3.5,
            transition_m: 20.0,
            hold_m: 5.0,
            double: true,
        };
        assert_eq!(lc.y(0.0), 0.0);
        assert!((lc.y(20.0) - 1.75).abs() < 1e-12);
        assert!((lc.y(32.0) - 3.5).abs() < 1e-12);
        assert!(lc.y(100.0).abs() < 1e-12);
    }

    /// On the path, heading along it, the command is the path's own curvature: on a straight
    /// offset line the driver holds zero; displaced to the right it steers left.
    #[test]
    fn pure_pursuit_steers_towards_the_path() {
        let d = PursuitDriver {
            params: PursuitParams {
                joint: 0,
                body: 0,
                reference_m: 0.0,
                preview_s: 1.0,
                min_preview_m: 5.0,
                wheelbase_m: 4.0,
                understeer_rad_m_s2: 0.0,
                steering_ratio: 20.0,
                max_rad: 10.0,
                servo: (1e4, 20.0),
                every: 10,
            },
            path: Box::new(LaneChange {
                start_m: 1e9,
                offset_m: 0.0,
                transition_m: 1.0,
                hold_m: 0.0,
                double: false,
            }),
            command_rad: 0.0,
        };
        assert!(d.command(0.0, 0.0, 0.0, 20.0).abs() < 1e-15);
        let c = d.command(0.0, -1.0, 0.0, 20.0);
        // α = atan(1/20), κ = 2 sin α / √401.
        let alpha = (1.0f64 / 20.0).atan();
        let want = 20.0 * (4.0 * 2.0 * alpha.sin() / 401f64.sqrt()).atan();
        assert!((c - want).abs() < 1e-12, "{c} vs {want}");
    }
}
