//! Ring-wave particles (paper §4.1). PLACEHOLDER: being written.
use crate::surface::Grid;

/// How ring waves are summed onto the surface grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum WaveMethod {
    /// Only the nodes inside each ring's annulus, row by row (fast).
    #[default]
    Annulus,
    /// Every node for every wave and image (the naive reference).
    EveryNode,
}

/// Live wave particles, struct of arrays.
#[derive(Clone, Debug, Default)]
pub struct Waves {
    /// Centre x [m].
    pub x: Vec<f32>,
    /// Centre z [m].
    pub z: Vec<f32>,
    /// Size [quanta].
    pub size: Vec<u32>,
    /// Age τ [s].
    pub tau: Vec<f32>,
    /// Height h [m].
    pub height: Vec<f32>,
    /// Half-width w [m].
    pub width: Vec<f32>,
    /// Ring radius R [m].
    pub radius: Vec<f32>,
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
    /// Launches a wave of `size` quanta at (x, z), age τ₀.
    pub fn spawn(&mut self, x: f32, z: f32, size: u32, p: &crate::scene::Waves) {
        let _ = (x, z, size, p);
    }
    /// Ages every wave by dt and retires the faded or departed ones; returns
    /// how many retired.
    pub fn advance(&mut self, dt: f32, p: &crate::scene::Waves, c: &crate::scene::Container) -> usize {
        let _ = (dt, p, c);
        0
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

/// Adds every wave's ring profile, with wall images up to `order`, to `out`.
pub fn accumulate(
    w: &Waves,
    c: &crate::scene::Container,
    order: u32,
    grid: &Grid,
    method: WaveMethod,
    out: &mut [f32],
) {
    let _ = (w, c, order, grid, method, out);
}
