//! Helpers shared by the offline tests: running `boil`, requiring the
//! external programs, reading rendered PNGs.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A fresh scratch folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("boil-offline-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Fails the test, with the install line, when `program` is not on PATH:
/// these tests exist to run the real programs, so they never skip.
pub fn require(program: &str, package: &str) {
    let found = std::env::var_os("PATH")
        .map(|p| std::env::split_paths(&p).any(|d| d.join(program).is_file()))
        .unwrap_or(false);
    assert!(found, "{program} is not installed; these tests need it: apt-get install -y {package}");
}

/// Runs `boil` with `args`; returns its output.
pub fn boil(args: &[&str]) -> Output {
    boil_with_env(args, &[])
}

/// Runs `boil` with `args` and extra environment variables.
pub fn boil_with_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_boil"));
    cmd.args(args);
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("boil runs")
}

/// Runs `boil` and fails the test, with its stderr, unless it succeeds.
pub fn boil_ok(args: &[&str]) -> String {
    let out = boil(args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "boil {args:?} failed:\n{err}");
    err
}

/// An RGB image with channels in \[0, 1\].
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub rgb: Vec<[f32; 3]>,
}

impl Image {
    /// Reads an 8-bit RGB or RGBA PNG.
    pub fn read(path: &Path) -> Image {
        let dec = png::Decoder::new(std::fs::File::open(path).unwrap());
        let mut reader = dec.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!(info.bit_depth, png::BitDepth::Eight, "{}", path.display());
        let channels = match info.color_type {
            png::ColorType::Rgb => 3,
            png::ColorType::Rgba => 4,
            other => panic!("{}: unexpected colour type {other:?}", path.display()),
        };
        let rgb = buf[..info.buffer_size()]
            .chunks_exact(channels)
            .map(|p| [p[0] as f32 / 255.0, p[1] as f32 / 255.0, p[2] as f32 / 255.0])
            .collect();
        Image { width: info.width as usize, height: info.height as usize, rgb }
    }

    /// Pixel (x, y), clamped to the image.
    pub fn at(&self, x: f64, y: f64) -> [f32; 3] {
        let xi = (x.max(0.0) as usize).min(self.width - 1);
        let yi = (y.max(0.0) as usize).min(self.height - 1);
        self.rgb[yi * self.width + xi]
    }
}

/// Luminance of an RGB pixel.
pub fn luma(p: [f32; 3]) -> f32 {
    0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]
}

/// The camera a render used, as its frames folder's `render.json` records it.
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    pub view: Option<String>,
    pub position: [f64; 3],
    pub look_at: [f64; 3],
    /// Vertical field of view [deg].
    pub fov: f64,
    pub aspect: f64,
}

impl Camera {
    /// The camera of the render whose frames are in `frames`.
    pub fn of(frames: &Path) -> Camera {
        let text = std::fs::read_to_string(frames.join("render.json")).unwrap();
        let m: serde_json::Value = serde_json::from_str(&text).unwrap();
        let c = &m["shot"]["camera"];
        let v3 = |v: &serde_json::Value| [0, 1, 2].map(|i| v[i].as_f64().unwrap());
        Camera {
            view: c["view"].as_str().map(String::from),
            position: v3(&c["position"]),
            look_at: v3(&c["look_at"]),
            fov: c["fov"].as_f64().unwrap(),
            aspect: c["aspect"].as_f64().unwrap(),
        }
    }
}
