//! Screenshots a test can trust (issue 16, item 5; the real window under Xvfb): at speed max a
//! scripted screenshot is the frame at exactly its simulation time, never dropped and never
//! merged with another. Two screenshots due at the same time and a tab switch and a third shot
//! 5 and 10 ms later (well within one frame's time at speed max) each come out, each showing
//! its own time and tab, read from what the window says of the frame it wrote.
#![cfg(feature = "gui")] // the window: only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::frames::assert_not_blank;
use common::window::{Run, have_display, window};
use quadlab::headless::png_file::read_png;

#[test]
fn scripted_screenshots_at_speed_max_show_exactly_their_time_and_none_is_lost() {
    if !have_display() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let shot = |n: &str| tmp.path().join(format!("{n}.png"));
    let script = tmp.path().join("script.toml");
    let mut text = String::from("[[command]]\nt = 0.0\naction = \"speed\"\nvalue = \"max\"\n");
    for (t, action, value) in [
        (2.0, "screenshot", shot("a").display().to_string()),
        (2.0, "screenshot", shot("b").display().to_string()),
        (2.005, "plot", "spectrum".to_string()),
        (2.01, "screenshot", shot("c").display().to_string()),
        (3.0, "screenshot", shot("d").display().to_string()),
    ] {
        text += &format!("[[command]]\nt = {t}\naction = \"{action}\"\nvalue = \"{value}\"\n");
    }
    std::fs::write(&script, text).unwrap();
    let o =
        window(tmp.path()).args(["--frames", "120", "--size", "800x500", "--script", script.to_str().unwrap()]).run();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    // The frame's time and tab, as the window says them; then the frame is there and drawn.
    for (name, shows) in [
        ("a", "t = 2.0000 s, plot tab surfaces"),
        ("b", "t = 2.0000 s, plot tab surfaces"),
        ("c", "t = 2.0100 s, plot tab spectrum"),
        ("d", "t = 3.0000 s, plot tab spectrum"),
    ] {
        let line = format!("screenshot: {} ({shows})", shot(name).display());
        assert!(err.contains(&line), "no `{line}` in:\n{err}");
        assert_not_blank(&read_png(&shot(name)).unwrap());
    }
    // The simulation went on after the last one, as fast as it flies.
    assert!(err.contains("simulated t = "), "{err}");
    let t_end: f64 = err.split("simulated t = ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!(t_end > 3.0, "the run stayed held after the script's last action: {t_end}");
}
