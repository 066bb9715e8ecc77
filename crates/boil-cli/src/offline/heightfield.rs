//! The water surface as a 16-bit grayscale PNG for POV-Ray's `height_field`.
//!
//! POV-Ray maps an image of `w × h` pixels onto the unit square: pixel
//! column `c` lands at x = c / (w − 1) and pixel row `r` at
//! z = 1 − r / (h − 1) (the top row is the far edge, z = 1), with height
//! value / 65535. The fine grid's nodes are cell-centred, half a spacing
//! inside the walls, so the image is padded by one clamped pixel on every
//! side: it spans `[−½ dx, W + ½ dx] × [−½ dz, L + ½ dz]` and reaches into
//! the pot's walls, leaving no slit of air along them.
//!
//! Values are quantised between `base` and `base + range` metres of
//! displacement; `base` sits 10 % of the range below the lowest node so that
//! the box that closes the water body can end just under the surface.

use super::snapshot::Snapshot;

/// A height field image and where its unit box goes in the scene.
#[derive(Clone, Debug)]
pub struct HeightImage {
    /// The PNG file's bytes.
    pub png: Vec<u8>,
    /// Displacement \[m\] of pixel value 0.
    pub base: f32,
    /// Displacement span \[m\] of values 0..=65535.
    pub range: f32,
}

/// Smallest height span \[m\] encoded, so that still water still gets a
/// well-formed unit box (and 16 bits of a 1 µm span for it).
const MIN_RANGE: f32 = 1e-6;

/// Encodes the snapshot's surface.
pub fn encode(s: &Snapshot) -> Result<HeightImage, String> {
    let (lo, hi) = s.height_range();
    let span = (hi - lo).max(MIN_RANGE);
    let base = lo - 0.1 * span;
    let range = 1.2 * span;
    let (w, h) = (s.nx + 2, s.nz + 2);
    let mut data = Vec::with_capacity(2 * w * h);
    for r in 0..h {
        // Row 0 is the far edge (z = L): node row nz − 1, padded.
        let iz = (h - 1 - r).saturating_sub(1).min(s.nz - 1);
        for c in 0..w {
            let ix = c.saturating_sub(1).min(s.nx - 1);
            let v = (s.heights[iz * s.nx + ix] - base) / range;
            let q = (v.clamp(0.0, 1.0) * 65535.0).round() as u16;
            data.extend_from_slice(&q.to_be_bytes());
        }
    }
    let mut png = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut png, w as u32, h as u32);
        enc.set_color(png::ColorType::Grayscale);
        enc.set_depth(png::BitDepth::Sixteen);
        enc.set_compression(png::Compression::Fast);
        let mut writer = enc.write_header().map_err(|e| format!("height PNG: {e}"))?;
        writer.write_image_data(&data).map_err(|e| format!("height PNG: {e}"))?;
    }
    Ok(HeightImage { png, base, range })
}

/// Where the padded image's unit box goes: scale and translation (x, y, z)
/// in metres, for `scale <sx, sy, sz> translate <tx, ty, tz>`.
pub fn placement(s: &Snapshot, img: &HeightImage) -> ([f32; 3], [f32; 3]) {
    let (dx, dz) = (s.dx(), s.dz());
    let scale = [s.width + dx, img.range, s.length + dz];
    let translate = [-0.5 * dx, s.depth + img.base, -0.5 * dz];
    (scale, translate)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The mesh tests' snapshot with these heights.
    fn snap(heights: Vec<f32>, nx: usize, nz: usize) -> Snapshot {
        Snapshot { heights, ..crate::offline::mesh::tests::snap(nx, nz) }
    }

    fn decode(png_bytes: &[u8]) -> (u32, u32, Vec<u16>) {
        let dec = png::Decoder::new(png_bytes);
        let mut reader = dec.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!(info.bit_depth, png::BitDepth::Sixteen);
        let v = buf[..info.buffer_size()].chunks_exact(2).map(|b| u16::from_be_bytes([b[0], b[1]])).collect();
        (info.width, info.height, v)
    }

    #[test]
    fn image_is_padded_flipped_and_spans_the_range() {
        // 3 × 2 nodes; the highest node at (ix 2, iz 1) = far right corner.
        let s = snap(vec![0.0, 0.0, 0.0, 0.0, 0.0, 1e-3], 3, 2);
        let img = encode(&s).unwrap();
        let (w, h, v) = decode(&img.png);
        assert_eq!((w, h), (5, 4));
        // Top row is z = L: its right part holds the peak (padded twice).
        assert_eq!(v[3], v[4]);
        assert!(v[4] > 60000, "peak near full scale, got {}", v[4]);
        assert!(v[(h as usize - 1) * 5] < 7000, "far-from-peak row is low");
        let top = (img.base + img.range * v[4] as f32 / 65535.0 - 1e-3).abs();
        assert!(top < 1e-7, "decoded peak within quantisation, off by {top}");
    }

    #[test]
    fn placement_reaches_half_a_spacing_past_the_walls() {
        let s = snap(vec![0.0; 6], 3, 2);
        let img = encode(&s).unwrap();
        let (scale, tr) = placement(&s, &img);
        assert!((tr[0] + 0.2 / 6.0).abs() < 1e-7);
        assert!((tr[0] + scale[0] - (0.2 + 0.2 / 6.0)).abs() < 1e-6);
        assert!(tr[1] < 0.05 && tr[1] + scale[1] > 0.05, "still water inside the box");
    }
}
