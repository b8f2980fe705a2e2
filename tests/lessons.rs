//! The built-in lessons (issue 17, item 1), each flown unattended in the real window under
//! Xvfb: `quadlab lesson NAME --auto --frames N --screenshot FILE`. Every step is set up in
//! turn on its tab (the window says so on stderr), the window closes once the last step has
//! run, and its screenshot shows the caption over the 3D view and the last step's tab.
#![cfg(feature = "gui")] // the window: only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::frames::assert_not_blank;
use common::window::{Run, have_display, window};
use quadlab::headless::png_file::read_png;

fn fly(name: &str) {
    if !have_display() {
        return;
    }
    let lesson = quadlab::lesson::load(name).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let shot = tmp.path().join(format!("{name}.png"));
    let o = window(tmp.path())
        .args(["lesson", name, "--auto", "--frames", "20000", "--size", "1024x640", "--screenshot"])
        .arg(&shot)
        .run();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    // Each step, in order, on the tab it set (or the one before it).
    let n = lesson.steps.len();
    let mut tab = quadlab::ui::plots::PlotTab::Surfaces;
    let mut from = 0;
    for (k, step) in lesson.steps.iter().enumerate() {
        tab = step.tab().unwrap_or(tab);
        let line = format!("lesson {name}: step {}/{n} on tab {} at t = ", k + 1, tab.name());
        let at = err[from..].find(&line).unwrap_or_else(|| panic!("no `{line}` after byte {from} in:\n{err}"));
        assert!(err[from + at..].lines().next().unwrap().ends_with(&step.caption), "{err}");
        from += at + line.len();
    }
    // It closed after the last step, long before 20000 frames.
    assert!(err.contains(&format!("plot tab {})", tab.name())), "{err}");
    if let Ok(keep) = std::env::var("QUADLAB_KEEP_LESSON_SHOTS") {
        std::fs::copy(&shot, std::path::Path::new(&keep).join(format!("lesson-{name}.png"))).unwrap();
    }
    let img = read_png(&shot).unwrap();
    assert_not_blank(&img);
    // The caption: a dark band across the bottom of the 3D view (right of the 300-point side
    // panel; its bottom 76 points above the 230-point plot panel), with white letters on it.
    let (mut dark, mut white) = (0, 0);
    let bottom = img.height - 230 - 76;
    for y in bottom - 40..bottom - 4 {
        for x in 420..img.width - 120 {
            let p = img.pixel(x, y).unwrap();
            let sum = u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]);
            if sum < 160 {
                dark += 1;
            } else if sum > 700 {
                white += 1;
            }
        }
    }
    assert!(dark > 4000 && white > 100, "no caption in {}: {dark} dark, {white} white pixels", shot.display());
}

#[test]
fn the_chattering_lesson_flies_unattended_step_by_step() {
    fly("chattering");
}

#[test]
fn the_barrier_lesson_flies_unattended_step_by_step() {
    fly("barrier");
}

#[test]
fn the_fault_tolerance_lesson_flies_unattended_step_by_step() {
    fly("fault-tolerance");
}
