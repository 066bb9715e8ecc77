//! The round pot: its wall reflects the surface's waves back to the centre,
//! keeps the water's level and still water still; the floor, the sites and
//! the bubbles stay inside it; the water holds the cylinder's heat.

use boil_core::calibrated::ripples::Ripples;
use boil_core::physics::capillary::WaveMedium;
use boil_core::physics::water::Liquid;
use boil_core::scene::{Outline, PotShape};
use boil_core::{Scene, Simulation};

const R: f32 = 0.12;

fn round() -> Outline {
    Outline { shape: PotShape::Round, width: 2.0 * R, length: 2.0 * R }
}

/// Shallow water (5 mm) under long waves: nearly without dispersion, at
/// c = √(g h) = 0.22 m/s, so a ring keeps its shape to the wall and back.
fn shallow() -> WaveMedium {
    let l = Liquid::at(100.0);
    WaveMedium::new(l.sigma, l.rho, l.nu(), 0.005)
}

/// Root mean square height within `r` of the centre \[m\].
fn centre_rms(w: &Ripples, r: f32) -> f64 {
    let (mut sum, mut n) = (0.0, 0);
    for iz in 0..w.nz {
        for ix in 0..w.nx {
            let (x, z) = ((ix as f32 + 0.5) * w.dx - R, (iz as f32 + 0.5) * w.dz - R);
            if x * x + z * z <= r * r {
                sum += (w.heights()[iz * w.nx + ix] as f64).powi(2);
                n += 1;
            }
        }
    }
    (sum / n as f64).sqrt()
}

#[test]
fn a_ring_launched_at_the_centre_comes_back_to_the_centre() {
    let dt = 1.0 / 240.0;
    let mut w = Ripples::new(2.0 * R, 2.0 * R, 128, 128, shallow(), dt).unwrap().with_wall(&round());
    w.dig(R, R, 2e-7, 8e-3);
    w.step();
    let c = (9.81f64 * 0.005).sqrt();
    let round_trip = 2.0 * R as f64 / c;
    let (mut at_wall, mut back, mut series) = (0.0f64, 0.0f64, Vec::new());
    let steps = (1.3 * round_trip / dt) as usize;
    for k in 1..=steps {
        w.step();
        let t = k as f64 * dt;
        let rms = centre_rms(&w, 0.015);
        series.push(rms);
        if (t - 0.5 * round_trip).abs() < 0.1 * round_trip {
            at_wall = at_wall.max(rms);
        }
        if (t - round_trip).abs() < 0.15 * round_trip {
            back = back.max(rms);
        }
    }
    // While the ring is at the wall the centre is nearly still; when it has
    // come back from every side at once it heaves again.
    assert!(
        back > 4.0 * at_wall,
        "back at the centre {back:.3e} m against {at_wall:.3e} m at the wall's time"
    );
    let heights_ok = w.heights().iter().all(|h| h.is_finite());
    assert!(heights_ok);
}

#[test]
fn the_wall_keeps_the_level_the_water_still_and_the_outside_dry() {
    let water = {
        let l = Liquid::at(100.0);
        WaveMedium::new(l.sigma, l.rho, l.nu(), 0.1)
    };
    let mut w = Ripples::new(2.0 * R, 2.0 * R, 128, 128, water, 1.0 / 60.0).unwrap().with_wall(&round());
    for _ in 0..20 {
        w.step();
    }
    assert!(w.heights().iter().all(|h| h.to_bits() == 0), "still water stays exactly still");
    let mut s = 7u32;
    let mut next = || {
        s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (s >> 8) as f32 / (1 << 24) as f32
    };
    let mut peak = 0.0f32;
    for _ in 0..30 {
        for _ in 0..40 {
            let (x, z) = (next() * 2.0 * R, next() * 2.0 * R);
            w.dig(x, z, 1.4e-8, 1.5e-3);
        }
        w.step();
        let (mut sum, mut n) = (0.0f64, 0);
        for (i, &h) in w.heights().iter().enumerate() {
            peak = peak.max(h.abs());
            if w.is_wet(i) {
                sum += h as f64;
                n += 1;
            } else {
                assert_eq!(h, 0.0, "node {i} outside the wall");
            }
        }
        assert!((sum / n as f64).abs() < 1e-6 * peak as f64, "mean level {} m", sum / n as f64);
    }
    assert!(peak > 1e-4, "the pops moved the water: peak {peak} m");
}

#[test]
fn a_boiling_round_pot_keeps_its_bubbles_and_sites_inside_the_wall() {
    let scene = boil_core::presets::get("default").unwrap().unwrap();
    assert_eq!(scene.shape, PotShape::Round);
    let mut sim = Simulation::new(scene).unwrap();
    let outline = sim.scene().outline();
    {
        let cal = sim.calibrated().unwrap();
        assert!(!cal.sites.is_empty());
        for (&x, &z) in cal.sites.x.iter().zip(&cal.sites.z) {
            assert!(outline.contains(x, z) || (x - R).hypot(z - R) < R + 0.004, "site at ({x}, {z})");
        }
        // The water is the cylinder's: ρ c_p π R² h over the cells.
        let liquid = &cal.liquid;
        let wet = (0..liquid.len()).filter(|&c| liquid.is_wet(c)).count() as f64;
        let volume = std::f64::consts::PI * (R as f64).powi(2) * sim.scene().container.water_depth as f64;
        let rho_c = cal.liquid_sat.rho * cal.liquid_sat.c_p / cal.time_lapse();
        assert!((liquid.heat_capacity() * wet / (rho_c * volume) - 1.0).abs() < 1e-6);
    }
    for _ in 0..90 {
        sim.try_step().unwrap();
    }
    let b = sim.bubbles();
    assert!(b.len() > 100, "the pot boils: {} bubbles", b.len());
    for i in 0..b.len() {
        let d = (b.x[i] - R).hypot(b.z[i] - R);
        assert!(
            d + b.radius[i] <= R * (1.0 + 1e-5),
            "bubble {i} at {d} m from the axis, radius {}",
            b.radius[i]
        );
    }
    let floor = sim.floor();
    let q = sim.calibrated().unwrap().floor.flux.clone();
    for iz in 0..floor.nz {
        for ix in 0..floor.nx {
            let (x, z) = ((ix as f32 + 0.5) * floor.dx, (iz as f32 + 0.5) * floor.dz);
            if !outline.contains(x, z) {
                assert_eq!(q[iz * floor.nx + ix], 0.0, "floor cell ({ix}, {iz}) outside the wall is heated");
            }
        }
    }
}

#[test]
fn a_rolling_boil_swells_the_level_by_its_vapour_and_domes_over_the_burner() {
    let scene = boil_core::presets::get("default").unwrap().unwrap();
    let mut sim = Simulation::new(scene).unwrap();
    let mut void_over_area = Vec::new();
    for k in 0..150 {
        sim.try_step().unwrap();
        if k >= 90 {
            let b = sim.bubbles();
            let void: f64 =
                (0..b.len()).map(|i| 4.0 / 3.0 * std::f64::consts::PI * (b.radius[i] as f64).powi(3)).sum();
            void_over_area.push(void / sim.scene().outline().area());
        }
    }
    let level = &sim.calibrated().unwrap().level;
    // The swell follows the vapour held (over a long wave's crossing time,
    // 0.24 s): within a fifth of the last second's mean void over the area.
    let held = void_over_area.iter().sum::<f64>() / void_over_area.len() as f64;
    assert!(held > 1e-3, "a rolling boil holds millimetres of vapour: {held} m");
    assert!((level.swell / held - 1.0).abs() < 0.2, "swell {} m against {held} m held", level.swell);
    // The dome: millimetres over the mean, highest over the burner.
    assert!(level.dome > 2e-3, "dome {} m", level.dome);
    let field = level.field();
    let n = boil_core::calibrated::level::CELLS;
    let top = (0..field.len()).max_by(|&a, &b| field[a].total_cmp(&field[b])).unwrap();
    let cell = 2.0 * R / n as f32;
    let (x, z) = (((top % n) as f32 + 0.5) * cell, ((top / n) as f32 + 0.5) * cell);
    assert!((x - R).hypot(z - R) < 0.04, "the dome's top at ({x}, {z})");
    // And the surface carries it: the water's mean height is the swell.
    let surface = sim.surface();
    let wall = sim.calibrated().unwrap().ripples.wall().unwrap().to_vec();
    let (sum, count) = surface
        .heights
        .iter()
        .zip(&wall)
        .filter(|(_, &w)| w)
        .fold((0.0f64, 0usize), |(s, n), (&h, _)| (s + h as f64, n + 1));
    assert!(
        (sum / count as f64 / level.swell - 1.0).abs() < 0.05,
        "mean height {} against swell {}",
        sum / count as f64,
        level.swell
    );
}
