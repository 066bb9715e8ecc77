//! `boil plot`: every chart is a real PNG with something drawn on it, and
//! bad times are refused with the allowed range.

mod offline_common;
use offline_common::*;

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
