//! Ring-wave particles (paper §4.1).
//!
//! A popping bubble of size s \[quanta\] launches a wave centred on its
//! (x, z) \[m\]. At age τ \[s\] (born at τ₀ > 0 so that ∛(s/τ) is finite) it is
//! a ring of radius `R = c_w τ` \[m\], height `h = k_h ∛(s/τ)` \[m\] and
//! half-width `w = k_w ∛(s/τ)` \[m\]. At distance d \[m\] from its centre it
//! displaces the surface by `h sin(π (d − R) / w)` for `|d − R| < w` and
//! nothing elsewhere: a trough inside the ring radius, a crest outside.
//! Walls reflect it by the method of images ([`crate::reflect`]).
//!
//! Storage is struct-of-arrays ([`Waves`]); retirement compacts in place,
//! keeping the survivors' order, without allocating.

use crate::maths::{cbrt, sin_pi_coefficients, sin_pi_scaled};
use crate::par;
use crate::reflect::{image_coord, max_image_distance};
use crate::scene::{Container, Waves as WaveParams};
use crate::simd::{F32x4, I32x4, IOTA};
use crate::surface::{band_rows, node_coord, node_range, Grid, RANGE_PAD};

/// How ring waves are summed onto the surface grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum WaveMethod {
    /// Only the nodes inside each ring's annulus, row by row (fast).
    #[default]
    Annulus,
    /// Every node for every wave and image (the naive reference).
    EveryNode,
}

/// Live wave particles, struct of arrays: wave `k` is index `k` of every
/// column. `height`, `width` and `radius` are derived from `size` and `tau`
/// and kept up to date by [`Waves::spawn`] and [`Waves::advance`].
#[derive(Clone, Debug, Default)]
pub struct Waves {
    /// Centre x \[m\].
    pub x: Vec<f32>,
    /// Centre z \[m\].
    pub z: Vec<f32>,
    /// Size \[quanta\].
    pub size: Vec<u32>,
    /// Age τ \[s\].
    pub tau: Vec<f32>,
    /// Height h \[m\].
    pub height: Vec<f32>,
    /// Half-width w \[m\].
    pub width: Vec<f32>,
    /// Ring radius R \[m\].
    pub radius: Vec<f32>,
}

/// Height h \[m\], half-width w \[m\] and ring radius R \[m\] of a wave of `size`
/// quanta at age `tau` \[s\].
///
/// PAPER: §4.1 "Height and width ... are proportional to ∛(size/time)";
/// the radius "is a function of time", here the constant-speed ring
/// R = c_w τ.
#[inline]
pub fn shape(size: u32, tau: f32, p: &WaveParams) -> (f32, f32, f32) {
    let q = cbrt(size as f32 / tau);
    (p.k_h * q, p.k_w * q, p.c_w * tau)
}

impl Waves {
    /// Number of live waves.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether no wave is alive.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Launches a wave of `size` quanta at (x, z) \[m\], age τ₀. Caps are the
    /// caller's business: this always pushes.
    pub fn spawn(&mut self, x: f32, z: f32, size: u32, p: &WaveParams) {
        let tau = p.tau_0;
        let (h, w, r) = shape(size, tau, p);
        self.x.push(x);
        self.z.push(z);
        self.size.push(size);
        self.tau.push(tau);
        self.height.push(h);
        self.width.push(w);
        self.radius.push(r);
    }

    /// Ages every wave by `dt` \[s\], updates its height, width and radius, and
    /// retires those that have faded (`h < h_min`) or whose ring has left
    /// the container together with all its images of order
    /// `p.reflection_order` (`R − w` beyond the farthest image-to-container
    /// distance). Compacts in place, keeping the survivors' order; returns
    /// how many retired.
    pub fn advance(&mut self, dt: f32, p: &WaveParams, c: &Container) -> usize {
        let n = self.len();
        let mut kept = 0;
        for k in 0..n {
            let tau = self.tau[k] + dt;
            let (h, w, r) = shape(self.size[k], tau, p);
            let (x, z) = (self.x[k], self.z[k]);
            let departed = r - w > max_image_distance(x, z, c, p.reflection_order);
            if h < p.h_min || departed {
                continue;
            }
            self.x[kept] = x;
            self.z[kept] = z;
            self.size[kept] = self.size[k];
            self.tau[kept] = tau;
            self.height[kept] = h;
            self.width[kept] = w;
            self.radius[kept] = r;
            kept += 1;
        }
        let columns =
            [&mut self.x, &mut self.z, &mut self.tau, &mut self.height, &mut self.width, &mut self.radius];
        for col in columns {
            col.truncate(kept);
        }
        self.size.truncate(kept);
        n - kept
    }

    /// The read-only view.
    pub fn view(&self) -> crate::WavesView<'_> {
        crate::WavesView {
            x: &self.x,
            z: &self.z,
            size: &self.size,
            tau: &self.tau,
            height: &self.height,
            width: &self.width,
            radius: &self.radius,
        }
    }
}

/// One wave, ready to evaluate: half-width w \[m\], 1/w \[m⁻¹\], ring radius
/// R \[m\] and the sine coefficients for its height h \[m\]
/// ([`sin_pi_coefficients`]).
#[derive(Clone, Copy, Debug)]
struct Ring {
    w: f32,
    inv_w: f32,
    r: f32,
    p: [f32; 5],
}

/// `o` plus the ring's displacement at a node `ddx` \[m\] along x from the
/// (image) centre, given the squared z offset `ddz2` \[m²\]: the one per-node
/// formula of both methods, so they agree bit for bit. With
/// `u = (d − R) / w`, a node is on the ring when `u² < 1`; a node off it is
/// left as it was.
///
/// PAPER: §4.1 EW_k = h sin(π (r − h − d_c) / w).
/// DEVIATION: h sin(π (d − R) / w) on |d − R| < w only, because the printed
/// argument subtracts a height from a radius and its sign puts the crest
/// inside; one trough inside R and one crest outside is the ring the text
/// and figures show, and the paper evaluates "only the waves that affect
/// the grid"; see docs/model.md#ring-profile.
#[inline(always)]
fn ring_add(o: f32, ddx: f32, ddz2: f32, ring: &Ring) -> f32 {
    let d = (ddx * ddx + ddz2).sqrt();
    let u = (d - ring.r) * ring.inv_w;
    let u2 = u * u;
    if u2 < 1.0 {
        o + sin_pi_scaled(u, u2, &ring.p)
    } else {
        o
    }
}

/// Adds every wave's ring profile, with wall images up to `order`, to `out`
/// (a `grid`-shaped field \[m\], see [`crate::surface`] for the layout).
///
/// Images are those of [`crate::reflect::images`]; every node sums its
/// terms in wave order, then image order, with either `method`, on any
/// thread count, so the two methods give the same bits, provided no entry
/// of `out` is −0.0 (the fast path adds +0.0 to some nodes off the rings,
/// which is the identity for every other value; a field that starts at
/// +0.0 and only ever has terms added never holds −0.0). The grid is split
/// into bands of rows, each evaluated (in parallel) over all waves.
///
/// PAPER: §4.1 Effect_waves = Σ_k EW_k, with the reflection "as if there are
/// grid cells outside the container".
/// DEVIATION: images up to any `order`, because order 1 (the paper's ghost
/// cells) lets a ring vanish at a second wall; see
/// docs/model.md#reflection-order.
pub fn accumulate(w: &Waves, c: &Container, order: u32, grid: &Grid, method: WaveMethod, out: &mut [f32]) {
    assert_eq!(out.len(), grid.len(), "surface field size");
    if w.is_empty() || grid.is_empty() {
        return;
    }
    let rows = band_rows(grid.nz);
    par::for_chunks_mut(out, rows * grid.nx, |band, chunk| {
        let iz0 = band * rows;
        match method {
            WaveMethod::Annulus => annulus_band(w, c, order, grid, iz0, chunk),
            WaveMethod::EveryNode => every_node_band(w, c, order, grid, iz0, chunk),
        }
    });
}

/// The reference: rows `iz0..` of `band`, every node, every wave and image.
fn every_node_band(w: &Waves, c: &Container, order: u32, grid: &Grid, iz0: usize, band: &mut [f32]) {
    let n = order as i32;
    for k in 0..w.len() {
        let ring = ring_of(w, k);
        for j in -n..=n {
            let cz = image_coord(w.z[k], c.length, j);
            for i in -n..=n {
                let cx = image_coord(w.x[k], c.width, i);
                for (r, row) in band.chunks_exact_mut(grid.nx).enumerate() {
                    let ddz = node_coord(iz0 + r, grid.dz) - cz;
                    let ddz2 = ddz * ddz;
                    for (ix, o) in row.iter_mut().enumerate() {
                        *o = ring_add(*o, node_coord(ix, grid.dx) - cx, ddz2, &ring);
                    }
                }
            }
        }
    }
}

#[inline]
fn ring_of(w: &Waves, k: usize) -> Ring {
    let wd = w.width[k];
    Ring { w: wd, inv_w: 1.0 / wd, r: w.radius[k], p: sin_pi_coefficients(w.height[k]) }
}

/// Nodes per block: one vector of [`F32x4`].
const L: usize = 4;

/// A ring's constants in every lane.
#[derive(Clone, Copy)]
struct RingLanes {
    r: F32x4,
    inv_w: F32x4,
    p: [F32x4; 5],
}

impl RingLanes {
    #[inline(always)]
    fn of(ring: &Ring) -> RingLanes {
        RingLanes { r: F32x4::splat(ring.r), inv_w: F32x4::splat(ring.inv_w), p: ring.p.map(F32x4::splat) }
    }
}

/// The fast path: rows `iz0..` of `band`; per wave, per image whose
/// padded disk reaches the grid, only the rows that the annulus
/// `[R − w, R + w]` (padded by [`RANGE_PAD`]) reaches within the grid's x
/// range, less the rows its hole covers from end to end, and in each row
/// only the outer chord minus the inner chord (only the chord on the
/// grid's side for an image beyond a wall). Every node that the per-node
/// test can accept is visited exactly once; the others visited are left
/// unchanged by it.
///
/// Loops run wave, image row `j`, image column `i`, grid row, so every node
/// sums its terms in wave order, then image order. The chords of four grid
/// rows are found at once ([`chords_x4`]); each row then gets one block for
/// its left chord and one for its right, whatever their lengths (a ring is
/// typically a few nodes thick), and a further block per [`L`] nodes of a
/// longer chord. Written once against [`F32x4`] (SSE2 natively, SIMD128 in
/// wasm), so every build runs the same vector code and gives the same bits,
/// every lane being [`ring_add`]. (An AVX2 build of the same code measured
/// no faster on the development machine, so there is none.)
fn annulus_band(w: &Waves, c: &Container, order: u32, grid: &Grid, iz0: usize, band: &mut [f32]) {
    let n = order as i32;
    let nx = grid.nx;
    let iz1 = iz0 + band.len() / nx;
    let inv_dz = 1.0 / grid.dz;
    // The band's extent along z and the grid's along x [m]: no node of
    // them lies outside.
    let (z_lo, z_hi) = (iz0 as f32 * grid.dz, iz1 as f32 * grid.dz);
    let x_hi = nx as f32 * grid.dx;
    // Bound on |cx| + |cz| of every image centre, for the padding.
    let span = (n + 1) as f32 * (c.width.abs() + c.length.abs());
    for k in 0..w.len() {
        let ring = ring_of(w, k);
        let lanes = RingLanes::of(&ring);
        let pad = RANGE_PAD * (w.x[k].abs() + w.z[k].abs() + span + ring.r + ring.w);
        let ro = ring.r + ring.w + pad;
        let ri = ring.r - ring.w - pad;
        let (ro2, ri2) = (ro * ro, if ri > 0.0 { ri * ri } else { 0.0 });
        for j in -n..=n {
            let cz = image_coord(w.z[k], c.length, j);
            if cz + ro < z_lo || cz - ro > z_hi {
                continue;
            }
            for i in -n..=n {
                let cx = image_coord(w.x[k], c.width, i);
                // Distances [m] from the centre to the nearer and the
                // farther end of the rows along x.
                let near = if cx < 0.0 {
                    -cx
                } else if cx > x_hi {
                    cx - x_hi
                } else {
                    0.0
                };
                let far = cx.abs().max((cx - x_hi).abs());
                if near >= ro {
                    continue;
                }
                // Rows the outer circle reaches within the grid's x range,
                // less the rows its hole covers from end to end.
                let reach = (ro2 - near * near).sqrt() + pad;
                let (r_lo, r_hi) = node_range(cz, reach, inv_dz, grid.nz);
                let (r_lo, r_hi) = (r_lo.max(iz0), r_hi.min(iz1));
                let hollow2 = ri2 - far * far;
                let (h_lo, h_hi) = if hollow2 > 0.0 {
                    hollow_rows(cz, hollow2.sqrt() - 2.0 * pad, inv_dz, r_lo, r_hi)
                } else {
                    (r_hi, r_hi)
                };
                let image = Image { cx, cz, ro2, ri2 };
                // A centre left of the grid has no node on its left chords,
                // one right of it none on its right chords.
                for (lo, hi) in [(r_lo, h_lo), (h_hi, r_hi)] {
                    match (cx > 0.0, cx < x_hi) {
                        (true, true) => image.rows::<true, true>(lo, hi, iz0, grid, band, &ring, &lanes),
                        (false, _) => image.rows::<false, true>(lo, hi, iz0, grid, band, &ring, &lanes),
                        (true, false) => image.rows::<true, false>(lo, hi, iz0, grid, band, &ring, &lanes),
                    }
                }
            }
        }
    }
}

/// The rows `lo..hi` within `r_lo..r_hi` whose nodes all lie within `q`
/// \[m\] of `cz` along z, or fewer (an empty range, at `r_hi`, if none): a
/// row is counted only if its node lies strictly inside `(cz − q, cz + q)`
/// with a node's margin of rounding.
fn hollow_rows(cz: f32, q: f32, inv_dz: f32, r_lo: usize, r_hi: usize) -> (usize, usize) {
    if q <= 0.0 {
        return (r_hi, r_hi);
    }
    // Node iz is at (iz + ½) dz: inside when (cz − q)/dz − ½ < iz < (cz + q)/dz − ½.
    let lo = ((cz - q) * inv_dz - 0.5).floor() + 2.0;
    let hi = ((cz + q) * inv_dz - 0.5).ceil() - 1.0;
    if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) || hi <= r_lo as f32 || lo >= r_hi as f32 {
        return (r_hi, r_hi);
    }
    let lo = (lo.max(r_lo as f32) as usize).min(r_hi);
    let hi = (hi as usize).clamp(lo, r_hi);
    (lo, hi)
}

/// One image of a ring: its centre (cx, cz) \[m\] and the padded outer and
/// inner squared radii \[m²\].
struct Image {
    cx: f32,
    cz: f32,
    ro2: f32,
    ri2: f32,
}

impl Image {
    /// Adds the ring to the grid rows `lo..hi` of `band` (which starts at
    /// row `iz0`), the left chords only if `LEFT`, the right only if
    /// `RIGHT`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn rows<const LEFT: bool, const RIGHT: bool>(
        &self,
        lo: usize,
        hi: usize,
        iz0: usize,
        grid: &Grid,
        band: &mut [f32],
        ring: &Ring,
        lanes: &RingLanes,
    ) {
        let nx = grid.nx;
        let mut iz = lo;
        while iz < hi {
            let [a, b, e0, e1] = chords_x4(iz, hi, self.cz, self.cx, self.ro2, self.ri2, grid);
            for q in 0..4.min(hi - iz) {
                let ddz = node_coord(iz + q, grid.dz) - self.cz;
                let ddz2 = ddz * ddz;
                let row = &mut band[(iz + q - iz0) * nx..][..nx];
                if nx < L {
                    for (ix, o) in row.iter_mut().enumerate().take(b[q] as usize).skip(a[q] as usize) {
                        *o = ring_add(*o, node_coord(ix, grid.dx) - self.cx, ddz2, ring);
                    }
                    continue;
                }
                let at = Row { dx: grid.dx, cx: self.cx, ddz2 };
                if LEFT {
                    at.chord(row, a[q], e0[q], lanes);
                }
                if RIGHT {
                    at.chord(row, e1[q], b[q], lanes);
                }
            }
            iz += 4;
        }
    }
}

/// The chords of the four grid rows `iz..iz + 4` through the image at
/// (cx, cz) of a ring of padded outer and inner squared radii `ro2`, `ri2`
/// \[m²\]: `[a, b, e0, e1]`, lane `q` for row `iz + q`, with `a..b` the nodes
/// that may lie within the outer radius of the centre and `e0..e1` those
/// surely within the inner one (the hole, empty when there is none). Rows
/// from `r_hi` on get empty chords.
///
/// Node `q` sits at index-space coordinate `q + ½`, so the nodes between
/// two coordinates `x₀ < x₁` are those from `x₀ / dx` to `x₁ / dx`, each
/// rounded to the nearest integer. Rounding either way by half a node at
/// most moves a bound onto a node exactly at `x₀` or `x₁`, which
/// [`RANGE_PAD`] keeps outside the annulus (or inside its hole). The
/// rounding adds 1.5 × 2²³, which leaves the nearest integer in the low
/// mantissa bits (any `nx ≤ 2²²` the scene allows), after clamping to
/// `[0, nx]`.
#[inline(always)]
fn chords_x4(iz: usize, r_hi: usize, cz: f32, cx: f32, ro2: f32, ri2: f32, grid: &Grid) -> [[i32; 4]; 4] {
    const MAGIC: f32 = 12_582_912.0;
    let zero = F32x4::splat(0.0);
    let rows = I32x4::splat(iz as i32).add(I32x4::from_array(IOTA));
    let live = I32x4::splat(r_hi as i32).gt(rows);
    // node_coord(iz + q, dz) − cz.
    let ddz = rows.to_f32().add(F32x4::splat(0.5)).mul(F32x4::splat(grid.dz)).sub(F32x4::splat(cz));
    let ddz2 = ddz.mul(ddz);
    let out2 = F32x4::splat(ro2).sub(ddz2);
    let in2 = F32x4::splat(ri2).sub(ddz2);
    let ho = out2.and(zero.lt(out2).and(live)).sqrt();
    let hi = in2.and(zero.lt(in2).and(live)).sqrt();
    let (c, inv_dx, n) = (F32x4::splat(cx), F32x4::splat(1.0 / grid.dx), F32x4::splat(grid.nx as f32));
    let bound = |half: F32x4, sign: bool| {
        let x = if sign { c.add(half) } else { c.sub(half) };
        let v = x.mul(inv_dx);
        let v = v.and(zero.lt(v));
        let v = v.select(v.lt(n), n);
        v.add(F32x4::splat(MAGIC)).to_bits().sub(I32x4::splat(MAGIC.to_bits() as i32)).to_array()
    };
    [bound(ho, false), bound(ho, true), bound(hi, false), bound(hi, true)]
}

/// One grid row against one image of a ring: node spacing `dx` \[m\], the
/// image centre's x \[m\] and the row's squared z distance to it \[m²\].
struct Row {
    dx: f32,
    cx: f32,
    ddz2: f32,
}

impl Row {
    /// Adds the ring to the nodes `s..e` of a row of at least [`L`] nodes:
    /// one block whatever the chord's length (a ring is typically a few
    /// nodes thick), then one per further [`L`] nodes.
    #[inline(always)]
    fn chord(&self, row: &mut [f32], s: i32, e: i32, ring: &RingLanes) {
        self.block(row, s, e, ring);
        let mut s = s + L as i32;
        while s < e {
            self.block(row, s, e, ring);
            s += L as i32;
        }
    }

    /// [`ring_add`] on the nodes `s..e` ∩ `s..s + L` of `row`: the block of
    /// [`L`] nodes from `s`, or ending at the row's end if that is nearer,
    /// its lanes outside `s..e` masked off.
    ///
    /// Per lane this is [`ring_add`] exactly: the same operations, and
    /// "off" added as +0.0, which is `o` bit for bit for every `o` but −0
    /// (see [`accumulate`]), so the block is one vector per step.
    #[inline(always)]
    fn block(&self, row: &mut [f32], s: i32, e: i32, ring: &RingLanes) {
        let f = s.min((row.len() - L) as i32);
        let idx = I32x4::splat(f).add(I32x4::from_array(IOTA));
        let chord = I32x4::splat(s).gt(idx).and_not(I32x4::splat(e).gt(idx));
        // node_coord(ix, dx) − cx.
        let ddx = idx.to_f32().add(F32x4::splat(0.5)).mul(F32x4::splat(self.dx)).sub(F32x4::splat(self.cx));
        let d = ddx.mul(ddx).add(F32x4::splat(self.ddz2)).sqrt();
        let u = d.sub(ring.r).mul(ring.inv_w);
        let u2 = u.mul(u);
        let on = u2.lt(F32x4::splat(1.0)).and(chord);
        let p = &ring.p;
        let poly = p[0].add(u2.mul(p[1].add(u2.mul(p[2].add(u2.mul(p[3].add(u2.mul(p[4]))))))));
        // sin_pi_scaled: u (1 − u²) p(u²).
        let term = u.mul(F32x4::splat(1.0).sub(u2)).mul(poly);
        let cell = &mut row[f as usize..];
        F32x4::load(cell).add(term.and(on)).store(cell);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn params() -> WaveParams {
        WaveParams::default()
    }

    fn container(width: f32, length: f32) -> Container {
        Container { width, length, water_depth: 0.1 }
    }

    fn run(w: &Waves, c: &Container, order: u32, grid: &Grid, method: WaveMethod) -> Vec<f32> {
        let mut out = vec![0.0; grid.len()];
        accumulate(w, c, order, grid, method, &mut out);
        out
    }

    #[test]
    fn spawn_sets_the_derived_columns() {
        let p = params();
        let mut w = Waves::default();
        w.spawn(0.1, 0.2, 54, &p);
        assert_eq!(w.len(), 1);
        assert_eq!(w.tau[0], p.tau_0);
        // ∛(54 / 0.02) = ∛2700 ≈ 13.925.
        let q = (54.0f64 / 0.02).powf(1.0 / 3.0) as f32;
        assert!((w.height[0] - p.k_h * q).abs() < 1e-9);
        assert!((w.width[0] - p.k_w * q).abs() < 1e-7);
        assert!((w.radius[0] - p.c_w * p.tau_0).abs() < 1e-9);
        assert_eq!(w.view().len(), 1);
    }

    #[test]
    fn advance_ages_and_retires_in_order() {
        let p = WaveParams { h_min: 1e-5, reflection_order: 0, ..params() };
        let c = container(0.24, 0.24);
        let mut w = Waves::default();
        w.spawn(0.12, 0.12, 200, &p); // big: lives long
        w.spawn(0.05, 0.05, 1, &p); // small: fades first
        w.spawn(0.2, 0.1, 100, &p);
        assert_eq!(w.advance(0.01, &p, &c), 0);
        assert!((w.tau[0] - (p.tau_0 + 0.01)).abs() < 1e-7);
        assert_eq!(w.radius[0], p.c_w * w.tau[0]);
        // Step until every ring has left the container (the 1-quantum wave
        // goes first, its ring being the thinnest), checking the order.
        let mut retired = 0;
        let mut t = 0.0;
        while !w.is_empty() && t < 10.0 {
            let before: Vec<u32> = w.size.clone();
            let gone = w.advance(0.05, &p, &c);
            retired += gone;
            t += 0.05;
            // Survivors keep their relative order.
            let mut it = before.iter();
            for s in &w.size {
                assert!(it.any(|b| b == s), "order changed: {before:?} -> {:?}", w.size);
            }
        }
        assert_eq!(retired, 3);
        assert!(w.is_empty());
    }

    #[test]
    fn a_wave_leaves_once_its_inner_edge_passes_the_farthest_corner() {
        let p = WaveParams { h_min: 0.0, reflection_order: 0, ..params() };
        let c = container(0.24, 0.24);
        let mut w = Waves::default();
        w.spawn(0.12, 0.12, 50, &p);
        let corner = (2.0f32 * 0.12 * 0.12).sqrt();
        let mut t = p.tau_0;
        loop {
            let (_, wd, r) = shape(50, t + 0.01, &p);
            let gone = w.advance(0.01, &p, &c);
            t += 0.01;
            assert_eq!(gone == 1, r - wd > corner, "at τ = {t}");
            if gone == 1 {
                break;
            }
        }
        // With order-1 images it would have lived longer.
        let p1 = WaveParams { reflection_order: 1, ..p };
        let mut w1 = Waves::default();
        w1.spawn(0.12, 0.12, 50, &p1);
        assert_eq!(w1.advance(t - p.tau_0, &p1, &c), 0);
    }

    #[test]
    fn faded_waves_retire() {
        let p = WaveParams { h_min: 1e-3, ..params() };
        let c = container(0.24, 0.24);
        let mut w = Waves::default();
        w.spawn(0.1, 0.1, 30, &p);
        assert_eq!(w.advance(0.0, &p, &c), 1);
        assert!(w.is_empty());
    }

    #[test]
    fn every_node_matches_the_formula() {
        // Independent f64 evaluation of h sin(π (d − R) / w), no images.
        let p = params();
        let c = container(0.24, 0.18);
        let grid = Grid::over(&c, 48, 36);
        let mut w = Waves::default();
        w.spawn(0.07, 0.11, 120, &p);
        w.advance(0.2, &p, &c);
        w.spawn(0.18, 0.03, 40, &p);
        let got = run(&w, &c, 0, &grid, WaveMethod::EveryNode);
        let mut nonzero = 0;
        for iz in 0..grid.nz {
            for ix in 0..grid.nx {
                let (x, z) = ((ix as f64 + 0.5) * grid.dx as f64, (iz as f64 + 0.5) * grid.dz as f64);
                let mut want = 0.0f64;
                for k in 0..w.len() {
                    let d = ((x - w.x[k] as f64).powi(2) + (z - w.z[k] as f64).powi(2)).sqrt();
                    let t = d - w.radius[k] as f64;
                    if t.abs() < w.width[k] as f64 {
                        let u = std::f64::consts::PI * t / w.width[k] as f64;
                        want += w.height[k] as f64 * u.sin();
                    }
                }
                let g = got[iz * grid.nx + ix] as f64;
                assert!((g - want).abs() < 2e-9, "node ({ix}, {iz}): {g} vs {want}");
                nonzero += (g != 0.0) as usize;
            }
        }
        assert!(nonzero > 50, "the rings should touch many nodes, got {nonzero}");
    }

    #[test]
    fn trough_inside_crest_outside() {
        let p = params();
        let c = container(0.24, 0.24);
        let grid = Grid::over(&c, 240, 240);
        let mut w = Waves::default();
        w.spawn(grid.node_x(120), grid.node_z(120), 100, &p);
        w.advance(0.3, &p, &c);
        let out = run(&w, &c, 0, &grid, WaveMethod::Annulus);
        let (r, wd) = (w.radius[0], w.width[0]);
        let at = |d: f32| out[120 * 240 + 120 + (d / grid.dx).round() as usize];
        assert!(at(r - 0.5 * wd) < 0.0);
        assert!(at(r + 0.5 * wd) > 0.0);
        assert_eq!(at(r - 1.5 * wd), 0.0);
    }

    #[test]
    fn thread_count_does_not_change_the_bits() {
        let p = params();
        let c = container(0.24, 0.24);
        let grid = Grid::over(&c, 80, 80);
        let mut w = Waves::default();
        for k in 0..60u32 {
            let f = k as f32 / 60.0;
            w.spawn(0.24 * f, 0.24 * (1.0 - f * f), 24 + 3 * k, &p);
            w.advance(0.03, &p, &c);
        }
        let at = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| run(&w, &c, 2, &grid, WaveMethod::Annulus))
        };
        let one = at(1);
        for threads in [2, 3, 8] {
            let many = at(threads);
            assert!(one.iter().zip(&many).all(|(a, b)| a.to_bits() == b.to_bits()));
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(160))]

        #[test]
        fn annulus_equals_every_node_bit_for_bit(
            width in 0.01f32..1.5,
            length in 0.01f32..1.5,
            nx in 1usize..100,
            nz in 1usize..100,
            order in 0u32..=2,
            k_w in 1e-4f32..2e-2,
            c_w in 0.01f32..1.0,
            waves in prop::collection::vec(
                (-0.1f32..1.1, -0.1f32..1.1, 1u32..400, 0.0f32..3.0),
                0..25,
            ),
        ) {
            let c = container(width, length);
            let grid = Grid::over(&c, nx, nz);
            let p = WaveParams { k_w, c_w, ..params() };
            let mut w = Waves::default();
            for (fx, fz, size, age) in waves {
                w.spawn(fx * width, fz * length, size, &p);
                let last = w.len() - 1;
                w.tau[last] += age;
                let (h, wd, r) = shape(size, w.tau[last], &p);
                w.height[last] = h;
                w.width[last] = wd;
                w.radius[last] = r;
            }
            let fast = run(&w, &c, order, &grid, WaveMethod::Annulus);
            let slow = run(&w, &c, order, &grid, WaveMethod::EveryNode);
            for (k, (a, b)) in fast.iter().zip(&slow).enumerate() {
                prop_assert_eq!(a.to_bits(), b.to_bits(), "node {}: {} vs {}", k, a, b);
            }
        }

        #[test]
        fn annulus_equals_every_node_on_fine_grids(
            nx in 100usize..600,
            order in 0u32..=1,
            waves in prop::collection::vec((0.0f32..1.0, 0.0f32..1.0, 1u32..200, 0.0f32..2.0), 1..6),
        ) {
            // Thin rings on fine grids: many tangent rows and chords.
            let c = container(0.3, 0.2);
            let grid = Grid::over(&c, nx, nx * 2 / 3);
            let p = WaveParams { k_w: 3e-4, ..params() };
            let mut w = Waves::default();
            for (fx, fz, size, age) in waves {
                w.spawn(fx * c.width, fz * c.length, size, &p);
                w.advance(age, &WaveParams { h_min: 0.0, reflection_order: 8, ..p.clone() }, &c);
            }
            let fast = run(&w, &c, order, &grid, WaveMethod::Annulus);
            let slow = run(&w, &c, order, &grid, WaveMethod::EveryNode);
            for (k, (a, b)) in fast.iter().zip(&slow).enumerate() {
                prop_assert_eq!(a.to_bits(), b.to_bits(), "node {}: {} vs {}", k, a, b);
            }
        }
    }
}
