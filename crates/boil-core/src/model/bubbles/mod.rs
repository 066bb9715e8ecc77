//! Bubble particles, paper §3.2: storage, detachment, motion and popping.
//!
//! Struct of arrays: column `k[i]` is attribute `k` of bubble `i`. Removal
//! (pops, merges) sets `kill[i]` and [`Bubbles::compact`] drops the marked
//! bubbles once per step, filling each hole with a bubble from the back;
//! [`order`] keeps the storage near spatial order.
//!
//! Radius: r = c2 (1 + y/h_c) ∛s (paper §3.2.3), with ∛s cached per bubble
//! (`cbrt_size`) because s changes only when bubbles merge.

pub mod order;

use crate::fast::par;
use crate::maths;
use crate::scene::{Outline, Scene};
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
    /// Stable identity, unique among the live bubbles (merging keys on
    /// it, [`crate::model::merge`]).
    pub id: Vec<u32>,
    /// Removal mask: 1 = drop at the next [`Bubbles::compact`].
    pub kill: Vec<u8>,
    /// Scratch of [`Bubbles::compact`]: the holes it fills and the
    /// bubbles that fill them.
    moves: Vec<(u32, u32)>,
    /// Scratch of [`Bubbles::pop`]: the bubbles that pop, and the number
    /// of free bubbles left, per run of [`BUBBLES_PER_TASK`].
    popping: Vec<(Vec<u32>, usize, usize)>,
    /// Bubbles whose top (`y + radius`) was not finite at the last pop scan.
    non_finite: usize,
}

/// Constants of the motion law, derived once per step from the scene.
#[derive(Clone, Copy, Debug)]
pub struct Motion {
    /// dt \[s\].
    pub dt: f32,
    /// c1 \[m⁻³ s⁻²\].
    pub c1: f32,
    /// Radius of a one-quantum bubble on the floor r₀ \[m\]: the paper's c2,
    /// or in the calibrated model that of one vapour quantum at the floor's
    /// pressure.
    pub r0: f32,
    /// Relative growth of that radius from the floor to the surface: 1 in
    /// the paper (r doubles), the hydrostatic swelling in the calibrated
    /// model (about 0.003 over 10 cm).
    pub swell: f32,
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
    /// The pot's outline (a round pot's wall is kept after the box's).
    pub outline: Outline,
}

impl Motion {
    /// The motion constants of `scene` with the paper's radius law.
    pub fn new(scene: &Scene) -> Self {
        let b = &scene.bubbles;
        Motion {
            dt: scene.time.dt,
            c1: b.c1,
            r0: b.c2,
            swell: 1.0,
            h_c: scene.container.water_depth,
            decay: maths::exp(-b.lambda * scene.time.dt),
            v_max: if b.v_max > 0.0 { b.v_max } else { f32::INFINITY },
            width: scene.container.width,
            length: scene.container.length,
            outline: scene.outline(),
        }
    }

    /// The same constants with radius law r = `r0` (1 + `swell` y/h_c) ∛s.
    pub fn with_radius_law(self, r0: f32, swell: f32) -> Self {
        Motion { r0, swell, ..self }
    }

    /// r = r₀ (1 + swell · y/h_c) ∛s \[m\]; with the paper's r₀ = c2 and
    /// swell = 1 this is its r = c2 (1 + y/h_c) ∛s (PAPER: §3.2.3), to the
    /// bit (1 × x = x).
    #[inline]
    pub fn radius(&self, y: f32, cbrt_size: f32) -> f32 {
        self.r0 * (1.0 + self.swell * (y / self.h_c)) * cbrt_size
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
            moves: Vec::new(),
            popping: Vec::new(),
            non_finite: 0,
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

    /// Whether bubbles `i` and `j` touch: |p_i − p_j| ≤ r_i + r_j (paper
    /// §3.2.2, the test of every merge search).
    #[inline]
    pub fn touch(&self, i: usize, j: usize) -> bool {
        let dx = self.x[i] - self.x[j];
        let dy = self.y[i] - self.y[j];
        let dz = self.z[i] - self.z[j];
        let rr = self.radius[i] + self.radius[j];
        dx * dx + dy * dy + dz * dz <= rr * rr
    }

    /// Adds one quantum generated at `temp` \[°C\] to bubble `i`.
    pub fn grow(&mut self, i: usize, m: &Motion, temp: f32) {
        let s = self.size[i] as f32;
        self.temp[i] = (self.temp[i] * s + temp) / (s + 1.0);
        self.size[i] += 1;
        self.cbrt_size[i] = maths::cbrt(self.size[i] as f32);
        self.radius[i] = m.radius(self.y[i], self.cbrt_size[i]);
    }

    /// Adds `n` quanta to bubble `i` (its temperature unchanged).
    pub fn add_quanta(&mut self, i: usize, n: u32, m: &Motion) {
        if n == 0 {
            return;
        }
        self.size[i] = self.size[i].saturating_add(n);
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
        let run = |phase: &mut [u8], size: &[u32]| {
            let mut n = 0;
            for (ph, &s) in phase.iter_mut().zip(size) {
                let detaches = *ph == ATTACHED && s > s_detach;
                *ph = if detaches { FREE } else { *ph };
                n += detaches as usize;
            }
            n
        };
        par::sum_columns((&mut self.phase[..], &self.size[..]), BUBBLES_PER_TASK, |_, (ph, s)| run(ph, s))
    }

    /// Advances velocities and positions by one step, keeps bubbles inside
    /// the walls, updates radii and ages.
    ///
    /// Free bubbles: v_y += c1 (h_c − y) r³ dt (PAPER: §3.2.3, the paper's
    /// per-step Δv read as a rate), capped at v_max; horizontal velocity decays by
    /// e^(−λ dt); p += v dt. Attached bubbles slide on the floor (y = 0) with
    /// their decaying horizontal merge velocity.
    pub fn integrate(&mut self, m: &Motion) {
        let columns = (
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
        );
        par::for_columns(columns, BUBBLES_PER_TASK, |_, (x, y, z, vx, vy, vz, r, age, c, ph)| {
            integrate_run(m, [x, y, z], [vx, vy, vz], r, age, c, ph)
        });
    }

    /// Marks every free bubble whose top reaches the still surface
    /// (y + r ≥ h_c) for removal and calls `pop(i)` for each, in storage
    /// order. Returns the number popped and the number of free bubbles
    /// left unmarked, counted on the way (what remains free after the
    /// next [`Bubbles::compact`]). The same scan counts the bubbles whose
    /// top is not finite ([`Bubbles::non_finite`]).
    pub fn pop(&mut self, h_c: f32, mut pop: impl FnMut(&Bubbles, usize)) -> (usize, usize) {
        // Found in parallel, a run of bubbles per task, then popped in
        // storage order.
        let runs = self.len().div_ceil(BUBBLES_PER_TASK);
        if self.popping.len() < runs {
            self.popping.resize_with(runs, Default::default);
        }
        let (kill, phase, y, radius) = (&self.kill, &self.phase, &self.y, &self.radius);
        par::for_chunks_mut(&mut self.popping[..runs], 1, |c, run| {
            let (list, free, bad) = &mut run[0];
            list.clear();
            *free = 0;
            *bad = 0;
            let i0 = c * BUBBLES_PER_TASK;
            let n = BUBBLES_PER_TASK.min(kill.len() - i0);
            let (kill, phase, y, radius) =
                (&kill[i0..][..n], &phase[i0..][..n], &y[i0..][..n], &radius[i0..][..n]);
            for k in 0..n {
                let unmarked_free = kill[k] == 0 && phase[k] == FREE;
                *free += unmarked_free as usize;
                let top = y[k] + radius[k];
                *bad += !top.is_finite() as usize;
                if unmarked_free && top >= h_c {
                    list.push((i0 + k) as u32);
                }
            }
            // (Those that pop are not left.)
            *free -= list.len();
        });
        let popping = std::mem::take(&mut self.popping);
        let (mut n, mut free) = (0, 0);
        self.non_finite = 0;
        for (list, left, bad) in &popping[..runs] {
            self.non_finite += bad;
            for &i in list {
                self.kill[i as usize] = 1;
                pop(self, i as usize);
                n += 1;
            }
            free += left;
        }
        self.popping = popping;
        (n, free)
    }

    /// Bubbles whose top (`y + radius`) was NaN or infinite at the last
    /// [`Bubbles::pop`] scan.
    pub fn non_finite(&self) -> usize {
        self.non_finite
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

/// [`Bubbles::integrate`] over one run of bubbles (every slice the same
/// length): straight-line code, each branch of the model a select, so that
/// the loop vectorises.
#[allow(clippy::too_many_arguments)]
#[inline]
fn integrate_run(
    m: &Motion,
    [x, y, z]: [&mut [f32]; 3],
    [vx, vy, vz]: [&mut [f32]; 3],
    r: &mut [f32],
    age: &mut [f32],
    cbrt_size: &[f32],
    phase: &[u8],
) {
    let n = x.len();
    let (y, z, vx, vy, vz, r, age, cbrt_size, phase) = (
        &mut y[..n],
        &mut z[..n],
        &mut vx[..n],
        &mut vy[..n],
        &mut vz[..n],
        &mut r[..n],
        &mut age[..n],
        &cbrt_size[..n],
        &phase[..n],
    );
    for i in 0..n {
        let (vxi, vzi) = (vx[i] * m.decay, vz[i] * m.decay);
        // Free: PAPER §3.2.3, Δv = c1 (h_c − p_y) r³ (r from the last
        // step), applied as a rate × dt; DEVIATION: capped at the terminal
        // speed, see docs/model.md#terminal-speed; the floor stops the fall.
        let ri = r[i];
        let r3 = ri * ri * ri;
        let rise = maths::min(vy[i] + m.c1 * (m.h_c - y[i]) * r3 * m.dt, m.v_max);
        let top = y[i] + rise * m.dt;
        let (y_free, vy_free) = if top < 0.0 { (0.0, maths::max(rise, 0.0)) } else { (top, rise) };
        // Attached: on the floor, no vertical speed.
        let free = phase[i] == FREE;
        let (yi, vyi) = if free { (y_free, vy_free) } else { (y[i], 0.0) };
        let rad = m.radius(yi, cbrt_size[i]);
        // Walls: keep the whole bubble inside; stop the velocity into the wall.
        let (xi, vxi) = wall(x[i] + vxi * m.dt, vxi, rad, m.width);
        let (zi, vzi) = wall(z[i] + vzi * m.dt, vzi, rad, m.length);
        (x[i], y[i], z[i]) = (xi, yi, zi);
        (vx[i], vy[i], vz[i]) = (vxi, vyi, vzi);
        r[i] = rad;
        age[i] += m.dt;
    }
    if m.outline.is_round() {
        // A round wall: the whole bubble inside the circle, the velocity
        // into the wall stopped (after the box's walls, which it lies in).
        for i in 0..n {
            (x[i], z[i], vx[i], vz[i]) = m.outline.keep_inside(x[i], z[i], vx[i], vz[i], r[i]);
        }
    }
}

/// A coordinate `c` \[m\] and its velocity `v` \[m/s\] after the walls at
/// 0 and `extent` \[m\]: the centre kept at least `r` inside (in the
/// middle when the bubble is wider than the container), the velocity into
/// a wall stopped.
#[inline(always)]
fn wall(c: f32, v: f32, r: f32, extent: f32) -> (f32, f32) {
    let fits = 2.0 * r < extent;
    let (lo, hi) = (if fits { r } else { extent / 2.0 }, if fits { extent - r } else { extent / 2.0 });
    if c < lo {
        (lo, maths::max(v, 0.0))
    } else if c > hi {
        (hi, maths::min(v, 0.0))
    } else {
        (c, v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Pcg32;

    /// One bubble's step as the model states it, branch by branch.
    fn step_one(m: &Motion, b: &Bubbles, i: usize) -> [f32; 8] {
        let (mut x, mut y, mut z) = (b.x[i], b.y[i], b.z[i]);
        let (mut vx, mut vy, mut vz) = (b.vx[i] * m.decay, b.vy[i], b.vz[i] * m.decay);
        if b.phase[i] == FREE {
            vy = (vy + m.c1 * (m.h_c - y) * b.radius[i].powi(3) * m.dt).min(m.v_max);
            y += vy * m.dt;
            if y < 0.0 {
                (y, vy) = (0.0, vy.max(0.0));
            }
        } else {
            vy = 0.0;
        }
        x += vx * m.dt;
        z += vz * m.dt;
        let r = m.radius(y, b.cbrt_size[i]);
        for (c, v, extent) in [(&mut x, &mut vx, m.width), (&mut z, &mut vz, m.length)] {
            let (lo, hi) = if 2.0 * r < extent { (r, extent - r) } else { (extent / 2.0, extent / 2.0) };
            if *c < lo {
                (*c, *v) = (lo, v.max(0.0));
            } else if *c > hi {
                (*c, *v) = (hi, v.min(0.0));
            }
        }
        (x, z, vx, vz) = m.outline.keep_inside(x, z, vx, vz, r);
        [x, y, z, vx, vy, vz, r, b.age[i] + m.dt]
    }

    #[test]
    fn integrate_matches_the_model_bubble_by_bubble() {
        // Free and attached bubbles, rising and sinking through the floor,
        // pushed into every wall, some wider than the container; more than
        // one parallel task's worth.
        for shape in [crate::scene::PotShape::Box, crate::scene::PotShape::Round] {
            integrate_matches_the_model_in(shape);
        }
    }

    fn integrate_matches_the_model_in(shape: crate::scene::PotShape) {
        let mut scene = crate::scene::Scene { shape, ..Default::default() };
        scene.bubbles.v_max = 0.4;
        let m = Motion::new(&scene);
        let (w, l, h) = (m.width, m.length, m.h_c);
        let mut rng = Pcg32::new(8, 1);
        let n = 3 * BUBBLES_PER_TASK + 17;
        let mut b = Bubbles::with_capacity(n);
        for i in 0..n {
            let p =
                [rng.range_f32(-0.1 * w, 1.1 * w), rng.range_f32(0.0, h), rng.range_f32(-0.1 * l, 1.1 * l)];
            let size = if i % 97 == 0 { 4_000_000_000 } else { 1 + rng.next_u32() % 5000 };
            b.push(&m, p, size, 100.0, if i % 3 == 0 { ATTACHED } else { FREE }, i as u32);
            (b.vx[i], b.vy[i], b.vz[i]) =
                (rng.range_f32(-0.5, 0.5), rng.range_f32(-3.0, 1.0), rng.range_f32(-0.5, 0.5));
        }
        let want: Vec<[f32; 8]> = (0..n).map(|i| step_one(&m, &b, i)).collect();
        b.integrate(&m);
        let mut floored = 0;
        for (i, want) in want.iter().enumerate() {
            let got = [b.x[i], b.y[i], b.z[i], b.vx[i], b.vy[i], b.vz[i], b.radius[i], b.age[i]];
            assert_eq!(&got, want, "bubble {i}");
            floored += (b.phase[i] == FREE && got[1] == 0.0) as usize;
        }
        assert!(floored > 10, "some free bubbles should have hit the floor, {floored} did");
    }

    #[test]
    fn detach_frees_exactly_the_attached_bubbles_over_the_size() {
        let m = Motion::new(&crate::scene::Scene::default());
        let mut rng = Pcg32::new(14, 2);
        let n = 2 * BUBBLES_PER_TASK + 9;
        let mut b = Bubbles::with_capacity(n);
        for i in 0..n {
            b.push(
                &m,
                [0.05, 0.0, 0.05],
                1 + rng.next_u32() % 200,
                100.0,
                if i % 4 == 0 { FREE } else { ATTACHED },
                i as u32,
            );
        }
        let want: Vec<u8> = (0..n)
            .map(|i| if b.phase[i] == ATTACHED && b.size[i] > 150 { FREE } else { b.phase[i] })
            .collect();
        let detached = (0..n).filter(|&i| b.phase[i] == ATTACHED && b.size[i] > 150).count();
        assert!(detached > 100);
        assert_eq!(b.detach(150), detached);
        assert_eq!(b.phase, want);
    }

    #[test]
    fn pop_marks_and_reports_every_surfacing_free_bubble_in_storage_order() {
        let m = Motion::new(&crate::scene::Scene::default());
        let mut rng = Pcg32::new(12, 5);
        let n = 3 * BUBBLES_PER_TASK + 5;
        let mut b = Bubbles::with_capacity(n);
        for i in 0..n {
            let p = [0.05, rng.range_f32(0.9 * m.h_c, m.h_c), 0.05];
            b.push(
                &m,
                p,
                1 + rng.next_u32() % 100,
                100.0,
                if i % 5 == 0 { ATTACHED } else { FREE },
                i as u32,
            );
            b.kill[i] = (i % 7 == 0) as u8;
        }
        let want: Vec<usize> = (0..n)
            .filter(|&i| b.kill[i] == 0 && b.phase[i] == FREE && b.y[i] + b.radius[i] >= m.h_c)
            .collect();
        assert!(want.len() > 100 && want.len() < n / 2, "{} of {n} should pop", want.len());
        let mut got = Vec::new();
        let free = (0..n).filter(|&i| b.kill[i] == 0 && b.phase[i] == FREE).count() - want.len();
        let count = b.pop(m.h_c, |_, i| got.push(i));
        assert_eq!((count, &got), ((want.len(), free), &want));
        assert!(want.iter().all(|&i| b.kill[i] == 1));
        assert_eq!(b.kill.iter().filter(|&&k| k != 0).count(), want.len() + n.div_ceil(7));
    }
}
