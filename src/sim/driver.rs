//! A closed-loop path-following driver steering through the steering-wheel joint's servo: pure
//! pursuit on a preview point, or MacAdam's optimal preview control on an internal vehicle
//! model ([`SteeringLaw`]).

/// A path in the road plane: the lateral position y(x) (m) of its centre line against the
/// world x (m), with its slope dy/dx — small heading angles (lane changes, not U-turns).
pub trait Path: Send + Sync {
    /// y(x), m.
    fn y(&self, x: f64) -> f64;
}

/// A straight lane along world x at `y_m` (the lane a ride run keeps).
#[derive(Debug, Clone, Copy)]
pub struct Straight {
    /// The lane's lateral position (positive left), m.
    pub y_m: f64,
}

impl Path for Straight {
    fn y(&self, _x: f64) -> f64 {
        self.y_m
    }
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

/// How the driver turns the path ahead into a steering-wheel angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SteeringLaw {
    /// Pure pursuit (Coulter): α the angle between the vehicle's heading and PG (G the
    /// preview point on the path `max(u T_p, L_min)` ahead of P along x): the path curvature
    /// κ = 2 sin α / |PG|, the road-wheel angle δ = atan(L κ) + K u² κ.
    PurePursuit,
    /// Optimal preview control after MacAdam (1980, 1981): the road-wheel angles that
    /// minimise the squared lateral error between the path and the motion of P that an
    /// internal vehicle model predicts at n instants η_k = k h over the preview window
    /// (h = T / n, T = max(T_p, L_min / u), the path read at x_P + u cos ψ η_k); the first is
    /// steered and the optimum is sought again at the next sample. MacAdam holds one angle over
    /// the window, which cuts corners as pure pursuit does (the larger T, the more); here the
    /// angle δ_j may change at each instant (held over [j h, (j + 1) h)), with a penalty on its
    /// changes, a linear model-predictive control on MacAdam's internal model.
    ///
    /// The internal model: the yaw rate approaches its steady state G δ, G = u / (L + K u²),
    /// as a first-order lag of time constant τ (`yaw_lag_s`), and P (at the rear axle, where
    /// the kinematic vehicle does not slip sideways) accelerates sideways at u r. From P's
    /// lateral position y₀, lateral velocity ẏ₀ and the yaw rate r₀ measured at the sample, with
    /// E(η) = τ η − τ² (1 − e^(−η/τ)) (E = 0 for τ = 0):
    ///
    /// y(η) = y₀ + ẏ₀ η + u r₀ E(η) + Σ_j M_j(η) δ_j,  M_j(η) = g(η − j h) − g(η − (j + 1) h),
    /// g(t) = u G (t²/2 − E(t)) for t > 0, else 0,
    ///
    /// and δ minimises Σ_k (y(η_k) − y_path,k)² + λ Σ_(j=0..n−1) (δ_j − δ_(j−1))², δ_(−1) the
    /// angle steered now, λ = w tr(MᵀM)/n (`smoothing` w). At standstill or reversing the model
    /// previews as at u = 0.1 m/s forwards. MacAdam's driver also waits a transport delay and
    /// steers through a neuromuscular lag: here the sample interval and the servo are the only
    /// lags.
    Preview {
        /// Preview instants n.
        points: usize,
        /// Yaw-rate lag τ of the internal model, s.
        yaw_lag_s: f64,
        /// Weight w of the steering sequence's smoothness against the path error.
        smoothing: f64,
    },
}

/// The driver's parameters: the reference point P on the vehicle's longitudinal axis
/// (`reference_m` ahead of the body frame's origin: e.g. −wheelbase for the tractor's drive
/// axle), the steering law, the overall steering ratio i_s (the steering-wheel angle is i_s δ,
/// limited to ±`max_rad` and held between samples).
#[derive(Debug, Clone)]
pub struct DriverParams {
    /// The steering-wheel joint.
    pub joint: usize,
    /// The vehicle body link.
    pub body: usize,
    /// P ahead of the body frame's origin, m.
    pub reference_m: f64,
    /// The steering law.
    pub law: SteeringLaw,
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

/// What the driver observes at a sample: the body frame's world position (m) and heading ψ
/// (rad), the forward speed u (m/s), P's lateral velocity in world y (m/s) and the yaw rate
/// (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Observation {
    /// Body frame origin, world x, m.
    pub x: f64,
    /// Body frame origin, world y, m.
    pub y: f64,
    /// Heading ψ, rad.
    pub psi: f64,
    /// Forward speed u, m/s.
    pub u: f64,
    /// P's velocity along world y, m/s.
    pub vy_ref: f64,
    /// Yaw rate r, rad/s.
    pub yaw_rate: f64,
}

/// The driver in the world's step loop.
pub struct PathDriver {
    /// Its parameters.
    pub params: DriverParams,
    /// The path.
    pub path: Box<dyn Path>,
    /// The steering-wheel angle commanded at the last sample, rad.
    pub command_rad: f64,
}

/// The internal model of [`SteeringLaw::Preview`] at `eta` (s) after the sample: its free
/// response u r₀ E(η) beyond y₀ + ẏ₀ η, and g(η), its response to a unit road-wheel angle held
/// from the sample on (both 0 for η ≤ 0); for speed `u`, yaw rate `r0`, yaw-rate gain `gain`
/// (1/s), lag `tau` (s).
pub fn preview_response(eta: f64, u: f64, r0: f64, gain: f64, tau: f64) -> (f64, f64) {
    if eta <= 0.0 {
        return (0.0, 0.0);
    }
    let e = if tau > 0.0 {
        // τη − τ²(1 − e^(−η/τ)), written with exp_m1 for small η/τ
        tau * eta + tau * tau * (-eta / tau).exp_m1()
    } else {
        0.0
    };
    (u * r0 * e, u * gain * (0.5 * eta * eta - e))
}

impl PathDriver {
    /// The reference point P in the road plane: `reference_m` ahead of the body frame's
    /// origin along its heading.
    fn reference_point(&self, o: &Observation) -> (f64, f64) {
        let r = self.params.reference_m;
        (o.x + r * o.psi.cos(), o.y + r * o.psi.sin())
    }

    /// The preview problem of [`SteeringLaw::Preview`] at observation `o`: the matrix M and
    /// the vector e with the internal model's y(η_k) = y_path(η_k) − e_k + (M δ)_k, k = 1..n
    /// (row k − 1), δ_j held over [j h, (j + 1) h).
    pub fn preview_problem(
        &self,
        o: &Observation,
        points: usize,
        yaw_lag_s: f64,
    ) -> (nalgebra::DMatrix<f64>, nalgebra::DVector<f64>) {
        let p = &self.params;
        let (px, py) = self.reference_point(o);
        let c = o.psi.cos();
        // (the model needs forward motion: at standstill or reversing it previews as at
        // 0.1 m/s forwards)
        let u = o.u.max(0.1);
        let horizon = p.preview_s.max(p.min_preview_m / u);
        let gain = u / (p.wheelbase_m + p.understeer_rad_m_s2 * u * u);
        let n = points.max(1);
        let h = horizon / n as f64;
        let mut m = nalgebra::DMatrix::<f64>::zeros(n, n);
        let mut e = nalgebra::DVector::<f64>::zeros(n);
        for k in 0..n {
            let eta = h * (k + 1) as f64;
            let (free, _) = preview_response(eta, u, o.yaw_rate, gain, yaw_lag_s);
            let f = py + o.vy_ref * eta + free;
            e[k] = self.path.y(px + u * c * eta) - f;
            // the unit step's response from each interval's start less that from its end
            let step = |t: f64| preview_response(t, u, 0.0, gain, yaw_lag_s).1;
            for j in 0..=k {
                m[(k, j)] = step(eta - h * j as f64) - step(eta - h * (j + 1) as f64);
            }
        }
        (m, e)
    }

    /// The steering-wheel command for observation `o`.
    pub fn command(&self, o: &Observation) -> f64 {
        let p = &self.params;
        let u = o.u;
        let delta = match p.law {
            SteeringLaw::PurePursuit => {
                let (px, py) = self.reference_point(o);
                let ld = (u.abs() * p.preview_s).max(p.min_preview_m);
                let gx = px + ld;
                let gy = self.path.y(gx);
                let (dx, dy) = (gx - px, gy - py);
                let alpha = dy.atan2(dx) - o.psi;
                let dist = (dx * dx + dy * dy).sqrt();
                let kappa = 2.0 * alpha.sin() / dist;
                (p.wheelbase_m * kappa).atan() + p.understeer_rad_m_s2 * u * u * kappa
            }
            SteeringLaw::Preview {
                points,
                yaw_lag_s,
                smoothing,
            } => {
                let previous = self.command_rad / p.steering_ratio;
                let (gm, e) = self.preview_problem(o, points, yaw_lag_s);
                let n = gm.ncols();
                let mut a = gm.transpose() * &gm;
                let mut b = gm.transpose() * e;
                // λ Σ (δ_j − δ_(j−1))² from j = 0, δ_(−1) the angle now steered
                let lambda = smoothing * a.trace() / n as f64;
                a[(0, 0)] += lambda;
                b[0] += lambda * previous;
                for j in 1..n {
                    a[(j, j)] += lambda;
                    a[(j - 1, j - 1)] += lambda;
                    a[(j, j - 1)] -= lambda;
                    a[(j - 1, j)] -= lambda;
                }
                match a.cholesky() {
                    Some(ch) => ch.solve(&b)[0],
                    // (only with a non-finite observation): hold the wheel
                    None => previous,
                }
            }
        };
        (p.steering_ratio * delta).clamp(-p.max_rad, p.max_rad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A driver on `path` with steering ratio 20, the other parameters as given.
    fn driver(
        law: SteeringLaw,
        (preview_s, min_preview_m): (f64, f64),
        (wheelbase_m, understeer_rad_m_s2): (f64, f64),
        path: LaneChange,
    ) -> PathDriver {
        PathDriver {
            params: DriverParams {
                joint: 0,
                body: 0,
                reference_m: 0.0,
                law,
                preview_s,
                min_preview_m,
                wheelbase_m,
                understeer_rad_m_s2,
                steering_ratio: 20.0,
                max_rad: 20.0,
                servo: (1e4, 20.0),
                every: 10,
            },
            path: Box::new(path),
            command_rad: 0.0,
        }
    }

    /// One classical Runge–Kutta step of ẋ = f(x) over `h`.
    fn rk4(x: [f64; 3], h: f64, f: impl Fn([f64; 3]) -> [f64; 3]) -> [f64; 3] {
        let add =
            |a: [f64; 3], b: [f64; 3], c: f64| [a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2]];
        let k1 = f(x);
        let k2 = f(add(x, k1, h / 2.0));
        let k3 = f(add(x, k2, h / 2.0));
        let k4 = f(add(x, k3, h));
        [0, 1, 2].map(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }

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
        let straight = LaneChange {
            start_m: 1e9,
            offset_m: 0.0,
            transition_m: 1.0,
            hold_m: 0.0,
            double: false,
        };
        let d = driver(SteeringLaw::PurePursuit, (1.0, 5.0), (4.0, 0.0), straight);
        let at = |y: f64| Observation {
            y,
            u: 20.0,
            ..Default::default()
        };
        assert!(d.command(&at(0.0)).abs() < 1e-15);
        let c = d.command(&at(-1.0));
        // α = atan(1/20), κ = 2 sin α / √401.
        let alpha = (1.0f64 / 20.0).atan();
        let want = 20.0 * (4.0 * 2.0 * alpha.sin() / 401f64.sqrt()).atan();
        assert!((c - want).abs() < 1e-12, "{c} vs {want}");
    }

    /// The closed form of the preview model's response against a 4th-order Runge–Kutta
    /// integration of its equations, ṙ = (G δ − r)/τ, ÿ = u r, from y = ẏ = 0 and r = r₀.
    #[test]
    fn the_preview_response_is_the_internal_models_motion() {
        let (u, gain, tau, r0) = (16.0, 3.1, 0.25, -0.04);
        for delta in [0.0, 0.02] {
            // state (y, ẏ, r)
            let rhs = |s: [f64; 3]| [s[1], u * s[2], (gain * delta - s[2]) / tau];
            let mut st = [0.0, 0.0, r0];
            let h = 1e-4;
            for k in 1..=15000 {
                st = rk4(st, h, rhs);
                if k % 2500 == 0 {
                    let eta = k as f64 * h;
                    let (f, g) = preview_response(eta, u, r0, gain, tau);
                    let y = f + g * delta;
                    assert!((y - st[0]).abs() < 1e-12, "η {eta}: {y} vs {}", st[0]);
                }
            }
        }
        // Without a lag the yaw rate is G δ at once: y = u G δ η²/2.
        let (f, g) = preview_response(1.5, u, r0, gain, 0.0);
        assert_eq!(f, 0.0);
        assert!((g - u * gain * 1.125).abs() < 1e-12);
    }

    /// The preview problem's matrix against the internal model integrated by RK4 under a
    /// steering sequence that changes at every instant: y(η_k) = y_path − e_k + (M δ)_k at each
    /// of the n instants, from a moving, yawing start.
    #[test]
    fn the_preview_matrix_predicts_the_models_motion_under_a_steering_sequence() {
        let (u, wheelbase, tau, n, tp) = (15.0, 3.7, 0.4, 8usize, 1.2);
        // a path of known height along x (the matrix does not depend on it)
        let path = LaneChange {
            start_m: 0.0,
            offset_m: 2.0,
            transition_m: 30.0,
            hold_m: 0.0,
            double: false,
        };
        let law = SteeringLaw::Preview {
            points: n,
            yaw_lag_s: tau,
            smoothing: 0.0,
        };
        let mut d = driver(law, (tp, 1.0), (wheelbase, 0.002), path);
        d.params.reference_m = -2.0;
        let o = Observation {
            x: 5.0,
            y: 0.3,
            psi: 0.0,
            u,
            vy_ref: 0.4,
            yaw_rate: 0.05,
        };
        let (m, e) = d.preview_problem(&o, n, tau);
        let delta: Vec<f64> = (0..n).map(|j| 0.01 * ((j as f64) * 1.7).sin()).collect();
        let gain = u / (wheelbase + 0.002 * u * u);
        let h = tp / n as f64;
        // state (y, ẏ, r) of P = (x − 2, y) along x, heading 0
        let mut st = [0.3, 0.4, 0.05];
        let steps = 4000;
        let dt = h / steps as f64;
        for (k, dk) in delta.iter().enumerate() {
            let rhs = |s: [f64; 3]| [s[1], u * s[2], (gain * dk - s[2]) / tau];
            for _ in 0..steps {
                st = rk4(st, dt, rhs);
            }
            let eta = h * (k + 1) as f64;
            let path = d.path.y(5.0 - 2.0 + u * eta);
            let predicted = path - e[k] + (0..n).map(|j| m[(k, j)] * delta[j]).sum::<f64>();
            assert!(
                (predicted - st[0]).abs() < 1e-11,
                "η {eta}: {predicted} vs {}",
                st[0]
            );
        }
    }

    /// The driver steering a vehicle that is its own internal model (P at the rear axle
    /// moving along its heading, the yaw rate lagging G δ by τ) through a double lane change:
    /// the preview control follows the path far closer than pure pursuit with the same preview
    /// time (1 s), which cuts the corners: largest errors 0.014 and 0.50 m, measured (0.016 and
    /// 30 times asserted).
    #[test]
    fn the_preview_driver_follows_a_lane_change_closer_than_pure_pursuit() {
        let (u, wheelbase, tau) = (60.0 / 3.6, 3.7, 0.1);
        let path = LaneChange {
            start_m: 20.0,
            offset_m: 3.5,
            transition_m: 30.0,
            hold_m: 20.0,
            double: true,
        };
        let run = |law: SteeringLaw, tp: f64| -> f64 {
            let d = driver(law, (tp, 5.0), (wheelbase, 0.0), path);
            let gain = u / wheelbase;
            let (mut x, mut y, mut psi, mut r, mut sw) = (0.0f64, 0.0f64, 0.0f64, 0.0, 0.0);
            let dt = 1e-3;
            let mut worst: f64 = 0.0;
            for k in 0..(150.0 / u / dt) as usize {
                if k % 10 == 0 {
                    sw = d.command(&Observation {
                        x,
                        y,
                        psi,
                        u,
                        vy_ref: u * psi.sin(),
                        yaw_rate: r,
                    });
                }
                let delta = sw / 20.0;
                r += dt * (gain * delta - r) / tau;
                psi += dt * r;
                x += dt * u * psi.cos();
                y += dt * u * psi.sin();
                worst = worst.max((y - path.y(x)).abs());
            }
            worst
        };
        let preview = run(
            SteeringLaw::Preview {
                points: 10,
                yaw_lag_s: tau,
                smoothing: 1e-3,
            },
            1.0,
        );
        let pursuit = run(SteeringLaw::PurePursuit, 1.0);
        println!("largest lateral error: preview {preview:.4} m, pure pursuit {pursuit:.4} m");
        assert!(
            preview < 0.016 && pursuit > 30.0 * preview,
            "{preview} {pursuit}"
        );
    }
}
