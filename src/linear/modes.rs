//! Normal modes of a multibody model about its static equilibrium (the engine-mount designer's
//! decoupling table).
//!
//! On the linearisation core ([`super::linearize`]): K, C and M_z in the independent
//! coordinates z at the static equilibrium.
//! - Undamped modes: K φ = ω² M_z φ (K symmetrised, (K + Kᵀ)/2: its finite-difference
//!   asymmetry is at the 1e-9 level for conservative elements), solved as the symmetric
//!   problem L⁻¹ K L⁻ᵀ y = ω² y with M_z = L Lᵀ (Cholesky), φ = L⁻ᵀ y.
//! - Damped modes: the eigenvalues λ of A = [0 I; −M⁻¹K −M⁻¹C]; freq_hz = |λ|/2π and
//!   damping_ratio = −Re λ/|λ|. Each undamped mode is paired with the eigenvalue (Im λ ≥ 0)
//!   nearest its modal estimate λ ≈ ω(−ζ + i√(1 − ζ²)), ζ = φᵀCφ/(2ω φᵀM_zφ) (closest pairs
//!   first, each eigenvalue used once); with proportional damping the pairing is exact.
//! - Kinetic-energy fractions: the body's six rigid-body velocities at its centre of mass in
//!   the link's axes, u = J_b T φ (translation, then angular velocity), its 6×6 mass matrix
//!   M_b = diag(m I₃, I) (I about the centre of mass in link axes), ke_j = u_j (M_b u)_j / uᵀM_b u;
//!   the six sum to 1 (a single ke_j may be slightly negative where I has products of inertia).

use super::build::{equilibrium, state_matrix, Equilibrium};
use super::LinearizeSpec;
use crate::elements::Environment;
use crate::error::{Error, Result};
use crate::model::Model;
use nalgebra::{DMatrix, DVector, Matrix6, Vector6};

/// One normal mode.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Damped natural frequency |λ|/2π, Hz.
    pub freq_hz: f64,
    /// −Re λ / |λ|.
    pub damping_ratio: f64,
    /// Undamped natural frequency ω/2π, Hz.
    pub undamped_freq_hz: f64,
    /// Kinetic-energy fractions of the undamped mode in the body's x, y, z, rx, ry, rz (link
    /// axes at its centre of mass); all zero when the body does not move in the mode.
    pub ke: [f64; 6],
}

/// The modes of `model` about its static equilibrium, with the kinetic-energy fractions of
/// link `body`, in ascending damped frequency.
pub fn modes(
    model: &Model,
    env: &Environment,
    spec: &LinearizeSpec,
    body: usize,
) -> Result<Vec<Mode>> {
    let inertial = model
        .links
        .get(body)
        .and_then(|l| l.inertial)
        .ok_or_else(|| {
            Error::Input(format!(
                "{}: link `{}` has no inertia (modes need a body with mass)",
                model.source,
                model
                    .links
                    .get(body)
                    .map(|l| l.name.as_str())
                    .unwrap_or("?")
            ))
        })?;
    let Equilibrium {
        red, k, c, mz, t, ..
    } = equilibrium(model, env, spec)?;
    let m = k.nrows();
    let chol = mz.clone().cholesky().ok_or_else(|| {
        Error::Computation(format!(
            "{}: the reduced mass matrix is not positive definite (a coordinate without inertia)",
            model.source
        ))
    })?;
    let l = chol.l();
    let linv = l
        .clone()
        .try_inverse()
        .ok_or_else(|| Error::Computation(format!("{}: singular mass factor", model.source)))?;
    let ks = (&k + k.transpose()) * 0.5;
    let sym = &linv * ks * linv.transpose();
    let sym = (&sym + sym.transpose()) * 0.5;
    let eig = sym.symmetric_eigen();
    let phis: DMatrix<f64> = linv.transpose() * &eig.eigenvectors;
    // The body's rigid-body velocities per unit independent rate.
    let f = red.solver.frames();
    let pose = f.link[body] * inertial.origin;
    let rl = f.link[body].rotation.to_rotation_matrix();
    let jv = red
        .solver
        .linear_jacobian(&f, body, &pose.translation.vector);
    let jw = red.solver.angular_jacobian(&f, body);
    let rlt = DMatrix::from_fn(3, 3, |i, j| rl.matrix()[(j, i)]);
    let mut jb = DMatrix::zeros(6, red.n);
    jb.view_mut((0, 0), (3, red.n)).copy_from(&(&rlt * jv));
    jb.view_mut((3, 0), (3, red.n)).copy_from(&(&rlt * jw));
    let jbt = jb * &t;
    let ri = inertial.origin.rotation.to_rotation_matrix();
    let ilink = ri.matrix() * inertial.inertia * ri.matrix().transpose();
    let mut mb = Matrix6::zeros();
    for i in 0..3 {
        mb[(i, i)] = inertial.mass;
        for j in 0..3 {
            mb[(3 + i, 3 + j)] = ilink[(i, j)];
        }
    }
    // Damped eigenvalues.
    let a = state_matrix(&chol.inverse(), &k, &c);
    let lambdas: Vec<(f64, f64)> = a
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.im >= 0.0)
        .map(|z| (z.re, z.im))
        .collect();
    let mut estimates = Vec::with_capacity(m);
    for i in 0..m {
        let phi: DVector<f64> = phis.column(i).into_owned();
        let w = eig.eigenvalues[i].max(0.0).sqrt();
        let gen_m = (phi.transpose() * &mz * &phi)[(0, 0)];
        let gen_c = (phi.transpose() * &c * &phi)[(0, 0)];
        let zeta = if w > 0.0 && gen_m > 0.0 {
            gen_c / (2.0 * w * gen_m)
        } else {
            0.0
        };
        let est = if zeta < 1.0 {
            (-zeta * w, w * (1.0 - zeta * zeta).sqrt())
        } else {
            (-w * (zeta - (zeta * zeta - 1.0).sqrt()), 0.0)
        };
        estimates.push((w, est));
    }
    // Closest pairs first.
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for (i, &(_, e)) in estimates.iter().enumerate() {
        for (j, &z) in lambdas.iter().enumerate() {
            pairs.push((((z.0 - e.0).powi(2) + (z.1 - e.1).powi(2)).sqrt(), i, j));
        }
    }
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut of_mode: Vec<Option<usize>> = vec![None; m];
    let mut used = vec![false; lambdas.len()];
    for (_, i, j) in pairs {
        if of_mode[i].is_none() && !used[j] {
            of_mode[i] = Some(j);
            used[j] = true;
        }
    }
    let mut out = Vec::with_capacity(m);
    for i in 0..m {
        let (w, est) = estimates[i];
        let (re, im) = of_mode[i].map(|j| lambdas[j]).unwrap_or(est);
        let mag = (re * re + im * im).sqrt();
        let u: Vector6<f64> = {
            let v = &jbt * phis.column(i);
            Vector6::from_iterator(v.iter().copied())
        };
        let mu = mb * u;
        let total = u.dot(&mu);
        let mut ke = [0.0; 6];
        if total > 1e-300 {
            let gen_m = (phis.column(i).transpose() * &mz * phis.column(i))[(0, 0)];
            // A body that carries a negligible share of the mode's energy reports zeros.
            if total > 1e-12 * gen_m {
                for (j, v) in ke.iter_mut().enumerate() {
                    *v = u[j] * mu[j] / total;
                }
            }
        }
        out.push(Mode {
            freq_hz: mag / std::f64::consts::TAU,
            damping_ratio: if mag > 0.0 { -re / mag } else { 0.0 },
            undamped_freq_hz: w / std::f64::consts::TAU,
            ke,
        });
    }
    out.sort_by(|x, y| x.freq_hz.total_cmp(&y.freq_hz));
    Ok(out)
}
