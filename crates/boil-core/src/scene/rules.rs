//! Rules that tie several keys together, each written once with its text
//! (for the docs and the schema) and its check (for validation). A broken
//! rule's message names the keys, the bound and the values.

use super::heat_source::{HeatSource, MAX_HEAT_SOURCES};
use super::param::{decimal_f64, format_number, round_down};
use super::{Model, PotShape, Scene};

/// Most cells or nodes a grid may have (floor, surface or up-sampled surface):
/// 16.8 million, about 64 MiB of f32.
pub const MAX_GRID_CELLS: u64 = 1 << 24;

/// A condition on several keys.
#[derive(Clone, Copy, Debug)]
pub struct Rule {
    /// The keys it ties together.
    pub keys: &'static [&'static str],
    /// The condition in plain words, with its reason.
    pub text: &'static str,
    check: fn(&Scene, &mut Vec<String>),
}

impl Rule {
    /// Adds a message to `problems` for each way `scene` breaks the rule.
    pub fn check(&self, scene: &Scene, problems: &mut Vec<String>) {
        (self.check)(scene, problems)
    }
}

/// Every rule, checked after the keys' own ranges.
pub const RULES: &[Rule] = &[
    Rule {
        keys: &[
            "heat_sources[].center",
            "heat_sources[].min",
            "heat_sources[].max",
            "container.width",
            "container.length",
            "shape",
        ],
        text: "Every heat source's centre or corners lie inside the pot: x in [0, container.width], z in [0, container.length]; in a round pot, within container.width / 2 of its centre.",
        check: sources_inside,
    },
    Rule {
        keys: &["shape", "container.width", "container.length"],
        text: "A round pot (shape = \"round\") has container.length equal to container.width, its diameter.",
        check: round_is_round,
    },
    Rule {
        keys: &["shape", "model"],
        text: "A round pot needs model = \"calibrated\": the paper's ring waves reflect off the walls by images, which hold in a box only.",
        check: round_needs_calibrated,
    },
    Rule {
        keys: &["heat_sources[].min", "heat_sources[].max"],
        text: "A rectangular element's max is greater than its min on both axes.",
        check: rects_ordered,
    },
    Rule {
        keys: &["heat_sources"],
        text: "At most 64 heat sources.",
        check: source_count,
    },
    Rule {
        keys: &["bubbles.c2", "container.water_depth"],
        text: "bubbles.c2 is below a quarter of container.water_depth, so that a one-quantum bubble fits under the surface with room to rise.",
        check: c2_below_depth,
    },
    Rule {
        keys: &["floor.loss_rate", "time.dt"],
        text: "floor.loss_rate × time.dt is at most 1: one step removes at most the floor's whole excess over floor.t_initial (above 2 the floor's temperature diverges).",
        check: loss_per_step,
    },
    Rule {
        keys: &["floor.nx", "floor.nz"],
        text: "floor.nx × floor.nz is at most 16777216 cells.",
        check: floor_cells,
    },
    Rule {
        keys: &["surface.nx", "surface.nz"],
        text: "surface.nx × surface.nz is at most 16777216 nodes.",
        check: surface_cells,
    },
    Rule {
        keys: &["surface.nx", "surface.nz", "surface.upsample"],
        text: "surface.nx × surface.nz × surface.upsample² (the smooth surface) is at most 16777216 nodes.",
        check: fine_cells,
    },
    Rule {
        keys: &["surface.wave_nodes"],
        text: "surface.wave_nodes is a power of two (16, 32, …, 4096): the calibrated model's cosine transform needs one.",
        check: wave_nodes_power_of_two,
    },
];

fn wave_nodes_power_of_two(s: &Scene, problems: &mut Vec<String>) {
    let n = s.surface.wave_nodes;
    if !n.is_power_of_two() {
        problems.push(format!(
            "surface.wave_nodes must be a power of two (16, 32, 64, 128, 256, 512, 1024, 2048 or 4096), got {n}"
        ));
    }
}

fn round_is_round(s: &Scene, problems: &mut Vec<String>) {
    let (w, l) = (s.container.width, s.container.length);
    if s.shape == PotShape::Round && w != l {
        problems.push(format!(
            "container.length must equal container.width in a round pot (shape = \"round\"; the width is its \
             diameter), got width {w} and length {l}: set both to the diameter, or use shape = \"box\""
        ));
    }
}

fn round_needs_calibrated(s: &Scene, problems: &mut Vec<String>) {
    if s.shape == PotShape::Round && s.model == Model::Paper {
        problems.push(
            "shape = \"round\" needs model = \"calibrated\": the paper's ring waves reflect by images, \
             which hold in a box only; use shape = \"box\" with model = \"paper\""
                .to_string(),
        );
    }
}

fn sources_inside(s: &Scene, problems: &mut Vec<String>) {
    let outline = s.outline();
    if outline.is_round() {
        let [cx, cz] = outline.centre();
        let r = outline.radius();
        let mut inside = |key: String, p: [f32; 2]| {
            if !(p[0].is_finite() && p[1].is_finite() && outline.contains(p[0], p[1])) {
                problems.push(format!(
                    "{key} must be inside the round pot, within {r} of its centre [{cx}, {cz}] \
                     (container.width / 2), got [{}, {}]",
                    p[0], p[1]
                ));
            }
        };
        for (i, src) in s.heat_sources.iter().enumerate() {
            match src {
                HeatSource::Disk { center, .. } => inside(format!("heat_sources[{i}].center"), *center),
                HeatSource::Rect { min, max, .. } => {
                    inside(format!("heat_sources[{i}].min"), *min);
                    inside(format!("heat_sources[{i}].max"), *max);
                    let corners = [[min[0], max[1]], [max[0], min[1]]];
                    for c in corners {
                        inside(format!("heat_sources[{i}]'s corner (from min and max)"), c);
                    }
                }
            }
        }
        return;
    }
    let (w, l) = (s.container.width, s.container.length);
    let mut inside = |key: String, p: [f32; 2]| {
        for (axis, v, hi, side) in [(0, p[0], w, "container.width"), (1, p[1], l, "container.length")] {
            if !(v.is_finite() && (0.0..=hi).contains(&v)) {
                problems
                    .push(format!("{key}[{axis}] must be inside the pot, in [0, {hi}] ({side}), got {v}"));
            }
        }
    };
    for (i, src) in s.heat_sources.iter().enumerate() {
        match src {
            HeatSource::Disk { center, .. } => inside(format!("heat_sources[{i}].center"), *center),
            HeatSource::Rect { min, max, .. } => {
                inside(format!("heat_sources[{i}].min"), *min);
                inside(format!("heat_sources[{i}].max"), *max);
            }
        }
    }
}

fn rects_ordered(s: &Scene, problems: &mut Vec<String>) {
    for (i, src) in s.heat_sources.iter().enumerate() {
        if let HeatSource::Rect { min, max, .. } = src {
            if !(max[0] > min[0] && max[1] > min[1]) {
                problems.push(format!(
                    "heat_sources[{i}].max must be greater than heat_sources[{i}].min on both axes, got min {min:?} max {max:?}"
                ));
            }
        }
    }
}

fn source_count(s: &Scene, problems: &mut Vec<String>) {
    if s.heat_sources.len() > MAX_HEAT_SOURCES {
        problems
            .push(format!("heat_sources: at most {MAX_HEAT_SOURCES} sources, got {}", s.heat_sources.len()));
    }
}

fn c2_below_depth(s: &Scene, problems: &mut Vec<String>) {
    let (c2, depth) = (s.bubbles.c2, s.container.water_depth);
    if c2.is_finite() && depth.is_finite() && 4.0 * c2 >= depth {
        problems
            .push(format!("bubbles.c2 must be below a quarter of container.water_depth ({depth}), got {c2}"));
    }
}

fn loss_per_step(s: &Scene, problems: &mut Vec<String>) {
    let (k, dt) = (decimal_f64(s.floor.loss_rate), decimal_f64(s.time.dt));
    let product = s.floor.loss_rate as f64 * s.time.dt as f64;
    if product.is_finite() && product > 1.0 {
        problems.push(format!(
            "floor.loss_rate × time.dt must be at most 1 (a step may remove at most the floor's whole excess \
             over floor.t_initial; above 2 the floor's temperature diverges), got {} × {} = {}: \
             lower floor.loss_rate to at most {} or time.dt to at most {}",
            format_number(k),
            format_number(dt),
            format_number(round_down(k * dt, 4)),
            format_number(round_down(1.0 / dt, 3)),
            format_number(round_down(1.0 / k, 3)),
        ));
    }
}

fn cells(key: &str, nx: u32, nz: u32, what: &str, problems: &mut Vec<String>) {
    let n = nx as u64 * nz as u64;
    if n > MAX_GRID_CELLS {
        problems.push(format!("{key} must be at most {MAX_GRID_CELLS} {what}, got {n}"));
    }
}

fn floor_cells(s: &Scene, problems: &mut Vec<String>) {
    cells("floor.nx × floor.nz", s.floor.nx, s.floor.nz, "cells", problems);
}

fn surface_cells(s: &Scene, problems: &mut Vec<String>) {
    cells("surface.nx × surface.nz", s.surface.nx, s.surface.nz, "nodes", problems);
}

fn fine_cells(s: &Scene, problems: &mut Vec<String>) {
    let (sf, up) = (&s.surface, s.surface.upsample);
    cells(
        "surface.nx × surface.nz × surface.upsample²",
        sf.nx.saturating_mul(up),
        sf.nz.saturating_mul(up),
        "nodes",
        problems,
    );
}
