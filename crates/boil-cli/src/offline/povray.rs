//! Running POV-Ray on one frame file, and turning its failures into a
//! message that quotes POV-Ray's own words.

use super::quality::{FrameSize, Quality};
use std::path::Path;
use std::process::{Command, Stdio};

/// How POV-Ray is run for every frame of a render.
#[derive(Clone, Debug)]
pub struct PovrayJob<'a> {
    /// The povray executable.
    pub exe: &'a Path,
    /// Folder holding the includes and frame files (povray runs there).
    pub dir: &'a Path,
    /// Output size.
    pub size: FrameSize,
    /// Quality preset.
    pub quality: Quality,
    /// Render threads per povray process.
    pub threads: usize,
}

impl PovrayJob<'_> {
    /// Renders `scene` (a file name in `dir`) to `image` (a path in `dir`)
    /// as PNG. On failure, returns POV-Ray's error lines.
    pub fn render(&self, scene: &str, image: &str) -> Result<(), String> {
        let mut cmd = Command::new(self.exe);
        cmd.current_dir(self.dir)
            // -D: no preview window (and no ASCII-art preview on stdout).
            .arg("-D")
            .arg(format!("+I{scene}"))
            .arg(format!("+O{image}"))
            .arg("+FN8")
            .arg(format!("+W{}", self.size.width))
            .arg(format!("+H{}", self.size.height))
            .arg(format!("+WT{}", self.threads.max(1)))
            .args(self.quality.povray_args())
            // No pause, no verbose statistics on the console.
            .arg("-P")
            .arg("-V")
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        let out = cmd.output().map_err(|e| format!("cannot start {}: {e}", self.exe.display()))?;
        if out.status.success() {
            return Ok(());
        }
        let mut text = String::from_utf8_lossy(&out.stderr).into_owned();
        text.push_str(&String::from_utf8_lossy(&out.stdout));
        Err(format!("povray exited with {}:\n{}", out.status, error_lines(&text)))
    }
}

/// The part of POV-Ray's console output that explains a failure: from the
/// first line that mentions an error onwards (its message names the file
/// and line), or the last lines when no such line exists.
pub fn error_lines(text: &str) -> String {
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    let start = lines.iter().position(|l| {
        let l = l.to_ascii_lowercase();
        l.contains("error") || l.contains("fatal") || l.contains("could not")
    });
    let from = start.unwrap_or(lines.len().saturating_sub(12));
    let picked: Vec<&str> = lines[from..].iter().take(20).copied().collect();
    picked.join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_lines_start_at_the_error() {
        let text = "Persistence of Vision\nParsing...\nFile: f.pov  Line: 3\nParse Error: Expected 'object', } found instead\nRender failed\n";
        let e = error_lines(text);
        assert!(e.starts_with("Parse Error: Expected"), "{e}");
        assert!(e.contains("Render failed"));
        assert_eq!(error_lines("a\nb\n"), "a\nb");
    }
}
