//! `quadlab record --lesson` (issue 17, item 1): a lesson played unattended into a video, each
//! step for its seconds at its speed, its caption over the 3D view.
#![cfg(feature = "gui")] // recording: only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::frames::assert_not_blank;
use quadlab::headless::png_file::read_png;
use std::process::Command;

const LESSON: &str = r#"
title = "Two steps"
scenario = "hover"

[[step]]
caption = "First step, at real time."
seconds = 0.6
tab = "surfaces"
speed = 1.0

[[step]]
caption = "Second step, with a sign ghost, in slow motion."
seconds = 0.4
ghosts = ["abftsmc-sign"]
tab = "inputs"
speed = 0.5
"#;

#[test]
fn a_recorded_lesson_has_each_steps_frames_and_its_caption() {
    let tmp = tempfile::tempdir().unwrap();
    let lesson = tmp.path().join("two.toml");
    std::fs::write(&lesson, LESSON).unwrap();
    let out = tmp.path().join("frames");
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["record", "--lesson", lesson.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .args(["--fps", "10", "--size", "640x400", "--layout", "present"])
        .output()
        .unwrap();
    let (stdout, stderr) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "{stdout}{stderr}");
    // 0.6 s at 1x and 0.4 s at 0.5x, 10 frames per video second: 6 + 8 frames.
    assert!(stdout.contains("14 frames"), "{stdout}");
    let mut names: Vec<_> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().path()).collect();
    names.sort();
    assert_eq!(names.len(), 14);
    for (i, path) in [(0, &names[0]), (13, &names[13])] {
        let img = read_png(path).unwrap();
        assert_not_blank(&img);
        // The caption's dark band at the bottom of the 3D view (the top half in this layout).
        let mut dark = 0;
        for y in 150..196 {
            for x in 120..520 {
                let p = img.pixel(x, y).unwrap();
                if u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]) < 160 {
                    dark += 1;
                }
            }
        }
        assert!(dark > 3000, "frame {i}: no caption ({dark} dark pixels) in {}", path.display());
    }
    // A lesson and a scenario at once is refused, as is a bad lesson.
    let both = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["record", "x.toml", "--lesson", "chattering", "--out", "y.mp4"])
        .output()
        .unwrap();
    assert_eq!(both.status.code(), Some(2));
    let bad = tmp.path().join("bad.toml");
    std::fs::write(&bad, "title = \"t\"\nscenario = \"hover\"\n").unwrap();
    let refused = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["record", "--lesson", bad.to_str().unwrap(), "--out", tmp.path().join("z.mp4").to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{err}");
    assert!(err.contains("bad.toml:1:1: field `step`: a lesson has 1 to 64 steps (got 0)"), "{err}");
    assert!(!tmp.path().join("z.mp4").exists());
}
