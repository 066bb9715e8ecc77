//! Durable atomic files: a file appears under its final
//! name only once it is complete and on disk, so neither an interruption
//! nor a power loss leaves a half-written file under a final name (the old
//! file or the new one, never a mixture).
//!
//! Every writer goes through one helper ([`write_atomic`], [`AtomicFile`]
//! and [`commit`] all end in it): write the temporary sibling
//! `NAME.partial`, fsync it, rename it to `NAME`, fsync the folder.

use crate::error::{io, Result};
use boil_core::scene::decimal_f64;
use boil_core::Scene;
use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Suffix of the temporary name a file is written under before its rename.
pub const TMP_SUFFIX: &str = ".partial";

/// Writes `bytes` to `path` atomically and durably.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut f = AtomicFile::create(path)?;
    if let Err(e) = f.write_all(bytes) {
        let _ = fs::remove_file(&f.tmp);
        return Err(io("cannot write", path, e));
    }
    f.finish()
}

/// Makes the complete file `tmp` the file `path`: fsyncs `tmp`, renames it
/// over `path`, fsyncs the folder. Also for files other programs wrote
/// (povray's frames, ffmpeg's video).
pub fn commit(tmp: &Path, path: &Path) -> Result<()> {
    let file = fs::OpenOptions::new().write(true).open(tmp).map_err(|e| io("cannot open", tmp, e))?;
    commit_file(file, tmp, path)
}

/// [`commit`] of the open file `file` at `tmp`: the one place where a file
/// is fsynced, renamed into place and its folder fsynced. On failure the
/// temporary file is removed.
fn commit_file(file: fs::File, tmp: &Path, path: &Path) -> Result<()> {
    if let Err(e) = file.sync_all() {
        let _ = fs::remove_file(tmp);
        return Err(io("cannot flush to disk", path, e));
    }
    drop(file);
    fs::rename(tmp, path).map_err(|e| io("cannot finish writing", path, e))?;
    sync_parent(path)
}

/// Fsyncs the folder holding `path`, so that a rename or a new entry in it
/// survives a power loss.
fn sync_parent(path: &Path) -> Result<()> {
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    sync_dir(parent)
}

#[cfg(unix)]
fn sync_dir(dir: &Path) -> Result<()> {
    fs::File::open(dir).and_then(|d| d.sync_all()).map_err(|e| io("cannot flush to disk", dir, e))
}

#[cfg(not(unix))]
fn sync_dir(_dir: &Path) -> Result<()> {
    // Folders cannot be opened as files here; the rename is still atomic.
    Ok(())
}

/// A file written piece by piece under its temporary name and committed by
/// [`AtomicFile::finish`]; dropped unfinished, nothing appears under the
/// final name.
pub struct AtomicFile {
    path: PathBuf,
    tmp: PathBuf,
    w: BufWriter<fs::File>,
}

impl AtomicFile {
    /// Starts writing `path` (creates `path.partial`).
    pub fn create(path: &Path) -> Result<AtomicFile> {
        let tmp = tmp_path(path);
        let f = fs::File::create(&tmp).map_err(|e| io("cannot create", &tmp, e))?;
        Ok(AtomicFile { path: path.to_path_buf(), tmp, w: BufWriter::new(f) })
    }

    /// The final path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Flushes, fsyncs and renames the file into place.
    pub fn finish(self) -> Result<()> {
        let AtomicFile { path, tmp, w } = self;
        match w.into_inner() {
            Ok(file) => commit_file(file, &tmp, &path),
            Err(e) => {
                let _ = fs::remove_file(&tmp);
                Err(io("cannot write", &path, e.into_error()))
            }
        }
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.w.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.w.flush()
    }
}

/// The temporary name `path` is written under.
pub fn tmp_path(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(TMP_SUFFIX);
    path.with_file_name(name)
}

/// Creates `dir` and its parents, and makes the new entries durable.
pub fn create_dir(dir: &Path) -> Result<()> {
    if dir.is_dir() {
        return Ok(());
    }
    fs::create_dir_all(dir).map_err(|e| io("cannot create", dir, e))?;
    sync_parent(dir)
}

/// The container as manifests write it, numbers as people write them
/// (`0.24`, not `0.23999999463558197`). Every f32 that goes into a
/// manifest passes through [`decimal_f64`], as here.
pub fn container_json(scene: &Scene) -> serde_json::Value {
    let c = &scene.container;
    serde_json::json!({
        "shape": scene.shape.name(),
        "width": decimal_f64(c.width),
        "length": decimal_f64(c.length),
        "water_depth": decimal_f64(c.water_depth),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("boil-output-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn atomic_files_appear_whole_or_not_at_all() {
        let d = tmp("atomic");
        let p = d.join("a.txt");
        write_atomic(&p, b"first").unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"first");
        let mut f = AtomicFile::create(&p).unwrap();
        f.write_all(b"second, in").unwrap();
        f.write_all(b" two pieces").unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"first", "the old file stays until the new one is finished");
        f.finish().unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"second, in two pieces");
        assert!(!tmp_path(&p).exists());
        drop(AtomicFile::create(&d.join("b.txt")).unwrap());
        assert!(!d.join("b.txt").exists(), "an unfinished file never appears under its name");
        fs::remove_dir_all(&d).unwrap();
    }
}
