//! Finding the external programs the offline commands drive, with a message
//! that says how to install each one when it is missing.

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// An external program: its name on PATH and how to get it.
#[derive(Clone, Copy, Debug)]
pub struct Tool {
    /// Executable name.
    pub name: &'static str,
    /// What it is for, in the message.
    pub purpose: &'static str,
    /// Install instructions.
    pub install: &'static str,
}

/// POV-Ray 3.7, the ray tracer.
pub const POVRAY: Tool = Tool {
    name: "povray",
    purpose: "ray-traces the frames",
    install: "install POV-Ray 3.7: `sudo apt-get install povray` (Debian, Ubuntu), \
              `sudo dnf install povray` (Fedora), `brew install povray` (macOS)",
};

/// ffmpeg, the encoder.
pub const FFMPEG: Tool = Tool {
    name: "ffmpeg",
    purpose: "encodes the frames as H.264 video",
    install: "install ffmpeg: `sudo apt-get install ffmpeg` (Debian, Ubuntu), \
              `sudo dnf install ffmpeg` (Fedora), `brew install ffmpeg` (macOS)",
};

/// Environment variable that overrides where a tool is looked up, e.g.
/// `BOIL_POVRAY=/opt/povray/bin/povray`.
fn override_var(tool: &Tool) -> String {
    format!("BOIL_{}", tool.name.to_ascii_uppercase())
}

/// The path of `tool`: `$BOIL_<NAME>` if set, else the first match on PATH.
pub fn find(tool: &Tool) -> Result<PathBuf> {
    let var = override_var(tool);
    if let Some(p) = std::env::var_os(&var) {
        // Absolute, because povray runs in the frames folder.
        let p = PathBuf::from(&p).canonicalize().unwrap_or_else(|_| PathBuf::from(p));
        return if is_executable(&p) {
            Ok(p)
        } else {
            Err(Error(format!("{var} is set to {}, which is not an executable file", p.display())))
        };
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path).map(|d| d.join(tool.name)).find(|p| is_executable(p)).ok_or_else(|| {
        Error(format!(
            "{} not found on PATH (it {}); {}, or point {var} at it",
            tool.name, tool.purpose, tool.install
        ))
    })
}

fn is_executable(p: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        p.metadata().map(|m| m.is_file() && m.permissions().mode() & 0o111 != 0).unwrap_or(false)
    }
    #[cfg(not(unix))]
    {
        p.is_file()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_tool_says_how_to_install_it() {
        let t = Tool { name: "boil-no-such-program", purpose: "tests", install: "install it with care" };
        let e = find(&t).unwrap_err().0;
        assert!(e.contains("boil-no-such-program not found") && e.contains("install it with care"), "{e}");
    }
}
