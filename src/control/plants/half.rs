//! The 4x2 tractor-semitrailer in the pitch plane: 11 degrees of freedom, 22 states.
//!
//! Coordinates (bounce in m from static equilibrium, pitch in rad, positive nose down):
//! 1. `tractor_z_m`, 2. `tractor_pitch_rad` — tractor chassis (frame, engine, driveline) at its
//!    centre of mass;
//! 3. `cab_z_m`, 4. `cab_pitch_rad` — the cab on its four-point suspension (front and rear mount
//!    pairs);
//! 5. `seat_z_m` — driver and seat on the seat suspension;
//! 6. `front_axle_z_m`, 7. `drive_axle_z_m` — the tractor axles (unsprung masses);
//! 8. `fifth_wheel_z_m` — the fifth-wheel plate on its rubber mounts to the tractor frame, coupled
//!    to the kingpin through the coupling's compliance;
//! 9. `trailer_z_m`, 10. `trailer_pitch_rad` — the loaded semitrailer body;
//! 11. `trailer_axle_z_m` — the semitrailer's tridem axle group lumped into one axle.
//!
//! Left and right are lumped: every spring, damper and tyre stands for the pair (or the group)
//! at that axle; the controllable input is the force of *one* front damper (two act on the axle),
//! so the controllers and the passivity set are the quarter truck's. Road inputs: the same
//! track under the front axle, the drive axle (delayed by the wheelbase) and the semitrailer axle
//! (delayed by wheelbase − fifth-wheel offset + kingpin-to-axle distance).

use super::lumped::{Lumped, Output};
use super::{OutputKind, RideModel};
use crate::error::Result;

/// Half-truck parameters (SI; longitudinal positions x forward from each body's centre of mass).
#[derive(Debug, Clone, PartialEq)]
pub struct HalfTruck {
    /// Tractor chassis mass (without cab, axles), kg.
    pub m_tractor: f64,
    /// Tractor pitch inertia about its centre of mass, kg m².
    pub i_tractor: f64,
    /// Front axle position on the tractor, m.
    pub x_front: f64,
    /// Drive axle position on the tractor, m.
    pub x_drive: f64,
    /// Fifth-wheel position on the tractor, m.
    pub x_fifth: f64,
    /// Cab mass, kg.
    pub m_cab: f64,
    /// Cab pitch inertia, kg m².
    pub i_cab: f64,
    /// Cab centre of mass on the tractor, m.
    pub x_cab: f64,
    /// Front and rear cab mount positions on the tractor, m.
    pub x_cab_mounts: (f64, f64),
    /// Front and rear cab mount stiffness (pair), N/m.
    pub k_cab: (f64, f64),
    /// Front and rear cab mount damping (pair), N s/m.
    pub c_cab: (f64, f64),
    /// Driver seat position on the tractor, m (the cab acceleration is taken at its base).
    pub x_seat: f64,
    /// Seat and driver mass, kg.
    pub m_seat: f64,
    /// Seat stiffness, N/m, and damping, N s/m.
    pub seat: (f64, f64),
    /// Front axle mass, kg.
    pub m_front_axle: f64,
    /// Front suspension stiffness per side, N/m.
    pub k_front: f64,
    /// Front tyre stiffness per side, N/m.
    pub kt_front: f64,
    /// Drive axle mass, kg.
    pub m_drive_axle: f64,
    /// Drive axle suspension stiffness and damping (axle), N/m and N s/m.
    pub drive: (f64, f64),
    /// Drive axle tyre stiffness (four tyres), N/m.
    pub kt_drive: f64,
    /// Fifth-wheel plate mass, kg.
    pub m_fifth: f64,
    /// Fifth-wheel mounts to the frame: stiffness N/m, damping N s/m.
    pub fifth_mounts: (f64, f64),
    /// Kingpin coupling compliance: stiffness N/m, damping N s/m.
    pub coupling: (f64, f64),
    /// Semitrailer body mass, kg.
    pub m_trailer: f64,
    /// Semitrailer pitch inertia, kg m².
    pub i_trailer: f64,
    /// Kingpin position on the semitrailer, m.
    pub x_kingpin: f64,
    /// Axle-group position on the semitrailer, m.
    pub x_trailer_axle: f64,
    /// Axle-group mass, kg.
    pub m_trailer_axle: f64,
    /// Semitrailer suspension stiffness and damping (group), N/m and N s/m.
    pub trailer_susp: (f64, f64),
    /// Semitrailer tyre stiffness (six tyres), N/m.
    pub kt_trailer: f64,
}

/// The shipped tractor-semitrailer, relative to the working directory (the repository root).
pub const VEHICLE: &str = "urdf/tractor_semitrailer.urdf.xacro";

impl HalfTruck {
    /// The half truck of the shipped tractor-semitrailer with its rigid front axle
    /// ([`VEHICLE`], found from the working directory or, failing that, from this crate's
    /// source folder): [`HalfTruck::from_vehicle`].
    pub fn shipped() -> Result<HalfTruck> {
        let path = super::shipped_file(VEHICLE, "the half truck")?;
        Self::from_file(&path)
    }

    /// The half truck of a tractor-semitrailer model file, loaded with
    /// `front_suspension:=rigid` ([`HalfTruck::from_vehicle`]).
    pub fn from_file(path: &std::path::Path) -> Result<HalfTruck> {
        let model = crate::model::load(
            path,
            &crate::model::LoadOptions {
                args: vec![crate::model::Arg {
                    name: "front_suspension".into(),
                    value: "rigid".into(),
                }],
                ..Default::default()
            },
        )?;
        Self::from_vehicle(&model)
    }

    /// The static tyre loads of the front axle, the drive axle and the semitrailer group (N):
    /// gravity on every bounce coordinate, solved on the lumped stiffness matrix.
    pub fn static_axle_loads(&self) -> Result<[f64; 3]> {
        use nalgebra::DVector;
        let l = self.lumped();
        let (k, _) = l.matrices(false);
        let mut f = DVector::zeros(l.coords.len());
        for (i, (name, m)) in l.coords.iter().enumerate() {
            if name.ends_with("_z_m") {
                f[i] = -m * 9.81;
            }
        }
        let q = k.lu().solve(&f).ok_or_else(|| {
            crate::error::Error::Computation("half truck: singular stiffness matrix".into())
        })?;
        let forces = l.spring_forces(&q, &DVector::zeros(3));
        let load = |name: &str| {
            l.connections
                .iter()
                .position(|c| c.name == name)
                .map(|i| -forces[i])
                .unwrap_or(f64::NAN)
        };
        Ok([load("tyre_front"), load("tyre_drive"), load("tyre_trailer")])
    }

    /// Distances behind the front axle of the drive axle and the semitrailer axle group, m.
    pub fn axle_offsets(&self) -> (f64, f64) {
        let drive = self.x_front - self.x_drive;
        let trailer = (self.x_front - self.x_fifth) + (self.x_kingpin - self.x_trailer_axle);
        (drive, trailer)
    }

    /// The lumped model (coordinates in the order of the module documentation).
    pub fn lumped(&self) -> Lumped {
        let mut l = Lumped::default();
        let tz = l.coord("tractor_z_m", self.m_tractor);
        let tp = l.coord("tractor_pitch_rad", self.i_tractor);
        let cz = l.coord("cab_z_m", self.m_cab);
        let cp = l.coord("cab_pitch_rad", self.i_cab);
        let sz = l.coord("seat_z_m", self.m_seat);
        let fa = l.coord("front_axle_z_m", self.m_front_axle);
        let da = l.coord("drive_axle_z_m", self.m_drive_axle);
        let fw = l.coord("fifth_wheel_z_m", self.m_fifth);
        let st = l.coord("trailer_z_m", self.m_trailer);
        let sp = l.coord("trailer_pitch_rad", self.i_trailer);
        let ta = l.coord("trailer_axle_z_m", self.m_trailer_axle);
        let tractor = |x: f64| vec![(tz, 1.0), (tp, -x)];
        let cab = |x_on_tractor: f64| vec![(cz, 1.0), (cp, -(x_on_tractor - self.x_cab))];
        let trailer = |x: f64| vec![(st, 1.0), (sp, -x)];
        let (off_drive, off_trailer) = self.axle_offsets();
        let r_front = l.road_input(0, 0.0);
        let r_drive = l.road_input(0, off_drive);
        let r_trailer = l.road_input(0, off_trailer);
        // Front axle: the two controllable dampers (no base damping in the plant).
        let front = l.connect(
            "front",
            tractor(self.x_front),
            vec![(fa, 1.0)],
            vec![],
            2.0 * self.k_front,
            0.0,
        );
        l.damper(front, 2.0);
        let tyre_front = l.connect(
            "tyre_front",
            vec![(fa, 1.0)],
            vec![],
            vec![(r_front, 1.0)],
            2.0 * self.kt_front,
            0.0,
        );
        let drive = l.connect(
            "drive",
            tractor(self.x_drive),
            vec![(da, 1.0)],
            vec![],
            self.drive.0,
            self.drive.1,
        );
        let tyre_drive = l.connect(
            "tyre_drive",
            vec![(da, 1.0)],
            vec![],
            vec![(r_drive, 1.0)],
            self.kt_drive,
            0.0,
        );
        let (xf, xr) = self.x_cab_mounts;
        l.connect(
            "cab_front",
            cab(xf),
            tractor(xf),
            vec![],
            self.k_cab.0,
            self.c_cab.0,
        );
        l.connect(
            "cab_rear",
            cab(xr),
            tractor(xr),
            vec![],
            self.k_cab.1,
            self.c_cab.1,
        );
        l.connect(
            "seat",
            vec![(sz, 1.0)],
            cab(self.x_seat),
            vec![],
            self.seat.0,
            self.seat.1,
        );
        l.connect(
            "fifth_wheel",
            vec![(fw, 1.0)],
            tractor(self.x_fifth),
            vec![],
            self.fifth_mounts.0,
            self.fifth_mounts.1,
        );
        l.connect(
            "kingpin",
            trailer(self.x_kingpin),
            vec![(fw, 1.0)],
            vec![],
            self.coupling.0,
            self.coupling.1,
        );
        let trailer_susp = l.connect(
            "trailer",
            trailer(self.x_trailer_axle),
            vec![(ta, 1.0)],
            vec![],
            self.trailer_susp.0,
            self.trailer_susp.1,
        );
        let tyre_trailer = l.connect(
            "tyre_trailer",
            vec![(ta, 1.0)],
            vec![],
            vec![(r_trailer, 1.0)],
            self.kt_trailer,
            0.0,
        );
        l.output(
            "cab_accel_z_m_s2",
            OutputKind::Accel,
            Output::Accel(cab(self.x_seat)),
        );
        l.output(
            "tyre_force_front_n",
            OutputKind::TyreForce,
            Output::SpringForce(tyre_front, 0.5),
        );
        l.output(
            "susp_defl_front_m",
            OutputKind::Deflection,
            Output::Deflection(front, 1.0),
        );
        l.output(
            "seat_accel_z_m_s2",
            OutputKind::Other,
            Output::Accel(vec![(sz, 1.0)]),
        );
        l.output(
            "cab_pitch_accel_rad_s2",
            OutputKind::Other,
            Output::Accel(vec![(cp, 1.0)]),
        );
        l.output(
            "tyre_force_drive_axle_n",
            OutputKind::Other,
            Output::SpringForce(tyre_drive, 1.0),
        );
        l.output(
            "tyre_force_trailer_axles_n",
            OutputKind::Other,
            Output::SpringForce(tyre_trailer, 1.0),
        );
        l.output(
            "susp_defl_drive_m",
            OutputKind::Other,
            Output::Deflection(drive, 1.0),
        );
        l.output(
            "susp_defl_trailer_m",
            OutputKind::Other,
            Output::Deflection(trailer_susp, 1.0),
        );
        l
    }

    /// The assembled model.
    pub fn model(&self) -> Result<RideModel> {
        self.lumped().assemble("half", 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    #[test]
    fn static_axle_loads_follow_the_lever_rule() {
        // Gravity on the assembled stiffness matrix against hand statics: the semitrailer on the
        // kingpin and its axle group, the tractor on its two axles carrying cab, seat,
        // fifth wheel and kingpin load.
        let h = HalfTruck::shipped().unwrap();
        let l = h.lumped();
        let (k, _) = l.matrices(false);
        let g = 9.81;
        let mut f = DVector::zeros(l.coords.len());
        for (i, (name, m)) in l.coords.iter().enumerate() {
            if name.ends_with("_z_m") {
                f[i] = -m * g;
            }
        }
        let q = k.lu().solve(&f).unwrap();
        let forces = l.spring_forces(&q, &DVector::zeros(3));
        let load = |name: &str| {
            let i = l.connections.iter().position(|c| c.name == name).unwrap();
            -forces[i]
        };
        let w_trailer = h.m_trailer * g;
        let span = h.x_kingpin - h.x_trailer_axle;
        let kingpin = w_trailer * (-h.x_trailer_axle) / span;
        let trailer_axle = w_trailer * h.x_kingpin / span + h.m_trailer_axle * g;
        // Tractor: moments about the drive axle.
        let wb = h.x_front - h.x_drive;
        let loads = [
            (h.m_tractor * g, 0.0),
            (h.m_cab * g, h.x_cab),
            (h.m_seat * g, h.x_seat),
            (h.m_fifth * g + kingpin, h.x_fifth),
        ];
        let front_susp: f64 = loads.iter().map(|(w, x)| w * (x - h.x_drive) / wb).sum();
        let total: f64 = loads.iter().map(|l| l.0).sum();
        let front = front_susp + h.m_front_axle * g;
        let drive = total - front_susp + h.m_drive_axle * g;
        for (got, want) in [
            (load("tyre_front"), front),
            (load("tyre_drive"), drive),
            (load("tyre_trailer"), trailer_axle),
            (load("kingpin"), kingpin),
        ] {
            assert!((got / want - 1.0).abs() < 1e-9, "{got} vs {want}");
        }
        // The data sheet's axle loads (t, docs/vehicle.md).
        assert!((front / g / 1000.0 - 7.1).abs() < 0.05, "{}", front / g);
        assert!((drive / g / 1000.0 - 11.5).abs() < 0.05, "{}", drive / g);
        assert!((trailer_axle / g / 1000.0 - 21.4).abs() < 0.05);
        let sa = h.static_axle_loads().unwrap();
        assert!((sa[1] / drive - 1.0).abs() < 1e-9);
    }

    #[test]
    fn half_truck_has_22_states_and_its_offsets_are_the_wheelbases() {
        let h = HalfTruck::shipped().unwrap();
        let m = h.model().unwrap();
        assert_eq!(m.ss.a.nrows(), 22);
        assert_eq!(m.road.len(), 3);
        // The wheelbase, and the kingpin 0.65 m ahead of the drive axle plus 7.60 m from the
        // kingpin to the tridem's centre (subsystems/data.xacro).
        assert!((m.road[1].offset_m - 3.70).abs() < 1e-12);
        assert!((m.road[2].offset_m - (3.05 + 7.60)).abs() < 1e-12);
        // Stable with the passive front dampers: all eigenvalues in the left half plane.
        let ss = m.with_passive(15e3);
        let ev = ss.a.complex_eigenvalues();
        assert!(ev.iter().all(|e| e.re < 0.0), "{ev}");
    }
}
