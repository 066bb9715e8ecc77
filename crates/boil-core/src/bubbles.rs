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
    pub fn compact(&mut self) {
        let n = self.len();
        let mut w = 0;
        for r in 0..n {
            if self.kill[r] != 0 {
                continue;
            }
            if w != r {
                self.x[w] = self.x[r];
                self.y[w] = self.y[r];
                self.z[w] = self.z[r];
                self.vx[w] = self.vx[r];
                self.vy[w] = self.vy[r];
                self.vz[w] = self.vz[r];
                self.radius[w] = self.radius[r];
                self.size[w] = self.size[r];
                self.cbrt_size[w] = self.cbrt_size[r];
                self.temp[w] = self.temp[r];
                self.age[w] = self.age[r];
                self.phase[w] = self.phase[r];
                self.id[w] = self.id[r];
            }
            self.kill[w] = 0;
            w += 1;
        }
        self.truncate(w);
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
