//! The water surface as a triangle mesh, shared by the OBJ, PLY and USD
//! writers: one vertex per fine-grid node (every `stride`-th node along
//! each axis), in metres, y up, at `((ix + ½) dx, h_c + height, (iz + ½) dz)`.
//!
//! Vertex `(i, j)` (column `i` along x, row `j` along z of the kept nodes)
//! has index `j * mx + i`. Each grid square becomes two triangles wound
//! counter-clockwise seen from above (+y), so their normals point up, out of
//! the water: `(a, c, b)` and `(b, c, d)` with `a = (i, j)`, `b = (i + 1, j)`,
//! `c = (i, j + 1)`, `d = (i + 1, j + 1)`.

use super::snapshot::Snapshot;

/// The kept nodes of a surface.
#[derive(Clone, Debug)]
pub struct SurfaceMesh {
    /// Vertices along x.
    pub mx: usize,
    /// Vertices along z.
    pub mz: usize,
    /// Positions, 3 floats per vertex.
    pub points: Vec<f32>,
    /// Unit normals, 3 floats per vertex.
    pub normals: Vec<f32>,
}

impl SurfaceMesh {
    /// Samples every `stride`-th node of the snapshot's fine surface.
    pub fn from_snapshot(s: &Snapshot, stride: usize) -> SurfaceMesh {
        let stride = stride.max(1);
        let cols: Vec<usize> = (0..s.nx).step_by(stride).collect();
        let rows: Vec<usize> = (0..s.nz).step_by(stride).collect();
        let (dx, dz) = (s.dx(), s.dz());
        let n = cols.len() * rows.len();
        let mut points = Vec::with_capacity(3 * n);
        let mut normals = Vec::with_capacity(3 * n);
        for &iz in &rows {
            for &ix in &cols {
                let node = iz * s.nx + ix;
                points.extend_from_slice(&[
                    (ix as f32 + 0.5) * dx,
                    s.depth + s.heights[node],
                    (iz as f32 + 0.5) * dz,
                ]);
                normals.extend_from_slice(&s.normals[3 * node..3 * node + 3]);
            }
        }
        SurfaceMesh { mx: cols.len(), mz: rows.len(), points, normals }
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.mx * self.mz
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        2 * self.mx.saturating_sub(1) * self.mz.saturating_sub(1)
    }

    /// The triangles as vertex index triples, in the winding stated above.
    pub fn triangles(&self) -> impl Iterator<Item = [u32; 3]> + '_ {
        let mx = self.mx;
        (0..self.mz.saturating_sub(1)).flat_map(move |j| {
            (0..mx.saturating_sub(1)).flat_map(move |i| {
                let a = (j * mx + i) as u32;
                let (b, c, d) = (a + 1, a + mx as u32, a + mx as u32 + 1);
                [[a, c, b], [b, c, d]]
            })
        })
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub(crate) fn snap(nx: usize, nz: usize) -> Snapshot {
        let n = nx * nz;
        Snapshot {
            index: 0,
            time: 0.0,
            width: 0.2,
            length: 0.1,
            depth: 0.05,
            nx,
            nz,
            heights: (0..n).map(|i| i as f32 * 1e-4).collect(),
            normals: [0.0, 1.0, 0.0].repeat(n),
            bubbles: Vec::new(),
        }
    }

    #[test]
    fn triangles_face_up_and_cover_the_grid() {
        let m = SurfaceMesh::from_snapshot(&snap(4, 3), 1);
        assert_eq!((m.vertex_count(), m.triangle_count()), (12, 12));
        let tris: Vec<[u32; 3]> = m.triangles().collect();
        assert_eq!(tris.len(), 12);
        let p = |i: u32| [m.points[3 * i as usize], m.points[3 * i as usize + 2]];
        for t in tris {
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            // y of (b − a) × (c − a) in a right-handed frame: z·x − x·z.
            let up = (b[1] - a[1]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[1] - a[1]);
            assert!(up > 0.0, "triangle {t:?} faces down");
        }
    }

    #[test]
    fn stride_keeps_every_nth_node() {
        let m = SurfaceMesh::from_snapshot(&snap(5, 5), 2);
        assert_eq!((m.mx, m.mz), (3, 3));
        assert!((m.points[3] - 2.5 * 0.04).abs() < 1e-7, "second column is node 2");
    }
}
