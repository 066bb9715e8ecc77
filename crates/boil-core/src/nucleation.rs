//! Where a generated quantum of vapour goes (paper §3.2.1, with one
//! deviation).
//!
//! The paper spawns a new size-1 bubble at a random point of every cell that
//! reaches t_boil. When that point lies under a bubble already attached
//! there, the new bubble would touch it and merge in the next step anyway;
//! here the quantum feeds the attached bubble at once (as vapour feeds a
//! bubble growing at its nucleation site). DEVIATION: see
//! docs/model.md#nucleation-sites. Besides saving a particle, this keeps a
//! pot at the bubble cap from deadlocking: with the cap full of small,
//! separate attached bubbles, new quanta still reach them, they grow, detach
//! and pop, and the cap frees up again.
//!
//! The attached bubbles are indexed by floor cell with a counting sort
//! (layout: the bubbles of cell c are `entries[start[c]..start[c + 1]]`).

use crate::bubbles::Bubbles;
use crate::view::ATTACHED;

/// The attached bubbles, indexed by the floor cell under their centre.
#[derive(Clone, Debug, Default)]
pub struct FloorIndex {
    nx: usize,
    nz: usize,
    dx: f32,
    dz: f32,
    start: Vec<u32>,
    entries: Vec<u32>,
    cell: Vec<u32>,
}

impl FloorIndex {
    /// Rebuilds the index over the attached bubbles of `b` on a floor of
    /// `nx × nz` cells of `dx × dz` [m].
    pub fn build(&mut self, b: &Bubbles, nx: usize, nz: usize, dx: f32, dz: f32) {
        (self.nx, self.nz, self.dx, self.dz) = (nx, nz, dx, dz);
        self.start.clear();
        self.start.resize(nx * nz + 1, 0);
        self.cell.clear();
        for i in 0..b.len() {
            let c = if b.phase[i] == ATTACHED { self.cell_of(b.x[i], b.z[i]) as u32 } else { u32::MAX };
            self.cell.push(c);
            if c != u32::MAX {
                self.start[c as usize] += 1;
            }
        }
        let mut sum = 0;
        for s in self.start.iter_mut() {
            sum += *s;
            *s = sum;
        }
        self.entries.clear();
        self.entries.resize(sum as usize, 0);
        for i in (0..b.len()).rev() {
            let c = self.cell[i];
            if c != u32::MAX {
                self.start[c as usize] -= 1;
                self.entries[self.start[c as usize] as usize] = i as u32;
            }
        }
    }

    fn cell_of(&self, x: f32, z: f32) -> usize {
        let ix = ((x / self.dx) as usize).min(self.nx - 1);
        let iz = ((z / self.dz) as usize).min(self.nz - 1);
        iz * self.nx + ix
    }

    /// The attached bubble (smallest id) whose footprint covers (x, z), if
    /// any. Bubbles are searched in the 5 × 5 cells around the point, so a
    /// bubble is found if its radius is below two cell widths.
    pub fn covering(&self, b: &Bubbles, x: f32, z: f32) -> Option<usize> {
        let c = self.cell_of(x, z);
        let (cx, cz) = ((c % self.nx) as isize, (c / self.nx) as isize);
        let mut best: Option<usize> = None;
        for jz in (cz - 2).max(0)..=(cz + 2).min(self.nz as isize - 1) {
            for jx in (cx - 2).max(0)..=(cx + 2).min(self.nx as isize - 1) {
                let cell = jz as usize * self.nx + jx as usize;
                for &i in &self.entries[self.start[cell] as usize..self.start[cell + 1] as usize] {
                    let i = i as usize;
                    let (ddx, ddz) = (b.x[i] - x, b.z[i] - z);
                    let r = b.radius[i];
                    if ddx * ddx + ddz * ddz < r * r && best.is_none_or(|k| b.id[i] < b.id[k]) {
                        best = Some(i);
                    }
                }
            }
        }
        best
    }
}
