//! Uniform-grid spatial hash rebuilt every step by counting sort (after
//! M. Müller's "ten minute physics" dense hashing).
//!
//! Space is cut into cubes of side `cell`; two points closer than
//! `layers × cell` lie within `layers` cubes of each other along each axis
//! (see [`crate::merge`] for how the cell is chosen from the radii).
//! Cube (i, j, k) goes to bucket `hash(i, j, k) mod table_len`, with
//! `table_len` = 2 × bubbles. Layout: the bubbles of bucket b are
//! `entries[start[b]..start[b + 1]]` (`start` has one guard slot at the end).
//! Because distinct cubes may share a bucket, a query accepts an entry only
//! if its own cube is the cube being visited, so every neighbour is found
//! exactly once.

/// The hash and its reusable buffers; no allocation once warmed up.
#[derive(Clone, Debug, Default)]
pub struct SpatialHash {
    cell: f32,
    inv_cell: f32,
    table_len: usize,
    /// Bucket start offsets into `entries`, plus a guard slot.
    start: Vec<u32>,
    /// Bubble indices sorted by bucket.
    entries: Vec<u32>,
    /// Cube of each bubble.
    cube: Vec<[i32; 3]>,
    /// Bucket of each bubble.
    bucket: Vec<u32>,
}

#[inline]
fn hash3(c: [i32; 3]) -> u32 {
    (c[0].wrapping_mul(92_837_111) ^ c[1].wrapping_mul(689_287_499) ^ c[2].wrapping_mul(283_923_481)) as u32
}

impl SpatialHash {
    /// Side of the cubes [m].
    pub fn cell(&self) -> f32 {
        self.cell
    }

    /// Cube of a point.
    #[inline]
    pub fn cube_of(&self, x: f32, y: f32, z: f32) -> [i32; 3] {
        [
            (x * self.inv_cell).floor() as i32,
            (y * self.inv_cell).floor() as i32,
            (z * self.inv_cell).floor() as i32,
        ]
    }

    #[inline]
    fn bucket_of(&self, c: [i32; 3]) -> usize {
        hash3(c) as usize & (self.table_len - 1)
    }

    /// Rebuilds the hash over the points (x[i], y[i], z[i]) with cubes of
    /// side `cell` [m].
    pub fn build(&mut self, x: &[f32], y: &[f32], z: &[f32], cell: f32) {
        let n = x.len();
        self.cell = cell;
        self.inv_cell = 1.0 / cell;
        self.table_len = (2 * n).next_power_of_two();
        self.start.clear();
        self.start.resize(self.table_len + 1, 0);
        self.cube.clear();
        self.bucket.clear();
        for i in 0..n {
            let c = self.cube_of(x[i], y[i], z[i]);
            let b = self.bucket_of(c);
            self.cube.push(c);
            self.bucket.push(b as u32);
            self.start[b] += 1;
        }
        // Exclusive prefix sum, then fill from the back so each bucket's
        // entries come out in increasing bubble index.
        let mut sum = 0u32;
        for s in self.start.iter_mut() {
            sum += *s;
            *s = sum;
        }
        self.entries.clear();
        self.entries.resize(n, 0);
        for i in (0..n).rev() {
            let b = self.bucket[i] as usize;
            self.start[b] -= 1;
            self.entries[self.start[b] as usize] = i as u32;
        }
    }

    /// Calls `f(j)` for every point j in the 27 cubes around point `i`'s
    /// cube (including i itself), each exactly once. Stops early and returns
    /// true as soon as `f` returns true.
    #[inline]
    pub fn any_near(&self, i: usize, f: impl FnMut(usize) -> bool) -> bool {
        self.any_within(i, 1, f)
    }

    /// As [`SpatialHash::any_near`], over the (2 layers + 1)³ cubes around
    /// point `i`'s cube: every point closer to i than `layers` × cell.
    #[inline]
    pub fn any_within(&self, i: usize, layers: i32, mut f: impl FnMut(usize) -> bool) -> bool {
        let c = self.cube[i];
        for dz in -layers..=layers {
            for dy in -layers..=layers {
                for dx in -layers..=layers {
                    let nc = [c[0] + dx, c[1] + dy, c[2] + dz];
                    let b = self.bucket_of(nc);
                    let (s, e) = (self.start[b] as usize, self.start[b + 1] as usize);
                    for &j in &self.entries[s..e] {
                        let j = j as usize;
                        if self.cube[j] == nc && f(j) {
                            return true;
                        }
                    }
                }
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Pcg32;

    #[test]
    fn every_near_point_is_visited_once() {
        let mut rng = Pcg32::new(9, 0);
        let n = 500;
        let (x, y, z): (Vec<f32>, Vec<f32>, Vec<f32>) = (
            (0..n).map(|_| rng.range_f32(0.0, 0.1)).collect(),
            (0..n).map(|_| rng.range_f32(0.0, 0.1)).collect(),
            (0..n).map(|_| rng.range_f32(0.0, 0.1)).collect(),
        );
        let mut h = SpatialHash::default();
        let cell = 0.01;
        h.build(&x, &y, &z, cell);
        for i in 0..n {
            let mut seen = vec![0u32; n];
            h.any_near(i, |j| {
                seen[j] += 1;
                false
            });
            for j in 0..n {
                let d2 = (x[i] - x[j]).powi(2) + (y[i] - y[j]).powi(2) + (z[i] - z[j]).powi(2);
                if d2 <= cell * cell {
                    assert_eq!(seen[j], 1, "point {j} near {i} seen {} times", seen[j]);
                }
                assert!(seen[j] <= 1);
            }
        }
    }
}
