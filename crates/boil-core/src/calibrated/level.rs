//! The water's level: the swell of the vapour it holds and the dome the
//! plume lifts over the burner, a slow field under the ripples.
//!
//! - Swell: the bubbles' volume lifts the water. Over scales longer than
//!   the depth the pressure at the floor evens out, so the column over
//!   (x, z) stands higher by the vapour it holds: η_v = V(x, z), the bubble
//!   volume per unit area, spread over a Gaussian of standard deviation
//!   [`SPREAD_DEPTHS`] h, separably: along x over the wet cells of each
//!   row, then along z over the wet cells of each column, each pass's
//!   weights normalised over those cells, so that none is lost at the wall. Its mean over the pot is the void
//!   volume over the pot's area, exactly.
//! - Dome: the plume's upflow, turned aside at the surface, lifts it by its
//!   stagnation head η_p = w² / (2 g) where it rises (w the upward speed at
//!   mid-depth), less the pot's mean of it, so the dome holds no water.
//! - Both follow their targets with the time τ = L / √(g h) of a long wave
//!   crossing the pot, so a bubble count that jumps from step to step does
//!   not flicker the level.
//!
//! The field lives on a coarse grid ([`CELLS`] a side over the container's
//! rectangle) and is added, bilinear, to the surface's nodes inside the
//! wall. Every sum runs in a fixed order, so the bits do not depend on the
//! thread count.

use crate::calibrated::liquid::LiquidGrid;
use crate::model::bubbles::Bubbles;
use crate::scene::Outline;

/// Cells a side of the level's grid.
pub const CELLS: usize = 32;

/// The swell's spread, in water depths (its standard deviation).
pub const SPREAD_DEPTHS: f64 = 0.5;

/// Gravity \[m/s²\].
const G: f64 = 9.81;

/// The level field and its state.
#[derive(Clone, Debug)]
pub struct Level {
    outline: Outline,
    depth: f64,
    /// Cell size along x and z \[m\].
    d: [f64; 2],
    wet: Vec<bool>,
    /// For each cell, the nearest wet cell (itself when wet): a dry cell
    /// reads its level there, so the level runs flat up to the wall.
    nearest: Vec<u32>,
    /// Spread weights along an axis, by cell offset (0 … reach).
    kernel: Vec<f64>,
    /// For each cell, the sum of its weights over the wet cells of its row
    /// (\[0\]) and of its column (\[1\]).
    norm: [Vec<f64>; 2],
    /// Scratch: vapour volume per cell \[m³\], then spread.
    volume: Vec<f64>,
    spread: Vec<f64>,
    /// The level above the still water \[m\] of each cell, and its swell and
    /// dome parts.
    eta: Vec<f32>,
    /// Mean swell over the pot \[m\] (void volume over the area, followed).
    pub swell: f64,
    /// Dome height over the pot's mean: its highest cell \[m\].
    pub dome: f64,
    /// Follow time τ \[s\].
    tau: f64,
}

impl Level {
    /// A flat level for the pot of `outline`, water `depth` \[m\] deep.
    pub fn new(outline: &Outline, depth: f64) -> Self {
        let d = [outline.width as f64 / CELLS as f64, outline.length as f64 / CELLS as f64];
        let mut wet = outline.cells_inside(CELLS, CELLS);
        if !wet.iter().any(|&w| w) {
            wet[(CELLS / 2) * CELLS + CELLS / 2] = true;
        }
        let nearest = crate::calibrated::liquid::nearest(&wet, CELLS, CELLS);
        let sigma = SPREAD_DEPTHS * depth;
        let reach = ((3.0 * sigma / d[0].min(d[1])).ceil() as usize).clamp(1, CELLS);
        let kernel = (0..=reach)
            .map(|k| {
                let u = k as f64 * d[0].min(d[1]) / sigma;
                libm::exp(-0.5 * u * u)
            })
            .collect();
        let kernel: Vec<f64> = kernel;
        let reach = kernel.len() - 1;
        let range = |c: usize| c.saturating_sub(reach)..(c + reach + 1).min(CELLS);
        let mut norm = [vec![0.0; CELLS * CELLS], vec![0.0; CELLS * CELLS]];
        for iz in 0..CELLS {
            for ix in 0..CELLS {
                let c = iz * CELLS + ix;
                norm[0][c] = range(ix).filter(|&j| wet[iz * CELLS + j]).map(|j| kernel[ix.abs_diff(j)]).sum();
                norm[1][c] = range(iz).filter(|&j| wet[j * CELLS + ix]).map(|j| kernel[iz.abs_diff(j)]).sum();
            }
        }
        let span = (outline.width.max(outline.length)) as f64;
        Level {
            outline: *outline,
            depth,
            d,
            wet,
            nearest,
            kernel,
            norm,
            volume: vec![0.0; CELLS * CELLS],
            spread: vec![0.0; CELLS * CELLS],
            eta: vec![0.0; CELLS * CELLS],
            swell: 0.0,
            dome: 0.0,
            tau: span / libm::sqrt(G * depth),
        }
    }

    /// One step of `dt` \[s\] towards the level of `bubbles` (their volume)
    /// and the plume of `liquid` at `plume_speed` \[m/s\].
    pub fn step(&mut self, dt: f64, bubbles: &Bubbles, liquid: &LiquidGrid, plume_speed: f64) {
        let n = CELLS;
        self.volume.fill(0.0);
        for (i, (&x, &z)) in bubbles.x.iter().zip(&bubbles.z).enumerate() {
            let r = bubbles.radius[i] as f64;
            let ix = ((x as f64 / self.d[0]) as usize).min(n - 1);
            let iz = ((z as f64 / self.d[1]) as usize).min(n - 1);
            self.volume[iz * n + ix] += 4.0 / 3.0 * core::f64::consts::PI * r * r * r;
        }
        // Spread each cell's volume along x over the wet cells of its row,
        // then along z over the wet cells of its column, each pass's weights
        // normalised over those cells, so the total stays.
        let reach = self.kernel.len() - 1;
        let range = |c: usize| c.saturating_sub(reach)..(c + reach + 1).min(n);
        self.spread.fill(0.0);
        for iz in 0..n {
            for ix in 0..n {
                let c = iz * n + ix;
                let v = self.volume[c];
                if v == 0.0 {
                    continue;
                }
                let norm = self.norm[0][c];
                if norm <= 0.0 {
                    self.spread[self.nearest[c] as usize] += v;
                    continue;
                }
                for jx in range(ix) {
                    if self.wet[iz * n + jx] {
                        self.spread[iz * n + jx] += v * self.kernel[ix.abs_diff(jx)] / norm;
                    }
                }
            }
        }
        self.volume.fill(0.0);
        for iz in 0..n {
            for ix in 0..n {
                let c = iz * n + ix;
                let v = self.spread[c];
                if v == 0.0 {
                    continue;
                }
                // A wet cell: its column holds at least itself.
                let norm = self.norm[1][c];
                for jz in range(iz) {
                    if self.wet[jz * n + ix] {
                        self.volume[jz * n + ix] += v * self.kernel[iz.abs_diff(jz)] / norm;
                    }
                }
            }
        }
        std::mem::swap(&mut self.volume, &mut self.spread);
        // The plume's stagnation head, less its mean over the water.
        let area = self.d[0] * self.d[1];
        let (mut head_sum, mut wet_cells) = (0.0, 0usize);
        let mid = (0.5 * self.depth) as f32;
        for iz in 0..n {
            for ix in 0..n {
                let c = iz * n + ix;
                if !self.wet[c] {
                    continue;
                }
                let (x, z) = (((ix as f64 + 0.5) * self.d[0]) as f32, ((iz as f64 + 0.5) * self.d[1]) as f32);
                let w = (plume_speed * liquid.velocity_at(x, mid, z)[1] as f64).max(0.0);
                let head = w * w / (2.0 * G);
                // Reuse `volume` for the head of each cell.
                self.volume[c] = head;
                head_sum += head;
                wet_cells += 1;
            }
        }
        let mean_head = head_sum / wet_cells.max(1) as f64;
        let follow = 1.0 - libm::exp(-dt / self.tau);
        let (mut highest, mut sum) = (f64::NEG_INFINITY, 0.0);
        for c in 0..n * n {
            if !self.wet[c] {
                continue;
            }
            let target = self.spread[c] / area + self.volume[c] - mean_head;
            let e = self.eta[c] as f64 + (target - self.eta[c] as f64) * follow;
            self.eta[c] = e as f32;
            sum += e;
            highest = highest.max(e);
        }
        self.swell = sum / wet_cells.max(1) as f64;
        self.dome = if highest.is_finite() { highest - self.swell } else { 0.0 };
    }

    /// Adds the level to `heights`, a grid of `nx × nz` nodes over the
    /// container's rectangle (`iz * nx + ix`), at the nodes inside the wall.
    pub fn add_to(&self, heights: &mut [f32], nx: usize, nz: usize) {
        let n = CELLS;
        let (w, l) = (self.outline.width, self.outline.length);
        let (dx, dz) = (w / nx as f32, l / nz as f32);
        let (cx, cz) = (w / n as f32, l / n as f32);
        let cell = |v: f32, d: f32| {
            let u = (v / d - 0.5).clamp(0.0, (n - 1) as f32);
            let i = (u as usize).min(n - 2);
            (i, u - i as f32)
        };
        for iz in 0..nz {
            let z = (iz as f32 + 0.5) * dz;
            let (jz, fz) = cell(z, cz);
            for ix in 0..nx {
                let x = (ix as f32 + 0.5) * dx;
                if !self.outline.contains(x, z) {
                    continue;
                }
                let (jx, fx) = cell(x, cx);
                let e = |a: usize, b: usize| self.eta[self.nearest[b * n + a] as usize];
                let v = (1.0 - fz) * ((1.0 - fx) * e(jx, jz) + fx * e(jx + 1, jz))
                    + fz * ((1.0 - fx) * e(jx, jz + 1) + fx * e(jx + 1, jz + 1));
                heights[iz * nx + ix] += v;
            }
        }
    }

    /// The level above the still water \[m\] of each of the grid's cells
    /// (`iz * CELLS + ix`; 0 outside the wall).
    pub fn field(&self) -> &[f32] {
        &self.eta
    }
}
