//! A triangle grid over a road surface: what the viewer draws under the vehicle.

use super::Surface;
use crate::error::{Error, Result};

/// Largest number of grid vertices; a longer road gets a coarser step along x.
pub const MAX_VERTICES: usize = 400_000;

/// A regular grid of `nx` × `ny` vertices on the surface (x varies slowest), two triangles per
/// cell, counter-clockwise seen from above (+z).
#[derive(Debug, Clone, PartialEq)]
pub struct RoadGrid {
    /// Vertices, m (world, ISO 8855).
    pub positions: Vec<[f64; 3]>,
    /// Unit normals from the surface slopes, (−∂z/∂x, −∂z/∂y, 1) normalised.
    pub normals: Vec<[f64; 3]>,
    /// Triangle vertex indices.
    pub indices: Vec<u32>,
    /// Vertices along x.
    pub nx: usize,
    /// Vertices along y.
    pub ny: usize,
    /// The step along x used, m.
    pub dx: f64,
}

/// The grid over x ∈ [x0, x1], y ∈ [y0, y1] with steps near `dx` and `dy` (the x step grows
/// so that the grid holds at most [`MAX_VERTICES`]).
pub fn grid(
    surface: &dyn Surface,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    dx: f64,
    dy: f64,
) -> Result<RoadGrid> {
    let all_finite = [x0, x1, y0, y1, dx, dy].iter().all(|v| v.is_finite());
    if !(all_finite && x1 > x0 && y1 > y0 && dx > 0.0 && dy > 0.0) {
        return Err(Error::Input(format!(
            "road grid: x {x0} … {x1} m, y {y0} … {y1} m, steps {dx}, {dy} m: need x0 < x1, y0 < y1 and positive steps"
        )));
    }
    let ny = (((y1 - y0) / dy).ceil() as usize + 1).clamp(2, 1000);
    let max_nx = (MAX_VERTICES / ny).max(2);
    let nx = (((x1 - x0) / dx).ceil() as usize + 1).clamp(2, max_nx);
    let (sx, sy) = ((x1 - x0) / (nx - 1) as f64, (y1 - y0) / (ny - 1) as f64);
    let mut positions = Vec::with_capacity(nx * ny);
    let mut normals = Vec::with_capacity(nx * ny);
    for i in 0..nx {
        let x = x0 + sx * i as f64;
        for j in 0..ny {
            let y = y0 + sy * j as f64;
            let (z, zx, zy) = surface.height_slope(x, y);
            let n = (zx * zx + zy * zy + 1.0).sqrt();
            positions.push([x, y, z]);
            normals.push([-zx / n, -zy / n, 1.0 / n]);
        }
    }
    let mut indices = Vec::with_capacity((nx - 1) * (ny - 1) * 6);
    for i in 0..nx - 1 {
        for j in 0..ny - 1 {
            let a = (i * ny + j) as u32;
            let (b, c, d) = (a + ny as u32, a + ny as u32 + 1, a + 1);
            // a (x, y), b (x + sx, y), c (x + sx, y + sy), d (x, y + sy): counter-clockwise from +z
            indices.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }
    Ok(RoadGrid {
        positions,
        normals,
        indices,
        nx,
        ny,
        dx: sx,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug)]
    struct Wave;
    impl Surface for Wave {
        fn height(&self, x: f64, y: f64) -> f64 {
            0.1 * x.sin() + 0.05 * y
        }
        fn height_slope(&self, x: f64, y: f64) -> (f64, f64, f64) {
            (self.height(x, y), 0.1 * x.cos(), 0.05)
        }
    }

    /// Vertices lie on the surface, normals are perpendicular to its tangents, triangles face
    /// up, and a long road is coarsened to the vertex limit.
    #[test]
    fn the_grid_lies_on_the_surface_and_faces_up() {
        let g = grid(&Wave, (0.0, 10.0), (-2.0, 2.0), 0.5, 0.5).unwrap();
        assert_eq!((g.nx, g.ny), (21, 9));
        assert_eq!(g.indices.len(), 20 * 8 * 6);
        for (p, n) in g.positions.iter().zip(&g.normals) {
            assert!((p[2] - Wave.height(p[0], p[1])).abs() < 1e-15);
            let (_, zx, zy) = Wave.height_slope(p[0], p[1]);
            // tangents (1, 0, zx) and (0, 1, zy)
            assert!((n[0] + n[2] * zx).abs() < 1e-15 && (n[1] + n[2] * zy).abs() < 1e-15);
        }
        for t in g.indices.chunks(3) {
            let [a, b, c] = [t[0], t[1], t[2]].map(|i| g.positions[i as usize]);
            let cross_z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            assert!(cross_z > 0.0);
        }
        let long = grid(&Wave, (0.0, 1e5), (-2.0, 2.0), 0.1, 0.5).unwrap();
        assert!(long.positions.len() <= MAX_VERTICES);
        assert!((long.dx - 1e5 / (long.nx - 1) as f64).abs() < 1e-9);
        assert!(grid(&Wave, (1.0, 0.0), (-2.0, 2.0), 0.1, 0.5).is_err());
    }
}
