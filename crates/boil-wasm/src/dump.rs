//! A simulation state as named byte sections, for comparing the native core
//! with the wasm module bit for bit (`web/tests/wasm-native.test.mjs`
//! builds the same sections from the module's typed-array views).
//!
//! Sections, in order, each the raw little-endian bytes of its column:
//! `stats` (f64 × STATS_LEN), `coarse_heights`, `fine_heights`,
//! `fine_normals`, `floor_temperature` (f32), then the bubble columns
//! `bubble_x` … `bubble_id` in [`BubbleColumn`] order, then the wave columns
//! `wave_x`, `wave_z`, `wave_size` (u32), `wave_tau`, `wave_height`,
//! `wave_width`, `wave_radius`.
//!
//! File format of [`write_sections`]: per section, a line
//! `name byte_length\n` followed by the bytes.

use crate::handle::{f32_bytes, u32_bytes, BubbleColumn, WasmSim};

/// Names of the bubble columns in the dump, in [`BubbleColumn`] order.
pub const BUBBLE_SECTIONS: [&str; 12] = [
    "bubble_x",
    "bubble_y",
    "bubble_z",
    "bubble_vx",
    "bubble_vy",
    "bubble_vz",
    "bubble_radius",
    "bubble_size",
    "bubble_temp",
    "bubble_age",
    "bubble_phase",
    "bubble_id",
];

/// The state of `w` as (name, bytes) sections.
pub fn sections(w: &WasmSim) -> Vec<(&'static str, Vec<u8>)> {
    let s = w.sim();
    let stats: Vec<u8> = w.stats().iter().flat_map(|v| v.to_le_bytes()).collect();
    let mut out = vec![
        ("stats", stats),
        ("coarse_heights", f32_bytes(s.surface().heights).to_vec()),
        ("fine_heights", f32_bytes(s.fine_surface().heights).to_vec()),
        ("fine_normals", f32_bytes(s.fine_surface().normals.unwrap_or(&[])).to_vec()),
        ("floor_temperature", f32_bytes(s.floor().temperature).to_vec()),
    ];
    for (name, col) in BUBBLE_SECTIONS.iter().zip(BubbleColumn::ALL) {
        out.push((name, w.bubble_column(col).to_vec()));
    }
    let v = s.waves();
    out.push(("wave_x", f32_bytes(v.x).to_vec()));
    out.push(("wave_z", f32_bytes(v.z).to_vec()));
    out.push(("wave_size", u32_bytes(v.size).to_vec()));
    out.push(("wave_tau", f32_bytes(v.tau).to_vec()));
    out.push(("wave_height", f32_bytes(v.height).to_vec()));
    out.push(("wave_width", f32_bytes(v.width).to_vec()));
    out.push(("wave_radius", f32_bytes(v.radius).to_vec()));
    out
}

/// Writes sections in the format described in the module doc.
pub fn write_sections(out: &mut impl std::io::Write, sections: &[(&str, Vec<u8>)]) -> std::io::Result<()> {
    for (name, bytes) in sections {
        writeln!(out, "{name} {}", bytes.len())?;
        out.write_all(bytes)?;
    }
    Ok(())
}
