//! Surface grid (paper §4): SH = Effect_waves + Effect_bubbles.
//! PLACEHOLDER: being written (bump evaluation).

/// A cell-centred grid over the container: node `(ix, iz)` at
/// `((ix + ½) dx, (iz + ½) dz)`, value at `iz * nx + ix`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// Nodes along x.
    pub nx: usize,
    /// Nodes along z.
    pub nz: usize,
    /// Spacing along x [m].
    pub dx: f32,
    /// Spacing along z [m].
    pub dz: f32,
}

/// Adds the bubble effect EB (paper §4.2) of every free bubble shallower than
/// `p.th` to `out` (a `grid`-shaped height field, metres above h_c).
pub fn accumulate_bubbles(
    _b: &crate::BubblesView<'_>,
    _h_c: f32,
    _p: &crate::scene::Surface,
    _grid: &Grid,
    _out: &mut [f32],
) {
}
