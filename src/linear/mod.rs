//! Static equilibrium and linearisation of a multibody model (Adams/Linear's job): the
//! equations of motion of the constrained tree, M(q) q̈ = Q(q, q̇, u) + Gᵀλ, reduced to
//! independent coordinates z and linearised about the equilibrium into
//! ẋ = A x + B u + B_rate u̇, y = C x + D u + D_rate u̇ with x = [δz; ż].
//!
//! - Coordinates: the kinematic solver's unknowns q (one per scalar joint, rotation increments
//!   for ball, universal and floating joints). Prescribed (driven) joints are inputs. Of the
//!   rest, a set D of dependent coordinates is chosen (rotation increments first, then scalar
//!   joints in model order) so that the closure Jacobian G restricted to D has full rank; the
//!   others are the independent coordinates z — real joint coordinates, which the state names
//!   and which a controller reads exactly from the multibody world. The velocity basis is
//!   T(q) = [T_D; T_I] with T_I = I and G_D T_D = −G_I (so G T = 0).
//! - Reduced forces Q_z(z) = T(q)ᵀ Q(q(z)), with q(z) on the constraint manifold (the solver
//!   re-assembles the closures with z pinned): the stiffness K = −∂Q_z/∂z by central
//!   differences therefore includes the geometric stiffness of loaded closures. Damping
//!   C = −Tᵀ ∂Q/∂q̇ T, mass M_z = Tᵀ M T with M = Σ (J_vᵀ m J_v + J_ωᵀ I J_ω) at the centres of
//!   mass. At the equilibrium q̇ = 0, so there are no velocity-product terms.
//! - Forces: gravity, every force element evaluated with dt = 0 (its internal state held: an
//!   element with memory — friction, Maxwell branches — contributes its tangent at the
//!   equilibrium state, e.g. a leaf spring's small-amplitude sticking stiffness), scene loads and
//!   joint torques (inputs). A semi-active damper contributes nothing itself: its command input
//!   is the total force along its line (the plant of the lumped models; the passivity set acts
//!   in the loop, not in the linear model).
//! - Inputs: damper commands (N), driven joint coordinates (m or rad; their rates enter through
//!   B_rate), loads (N per unit signal) and joint torques (N m). Outputs: the scene's probes
//!   (positions, velocities, accelerations, joint coordinates, element channels) as deviations
//!   from the equilibrium, plus for each commanded damper the vertical velocities of its body
//!   (B) and wheel (A) points.
//!
//! Tyres are linearised at standstill: their vertical stiffness and damping act, their slip
//! forces do not (a ride linearisation).

mod build;
mod modes;
mod output;

pub use build::{linearize, LinearInput, LinearOutput, LinearizeSpec};
pub use modes::{modes, Mode};

use crate::error::{Error, Result};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// A linear state-space model of a multibody scene about its static equilibrium.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct LinearModel {
    /// The model's name.
    pub name: String,
    /// State names: the independent coordinates (`<joint>_m` / `_rad`), then their rates.
    pub states: Vec<String>,
    /// The independent coordinates: joint name and its value at the equilibrium (m or rad).
    pub coordinates: Vec<(String, f64)>,
    /// Input names (`<damper>_command_n`, `<joint>_m`, `force_<i>_n`, `<joint>_torque_nm`).
    pub inputs: Vec<String>,
    /// Output names (probe columns, `<damper>_v_body_m_s`, `<damper>_v_wheel_m_s`).
    pub outputs: Vec<String>,
    /// A (states × states).
    pub a: Vec<Vec<f64>>,
    /// B (states × inputs).
    pub b: Vec<Vec<f64>>,
    /// B_rate: the effect of the inputs' rates (driven joints' velocities), states × inputs.
    pub b_rate: Vec<Vec<f64>>,
    /// C (outputs × states).
    pub c: Vec<Vec<f64>>,
    /// D (outputs × inputs).
    pub d: Vec<Vec<f64>>,
    /// D_rate (outputs × inputs).
    pub d_rate: Vec<Vec<f64>>,
    /// Largest reduced force left at the equilibrium, N or N m.
    pub equilibrium_residual: f64,
    /// Newton iterations the equilibrium took.
    pub equilibrium_iterations: usize,
    /// The output the controllers weigh as the cab acceleration (from the scene's [control]).
    #[serde(default)]
    pub cab_accel: Option<String>,
    /// The outputs that are dynamic tyre forces.
    #[serde(default)]
    pub tyre_force: Vec<String>,
    /// The outputs that are suspension deflections.
    #[serde(default)]
    pub deflection: Vec<String>,
}

pub(crate) fn rows_of(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

fn from_rows(r: &[Vec<f64>], cols: usize, what: &str) -> Result<DMatrix<f64>> {
    if r.iter().any(|row| row.len() != cols) {
        return Err(Error::Input(format!(
            "linear model: matrix {what} has rows of the wrong length (expected {cols})"
        )));
    }
    Ok(DMatrix::from_fn(r.len(), cols, |i, j| r[i][j]))
}

impl LinearModel {
    /// A as a matrix.
    pub fn a(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.states.len(), self.states.len(), |i, j| self.a[i][j])
    }
    /// B as a matrix.
    pub fn b(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.states.len(), self.inputs.len(), |i, j| self.b[i][j])
    }
    /// B_rate as a matrix.
    pub fn b_rate(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.states.len(), self.inputs.len(), |i, j| {
            self.b_rate[i][j]
        })
    }
    /// C as a matrix.
    pub fn c(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.outputs.len(), self.states.len(), |i, j| self.c[i][j])
    }
    /// D as a matrix.
    pub fn d(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.outputs.len(), self.inputs.len(), |i, j| self.d[i][j])
    }
    /// D_rate as a matrix.
    pub fn d_rate(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.outputs.len(), self.inputs.len(), |i, j| {
            self.d_rate[i][j]
        })
    }

    /// The eigenvalues of A.
    pub fn eigenvalues(&self) -> Vec<num_complex_lite::Complex> {
        self.a()
            .complex_eigenvalues()
            .iter()
            .map(|c| num_complex_lite::Complex { re: c.re, im: c.im })
            .collect()
    }

    /// Writes `linear.json` and `a.csv`, `b.csv`, `c.csv`, `d.csv` (rows of numbers under a
    /// header of the column names) into `dir`.
    pub fn write(&self, dir: &std::path::Path) -> Result<()> {
        let io = |path: &std::path::Path, e: std::io::Error| Error::Io {
            path: path.to_path_buf(),
            source: e,
        };
        std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
        let json = serde_json::to_string_pretty(self)
            .map_err(|e| Error::Computation(format!("linear model to JSON: {e}")))?;
        let p = dir.join("linear.json");
        std::fs::write(&p, json).map_err(|e| io(&p, e))?;
        for (file, rows, cols, names) in [
            ("a.csv", &self.a, &self.states, &self.states),
            ("b.csv", &self.b, &self.inputs, &self.states),
            ("c.csv", &self.c, &self.states, &self.outputs),
            ("d.csv", &self.d, &self.inputs, &self.outputs),
        ] {
            let mut s = String::from("row");
            for c in cols {
                s.push(',');
                s.push_str(c);
            }
            s.push('\n');
            for (name, r) in names.iter().zip(rows.iter()) {
                s.push_str(name);
                for v in r {
                    s.push_str(&format!(",{v:.12e}"));
                }
                s.push('\n');
            }
            let p = dir.join(file);
            std::fs::write(&p, s).map_err(|e| io(&p, e))?;
        }
        Ok(())
    }

    /// Reads `linear.json` from `dir` (as [`LinearModel::write`] wrote it), checking the shapes.
    pub fn read(dir: &std::path::Path) -> Result<LinearModel> {
        let p = dir.join("linear.json");
        let text = crate::error::read_file(&p)?;
        let m: LinearModel = serde_json::from_str(&text)
            .map_err(|e| Error::Input(format!("{}: {e}", p.display())))?;
        let (n, i, o) = (m.states.len(), m.inputs.len(), m.outputs.len());
        for (what, rows, r, c) in [
            ("a", &m.a, n, n),
            ("b", &m.b, n, i),
            ("b_rate", &m.b_rate, n, i),
            ("c", &m.c, o, n),
            ("d", &m.d, o, i),
            ("d_rate", &m.d_rate, o, i),
        ] {
            if rows.len() != r {
                return Err(Error::Input(format!(
                    "{}: matrix {what} has {} rows, expected {r}",
                    p.display(),
                    rows.len()
                )));
            }
            from_rows(rows, c, what)?;
        }
        if m.coordinates.len() * 2 != n {
            return Err(Error::Input(format!(
                "{}: {} coordinates for {n} states",
                p.display(),
                m.coordinates.len()
            )));
        }
        Ok(m)
    }

    /// The index of output `name`.
    pub fn output(&self, name: &str) -> Result<usize> {
        self.outputs.iter().position(|o| o == name).ok_or_else(|| {
            Error::Input(format!(
                "linear model {}: no output `{name}` (outputs: {})",
                self.name,
                self.outputs.join(", ")
            ))
        })
    }

    /// The index of input `name`.
    pub fn input(&self, name: &str) -> Result<usize> {
        self.inputs.iter().position(|o| o == name).ok_or_else(|| {
            Error::Input(format!(
                "linear model {}: no input `{name}` (inputs: {})",
                self.name,
                self.inputs.join(", ")
            ))
        })
    }
}

/// A small complex number for eigenvalue reports (nalgebra's is not serde).
pub mod num_complex_lite {
    /// re + i im.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Complex {
        /// Real part.
        pub re: f64,
        /// Imaginary part.
        pub im: f64,
    }
}
