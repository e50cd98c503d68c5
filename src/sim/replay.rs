//! Replaying a recorded run: the link poses `truckdyn run` writes to `poses.csv` and the probe
//! table of `timeseries.csv`, looked up at any time (positions interpolated linearly, rotations
//! by normalised linear interpolation).

use crate::error::{Error, Result};
use crate::model::{Model, Pose};
use crate::table::Table;
use nalgebra::{Quaternion, Translation3, UnitQuaternion, Vector3};
use std::path::Path;

/// The recorded poses of a model's links.
#[derive(Debug, Clone)]
pub struct PoseTrack {
    /// Sample times, s (strictly increasing).
    pub t: Vec<f64>,
    /// Per link (model order), per sample: the world pose; `None` for links the file lacks.
    pub poses: Vec<Option<Vec<Pose>>>,
    /// Per force element (model order), per sample: the force along its line, N (compression
    /// positive); `None` when the file has no `<element>_line_force_n` column.
    pub forces: Vec<Option<Vec<f64>>>,
}

impl PoseTrack {
    /// Reads `poses.csv` for `model`: every link of the model must have its seven columns
    /// `<link>_x_m … <link>_qz` (a file from another model is refused, naming the missing link).
    pub fn read(path: &Path, model: &Model) -> Result<PoseTrack> {
        let table = Table::read(path)?;
        let file = path.display().to_string();
        let t = table.column("t_s")?.to_vec();
        if t.is_empty() {
            return Err(Error::Input(format!("{file}: no rows")));
        }
        if let Some(i) = t.windows(2).position(|w| w[1] <= w[0]) {
            return Err(Error::Input(format!(
                "{file}: t_s is not increasing at line {} ({} after {})",
                i + 3,
                t[i + 1],
                t[i]
            )));
        }
        let mut poses = Vec::with_capacity(model.links.len());
        for link in &model.links {
            let cols: Vec<&[f64]> = ["x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"]
                .iter()
                .map(|c| table.column(&format!("{}_{c}", link.name)))
                .collect::<Result<_>>()
                .map_err(|_| {
                    Error::Input(format!(
                        "{file}: no pose columns for link \"{}\" of {} (was it written for \
                         another model?)",
                        link.name, model.source
                    ))
                })?;
            let mut track = Vec::with_capacity(t.len());
            for (k, &x) in cols[0].iter().enumerate() {
                let q = Quaternion::new(cols[3][k], cols[4][k], cols[5][k], cols[6][k]);
                if !(q.norm() > 0.5 && q.norm() < 1.5) {
                    return Err(Error::Input(format!(
                        "{file}: line {}: the quaternion of link \"{}\" has norm {} (not a \
                         rotation)",
                        k + 2,
                        link.name,
                        q.norm()
                    )));
                }
                track.push(Pose::from_parts(
                    Translation3::from(Vector3::new(x, cols[1][k], cols[2][k])),
                    UnitQuaternion::from_quaternion(q),
                ));
            }
            poses.push(Some(track));
        }
        let forces = model
            .elements
            .iter()
            .map(|e| {
                table
                    .column(&format!("{}_line_force_n", e.name))
                    .ok()
                    .map(<[f64]>::to_vec)
            })
            .collect();
        Ok(PoseTrack { t, poses, forces })
    }

    /// The rows around time `t` and the fraction between them: (i, i + 1, s), or (i, i, 0)
    /// before the first and after the last row (values held at the ends).
    fn bracket(&self, t: f64) -> (usize, usize, f64) {
        let n = self.t.len();
        if n == 1 || t <= self.t[0] {
            return (0, 0, 0.0);
        }
        if t >= self.t[n - 1] {
            return (n - 1, n - 1, 0.0);
        }
        let i = self.t.partition_point(|&x| x <= t) - 1;
        (i, i + 1, (t - self.t[i]) / (self.t[i + 1] - self.t[i]))
    }

    /// The force of element `e` at time `t` (linear interpolation, held at the ends).
    pub fn force(&self, e: usize, t: f64) -> Option<f64> {
        let f = self.forces.get(e)?.as_ref()?;
        let (i, j, s) = self.bracket(t);
        Some(f[i] + s * (f[j] - f[i]))
    }

    /// Recorded time span, s.
    pub fn span(&self) -> (f64, f64) {
        (self.t[0], self.t[self.t.len() - 1])
    }

    /// The pose of `link` at time `t` (held at the ends).
    pub fn pose(&self, link: usize, t: f64) -> Option<Pose> {
        let track = self.poses.get(link)?.as_ref()?;
        let (i, j, s) = self.bracket(t);
        if i == j {
            return Some(track[i]);
        }
        let (a, b) = (&track[i], &track[j]);
        let p = a.translation.vector.lerp(&b.translation.vector, s);
        // Normalised linear interpolation: for the small rotations between recorded rows it
        // equals the spherical one to third order and stays exactly unit (slerp's sin-weights
        // lose ~1e-9 of the norm when the two rotations are nearly equal).
        let r = a.rotation.nlerp(&b.rotation, s);
        Some(Pose::from_parts(Translation3::from(p), r))
    }
}

/// A recorded probe table (`timeseries.csv`) looked up by time (nearest earlier row).
#[derive(Debug, Clone)]
pub struct ProbeTrack {
    /// The table; its `t_s` column is the time.
    pub table: Table,
}

impl ProbeTrack {
    /// Reads a `timeseries.csv`.
    pub fn read(path: &Path) -> Result<ProbeTrack> {
        let table = Table::read(path)?;
        table.column("t_s")?;
        Ok(ProbeTrack { table })
    }

    /// (column, value) of every column but `t_s` at time `t`.
    pub fn values(&self, t: f64) -> Vec<(String, f64)> {
        let time = self.table.column("t_s").unwrap_or(&[]);
        if time.is_empty() {
            return Vec::new();
        }
        let i = time.partition_point(|&x| x <= t).saturating_sub(1);
        self.table
            .columns
            .iter()
            .zip(&self.table.data)
            .filter(|(c, _)| c.as_str() != "t_s")
            .map(|(c, d)| (c.clone(), d[i]))
            .collect()
    }
}
