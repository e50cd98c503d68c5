//! Truck ride models in state-space form with the thesis's nomenclature:
//! ẋ = A x + B_u u + B_w w, y = C x + D_u u + D_w w.
//!
//! Every model is assembled from lumped masses, springs and dampers ([`lumped`]) into a
//! [`RideModel`]: the state space, the controllable dampers (their velocities as rows over the
//! state), the road inputs (wheel track and distance behind the front axle) and which outputs are
//! the cab acceleration, the front tyre forces and the front suspension deflections.
//! u is the vector of controllable damper forces (N, per physical damper, positive as a passive
//! damper's c·v), w the vector of road vertical velocities under the axles (m/s).

pub mod derive;
pub mod derive_roll;
pub mod half;
pub mod linearized;
pub mod lumped;
pub mod quarter;
pub mod roll;

pub use half::HalfTruck;
pub use quarter::QuarterTruck;

/// A shipped model file `rel` (relative to the repository root), found from the working
/// directory or, failing that, from this crate's source folder; `who` names the ride model
/// derived from it in the error.
pub(crate) fn shipped_file(rel: &str, who: &str) -> Result<std::path::PathBuf> {
    let here = std::path::Path::new(rel);
    let path = if here.is_file() {
        here.to_path_buf()
    } else {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
    };
    if !path.is_file() {
        return Err(Error::Input(format!(
            "{who} is derived from {rel}: run from the repository root"
        )));
    }
    Ok(path)
}
pub use roll::{RollPlane, RollVariant};

use crate::error::{Error, Result};
use nalgebra::{Complex, DMatrix, DVector};

/// A linear plant.
#[derive(Debug, Clone)]
pub struct StateSpace {
    /// State names (with units).
    pub states: Vec<String>,
    /// Output names (with units).
    pub outputs: Vec<String>,
    /// A.
    pub a: DMatrix<f64>,
    /// B_u (damper forces).
    pub b_u: DMatrix<f64>,
    /// B_w (road inputs).
    pub b_w: DMatrix<f64>,
    /// C.
    pub c: DMatrix<f64>,
    /// D_u.
    pub d_u: DMatrix<f64>,
    /// D_w.
    pub d_w: DMatrix<f64>,
}

/// What an output measures (for the controllers' weights).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputKind {
    /// A vertical acceleration, m/s².
    Accel,
    /// A dynamic tyre force, N.
    TyreForce,
    /// A suspension deflection, m.
    Deflection,
    /// Anything else (not weighted by the controllers).
    Other,
}

/// A controllable damper.
#[derive(Debug, Clone)]
pub struct DamperSite {
    /// Name (`front`, `front_left`, ...).
    pub name: String,
    /// Absolute vertical velocity of the body-side end: `body · x`, m/s.
    pub body: DVector<f64>,
    /// Absolute vertical velocity of the wheel-side end: `wheel · x`, m/s.
    pub wheel: DVector<f64>,
}

/// A road input: the height under one axle on one wheel track.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadInput {
    /// Wheel track (0 = left, 1 = right; a pitch-plane model uses track 0).
    pub track: usize,
    /// Distance behind the front axle, m (the input is delayed by offset / speed).
    pub offset_m: f64,
}

/// A ride model ready for simulation and control design.
#[derive(Debug, Clone)]
pub struct RideModel {
    /// Model name (`quarter`, `half`, `roll-rigid`, `roll-ifs`).
    pub name: String,
    /// The plant with zero damping in the controllable dampers.
    pub ss: StateSpace,
    /// What each output measures.
    pub kinds: Vec<OutputKind>,
    /// The controllable dampers (the columns of B_u).
    pub dampers: Vec<DamperSite>,
    /// The road inputs (the columns of B_w).
    pub road: Vec<RoadInput>,
    /// Output index of the cab (driver position) vertical acceleration.
    pub cab_accel: usize,
    /// Output indices of the front dynamic tyre forces (per wheel).
    pub tyre_front: Vec<usize>,
    /// Output indices of the front suspension deflections.
    pub defl_front: Vec<usize>,
    /// Lateral distance between the wheel tracks, m (two-track models), for the road coherence.
    pub track_width_m: f64,
}

impl RideModel {
    /// Number of wheel tracks the road must provide.
    pub fn tracks(&self) -> usize {
        self.road.iter().map(|r| r.track + 1).max().unwrap_or(1)
    }

    /// The row over the state of damper `i`'s velocity (body − wheel).
    pub fn damper_velocity(&self, i: usize) -> DVector<f64> {
        &self.dampers[i].body - &self.dampers[i].wheel
    }

    /// The plant with every controllable damper replaced by a passive damper of `c` N s/m
    /// (u_i = c v_i fed back): A + B_u c V, C + D_u c V.
    pub fn with_passive(&self, c: f64) -> StateSpace {
        let n = self.ss.a.nrows();
        let mut v = DMatrix::zeros(self.dampers.len(), n);
        for i in 0..self.dampers.len() {
            v.set_row(i, &self.damper_velocity(i).transpose());
        }
        let mut ss = self.ss.clone();
        ss.a += &self.ss.b_u * &v * c;
        ss.c += &self.ss.d_u * &v * c;
        ss
    }

    /// Outputs per unit road displacement at the front axle (all inputs the same track profile
    /// delayed by offset / speed; inputs on track 1 are taken in phase with track 0 unless
    /// `antiphase`, which makes them opposite — a pure roll input) at `f_hz`, for plant `ss`.
    pub fn frequency_response(
        &self,
        ss: &StateSpace,
        f_hz: f64,
        speed: f64,
        antiphase: bool,
    ) -> Result<Vec<Complex<f64>>> {
        let n = ss.a.nrows();
        let w = std::f64::consts::TAU * f_hz;
        let jw = Complex::new(0.0, w);
        // Road velocity input per unit displacement: jω e^{−jωτ} (± for the track).
        let wv = DVector::from_iterator(
            self.road.len(),
            self.road.iter().map(|r| {
                let tau = if speed > 0.0 { r.offset_m / speed } else { 0.0 };
                let sign = if antiphase && r.track == 1 { -1.0 } else { 1.0 };
                jw * Complex::from_polar(sign, -w * tau)
            }),
        );
        let m = DMatrix::<Complex<f64>>::identity(n, n) * jw - ss.a.map(Complex::from);
        let rhs = ss.b_w.map(Complex::from) * &wv;
        let x = m
            .lu()
            .solve(&rhs)
            .ok_or_else(|| Error::Computation(format!("{}: singular at {f_hz} Hz", self.name)))?;
        Ok(
            (ss.c.map(Complex::from) * x + ss.d_w.map(Complex::from) * wv)
                .iter()
                .copied()
                .collect(),
        )
    }

    /// Builds a model by CLI name: `quarter`, `half`, `roll` (rigid axle) or `roll-ifs`.
    pub fn by_name(name: &str) -> Result<RideModel> {
        match name {
            // Like the other models: no base damping beside the controllable damper.
            "quarter" => lumped::quarter(&QuarterTruck {
                c_s: 0.0,
                ..QuarterTruck::shipped()?
            }),
            "half" => HalfTruck::shipped()?.model(),
            "roll" | "roll-rigid" => {
                RollPlane::shipped(RollVariant::RigidAxle)?.model(RollVariant::RigidAxle)
            }
            "roll-ifs" => RollPlane::shipped(RollVariant::Ifs)?.model(RollVariant::Ifs),
            o => Err(Error::Input(format!(
                "unknown ride model `{o}` (quarter, half, roll, roll-ifs)"
            ))),
        }
    }
}
