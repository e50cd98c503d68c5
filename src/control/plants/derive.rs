//! The half truck derived from the multibody tractor-semitrailer (urdf/tractor_semitrailer.urdf.xacro
//! with `front_suspension:=rigid`), so that its numbers exist once: masses, centres of mass and
//! pitch inertias of the links, element stiffnesses and dampings, tyre vertical stiffnesses
//! from the .tir files, all at the design pose.
//!
//! - Tractor chassis = `frame` and every link below it that is not a lumped body of its own
//!   (the powertrain, the rigid axle's drag link): combined mass, centre of mass and pitch
//!   inertia about it by the parallel-axis rule; positions are x relative to that centre of
//!   mass.
//! - Cab = `cab`, seat = `seat` on `seat_suspension`; the cab's front and rear mount pairs are the
//!   `cab_front_*` and `cab_rear_*` spring–dampers (stiffness and damping of the pair; their
//!   frame-side x).
//! - Axles = the link `front_axle`, `drive_axle`, `trailer_axle_N` and every link below it in the
//!   tree (knuckles, wheels, tie rod); front spring = the `front_leaf_*` leaf rate per side;
//!   drive and semitrailer suspensions = the sums of their `*air_spring*` stiffnesses and
//!   `*shock*` dampings; tyre stiffness = the sum over the axle's tyres (a twin tyre counts
//!   twice) of the .tir vertical stiffness.
//! - Semitrailer = `semitrailer` (tare and payload), kingpin = its joint's position; the axle
//!   group at the mean x of the `trailer_axle_N`.
//! - The fifth-wheel plate's mass is `fifth_wheel`'s. Its mounts and the kingpin coupling have no
//!   multibody counterpart (there the plate pitches on a joint and the kingpin is a joint, both
//!   rigid in bounce): [`FIFTH_MOUNTS`] and [`COUPLING`] are the lumped model's own.

use super::HalfTruck;
use crate::error::{Error, Result};
use crate::model::{ElementKind, Model, Pose};

/// Fifth-wheel plate mounts of the lumped model (stiffness N/m, damping N s/m): lumped-only.
pub const FIFTH_MOUNTS: (f64, f64) = (6.0e6, 3.0e4);
/// Kingpin coupling compliance of the lumped model (N/m, N s/m): lumped-only.
pub const COUPLING: (f64, f64) = (2.0e7, 5.0e4);

/// The link `name` of the vehicle model `m`, or an error saying that `who` needs it.
pub(super) fn vehicle_link(m: &Model, name: &str, who: &str) -> Result<usize> {
    m.link_index(name).ok_or_else(|| {
        Error::Input(format!(
            "{}: {who} needs a link `{name}` (the tractor-semitrailer's)",
            m.source
        ))
    })
}

struct Vehicle<'m> {
    m: &'m Model,
    poses: Vec<Pose>,
}

impl Vehicle<'_> {
    fn link(&self, name: &str) -> Result<usize> {
        vehicle_link(self.m, name, "the half truck")
    }

    /// (mass, world centre of mass x, z, pitch inertia about the own centre of mass).
    fn body(&self, l: usize) -> (f64, f64, f64, f64) {
        match self.m.links[l].inertial {
            Some(i) => {
                let p = self.poses[l] * i.origin;
                let r = p.rotation.to_rotation_matrix();
                let iw = r.matrix() * i.inertia * r.matrix().transpose();
                (i.mass, p.translation.x, p.translation.z, iw[(1, 1)])
            }
            None => (0.0, 0.0, 0.0, 0.0),
        }
    }

    /// Combined mass, centre of mass (x, z) and pitch inertia of some links.
    fn combined(&self, links: &[usize]) -> (f64, f64, f64, f64) {
        let parts: Vec<_> = links.iter().map(|&l| self.body(l)).collect();
        let m: f64 = parts.iter().map(|p| p.0).sum();
        let x = parts.iter().map(|p| p.0 * p.1).sum::<f64>() / m;
        let z = parts.iter().map(|p| p.0 * p.2).sum::<f64>() / m;
        let i = parts
            .iter()
            .map(|p| p.3 + p.0 * ((p.1 - x).powi(2) + (p.2 - z).powi(2)))
            .sum();
        (m, x, z, i)
    }

    fn subtree(&self, root: usize) -> Vec<usize> {
        self.m.subtree(root)
    }

    /// Elements whose name starts with `prefix`.
    fn elements(&self, prefix: &str) -> Vec<&crate::model::ElementSpec> {
        self.m
            .elements
            .iter()
            .filter(|e| e.name.starts_with(prefix))
            .collect()
    }

    /// (stiffness, damping) summed over elements named `prefix*` (spring–dampers).
    fn spring_sum(&self, prefix: &str) -> Result<(f64, f64)> {
        let els = self.elements(prefix);
        if els.is_empty() {
            return Err(Error::Input(format!(
                "{}: the half truck needs elements `{prefix}*`",
                self.m.source
            )));
        }
        let mut k = 0.0;
        let mut c = 0.0;
        for e in els {
            if let ElementKind::SpringDamper {
                stiffness, damping, ..
            } = e.kind
            {
                k += stiffness;
                c += damping;
            }
        }
        Ok((k, c))
    }

    /// World x of an element's A attachment.
    fn a_x(&self, e: &crate::model::ElementSpec) -> f64 {
        (self.poses[e.a.link] * e.a.pose).translation.x
    }

    /// Summed vertical tyre stiffness of the tyres on the links of `links`.
    fn tyres_on(&self, links: &[usize]) -> f64 {
        self.m
            .elements
            .iter()
            .filter_map(|e| match &e.kind {
                ElementKind::Tyre(t) if links.contains(&e.b.link) => {
                    let n = if t.twin_spacing_m > 0.0 { 2.0 } else { 1.0 };
                    Some(n * t.params.vertical_stiffness())
                }
                _ => None,
            })
            .sum()
    }
}

impl HalfTruck {
    /// The half truck of the multibody tractor-semitrailer `model` (loaded with
    /// `front_suspension:=rigid`; see the module documentation).
    pub fn from_vehicle(model: &Model) -> Result<HalfTruck> {
        let v = Vehicle {
            m: model,
            poses: model.design_poses(),
        };
        let frame = v.link("frame")?;
        // The tractor chassis: the frame and everything on it that is not a body of its own in
        // the lumped model (the powertrain, the drag link, ...).
        let mut own = Vec::new();
        for name in ["cab", "fifth_wheel", "front_axle", "drive_axle"] {
            own.extend(v.subtree(v.link(name)?));
        }
        let chassis: Vec<usize> = v
            .subtree(frame)
            .into_iter()
            .filter(|l| !own.contains(l))
            .collect();
        let (m_tr, x_tr, _, i_tr) = v.combined(&chassis);
        let rel = |x: f64| x - x_tr;
        let (m_cab, x_cab, _, i_cab) = v.body(v.link("cab")?);
        let (m_seat, x_seat, _, _) = v.body(v.link("seat")?);
        let seat = v.spring_sum("seat_suspension")?;
        let mount_x = |prefix: &str| -> Result<f64> {
            let els = v.elements(prefix);
            let e = els
                .first()
                .ok_or_else(|| Error::Input(format!("{}: no element `{prefix}*`", model.source)))?;
            Ok(v.a_x(e))
        };
        let cab_front = v.spring_sum("cab_front_left")?;
        let cab_front_r = v.spring_sum("cab_front_right")?;
        let cab_rear = v.spring_sum("cab_rear_left")?;
        let cab_rear_r = v.spring_sum("cab_rear_right")?;
        let axle = |name: &str| -> Result<(Vec<usize>, f64, f64)> {
            let l = v.link(name)?;
            let links = v.subtree(l);
            let m: f64 = links.iter().map(|&k| v.body(k).0).sum();
            Ok((links.clone(), m, v.poses[l].translation.x))
        };
        let (front_links, m_front, x_front) = axle("front_axle")?;
        let leaves = v.elements("front_leaf_");
        let k_front = match leaves.first().map(|e| &e.kind) {
            Some(ElementKind::LeafSpring(s)) => 0.5 * (s.loading.0 + s.unloading.0),
            _ => {
                return Err(Error::Input(format!(
                    "{}: the half truck needs the rigid front axle's `front_leaf_*` leaf springs \
                     (load the model with --arg front_suspension=rigid)",
                    model.source
                )))
            }
        };
        let (drive_links, m_drive, x_drive) = axle("drive_axle")?;
        let drive_k = v.spring_sum("drive_air_spring")?.0;
        let drive_c = v.spring_sum("drive_shock")?.1;
        let fifth = v.link("fifth_wheel")?;
        let (m_fifth, _, _, _) = v.body(fifth);
        let x_fifth = v.poses[fifth].translation.x;
        let trailer = v.link("semitrailer")?;
        let (m_trailer, x_trailer, _, i_trailer) = v.body(trailer);
        let x_kingpin = v.poses[trailer].translation.x;
        let mut trailer_links = Vec::new();
        let mut m_taxle = 0.0;
        let mut xs = Vec::new();
        for n in 1.. {
            let Some(l) = model.link_index(&format!("trailer_axle_{n}")) else {
                break;
            };
            let links = v.subtree(l);
            m_taxle += links.iter().map(|&k| v.body(k).0).sum::<f64>();
            xs.push(v.poses[l].translation.x);
            trailer_links.extend(links);
        }
        if xs.is_empty() {
            return Err(Error::Input(format!(
                "{}: the half truck needs the semitrailer's `trailer_axle_N` (semitrailer:=true)",
                model.source
            )));
        }
        let x_taxle = xs.iter().sum::<f64>() / xs.len() as f64;
        let tsk = v.spring_sum("trailer_air_spring")?.0;
        let tsc = v.spring_sum("trailer_shock")?.1;
        let h = HalfTruck {
            m_tractor: m_tr,
            i_tractor: i_tr,
            x_front: rel(x_front),
            x_drive: rel(x_drive),
            x_fifth: rel(x_fifth),
            m_cab,
            i_cab,
            x_cab: rel(x_cab),
            x_cab_mounts: (
                rel(mount_x("cab_front_left")?),
                rel(mount_x("cab_rear_left")?),
            ),
            k_cab: (cab_front.0 + cab_front_r.0, cab_rear.0 + cab_rear_r.0),
            c_cab: (cab_front.1 + cab_front_r.1, cab_rear.1 + cab_rear_r.1),
            x_seat: rel(x_seat),
            m_seat,
            seat,
            m_front_axle: m_front,
            k_front,
            kt_front: 0.5 * v.tyres_on(&front_links),
            m_drive_axle: m_drive,
            drive: (drive_k, drive_c),
            kt_drive: v.tyres_on(&drive_links),
            m_fifth,
            fifth_mounts: FIFTH_MOUNTS,
            coupling: COUPLING,
            m_trailer,
            i_trailer,
            x_kingpin: x_kingpin - x_trailer,
            x_trailer_axle: x_taxle - x_trailer,
            m_trailer_axle: m_taxle,
            trailer_susp: (tsk, tsc),
            kt_trailer: v.tyres_on(&trailer_links),
        };
        Ok(h)
    }
}
