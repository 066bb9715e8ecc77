//! A pebble launches a wave as a popping bubble does, and only inside the
//! container; the last step's stats see it at once.

use boil_core::{Scene, Simulation};

#[test]
fn a_pebble_launches_one_wave_that_moves_the_surface() {
    let mut sim = Simulation::new(Scene::default()).unwrap();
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
    let mut sim = Simulation::new(Scene::default()).unwrap();
    assert!(!sim.drop_pebble(-0.01, 0.1, 300));
    assert!(!sim.drop_pebble(0.1, 0.5, 300));
    assert!(!sim.drop_pebble(f32::NAN, 0.1, 300));
    assert!(!sim.drop_pebble(0.1, 0.1, 0));
    assert_eq!(sim.waves().len(), 0);
}

#[test]
fn the_wave_cap_is_counted() {
    let mut scene = Scene::default();
    scene.waves.cap = 2;
    let mut sim = Simulation::new(scene).unwrap();
    assert!(sim.drop_pebble(0.1, 0.1, 50));
    assert!(sim.drop_pebble(0.1, 0.1, 50));
    assert!(!sim.drop_pebble(0.1, 0.1, 50));
    assert_eq!(sim.totals().skipped_waves, 1);
}
