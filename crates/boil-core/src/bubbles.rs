//! Bubble particles, paper §3.2: storage, detachment, motion and popping.
//!
//! Struct of arrays: column `k[i]` is attribute `k` of bubble `i`. Removal
//! (pops, merges) sets `kill[i]` and [`Bubbles::compact`] drops the marked
//! bubbles once per step, keeping the survivors' relative order.
//!
//! Radius: r = c2 (1 + y/h_c) ∛s (paper §3.2.3), with ∛s cached per bubble
//! (`cbrt_size`) because s changes only when bubbles merge.

use crate::maths;
use crate::scene::Scene;
use crate::view::{BubblesView, ATTACHED, FREE};

/// Bubbles per parallel task in the per-bubble loops.
pub(crate) const BUBBLES_PER_TASK: usize = 8192;

/// The live bubbles.
#[derive(Clone, Debug, Default)]
pub struct Bubbles {
    /// Centre x \[m\].
    pub x: Vec<f32>,
    /// Centre y \[m\].
    pub y: Vec<f32>,
    /// Centre z \[m\].
    pub z: Vec<f32>,
    /// Velocity x \[m/s\].
    pub vx: Vec<f32>,
    /// Velocity y \[m/s\].
    pub vy: Vec<f32>,
    /// Velocity z \[m/s\].
    pub vz: Vec<f32>,
    /// Radius \[m\], updated after every move.
    pub radius: Vec<f32>,
    /// Size \[quanta\].
    pub size: Vec<u32>,
    /// ∛size, cached.
    pub cbrt_size: Vec<f32>,
    /// Temperature \[°C\].
    pub temp: Vec<f32>,
    /// Age \[s\].
    pub age: Vec<f32>,
    /// [`ATTACHED`] or [`FREE`].
    pub phase: Vec<u8>,
    /// Stable identity, unique over the run.
    pub id: Vec<u32>,
    /// Removal mask: 1 = drop at the next [`Bubbles::compact`].
    pub kill: Vec<u8>,
    /// Scratch of [`Bubbles::compact`]: the runs of bubbles it keeps.
    kept: Vec<(usize, usize)>,
}

/// Constants of the motion law, derived once per step from the scene.
#[derive(Clone, Copy, Debug)]
pub struct Motion {
    /// dt \[s\].
    pub dt: f32,
    /// c1 \[m⁻³ s⁻²\].
    pub c1: f32,
    /// c2 \[m\].
    pub c2: f32,
    /// h_c \[m\].
    pub h_c: f32,
    /// e^(−λ dt): per-step factor of the horizontal velocity.
    pub decay: f32,
    /// Cap on the rise speed \[m/s\]; infinite when the scene says 0.
    pub v_max: f32,
    /// Container extent along x \[m\].
    pub width: f32,
    /// Container extent along z \[m\].
    pub length: f32,
}

impl Motion {
    /// The motion constants of `scene`.
    pub fn new(scene: &Scene) -> Self {
        let b = &scene.bubbles;
        Motion {
            dt: scene.time.dt,
            c1: b.c1,
            c2: b.c2,
            h_c: scene.container.water_depth,
            decay: maths::exp(-b.lambda * scene.time.dt),
            v_max: if b.v_max > 0.0 { b.v_max } else { f32::INFINITY },
            width: scene.container.width,
            length: scene.container.length,
        }
    }

    /// r = c2 (1 + y/h_c) ∛s \[m\]. PAPER: §3.2.3.
    #[inline]
    pub fn radius(&self, y: f32, cbrt_size: f32) -> f32 {
        self.c2 * (1.0 + y / self.h_c) * cbrt_size
    }
}

impl Bubbles {
    /// Storage for `cap` bubbles, allocated once.
    pub fn with_capacity(cap: usize) -> Self {
        Bubbles {
            x: Vec::with_capacity(cap),
            y: Vec::with_capacity(cap),
            z: Vec::with_capacity(cap),
            vx: Vec::with_capacity(cap),
            vy: Vec::with_capacity(cap),
            vz: Vec::with_capacity(cap),
            radius: Vec::with_capacity(cap),
            size: Vec::with_capacity(cap),
            cbrt_size: Vec::with_capacity(cap),
            temp: Vec::with_capacity(cap),
            age: Vec::with_capacity(cap),
            phase: Vec::with_capacity(cap),
            id: Vec::with_capacity(cap),
            kill: Vec::with_capacity(cap),
            kept: Vec::new(),
        }
    }

    /// Number of live bubbles.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Adds a bubble at rest.
    #[allow(clippy::too_many_arguments)]
    pub fn push(&mut self, m: &Motion, p: [f32; 3], size: u32, temp: f32, phase: u8, id: u32) {
        let c = maths::cbrt(size as f32);
        self.x.push(p[0]);
        self.y.push(p[1]);
        self.z.push(p[2]);
        self.vx.push(0.0);
        self.vy.push(0.0);
        self.vz.push(0.0);
        self.radius.push(m.radius(p[1], c));
        self.size.push(size);
        self.cbrt_size.push(c);
        self.temp.push(temp);
        self.age.push(0.0);
        self.phase.push(phase);
        self.id.push(id);
        self.kill.push(0);
    }

    /// Adds one quantum generated at `temp` \[°C\] to bubble `i`.
    pub fn grow(&mut self, i: usize, m: &Motion, temp: f32) {
        let s = self.size[i] as f32;
        self.temp[i] = (self.temp[i] * s + temp) / (s + 1.0);
        self.size[i] += 1;
        self.cbrt_size[i] = maths::cbrt(self.size[i] as f32);
        self.radius[i] = m.radius(self.y[i], self.cbrt_size[i]);
    }

    /// Total size of the live bubbles \[quanta\].
    pub fn total_quanta(&self) -> u64 {
        self.size.iter().map(|&s| s as u64).sum()
    }

    /// Largest radius \[m\] (0 when empty).
    pub fn max_radius(&self) -> f32 {
        self.radius.iter().copied().fold(0.0, f32::max)
    }

    /// An attached bubble whose size exceeds `s_detach` becomes free
    /// (paper §3.2.1). Returns how many detached.
    pub fn detach(&mut self, s_detach: u32) -> usize {
        let mut n = 0;
        for (ph, &s) in self.phase.iter_mut().zip(&self.size) {
            if *ph == ATTACHED && s > s_detach {
                *ph = FREE;
                n += 1;
            }
        }
        n
    }

    /// Advances velocities and positions by one step, keeps bubbles inside
    /// the walls, updates radii and ages.
    ///
    /// Free bubbles: v_y += c1 (h_c − y) r³ dt (PAPER: §3.2.3, the paper's
    /// per-step Δv read as a rate), capped at v_max; horizontal velocity decays by
    /// e^(−λ dt); p += v dt. Attached bubbles slide on the floor (y = 0) with
    /// their decaying horizontal merge velocity.
    pub fn integrate(&mut self, m: &Motion) {
        #[cfg(feature = "parallel")]
        {
            use rayon::prelude::*;
            (
                &mut self.x[..],
                &mut self.y[..],
                &mut self.z[..],
                &mut self.vx[..],
                &mut self.vy[..],
                &mut self.vz[..],
                &mut self.radius[..],
                &mut self.age[..],
                &self.cbrt_size[..],
                &self.phase[..],
            )
                .into_par_iter()
                .with_min_len(BUBBLES_PER_TASK)
                .for_each(|(x, y, z, vx, vy, vz, r, age, &c, &ph)| {
                    integrate_one(m, [x, y, z], [vx, vy, vz], r, age, c, ph)
                });
        }
        #[cfg(not(feature = "parallel"))]
        {
            for i in 0..self.len() {
                integrate_one(
                    m,
                    [&mut self.x[i], &mut self.y[i], &mut self.z[i]],
                    [&mut self.vx[i], &mut self.vy[i], &mut self.vz[i]],
                    &mut self.radius[i],
                    &mut self.age[i],
                    self.cbrt_size[i],
                    self.phase[i],
                );
            }
        }
    }

    /// Marks every free bubble whose top reaches the still surface
    /// (y + r ≥ h_c) for removal and calls `pop(i)` for each, in storage
    /// order. Returns the number popped.
    pub fn pop(&mut self, h_c: f32, mut pop: impl FnMut(&Bubbles, usize)) -> usize {
        let mut n = 0;
        for i in 0..self.len() {
            if self.kill[i] == 0 && self.phase[i] == FREE && self.y[i] + self.radius[i] >= h_c {
                self.kill[i] = 1;
                pop(self, i);
                n += 1;
            }
        }
        n
    }

    /// Drops the bubbles marked in `kill`, keeping the others in order.
    /// The runs of kept bubbles are found once (eight mask bytes at a
    /// time: few bubbles go per step), then each column moves them down.
    pub fn compact(&mut self) {
        let n = self.len();
        let (kill, kept) = (&self.kill, &mut self.kept);
        kept.clear();
        let (mut from, mut i) = (0, 0);
        while i < n {
            if i + 8 <= n && kill[i..i + 8] == [0; 8] {
                i += 8;
                continue;
            }
            if kill[i] != 0 {
                if from < i {
                    kept.push((from, i));
                }
                from = i + 1;
            }
            i += 1;
        }
        if from < n {
            kept.push((from, n));
        }
        let kept = &self.kept[..];
        for col in [&mut self.x, &mut self.y, &mut self.z, &mut self.vx, &mut self.vy, &mut self.vz] {
            compact_column(col, kept);
        }
        for col in [&mut self.radius, &mut self.cbrt_size, &mut self.temp, &mut self.age] {
            compact_column(col, kept);
        }
        compact_column(&mut self.size, kept);
        compact_column(&mut self.id, kept);
        let w = compact_column(&mut self.phase, kept);
        // (Splitting the columns over two threads measured no faster: the
        // moves are bound by memory.)
        self.kill.truncate(w);
        self.kill.fill(0);
    }

    fn truncate(&mut self, n: usize) {
        self.x.truncate(n);
        self.y.truncate(n);
        self.z.truncate(n);
        self.vx.truncate(n);
        self.vy.truncate(n);
        self.vz.truncate(n);
        self.radius.truncate(n);
        self.size.truncate(n);
        self.cbrt_size.truncate(n);
        self.temp.truncate(n);
        self.age.truncate(n);
        self.phase.truncate(n);
        self.id.truncate(n);
        self.kill.truncate(n);
    }

    /// Removes every bubble.
    pub fn clear(&mut self) {
        self.truncate(0);
    }

    /// The read-only view.
    pub fn view(&self) -> BubblesView<'_> {
        BubblesView {
            x: &self.x,
            y: &self.y,
            z: &self.z,
            vx: &self.vx,
            vy: &self.vy,
            vz: &self.vz,
            radius: &self.radius,
            size: &self.size,
            temp: &self.temp,
            age: &self.age,
            phase: &self.phase,
            id: &self.id,
        }
    }
}

/// One bubble's step; see [`Bubbles::integrate`].
#[inline]
fn integrate_one(
    m: &Motion,
    p: [&mut f32; 3],
    v: [&mut f32; 3],
    r: &mut f32,
    age: &mut f32,
    cbrt_size: f32,
    phase: u8,
) {
    let [x, y, z] = p;
    let [vx, vy, vz] = v;
    *vx *= m.decay;
    *vz *= m.decay;
    if phase == FREE {
        let r3 = *r * *r * *r;
        // PAPER: §3.2.3, Δv = c1 (h_c − p_y) r³, applied as a rate × dt.
        *vy += m.c1 * (m.h_c - *y) * r3 * m.dt;
        // DEVIATION: terminal speed cap, see docs/model.md#terminal-speed.
        *vy = vy.min(m.v_max);
        *y += *vy * m.dt;
        if *y < 0.0 {
            *y = 0.0;
            *vy = vy.max(0.0);
        }
    } else {
        *vy = 0.0;
    }
    *x += *vx * m.dt;
    *z += *vz * m.dt;
    let rad = m.radius(*y, cbrt_size);
    // Walls: keep the whole bubble inside; stop the velocity into the wall.
    wall(x, vx, rad, m.width);
    wall(z, vz, rad, m.length);
    *r = rad;
    *age += m.dt;
}

/// Moves the runs `kept` of `col` to its front, in order, and truncates it
/// to them; returns the new length.
fn compact_column<T: Copy>(col: &mut Vec<T>, kept: &[(usize, usize)]) -> usize {
    let mut w = 0;
    for &(a, b) in kept {
        if a != w {
            col.copy_within(a..b, w);
        }
        w += b - a;
    }
    col.truncate(w);
    w
}

/// Keeps a coordinate `c` of a bubble of radius `r` inside \[0, extent\].
#[inline]
fn wall(c: &mut f32, v: &mut f32, r: f32, extent: f32) {
    let (lo, hi) = if 2.0 * r < extent { (r, extent - r) } else { (extent / 2.0, extent / 2.0) };
    if *c < lo {
        *c = lo;
        *v = v.max(0.0);
    } else if *c > hi {
        *c = hi;
        *v = v.min(0.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Pcg32;

    #[test]
    fn compact_keeps_the_unmarked_bubbles_in_order() {
        let m = Motion::new(&crate::Scene::default());
        let mut rng = Pcg32::new(3, 3);
        // No mark, all marked, the ends, runs across 8-byte words, and
        // sparse and dense random masks.
        let n = 203;
        let mut masks: Vec<Vec<u8>> = vec![vec![0; n], vec![1; n]];
        masks.push((0..n).map(|i| (i == 0 || i == n - 1) as u8).collect());
        masks.push((0..n).map(|i| (5..21).contains(&i) as u8 | (i % 8 == 7) as u8).collect());
        for p in [0.01f32, 0.3, 0.9] {
            masks.push((0..n).map(|_| (rng.next_f32() < p) as u8).collect());
        }
        for mask in masks {
            let mut b = Bubbles::with_capacity(n);
            for i in 0..n {
                b.push(
                    &m,
                    [i as f32 * 1e-4, 0.0, 0.01],
                    1 + i as u32,
                    100.0 + i as f32,
                    (i % 2) as u8,
                    i as u32,
                );
                b.vx[i] = i as f32;
                b.age[i] = 2.0 * i as f32;
            }
            b.kill.copy_from_slice(&mask);
            b.compact();
            let want: Vec<u32> = (0..n as u32).filter(|&i| mask[i as usize] == 0).collect();
            assert_eq!(b.id, want);
            assert_eq!(b.len(), want.len());
            for (k, &i) in want.iter().enumerate() {
                assert_eq!(
                    (b.size[k], b.vx[k], b.age[k], b.phase[k]),
                    (1 + i, i as f32, 2.0 * i as f32, (i % 2) as u8)
                );
                assert_eq!(b.x[k], i as f32 * 1e-4);
            }
            assert!(b.kill.iter().all(|&k| k == 0) && b.kill.len() == want.len());
            assert!([
                b.y.len(),
                b.z.len(),
                b.vy.len(),
                b.vz.len(),
                b.radius.len(),
                b.cbrt_size.len(),
                b.temp.len()
            ]
            .iter()
            .all(|&l| l == want.len()));
        }
    }
}
