//! Bad scenes are refused with a message that names the key and its range.

use boil_core::{Scene, Simulation};

fn err(toml: &str) -> String {
    match Scene::from_toml_str(toml) {
        Ok(_) => panic!("accepted a bad scene:\n{toml}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn unknown_keys_are_named() {
    let e = err("[floor]\ntemperature = 3\n");
    assert!(e.contains("temperature"), "{e}");
    let e = err("colour = \"blue\"\n");
    assert!(e.contains("colour"), "{e}");
    let e = err(
        "[[heat_sources]]\nshape = \"disk\"\ncenter = [0.1, 0.1]\nradius = 0.05\npower = 100\nglow = 1\n",
    );
    assert!(e.contains("glow"), "{e}");
}

#[test]
fn unknown_heat_source_shapes_are_named() {
    let e = err("[[heat_sources]]\nshape = \"triangle\"\n");
    assert!(e.contains("triangle") && e.contains("disk") && e.contains("rect"), "{e}");
}

#[test]
fn nan_negative_and_absurd_values_name_their_key_and_range() {
    for (toml, key) in [
        ("[time]\ndt = nan\n", "time.dt"),
        ("[bubbles]\nc2 = -0.001\n", "bubbles.c2"),
        ("[container]\nwater_depth = 0\n", "container.water_depth"),
        ("[floor]\nt_gen = inf\n", "floor.t_gen"),
        ("[floor]\na = 1000\n", "floor.a"),
        ("[surface]\nupsample = 0\n", "surface.upsample"),
        ("[waves]\nreflection_order = 9\n", "waves.reflection_order"),
        ("[bubbles]\ncap = 0\n", "bubbles.cap"),
    ] {
        let e = err(toml);
        assert!(e.contains(key), "message for {key} does not name it: {e}");
        assert!(
            (e.contains('[') || e.contains('(')) && e.contains(']'),
            "message for {key} gives no range: {e}"
        );
    }
}

#[test]
fn absurd_grids_are_refused_before_allocating() {
    let e = err("[surface]\nnx = 4096\nnz = 4096\nupsample = 16\n");
    assert!(e.contains("surface.nx × surface.nz × surface.upsample²"), "{e}");
    let e = err("[floor]\nnx = 100000\n");
    assert!(e.contains("floor.nx"), "{e}");
}

#[test]
fn wrong_types_and_negative_integers_are_refused() {
    let e = err("[floor]\nnx = -3\n");
    assert!(e.contains("nx"), "{e}");
    let e = err("seed = \"one\"\n");
    assert!(e.contains("seed"), "{e}");
    let e = err("[floor\n");
    assert!(e.contains("line 1") || e.contains("TOML"), "{e}");
}

#[test]
fn heat_sources_must_lie_in_the_container() {
    let e = err("shape = \"box\"\n[[heat_sources]]\nshape = \"disk\"\ncenter = [5.0, 0.1]\nradius = 0.05\npower = 100\n");
    assert!(e.contains("heat_sources[0].center[0]"), "{e}");
    // In a round pot: within its radius of the axis, even inside the square around it.
    let e = err("[[heat_sources]]\nshape = \"disk\"\ncenter = [0.01, 0.01]\nradius = 0.005\npower = 100\n");
    assert!(e.contains("heat_sources[0].center") && e.contains("round pot"), "{e}");
    let e = err("[[heat_sources]]\nshape = \"rect\"\nmin = [0.2, 0.1]\nmax = [0.1, 0.2]\npower = 100\n");
    assert!(e.contains("heat_sources[0].max"), "{e}");
}

#[test]
fn a_round_pot_is_round_and_runs_the_calibrated_model() {
    let e = err("shape = \"round\"\n[container]\nwidth = 0.3\nlength = 0.2\n");
    assert!(
        e.contains("container.length must equal container.width") && e.contains("shape = \"box\""),
        "{e}"
    );
    let e = err("model = \"paper\"\nshape = \"round\"\n");
    assert!(e.contains("needs model = \"calibrated\""), "{e}");
    let e = err("shape = \"oval\"\n");
    assert!(e.contains("shape") && e.contains("round") && e.contains("box"), "{e}");
    assert!(Scene::from_toml_str("shape = \"box\"\n[container]\nwidth = 0.3\nlength = 0.2\n").is_ok());
}

#[test]
fn several_problems_are_reported_together() {
    let e = err("[time]\ndt = -1\n[bubbles]\nc1 = nan\n");
    assert!(e.contains("time.dt") && e.contains("bubbles.c1"), "{e}");
}

#[test]
fn a_scene_round_trips_through_toml() {
    let scene = Scene::default();
    let back = Scene::from_toml_str(&scene.to_toml_string()).unwrap();
    assert_eq!(scene, back);
}

#[test]
fn simulation_new_validates_too() {
    let mut scene = Scene::default();
    scene.time.dt = f32::NAN;
    let e = Simulation::new(scene).unwrap_err().to_string();
    assert!(e.contains("time.dt"), "{e}");
}

#[test]
fn live_changes_refuse_a_new_container() {
    let mut sim = Simulation::new(Scene::default()).unwrap();
    let mut s = Scene::default();
    s.heat_sources[0].set_power(0.0);
    sim.set_scene(s.clone()).unwrap();
    s.container.water_depth = 0.2;
    let e = sim.set_scene(s).unwrap_err().to_string();
    assert!(e.contains("container"), "{e}");
}

#[test]
fn type_errors_inside_heat_sources_name_the_element_and_field() {
    let disk = "[[heat_sources]]\nshape = \"disk\"\ncenter = [0.1, 0.1]\nradius = 0.05\npower = 100\n";
    for (toml, names) in [
        (
            "[[heat_sources]]\nshape = \"disk\"\ncenter = [0.1]\nradius = 0.05\npower = 100\n".to_string(),
            ["heat_sources[0].center", "two numbers"],
        ),
        (format!("{disk}[[heat_sources]]\nshape = \"rect\"\nmin = [0, 0]\nmax = [0.1, 0.1]\npower = \"lots\"\n"), [
            "heat_sources[1].power",
            "must be a number",
        ]),
        (format!("{disk}{}", disk.replace("radius = 0.05\n", "")), ["heat_sources[1].radius", "missing"]),
        ("[[heat_sources]]\nshape = \"disk\"\ncenter = [0.1, \"x\"]\nradius = 0.05\npower = 1\n".into(), [
            "heat_sources[0].center[1]",
            "must be a number",
        ]),
    ] {
        let e = err(&toml);
        for n in names {
            assert!(e.contains(n), "{n} missing from: {e}");
        }
        assert!(!e.contains("invalid length"), "{e}");
    }
}

#[test]
fn unstable_combinations_name_both_keys_and_the_bound() {
    let e = err("[time]\ndt = 0.03\n[floor]\nloss_rate = 100\n");
    assert!(e.contains("floor.loss_rate × time.dt must be at most 1") && e.contains("100 × 0.03"), "{e}");
    let e = err("[waves]\ntau_0 = 1e-38\n");
    assert!(e.contains("waves.tau_0") && e.contains("[1e-4, 10]"), "{e}");
}

#[test]
fn the_built_in_scenes_validate_unchanged_and_fit_the_size_limit() {
    for p in boil_core::presets::PRESETS {
        let s = Scene::from_toml_with_limit(p.toml, Some(boil_core::scene::MEMORY_LIMIT));
        assert!(s.is_ok(), "{}: {}", p.name, s.unwrap_err());
    }
}

#[test]
fn a_scene_too_large_is_refused_with_the_keys_that_drive_its_size() {
    // The paper's model: surface.nx and nz set its surface grid.
    let big =
        "model = \"paper\"\n[container]\nwidth = 100.0\nlength = 100.0\n[floor]\nnx = 4096\nnz = 4096\n\
               [surface]\nnx = 4096\nnz = 4096\n";
    let e = Scene::from_toml_with_limit(big, Some(boil_core::scene::MEMORY_LIMIT)).unwrap_err().to_string();
    for k in
        ["estimated memory", "2 GiB", "surface.nx × surface.nz × surface.upsample²", "floor.nx × floor.nz"]
    {
        assert!(e.contains(k), "{k} missing from: {e}");
    }
    // Within every range and grid limit, but 20 million bubbles of room.
    let many = "[bubbles]\ncap = 20000000\n";
    assert!(Scene::from_toml_str(many).is_ok());
    let e = Scene::from_toml_with_limit(many, Some(boil_core::scene::MEMORY_LIMIT)).unwrap_err().to_string();
    assert!(e.contains("bubbles.cap") && e.contains("estimated memory"), "{e}");
}
