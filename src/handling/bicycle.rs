//! The linear single-track (bicycle) model of a two-axle vehicle, derived from the multibody
//! model's data: the reference of the understeer test and of the steering frequency response.

use crate::error::{Error, Result};
use crate::model::{ElementKind, Model};
use realfft::num_complex::Complex64;

/// The linear bicycle model with the tyres' aligning moments and the dual tyres' scrub:
///
/// m (v̇ + u r) = F_f + F_r,  I_z ṙ = (a − t_f) F_f − (b + t_r) F_r − S r/u,
/// F_f = C_f α_f, α_f = δ − (v + a r)/u,  F_r = C_r α_r, α_r = −(v − b r)/u,
///
/// with v the lateral velocity of the centre of mass, r the yaw rate, u the forward speed, δ the
/// front road-wheel angle, a and b the distances of the front and rear axle from the centre of
/// mass, C the axle cornering stiffnesses and t the pneumatic trails (the aligning moment
/// −t F moves each axle's force behind its contact centre).
///
/// S r/u is the yaw moment of twin tyres on one hub: turning at r, the pair's outer tyre
/// rolls r s faster than the inner one (s the twin spacing) at the same wheel speed, so their
/// slip ratios differ by r s/u and their longitudinal forces by C_κ r s/u, a moment
/// C_κ s² r/(2u) against the turn; S = Σ over the pairs of C_κ s²/2, C_κ the longitudinal slip
/// stiffness of one tyre at its static load.
///
/// −P φ a_y is the yaw moment of twin tyres on an axle that rolls by φ a_y relative to the road
/// (φ its roll gradient, rad/(m/s²), positive in a left turn when the right-hand side goes
/// down): a pair's two deflections differ by φ a_y s, their effective rolling radii by
/// R_e' φ a_y s (R_e' = −dR_e/dρ of the .tir's rolling-radius law), so at one wheel speed their
/// slip ratios differ by R_e' φ a_y s/R_e and their longitudinal forces by C_κ times that: the
/// tyre nearer the turn's outside, the more deflected one, rolls on the smaller radius and
/// brakes. P = Σ over the axle's pairs of C_κ s² R_e'/(2 R_e) at the static load. The roll
/// gradient is the vehicle's (roll stiffness and load transfer), which this model does not
/// have: the ramp steer measures it ([`Bicycle::axle_compliances_with`]).
///
/// Steady state: δ = L/R + K a_y with the understeer gradient
/// K = m/L' · ((b + t_r)/C_f − (a − t_f)/C_r), L' = a − t_f + b + t_r, without the scrub; each
/// axle's slip angle per lateral acceleration (its cornering compliance) is
/// D_f = m (b + t_r)/(L' C_f), D_r = m (a − t_f)/(L' C_r), K = D_f − D_r. The scrub shifts
/// S/u² of lateral force per a_y to the front axle (D_f + S/(u² L' C_f), D_r − S/(u² L' C_r)):
/// the gradient at speed u is K + S/(u² L') (1/C_f + 1/C_r). The twins' load split shifts
/// P_f φ_f + P_r φ_r more per a_y the same way.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Bicycle {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Yaw inertia about the centre of mass, kg m².
    pub yaw_inertia_kg_m2: f64,
    /// Front axle ahead of the centre of mass, m.
    pub a_m: f64,
    /// Rear axle behind the centre of mass, m.
    pub b_m: f64,
    /// Front axle cornering stiffness (both sides), N/rad.
    pub cf_n_rad: f64,
    /// Rear axle cornering stiffness (every tyre of the axle), N/rad.
    pub cr_n_rad: f64,
    /// Front pneumatic trail, m.
    pub tf_m: f64,
    /// Rear pneumatic trail, m.
    pub tr_m: f64,
    /// The twin tyres' scrub coefficient S = Σ C_κ s²/2 over the pairs, N m² (0 without
    /// twins).
    pub dual_scrub_n_m2: f64,
    /// The twin tyres' load-split coefficient P = Σ C_κ s² R_e'/(2 R_e) of the front axle's
    /// pairs, N m/rad (0 without twins).
    pub dual_split_front_n_m: f64,
    /// The same of the rear axle's pairs, N m/rad.
    pub dual_split_rear_n_m: f64,
}

impl Bicycle {
    /// Wheelbase L = a + b, m.
    pub fn wheelbase(&self) -> f64 {
        self.a_m + self.b_m
    }

    fn effective_wheelbase(&self) -> f64 {
        self.a_m - self.tf_m + self.b_m + self.tr_m
    }

    /// Cornering compliances (D_f, D_r): each axle's slip angle per lateral acceleration
    /// from the cornering stiffnesses and trails alone (no scrub), rad/(m/s²).
    pub fn axle_compliances(&self) -> (f64, f64) {
        self.axle_compliances_at(f64::INFINITY)
    }

    /// Cornering compliances (D_f, D_r) at forward speed `u` (m/s), with the twin tyres'
    /// scrub, rad/(m/s²).
    pub fn axle_compliances_at(&self, u: f64) -> (f64, f64) {
        self.axle_compliances_with(u, [0.0, 0.0])
    }

    /// Cornering compliances (D_f, D_r) at forward speed `u` (m/s) with the twin tyres' scrub
    /// and their load split on axles rolling by `roll_gradients` = [φ_f, φ_r] relative to the
    /// road (rad/(m/s²), positive: the right-hand side down in a left turn), rad/(m/s²).
    pub fn axle_compliances_with(&self, u: f64, roll_gradients: [f64; 2]) -> (f64, f64) {
        let l = self.effective_wheelbase();
        let scrub = if self.dual_scrub_n_m2 == 0.0 {
            0.0
        } else {
            self.dual_scrub_n_m2 / (u * u)
        };
        let split = |p: f64, phi: f64| if p == 0.0 { 0.0 } else { p * phi };
        let shift = scrub
            + split(self.dual_split_front_n_m, roll_gradients[0])
            + split(self.dual_split_rear_n_m, roll_gradients[1]);
        (
            (self.mass_kg * (self.b_m + self.tr_m) + shift) / (l * self.cf_n_rad),
            (self.mass_kg * (self.a_m - self.tf_m) - shift) / (l * self.cr_n_rad),
        )
    }

    /// The understeer gradient K = D_f − D_r from the cornering stiffnesses and trails alone,
    /// rad/(m/s²) (positive: understeer).
    pub fn understeer_gradient(&self) -> f64 {
        let (df, dr) = self.axle_compliances();
        df - dr
    }

    /// The understeer gradient at forward speed `u` (m/s), with the twin tyres' scrub,
    /// rad/(m/s²).
    pub fn understeer_gradient_at(&self, u: f64) -> f64 {
        let (df, dr) = self.axle_compliances_at(u);
        df - dr
    }

    /// The understeer gradient at forward speed `u` (m/s) with the twin tyres' scrub and their
    /// load split on axles rolling by `roll_gradients` (rad/(m/s²)), rad/(m/s²).
    pub fn understeer_gradient_with(&self, u: f64, roll_gradients: [f64; 2]) -> f64 {
        let (df, dr) = self.axle_compliances_with(u, roll_gradients);
        df - dr
    }

    /// Steady-state yaw-rate gain r/δ = u/(L + K(u) u²) at forward speed `u` (m/s), 1/s.
    pub fn yaw_rate_gain(&self, u: f64) -> f64 {
        u / (self.wheelbase() + self.understeer_gradient_at(u) * u * u)
    }

    /// The yaw-rate response r/δ (1/s) at frequency `f_hz` and forward speed `u` (m/s), with
    /// the scrub (the load split needs the roll, which this model does not have).
    pub fn yaw_rate_response(&self, u: f64, f_hz: f64) -> Complex64 {
        let s = Complex64::new(0.0, std::f64::consts::TAU * f_hz);
        let (m, iz, a, b) = (self.mass_kg, self.yaw_inertia_kg_m2, self.a_m, self.b_m);
        let (cf, cr) = (self.cf_n_rad, self.cr_n_rad);
        let (am, bm) = (a - self.tf_m, b + self.tr_m);
        // [m s + (Cf + Cr)/u,   m u + (a Cf − b Cr)/u ] [v]   [Cf   ]
        // [(a' Cf − b' Cr)/u,   Iz s + (a' a Cf + b' b Cr)/u] [r] = [a' Cf] δ
        let m11 = s * m + (cf + cr) / u;
        let m12 = Complex64::new(m * u + (a * cf - b * cr) / u, 0.0);
        let m21 = Complex64::new((am * cf - bm * cr) / u, 0.0);
        let m22 = s * iz + (am * a * cf + bm * b * cr + self.dual_scrub_n_m2) / u;
        let (b1, b2) = (cf, am * cf);
        let det = m11 * m22 - m12 * m21;
        (m11 * b2 - m21 * b1) / det
    }

    /// The bicycle model of a two-axle model standing on a flat road: mass, centre of mass and
    /// yaw inertia from every link at the design pose; the axles at the tyres' wheel centres
    /// (tyres within 0.5 m in x form one axle); the static axle loads by the lever rule, shared
    /// equally by the axle's contacts (a twin tyre is two); each axle's cornering stiffness
    /// and pneumatic trail from its tyre files at that load (slope of F_y and M_z at zero slip
    /// angle, no camber, free rolling at `speed_m_s`); each twin pair's scrub from its tyre's
    /// slip stiffness C_κ at that load (slope of F_x at zero slip ratio) and its load split
    /// from the slope R_e' of the effective rolling radius at the static deflection. Fails
    /// unless there are exactly two axles.
    pub fn from_model(model: &Model, gravity: f64, speed_m_s: f64) -> Result<Bicycle> {
        let poses = model.design_poses();
        let (mut m, mut mx, mut my) = (0.0, 0.0, 0.0);
        for (l, link) in model.links.iter().enumerate() {
            if let Some(i) = link.inertial {
                let p = (poses[l] * i.origin).translation.vector;
                m += i.mass;
                mx += i.mass * p.x;
                my += i.mass * p.y;
            }
        }
        if !(m > 0.0) {
            return Err(Error::Input(
                "the bicycle model needs a model with mass".into(),
            ));
        }
        let (xc, yc) = (mx / m, my / m);
        let mut iz = 0.0;
        for (l, link) in model.links.iter().enumerate() {
            if let Some(i) = link.inertial {
                let p = poses[l] * i.origin;
                let r = p.rotation.to_rotation_matrix();
                let iw = r.matrix() * i.inertia * r.matrix().transpose();
                let d = p.translation.vector;
                iz += iw[(2, 2)] + i.mass * ((d.x - xc).powi(2) + (d.y - yc).powi(2));
            }
        }
        // Axles: tyres grouped by the x of their wheel centres.
        let mut axles: Vec<(f64, Vec<usize>)> = Vec::new();
        for (e, spec) in model.elements.iter().enumerate() {
            if let ElementKind::Tyre(_) = spec.kind {
                let x = (poses[spec.b.link] * spec.b.pose).translation.x;
                match axles.iter_mut().find(|a| (a.0 - x).abs() < 0.5) {
                    Some(a) => a.1.push(e),
                    None => axles.push((x, vec![e])),
                }
            }
        }
        if axles.len() != 2 {
            return Err(Error::Input(format!(
                "the bicycle model needs a two-axle vehicle; the model's tyres stand on {} axle positions",
                axles.len()
            )));
        }
        axles.sort_by(|p, q| q.0.total_cmp(&p.0));
        let (xf, xr) = (axles[0].0, axles[1].0);
        let (a, b) = (xf - xc, xc - xr);
        if !(a > 0.0 && b > 0.0) {
            return Err(Error::Input(format!(
                "the centre of mass (x = {xc:.3} m) is not between the axles (x = {xf:.3}, {xr:.3} m)"
            )));
        }
        let w = m * gravity;
        let loads = [w * b / (a + b), w * a / (a + b)];
        let mut c = [0.0; 2];
        let mut t = [0.0; 2];
        let mut scrub = 0.0;
        let mut split = [0.0; 2];
        for (k, (_, tyres)) in axles.iter().enumerate() {
            let contacts: Vec<(&crate::model::tyre_params::TyreParams, f64)> = tyres
                .iter()
                .map(|&e| match &model.elements[e].kind {
                    ElementKind::Tyre(s) => (&*s.params, s.twin_spacing_m.max(0.0)),
                    _ => unreachable!("tyres only"),
                })
                .collect();
            let count = |twin: f64| if twin > 0.0 { 2.0 } else { 1.0 };
            let n: f64 = contacts.iter().map(|c| count(c.1)).sum();
            let fz = loads[k] / n;
            let (mut cy, mut cm) = (0.0, 0.0);
            for (p, twin) in contacts {
                let h = 0.05; // deg
                let plus = crate::tyres::curve::point(p, fz, h, 0.0, 0.0, speed_m_s);
                let minus = crate::tyres::curve::point(p, fz, -h, 0.0, 0.0, speed_m_s);
                let da = 2.0 * h.to_radians();
                cy += count(twin) * (plus.fy_n - minus.fy_n) / da;
                cm += count(twin) * (plus.mz_nm - minus.mz_nm) / da;
                if twin > 0.0 {
                    let dk = 1e-4;
                    let fore = crate::tyres::curve::point(p, fz, 0.0, dk, 0.0, speed_m_s);
                    let aft = crate::tyres::curve::point(p, fz, 0.0, -dk, 0.0, speed_m_s);
                    let c_kappa = (fore.fx_n - aft.fx_n) / (2.0 * dk);
                    scrub += c_kappa.abs() * twin * twin / 2.0;
                    split[k] += c_kappa.abs() * twin * twin / 2.0 * radius_slope(p, fz, speed_m_s);
                }
            }
            // ISO-W: F_y = −C α for a positive slip angle; the trail t = −M_z/F_y.
            c[k] = cy.abs();
            t[k] = -cm / cy;
        }
        Ok(Bicycle {
            mass_kg: m,
            yaw_inertia_kg_m2: iz,
            a_m: a,
            b_m: b,
            cf_n_rad: c[0],
            cr_n_rad: c[1],
            tf_m: t[0],
            tr_m: t[1],
            dual_scrub_n_m2: scrub,
            dual_split_front_n_m: split[0],
            dual_split_rear_n_m: split[1],
        })
    }
}

/// R_e'/R_e = −(dR_e/dρ)/R_e at load `fz` (N), free rolling at `speed` (m/s): how fast the
/// .tir's effective rolling radius falls with the deflection, relative (central difference of
/// 1e-5 m), 1/m.
fn radius_slope(p: &crate::model::tyre_params::TyreParams, fz: f64, speed: f64) -> f64 {
    use crate::elements::tyre::{mf52, vertical};
    let rho = vertical::deflection_at(p, fz);
    let cz = p.vertical_stiffness();
    let re = |rho: f64| {
        // the spin of free rolling at this radius (Q_V1's speed term), two fixed-point passes
        let mut r = p.c.unloaded_radius;
        for _ in 0..2 {
            r = mf52::rolling_radius(&p.c, cz, rho, speed / r);
        }
        r
    };
    let h = 1e-5;
    -(re(rho + h) - re(rho - h)) / (2.0 * h) / re(rho)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn truck() -> Bicycle {
        Bicycle {
            mass_kg: 18000.0,
            yaw_inertia_kg_m2: 60000.0,
            a_m: 2.3,
            b_m: 1.4,
            cf_n_rad: 4.0e5,
            cr_n_rad: 6.5e5,
            tf_m: 0.05,
            tr_m: 0.04,
            dual_scrub_n_m2: 0.0,
            dual_split_front_n_m: 0.0,
            dual_split_rear_n_m: 0.0,
        }
    }

    /// At zero frequency the response is the steady-state gain u/(L + K u²).
    #[test]
    fn the_response_tends_to_the_steady_state_gain() {
        let b = truck();
        let h = b.yaw_rate_response(20.0, 1e-6);
        assert!((h.re / b.yaw_rate_gain(20.0) - 1.0).abs() < 1e-9, "{h}");
        assert!(h.arg().abs() < 1e-4, "{}", h.arg());
    }

    /// Without trails, K is the textbook m/L (b/C_f − a/C_r).
    #[test]
    fn without_trails_the_gradient_is_the_textbook_one() {
        let b = Bicycle {
            tf_m: 0.0,
            tr_m: 0.0,
            ..truck()
        };
        let l = b.wheelbase();
        let k = b.mass_kg / l * (b.b_m / b.cf_n_rad - b.a_m / b.cr_n_rad);
        assert!((b.understeer_gradient() - k).abs() < 1e-15);
    }

    /// The scrub moment S r/u in the steady state of the dynamic equations: the yaw-rate gain
    /// from the response at zero frequency equals u/(L + K(u) u²) with K(u) the gradient with
    /// the scrub's S/(u² L') (1/C_f + 1/C_r), which is larger at low speed.
    #[test]
    fn the_scrub_raises_the_gradient_as_its_steady_state() {
        let b = Bicycle {
            dual_scrub_n_m2: 2.6e4,
            ..truck()
        };
        for u in [8.0, 16.0, 25.0] {
            let h = b.yaw_rate_response(u, 1e-7);
            assert!((h.re / b.yaw_rate_gain(u) - 1.0).abs() < 1e-9, "{u}: {h}");
            let l = b.a_m - b.tf_m + b.b_m + b.tr_m;
            let extra = 2.6e4 / (u * u * l) * (1.0 / b.cf_n_rad + 1.0 / b.cr_n_rad);
            let k = b.understeer_gradient_at(u) - b.understeer_gradient();
            assert!((k / extra - 1.0).abs() < 1e-12, "{u}: {k} vs {extra}");
        }
        assert_eq!(
            b.understeer_gradient_at(f64::INFINITY),
            b.understeer_gradient()
        );
    }

    /// The load split's radius slope is the derivative of the .tir's rolling-radius law,
    /// R_e = R_Ω − ρ0 (D atan(B ρ/ρ0) + F ρ/ρ0), ρ0 = Fz0/Cz: −dR_e/dρ = D B/(1 + (B ρ/ρ0)²) + F,
    /// at the deflection of a twin tyre's static load (no Q_V1 in the file, so R_Ω = R0 Q_RE0).
    #[test]
    fn the_radius_slope_is_the_rolling_radius_laws_derivative() {
        use crate::elements::tyre::{mf52, vertical};
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("urdf/tyres/CityBus_Pac02Tire.tir");
        let p = crate::model::tyre_params::TyreParams::read(&path).unwrap();
        let c = &p.c;
        assert_eq!(c.q_v1, 0.0);
        for fz in [10e3, 28e3, 45e3] {
            let rho = vertical::deflection_at(&p, fz);
            let rho0 = c.fnomin / p.vertical_stiffness();
            let x = c.breff * rho / rho0;
            let slope = c.dreff * c.breff / (1.0 + x * x) + c.freff;
            let re = mf52::rolling_radius(c, p.vertical_stiffness(), rho, 0.0);
            let got = radius_slope(&p, fz, 16.7);
            // the central difference's truncation: 1.7e-7 at 10 kN, where the curve bends most
            assert!(
                (got / (slope / re) - 1.0).abs() < 5e-7,
                "{fz}: {got} vs {}",
                slope / re
            );
        }
    }

    /// The load split adds P φ/L' (1/C_f + 1/C_r) to K for an axle rolling by φ per a_y, the
    /// front's and the rear's alike, and nothing at zero roll.
    #[test]
    fn the_load_split_shifts_the_gradient_as_the_scrub_does() {
        let b = Bicycle {
            dual_scrub_n_m2: 2.6e4,
            dual_split_front_n_m: 3.0e3,
            dual_split_rear_n_m: 1.2e4,
            ..truck()
        };
        let l = b.a_m - b.tf_m + b.b_m + b.tr_m;
        let lever = (1.0 / b.cf_n_rad + 1.0 / b.cr_n_rad) / l;
        let u = 16.0;
        assert_eq!(
            b.understeer_gradient_with(u, [0.0, 0.0]),
            b.understeer_gradient_at(u)
        );
        let phi = [0.002, 0.0045];
        let k = b.understeer_gradient_with(u, phi) - b.understeer_gradient_at(u);
        let want = (3.0e3 * phi[0] + 1.2e4 * phi[1]) * lever;
        assert!((k / want - 1.0).abs() < 1e-12, "{k} vs {want}");
    }
}
