//! Command-line arguments of `boil render`, `boil export` and `boil plot`.

use super::export::Format;
use super::quality::{FrameSize, Quality};
use crate::cli::SimArgs;
use clap::Args;
use std::path::PathBuf;

/// `boil render`
#[derive(Debug, Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub sim: SimArgs,
    /// Simulated seconds before the first frame (frame k shows
    /// t = start + k / fps).
    #[arg(long, default_value_t = 0.0, value_parser = parse_start)]
    pub start: f64,
    /// Frame size in pixels, WIDTHxHEIGHT (even numbers).
    #[arg(long, default_value = "640x480")]
    pub size: FrameSize,
    /// draft (no anti-aliasing), final (anti-aliased) or radiosity (final
    /// plus radiosity, about 2.5× the time of final).
    #[arg(long, default_value = "final")]
    pub quality: Quality,
    /// The MP4 file to write.
    #[arg(long, short, default_value = "out/render.mp4")]
    pub out: PathBuf,
    /// Keep the rendered PNGs (and their POV-Ray scene files, under pov/)
    /// in this folder. Without it they live in OUT.frames/ until the video
    /// is encoded. Either way an interrupted render resumes from there.
    #[arg(long, value_name = "DIR")]
    pub keep_frames: Option<PathBuf>,
    /// Replace an existing OUT, and frames of a different render in the
    /// frames folder.
    #[arg(long)]
    pub force: bool,
    /// Frames rendered at once (default: one per core, each povray on one
    /// thread; see docs/benchmarks.md). Each povray gets `threads / jobs`
    /// render threads, where `threads` is the global --threads (default:
    /// every core).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..=256))]
    pub jobs: Option<u16>,
}

/// `boil export`
#[derive(Debug, Args)]
pub struct ExportArgs {
    #[command(flatten)]
    pub sim: SimArgs,
    /// Simulated seconds before the first frame.
    #[arg(long, default_value_t = 0.0, value_parser = parse_start)]
    pub start: f64,
    /// Formats to write, comma-separated: obj, ply, points, usda, or all.
    #[arg(long, value_delimiter = ',', default_value = "all")]
    pub format: Vec<Format>,
    /// Keep every N-th surface node along each axis (1 keeps the full
    /// B-spline grid, 400 × 400 by default; 4 gives 100 × 100).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u16).range(1..=64))]
    pub stride: u16,
    /// Output folder (created; must be new, empty, or a previous export with
    /// --force).
    #[arg(long, default_value = "out/export")]
    pub out: PathBuf,
    /// Replace a previous export in --out.
    #[arg(long)]
    pub force: bool,
}

/// `boil plot`
#[derive(Debug, Args)]
pub struct PlotArgs {
    #[command(flatten)]
    pub sim: SimArgs,
    /// Times \[s\] of the floor temperature maps, comma-separated (default:
    /// a quarter, half and the end of the run).
    #[arg(long, value_delimiter = ',')]
    pub floor_at: Vec<f64>,
    /// Output folder for the PNG charts (created; must be new, empty, or a
    /// previous plot with --force).
    #[arg(long, default_value = "out/plots")]
    pub out: PathBuf,
    /// Replace previous plots in --out.
    #[arg(long)]
    pub force: bool,
}

fn parse_start(s: &str) -> Result<f64, String> {
    let v: f64 = s.parse().map_err(|_| format!("'{s}' is not a number of seconds"))?;
    if v.is_finite() && (0.0..=86_400.0).contains(&v) {
        Ok(v)
    } else {
        Err(format!("must be in [0, 86400] seconds, got {s}"))
    }
}
