//! The pot's outline seen from above: a circle (a round pot) or a rectangle
//! (a box), in container coordinates \[m\] with the floor's corner at the
//! origin. Every part that needs to know where the water is asks it: the
//! floor (which cells are under water), the sites, the bubbles' wall, the
//! liquid grid, the surface and the outputs.

use super::{PotShape, Scene};

/// The water's outline in plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outline {
    /// The pot's shape.
    pub shape: PotShape,
    /// Extent along x \[m\] (a round pot's diameter).
    pub width: f32,
    /// Extent along z \[m\] (a round pot's diameter too).
    pub length: f32,
}

impl Outline {
    /// The outline of `scene`'s pot.
    pub fn of(scene: &Scene) -> Self {
        Outline { shape: scene.shape, width: scene.container.width, length: scene.container.length }
    }

    /// Whether the pot is round.
    pub fn is_round(&self) -> bool {
        self.shape == PotShape::Round
    }

    /// Centre (x, z) \[m\].
    pub fn centre(&self) -> [f32; 2] {
        [0.5 * self.width, 0.5 * self.length]
    }

    /// A round pot's inner radius \[m\] (half the width; for a box, half the
    /// shorter side).
    pub fn radius(&self) -> f32 {
        0.5 * self.width.min(self.length)
    }

    /// Whether (x, z) \[m\] lies inside the outline (on it counts as inside).
    #[inline]
    pub fn contains(&self, x: f32, z: f32) -> bool {
        match self.shape {
            PotShape::Box => (0.0..=self.width).contains(&x) && (0.0..=self.length).contains(&z),
            PotShape::Round => {
                let [cx, cz] = self.centre();
                let (dx, dz) = (x - cx, z - cz);
                let r = self.radius();
                dx * dx + dz * dz <= r * r
            }
        }
    }

    /// Floor area inside the outline \[m²\].
    pub fn area(&self) -> f64 {
        match self.shape {
            PotShape::Box => self.width as f64 * self.length as f64,
            PotShape::Round => core::f64::consts::PI * self.radius() as f64 * self.radius() as f64,
        }
    }

    /// Length of the side wall around the water \[m\].
    pub fn perimeter(&self) -> f64 {
        match self.shape {
            PotShape::Box => 2.0 * (self.width as f64 + self.length as f64),
            PotShape::Round => 2.0 * core::f64::consts::PI * self.radius() as f64,
        }
    }

    /// For each cell of an `nx × nz` grid over the container's rectangle
    /// (row-major, x fastest): whether its centre lies inside.
    pub fn cells_inside(&self, nx: usize, nz: usize) -> Vec<bool> {
        let (dx, dz) = (self.width / nx as f32, self.length / nz as f32);
        (0..nz)
            .flat_map(|iz| (0..nx).map(move |ix| ((ix as f32 + 0.5) * dx, (iz as f32 + 0.5) * dz)))
            .map(|(x, z)| self.contains(x, z))
            .collect()
    }

    /// A point (x, z) \[m\] and its velocity (vx, vz) \[m/s\] after a round
    /// wall: a centre further than `r` \[m\] inside the wall is put back on
    /// the circle of radius R − r and its outward velocity stopped (the
    /// tangential part is kept). Points inside, and any point of a box, are
    /// returned as they are.
    #[inline]
    pub fn keep_inside(&self, x: f32, z: f32, vx: f32, vz: f32, r: f32) -> (f32, f32, f32, f32) {
        if self.shape != PotShape::Round {
            return (x, z, vx, vz);
        }
        let [cx, cz] = self.centre();
        let (dx, dz) = (x - cx, z - cz);
        let room = (self.radius() - r).max(0.0);
        let d2 = dx * dx + dz * dz;
        if d2 <= room * room || d2 == 0.0 {
            return (x, z, vx, vz);
        }
        let d = d2.sqrt();
        let (nx, nz) = (dx / d, dz / d);
        let out = vx * nx + vz * nz;
        let (vx, vz) = if out > 0.0 { (vx - out * nx, vz - out * nz) } else { (vx, vz) };
        (cx + nx * room, cz + nz * room, vx, vz)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round() -> Outline {
        Outline { shape: PotShape::Round, width: 0.24, length: 0.24 }
    }

    #[test]
    fn a_round_pot_holds_its_disc_and_not_the_corners() {
        let o = round();
        assert!(o.contains(0.12, 0.12));
        assert!(o.contains(0.0, 0.12) && o.contains(0.24, 0.12));
        assert!(!o.contains(0.01, 0.01) && !o.contains(0.23, 0.23));
        assert!((o.area() / (core::f64::consts::PI * 0.0144) - 1.0).abs() < 1e-6);
        assert!((o.perimeter() / (core::f64::consts::PI * 0.24) - 1.0).abs() < 1e-6);
        // The cells inside cover the disc's area to the staircase's error.
        let n = 200;
        let inside = o.cells_inside(n, n).iter().filter(|&&b| b).count() as f64;
        let cell = (0.24 / n as f64).powi(2);
        assert!((inside * cell / o.area() - 1.0).abs() < 0.01);
    }

    #[test]
    fn a_box_holds_its_rectangle() {
        let o = Outline { shape: PotShape::Box, width: 0.36, length: 0.12 };
        assert!(o.contains(0.01, 0.01) && o.contains(0.36, 0.12));
        assert!(!o.contains(0.37, 0.05) && !o.contains(0.1, -0.001));
        assert_eq!(o.area(), 0.36f32 as f64 * 0.12f32 as f64);
        assert!(o.cells_inside(4, 3).iter().all(|&b| b));
        assert_eq!(o.keep_inside(0.5, 0.5, 1.0, 1.0, 0.01), (0.5, 0.5, 1.0, 1.0));
    }

    #[test]
    fn the_round_wall_puts_a_bubble_back_and_stops_it_going_out() {
        let o = round();
        // 1 cm bubble heading out through the wall at +x.
        let (x, z, vx, vz) = o.keep_inside(0.25, 0.12, 0.3, 0.2, 0.01);
        assert!((x - 0.23).abs() < 1e-6 && (z - 0.12).abs() < 1e-6);
        assert_eq!((vx, vz), (0.0, 0.2));
        // Heading back in: the velocity is kept.
        let (_, _, vx, _) = o.keep_inside(0.25, 0.12, -0.3, 0.0, 0.01);
        assert_eq!(vx, -0.3);
        // Inside with room: untouched.
        assert_eq!(o.keep_inside(0.12, 0.2, 0.1, 0.1, 0.01), (0.12, 0.2, 0.1, 0.1));
    }
}
