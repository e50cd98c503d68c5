//! The roll-plane model of the front axle: 4 degrees of freedom, 8 states.
//!
//! Coordinates: `chassis_z_m`, `chassis_roll_rad` (the front part of the tractor's sprung mass,
//! roll positive left side up, ISO 8855) and either
//! - **rigid axle** (leaf-sprung beam): `axle_z_m`, `axle_roll_rad`, springs at the spring track,
//!   dampers at the damper track, tyres at the wheel track, an anti-roll bar between chassis and
//!   axle roll; or
//! - **IFS** (independent front suspension): `wheel_left_z_m`, `wheel_right_z_m`, spring and
//!   damper at each wheel (wheel rates), an anti-roll bar on chassis roll minus wheel roll.
//!
//! Two controllable dampers (left, right); road inputs on track 0 (left) and 1 (right). The cab
//! is not part of this model: its "cab" acceleration is the chassis vertical acceleration at the
//! driver's lateral position.

use super::lumped::{Lumped, Output};
use super::{OutputKind, RideModel};
use crate::error::Result;

/// Which front suspension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RollVariant {
    /// Beam axle on leaf springs.
    RigidAxle,
    /// Independent front suspension (two wheel bodies).
    Ifs,
}

/// Roll-plane parameters (SI; lateral positions y, left positive).
#[derive(Debug, Clone, PartialEq)]
pub struct RollPlane {
    /// Sprung mass carried by the front suspension, kg.
    pub m_chassis: f64,
    /// Its roll inertia, kg m².
    pub i_chassis: f64,
    /// Driver position (lateral), m.
    pub y_driver: f64,
    /// Wheel track (tyre contact points at ± half of it), m.
    pub track: f64,
    /// Tyre stiffness per side, N/m.
    pub kt: f64,
    /// Spring stiffness per side, N/m (spring rate for the rigid axle, wheel rate for IFS).
    pub k_spring: f64,
    /// Anti-roll bar stiffness, N m/rad.
    pub k_arb: f64,
    /// Rigid axle: mass (kg), roll inertia (kg m²), spring track (m), damper track (m).
    pub axle: (f64, f64, f64, f64),
    /// IFS wheel (unsprung) mass per side, kg.
    pub m_wheel: f64,
}

impl Default for RollPlane {
    /// A generic front axle seen from ahead (6 t sprung, the quarter truck's springs and tyres, a
    /// 2.04 m track), for unit tests; the ride models `roll` and `roll-ifs` are derived from the
    /// multibody tractor ([`RollPlane::from_vehicle`]).
    fn default() -> Self {
        RollPlane {
            m_chassis: 6000.0,
            i_chassis: 4000.0,
            y_driver: 0.6,
            track: 2.04,
            kt: 1.0e6,
            k_spring: 3.0e5,
            k_arb: 2.0e5,
            axle: (700.0, 450.0, 0.9, 1.0),
            m_wheel: 350.0,
        }
    }
}

impl RollPlane {
    /// The lumped model of a variant.
    pub fn lumped(&self, variant: RollVariant) -> Lumped {
        let mut l = Lumped::default();
        let z = l.coord("chassis_z_m", self.m_chassis);
        let phi = l.coord("chassis_roll_rad", self.i_chassis);
        let chassis = |y: f64| vec![(z, 1.0), (phi, y)];
        let r_left = l.road_input(0, 0.0);
        let r_right = l.road_input(1, 0.0);
        let t = 0.5 * self.track;
        match variant {
            RollVariant::RigidAxle => {
                let (m, i, s_track, d_track) = self.axle;
                let za = l.coord("axle_z_m", m);
                let pa = l.coord("axle_roll_rad", i);
                let axle = |y: f64| vec![(za, 1.0), (pa, y)];
                let (s, d) = (0.5 * s_track, 0.5 * d_track);
                l.connect(
                    "spring_left",
                    chassis(s),
                    axle(s),
                    vec![],
                    self.k_spring,
                    0.0,
                );
                l.connect(
                    "spring_right",
                    chassis(-s),
                    axle(-s),
                    vec![],
                    self.k_spring,
                    0.0,
                );
                l.connect(
                    "anti_roll_bar",
                    vec![(phi, 1.0)],
                    vec![(pa, 1.0)],
                    vec![],
                    self.k_arb,
                    0.0,
                );
                let dl = l.connect("front_left", chassis(d), axle(d), vec![], 0.0, 0.0);
                let dr = l.connect("front_right", chassis(-d), axle(-d), vec![], 0.0, 0.0);
                self.finish(l, [dl, dr], [r_left, r_right], [axle(t), axle(-t)], chassis)
            }
            RollVariant::Ifs => {
                let wl = l.coord("wheel_left_z_m", self.m_wheel);
                let wr = l.coord("wheel_right_z_m", self.m_wheel);
                l.connect(
                    "spring_left",
                    chassis(t),
                    vec![(wl, 1.0)],
                    vec![],
                    self.k_spring,
                    0.0,
                );
                l.connect(
                    "spring_right",
                    chassis(-t),
                    vec![(wr, 1.0)],
                    vec![],
                    self.k_spring,
                    0.0,
                );
                l.connect(
                    "anti_roll_bar",
                    vec![(phi, 1.0)],
                    vec![(wl, 0.5 / t), (wr, -0.5 / t)],
                    vec![],
                    self.k_arb,
                    0.0,
                );
                let dl = l.connect("front_left", chassis(t), vec![(wl, 1.0)], vec![], 0.0, 0.0);
                let dr = l.connect(
                    "front_right",
                    chassis(-t),
                    vec![(wr, 1.0)],
                    vec![],
                    0.0,
                    0.0,
                );
                self.finish(
                    l,
                    [dl, dr],
                    [r_left, r_right],
                    [vec![(wl, 1.0)], vec![(wr, 1.0)]],
                    chassis,
                )
            }
        }
    }

    /// Dampers, tyres and outputs common to both variants.
    fn finish(
        &self,
        mut l: Lumped,
        [dl, dr]: [usize; 2],
        [r_left, r_right]: [usize; 2],
        [wheel_left, wheel_right]: [Vec<(usize, f64)>; 2],
        chassis: impl Fn(f64) -> Vec<(usize, f64)>,
    ) -> Lumped {
        l.damper(dl, 1.0);
        l.damper(dr, 1.0);
        let tl = l.connect(
            "tyre_left",
            wheel_left,
            vec![],
            vec![(r_left, 1.0)],
            self.kt,
            0.0,
        );
        let tr = l.connect(
            "tyre_right",
            wheel_right,
            vec![],
            vec![(r_right, 1.0)],
            self.kt,
            0.0,
        );
        l.output(
            "cab_accel_z_m_s2",
            OutputKind::Accel,
            Output::Accel(chassis(self.y_driver)),
        );
        l.output(
            "tyre_force_front_left_n",
            OutputKind::TyreForce,
            Output::SpringForce(tl, 1.0),
        );
        l.output(
            "tyre_force_front_right_n",
            OutputKind::TyreForce,
            Output::SpringForce(tr, 1.0),
        );
        l.output(
            "susp_defl_front_left_m",
            OutputKind::Deflection,
            Output::Deflection(dl, 1.0),
        );
        l.output(
            "susp_defl_front_right_m",
            OutputKind::Deflection,
            Output::Deflection(dr, 1.0),
        );
        l.output(
            "chassis_roll_accel_rad_s2",
            OutputKind::Other,
            Output::Accel(vec![(1, 1.0)]),
        );
        l
    }

    /// The assembled model.
    pub fn model(&self, variant: RollVariant) -> Result<RideModel> {
        let name = match variant {
            RollVariant::RigidAxle => "roll-rigid",
            RollVariant::Ifs => "roll-ifs",
        };
        self.lumped(variant).assemble(name, self.track)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    #[test]
    fn roll_under_a_steady_moment_is_the_series_roll_stiffness() {
        // A roll moment on the chassis: springs (+ anti-roll bar) and tyres act as two torsion
        // springs in series, K_s = k s²/2 + K_arb and K_t = k_t T²/2.
        let p = RollPlane::default();
        let m_x = 10e3;
        for (variant, s_track) in [
            (RollVariant::RigidAxle, p.axle.2),
            (RollVariant::Ifs, p.track),
        ] {
            let l = p.lumped(variant);
            let (k, _) = l.matrices(false);
            let mut f = DVector::zeros(l.coords.len());
            f[1] = m_x;
            let q = k.lu().solve(&f).unwrap();
            let ks = p.k_spring * s_track * s_track / 2.0 + p.k_arb;
            let kt = p.kt * p.track * p.track / 2.0;
            let want = m_x * (1.0 / ks + 1.0 / kt);
            assert!(
                (q[1] / want - 1.0).abs() < 1e-9,
                "{variant:?}: {} vs {want}",
                q[1]
            );
            assert!(q[0].abs() < 1e-12, "no bounce under pure roll");
            let m = p.model(variant).unwrap();
            assert_eq!(m.ss.a.nrows(), 8);
            assert_eq!(m.dampers.len(), 2);
            assert_eq!(m.tracks(), 2);
        }
    }
}
