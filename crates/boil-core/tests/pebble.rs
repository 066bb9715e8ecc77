//! A pebble launches a wave as a popping bubble does, and only inside the
//! container; the last step's stats see it at once. In the calibrated
//! model it digs a cavity into the surface's modes instead.

use boil_core::scene::Model;
use boil_core::{Scene, Simulation};

fn paper() -> Scene {
    Scene { model: Model::Paper, shape: boil_core::scene::PotShape::Box, ..Scene::default() }
}

#[test]
fn a_pebble_launches_one_wave_that_moves_the_surface() {
    let mut sim = Simulation::new(paper()).unwrap();
    assert!(sim.drop_pebble(0.12, 0.12, 300));
    assert_eq!(sim.waves().len(), 1);
    assert_eq!(sim.stats().waves, 1, "stats must count the new wave before the next step");
    assert_eq!(sim.totals().waves_launched, 1);
    for _ in 0..10 {
        sim.step();
    }
    let (lo, hi) = sim.stats().surface;
    assert!(hi > 0.0 && lo < 0.0, "a ring has a crest and a trough, got {lo}..{hi}");
}

#[test]
fn pebbles_outside_the_water_or_of_no_size_are_refused() {
    for mut scene in [paper(), Scene::default()] {
        // No heat: the calibrated plume would lift the level's dome.
        scene.heat_sources.clear();
        // A corner of the square around a round pot is outside its wall.
        let round = scene.outline().is_round();
        assert_eq!(Simulation::new(scene.clone()).unwrap().drop_pebble(0.01, 0.01, 300), !round);
        let mut sim = Simulation::new(scene).unwrap();
        assert!(!sim.drop_pebble(-0.01, 0.1, 300));
        assert!(!sim.drop_pebble(0.1, 0.5, 300));
        assert!(!sim.drop_pebble(f32::NAN, 0.1, 300));
        assert!(!sim.drop_pebble(0.1, 0.1, 0));
        assert_eq!(sim.waves().len(), 0);
        assert_eq!(sim.totals().waves_launched, 0);
        sim.step();
        assert_eq!(sim.stats().surface, (0.0, 0.0), "nothing moved the surface");
    }
}

#[test]
fn a_calibrated_pebble_rings_the_surface_with_no_wave_particle() {
    let mut scene = Scene::default();
    scene.heat_sources.clear();
    let mut sim = Simulation::new(scene).unwrap();
    sim.step();
    assert_eq!(sim.stats().surface, (0.0, 0.0), "still water is still");
    assert!(sim.drop_pebble(0.12, 0.12, 300));
    assert_eq!((sim.waves().len(), sim.totals().waves_launched), (0, 1));
    sim.step();
    let (lo, hi) = sim.stats().surface;
    // The cavity of a 6.7 mm sphere: a dip of about 4 mm; the water it
    // displaced lifts the rest of the round pot by its volume over the area
    // inside the wall, 28 µm.
    let lift = 4.0 / 3.0 * std::f32::consts::PI * 6.694e-3f32.powi(3) / (std::f32::consts::PI * 0.12 * 0.12);
    assert!(lo < -2e-3 && (hi - lift).abs() < 0.1 * lift, "the fresh cavity, got {lo}..{hi}");
    for _ in 0..10 {
        sim.step();
    }
    let (lo, hi) = sim.stats().surface;
    assert!(hi > 1e-5 && lo < -1e-5, "a ring has crests and troughs, got {lo}..{hi}");
}

#[test]
fn the_wave_cap_is_counted() {
    let mut scene = paper();
    scene.waves.cap = 2;
    let mut sim = Simulation::new(scene).unwrap();
    assert!(sim.drop_pebble(0.1, 0.1, 50));
    assert!(sim.drop_pebble(0.1, 0.1, 50));
    assert!(!sim.drop_pebble(0.1, 0.1, 50));
    assert_eq!(sim.totals().skipped_waves, 1);
}
