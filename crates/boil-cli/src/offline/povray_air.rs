//! What a frame shows above the water: the spray droplets as small spheres
//! and the steam as scattering media read from a density grid.
//!
//! Droplets are 20 µm to 0.3 mm across, a pixel at 640 × 480 about 0.7 mm
//! at the pot: most would vanish between the rays. A droplet is drawn at
//! least [`MIN_PIXELS`] pixels across at its distance from the camera, and
//! the smaller it really is, the more transparent (its opacity is the share
//! of the drawn disc it really covers), so that a jet drop reads as a speck
//! and a smaller one as a fainter speck. A droplet covering less than
//! [`MIN_SHARE`] of its drawn disc is not drawn at all: it would change its
//! pixel by a few grey levels, and each droplet costs every ray through the
//! spray a few more bounding tests (at 640 × 480 this leaves out the film
//! drops, under about 80 µm in radius; see docs/benchmarks.md).

use super::quality::FrameSize;
use super::shot::Shot;
use super::snapshot::DropRec;
use std::fmt::Write;

/// Smallest drawn droplet diameter \[px\].
pub const MIN_PIXELS: f64 = 1.0;
/// The opacities droplets are sorted into, one union each (a texture per
/// droplet would cost POV-Ray a texture per object).
const OPACITY: [f64; 4] = [1.0, 0.5, 0.25, 0.125];
/// Smallest share of its drawn disc a droplet must cover to be drawn.
pub const MIN_SHARE: f64 = 1.0 / 16.0;

/// How large one pixel is in the scene: the camera and the angle one pixel
/// subtends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pixel {
    /// Camera position \[m\].
    pub eye: [f64; 3],
    /// One pixel's height seen from the camera, over its distance.
    pub angle: f64,
}

impl Pixel {
    /// The pixel of `shot`'s camera on a frame of `size`.
    pub fn of(shot: &Shot, size: FrameSize) -> Pixel {
        let tan_v = (0.5 * shot.camera.fov).to_radians().tan();
        Pixel { eye: shot.camera.position, angle: 2.0 * tan_v / size.height.max(1) as f64 }
    }

    /// A pixel's size \[m\] at `p`.
    pub fn at(&self, p: [f32; 3]) -> f64 {
        let d: f64 = (0..3).map(|i| (p[i] as f64 - self.eye[i]).powi(2)).sum::<f64>().sqrt();
        d * self.angle
    }
}

/// What a render draws above the water.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Air {
    /// The frame's pixel, which sizes the droplets.
    pub pixel: Pixel,
    /// Whether the steam is drawn.
    pub steam: bool,
}

/// Which opacity level of [`OPACITY`] a droplet of true radius `r` drawn at
/// `drawn` takes: the level nearest (in ratio) to its share of the drawn
/// disc's area, `(r / drawn)²`; `None` below [`MIN_SHARE`].
fn opacity_level(r: f64, drawn: f64) -> Option<usize> {
    let share = (r / drawn).powi(2);
    (share >= MIN_SHARE).then(|| {
        (0..OPACITY.len())
            .min_by(|&a, &b| (share / OPACITY[a]).ln().abs().total_cmp(&(share / OPACITY[b]).ln().abs()))
            .unwrap_or(0)
    })
}

/// The radius \[m\] a droplet of radius `r` at `p` is drawn with, and its
/// opacity level; `None` when it is not drawn.
fn drawn(r: f32, p: [f32; 3], pixel: &Pixel) -> Option<(f64, usize)> {
    if !(r > 0.0 && r.is_finite() && p.iter().all(|c| c.is_finite())) {
        return None;
    }
    let r = r as f64;
    let at = r.max(0.5 * MIN_PIXELS * pixel.at(p));
    opacity_level(r, at).map(|l| (at, l))
}

/// The spray as `Boil_Spray(union { sphere … }, opacity)` calls, one per
/// opacity level with droplets; each drawn droplet is one sphere.
pub fn write_spray(s: &mut String, spray: &[DropRec], pixel: &Pixel) {
    let mut levels: Vec<Vec<String>> = vec![Vec::new(); OPACITY.len()];
    for d in spray {
        if let Some((r, level)) = drawn(d.radius, d.p, pixel) {
            levels[level].push(format!("sphere{{<{:.6},{:.6},{:.6}>,{:.7}}}", d.p[0], d.p[1], d.p[2], r));
        }
    }
    for (spheres, alpha) in levels.iter().zip(OPACITY) {
        match spheres.len() {
            0 => {}
            1 => {
                let _ = writeln!(s, "Boil_Spray({}, {alpha})", spheres[0]);
            }
            _ => {
                s.push_str("Boil_Spray(union {\n");
                for sp in spheres {
                    s.push_str(sp);
                    s.push('\n');
                }
                let _ = writeln!(s, "}}, {alpha})");
            }
        }
    }
}
