//! The heated floor grid, paper §3.1: heating, box diffusion and bubble
//! generation.
//!
//! Each step, in this order:
//! 1. heat input: `T' = T + (q − k_loss (T − T_initial)) dt`, with q \[°C/s\]
//!    the heating rate of the sources whose shape holds the cell's centre
//!    (none outside a round pot's wall);
//! 2. generation: every cell with `T' ≥ t_boil` (the paper's 100 °C) spawns
//!    one bubble at a uniformly random point inside it, in row-major order;
//! 3. diffusion: `T(t) = box_a(T')`, the mean of the (2a+1)² neighbourhood
//!    with borders sampled clamp-to-edge, minus `t_gen` at generating cells.
//!
//! Layout as in [`crate::view`]: cell `(ix, iz)` at `iz * nx + ix`, centred at
//! `((ix + ½) dx, (iz + ½) dz)`.

use crate::fast::par;
use crate::rng::Pcg32;
use crate::scene::Scene;

/// Cells per parallel task of the diffusion passes (at least one row or
/// band): a floor of this many cells or fewer is diffused on one thread,
/// where a fork would cost more than it saves.
const CELLS_PER_TASK: usize = 16_384;

/// The floor grid's state and scratch buffers.
#[derive(Clone, Debug)]
pub struct FloorGrid {
    /// Cells along x.
    pub nx: usize,
    /// Cells along z.
    pub nz: usize,
    /// Cell size along x \[m\].
    pub dx: f32,
    /// Cell size along z \[m\].
    pub dz: f32,
    /// Temperatures \[°C\], `iz * nx + ix`.
    pub t: Vec<f32>,
    /// Heating rate \[°C/s\] of each cell, from the heat sources.
    q: Vec<f32>,
    /// Scratch: the heated field T' (input of diffusion).
    heated: Vec<f32>,
    /// Scratch: horizontal box sums.
    row_sums: Vec<f32>,
    /// Indices of the cells that generated a bubble this step.
    pub generated: Vec<u32>,
}

impl FloorGrid {
    /// A floor at `T_initial + U[−t_noise, t_noise]` per cell, drawn from
    /// `rng` in row-major order.
    pub fn new(scene: &Scene, rng: &mut Pcg32) -> Self {
        let f = &scene.floor;
        let (nx, nz) = (f.nx as usize, f.nz as usize);
        let n = nx * nz;
        // PAPER: §3.1, FT(0) = T_initial + rand[-5, 5].
        let t = (0..n).map(|_| f.t_initial + rng.range_f32(-f.t_noise, f.t_noise)).collect();
        let mut floor = FloorGrid {
            nx,
            nz,
            dx: scene.container.width / nx as f32,
            dz: scene.container.length / nz as f32,
            t,
            q: vec![0.0; n],
            heated: vec![0.0; n],
            row_sums: vec![0.0; n],
            generated: Vec::new(),
        };
        floor.set_sources(scene);
        floor
    }

    /// Recomputes the per-cell heating rates from the scene's sources
    /// (for live changes of power or shape).
    pub fn set_sources(&mut self, scene: &Scene) {
        let rates = scene.heating_rates();
        let outline = scene.outline();
        for iz in 0..self.nz {
            for ix in 0..self.nx {
                let (x, z) = self.cell_centre(ix, iz);
                // Cells outside a round pot's wall are not under water: unheated.
                if !outline.contains(x, z) {
                    self.q[iz * self.nx + ix] = 0.0;
                    continue;
                }
                self.q[iz * self.nx + ix] = scene
                    .heat_sources
                    .iter()
                    .zip(&rates)
                    .filter(|(s, _)| s.contains(x, z))
                    .map(|(_, r)| r)
                    .sum();
            }
        }
    }

    /// Centre of cell `(ix, iz)` \[m\].
    pub fn cell_centre(&self, ix: usize, iz: usize) -> (f32, f32) {
        ((ix as f32 + 0.5) * self.dx, (iz as f32 + 0.5) * self.dz)
    }

    /// Heating rate \[°C/s\] of every cell.
    pub fn heating_rates(&self) -> &[f32] {
        &self.q
    }

    /// Steps 1 and 2: heats into the scratch field and lists the cells at or
    /// above `t_boil` in `self.generated` (row-major). Returns T' for the
    /// generating cells through [`FloorGrid::heated`].
    pub fn heat_and_find_boiling(&mut self, dt: f32, t_initial: f32, loss_rate: f32, t_boil: f32) {
        self.generated.clear();
        for (i, ((h, &t), &q)) in self.heated.iter_mut().zip(&self.t).zip(&self.q).enumerate() {
            *h = t + (q - loss_rate * (t - t_initial)) * dt;
            // PAPER: §3.2.1, a cell generates when FT(t-1) >= 100.
            if *h >= t_boil {
                self.generated.push(i as u32);
            }
        }
    }

    /// The heated field T' of the current step.
    pub fn heated(&self) -> &[f32] {
        &self.heated
    }

    /// Step 3: `T = box_a(T')`, then `− t_gen` at the cells that generated.
    /// `generated_ok[k]` says whether `self.generated[k]` really spawned
    /// (false when the bubble cap skipped it: no bubble, no energy lost).
    pub fn diffuse_and_cool(&mut self, a: usize, t_gen: f32, generated_ok: impl Fn(usize) -> bool) {
        box_mean(&self.heated, &mut self.row_sums, &mut self.t, self.nx, self.nz, a);
        for (k, &i) in self.generated.iter().enumerate() {
            if generated_ok(k) {
                // PAPER: §3.2.1, FT(t) = box mean − T_gen.
                self.t[i as usize] -= t_gen;
            }
        }
    }

    /// (min, mean, max) temperature \[°C\].
    pub fn min_mean_max(&self) -> (f32, f32, f32) {
        let (mut lo, mut hi, mut sum) = (f32::INFINITY, f32::NEG_INFINITY, 0.0f64);
        for &t in &self.t {
            (lo, hi) = (crate::maths::min(lo, t), crate::maths::max(hi, t));
            sum += t as f64;
        }
        (lo, (sum / self.t.len() as f64) as f32, hi)
    }
}

/// The (2a+1)² box mean of `src` into `dst`, borders clamp-to-edge, with
/// running sums: O(cells) whatever `a` (paper §3.1's diffusion).
///
/// Sums run in f64 so the add-and-subtract of the running window leaves no
/// drift; each row (first pass) and each column band (second pass) is
/// independent, so the result does not depend on the thread count.
pub fn box_mean(src: &[f32], tmp: &mut [f32], dst: &mut [f32], nx: usize, nz: usize, a: usize) {
    if a == 0 {
        dst.copy_from_slice(src);
        return;
    }
    let inv = 1.0 / ((2 * a + 1) * (2 * a + 1)) as f64;
    // Pass 1, along x: tmp = horizontal window sums (un-normalised).
    let rows_per_task = (CELLS_PER_TASK / nx).max(1);
    par::for_chunks_mut(tmp, nx * rows_per_task, |chunk, rows| {
        for (r, out) in rows.chunks_mut(nx).enumerate() {
            let iz = chunk * rows_per_task + r;
            window_sums(&src[iz * nx..(iz + 1) * nx], out, a, 1.0);
        }
    });
    // Pass 2, along z: running sums over rows, per band of BAND columns.
    // Bands are disjoint column ranges of every row, so tasks never write
    // the same element, and each column's sum runs in the same order.
    let tmp = &*tmp;
    let bands = nx.div_ceil(BAND);
    let dst_ptr = SyncPtr(dst.as_mut_ptr());
    let dst_len = dst.len();
    let run = |b: usize| {
        let x0 = b * BAND;
        let x1 = (x0 + BAND).min(nx);
        // SAFETY: band b writes only columns x0..x1 of each row (see
        // `column_pass`), bands are disjoint, and the slice spans exactly
        // `dst`'s allocation, which outlives this call.
        let dst = unsafe { std::slice::from_raw_parts_mut(dst_ptr.get(), dst_len) };
        column_pass(tmp, dst, nx, nz, a, inv, x0, x1);
    };
    if nx * nz > CELLS_PER_TASK {
        par::for_each_index(bands, CELLS_PER_TASK / (BAND * nz), run);
    } else {
        (0..bands).for_each(run);
    }
}

/// Columns per band of the vertical diffusion pass.
const BAND: usize = 64;

/// A raw pointer that may cross threads; used only for disjoint writes.
#[derive(Clone, Copy)]
struct SyncPtr(*mut f32);
// SAFETY: only used to hand out disjoint column bands, see `box_mean`.
unsafe impl Send for SyncPtr {}
// SAFETY: as above.
unsafe impl Sync for SyncPtr {}

impl SyncPtr {
    fn get(self) -> *mut f32 {
        self.0
    }
}

/// Window sums of width 2a+1 over `row` with clamp-to-edge, times `scale`.
fn window_sums(row: &[f32], out: &mut [f32], a: usize, scale: f64) {
    let n = row.len();
    let at = |i: isize| row[i.clamp(0, n as isize - 1) as usize] as f64;
    let a = a as isize;
    let mut s: f64 = (-a..=a).map(at).sum();
    for (i, o) in out.iter_mut().enumerate() {
        *o = (s * scale) as f32;
        let i = i as isize;
        s += at(i + a + 1) - at(i - a);
    }
}

/// Vertical running sums of `tmp` over columns `x0..x1` (at most [`BAND`]),
/// normalised by `inv`, written to those columns of `dst` only.
#[allow(clippy::too_many_arguments)]
fn column_pass(tmp: &[f32], dst: &mut [f32], nx: usize, nz: usize, a: usize, inv: f64, x0: usize, x1: usize) {
    let mut acc = [0.0f64; BAND];
    let acc = &mut acc[..x1 - x0];
    let row = |iz: isize| {
        let iz = iz.clamp(0, nz as isize - 1) as usize;
        &tmp[iz * nx + x0..iz * nx + x1]
    };
    let a = a as isize;
    for k in -a..=a {
        for (s, &v) in acc.iter_mut().zip(row(k)) {
            *s += v as f64;
        }
    }
    for iz in 0..nz {
        let out = &mut dst[iz * nx + x0..iz * nx + x1];
        for (o, &s) in out.iter_mut().zip(acc.iter()) {
            *o = (s * inv) as f32;
        }
        let izi = iz as isize;
        let (add, sub) = (row(izi + a + 1), row(izi - a));
        for ((s, &p), &m) in acc.iter_mut().zip(add).zip(sub) {
            *s += p as f64 - m as f64;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The box mean straight from the paper's double sum.
    fn naive_box(src: &[f32], nx: usize, nz: usize, a: usize) -> Vec<f32> {
        let a = a as isize;
        let mut out = vec![0.0; nx * nz];
        for iz in 0..nz as isize {
            for ix in 0..nx as isize {
                let mut s = 0.0f64;
                for j in iz - a..=iz + a {
                    for i in ix - a..=ix + a {
                        let (ci, cj) = (i.clamp(0, nx as isize - 1), j.clamp(0, nz as isize - 1));
                        s += src[(cj * nx as isize + ci) as usize] as f64;
                    }
                }
                out[(iz * nx as isize + ix) as usize] = (s / ((2 * a + 1) * (2 * a + 1)) as f64) as f32;
            }
        }
        out
    }

    #[test]
    fn running_sums_match_the_double_sum() {
        let mut rng = Pcg32::new(3, 0);
        for &(nx, nz, a) in &[(7, 5, 1), (80, 80, 1), (33, 17, 3), (130, 70, 2), (5, 9, 6)] {
            let src: Vec<f32> = (0..nx * nz).map(|_| rng.range_f32(90.0, 110.0)).collect();
            let (mut tmp, mut dst) = (vec![0.0; nx * nz], vec![0.0; nx * nz]);
            box_mean(&src, &mut tmp, &mut dst, nx, nz, a);
            let want = naive_box(&src, nx, nz, a);
            for (g, w) in dst.iter().zip(&want) {
                assert!((g - w).abs() < 2e-5, "{nx}x{nz} a={a}: {g} vs {w}");
            }
        }
    }

    #[test]
    fn box_mean_keeps_a_constant_field() {
        let src = vec![97.25f32; 90 * 70];
        let (mut tmp, mut dst) = (vec![0.0; 90 * 70], vec![0.0; 90 * 70]);
        box_mean(&src, &mut tmp, &mut dst, 90, 70, 2);
        assert!(dst.iter().all(|&t| (t - 97.25).abs() < 1e-5));
    }
}
