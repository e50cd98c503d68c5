//! The steady-state Magic Formula 5.2 (PAC2002; Pacejka, *Tyre and Vehicle Dynamics*, §4.3.2):
//! pure and combined slip Fx, Fy, Mz, the overturning moment Mx and the rolling-resistance
//! moment My, with camber, load dependence, the scaling factors and the file's ranges, in the
//! file's axis system (ISO-W / TYDEX W: x forward along the wheel heading, y left, z up, at the
//! contact point; with the usual PKY1 < 0 a positive slip angle gives a negative Fy).
//!
//! Inputs: κ = −Vsx/|Vcx| (driving positive), tan α (α* = tan α · sgn Vcx, Eq. 4.E3; the
//! transient model passes the relaxed slips), the inclination γ (γ* = sin γ) and Vcx.
//! Zero turn slip (every ζ = 1). Choices where the published implementations differ (all
//! recorded in docs/tyres.md): α* = tan α (not α), cos α' = Vcx/|Vc| once in the trail and the
//! residual torque, the atan/tan form of α_eq (4.E77–78), the PAC2002 Mx and My.
//!
//! Below VXLOW the shifts SHx, SVx, SHy, SVy, SVyκ, the trail and the residual torque fade with
//! ½(1 − cos(π|Vcx|/VXLOW)) and My with sin(π/2 · Vcx/VXLOW), so that a standing tyre carries no
//! ply-steer, conicity or rolling-resistance force (the relaxation model holds it instead).

use crate::model::tyre_params::{Coefficients, TyreParams};

const EPS: f64 = 1e-6;

/// Sign with sgn(0) = 0.
fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `x + ε` with ε of the sign of `x` (0 counted positive).
fn guard(x: f64) -> f64 {
    if x >= 0.0 {
        x + EPS
    } else {
        x - EPS
    }
}

/// The inputs of one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slip {
    /// Vertical load, N (≥ 0).
    pub fz: f64,
    /// Longitudinal slip κ.
    pub kappa: f64,
    /// tan α (the slip angle's tangent; ISO-W: positive when the contact moves left).
    pub tan_alpha: f64,
    /// Inclination γ, rad (ISO-W: positive rotation about the contact x axis).
    pub gamma: f64,
    /// Longitudinal speed of the contact centre, m/s.
    pub vcx: f64,
}

/// The outputs (ISO-W, at the contact point).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Forces {
    /// Longitudinal force, N.
    pub fx: f64,
    /// Lateral force, N.
    pub fy: f64,
    /// Aligning moment, N m.
    pub mz: f64,
    /// Overturning moment, N m.
    pub mx: f64,
    /// Rolling-resistance moment, N m.
    pub my: f64,
    /// Longitudinal slip stiffness Kxκ, N.
    pub kx: f64,
    /// Cornering stiffness Kyα, N/rad (negative for the usual fits).
    pub ky: f64,
}

/// Ranges and low-speed factors applied to the inputs.
struct Conditioned {
    fz: f64,
    kappa: f64,
    tan_a: f64,
    gamma: f64,
    /// Low-speed fade of the shifts, trail and residual torque.
    red: f64,
    /// cos α' (signed with Vcx).
    cos_ap: f64,
}

fn condition(p: &TyreParams, s: &Slip) -> Conditioned {
    let c = &p.c;
    let fz = s.fz.max(0.0).min(c.fzmax);
    let kappa = s.kappa.clamp(c.kpumin, c.kpumax);
    // The slip-angle range on tan α (monotone on ±π/2).
    let tan_a = s.tan_alpha.clamp(p.tan_alpha_range.0, p.tan_alpha_range.1);
    let gamma = s.gamma.clamp(c.cammin, c.cammax);
    let v = s.vcx.abs();
    let red = if v < c.vxlow {
        0.5 * (1.0 - (std::f64::consts::PI * v / c.vxlow).cos())
    } else {
        1.0
    };
    let dir = if s.vcx < 0.0 { -1.0 } else { 1.0 };
    Conditioned {
        fz,
        kappa,
        tan_a,
        gamma,
        red,
        cos_ap: dir / (1.0 + tan_a * tan_a).sqrt(),
    }
}

/// cos(atan x) = 1/√(1 + x²), without the two transcendental calls.
#[inline]
fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// sin(2 atan y) = 2y/(1 + y²), written 2/(y + 1/y) so that y = 0 and y = ±∞ give 0.
#[inline]
fn sin_twice_atan(y: f64) -> f64 {
    2.0 / (y + y.recip())
}

/// The Magic Formula's sine/cosine core: atan(Bx − E(Bx − atan Bx)).
#[inline]
fn mf_arg(b: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    (bx - e * (bx - bx.atan())).atan()
}

/// The cornering stiffness Kyα at load `fz` and inclination `gamma` (4.E25, PAC2002 form),
/// N/rad.
pub fn cornering_stiffness(c: &Coefficients, fz: f64, gamma: f64) -> f64 {
    let fz0 = c.fnomin * c.lfzo;
    c.pky1
        * c.fnomin
        * sin_twice_atan(fz / (c.pky2 * fz0))
        * c.lfzo
        * c.lky
        * (1.0 - c.pky3 * (gamma.sin() * c.lgay).abs())
}

/// The longitudinal slip stiffness Kxκ at load `fz` (4.E15), N.
pub fn slip_stiffness(c: &Coefficients, fz: f64) -> f64 {
    let fz0 = c.fnomin * c.lfzo;
    let dfz = (fz - fz0) / fz0;
    fz * (c.pkx1 + c.pkx2 * dfz) * (c.pkx3 * dfz).exp() * c.lkx
}

/// Evaluates the combined-slip forces and moments.
pub fn evaluate(p: &TyreParams, s: &Slip) -> Forces {
    let c = &p.c;
    let Conditioned {
        fz,
        kappa: k,
        tan_a,
        gamma,
        red,
        cos_ap,
    } = condition(p, s);
    if fz <= 0.0 {
        return Forces::default();
    }
    let fz0 = c.fnomin * c.lfzo; // (4.E1)
    let dfz = (fz - fz0) / fz0; // (4.E2a)
    let a = tan_a * if s.vcx < 0.0 { -1.0 } else { 1.0 }; // α* (4.E3), sgn(0) taken as +1
    let gs = gamma.sin(); // γ* (4.E4)
    let (gx, gy, gz) = (gs * c.lgax, gs * c.lgay, gs * c.lgaz);

    // Pure longitudinal slip (4.E9–E18).
    let cx = c.pcx1 * c.lcx;
    let mux = (c.pdx1 + c.pdx2 * dfz) * (1.0 - c.pdx3 * gx * gx) * c.lmux;
    let dx = mux * fz;
    let kx = fz * (c.pkx1 + c.pkx2 * dfz) * (c.pkx3 * dfz).exp() * c.lkx;
    let bx = kx / guard(cx * dx);
    let shx = (c.phx1 + c.phx2 * dfz) * c.lhx * red;
    let svx = fz * (c.pvx1 + c.pvx2 * dfz) * c.lvx * c.lmux * red;
    let kxs = k + shx;
    let ex =
        ((c.pex1 + c.pex2 * dfz + c.pex3 * dfz * dfz) * (1.0 - c.pex4 * sgn(kxs)) * c.lex).min(1.0);
    let fx0 = dx * (cx * mf_arg(bx, ex, kxs)).sin() + svx;

    // Pure lateral slip (4.E19–E29).
    let cy = c.pcy1 * c.lcy;
    let muy = (c.pdy1 + c.pdy2 * dfz) * (1.0 - c.pdy3 * gy * gy) * c.lmuy;
    let dy = muy * fz;
    let ky0 = c.pky1 * c.fnomin * sin_twice_atan(fz / (c.pky2 * fz0)) * c.lfzo * c.lky;
    let ky = ky0 * (1.0 - c.pky3 * gy.abs());
    let by = ky / guard(cy * dy);
    let shy = ((c.phy1 + c.phy2 * dfz) * c.lhy + c.phy3 * gy) * red;
    let svy = fz * ((c.pvy1 + c.pvy2 * dfz) * c.lvy + (c.pvy3 + c.pvy4 * dfz) * gy) * c.lmuy * red;
    let ays = a + shy;
    let ey = ((c.pey1 + c.pey2 * dfz) * (1.0 - (c.pey3 + c.pey4 * gy) * sgn(ays)) * c.ley).min(1.0);
    let fy0 = dy * (cy * mf_arg(by, ey, ays)).sin() + svy;

    // Aligning-moment parts (4.E31–E47).
    let kyp = guard(ky);
    let sht = c.qhz1 + c.qhz2 * dfz + (c.qhz3 + c.qhz4 * dfz) * gz;
    let shf = shy + svy / kyp;
    let at = a + sht;
    let ar = a + shf;
    let bt = (c.qbz1 + c.qbz2 * dfz + c.qbz3 * dfz * dfz)
        * (1.0 + c.qbz4 * gz + c.qbz5 * gz.abs())
        * c.lky
        / c.lmuy;
    let ct = c.qcz1;
    let r0 = c.unloaded_radius;
    let dt = fz
        * (c.qdz1 + c.qdz2 * dfz)
        * (1.0 + c.qdz3 * gz + c.qdz4 * gz * gz)
        * (r0 / c.fnomin)
        * c.ltr;
    let et = ((c.qez1 + c.qez2 * dfz + c.qez3 * dfz * dfz)
        * (1.0 + (c.qez4 + c.qez5 * gz) * std::f64::consts::FRAC_2_PI * (bt * ct * at).atan()))
    .min(1.0);
    let br = c.qbz9 * c.lky / c.lmuy + c.qbz10 * by * cy;
    let dr = fz * ((c.qdz6 + c.qdz7 * dfz) * c.lres + (c.qdz8 + c.qdz9 * dfz) * gz) * r0 * c.lmuy;

    // Combined slip, Fx (4.E50–E57).
    let exa = (c.rex1 + c.rex2 * dfz).min(1.0);
    let bxa = c.rbx1 * cos_atan(c.rbx2 * k) * c.lxal;
    let gxa = |x: f64| (c.rcx1 * mf_arg(bxa, exa, x)).cos();
    let fx = gxa(a + c.rhx1) / gxa(c.rhx1) * fx0;

    // Combined slip, Fy (4.E58–E67).
    let dvyk = muy * fz * (c.rvy1 + c.rvy2 * dfz + c.rvy3 * gs) * cos_atan(c.rvy4 * a);
    let svyk = dvyk * (c.rvy5 * (c.rvy6 * k).atan()).sin() * c.lvyka * red;
    let shyk = c.rhy1 + c.rhy2 * dfz;
    let eyk = (c.rey1 + c.rey2 * dfz).min(1.0);
    let byk = c.rby1 * cos_atan(c.rby2 * (a - c.rby3)) * c.lyka;
    let gyk = |x: f64| (c.rcy1 * mf_arg(byk, eyk, x)).cos();
    let fy = gyk(k + shyk) / gyk(shyk) * fy0 + svyk;

    // Combined aligning moment (4.E71–E78).
    let r2 = (kx / kyp * k).powi(2);
    let at_eq = (at.tan().powi(2) + r2).sqrt().atan() * sgn(at);
    let ar_eq = (ar.tan().powi(2) + r2).sqrt().atan() * sgn(ar);
    let t = dt * (ct * mf_arg(bt, et, at_eq)).cos() * cos_ap * red;
    let mzr = dr * cos_atan(br * ar_eq) * cos_ap * red;
    let arm = r0 * (c.ssz1 + c.ssz2 * (fy / fz0) + (c.ssz3 + c.ssz4 * dfz) * gz) * c.ls;
    let mz = -t * (fy - svyk) + mzr + arm * fx;

    // Overturning and rolling-resistance moments (PAC2002).
    let mx = r0 * fz * (c.qsx1 * c.lvmx - c.qsx2 * gamma + c.qsx3 * fy / c.fnomin) * c.lmx;
    let vr = s.vcx / c.longvl;
    let dir = (std::f64::consts::FRAC_PI_2 * (s.vcx / c.vxlow).clamp(-1.0, 1.0)).sin();
    let my = -r0
        * fz
        * (c.qsy1 + c.qsy2 * fx / c.fnomin + c.qsy3 * vr.abs() + c.qsy4 * vr.powi(4))
        * c.lmy
        * dir;
    Forces {
        fx,
        fy,
        mz,
        mx,
        my,
        kx,
        ky,
    }
}

/// The longitudinal relaxation length σκ at load `fz`, m (PAC2002).
pub fn sigma_kappa(c: &Coefficients, fz: f64) -> f64 {
    let fz0 = c.fnomin * c.lfzo;
    let dfz = (fz - fz0) / fz0;
    fz * (c.ptx1 + c.ptx2 * dfz) * (-c.ptx3 * dfz).exp() * (c.unloaded_radius / c.fnomin) * c.lsgkp
}

/// The lateral relaxation length σα at load `fz` and inclination `gamma`, m (PAC2002);
/// 0 when the file gives no PTY2.
pub fn sigma_alpha(c: &Coefficients, fz: f64, gamma: f64) -> f64 {
    if c.pty2 == 0.0 {
        return 0.0;
    }
    let gy = gamma.sin() * c.lgay;
    c.pty1
        * sin_twice_atan(fz / (c.pty2 * c.fnomin * c.lfzo))
        * (1.0 - c.pky3 * gy.abs())
        * c.unloaded_radius
        * c.lfzo
        * c.lsgal
}

/// The effective rolling radius Re at deflection `rho` (m) and spin rate `omega` (rad/s):
/// R0 (Q_RE0 + Q_V1 (ΩR0/V0)²) − (Fz0/Cz)(DREFF atan(BREFF ρd) + FREFF ρd), ρd = ρ Cz/Fz0.
/// A file without BREFF, DREFF and FREFF gets Rill's Re = R0 − ρ/3.
pub fn rolling_radius(c: &Coefficients, cz: f64, rho: f64, omega: f64) -> f64 {
    let r0 = c.unloaded_radius;
    let rw = r0 * (c.q_re0 + c.q_v1 * (omega * r0 / c.longvl).powi(2));
    if c.breff == 0.0 && c.dreff == 0.0 && c.freff == 0.0 {
        return rw - rho.max(0.0) / 3.0;
    }
    let rho0 = c.fnomin / cz;
    let rd = rho.max(0.0) / rho0;
    rw - rho0 * (c.dreff * (c.breff * rd).atan() + c.freff * rd)
}

#[cfg(test)]
mod identity_tests {
    use super::*;

    /// The algebraic forms equal the trigonometric ones to rounding, over 40 decades and at
    /// 0 and ±∞.
    #[test]
    fn the_algebraic_forms_are_the_trigonometric_ones() {
        for k in -200..=200 {
            for sign in [-1.0, 1.0] {
                let x = sign * 10f64.powf(k as f64 / 10.0);
                assert!((cos_atan(x) - x.atan().cos()).abs() < 4e-16, "{x}");
                assert!(
                    (sin_twice_atan(x) - (2.0 * x.atan()).sin()).abs() < 4e-16,
                    "{x}"
                );
            }
        }
        assert_eq!((cos_atan(0.0), sin_twice_atan(0.0)), (1.0, 0.0));
        assert_eq!(
            (cos_atan(f64::INFINITY), sin_twice_atan(f64::INFINITY)),
            (0.0, 0.0)
        );
    }
}
