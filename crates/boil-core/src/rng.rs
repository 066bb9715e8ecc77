//! The simulation's own random number generator: PCG32 (O'Neill 2014,
//! XSH-RR output on a 64-bit LCG). Small, fast, identical on every target.

/// A seeded PCG32 stream.
#[derive(Clone, Debug)]
pub struct Pcg32 {
    state: u64,
    inc: u64,
}

const MULT: u64 = 6_364_136_223_846_793_005;

impl Pcg32 {
    /// A generator for `seed` on stream `stream` (different streams of one
    /// seed are independent).
    pub fn new(seed: u64, stream: u64) -> Self {
        let mut rng = Pcg32 { state: 0, inc: (stream << 1) | 1 };
        rng.next_u32();
        rng.state = rng.state.wrapping_add(seed);
        rng.next_u32();
        rng
    }

    /// The next 32 random bits.
    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old.wrapping_mul(MULT).wrapping_add(self.inc);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        let rot = (old >> 59) as u32;
        xorshifted.rotate_right(rot)
    }

    /// Uniform in [0, 1) with 24 random bits (exact in f32).
    pub fn next_f32(&mut self) -> f32 {
        (self.next_u32() >> 8) as f32 * (1.0 / 16_777_216.0)
    }

    /// Uniform in [lo, hi).
    pub fn range_f32(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.next_f32()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_stays_in_range_and_is_balanced() {
        let mut r = Pcg32::new(42, 7);
        let mut sum = 0.0f64;
        for _ in 0..100_000 {
            let x = r.next_f32();
            assert!((0.0..1.0).contains(&x));
            sum += x as f64;
        }
        let mean = sum / 100_000.0;
        assert!((mean - 0.5).abs() < 0.01, "mean {mean}");
    }

    #[test]
    fn seeds_and_streams_differ() {
        let a: Vec<u32> = (0..8).scan(Pcg32::new(1, 0), |r, _| Some(r.next_u32())).collect();
        let b: Vec<u32> = (0..8).scan(Pcg32::new(2, 0), |r, _| Some(r.next_u32())).collect();
        let c: Vec<u32> = (0..8).scan(Pcg32::new(1, 1), |r, _| Some(r.next_u32())).collect();
        assert_ne!(a, b);
        assert_ne!(a, c);
        let again: Vec<u32> = (0..8).scan(Pcg32::new(1, 0), |r, _| Some(r.next_u32())).collect();
        assert_eq!(a, again);
    }
}
