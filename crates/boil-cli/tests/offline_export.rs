//! `boil export`: the OBJ, PLY, PLY-points and USDA caches, read back by
//! independent Python-stdlib readers (tests/readers/check_export.py) that
//! check counts, frame numbers, bounds and agreement between the formats.

mod offline_common;
use offline_common::*;

#[test]
fn every_format_reads_back_with_independent_readers() {
    require("python3", "python3");
    let dir = scratch("export");
    let out = dir.join("cache");
    // 3 frames at 10 fps from t = 1.5 s; rings 8 node spacings apart over
    // the default round pot's 256 × 256 surface (7.5 mm): a disc of 16
    // rings, 817 vertices.
    boil_ok(&[
        "export",
        "--seconds",
        "0.3",
        "--fps",
        "10",
        "--start",
        "1.5",
        "--stride",
        "8",
        "--format",
        "all",
        "--out",
        out.to_str().unwrap(),
    ]);
    let reader = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/readers/check_export.py");
    let run = std::process::Command::new("python3")
        .arg(reader)
        .arg(&out)
        .args(["3", "16", "0", "0.24", "0.24", "0.10", "10"])
        .output()
        .expect("python3 runs");
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "independent readers refused the export:\n{err}");
    let summary = String::from_utf8_lossy(&run.stdout);
    assert!(summary.contains("3 frames, 817 vertices"), "{summary}");
    let manifest = std::fs::read_to_string(out.join("export.json")).unwrap();
    let m: serde_json::Value = serde_json::from_str(&manifest).unwrap();
    assert!(m["container"]["width"] == 0.24 && !manifest.contains("0.2399"), "{manifest}");

    // A second export into the same folder needs --force; a bad format is
    // named with the allowed ones.
    let again = boil(&["export", "--seconds", "0.1", "--out", out.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    let bad = boil(&["export", "--format", "fbx", "--out", dir.join("x").to_str().unwrap()]);
    let msg = String::from_utf8_lossy(&bad.stderr);
    assert!(
        !bad.status.success() && msg.contains("fbx") && msg.contains("obj, ply, points, usda, all"),
        "{msg}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
