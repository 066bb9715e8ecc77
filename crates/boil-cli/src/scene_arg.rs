//! Resolving a SCENE argument: a built-in preset's name or a TOML file.

use crate::error::{Error, Result};
use boil_core::{presets, Scene};
use std::path::Path;

/// Loads the scene named by `arg` (a preset name, or a path to a `.toml`
/// file), or the default preset when `arg` is `None`, and applies `seed`.
pub fn load(arg: Option<&str>, seed: Option<u64>) -> Result<Scene> {
    let mut scene = match arg {
        None => preset(presets::DEFAULT)?,
        Some(a) if Path::new(a).exists() => from_file(Path::new(a))?,
        Some(a) if a.ends_with(".toml") || a.contains('/') => {
            return Err(Error(format!("scene file {a} does not exist")));
        }
        Some(a) => preset(a)?,
    };
    if let Some(s) = seed {
        scene.seed = s;
    }
    Ok(scene)
}

/// A built-in preset by name, with the list of names when unknown.
pub fn preset(name: &str) -> Result<Scene> {
    match presets::get(name) {
        Some(r) => r.map_err(|e| Error(format!("built-in scene {name}: {e}"))),
        None => Err(Error(format!(
            "unknown scene '{name}': expected a path to a .toml file or one of: {}",
            presets::names().join(", ")
        ))),
    }
}

fn from_file(path: &Path) -> Result<Scene> {
    let bytes = std::fs::read(path).map_err(|e| crate::error::io("cannot read scene", path, e))?;
    let text =
        String::from_utf8(bytes).map_err(|_| Error(format!("scene {} is not UTF-8 text", path.display())))?;
    Scene::from_toml_str(&text).map_err(|e| Error(format!("{}: {e}", path.display())))
}
