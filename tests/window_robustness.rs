//! The robustness view in the real window (issue 14, item 5; under Xvfb): `quadlab --sweep DIR`
//! opens on the map of a small finished sweep, drawn in the map's colours (the ramp's ends for
//! its two flown cells, the invalid cells' grey); a directory that is not a finished sweep is a
//! usage error before any window opens.
#![cfg(feature = "gui")] // the window: only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::frames::assert_not_blank;
use common::small_sweep::finished_sweep;
use common::window::{Run, have_display, window};
use quadlab::headless::png_file::read_png;
use quadlab::ui::robustness::map::{INVALID, ramp};

/// How many pixels of `img` are within 6 of `c` in every channel.
fn pixels_near(img: &quadlab::render::RgbaImage, c: egui::Color32) -> usize {
    let near = |a: u8, b: u8| a.abs_diff(b) <= 6;
    img.pixels.chunks_exact(4).filter(|p| near(p[0], c.r()) && near(p[1], c.g()) && near(p[2], c.b())).count()
}

#[test]
fn quadlab_sweep_dir_opens_the_window_on_the_map_of_that_sweep() {
    if !have_display() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let sweep = tmp.path().join("sweep");
    finished_sweep(&sweep);
    let shot = tmp.path().join("robustness.png");
    let o = window(tmp.path())
        .args(["--sweep", sweep.to_str().unwrap(), "--frames", "20", "--size", "1280x720"])
        .args(["--screenshot", shot.to_str().unwrap()])
        .run();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = read_png(&shot).unwrap();
    assert_not_blank(&img);
    if let Ok(keep) = std::env::var("QUADLAB_KEEP_SHOT") {
        std::fs::copy(&shot, keep).unwrap();
    }
    // abftsmc's map: two flown cells at the ends of the colour ramp, two invalid ones; each cell
    // is thousands of pixels (the key's gradient and swatches are far fewer).
    for (what, colour) in [("low end", ramp(0.0)), ("high end", ramp(1.0)), ("invalid", INVALID)] {
        let n = pixels_near(&img, colour);
        assert!(n > 5_000, "{what}: {n} pixels of {colour:?}");
    }
}

#[test]
fn a_folder_that_is_not_a_finished_sweep_is_a_usage_error_naming_its_file() {
    let tmp = tempfile::tempdir().unwrap();
    let o = window(tmp.path()).args(["--sweep", tmp.path().to_str().unwrap()]).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--sweep") && err.contains("sweep.toml"), "{err}");
}
