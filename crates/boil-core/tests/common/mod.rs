//! Helpers shared by the integration tests.
#![allow(dead_code)]

use boil_core::{Scene, Simulation};

/// The built-in preset `name`.
pub fn preset(name: &str) -> Scene {
    boil_core::presets::get(name).expect("preset exists").expect("preset is valid")
}

/// Every bit of the state a front end can see, as one vector of words.
pub fn fingerprint(sim: &Simulation) -> Vec<u32> {
    let mut v = Vec::new();
    let b = sim.bubbles();
    for col in [b.x, b.y, b.z, b.vx, b.vy, b.vz, b.radius, b.temp, b.age] {
        v.extend(col.iter().map(|x| x.to_bits()));
    }
    v.extend_from_slice(b.size);
    v.extend_from_slice(b.id);
    v.extend(b.phase.iter().map(|&p| p as u32));
    let w = sim.waves();
    for col in [w.x, w.z, w.tau, w.height, w.width, w.radius] {
        v.extend(col.iter().map(|x| x.to_bits()));
    }
    v.extend(sim.floor().temperature.iter().map(|x| x.to_bits()));
    v.extend(sim.surface().heights.iter().map(|x| x.to_bits()));
    let fine = sim.fine_surface();
    v.extend(fine.heights.iter().map(|x| x.to_bits()));
    v.extend(fine.normals.unwrap_or(&[]).iter().map(|x| x.to_bits()));
    v
}

/// Steps `sim` `n` times.
pub fn steps(sim: &mut Simulation, n: usize) {
    for _ in 0..n {
        sim.step();
    }
}
