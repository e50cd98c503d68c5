//! `truckdyn modes` against hand-built matrices: a body on three Kelvin–Voigt mounts (one pair on
//! inclined frames, centre of mass off the link origin, products of inertia) has the modes of
//! the 6×6 K, C and M assembled by hand in centre-of-mass coordinates; a decoupled layout gives
//! six pure modes; nonlinear mounts enter through their Kelvin–Voigt equivalents.
mod common;

use nalgebra::{DMatrix, Matrix3, Rotation3, Vector3};
use std::f64::consts::TAU;
use truckdyn::scene::Scene;

fn skew(r: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -r.z, r.y, r.z, 0.0, -r.x, -r.y, r.x, 0.0)
}

/// Undamped modes (ω ascending) and eigenvectors of K φ = ω² M φ.
fn undamped(k: &DMatrix<f64>, m: &DMatrix<f64>) -> Vec<(f64, Vec<f64>)> {
    let l = m.clone().cholesky().unwrap().l();
    let li = l.try_inverse().unwrap();
    let s = &li * k * li.transpose();
    let e = s.symmetric_eigen();
    let mut v: Vec<(f64, Vec<f64>)> = (0..6)
        .map(|i| {
            let phi = li.transpose() * e.eigenvectors.column(i);
            (e.eigenvalues[i].sqrt(), phi.iter().copied().collect())
        })
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

#[test]
fn a_body_on_three_mounts_has_the_modes_of_its_hand_built_6x6_matrices() {
    // tests/data/modes/block_three_mounts.urdf: link at the world origin + (0, 0, 1), identity
    // rotation, so link axes = world axes; centre of mass at (0.1, −0.05, 0.2) in the link.
    let cm = Vector3::new(0.1, -0.05, 0.2);
    let (soft, mid, stiff) = ((6.0e5, 1.0e3), (1.0e6, 2.0e3), (2.5e6, 4.0e3));
    // (B point in the link, frame A rpy, (k, c) along A's x, y, z).
    let mounts = [
        (
            Vector3::new(0.5, 0.0, 0.0),
            [0.0, 0.0, 0.0],
            [soft, mid, stiff],
        ),
        (
            Vector3::new(-0.4, 0.3, -0.1),
            [0.6, 0.0, 0.0],
            [mid, soft, stiff],
        ),
        (
            Vector3::new(-0.4, -0.3, -0.1),
            [-0.6, 0.2, 0.0],
            [mid, soft, stiff],
        ),
    ];
    let mut k6 = DMatrix::zeros(6, 6);
    let mut c6 = DMatrix::zeros(6, 6);
    for (p, rpy, kc) in &mounts {
        // Point displacement δ + θ × r = J u, J = [I, −[r]×]; mount stiffness R diag(k) Rᵀ.
        let r = p - cm;
        let mut j = DMatrix::zeros(3, 6);
        j.view_mut((0, 0), (3, 3)).copy_from(&Matrix3::identity());
        j.view_mut((0, 3), (3, 3)).copy_from(&(-skew(&r)));
        let rot = Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]);
        let kd = Matrix3::from_diagonal(&Vector3::new(kc[0].0, kc[1].0, kc[2].0));
        let cd = Matrix3::from_diagonal(&Vector3::new(kc[0].1, kc[1].1, kc[2].1));
        let kw = rot.matrix() * kd * rot.matrix().transpose();
        let cw = rot.matrix() * cd * rot.matrix().transpose();
        let kw = DMatrix::from_fn(3, 3, |a, b| kw[(a, b)]);
        let cw = DMatrix::from_fn(3, 3, |a, b| cw[(a, b)]);
        k6 += j.transpose() * kw * &j;
        c6 += j.transpose() * cw * &j;
    }
    let inertia = Matrix3::new(8.0, 0.6, -0.4, 0.6, 14.0, 0.3, -0.4, 0.3, 11.0);
    let mut m6 = DMatrix::zeros(6, 6);
    for i in 0..3 {
        m6[(i, i)] = 120.0;
        for j in 0..3 {
            m6[(3 + i, 3 + j)] = inertia[(i, j)];
        }
    }
    let modes = Scene::load(&common::repo("tests/data/modes/block_three_mounts.toml"))
        .unwrap()
        .modes("block", 10.0, 1e-4)
        .unwrap();
    assert_eq!(modes.len(), 6);
    // Damped eigenvalues of the hand-built state matrix, upper half plane, by |λ|.
    let minv = m6.clone().try_inverse().unwrap();
    let mut a = DMatrix::zeros(12, 12);
    for i in 0..6 {
        a[(i, 6 + i)] = 1.0;
    }
    a.view_mut((6, 0), (6, 6)).copy_from(&(-&minv * &k6));
    a.view_mut((6, 6), (6, 6)).copy_from(&(-&minv * &c6));
    let mut lambdas: Vec<(f64, f64)> = a
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.im > 0.0)
        .map(|z| (z.norm() / TAU, -z.re / z.norm()))
        .collect();
    lambdas.sort_by(|x, y| x.0.total_cmp(&y.0));
    let und = undamped(&k6, &m6);
    let (mut worst_f, mut worst_ke) = (0.0f64, 0.0f64);
    for (i, mode) in modes.iter().enumerate() {
        worst_f = worst_f
            .max((mode.freq_hz / lambdas[i].0 - 1.0).abs())
            .max((mode.damping_ratio / lambdas[i].1 - 1.0).abs())
            .max((mode.undamped_freq_hz / (und[i].0 / TAU) - 1.0).abs());
        let phi = DMatrix::from_column_slice(6, 1, &und[i].1);
        let mphi = &m6 * &phi;
        let total = (phi.transpose() * &mphi)[(0, 0)];
        for j in 0..6 {
            worst_ke = worst_ke.max((mode.ke[j] - phi[j] * mphi[j] / total).abs());
        }
        assert!((mode.ke.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    }
    // The linearisation differences forces that are linear here: rounding level only.
    assert!(
        worst_f < 1e-9,
        "frequency/damping relative error {worst_f:.3e}"
    );
    assert!(
        worst_ke < 1e-9,
        "kinetic-energy fraction error {worst_ke:.3e}"
    );
}

#[test]
fn a_decoupled_layout_gives_six_pure_modes_at_their_closed_form_frequencies() {
    let modes = Scene::load(&common::repo("tests/data/modes/decoupled.toml"))
        .unwrap()
        .modes("block", 10.0, 1e-4)
        .unwrap();
    // Three identical mounts (kx, ky, kz) = (6e5, 1e6, 2.5e6) N/m at (0.6, 0), (−0.3, ±0.35):
    // Σ r = 0 and Σ x y = 0, so K is diagonal in centre-of-mass coordinates:
    // k_x = 3 kx, k_y = 3 ky, k_z = 3 kz, k_rx = kz Σy², k_ry = kz Σx², k_rz = kx Σy² + ky Σx².
    let (kx, ky, kz): (f64, f64, f64) = (6.0e5, 1.0e6, 2.5e6);
    let (cx, cy, cz) = (1.0e3, 2.0e3, 4.0e3);
    let (sx2, sy2) = (0.36 + 2.0 * 0.09, 2.0 * 0.35 * 0.35);
    let (m, ix, iy, iz): (f64, f64, f64, f64) = (200.0, 9.0, 21.0, 26.0);
    let want = [
        (3.0 * kx, 3.0 * cx, m, 0),
        (3.0 * ky, 3.0 * cy, m, 1),
        (3.0 * kz, 3.0 * cz, m, 2),
        (kz * sy2, cz * sy2, ix, 3),
        (kz * sx2, cz * sx2, iy, 4),
        (kx * sy2 + ky * sx2, cx * sy2 + cy * sx2, iz, 5),
    ];
    let mut worst = 0.0f64;
    for (k, c, mass, axis) in want {
        let wn = (k / mass).sqrt();
        let zeta = c / (2.0 * (k * mass).sqrt());
        let fd = wn / TAU; // |λ| = ωn for an underdamped 1-DoF oscillator
        let mode = modes
            .iter()
            .find(|md| md.ke[axis] > 0.5)
            .unwrap_or_else(|| panic!("no mode along axis {axis}: {modes:?}"));
        worst = worst
            .max((mode.freq_hz / fd - 1.0).abs())
            .max((mode.damping_ratio / zeta - 1.0).abs());
        for (j, v) in mode.ke.iter().enumerate() {
            let e = if j == axis { 1.0 } else { 0.0 };
            assert!((v - e).abs() < 1e-9, "mode along {axis}: ke {:?}", mode.ke);
        }
    }
    assert!(worst < 1e-9, "relative error {worst:.3e}");
    // Ascending frequency.
    assert!(modes.windows(2).all(|w| w[0].freq_hz <= w[1].freq_hz));
}
