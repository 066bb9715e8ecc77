//! Bubble merging, paper §3.2.2.
//!
//! Two bubbles touch when |p₁ − p₂| ≤ r₁ + r₂. Touching pairs are found with
//! the [`SpatialHash`] (or, as the naive reference, by testing all pairs);
//! chains of touching bubbles (A–B, B–C) form one group through union-find
//! and merge in the same step. Each group is folded pairwise in increasing
//! `id` order into its smallest-id member, so the result depends neither on
//! storage order nor on the thread count. Per fold of bubble B into A:
//!
//! - s = s_A + s_B (vapour is conserved to the quantum);
//! - p = (s_A p_A + s_B p_B)/s (PAPER: §3.2.2);
//! - v = (s_A v_A + s_B v_B)/s + k_merge ((s_B p_A + s_A p_B)/s − p): the
//!   momentum-weighted velocity plus a kick towards the smaller bubble.
//!   DEVIATION: the paper adds positions to velocities; this is the
//!   dimensionally sound reading of its text, see docs/model.md#merge-velocity;
//! - temperature size-weighted, age the older, free if either part was free.

use crate::bubbles::{Bubbles, Motion, BUBBLES_PER_TASK};
use crate::hash::SpatialHash;
use crate::maths::{self, max};
use crate::simd::{F32x4, I32x4, IOTA};
use crate::view::{ATTACHED, FREE};

/// How touching pairs are found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum MergeMethod {
    /// Uniform-grid spatial hash: O(n) (the default).
    #[default]
    Hash,
    /// Every pair: O(n²), the naive reference.
    AllPairs,
}

/// Bubbles up to this multiple of the mean radius are "small" and set the
/// hash's cube size; the few larger ones search more cubes instead.
const SMALL_RADIUS_FACTOR: f32 = 1.5;

/// What the hash needs to know of the bubbles: r_cut, the radius that
/// separates small from large bubbles (the largest radius not above
/// [`SMALL_RADIUS_FACTOR`] × the mean, 0 when empty), the largest radius
/// r_max \[m\] and the extent of the centres (largest x, y, z \[m\]).
struct Extents {
    r_cut: f32,
    r_max: f32,
    extent: [f32; 3],
}

/// One chunk's share of [`Extents`]: the sum of its radii, the largest
/// radius, and the largest x, y, z, then the largest radius not above the
/// limit.
#[derive(Clone, Copy, Debug, Default)]
struct ExtentPart {
    sum: f64,
    r_max: f32,
    extent: [f32; 3],
    r_cut: f32,
}

/// Bubbles per chunk of [`Extents::of`]: fixed, so the mean's rounding does
/// not depend on the thread count.
const EXTENT_CHUNK: usize = 16_384;

impl Extents {
    /// Two parallel passes over fixed chunks: sums and maxima together,
    /// then r_cut; the chunks' sums are added in chunk order.
    fn of(b: &Bubbles, parts: &mut Vec<ExtentPart>) -> Extents {
        if b.is_empty() {
            return Extents { r_cut: 0.0, r_max: 0.0, extent: [0.0; 3] };
        }
        let n = b.len();
        parts.clear();
        parts.resize(n.div_ceil(EXTENT_CHUNK), ExtentPart::default());
        crate::par::for_chunks_mut(parts, 1, |c, part| {
            let p = &mut part[0];
            let r = c * EXTENT_CHUNK..((c + 1) * EXTENT_CHUNK).min(n);
            for (((&x, &y), &z), &r) in
                b.x[r.clone()].iter().zip(&b.y[r.clone()]).zip(&b.z[r.clone()]).zip(&b.radius[r])
            {
                p.sum += r as f64;
                p.r_max = max(p.r_max, r);
                p.extent = [max(p.extent[0], x), max(p.extent[1], y), max(p.extent[2], z)];
            }
        });
        let (mut sum, mut r_max, mut extent) = (0.0f64, 0.0f32, [0.0f32; 3]);
        for p in parts.iter() {
            sum += p.sum;
            r_max = max(r_max, p.r_max);
            extent = [0, 1, 2].map(|a| max(extent[a], p.extent[a]));
        }
        let limit = SMALL_RADIUS_FACTOR * (sum / n as f64) as f32;
        crate::par::for_chunks_mut(parts, 1, |c, part| {
            let r = c * EXTENT_CHUNK..((c + 1) * EXTENT_CHUNK).min(n);
            part[0].r_cut = b.radius[r].iter().copied().filter(|&r| r <= limit).fold(0.0, max);
        });
        let r_cut = parts.iter().fold(0.0, |m, p| max(m, p.r_cut));
        Extents { r_cut, r_max, extent }
    }
}

/// Calls `f(t)` for every slot t that touches slot s and whose pair slot s
/// owns, until `f` returns true (then returns true). Each pair has exactly
/// one owner: a small bubble (r ≤ r_cut) owns its pairs with small bubbles
/// of later slots, found in the 8 nearest cubes (cube side over 4 r_cut, so
/// r_i + r_j is under half a cube); a large bubble owns its pairs with every
/// small bubble and with large bubbles of later slots, found in as many
/// layers of cubes as its radius needs.
#[inline]
fn owned_pairs(
    hash: &SpatialHash,
    r_cut: f32,
    r_max: f32,
    s: usize,
    mut f: impl FnMut(usize) -> bool,
) -> bool {
    let (p, r) = hash.slot(s);
    let touches = |t: usize| {
        let (q, rt) = hash.slot(t);
        let (dx, dy, dz) = (p[0] - q[0], p[1] - q[1], p[2] - q[2]);
        let rr = r + rt;
        // The same arithmetic as `touching`, so both methods agree bit for bit.
        dx * dx + dy * dy + dz * dz <= rr * rr
    };
    if r <= r_cut {
        hash.any_near(s, |t| t > s && hash.slot(t).1 <= r_cut && touches(t) && f(t))
    } else {
        // A large bubble's partners lie within r + r_max of it.
        let layers = ((r + r_max) / hash.cell()) as usize + 1;
        hash.any_within(s, layers, |t| t != s && (hash.slot(t).1 <= r_cut || t > s) && touches(t) && f(t))
    }
}

/// Whether small slot s owns a touching pair: [`owned_pairs`]'s small case,
/// four candidates per vector and no branch on their tests (most fail them
/// unpredictably). Each lane is the scalar test exactly.
#[inline]
fn owns_small_pair(hash: &SpatialHash, r_cut: f32, s: usize) -> bool {
    let probe = Probe::new(hash, r_cut, s);
    let mut hit = I32x4::splat(0);
    // Only the runs that may hold later slots (half the 2 × 2 × 2 cubes on
    // average, [`SpatialHash::near_runs_after`]); one vector per run
    // whatever its length (most runs hold a slot or two), then one per
    // further four slots.
    let (runs, count) = hash.near_runs_after(s);
    for &(a, b) in &runs[..count] {
        let (end, mut t) = (I32x4::splat(b as i32), a as usize);
        loop {
            let (idx, rt, touch) = probe.touching(hash, t);
            let owned = idx.gt(probe.me).and(end.gt(idx)).and(rt.le(probe.cut));
            hit = hit.or(owned.and(touch));
            t += 4;
            if t >= b as usize {
                break;
            }
        }
    }
    hit.any()
}

/// Whether large slot s owns a touching pair: [`owned_pairs`]'s large case
/// in vectors of four candidates, as [`owns_small_pair`].
#[inline]
fn owns_large_pair(hash: &SpatialHash, r_cut: f32, r_max: f32, s: usize) -> bool {
    let probe = Probe::new(hash, r_cut, s);
    let layers = ((hash.slot(s).1 + r_max) / hash.cell()) as usize + 1;
    let mut hit = I32x4::splat(0);
    hash.runs_within(s, layers, |a, b| {
        let end = I32x4::splat(b as i32);
        let mut t = a as usize;
        while t < b as usize {
            let (idx, rt, touch) = probe.touching(hash, t);
            let other = idx.gt(probe.me).or(probe.me.gt(idx));
            let owned = other.and(end.gt(idx)).and(rt.le(probe.cut).or(idx.gt(probe.me)));
            hit = hit.or(owned.and(touch));
            t += 4;
        }
    });
    hit.any()
}

/// Slot s's position, radius and index in every lane, for testing
/// candidates four at a time.
struct Probe {
    p: [F32x4; 3],
    r: F32x4,
    cut: F32x4,
    me: I32x4,
}

impl Probe {
    #[inline(always)]
    fn new(hash: &SpatialHash, r_cut: f32, s: usize) -> Probe {
        let (p, r) = hash.slot(s);
        Probe {
            p: p.map(F32x4::splat),
            r: F32x4::splat(r),
            cut: F32x4::splat(r_cut),
            me: I32x4::splat(s as i32),
        }
    }

    /// Slots t..t + 4 (the hash's guard slots make the load safe at the
    /// end): their indices, radii and whether each touches s, with the
    /// arithmetic of [`touching`].
    #[inline(always)]
    fn touching(&self, hash: &SpatialHash, t: usize) -> (I32x4, F32x4, I32x4) {
        let [xs, ys, zs, rs] = hash.columns();
        let (x, y, z, rt) =
            (F32x4::load(&xs[t..]), F32x4::load(&ys[t..]), F32x4::load(&zs[t..]), F32x4::load(&rs[t..]));
        let idx = I32x4::splat(t as i32).add(I32x4::from_array(IOTA));
        let (dx, dy, dz) = (self.p[0].sub(x), self.p[1].sub(y), self.p[2].sub(z));
        let rr = self.r.add(rt);
        let d2 = dx.mul(dx).add(dy.mul(dy)).add(dz.mul(dz));
        (idx, rt, d2.le(rr.mul(rr)))
    }
}

/// Cube side as a multiple of r_cut: a little over 4, so that two small
/// bubbles that touch are always within half a cube of each other.
const CELL_PER_R_CUT: f32 = 4.1;

/// Smallest hash cube \[m\], so that a scene of tiny bubbles cannot ask for
/// billions of cubes per metre.
const MIN_CELL: f32 = 1e-5;

/// Merging state and reusable buffers.
#[derive(Clone, Debug, Default)]
pub struct Merger {
    hash: SpatialHash,
    /// 1 where a bubble touches some bubble of higher index.
    flags: Vec<u8>,
    /// Touching pairs (i, j), i < j, sorted.
    pairs: Vec<(u32, u32)>,
    /// Union-find parents, valid for indices in `pairs` only.
    parent: Vec<u32>,
    /// (root id, id, index) of every bubble in some pair.
    members: Vec<(u32, u32, u32)>,
    /// Scratch columns for [`Merger::sort_storage`].
    scratch: Scratch,
    /// Per-chunk shares of [`Extents::of`].
    extent_parts: Vec<ExtentPart>,
}

/// One spare column per element type, swapped with the bubble columns as
/// they are reordered (so no step allocates once they have grown).
#[derive(Clone, Debug, Default)]
struct Scratch {
    f: Vec<f32>,
    u: Vec<u32>,
    b: Vec<u8>,
}

/// Reorders `v` into `order` (`v'[k] = v[order[k]]`), through `scratch`, in
/// parallel chunks.
fn gather<T: Copy + Default + Send + Sync>(v: &mut Vec<T>, order: &[u32], scratch: &mut Vec<T>) {
    // Overwritten in full: truncate, so that only growth is written twice.
    scratch.truncate(order.len());
    scratch.resize(order.len(), T::default());
    let src = &v[..];
    crate::par::gather(scratch, order, |i| src[i]);
    std::mem::swap(v, scratch);
}

/// Whether bubbles i and j touch: |p_i − p_j| ≤ r_i + r_j.
#[inline]
pub fn touching(b: &Bubbles, i: usize, j: usize) -> bool {
    let dx = b.x[i] - b.x[j];
    let dy = b.y[i] - b.y[j];
    let dz = b.z[i] - b.z[j];
    let rr = b.radius[i] + b.radius[j];
    dx * dx + dy * dy + dz * dz <= rr * rr
}

impl Merger {
    /// Builds the spatial hash over `b` with cubes over 4 r_cut (see
    /// [`Extents`]); returns r_cut and r_max.
    fn build_hash(&mut self, b: &Bubbles) -> (f32, f32) {
        let e = Extents::of(b, &mut self.extent_parts);
        // Small pairs touch within r_i + r_j ≤ 2 r_cut, under half a cube
        // (with a margin for rounding at the half-cube test).
        let cell = (CELL_PER_R_CUT * e.r_cut).max(MIN_CELL);
        let extent = e.extent.map(|v| v.max(MIN_CELL));
        self.hash.build(&b.x, &b.y, &b.z, &b.radius, extent, cell);
        (e.r_cut, e.r_max)
    }

    /// Reorders the bubble storage into the spatial hash's slot order (by
    /// cube, x fastest, then in storage order), so that the next steps'
    /// index builds and neighbour searches read memory nearly in order
    /// instead of at random: bubbles move a fraction of a cube per step,
    /// and the order stays close to sorted for many steps. Results do not
    /// depend on the storage order except through the order of pops (and so
    /// of new waves) and of float sums over bubbles; the reorder itself is
    /// deterministic. Every bubble must be alive (`kill` all 0).
    pub fn sort_storage(&mut self, b: &mut Bubbles) {
        debug_assert!(b.kill.iter().all(|&k| k == 0), "sort_storage between compactions only");
        if b.len() < 2 {
            return;
        }
        self.build_hash(b);
        let order = self.hash.order();
        let sc = &mut self.scratch;
        for col in [&mut b.x, &mut b.y, &mut b.z, &mut b.vx, &mut b.vy, &mut b.vz] {
            gather(col, order, &mut sc.f);
        }
        for col in [&mut b.radius, &mut b.cbrt_size, &mut b.temp, &mut b.age] {
            gather(col, order, &mut sc.f);
        }
        gather(&mut b.size, order, &mut sc.u);
        gather(&mut b.id, order, &mut sc.u);
        gather(&mut b.phase, order, &mut sc.b);
    }

    /// Finds all touching pairs (i < j), sorted, with `method`.
    pub fn find_pairs(&mut self, b: &Bubbles, method: MergeMethod) -> &[(u32, u32)] {
        self.pairs.clear();
        let n = b.len();
        match method {
            MergeMethod::AllPairs => {
                for i in 0..n {
                    for j in i + 1..n {
                        if touching(b, i, j) {
                            self.pairs.push((i as u32, j as u32));
                        }
                    }
                }
            }
            MergeMethod::Hash => {
                let (r_cut, r_max) = self.build_hash(b);
                // Overwritten in full by pass 1.
                self.flags.truncate(n);
                self.flags.resize(n, 0);
                let hash = &self.hash;
                // Pass 1 (parallel, in slot order): which slots own a pair.
                crate::par::for_chunks_mut(&mut self.flags, BUBBLES_PER_TASK, |c, flags| {
                    let base = c * BUBBLES_PER_TASK;
                    for (k, f) in flags.iter_mut().enumerate() {
                        let s = base + k;
                        *f = if hash.slot(s).1 <= r_cut {
                            owns_small_pair(hash, r_cut, s)
                        } else {
                            owns_large_pair(hash, r_cut, r_max, s)
                        } as u8;
                    }
                });
                // Pass 2 (serial, few slots): list their pairs, skipping
                // eight unflagged slots at a time.
                let pairs = &mut self.pairs;
                for (w, word) in self.flags.chunks(8).enumerate() {
                    if word.iter().all(|&f| f == 0) {
                        continue;
                    }
                    for (k, _) in word.iter().enumerate().filter(|(_, &f)| f != 0) {
                        let s = 8 * w + k;
                        let i = hash.point(s);
                        owned_pairs(hash, r_cut, r_max, s, |t| {
                            let j = hash.point(t);
                            pairs.push((i.min(j) as u32, i.max(j) as u32));
                            false
                        });
                    }
                }
                self.pairs.sort_unstable();
            }
        }
        &self.pairs
    }

    /// Merges every group of touching bubbles (found with `method`) into its
    /// smallest-id member and marks the others in `b.kill`. Returns the
    /// number of bubbles absorbed (each one merge event).
    pub fn merge(&mut self, b: &mut Bubbles, m: &Motion, k_merge: f32, method: MergeMethod) -> usize {
        self.find_pairs(b, method);
        if self.pairs.is_empty() {
            return 0;
        }
        if self.parent.len() < b.len() {
            self.parent.resize(b.len(), 0);
        }
        for &(i, j) in &self.pairs {
            self.parent[i as usize] = i;
            self.parent[j as usize] = j;
        }
        for k in 0..self.pairs.len() {
            let (i, j) = self.pairs[k];
            let (ri, rj) = (self.find(i), self.find(j));
            if ri != rj {
                // Union by smallest id, so the root is the group's first id.
                if b.id[ri as usize] < b.id[rj as usize] {
                    self.parent[rj as usize] = ri;
                } else {
                    self.parent[ri as usize] = rj;
                }
            }
        }
        self.members.clear();
        for k in 0..self.pairs.len() {
            for e in [self.pairs[k].0, self.pairs[k].1] {
                if b.kill[e as usize] == 0 {
                    b.kill[e as usize] = 2; // "listed", reset below
                    let root = self.find(e);
                    self.members.push((b.id[root as usize], b.id[e as usize], e));
                }
            }
        }
        self.members.sort_unstable();
        let mut absorbed = 0;
        let mut g = 0;
        while g < self.members.len() {
            let root = self.members[g].2 as usize;
            b.kill[root] = 0;
            let mut k = g + 1;
            while k < self.members.len() && self.members[k].0 == self.members[g].0 {
                let other = self.members[k].2 as usize;
                fold(b, root, other, k_merge);
                b.kill[other] = 1;
                absorbed += 1;
                k += 1;
            }
            b.cbrt_size[root] = maths::cbrt(b.size[root] as f32);
            b.radius[root] = m.radius(b.y[root], b.cbrt_size[root]);
            g = k;
        }
        absorbed
    }

    fn find(&mut self, mut i: u32) -> u32 {
        while self.parent[i as usize] != i {
            let p = self.parent[i as usize];
            self.parent[i as usize] = self.parent[p as usize];
            i = p;
        }
        i
    }
}

/// Folds bubble `o` into bubble `a` (paper §3.2.2 with the velocity reading
/// of docs/model.md#merge-velocity).
fn fold(b: &mut Bubbles, a: usize, o: usize, k_merge: f32) {
    let (sa, so) = (b.size[a] as f32, b.size[o] as f32);
    let s = sa + so;
    let inv = 1.0 / s;
    let pa = [b.x[a], b.y[a], b.z[a]];
    let po = [b.x[o], b.y[o], b.z[o]];
    let va = [b.vx[a], b.vy[a], b.vz[a]];
    let vo = [b.vx[o], b.vy[o], b.vz[o]];
    let mut p = [0.0f32; 3];
    let mut v = [0.0f32; 3];
    for k in 0..3 {
        // PAPER: §3.2.2, p(B_m) = (p1 s1 + p2 s2)/(s1 + s2).
        p[k] = (pa[k] * sa + po[k] * so) * inv;
        // The point weighted towards the smaller bubble, minus p: the kick.
        let toward_smaller = (pa[k] * so + po[k] * sa) * inv;
        v[k] = (va[k] * sa + vo[k] * so) * inv + k_merge * (toward_smaller - p[k]);
    }
    let phase = if b.phase[a] == FREE || b.phase[o] == FREE { FREE } else { ATTACHED };
    match (b.phase[a], b.phase[o]) {
        (ATTACHED, ATTACHED) => {
            p[1] = 0.0;
            v[1] = 0.0;
        }
        // DEVIATION: a free bubble that sweeps up an attached one keeps its
        // own height and vertical velocity, because attached bubbles sit in
        // the floor's boundary layer and carry no vertical momentum; with
        // the size-weighted rule a departing bubble is dragged back to the
        // floor by every bubble of the carpet it touches and never leaves.
        // See docs/model.md#sweeping-up.
        (FREE, ATTACHED) => {
            p[1] = pa[1];
            v[1] = va[1];
        }
        (ATTACHED, FREE) => {
            p[1] = po[1];
            v[1] = vo[1];
        }
        _ => {}
    }
    b.x[a] = p[0];
    b.y[a] = p[1];
    b.z[a] = p[2];
    b.vx[a] = v[0];
    b.vy[a] = v[1];
    b.vz[a] = v[2];
    b.temp[a] = (b.temp[a] * sa + b.temp[o] * so) * inv;
    b.age[a] = b.age[a].max(b.age[o]);
    b.phase[a] = phase;
    // PAPER: §3.2.2, s(B_m) = s1 + s2.
    b.size[a] += b.size[o];
}
