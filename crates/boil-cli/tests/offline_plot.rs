//! `boil plot`: every chart is a real PNG with something drawn on it, and
//! bad times are refused with the allowed range; `--from` plots a run's
//! output folder, leaving out (and naming) what the run did not record,
//! and refuses a damaged folder naming the file.

mod offline_common;
use offline_common::*;
use std::path::Path;

#[test]
fn plot_writes_every_chart() {
    let dir = scratch("plot");
    let out = dir.join("plots");
    boil_ok(&[
        "plot",
        "--seconds",
        "1.2",
        "--fps",
        "10",
        "--floor-at",
        "0.5,1.2",
        "--out",
        out.to_str().unwrap(),
    ]);
    for name in
        ["counts.png", "vapour.png", "sizes.png", "rise_speed.png", "floor_0.50s.png", "floor_1.20s.png"]
    {
        let img = Image::read(&out.join(name));
        assert_eq!((img.width, img.height), (960, 600), "{name}");
        let inked = img.rgb.iter().filter(|p| luma(**p) < 0.8).count();
        assert!(inked > 2000, "{name} looks empty: {inked} dark pixels");
    }
    let manifest = std::fs::read_to_string(out.join("plots.json")).unwrap();
    assert!(manifest.contains("\"departures\""), "{manifest}");

    let bad = boil(&["plot", "--seconds", "1", "--floor-at", "5", "--out", dir.join("x").to_str().unwrap()]);
    let msg = String::from_utf8_lossy(&bad.stderr);
    assert!(!bad.status.success() && msg.contains("--floor-at 5") && msg.contains("[0, 1]"), "{msg}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn plot_from_a_run_draws_what_the_run_recorded() {
    let dir = scratch("plotfrom");
    let run = dir.join("run");
    boil_ok(&["run", "--seconds", "1.2", "--fps", "10", "--out", run.to_str().unwrap()]);
    let out = dir.join("plots");
    let log = boil_ok(&[
        "plot",
        "--from",
        run.to_str().unwrap(),
        "--floor-at",
        "0.5,1.1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(log.contains("sizes.png left out") && log.contains("once a frame"), "{log}");
    for name in ["counts.png", "vapour.png", "rise_speed.png", "floor_0.50s.png", "floor_1.10s.png"] {
        let img = Image::read(&out.join(name));
        let inked = img.rgb.iter().filter(|p| luma(**p) < 0.8).count();
        assert!(inked > 2000, "{name} looks empty: {inked} dark pixels");
    }
    assert!(!out.join("sizes.png").exists());
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("plots.json")).unwrap()).unwrap();
    assert!(m["skipped"]["sizes.png"].is_string() && m["from"].as_str().unwrap().ends_with("run"), "{m}");
    let stats = std::fs::read_to_string(run.join("stats.jsonl")).unwrap();
    assert_eq!(stats.lines().count(), 12);

    // A --stats-only run: the counts and vapour only, and it says why.
    let lean = dir.join("lean");
    boil_ok(&["run", "--seconds", "0.5", "--fps", "10", "--stats-only", "--out", lean.to_str().unwrap()]);
    let lean_out = dir.join("lean_plots");
    let log = boil_ok(&["plot", "--from", lean.to_str().unwrap(), "--out", lean_out.to_str().unwrap()]);
    assert!(log.contains("rise_speed.png left out") && log.contains("--stats-only"), "{log}");
    assert!(lean_out.join("counts.png").is_file() && !lean_out.join("rise_speed.png").exists());

    // Bad folders name the file that is wrong.
    let fails = |from: &Path, want: &str| {
        let r = boil(&["plot", "--from", from.to_str().unwrap(), "--out", dir.join("x").to_str().unwrap()]);
        let msg = String::from_utf8_lossy(&r.stderr);
        assert!(!r.status.success() && msg.contains(want), "{}: {msg}", from.display());
    };
    fails(&dir.join("nowhere"), "no such folder");
    fails(&out, "has no manifest.json");
    let cut = dir.join("cut");
    std::fs::create_dir_all(cut.join("frames")).unwrap();
    for f in ["manifest.json", "scene.toml"] {
        std::fs::copy(run.join(f), cut.join(f)).unwrap();
    }
    std::fs::write(cut.join("stats.jsonl"), &stats[..stats.len() / 2]).unwrap();
    fails(&cut, "stats.jsonl line");
    let whole_lines: String = stats.lines().take(5).map(|l| format!("{l}\n")).collect();
    std::fs::write(cut.join("stats.jsonl"), whole_lines).unwrap();
    fails(&cut, "stats.jsonl: 5 lines where manifest.json says 12 frames; the file is truncated");
    std::fs::write(cut.join("stats.jsonl"), &stats).unwrap();
    for k in 0..12 {
        for f in [format!("frames/bubbles_{k:06}.npy"), format!("frames/floor_{k:06}.npy")] {
            std::fs::copy(run.join(&f), cut.join(&f)).unwrap();
        }
    }
    // The last frame's floor is the default map at the end of the run.
    let floor = std::fs::read(run.join("frames/floor_000011.npy")).unwrap();
    std::fs::write(cut.join("frames/floor_000011.npy"), &floor[..floor.len() - 10]).unwrap();
    fails(&cut, "floor_000011.npy: holds");
    std::fs::remove_dir_all(&dir).unwrap();
}
