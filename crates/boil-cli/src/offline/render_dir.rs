//! The frames folder of a render, which makes renders resumable.
//!
//! Layout: `frame_NNNNNN.png` (the finished frames, numbered from 0),
//! `render.json` (what the frames are of), and `pov/` (the POV-Ray files:
//! `boil_static.inc`, `boil_scene.inc`, `frame_NNNNNN.pov` and its
//! `height_NNNNNN.png`). POV-Ray writes each image under a temporary name
//! that is renamed only once povray has exited successfully, so a frame
//! whose PNG exists is complete. Run again with the same settings, a render
//! skips those frames.

use crate::error::{io, Error, Result};
use crate::output;
use serde_json::{json, Value};
use std::fs;
use std::path::{Path, PathBuf};

/// Marker and settings file of a frames folder.
pub const MANIFEST: &str = "render.json";
/// Format name written in the manifest.
const FORMAT: &str = "boil-render-frames";

/// File name of frame `k`'s image.
pub fn frame_png(k: usize) -> String {
    format!("frame_{k:06}.png")
}

/// Temporary name frame `k` is rendered under.
pub fn partial_png(k: usize) -> String {
    format!("frame_{k:06}.partial.png")
}

/// The ffmpeg input pattern matching [`frame_png`].
pub const FRAME_PATTERN: &str = "frame_%06d.png";

/// What the frames in a folder depend on: a frame can be reused only when
/// every one of these is the same.
pub fn settings(scene_toml: &str, fps: f64, start: f64, size: &str, quality: &str) -> Value {
    json!({
        "format": FORMAT,
        "version": 1,
        "scene": scene_toml,
        "fps": fps,
        "start": start,
        "size": size,
        "quality": quality,
    })
}

/// Opens (or creates) the frames folder `dir` for a render with `settings`.
/// A folder of the same settings is resumed; one of other settings is
/// cleared with `force` and refused otherwise; a folder that is not a
/// frames folder and not empty is never touched.
pub fn open(dir: &Path, settings: &Value, force: bool) -> Result<PathBuf> {
    let manifest = dir.join(MANIFEST);
    if dir.exists() {
        if !dir.is_dir() {
            return Err(Error(format!("frames folder {} exists and is not a folder", dir.display())));
        }
        if manifest.exists() {
            let text = fs::read_to_string(&manifest).map_err(|e| io("cannot read", &manifest, e))?;
            let old: Value = serde_json::from_str(&text).unwrap_or(Value::Null);
            if &old != settings {
                if !force {
                    return Err(Error(format!(
                        "frames folder {} holds frames of a different render ({}); pass --force to replace them, or choose another folder",
                        dir.display(),
                        differences(&old, settings)
                    )));
                }
                clear(dir)?;
            }
        } else if fs::read_dir(dir).map_err(|e| io("cannot read", dir, e))?.next().is_some() {
            return Err(Error(format!(
                "{} is not empty and is not a boil frames folder (no {MANIFEST}); choose an empty or new folder",
                dir.display()
            )));
        }
    }
    let pov = dir.join("pov");
    output::create_dir(&pov)?;
    output::remove_partials(dir)?;
    remove_partial_frames(dir)?;
    let text = serde_json::to_string_pretty(settings).map_err(|e| Error(e.to_string()))?;
    output::write_atomic(&manifest, text.as_bytes())?;
    Ok(pov)
}

/// Names the settings that differ, for the refusal message.
fn differences(old: &Value, new: &Value) -> String {
    let keys = ["scene", "fps", "start", "size", "quality", "version"];
    let diff: Vec<&str> = keys.iter().copied().filter(|k| old.get(k) != new.get(k)).collect();
    if diff.is_empty() {
        "unreadable render.json".into()
    } else {
        format!("different {}", diff.join(", "))
    }
}

/// Removes a frames folder's frames and POV-Ray files (only files this
/// module names).
fn clear(dir: &Path) -> Result<()> {
    for entry in fs::read_dir(dir).map_err(|e| io("cannot read", dir, e))?.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.starts_with("frame_") && name.ends_with(".png") {
            // Finished and half-written frames alike.
            fs::remove_file(entry.path()).map_err(|e| io("cannot remove", &entry.path(), e))?;
        }
    }
    let pov = dir.join("pov");
    if pov.is_dir() {
        fs::remove_dir_all(&pov).map_err(|e| io("cannot remove", &pov, e))?;
    }
    Ok(())
}

/// Removes frames an interrupted povray left half-written.
fn remove_partial_frames(dir: &Path) -> Result<()> {
    for entry in fs::read_dir(dir).map_err(|e| io("cannot read", dir, e))?.flatten() {
        if entry.file_name().to_string_lossy().ends_with(".partial.png") {
            fs::remove_file(entry.path()).map_err(|e| io("cannot remove", &entry.path(), e))?;
        }
    }
    Ok(())
}

/// Whether frame `k` is finished in `dir`.
pub fn is_done(dir: &Path, k: usize) -> bool {
    dir.join(frame_png(k)).is_file()
}

/// Removes the frames folder after a successful encode (when the user did
/// not ask to keep it): its own files, then the folder if that left it
/// empty.
pub fn remove(dir: &Path, frames: usize) -> Result<()> {
    for k in 0..frames {
        let _ = fs::remove_file(dir.join(frame_png(k)));
    }
    let _ = fs::remove_file(dir.join(MANIFEST));
    let pov = dir.join("pov");
    if pov.is_dir() {
        fs::remove_dir_all(&pov).map_err(|e| io("cannot remove", &pov, e))?;
    }
    let _ = fs::remove_dir(dir);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("boil-render-dir-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        d
    }

    #[test]
    fn same_settings_resume_other_settings_need_force() {
        let d = tmp("resume");
        let a = settings("seed = 1", 24.0, 0.0, "160x120", "draft");
        open(&d, &a, false).unwrap();
        fs::write(d.join(frame_png(0)), b"png").unwrap();
        fs::write(d.join(partial_png(1)), b"half").unwrap();
        open(&d, &a, false).unwrap();
        assert!(!d.join(partial_png(1)).exists(), "half-written frames are removed");
        assert!(is_done(&d, 0) && !is_done(&d, 1));
        let b = settings("seed = 1", 30.0, 0.0, "160x120", "draft");
        let e = open(&d, &b, false).unwrap_err().0;
        assert!(e.contains("different fps") && e.contains("--force"), "{e}");
        open(&d, &b, true).unwrap();
        assert!(!is_done(&d, 0), "force clears the old frames");
        remove(&d, 1).unwrap();
        assert!(!d.exists());
    }

    #[test]
    fn a_foreign_folder_is_refused() {
        let d = tmp("foreign");
        fs::create_dir_all(&d).unwrap();
        fs::write(d.join("holiday.jpg"), b"x").unwrap();
        let e = open(&d, &settings("", 24.0, 0.0, "", ""), true).unwrap_err().0;
        assert!(e.contains("not a boil frames folder"), "{e}");
        fs::remove_dir_all(&d).unwrap();
    }
}
