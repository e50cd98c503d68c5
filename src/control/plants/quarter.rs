//! The quarter truck (2 DoF, front corner), written out by hand: the reference the lumped
//! assembler is checked against.

use super::StateSpace;
use nalgebra::DMatrix;

/// Quarter truck (front corner) parameters, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterTruck {
    /// Sprung mass, kg.
    pub m_s: f64,
    /// Unsprung mass, kg.
    pub m_u: f64,
    /// Suspension stiffness, N/m.
    pub k_s: f64,
    /// Passive (minimum) suspension damping, N s/m.
    pub c_s: f64,
    /// Tyre stiffness, N/m.
    pub k_t: f64,
}

impl Default for QuarterTruck {
    /// The shipped quarter car's values (urdf/quarter_car.urdf) written out, with a low base
    /// damping, for unit tests; the ride model `quarter` reads them from the file
    /// ([`QuarterTruck::shipped`]).
    fn default() -> Self {
        QuarterTruck {
            m_s: 3000.0,
            m_u: 350.0,
            k_s: 3.0e5,
            c_s: 2.0e3,
            k_t: 1.0e6,
        }
    }
}

impl QuarterTruck {
    /// States x = [z_s − z_u (m), ż_s (m/s), z_u − z_r (m), ż_u (m/s)]; input u = the
    /// controllable damper force (N, positive in the sense of the damper velocity ż_s − ż_u, as a
    /// damper c·v: it acts as −u on the sprung and +u on the unsprung mass); road input
    /// w = ż_r (m/s). Outputs y = [z̈_s (m/s²), dynamic tyre
    /// force k_t (z_u − z_r) (N), suspension deflection z_s − z_u (m)].
    pub fn state_space(&self) -> StateSpace {
        let (ms, mu, ks, cs, kt) = (self.m_s, self.m_u, self.k_s, self.c_s, self.k_t);
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[
                0.0,
                1.0,
                0.0,
                -1.0, //
                -ks / ms,
                -cs / ms,
                0.0,
                cs / ms, //
                0.0,
                0.0,
                0.0,
                1.0, //
                ks / mu,
                cs / mu,
                -kt / mu,
                -cs / mu,
            ],
        );
        let b_u = DMatrix::from_row_slice(4, 1, &[0.0, -1.0 / ms, 0.0, 1.0 / mu]);
        let b_w = DMatrix::from_row_slice(4, 1, &[0.0, 0.0, -1.0, 0.0]);
        let c = DMatrix::from_row_slice(
            3,
            4,
            &[
                -ks / ms,
                -cs / ms,
                0.0,
                cs / ms, //
                0.0,
                0.0,
                kt,
                0.0, //
                1.0,
                0.0,
                0.0,
                0.0,
            ],
        );
        let d_u = DMatrix::from_row_slice(3, 1, &[-1.0 / ms, 0.0, 0.0]);
        let d_w = DMatrix::zeros(3, 1);
        StateSpace {
            states: [
                "susp_defl_m",
                "body_vel_m_s",
                "tyre_defl_m",
                "wheel_vel_m_s",
            ]
            .map(String::from)
            .to_vec(),
            outputs: ["body_accel_m_s2", "tyre_force_n", "susp_defl_m"]
                .map(String::from)
                .to_vec(),
            a,
            b_u,
            b_w,
            c,
            d_u,
            d_w,
        }
    }
}

/// The shipped quarter car (urdf/quarter_car.urdf), relative to the working directory.
pub const QUARTER_CAR: &str = "urdf/quarter_car.urdf";

impl QuarterTruck {
    /// The quarter truck of a quarter-car model: the masses of its links `sprung` and
    /// `unsprung`, the stiffness and damping of its spring–damper `suspension` and the stiffness
    /// of its spring–damper `tyre` (urdf/quarter_car.urdf's names).
    pub fn from_model(model: &crate::model::Model) -> crate::error::Result<QuarterTruck> {
        use crate::error::Error;
        use crate::model::ElementKind;
        let mass = |name: &str| {
            model
                .link_index(name)
                .and_then(|l| model.links[l].inertial)
                .map(|i| i.mass)
                .ok_or_else(|| {
                    Error::Input(format!(
                        "{}: the quarter truck needs a link `{name}` with a mass",
                        model.source
                    ))
                })
        };
        let spring = |name: &str| match model.element_index(name).map(|e| &model.elements[e].kind) {
            Some(ElementKind::SpringDamper {
                stiffness, damping, ..
            }) => Ok((*stiffness, *damping)),
            _ => Err(Error::Input(format!(
                "{}: the quarter truck needs a spring_damper `{name}`",
                model.source
            ))),
        };
        let (k_s, c_s) = spring("suspension")?;
        Ok(QuarterTruck {
            m_s: mass("sprung")?,
            m_u: mass("unsprung")?,
            k_s,
            c_s,
            k_t: spring("tyre")?.0,
        })
    }

    /// The quarter truck of the shipped quarter car ([`QUARTER_CAR`], found from the working
    /// directory or this crate's source folder).
    pub fn shipped() -> crate::error::Result<QuarterTruck> {
        let path = super::shipped_file(QUARTER_CAR, "the quarter truck")?;
        let model = crate::model::load(&path, &crate::model::LoadOptions::default())?;
        Self::from_model(&model)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;

    #[test]
    fn quarter_truck_frequency_response_matches_the_two_mass_closed_form() {
        // |z̈_s / ż_r| from the state space against the direct 2×2 solve of the equations of motion.
        let p = QuarterTruck::default();
        let ss = p.state_space();
        for f in [0.5, 1.4, 5.0, 9.7, 20.0] {
            let w = std::f64::consts::TAU * f;
            let jw = Complex::new(0.0, w);
            let n = 4;
            let m = DMatrix::<Complex<f64>>::identity(n, n) * jw - ss.a.map(Complex::from);
            let x = m.lu().solve(&ss.b_w.map(Complex::from)).unwrap();
            let y = ss.c.map(Complex::from) * x;
            // Closed form with road displacement z_r = ż_r / (jω).
            let (ms, mu, ks, cs, kt) = (p.m_s, p.m_u, p.k_s, p.c_s, p.k_t);
            let a11 = Complex::from(ks - w * w * ms) + jw * cs;
            let a12 = -(Complex::from(ks) + jw * cs);
            let a22 = Complex::from(ks + kt - w * w * mu) + jw * cs;
            let zr = Complex::new(1.0, 0.0) / jw;
            let det = a11 * a22 - a12 * a12;
            let zs = -a12 * kt * zr / det;
            let accel = -w * w * zs;
            assert!((y[(0, 0)] - accel).norm() < 1e-9 * accel.norm(), "{f} Hz");
        }
    }
}
