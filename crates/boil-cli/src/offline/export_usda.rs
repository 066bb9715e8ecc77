//! One USD ASCII layer (`.usda`) holding the whole animation: a Mesh whose
//! `points`, `normals`, `velocities` and `extent` are time-sampled (the
//! topology is fixed) and a Points prim whose `points`, `widths`
//! (diameters), `ids`, `primvars:phase`, `velocities` and `extent` are
//! time-sampled, and a Points prim `Spray` of the droplets in the air
//! (`points`, `widths`, `ids`, `velocities`, `extent`). Time code k is frame k; `timeCodesPerSecond` is the frame
//! rate. Velocities are what renderers blur motion with: the bubbles' own,
//! and for the surface the backward difference of its points over the
//! frame interval (zero at the first frame).
//!
//! Each attribute's samples must be contiguous in the file, so frames are
//! streamed into one part file per attribute and the parts are joined when
//! the last frame is in.

use super::mesh::SurfaceMesh;
use super::snapshot::Snapshot;
use crate::error::{io, Error, Result};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// The time-sampled attributes, in file order: (prim, declaration, part
/// file name).
const ATTRS: [(&str, &str, &str); 15] = [
    ("mesh", "point3f[] points", "mesh_points"),
    ("mesh", "normal3f[] normals", "mesh_normals"),
    ("mesh", "vector3f[] velocities", "mesh_velocities"),
    ("mesh", "float3[] extent", "mesh_extent"),
    ("points", "point3f[] points", "bubble_points"),
    ("points", "float[] widths", "bubble_widths"),
    ("points", "int64[] ids", "bubble_ids"),
    ("points", "int[] primvars:phase", "bubble_phase"),
    ("points", "vector3f[] velocities", "bubble_velocities"),
    ("points", "float3[] extent", "bubble_extent"),
    ("spray", "point3f[] points", "spray_points"),
    ("spray", "float[] widths", "spray_widths"),
    ("spray", "int64[] ids", "spray_ids"),
    ("spray", "vector3f[] velocities", "spray_velocities"),
    ("spray", "float3[] extent", "spray_extent"),
];
/// The first of the Points prim's attributes in [`ATTRS`].
const FIRST_POINTS_ATTR: usize = 4;
/// The first of the Spray prim's attributes in [`ATTRS`].
const FIRST_SPRAY_ATTR: usize = 10;

/// Streams frames into part files, then assembles the layer.
pub struct UsdaWriter {
    dir: PathBuf,
    parts: Vec<BufWriter<File>>,
    topology: Option<(usize, Vec<[u32; 3]>)>,
    frames: usize,
    /// The previous frame's time \[s\] and surface points.
    previous: Option<(f64, Vec<f32>)>,
}

impl UsdaWriter {
    /// The part files' names, in the folder given to [`UsdaWriter::new`].
    pub fn part_names() -> impl Iterator<Item = &'static str> {
        ATTRS.iter().map(|a| a.2)
    }

    /// Starts a layer whose part files live in `dir` (created, and removed
    /// by [`UsdaWriter::finish`]).
    pub fn new(dir: &Path) -> Result<UsdaWriter> {
        std::fs::create_dir_all(dir).map_err(|e| io("cannot create", dir, e))?;
        let mut parts = Vec::new();
        for (_, _, name) in ATTRS {
            let p = dir.join(name);
            parts.push(BufWriter::new(File::create(&p).map_err(|e| io("cannot create", &p, e))?));
        }
        Ok(UsdaWriter { dir: dir.to_path_buf(), parts, topology: None, frames: 0, previous: None })
    }

    /// Appends frame `k`'s surface and bubbles.
    pub fn add(&mut self, k: usize, m: &SurfaceMesh, s: &Snapshot) -> Result<()> {
        if self.topology.is_none() {
            self.topology = Some((m.vertex_count(), m.triangles().collect()));
        }
        let b = &s.bubbles;
        let velocities: Vec<f32> = match &self.previous {
            Some((t0, p0)) if p0.len() == m.points.len() && s.time > *t0 => {
                let inv = (1.0 / (s.time - t0)) as f32;
                m.points.iter().zip(p0).map(|(p, q)| (p - q) * inv).collect()
            }
            _ => vec![0.0; m.points.len()],
        };
        let bubble_box = bounds(b.iter().map(|b| (b.p, b.radius)));
        let texts = [
            tuples(m.points.chunks_exact(3)),
            tuples(m.normals.chunks_exact(3)),
            tuples(velocities.chunks_exact(3)),
            extent(bounds(m.points.chunks_exact(3).map(|p| ([p[0], p[1], p[2]], 0.0)))),
            tuples(b.iter().map(|b| &b.p[..])),
            list(b.iter().map(|b| 2.0 * b.radius)),
            list(b.iter().map(|b| b.id)),
            list(b.iter().map(|b| b.phase)),
            tuples(b.iter().map(|b| &b.v[..])),
            extent(bubble_box),
            tuples(s.spray.iter().map(|d| &d.p[..])),
            list(s.spray.iter().map(|d| 2.0 * d.radius)),
            list(s.spray.iter().map(|d| d.id)),
            tuples(s.spray.iter().map(|d| &d.v[..])),
            extent(bounds(s.spray.iter().map(|d| (d.p, d.radius)))),
        ];
        // Keep this frame's points for the next one's velocities, reusing
        // the buffer rather than allocating one a frame.
        match &mut self.previous {
            Some((t, p)) => {
                *t = s.time;
                p.clone_from(&m.points);
            }
            None => self.previous = Some((s.time, m.points.clone())),
        }
        for (w, text) in self.parts.iter_mut().zip(texts) {
            writeln!(w, "            {k}: {text},")
                .map_err(|e| Error(format!("cannot write USD part: {e}")))?;
        }
        self.frames += 1;
        Ok(())
    }

    /// Writes the layer to `path` (atomically) and removes the parts.
    pub fn finish(mut self, path: &Path, fps: f64, start: f64) -> Result<()> {
        for w in &mut self.parts {
            w.flush().map_err(|e| Error(format!("cannot write USD part: {e}")))?;
        }
        let mut out = crate::output::AtomicFile::create(path)?;
        self.assemble(&mut out, fps, start).map_err(|e| io("cannot write", path, e))?;
        out.finish()?;
        // Only the parts: the folder goes when that leaves it empty.
        for name in Self::part_names() {
            let p = self.dir.join(name);
            std::fs::remove_file(&p).map_err(|e| io("cannot remove", &p, e))?;
        }
        let _ = std::fs::remove_dir(&self.dir);
        Ok(())
    }

    fn assemble(&self, out: &mut impl Write, fps: f64, start: f64) -> std::io::Result<()> {
        let last = self.frames.saturating_sub(1);
        writeln!(out, "#usda 1.0")?;
        writeln!(out, "(")?;
        writeln!(out, "    defaultPrim = \"Boil\"")?;
        writeln!(
            out,
            "    doc = \"boil export: time code k is frame k, simulated time {start} + k / {fps} s; metres, y up\""
        )?;
        writeln!(out, "    metersPerUnit = 1\n    upAxis = \"Y\"")?;
        writeln!(out, "    startTimeCode = 0\n    endTimeCode = {last}")?;
        writeln!(out, "    timeCodesPerSecond = {fps}\n    framesPerSecond = {fps}")?;
        writeln!(out, ")\n\ndef Xform \"Boil\"\n{{")?;
        writeln!(out, "    def Mesh \"WaterSurface\"\n    {{")?;
        writeln!(out, "        uniform token subdivisionScheme = \"none\"")?;
        writeln!(out, "        uniform token orientation = \"rightHanded\"")?;
        let (_, tris) = self.topology.as_ref().map(|(n, t)| (*n, t.as_slice())).unwrap_or((0, &[]));
        writeln!(out, "        int[] faceVertexCounts = {}", list(tris.iter().map(|_| 3)))?;
        writeln!(out, "        int[] faceVertexIndices = {}", list(tris.iter().flatten()))?;
        writeln!(out, "        normal3f[] normals (\n            interpolation = \"vertex\"\n        )")?;
        for i in 0..FIRST_POINTS_ATTR {
            self.samples(out, i)?;
        }
        writeln!(out, "    }}\n\n    def Points \"Bubbles\"\n    {{")?;
        writeln!(out, "        float[] widths (\n            interpolation = \"vertex\"\n        )")?;
        writeln!(out, "        int[] primvars:phase (\n            interpolation = \"vertex\"\n        )")?;
        for i in FIRST_POINTS_ATTR..FIRST_SPRAY_ATTR {
            self.samples(out, i)?;
        }
        writeln!(out, "    }}\n\n    def Points \"Spray\"\n    {{")?;
        writeln!(out, "        float[] widths (\n            interpolation = \"vertex\"\n        )")?;
        for i in FIRST_SPRAY_ATTR..ATTRS.len() {
            self.samples(out, i)?;
        }
        writeln!(out, "    }}\n}}")
    }

    fn samples(&self, out: &mut impl Write, i: usize) -> std::io::Result<()> {
        writeln!(out, "        {}.timeSamples = {{", ATTRS[i].1)?;
        let mut part = File::open(self.dir.join(ATTRS[i].2))?;
        std::io::copy(&mut part, out)?;
        writeln!(out, "        }}")
    }
}

/// The box around spheres (centre, radius) \[m\]; an empty box at the
/// origin when there are none.
fn bounds(items: impl Iterator<Item = ([f32; 3], f32)>) -> ([f32; 3], [f32; 3]) {
    let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
    for (p, r) in items {
        for a in 0..3 {
            lo[a] = lo[a].min(p[a] - r);
            hi[a] = hi[a].max(p[a] + r);
        }
    }
    if lo[0] > hi[0] {
        ([0.0; 3], [0.0; 3])
    } else {
        (lo, hi)
    }
}

/// A USD extent, `[(lo), (hi)]`.
fn extent((lo, hi): ([f32; 3], [f32; 3])) -> String {
    tuples([&lo[..], &hi[..]].into_iter())
}

/// `[a, b, c]`.
fn list<T: std::fmt::Display>(items: impl Iterator<Item = T>) -> String {
    let v: Vec<String> = items.map(|x| x.to_string()).collect();
    format!("[{}]", v.join(", "))
}

/// `[(x, y, z), ...]`.
fn tuples<'a>(items: impl Iterator<Item = &'a [f32]>) -> String {
    let v: Vec<String> = items.map(|p| format!("({}, {}, {})", p[0], p[1], p[2])).collect();
    format!("[{}]", v.join(", "))
}
