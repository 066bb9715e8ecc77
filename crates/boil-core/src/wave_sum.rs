//! The fast ring-wave sum ([`WaveMethod::Annulus`]): each ring evaluated once
//! per quarter, then added to the grid row by row, images included.
//!
//! A ring is centred on the half-node lattice ([`half_node`]): along x the
//! nodes are the odd lattice points `2 ix + 1` and the walls `0` and `2 nx`.
//! The offset from a centre `m` to a node is then `k = 2 ix + 1 − m`, exactly
//! an integer of the parity of `m + 1`, and the node lies `k hx` \[m\] away
//! with `hx = dx / 2`. The ring's value depends on `|kx|` and `|kz|` only, and
//! its images (mirrored or translated by whole walls, [`image_index`]) are
//! centred on the same lattice with the same parity. So one table per wave
//! holds the ring's value at every offset `(|kx|, |kz|)` it can reach, a
//! quarter of the annulus, and every image adds the table's rows to the
//! grid, read forwards to the right of its centre and backwards to the left.
//!
//! Each table entry is [`ring_add`]'s term computed with the same
//! operations, and +0.0 off the ring, so a node gets the same bits as from
//! the every-node reference.

use crate::par;
use crate::reflect::{image_count, image_index, images as images_of};
use crate::simd::{F32x4, I32x4, IOTA};
use crate::surface::{Grid, RANGE_PAD};
use crate::waves::{half_node, ring_of, Ring, Waves};

#[cfg(doc)]
use crate::waves::{ring_add, WaveMethod};

/// Nodes per block: one vector of [`F32x4`].
const L: usize = 4;

/// Entries before and after the table values: a block at a chord's end
/// reads up to `L − 1` entries beyond it, masked off.
const GUARD: usize = L;

/// The reusable tables of the fast wave sum: no allocation once they have
/// grown to the largest set of rings seen.
#[derive(Clone, Debug, Default)]
pub struct WaveSum {
    tables: Vec<Table>,
    reach: Vec<Reach>,
    spans: Vec<Span>,
    values: Vec<f32>,
}

/// One wave's table.
#[derive(Clone, Copy, Debug, Default)]
struct Table {
    /// `|k|` of entry 0 along each axis: 0 when the centre is on a node
    /// line, 1 when it is between two.
    q0x: i32,
    q0z: i32,
    /// Entries along x that some node of some image can use.
    nax: i32,
    /// Images whose annulus reaches the grid: the first entries of the
    /// wave's [`Reach`] list.
    images: usize,
    /// Rows: entry `a` along z is `|kz| = q0z + 2 a`.
    rows: usize,
    /// The squares of the padded outer and inner radii \[m²\] ([`radii`],
    /// 0 for a ring without a hole).
    ro2: f32,
    ri2: f32,
    /// Index of the first row's span in [`WaveSum::spans`].
    span0: usize,
    /// Index of the table's first value in [`WaveSum::values`].
    base: usize,
}

/// One image of a wave whose annulus reaches the grid: its centre's z and
/// the first node column right and left of its centre (lattice units),
/// and the grid rows it reaches below and above its centre.
#[derive(Clone, Copy, Debug, Default)]
struct Reach {
    mzj: i64,
    r0: i64,
    l0: i64,
    rows: [(i64, i64); 2],
}

/// One table row: entries `s..e` along x (`|kx| = q0x + 2 a`), at
/// `base + at` onwards, stored in whole blocks ([`Span::len`]).
#[derive(Clone, Copy, Debug, Default)]
struct Span {
    s: i32,
    e: i32,
    at: u32,
}

impl Span {
    /// Entries stored: `e − s` rounded up to whole blocks.
    #[inline(always)]
    fn len(&self) -> usize {
        ((self.e - self.s) as usize).div_ceil(L) * L
    }
}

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

/// The number of entries `a ≥ 0` with `(q0 + 2 a) h < radius`, or one
/// more (0 for a radius that is not positive), given `inv_h = 1 / h`.
#[inline]
fn count_within(q0: i32, inv_h: f32, radius: f32) -> i32 {
    let v = (radius * inv_h - q0 as f32) * 0.5;
    if v > 0.0 {
        v.min(i32::MAX as f32 / 2.0) as i32 + 1
    } else {
        0
    }
}

/// Entries along one axis of `n` nodes that some node can use from some
/// image of order `order` of the centre `m`: those up to the farthest
/// node `max |2 i + 1 − m_j|`, starting from `q0`.
fn entries(m: i64, n: usize, order: u32, q0: i32) -> i32 {
    let o = order as i32;
    let far = (-o..=o)
        .map(|j| {
            let mj = image_index(m, 2 * n as i64, j);
            (1 - mj).abs().max((2 * n as i64 - 1 - mj).abs())
        })
        .max()
        .unwrap_or(0);
    if far < q0 as i64 {
        0
    } else {
        ((far - q0 as i64) / 2 + 1).min(i32::MAX as i64 / 4) as i32
    }
}

impl WaveSum {
    /// The fast path of [`WaveSum::accumulate`].
    pub(crate) fn annulus(&mut self, w: &Waves, order: u32, grid: &Grid, out: &mut [f32]) {
        let (hx, hz) = (0.5 * grid.dx, 0.5 * grid.dz);
        // Headers and the images that reach the grid, one task per wave.
        let per = image_count(order);
        self.tables.resize(w.len(), Table::default());
        self.reach.resize(w.len() * per, Reach::default());
        par::for_chunk_pairs_mut(&mut self.tables, 1, &mut self.reach, per, |k, t, reach| {
            t[0] = table(w, k, order, grid, reach);
        });
        let mut span0 = 0;
        for t in &mut self.tables {
            t.span0 = span0;
            span0 += t.rows;
        }
        // The chords of every row, one task per few waves.
        self.spans.resize(span0, Span::default());
        let tables = &self.tables;
        par::for_parts_mut(
            &mut self.spans,
            tables.len(),
            |k| tables[k].span0 + tables[k].rows,
            |k, spans| chords(&tables[k], hx, hz, spans),
        );
        // Where each table's values go, serially.
        let mut base = GUARD;
        for t in &mut self.tables {
            t.base = base;
            if let Some(last) = self.spans[t.span0..][..t.rows].last() {
                base += last.at as usize + last.len();
            }
        }
        // Every value is written below (the guards need only be there):
        // truncate, not clear, so that only growth is written twice.
        self.values.truncate(base + GUARD);
        self.values.resize(base + GUARD, 0.0);
        // The values, one task per few waves.
        let (tables, spans) = (&self.tables, &self.spans);
        let values = &mut self.values[GUARD..base];
        par::for_parts_mut(
            values,
            tables.len(),
            |k| tables.get(k + 1).map_or(base, |t| t.base) - GUARD,
            |k, values| {
                let t = &tables[k];
                fill(&ring_of(w, k), t, &spans[t.span0..][..t.rows], hx, hz, values)
            },
        );
        // The grid, in one band of rows per thread: more bands measured
        // slower (on one thread, 2 bands 9 % and 4 bands 19 % more work),
        // as a ring's rows below and above its centre, added together,
        // fall more often into different bands.
        let rows = grid.nz.div_ceil(par::threads()).max(1);
        let (reach, values) = (&self.reach, &self.values[..]);
        par::for_chunks_mut(out, rows * grid.nx, |band, chunk| {
            add_band(tables, reach, per, spans, values, grid, band * rows, chunk)
        });
    }
}

/// Wave `k`'s table header, its images that reach the grid written to
/// `reach` (image order kept): per image, the table rows `a_lo..a_hi`
/// within the outer radius of some node column and not inside the hole at
/// every one, as grid rows.
fn table(w: &Waves, k: usize, order: u32, grid: &Grid, reach: &mut [Reach]) -> Table {
    let (hx, hz) = (0.5 * grid.dx, 0.5 * grid.dz);
    let inv_hz = 1.0 / hz;
    let (ex, ez) = (2 * grid.nx as i64, 2 * grid.nz as i64);
    let (mx, mz) = (half_node(w.x[k], grid.dx), half_node(w.z[k], grid.dz));
    let (q0x, q0z) = ((1 - mx.rem_euclid(2)) as i32, (1 - mz.rem_euclid(2)) as i32);
    let (ro, ri) = radii(w, k);
    let (ro2, ri2) = (ro * ro, if ri > 0.0 { ri * ri } else { 0.0 });
    let rows = entries(mz, grid.nz, order, q0z).min(count_within(q0z, inv_hz, ro)) as usize;
    let nax = entries(mx, grid.nx, order, q0x);
    let (q0x64, q0z64) = (q0x as i64, q0z as i64);
    let mut images = 0;
    for (i, j) in images_of(order) {
        let (mxi, mzj) = (image_index(mx, ex, i), image_index(mz, ez, j));
        // Lattice distances from the centre to the nearest and the farthest
        // node column (odd points 1 ..= 2 nx − 1).
        let near = (1 - mxi).max(mxi - (ex - 1)).max(0);
        let far = (1 - mxi).abs().max((ex - 1 - mxi).abs());
        let (near, far) = (near as f32 * hx, far as f32 * hx);
        let reach2 = ro2 - near * near;
        // (NaN radii reach nothing.)
        if reach2.is_nan() || reach2 <= 0.0 {
            continue;
        }
        let a_hi = (count_within(q0z, inv_hz, reach2.sqrt()) as usize).min(rows);
        let hollow2 = ri2 - far * far;
        let a_lo = if hollow2 > 0.0 { count_within(q0z, inv_hz, hollow2.sqrt()) as usize } else { 0 };
        let a_lo = a_lo.saturating_sub(1).min(a_hi);
        if a_lo == a_hi {
            continue;
        }
        let (kz_lo, kz_hi) = (q0z64 + 2 * a_lo as i64, q0z64 + 2 * (a_hi as i64 - 1));
        // Rows below the centre (kz = 2 iz + 1 − mzj from −kz_hi to
        // −kz_lo), then above it (from kz_lo, or 2 if that is the centre's
        // row, to kz_hi); the bounds are exact halves. Clipped to the grid.
        let clip = |(lo, hi): (i64, i64)| (lo.max(0), hi.min(grid.nz as i64));
        let below = clip(((mzj - 1 - kz_hi) / 2, (mzj - 1 - kz_lo) / 2 + 1));
        let above = clip(((mzj - 1 + kz_lo.max(2 - q0z64)) / 2, (mzj - 1 + kz_hi) / 2 + 1));
        if below.0 >= below.1 && above.0 >= above.1 {
            continue;
        }
        let (r0, l0) = ((mxi - 1 + q0x64) / 2, (mxi - 1 - q0x64) / 2);
        reach[images] = Reach { mzj, r0, l0, rows: [below, above] };
        images += 1;
    }
    Table { q0x, q0z, nax, images, rows, ro2, ri2, span0: 0, base: 0 }
}

/// The padded outer and inner radii \[m\] of wave `k`'s annulus: every node
/// that [`ring_add`] can put on the ring lies strictly between them.
#[inline]
fn radii(w: &Waves, k: usize) -> (f32, f32) {
    let (r, wd) = (w.radius[k], w.width[k]);
    let pad = RANGE_PAD * (r + wd);
    (r + wd + pad, r - wd - pad)
}

/// Fills `spans`, the rows of wave `k`'s table: in row `a` (`|kz| = q0z +
/// 2 a`), the entries from the last one surely inside the hole to the last
/// one that may be inside the outer radius, at most `nax`, rounded up to
/// whole blocks.
fn chords(t: &Table, hx: f32, hz: f32, spans: &mut [Span]) {
    let (ro2, ri2, inv_hx) = (t.ro2, t.ri2, 1.0 / hx);
    let mut at = 0;
    for (a, span) in spans.iter_mut().enumerate() {
        let ddz = (t.q0z + 2 * a as i32) as f32 * hz;
        let ddz2 = ddz * ddz;
        let (out2, in2) = (ro2 - ddz2, ri2 - ddz2);
        let e = if out2 > 0.0 { count_within(t.q0x, inv_hx, out2.sqrt()).min(t.nax) } else { 0 };
        let s = if in2 > 0.0 { count_within(t.q0x, inv_hx, in2.sqrt()).min(e) } else { 0 };
        *span = Span { s, e, at: at as u32 };
        at += span.len();
    }
}

/// Fills `values` with one wave's table: per row, the term of [`ring_add`]
/// at every entry of its span, +0.0 off the ring.
fn fill(ring: &Ring, t: &Table, spans: &[Span], hx: f32, hz: f32, values: &mut [f32]) {
    let lanes = RingLanes::of(ring);
    let p = &lanes.p;
    let (hx4, one) = (F32x4::splat(hx), F32x4::splat(1.0));
    let step = I32x4::from_array(IOTA.map(|l| 2 * l));
    for (a, span) in spans.iter().enumerate() {
        let ddz = (t.q0z + 2 * a as i32) as f32 * hz;
        let ddz2 = F32x4::splat(ddz * ddz);
        let row = &mut values[span.at as usize..][..span.len()];
        for (b, cell) in row.chunks_exact_mut(L).enumerate() {
            let kx = I32x4::splat(t.q0x + 2 * (span.s + (b * L) as i32)).add(step);
            let ddx = kx.to_f32().mul(hx4);
            let d = ddx.mul(ddx).add(ddz2).sqrt();
            let u = d.sub(lanes.r).mul(lanes.inv_w);
            let u2 = u.mul(u);
            let poly = p[0].add(u2.mul(p[1].add(u2.mul(p[2].add(u2.mul(p[3].add(u2.mul(p[4]))))))));
            // sin_pi_scaled: u (1 − u²) p(u²), kept where u² < 1.
            let term = u.mul(one.sub(u2)).mul(poly);
            term.and(u2.lt(one)).store(cell);
        }
    }
}

/// Adds every table to rows `iz0..` of `band`: per wave, per image that
/// reaches the grid (row `j`, then column `i`), per table row, the one or
/// two grid rows it falls on (mirrored across the centre), the row's
/// entries to the right of the centre and, mirrored, to its left (without
/// the centre's own column twice). So every node sums its terms in wave
/// order, then image order.
#[allow(clippy::too_many_arguments)]
fn add_band(
    tables: &[Table],
    reach: &[Reach],
    per: usize,
    spans: &[Span],
    values: &[f32],
    grid: &Grid,
    iz0: usize,
    band: &mut [f32],
) {
    let nx = grid.nx;
    let (band_lo, band_hi) = (iz0 as i64, (iz0 + band.len() / nx) as i64);
    for (k, t) in tables.iter().enumerate() {
        let spans = &spans[t.span0..][..t.rows];
        let q0z = t.q0z as i64;
        for im in &reach[k * per..][..t.images] {
            let [below, above] = im.rows.map(|(lo, hi)| (lo.max(band_lo), hi.min(band_hi)));
            if below.0 >= below.1 && above.0 >= above.1 {
                continue;
            }
            // Table rows of the grid rows below the centre (row iz has
            // |kz| = mzj − 1 − 2 iz) and above it (2 iz + 1 − mzj).
            let a_of = |kz: i64| (kz - q0z) / 2;
            let b_rows = (a_of(im.mzj - 1 - 2 * (below.1 - 1)), a_of(im.mzj - 1 - 2 * below.0) + 1);
            let a_rows = (a_of(2 * above.0 + 1 - im.mzj), a_of(2 * (above.1 - 1) + 1 - im.mzj) + 1);
            let b_rows = if below.0 < below.1 { b_rows } else { (0, 0) };
            let a_rows = if above.0 < above.1 { a_rows } else { (0, 0) };
            let first = if b_rows.0 < b_rows.1 { b_rows.0 } else { a_rows.0 };
            let first = if a_rows.0 < a_rows.1 { first.min(a_rows.0) } else { first };
            let last = b_rows.1.max(a_rows.1);
            for a in first..last {
                let span = spans[a as usize];
                let kz = q0z + 2 * a;
                // The rows below and above, as offsets into the band.
                let lower = ((im.mzj - 1 - kz) / 2 - band_lo) as usize;
                let upper = ((im.mzj - 1 + kz) / 2 - band_lo) as usize;
                match (b_rows.0 <= a && a < b_rows.1, a_rows.0 <= a && a < a_rows.1) {
                    (true, true) => {
                        let (low, high) = band.split_at_mut(upper * nx);
                        let mut rows = [&mut low[lower * nx..][..nx], &mut high[..nx]];
                        row_chords(&mut rows, t, im, span, values);
                    }
                    (true, false) => row_chords(&mut [&mut band[lower * nx..][..nx]], t, im, span, values),
                    (false, true) => row_chords(&mut [&mut band[upper * nx..][..nx]], t, im, span, values),
                    (false, false) => {}
                }
            }
        }
    }
}

/// Adds table row `span` of `t` to the `N` grid rows `rows` for image
/// `im`: its entries to the right of the centre and, mirrored, to its left
/// (without the centre's own column twice).
#[inline(always)]
fn row_chords<const N: usize>(rows: &mut [&mut [f32]; N], t: &Table, im: &Reach, span: Span, values: &[f32]) {
    let (nx, q0x) = (rows[0].len() as i64, t.q0x as i64);
    // values[at + a'] is entry a' of the row.
    let at = (t.base + span.at as usize) as i64 - span.s as i64;
    let (s, e) = (span.s as i64, span.e as i64);
    // Right of the centre, node r0 + a' for entry a'.
    let (lo, hi) = ((im.r0 + s).max(0), (im.r0 + e).min(nx));
    if lo < hi {
        forwards(rows, values, lo as usize, hi as usize, at - im.r0);
    }
    // Left of it, node l0 − a', the centre's column (a' = 0 when q0x = 0)
    // excluded.
    let s_left = s.max(1 - q0x);
    let (lo, hi) = ((im.l0 - e + 1).max(0), (im.l0 - s_left + 1).min(nx));
    if lo < hi {
        backwards(rows, values, lo as usize, hi as usize, at + im.l0);
    }
}

/// The block of [`L`] nodes from `o`, or ending at the row's end if that is
/// nearer, and the mask of its lanes within `o..hi`.
#[inline(always)]
fn block(row_len: usize, o: usize, hi: usize) -> (usize, I32x4) {
    let f = o.min(row_len - L);
    let idx = I32x4::splat(f as i32).add(I32x4::from_array(IOTA));
    (f, I32x4::splat(o as i32).gt(idx).and_not(I32x4::splat(hi as i32).gt(idx)))
}

/// `row[ix] += values[off + ix]` for `ix` in `lo..hi`, in each of `rows`.
#[inline(always)]
fn forwards<const N: usize>(rows: &mut [&mut [f32]; N], values: &[f32], lo: usize, hi: usize, off: i64) {
    let len = rows[0].len();
    if len < L {
        for ix in lo..hi {
            let v = values[(off + ix as i64) as usize];
            rows.iter_mut().for_each(|r| r[ix] += v);
        }
        return;
    }
    let mut o = lo;
    while o < hi {
        let (f, on) = block(len, o, hi);
        let v = F32x4::load(&values[(off + f as i64) as usize..]).and(on);
        for r in rows.iter_mut() {
            let cell = &mut r[f..];
            F32x4::load(cell).add(v).store(cell);
        }
        o += L;
    }
}

/// `row[ix] += values[off − ix]` for `ix` in `lo..hi`, in each of `rows`.
#[inline(always)]
fn backwards<const N: usize>(rows: &mut [&mut [f32]; N], values: &[f32], lo: usize, hi: usize, off: i64) {
    let len = rows[0].len();
    if len < L {
        for ix in lo..hi {
            let v = values[(off - ix as i64) as usize];
            rows.iter_mut().for_each(|r| r[ix] += v);
        }
        return;
    }
    let mut o = lo;
    while o < hi {
        let (f, on) = block(len, o, hi);
        // Lanes f..f + 4 read values[off − f − l]: the four from
        // off − f − 3, reversed.
        let v = F32x4::load(&values[(off - f as i64 - (L as i64 - 1)) as usize..]).reverse().and(on);
        for r in rows.iter_mut() {
            let cell = &mut r[f..];
            F32x4::load(cell).add(v).store(cell);
        }
        o += L;
    }
}
