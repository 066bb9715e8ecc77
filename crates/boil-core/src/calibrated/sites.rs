//! Nucleation sites on the pot's floor: fixed cavities, each switching on
//! when the wall superheat over it reaches its activation superheat, each
//! running the ebullition cycle (wait, nucleate, grow on the wall's boiling
//! heat, depart at its scattered Fritz diameter).
//!
//! Sites are drawn once from the seed: positions uniform over the floor
//! under water (the cells inside a round pot's wall),
//! cavity mouths from the Wang–Dhir population (density ∝ D⁻⁶), so the
//! number of sites active at superheat ΔT is `site_factor` × N_a(ΔT) per
//! unit area, saturating at `max_sites` over the floor (see
//! [`crate::physics::sites`]). The sites of each floor cell are kept sorted
//! by activation superheat, so those active at a cell's superheat are a
//! prefix of its list.
//!
//! Each step, a floor cell's vapour heat (its nucleate-boiling share,
//! [`crate::physics::boiling_curve::FloorCurve::partition`]) is shared
//! equally between its active sites, each taking at most the growth law's
//! rate (latent heat of a departing bubble over its growth time). A site
//! walks through its cycle inside the step, event by event, so it may send
//! off more than one bubble per step. Heat a site cannot take (waiting, at
//! the bubble cap, over the growth law's rate, no active site) heats the
//! liquid above the cell instead; the caller puts it there, so the books
//! close exactly.

use crate::model::bubbles::{Bubbles, Motion};
use crate::model::nucleation::FloorIndex;
use crate::physics::departure::{
    frequency_cole, fritz_diameter, growth_time, scattered_diameter, standard_normal,
};
use crate::physics::sites::{activation_superheat, cavity_density, cavity_diameter};
use crate::physics::water::{capillary_length, jakob, Liquid, Vapour};
use crate::physics::PI;
use crate::rng::Pcg32;
use crate::view::{ATTACHED, FREE};

/// Marks "no bubble" in [`Sites`]' per-step bubble slot.
const NONE: u32 = u32::MAX;

/// The sites' fixed set-up, from the scene and the floor's saturation state.
#[derive(Clone, Copy, Debug)]
pub struct SiteParams {
    /// Contact angle θ \[degrees\].
    pub contact_angle: f64,
    /// Multiple of Wang & Dhir's site density for this surface.
    pub site_factor: f64,
    /// Most sites over the whole floor.
    pub max_sites: u32,
    /// Saturated liquid at the floor.
    pub liquid: Liquid,
    /// Saturated vapour at the floor's pressure.
    pub vapour: Vapour,
    /// Latent heat of one vapour quantum \[J\].
    pub e_quantum: f64,
    /// Vapour mass of one quantum \[kg\].
    pub quantum: f64,
}

#[derive(Clone, Copy, Debug, Default)]
struct SiteState {
    /// Waiting time left before the next nucleation \[s\].
    wait: f64,
    /// Diameter at which the site's current bubble departs \[m\].
    target_d: f64,
    /// Whether a bubble of this site sits on the floor.
    growing: bool,
    /// Heat given to the site's bubble that does not yet make a whole
    /// quantum \[J\].
    carry: f64,
}

/// The floor's nucleation sites.
#[derive(Clone, Debug)]
pub struct Sites {
    /// Site position x \[m\].
    pub x: Vec<f32>,
    /// Site position z \[m\].
    pub z: Vec<f32>,
    /// Activation superheat \[K\] of each site.
    pub dt_act: Vec<f64>,
    state: Vec<SiteState>,
    /// The sites of floor cell c are `order[start[c]..start[c + 1]]`, by
    /// rising activation superheat.
    start: Vec<u32>,
    order: Vec<u32>,
    /// Bubble index of each site's bubble made this step (NONE otherwise).
    current: Vec<u32>,
    params: SiteParams,
    /// Fritz diameter at the scene's contact angle \[m\].
    pub d_fritz: f64,
}

/// What the sites did in one step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SiteStep {
    /// Sites active (superheat at or above their activation).
    pub active: usize,
    /// Bubbles nucleated.
    pub nucleated: usize,
    /// Bubbles that departed, and their diameters \[m\].
    pub departed: Vec<f32>,
    /// Cycles that ended with the site's bubble gone with a neighbour's
    /// (merged on the floor, then departed or swallowed) before reaching its
    /// own departure size: the site's vapour left, in another's bubble.
    pub coalesced: usize,
    /// Nucleations skipped at the bubble cap.
    pub skipped: usize,
    /// Vapour quanta made from the wall's heat.
    pub quanta: u64,
}

impl Sites {
    /// Draws the sites of a floor of `nx × nz` cells of `dx × dz` \[m\] from
    /// `rng`, on the cells marked in `wet` (those under water, row-major;
    /// all of them in a box): a point drawn on a dry cell is drawn again.
    pub fn new(
        nx: usize,
        nz: usize,
        dx: f32,
        dz: f32,
        wet: &[bool],
        params: SiteParams,
        rng: &mut Pcg32,
    ) -> Self {
        let wet_cells = wet.iter().filter(|&&w| w).count();
        let area = wet_cells as f64 * dx as f64 * dz as f64;
        let n = params.max_sites as usize;
        // The smallest cavity of the set: n = factor × N(> D_min) × area with
        // N(> D) ∝ D⁻⁶.
        let per_area_at_1um = params.site_factor * cavity_density(1e-6, params.contact_angle);
        let d_min = 1e-6 * libm::pow(per_area_at_1um * area / n.max(1) as f64, 1.0 / 6.0);
        let (mut x, mut z, mut dt_act, mut cell) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for _ in 0..if wet_cells == 0 { 0 } else { n } {
            let (px, pz, c) = loop {
                let px = rng.next_f32() * nx as f32 * dx;
                let pz = rng.next_f32() * nz as f32 * dz;
                let ix = ((px / dx) as usize).min(nx - 1);
                let iz = ((pz / dz) as usize).min(nz - 1);
                if wet[iz * nx + ix] {
                    break (px, pz, iz * nx + ix);
                }
            };
            let u = 1.0 - rng.next_f32() as f64; // (0, 1]
            let d = cavity_diameter(u, d_min);
            x.push(px);
            z.push(pz);
            dt_act.push(activation_superheat(d, &params.liquid, &params.vapour));
            cell.push(c as u32);
        }
        let n = x.len();
        // Counting sort by cell, then by activation within each cell.
        let mut start = vec![0u32; nx * nz + 1];
        for &c in &cell {
            start[c as usize + 1] += 1;
        }
        for c in 0..nx * nz {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut order = vec![0u32; n];
        for (i, &c) in cell.iter().enumerate() {
            order[fill[c as usize] as usize] = i as u32;
            fill[c as usize] += 1;
        }
        for c in 0..nx * nz {
            order[start[c] as usize..start[c + 1] as usize]
                .sort_by(|&a, &b| dt_act[a as usize].total_cmp(&dt_act[b as usize]).then(a.cmp(&b)));
        }
        let d_fritz = fritz_diameter(params.contact_angle, capillary_length(&params.liquid, &params.vapour));
        let mut sites = Sites {
            x,
            z,
            dt_act,
            state: vec![SiteState::default(); n],
            start,
            order,
            current: vec![NONE; n],
            params,
            d_fritz,
        };
        for s in 0..n {
            sites.state[s].target_d = sites.draw_target(rng);
        }
        sites
    }

    /// Number of sites.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Heat held by the sites' bubbles short of a whole quantum \[J\].
    pub fn carried_heat(&self) -> f64 {
        self.state.iter().map(|s| s.carry).sum()
    }

    /// Departure diameter of a new bubble \[m\]: Fritz's with log-normal scatter.
    fn draw_target(&self, rng: &mut Pcg32) -> f64 {
        let (u1, u2) = (1.0 - rng.next_f32() as f64, rng.next_f32() as f64);
        scattered_diameter(self.d_fritz, standard_normal(u1, u2))
    }

    /// Vapour quanta of a bubble of diameter `d` \[m\] at the floor.
    fn quanta_of(&self, d: f64) -> u32 {
        let m = self.params.vapour.rho * PI / 6.0 * d * d * d;
        let q = (m / self.params.quantum).ceil();
        if q >= u32::MAX as f64 {
            u32::MAX - 1
        } else {
            (q as u32).max(2)
        }
    }

    /// Waiting time \[s\] after a bubble of diameter `d` \[m\] left a wall at
    /// superheat `dt_wall` \[K\]: Cole's period less the growth law's growth
    /// time (none when growth is slower than that period).
    pub fn waiting_time(&self, d: f64, dt_wall: f64) -> f64 {
        let (l, v) = (&self.params.liquid, &self.params.vapour);
        let period = 1.0 / frequency_cole(d, l, v);
        let growth = growth_time(d, jakob(l, v, dt_wall.max(1e-3)), l.alpha());
        if period > growth {
            period - growth
        } else {
            0.0
        }
    }

    /// Most heat rate \[W\] one site takes at wall superheat `dt_wall` \[K\]:
    /// the latent heat of a Fritz bubble over the growth law's growth time.
    pub fn max_rate(&self, dt_wall: f64) -> f64 {
        let (l, v) = (&self.params.liquid, &self.params.vapour);
        let d = self.d_fritz;
        let t = growth_time(d, jakob(l, v, dt_wall.max(1e-3)), l.alpha());
        v.rho * PI / 6.0 * d * d * d * v.h_fg / t
    }

    /// One step of every site.
    ///
    /// `superheat[c]` is floor cell c's wall superheat \[K\] and `vapour_heat[c]`
    /// the heat \[J\] its nucleate boiling offers vapour this step; on return
    /// `vapour_heat[c]` holds what the sites did not take (the caller gives it
    /// to the liquid). `index` must index the attached bubbles as they were
    /// at the start of the step.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        superheat: &[f64],
        vapour_heat: &mut [f64],
        dt: f64,
        bubbles: &mut Bubbles,
        index: &FloorIndex,
        motion: &Motion,
        cap: usize,
        next_id: &mut u32,
        rng: &mut Pcg32,
    ) -> SiteStep {
        let mut out = SiteStep::default();
        let e_q = self.params.e_quantum;
        let t_sat = self.params.vapour.t_sat as f32;
        for c in 0..vapour_heat.len() {
            let dt_w = superheat[c];
            let sites = self.start[c] as usize..self.start[c + 1] as usize;
            let active =
                self.order[sites.clone()].iter().take_while(|&&s| self.dt_act[s as usize] <= dt_w).count();
            if active == 0 {
                continue;
            }
            out.active += active;
            let offered = vapour_heat[c];
            let rate = (offered / (active as f64 * dt)).min(self.max_rate(dt_w)).max(0.0);
            let mut used = 0.0;
            for k in 0..active {
                let s = self.order[sites.start + k] as usize;
                used += self.run_site(
                    s, rate, dt, dt_w, bubbles, index, motion, cap, next_id, rng, t_sat, e_q, &mut out,
                );
            }
            // What the sites took, in whole quanta and carried heat.
            vapour_heat[c] = offered - used;
        }
        self.current.fill(NONE);
        out
    }

    /// Runs site `s` through `dt` \[s\] at heat rate `rate` \[W\]; returns the
    /// heat it turned into vapour or carried \[J\].
    #[allow(clippy::too_many_arguments)]
    fn run_site(
        &mut self,
        s: usize,
        rate: f64,
        dt: f64,
        dt_wall: f64,
        bubbles: &mut Bubbles,
        index: &FloorIndex,
        motion: &Motion,
        cap: usize,
        next_id: &mut u32,
        rng: &mut Pcg32,
        t_sat: f32,
        e_q: f64,
        out: &mut SiteStep,
    ) -> f64 {
        let mut left = dt;
        let carry0 = self.state[s].carry;
        let mut quanta = 0u64;
        // Bounded: each pass either ends the step or sends a bubble off,
        // and a bubble takes at least one quantum of heat.
        for _ in 0..64 {
            let st = self.state[s];
            if !st.growing {
                if st.wait >= left {
                    self.state[s].wait -= left;
                    break;
                }
                left -= st.wait;
                self.state[s].wait = 0.0;
                if bubbles.len() >= cap {
                    out.skipped += 1;
                    break;
                }
                let i = bubbles.len();
                bubbles.push(motion, [self.x[s], 0.0, self.z[s]], 1, t_sat, ATTACHED, *next_id);
                *next_id = next_id.wrapping_add(1);
                out.nucleated += 1;
                quanta += 1;
                self.current[s] = i as u32;
                self.state[s].growing = true;
                self.state[s].carry -= e_q;
                continue;
            }
            let i = if self.current[s] != NONE {
                Some(self.current[s] as usize)
            } else {
                index.covering(bubbles, self.x[s], self.z[s]).filter(|&i| bubbles.phase[i] == ATTACHED)
            };
            let Some(i) = i else {
                // Its bubble was swallowed by a neighbour that moved off the
                // site: the wall under it is still dry and superheated, so
                // the site nucleates again at once (no quench by cold
                // liquid, which is what the waiting time after a departure
                // stands for).
                self.state[s].growing = false;
                out.coalesced += 1;
                continue;
            };
            self.current[s] = i as u32;
            let target = self.quanta_of(st.target_d);
            let have = bubbles.size[i];
            if have < target {
                let need = (target - have) as f64 * e_q - self.state[s].carry;
                if rate * left < need || rate <= 0.0 {
                    // Grows through the rest of the step.
                    let heat = rate * left + self.state[s].carry;
                    let n = (heat / e_q).floor().max(0.0);
                    let n = n.min((target - have - 1) as f64) as u32;
                    bubbles.add_quanta(i, n, motion);
                    quanta += n as u64;
                    self.state[s].carry = heat - n as f64 * e_q;
                    break;
                }
                left -= if rate > 0.0 { need / rate } else { left };
                bubbles.add_quanta(i, target - have, motion);
                quanta += (target - have) as u64;
                self.state[s].carry = 0.0;
            }
            // Departs.
            bubbles.phase[i] = FREE;
            out.departed.push(2.0 * bubbles.radius[i]);
            self.current[s] = NONE;
            self.state[s].growing = false;
            self.state[s].wait = self.waiting_time(st.target_d, dt_wall);
            self.state[s].target_d = self.draw_target(rng);
        }
        out.quanta += quanta;
        quanta as f64 * e_q + (self.state[s].carry - carry0)
    }
}
