//! Portable maths: every transcendental function the model uses, chosen to
//! give the same bits natively and in WebAssembly.
//!
//! `std`'s `sin`/`exp`/`cbrt` call the platform's C library natively and a
//! different implementation in wasm, and the last bits differ. Here `cbrt`
//! and `exp` come from the `libm` crate (the same Rust code on every target)
//! and the ring profile's sine is an odd polynomial of our own. Only `+ − × ÷`
//! and `sqrt` are used otherwise; all are correctly rounded IEEE operations
//! on every target, and Rust never fuses them into FMAs on its own.

/// Cube root, identical on every target.
#[inline]
pub fn cbrt(x: f32) -> f32 {
    libm::cbrtf(x)
}

/// e^x, identical on every target.
#[inline]
pub fn exp(x: f32) -> f32 {
    libm::expf(x)
}

/// sin(π u) for u ∈ \[−1, 1\], to within 1e-6 absolute.
///
/// Folds u into \[−½, ½\] with sin(π u) = sin(π (±1 − u)) and evaluates the
/// Taylor series of sin(π v) to v¹¹ (truncation below 6e-8 there). Eight
/// multiplications, no branches the optimiser cannot turn into selects.
#[inline]
pub fn sin_pi(u: f32) -> f32 {
    let sign = if u < 0.0 { -1.0 } else { 1.0 };
    let v = if u.abs() > 0.5 { sign - u } else { u };
    let v2 = v * v;
    // Coefficients of sin(π v) = Σ (−1)^k π^(2k+1) v^(2k+1) / (2k+1)!.
    const S1: f32 = core::f32::consts::PI;
    const S3: f32 = -5.167_712_8;
    const S5: f32 = 2.550_164;
    const S7: f32 = -0.599_264_5;
    const S9: f32 = 0.082_145_89;
    const S11: f32 = -0.007_370_43;
    v * (S1 + v2 * (S3 + v2 * (S5 + v2 * (S7 + v2 * (S9 + v2 * S11)))))
}

/// [`sin_pi`] of four lanes at once, bit-identical to it lane by lane: see
/// [`sin_pi_lanes`].
#[inline(always)]
pub fn sin_pi_x4(u: [f32; 4]) -> [f32; 4] {
    sin_pi_lanes(u)
}

/// [`sin_pi`] of `L` lanes at once, bit-identical to it lane by lane (the
/// same operations in the same order), written so that the compiler turns
/// it into one vector per step (SSE or AVX, wasm SIMD128).
#[inline(always)]
pub fn sin_pi_lanes<const L: usize>(u: [f32; L]) -> [f32; L] {
    const S1: f32 = core::f32::consts::PI; // the same f32 as sin_pi's 3.141_592_7
    const S3: f32 = -5.167_712_8;
    const S5: f32 = 2.550_164;
    const S7: f32 = -0.599_264_5;
    const S9: f32 = 0.082_145_89;
    const S11: f32 = -0.007_370_43;
    let mut v = [0.0f32; L];
    for l in 0..L {
        let sign = if u[l] < 0.0 { -1.0 } else { 1.0 };
        v[l] = if u[l].abs() > 0.5 { sign - u[l] } else { u[l] };
    }
    let mut out = [0.0f32; L];
    for l in 0..L {
        let v2 = v[l] * v[l];
        out[l] = v[l] * (S1 + v2 * (S3 + v2 * (S5 + v2 * (S7 + v2 * (S9 + v2 * S11)))));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sin_pi_matches_std_over_its_domain() {
        let mut worst = 0.0f64;
        for i in -100_000..=100_000 {
            let u = i as f32 / 100_000.0;
            let want = (std::f64::consts::PI * u as f64).sin();
            worst = worst.max((sin_pi(u) as f64 - want).abs());
        }
        assert!(worst < 1e-6, "worst error {worst}");
    }

    #[test]
    fn sin_pi_is_odd_and_zero_at_integers() {
        for i in 0..=1000 {
            let u = i as f32 / 1000.0;
            assert_eq!(sin_pi(-u), -sin_pi(u));
        }
        assert_eq!(sin_pi(0.0), 0.0);
        assert!(sin_pi(1.0).abs() < 1e-6 && sin_pi(-1.0).abs() < 1e-6);
    }

    #[test]
    fn cbrt_and_exp_are_accurate() {
        assert_eq!(cbrt(27.0), 3.0);
        assert!((exp(1.0) - std::f32::consts::E).abs() < 1e-6);
    }
}
