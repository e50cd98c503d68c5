//! Force elements as the model declares them: kind, parameters and the two attachments. The
//! runtime behaviour lives in [`crate::elements`].

use super::tyre_params::TyreParams;
use super::{Attachment, MountParams};
use std::sync::Arc;

/// A force element as declared in the model.
#[derive(Debug, Clone)]
pub struct ElementSpec {
    /// Unique element name.
    pub name: String,
    /// Kind and parameters.
    pub kind: ElementKind,
    /// Attachment on body A.
    pub a: Attachment,
    /// Attachment on body B.
    pub b: Attachment,
    /// Where the element is declared.
    pub at: crate::error::Location,
}

/// Element kinds and their parameters (SI units).
#[derive(Debug, Clone, PartialEq)]
pub enum ElementKind {
    /// Spring and/or damper acting along the line between the two attachment points:
    /// `F = preload − k (L − L0) − c dL/dt`, positive in compression (pushes the points apart).
    /// `truckdyn:linear_spring`, `truckdyn:linear_damper`, `truckdyn:spring_damper`.
    SpringDamper {
        /// Stiffness k, N/m.
        stiffness: f64,
        /// Damping c, N s/m.
        damping: f64,
        /// Free length L0, m; `None` = the design-pose length (then `preload` is the design force).
        free_length: Option<f64>,
        /// Compressive force at L = L0, N.
        preload: f64,
    },
    /// Linear bushing between frame A and frame B: diagonal 6×6 stiffness and damping in frame A,
    /// on the displacement of B relative to A (translation, then rotation vector).
    /// `truckdyn:bushing`.
    Bushing {
        /// kx, ky, kz (N/m), krx, kry, krz (N m/rad).
        stiffness: [f64; 6],
        /// cx, cy, cz (N s/m), crx, cry, crz (N m s/rad).
        damping: [f64; 6],
    },
    /// Nonlinear rubber mount: one 1-D model (Berg, leaf or Kelvin–Voigt) per axis of frame A,
    /// on the displacement of frame B from the design pose. `truckdyn:mount`.
    Mount {
        /// Parameters along x, y, z of frame A.
        params: [MountParams; 3],
        /// The force the mount carries at the design pose (its share of the static load), on
        /// body B in frame A's axes, N.
        preload: [f64; 3],
    },
    /// The adaptronic mount's actuator (thesis Eq. 10): F_a = clamp(a x + b x² + c ẋ + d ẋ²,
    /// ±f_max) along an axis of frame A, x the displacement of B along it from the design pose.
    /// `truckdyn:actuator`.
    Actuator {
        /// a (N/m), b (N/m²), c (N s/m), d (N s²/m²).
        coeffs: [f64; 4],
        /// Skyhook gain on B's absolute velocity along the axis, N s/m (0: Eq. 10 alone).
        skyhook: f64,
        /// Force limit, N.
        f_max: f64,
        /// Unit axis in frame A.
        axis: nalgebra::Unit<nalgebra::Vector3<f64>>,
    },
    /// A Magic Formula 5.2 tyre on the wheel link B rolling on the road (A is the ground).
    /// `truckdyn:tyre`.
    Tyre(Box<TyreSpec>),
    /// A multi-leaf spring between an axle seat (A) and the frame (B). `truckdyn:leaf_spring`.
    LeafSpring(LeafSpringSpec),
    /// A damper whose force a controller commands, within its passivity set (Eq. 13).
    /// `truckdyn:semi_active_damper`.
    SemiActiveDamper(SemiActiveSpec),
    /// A torsion spring between the coordinates of two one-DoF joints through a gear of ratio
    /// ρ, with an optional power assist A: T = k (q_in − q_out/ρ) + c (q̇_in − q̇_out/ρ), −T on
    /// the input joint, (1 + A) T/ρ on the output. `truckdyn:steering_gear` (input the
    /// steering column, output the rack or the pitman shaft; k and c the torsion bar) and
    /// `truckdyn:joint_coupling` (no assist; e.g. an IFS anti-roll bar between the two lower
    /// arms' pivots with ρ = −1). A and B are the two joints' child links.
    JointCoupling {
        /// The input joint (revolute or continuous; the steering column).
        input: usize,
        /// The output joint (prismatic rack, revolute pitman shaft or arm).
        output: usize,
        /// ρ: output coordinate per input radian, m/rad or rad/rad.
        ratio: f64,
        /// Spring stiffness on the input's side, N m/rad.
        stiffness: f64,
        /// Damping on the input's side, N m s/rad.
        damping: f64,
        /// Power-assist gain (0: manual steering).
        assist: f64,
        /// Whether the output joint is prismatic.
        output_prismatic: bool,
        /// Declared as `truckdyn:steering_gear` (else `truckdyn:joint_coupling`).
        steering: bool,
    },
    /// A friction brake on a spin joint: torque capacity min(gain · p, max_torque) for the
    /// pressure p (bar) of its circuit. `truckdyn:brake`; A and B are the joint's parent and
    /// child links.
    Brake {
        /// The spin joint.
        joint: usize,
        /// N m per bar.
        gain: f64,
        /// Largest torque, N m.
        max_torque: f64,
        /// The brake circuit `brake_pressure` inputs address.
        circuit: String,
    },
}

/// A multi-leaf spring: vertical (frame A's z) force with interleaf friction — the force
/// relaxes over the deflection path with decay length β towards a loading and an unloading
/// envelope (Fancher; the thesis's Eq. 4–5) — and linear stiffness and damping in the other five
/// directions, which locate the axle (no joints needed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeafSpringSpec {
    /// Loading envelope (deflection increasing, compression positive): stiffness N/m, offset N.
    pub loading: (f64, f64),
    /// Unloading envelope: stiffness N/m, offset N.
    pub unloading: (f64, f64),
    /// Decay length β, m.
    pub beta_m: f64,
    /// Vertical damping, N s/m (besides the friction).
    pub damping_z: f64,
    /// Vertical force at the design pose, N (positive pushes the frame up).
    pub preload_n: f64,
    /// Stiffness along x, y (N/m) and about x (roll), y (wind-up), z (N m/rad), frame A.
    pub stiffness: [f64; 5],
    /// Damping along x, y (N s/m) and about x, y, z (N m s/rad), frame A.
    pub damping: [f64; 5],
}

/// A semi-active damper: Eq. (13)'s passivity set and its passive fallback.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SemiActiveSpec {
    /// Largest force u_max, N.
    pub u_max: f64,
    /// Velocity width of the band v_width, m/s.
    pub v_width: f64,
    /// Velocity scale of the band's slope v_max, m/s.
    pub v_max: f64,
    /// Opening at zero velocity p_t.
    pub p_t: f64,
    /// Damping when no controller commands it, N s/m.
    pub passive_damping: f64,
    /// Actuator bandwidth (first-order lag), Hz; `None`: immediate.
    pub bandwidth_hz: Option<f64>,
}

/// Which road-contact model a tyre uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TyreContact {
    /// The tangent plane under the wheel centre (`contact="point"`).
    Point,
    /// The effective plane of two elliptical cams (`contact="tandem_cam"`, the default).
    TandemCam,
}

/// A tyre as declared (`truckdyn:tyre`).
#[derive(Debug, Clone, PartialEq)]
pub struct TyreSpec {
    /// The property file's parameters (scaling overrides applied).
    pub params: Arc<TyreParams>,
    /// The road-contact model.
    pub contact: TyreContact,
    /// Distance between twin tyres along the spin axis, m (0: a single tyre).
    pub twin_spacing_m: f64,
    /// Longitudinal relaxation length, m, instead of the file's PTX.
    pub relaxation_length_x_m: Option<f64>,
    /// Lateral relaxation length, m, instead of the file's PTY.
    pub relaxation_length_y_m: Option<f64>,
    /// The contact damping at standstill k_Vlow0, N s/m (default: critical damping of the
    /// longitudinal carcass spring against the wheel's spin inertia).
    pub low_speed_damping_n_s_m: Option<f64>,
    /// Mirror the file's asymmetric terms: `Some` forces it, `None` decides from TYRESIDE and
    /// the wheel's side.
    pub mirror: Option<bool>,
    /// The wheel link's moment of inertia about its spin axis, kg m² (for the default damping).
    pub spin_inertia_kg_m2: f64,
}

impl ElementKind {
    /// The XML tag (without `truckdyn:`) of this kind.
    pub fn tag(&self) -> &'static str {
        match self {
            ElementKind::SpringDamper { .. } => "spring_damper",
            ElementKind::Bushing { .. } => "bushing",
            ElementKind::Mount { .. } => "mount",
            ElementKind::Actuator { .. } => "actuator",
            ElementKind::Tyre(_) => "tyre",
            ElementKind::LeafSpring(_) => "leaf_spring",
            ElementKind::SemiActiveDamper(_) => "semi_active_damper",
            ElementKind::JointCoupling { steering: true, .. } => "steering_gear",
            ElementKind::JointCoupling { .. } => "joint_coupling",
            ElementKind::Brake { .. } => "brake",
        }
    }
}
