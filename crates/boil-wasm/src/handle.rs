//! [`WasmSim`]: a [`Simulation`] plus the few host-side buffers the page
//! reads. Everything here is plain Rust, linked natively by
//! `examples/reference.rs` and compiled to wasm for the page, so both run the
//! same code; the C-ABI functions in `exports.rs` only forward to it.

use boil_core::{MergeMethod, Methods, Scene, SceneError, Simulation, WaveMethod};

/// Number of f64 slots in [`WasmSim::stats`].
pub const STATS_LEN: usize = 24;

/// Slot names of [`WasmSim::stats`], in order (the TypeScript bridge's
/// `STAT` table mirrors this list).
pub const STATS_NAMES: [&str; STATS_LEN] = [
    "time",
    "bubbles_attached",
    "bubbles_free",
    "waves",
    "generated",
    "skipped",
    "merges",
    "detached",
    "popped",
    "floor_t_min",
    "floor_t_mean",
    "floor_t_max",
    "surface_min",
    "surface_max",
    "steps",
    "generated_quanta",
    "alive_quanta",
    "popped_quanta",
    "injected_quanta",
    "popped_bubbles",
    "total_merges",
    "skipped_generations",
    "waves_launched",
    "skipped_waves",
];

/// Which bubble column [`WasmSim::bubble_column`] returns. Element types:
/// f32 for all but `Size` and `Id` (u32) and `Phase` (u8).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum BubbleColumn {
    /// Centre x \[m\].
    X = 0,
    /// Centre y \[m\].
    Y = 1,
    /// Centre z \[m\].
    Z = 2,
    /// Velocity x \[m/s\].
    Vx = 3,
    /// Velocity y \[m/s\].
    Vy = 4,
    /// Velocity z \[m/s\].
    Vz = 5,
    /// Radius \[m\].
    Radius = 6,
    /// Size \[quanta\], u32.
    Size = 7,
    /// Temperature \[°C\].
    Temp = 8,
    /// Age \[s\].
    Age = 9,
    /// Phase, u8: 0 attached, 1 free.
    Phase = 10,
    /// Stable identity, u32.
    Id = 11,
}

impl BubbleColumn {
    /// Every column, in index order.
    pub const ALL: [BubbleColumn; 12] = [
        BubbleColumn::X,
        BubbleColumn::Y,
        BubbleColumn::Z,
        BubbleColumn::Vx,
        BubbleColumn::Vy,
        BubbleColumn::Vz,
        BubbleColumn::Radius,
        BubbleColumn::Size,
        BubbleColumn::Temp,
        BubbleColumn::Age,
        BubbleColumn::Phase,
        BubbleColumn::Id,
    ];

    /// The column with index `i`, if any.
    pub fn from_index(i: u32) -> Option<BubbleColumn> {
        BubbleColumn::ALL.get(i as usize).copied()
    }
}

/// A simulation as the page sees it.
pub struct WasmSim {
    sim: Simulation,
    /// The fine surface packed for one RGBA32F texture: texel `iz * nx + ix`
    /// holds (height \[m\], normal x, normal y, normal z).
    texels: Vec<f32>,
    /// Steps taken when `texels` was last packed (`u64::MAX`: never).
    texels_at: u64,
    /// See [`STATS_NAMES`].
    stats: [f64; STATS_LEN],
}

impl WasmSim {
    /// Parses and validates `toml` exactly as the CLI does, and builds the
    /// simulation.
    pub fn from_toml(toml: &str) -> Result<WasmSim, SceneError> {
        let scene = Scene::from_toml_str(toml)?;
        let sim = Simulation::new(scene)?;
        let n = sim.fine_surface().heights.len();
        let mut w = WasmSim { sim, texels: vec![0.0; 4 * n], texels_at: u64::MAX, stats: [0.0; STATS_LEN] };
        w.refresh_stats();
        Ok(w)
    }

    /// The wrapped simulation, read-only.
    pub fn sim(&self) -> &Simulation {
        &self.sim
    }

    /// Takes `n` steps.
    pub fn step(&mut self, n: u32) {
        for _ in 0..n {
            self.sim.step();
        }
        self.refresh_stats();
    }

    /// Replaces the parameters without resetting (see
    /// [`Simulation::set_scene`]); the scene comes as TOML.
    pub fn set_scene_toml(&mut self, toml: &str) -> Result<(), SceneError> {
        let scene = Scene::from_toml_str(toml)?;
        self.sim.set_scene(scene)
    }

    /// Switches B-spline up-sampling, normals and the naive references.
    pub fn set_methods(&mut self, upsample: bool, normals: bool, naive_merge: bool, naive_waves: bool) {
        let methods = Methods {
            merge: if naive_merge { MergeMethod::AllPairs } else { MergeMethod::Hash },
            waves: if naive_waves { WaveMethod::EveryNode } else { WaveMethod::Annulus },
            upsample,
            normals,
        };
        self.sim.set_methods(methods);
        self.texels_at = u64::MAX;
    }

    /// Drops a pebble (see [`Simulation::drop_pebble`]).
    pub fn drop_pebble(&mut self, x: f32, z: f32, size: u32) -> bool {
        let launched = self.sim.drop_pebble(x, z, size);
        self.refresh_stats();
        launched
    }

    /// The stats slots, see [`STATS_NAMES`].
    pub fn stats(&self) -> &[f64; STATS_LEN] {
        &self.stats
    }

    /// The fine surface as RGBA texels, packed at most once per step.
    pub fn surface_texels(&mut self) -> &[f32] {
        let steps = self.sim.totals().steps;
        if self.texels_at != steps {
            let fine = self.sim.fine_surface();
            let normals = fine.normals.unwrap_or(&[]);
            for (i, t) in self.texels.chunks_exact_mut(4).enumerate() {
                t[0] = fine.heights[i];
                match normals.get(3 * i..3 * i + 3) {
                    Some(n) => t[1..4].copy_from_slice(n),
                    None => t[1..4].copy_from_slice(&[0.0, 1.0, 0.0]),
                }
            }
            self.texels_at = steps;
        }
        &self.texels
    }

    /// The bytes of one bubble column (length × element size).
    pub fn bubble_column(&self, c: BubbleColumn) -> &[u8] {
        let b = self.sim.bubbles();
        match c {
            BubbleColumn::X => f32_bytes(b.x),
            BubbleColumn::Y => f32_bytes(b.y),
            BubbleColumn::Z => f32_bytes(b.z),
            BubbleColumn::Vx => f32_bytes(b.vx),
            BubbleColumn::Vy => f32_bytes(b.vy),
            BubbleColumn::Vz => f32_bytes(b.vz),
            BubbleColumn::Radius => f32_bytes(b.radius),
            BubbleColumn::Size => u32_bytes(b.size),
            BubbleColumn::Temp => f32_bytes(b.temp),
            BubbleColumn::Age => f32_bytes(b.age),
            BubbleColumn::Phase => b.phase,
            BubbleColumn::Id => u32_bytes(b.id),
        }
    }

    /// Grid sizes and spacings, container and caps, as JSON (rare data,
    /// copied): `{container, floor, coarse, fine, bubble_cap, dt}`.
    pub fn layout_json(&self) -> String {
        let s = self.sim.scene();
        let (f, c, fine) = (self.sim.floor(), self.sim.surface(), self.sim.fine_surface());
        serde_json::json!({
            "container": { "width": s.container.width, "length": s.container.length, "water_depth": s.container.water_depth },
            "floor": { "nx": f.nx, "nz": f.nz, "dx": f.dx, "dz": f.dz },
            "coarse": { "nx": c.nx, "nz": c.nz, "dx": c.dx, "dz": c.dz },
            "fine": { "nx": fine.nx, "nz": fine.nz, "dx": fine.dx, "dz": fine.dz },
            "bubble_cap": s.bubbles.cap,
            "dt": s.time.dt,
            "stats": STATS_NAMES,
        })
        .to_string()
    }

    /// The scene as JSON (the page's panel edits it and sends TOML back).
    pub fn scene_json(&self) -> String {
        serde_json::to_string(self.sim.scene()).unwrap_or_default()
    }

    /// The scene as TOML, readable by the CLI.
    pub fn scene_toml(&self) -> String {
        self.sim.scene().to_toml_string()
    }

    fn refresh_stats(&mut self) {
        let st = self.sim.stats();
        let t = self.sim.totals();
        self.stats = [
            self.sim.time(),
            st.bubbles_attached as f64,
            st.bubbles_free as f64,
            st.waves as f64,
            st.generated as f64,
            st.skipped as f64,
            st.merges as f64,
            st.detached as f64,
            st.popped as f64,
            st.floor_t.0 as f64,
            st.floor_t.1 as f64,
            st.floor_t.2 as f64,
            st.surface.0 as f64,
            st.surface.1 as f64,
            t.steps as f64,
            t.generated_quanta as f64,
            t.alive_quanta as f64,
            t.popped_quanta as f64,
            t.injected_quanta as f64,
            t.popped_bubbles as f64,
            t.merges as f64,
            t.skipped_generations as f64,
            t.waves_launched as f64,
            t.skipped_waves as f64,
        ];
    }
}

/// The bytes of an f32 slice, native byte order (little-endian on wasm32
/// and x86_64 alike).
pub fn f32_bytes(v: &[f32]) -> &[u8] {
    // SAFETY: f32 has no padding and any byte is a valid u8; the length is
    // the slice's size in bytes and the lifetime is the slice's.
    unsafe { core::slice::from_raw_parts(v.as_ptr().cast::<u8>(), core::mem::size_of_val(v)) }
}

/// The bytes of a u32 slice, native byte order.
pub fn u32_bytes(v: &[u32]) -> &[u8] {
    // SAFETY: as for `f32_bytes`.
    unsafe { core::slice::from_raw_parts(v.as_ptr().cast::<u8>(), core::mem::size_of_val(v)) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_preset_builds_steps_and_packs_texels() {
        let toml = boil_core::presets::PRESETS[0].toml;
        let mut w = WasmSim::from_toml(toml).unwrap();
        w.step(3);
        assert_eq!(w.stats()[14], 3.0);
        let n = w.sim().fine_surface().heights.len();
        let fine_h0 = w.sim().fine_surface().heights[0];
        let texels = w.surface_texels();
        assert_eq!(texels.len(), 4 * n);
        assert_eq!(texels[0].to_bits(), fine_h0.to_bits());
    }

    #[test]
    fn bad_scene_names_the_key() {
        let err = WasmSim::from_toml("[floor]\na = 99\n").err().unwrap();
        assert!(err.to_string().contains("floor.a"), "{err}");
    }

    #[test]
    fn stats_names_match_slots() {
        assert_eq!(STATS_NAMES.len(), STATS_LEN);
        let w = WasmSim::from_toml("").unwrap();
        let layout: serde_json::Value = serde_json::from_str(&w.layout_json()).unwrap();
        assert_eq!(layout["stats"].as_array().unwrap().len(), STATS_LEN);
    }
}
