//! `boil scenes` and `boil scene show`.

use crate::error::Result;
use boil_core::presets::PRESETS;

/// Prints every preset with its description.
pub fn list() -> Result<()> {
    let width = PRESETS.iter().map(|p| p.name.len()).max().unwrap_or(0);
    for p in PRESETS {
        let scene = crate::scene_arg::preset(p.name)?;
        println!("{:width$}  {}", p.name, scene.description);
    }
    Ok(())
}

/// Prints one preset as complete TOML (defaults filled in).
pub fn show(name: &str) -> Result<()> {
    let scene = crate::scene_arg::preset(name)?;
    print!("{}", scene.to_toml_string());
    Ok(())
}
