//! Uniform cubic B-spline up-sampling (paper §4.3). PLACEHOLDER: being written.
use crate::surface::Grid;

/// Up-samples a coarse height grid by a fixed factor per axis.
#[derive(Clone, Debug)]
pub struct Upsampler {
    factor: usize,
}

impl Upsampler {
    /// An up-sampler for `coarse` grids, `factor` samples per span.
    pub fn new(coarse: Grid, factor: usize) -> Self {
        let _ = coarse;
        Upsampler { factor }
    }
    /// The fine grid it produces.
    pub fn fine_grid(&self, coarse: Grid) -> Grid {
        Grid {
            nx: coarse.nx * self.factor,
            nz: coarse.nz * self.factor,
            dx: coarse.dx / self.factor as f32,
            dz: coarse.dz / self.factor as f32,
        }
    }
    /// Writes the fine heights (and unit normals, 3 per node, if given).
    pub fn run(&mut self, coarse: &[f32], grid: Grid, fine: &mut [f32], normals: Option<&mut [f32]>) {
        let _ = (coarse, grid, fine, normals);
    }
}
