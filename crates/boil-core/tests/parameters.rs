//! The parameter registry is the one source of truth: the structs, their
//! defaults, serde, `boil scene show`, docs/parameters.md and the restart
//! flags all agree with it, and every key's range is safe to use.

use boil_core::scene::{self, Kind, ParamSpec, HEAT_SOURCE_PARAMS, MEMORY_LIMIT, PARAMS, SECTIONS};
use boil_core::{presets, HeatSource, Scene, Simulation};
use std::collections::BTreeSet;

#[test]
fn docs_parameters_md_is_the_registrys_markdown() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/parameters.md");
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    let generated = scene::markdown();
    if on_disk != generated {
        let line = on_disk.lines().zip(generated.lines()).position(|(a, b)| a != b);
        panic!(
            "docs/parameters.md differs from the registry (first at line {}); regenerate it with \
             `boil scene params --markdown > docs/parameters.md`",
            line.map_or("end".into(), |l| (l + 1).to_string())
        );
    }
}

/// Every (dotted) key serde writes for `scene`, heat sources and text aside.
fn serde_keys(scene: &Scene) -> BTreeSet<String> {
    let v = toml::Value::try_from(scene).unwrap();
    let mut keys = BTreeSet::new();
    for (k, v) in v.as_table().unwrap() {
        match v {
            toml::Value::Table(t) => keys.extend(t.keys().map(|f| format!("{k}.{f}"))),
            toml::Value::Array(_) | toml::Value::String(_) => {}
            _ => {
                keys.insert(k.clone());
            }
        }
    }
    keys
}

#[test]
fn the_registry_names_every_field_once_with_the_structs_default() {
    let keys: Vec<&str> = PARAMS.iter().map(|p| p.key).collect();
    let unique: BTreeSet<String> = keys.iter().map(|k| k.to_string()).collect();
    assert_eq!(unique.len(), keys.len(), "a key is listed twice");
    assert_eq!(unique, serde_keys(&Scene::default()), "registry and Scene fields differ");
    let d = Scene::default();
    for p in PARAMS {
        let v = d.get(p.key).unwrap();
        assert_eq!(v.to_bits(), p.default.to_bits(), "{}: struct default {v}, registry {}", p.key, p.default);
        assert!(p.check(p.key, p.default).is_ok(), "{}: the default is outside the range", p.key);
    }
    let sections: BTreeSet<&str> =
        PARAMS.iter().filter_map(|p| p.key.split_once('.')).map(|(s, _)| s).collect();
    assert_eq!(sections, SECTIONS.iter().map(|s| s.key).collect());
}

#[test]
fn every_entry_has_plain_words_and_a_sound_range() {
    for p in PARAMS.iter().chain(HEAT_SOURCE_PARAMS) {
        assert!(!p.label.is_empty() && !p.help.is_empty(), "{}", p.key);
        assert!(!p.help.contains('\n') && p.help.ends_with('.'), "{}: help must be one sentence line", p.key);
        assert!(p.min < p.max, "{}", p.key);
        if let Some(s) = p.slider() {
            // Slider ends are decimals; the range's ends are f32 values widened.
            let inside = |v: f64| p.check(p.key, v).is_ok();
            assert!(s.min < s.max && inside(s.min) && inside(s.max), "{}: slider {s:?}", p.key);
            assert!(!s.log || s.min > 0.0, "{}", p.key);
        }
    }
}

fn bits(s: &Scene) -> Vec<u64> {
    PARAMS.iter().map(|p| s.get(p.key).unwrap().to_bits()).collect()
}

fn round_trip(s: &Scene) {
    for text in [s.to_toml_string(), s.to_toml_annotated()] {
        let back = Scene::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(&back, s, "{text}");
        assert_eq!(bits(&back), bits(s));
    }
}

#[test]
fn scene_show_reads_back_as_the_same_scene() {
    for p in presets::PRESETS {
        round_trip(&Scene::from_toml_str(p.toml).unwrap());
    }
    let mut s = Scene::default();
    s.heat_sources.clear();
    s.name = "quote \" and \\ back".into();
    round_trip(&s);
    s.heat_sources = vec![
        HeatSource::Rect { min: [0.05, 0.06], max: [0.2, 0.1], power: 333.3 },
        HeatSource::Disk { center: [0.05, 0.2], radius: 0.03, power: 1e3 },
    ];
    s.time.dt = 1.0 / 48.0;
    s.bubbles.c1 = 1.234_567e9;
    s.seed = 9_007_199_254_740_991;
    round_trip(&s);
}

#[test]
fn scene_show_prints_numbers_as_written_and_help_above_each_key() {
    let text = presets::get("default").unwrap().unwrap().to_toml_annotated();
    assert!(text.contains("\nwidth = 0.24\n"), "{text}");
    assert!(text.contains("\nc1 = 8e8\n"), "{text}");
    assert!(!text.contains("0.2399999"), "{text}");
    let lines: Vec<&str> = text.lines().collect();
    let mut section = "";
    let mut shown = BTreeSet::new();
    for (i, l) in lines.iter().enumerate() {
        if let Some(t) = l.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            section = t;
        }
        let Some((field, _)) = l.split_once(" = ") else { continue };
        let key = if section.is_empty() { field.to_string() } else { format!("{section}.{field}") };
        if let Some(p) = PARAMS.iter().find(|p| p.key == key) {
            assert!(
                lines[i - 1].starts_with("# ") && lines[i - 1].contains(p.help),
                "{key}: {}",
                lines[i - 1]
            );
            shown.insert(key);
        }
    }
    assert_eq!(shown.len(), PARAMS.len(), "every key is shown with its help");
}

/// A value for `p` other than its default, inside its range.
fn another_value(p: &ParamSpec) -> f64 {
    match p.kind {
        Kind::Integer if p.default < p.max => p.default + 1.0,
        Kind::Integer => p.default - 1.0,
        _ if p.default == 0.0 => p.min + (p.max - p.min) / 1000.0,
        _ if p.default * 1.5 <= p.max => p.default * 1.5,
        _ => p.default * 0.9,
    }
}

#[test]
fn restart_flags_cover_every_key_a_live_change_refuses() {
    for p in PARAMS {
        let mut sim = Simulation::new(Scene::default()).unwrap();
        let mut s = Scene::default();
        assert!(s.set(p.key, another_value(p)));
        if s.validate().is_err() {
            continue;
        }
        if let Err(e) = sim.set_scene(s) {
            assert!(p.restart, "{} is refused live ({e}) but not marked restart", p.key);
        }
    }
}

/// The smallest and largest values `p` allows.
fn bounds(p: &ParamSpec) -> [f64; 2] {
    let low = match (p.kind, p.min_exclusive) {
        (Kind::Real, true) => f32::from_bits((p.min as f32).to_bits() + 1) as f64,
        _ => p.min,
    };
    [low, p.max]
}

#[test]
fn every_key_at_either_end_of_its_range_keeps_the_state_finite() {
    let mut base = Scene::default();
    (base.floor.nx, base.floor.nz, base.surface.nx, base.surface.nz, base.surface.upsample) =
        (32, 32, 32, 32, 2);
    base.surface.wave_nodes = 32;
    (base.floor.t_initial, base.floor.t_noise) = (99.5, 0.5);
    let budget = 4 * base.estimate().work_per_step();
    let mut tried = 0;
    for p in PARAMS {
        for v in bounds(p) {
            let mut s = base.clone();
            s.set(p.key, v);
            if s.check(Some(MEMORY_LIMIT)).is_err() || s.estimate().work_per_step() > budget {
                continue;
            }
            tried += 1;
            // A model may refuse what the key ranges allow (the calibrated
            // liquid's transport bound); it must say so, naming the key.
            let mut sim = match Simulation::new(s) {
                Ok(sim) => sim,
                Err(e) => {
                    assert!(
                        e.to_string().contains(p.key),
                        "{} = {v} is refused without naming it: {e}",
                        p.key
                    );
                    continue;
                }
            };
            let finite = |xs: &[f32]| xs.iter().all(|x| x.is_finite());
            for _ in 0..150 {
                if let Err(e) = sim.try_step() {
                    panic!("{} = {v}: {e}", p.key);
                }
                let b = sim.bubbles();
                assert!(
                    finite(sim.floor().temperature)
                        && finite(sim.fine_surface().heights)
                        && finite(b.y)
                        && finite(b.radius)
                        && finite(sim.waves().height),
                    "{} = {v}: the state is no longer finite at t = {} s",
                    p.key,
                    sim.time()
                );
            }
        }
    }
    assert!(tried >= PARAMS.len(), "only {tried} of the ends were tried");
}
