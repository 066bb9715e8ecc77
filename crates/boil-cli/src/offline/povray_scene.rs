//! POV-Ray 3.7 scene files: the shared include (`boil_static.inc`, the pot,
//! stove, light, environment and materials), the per-render include
//! (`boil_scene.inc`: this scene's dimensions, heat sources and quality) and
//! one small file per frame with only what changes: the surface height field
//! and the bubbles.

use super::heightfield::{self, HeightImage};
use super::quality::Quality;
use super::snapshot::Snapshot;
use boil_core::{HeatSource, Scene};
use std::fmt::Write;

/// The shared include, written once per render as `boil_static.inc`.
pub const STATIC_INC: &str = include_str!("../../assets/boil_static.inc");
/// File name of the shared include.
pub const STATIC_NAME: &str = "boil_static.inc";
/// File name of the per-render include.
pub const SCENE_NAME: &str = "boil_scene.inc";

/// The per-render include: declarations the static include needs, then the
/// static include itself.
pub fn scene_include(scene: &Scene, quality: Quality) -> String {
    let c = &scene.container;
    let mut s = String::new();
    let _ = writeln!(s, "// boil: scene {:?}, quality {quality}. Written by `boil render`.", scene.name);
    let _ = writeln!(s, "#declare Boil_W = {};", c.width);
    let _ = writeln!(s, "#declare Boil_L = {};", c.length);
    let _ = writeln!(s, "#declare Boil_Depth = {};", c.water_depth);
    let _ = writeln!(s, "#declare Boil_Quality = {};", quality.sdl_level());
    let _ = writeln!(s, "#declare Boil_Heat_Region = {};", heat_region(&scene.heat_sources));
    let _ = writeln!(s, "#include \"{STATIC_NAME}\"");
    s
}

/// The heat sources' footprint as one object spanning y ∈ \[−1, 1\].
fn heat_region(sources: &[HeatSource]) -> String {
    let parts: Vec<String> = sources
        .iter()
        .map(|h| match h {
            HeatSource::Disk { center, radius, .. } => {
                format!(
                    "cylinder {{ <{}, -1, {}>, <{}, 1, {}>, {} }}",
                    center[0], center[1], center[0], center[1], radius
                )
            }
            HeatSource::Rect { min, max, .. } => {
                format!("box {{ <{}, -1, {}>, <{}, 1, {}> }}", min[0], min[1], max[0], max[1])
            }
        })
        .collect();
    match parts.len() {
        // No source: an empty footprint far below the stove.
        0 => "sphere { <0, -100, 0>, 1e-6 }".into(),
        1 => parts[0].clone(),
        _ => format!("merge {{ {} }}", parts.join(" ")),
    }
}

/// One frame's scene file, referring to its height image by file name.
pub fn frame_sdl(snap: &Snapshot, height_file: &str, img: &HeightImage) -> String {
    let (scale, tr) = heightfield::placement(snap, img);
    let mut s = String::with_capacity(256 + 48 * snap.bubbles.len());
    s.push_str("#version 3.7;\n");
    let _ = writeln!(s, "// boil: frame {} at t = {:.6} s.", snap.index, snap.time);
    let _ = writeln!(s, "#include \"{SCENE_NAME}\"");
    let box_top = tr[1] + 0.5 * (0.1 / 1.2) * scale[1];
    let _ = writeln!(
        s,
        "Boil_Water(\"{height_file}\", <{}, {}, {}>, <{}, {}, {}>, {})",
        scale[0], scale[1], scale[2], tr[0], tr[1], tr[2], box_top
    );
    write_bubbles(&mut s, snap);
    s
}

fn write_bubbles(s: &mut String, snap: &Snapshot) {
    let spheres: Vec<String> = snap
        .bubbles
        .iter()
        .filter(|b| b.radius > 0.0 && b.radius.is_finite())
        .map(|b| format!("sphere{{<{:.6},{:.6},{:.6}>,{:.6}}}", b.p[0], b.p[1], b.p[2], b.radius))
        .collect();
    match spheres.len() {
        0 => {}
        1 => {
            let _ = writeln!(s, "Boil_Bubbles({})", spheres[0]);
        }
        _ => {
            s.push_str("Boil_Bubbles(union {\n");
            for sp in &spheres {
                s.push_str(sp);
                s.push('\n');
            }
            s.push_str("})\n");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::offline::snapshot::BubbleRec;

    #[test]
    fn heat_region_covers_each_source_shape() {
        assert!(heat_region(&[]).contains("-100"));
        let one = heat_region(&[HeatSource::Disk { center: [0.1, 0.2], radius: 0.05, power: 1.0 }]);
        assert!(one.starts_with("cylinder") && one.contains("0.05"));
        let two = heat_region(&[
            HeatSource::Disk { center: [0.1, 0.2], radius: 0.05, power: 1.0 },
            HeatSource::Rect { min: [0.0, 0.0], max: [0.1, 0.1], power: 1.0 },
        ]);
        assert!(two.starts_with("merge") && two.contains("box"));
    }

    #[test]
    fn frame_holds_the_surface_and_one_sphere_per_bubble() {
        let mut snap = Snapshot {
            index: 3,
            time: 0.1,
            width: 0.2,
            length: 0.2,
            depth: 0.1,
            round: false,
            nx: 4,
            nz: 4,
            heights: vec![0.0; 16],
            normals: vec![0.0; 48],
            bubbles: Vec::new(),
            spray: Vec::new(),
        };
        let img = heightfield::encode(&snap).unwrap();
        let empty = frame_sdl(&snap, "f.png", &img);
        assert!(empty.contains("Boil_Water(\"f.png\"") && !empty.contains("sphere"));
        let b =
            BubbleRec { p: [0.1, 0.05, 0.1], v: [0.0, 0.25, 0.0], radius: 0.002, size: 3, phase: 1, id: 0 };
        snap.bubbles = vec![b, BubbleRec { id: 1, ..b }];
        let two = frame_sdl(&snap, "f.png", &img);
        assert_eq!(two.matches("sphere{").count(), 2);
        assert!(two.contains("Boil_Bubbles(union {") && two.starts_with("#version 3.7;\n// boil: frame 3"));
    }
}
