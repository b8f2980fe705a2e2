//! A full disk (issue 11, items 2 and 3): on a real 64 KiB tmpfs with a few kB left, `record`
//! (mp4, gif, PNG folder), `simulate --csv` and `reproduce` fail with a non-zero status and a
//! message naming the output and "No space left", and leave nothing under the final name nor
//! any temporary file; a `reproduce` folder that held files is exactly as it was.
#![cfg_attr(not(feature = "gui"), allow(dead_code, unused_imports))] // helpers of the render, record and reproduce tests
#![cfg(unix)]
#![allow(clippy::unwrap_used)]

mod common;

use common::outputs::{Tmpfs, names, quadlab, snapshot};
use common::scenario_path;

/// What the tmpfs keeps free: less than any output needs (an mp4's first box and a few frames).
const FREE: u64 = 8 * 1024;

fn gpu_skipped() -> bool {
    std::env::var("QUADLAB_SKIP_GPU_TESTS").as_deref() == Ok("1")
}

#[track_caller]
fn assert_failed_naming(o: &std::process::Output, out: &std::path::Path) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success(),
        "{}: exit 0 on a full disk; stdout {}",
        out.display(),
        String::from_utf8_lossy(&o.stdout)
    );
    assert!(err.contains(out.to_str().unwrap()) && err.contains("No space left"), "{err}");
}

#[test]
#[cfg(feature = "gui")] // render, record or reproduce
fn a_recording_on_a_full_disk_fails_and_leaves_nothing() {
    if gpu_skipped() {
        return;
    }
    let s = scenario_path("hover.toml");
    for name in ["v.mp4", "v.gif", "frames"] {
        let Some(fs) = Tmpfs::mount("64k") else { return };
        fs.leave_free(FREE);
        let out = fs.path().join(name);
        let o =
            quadlab(&["record", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--size", "320x240", "--to", "3"]);
        assert_failed_naming(&o, &out);
        assert_eq!(names(fs.path()), ["filler"], "{name}: left behind");
    }
}

#[test]
fn a_csv_on_a_full_disk_fails_and_leaves_nothing() {
    let Some(fs) = Tmpfs::mount("64k") else { return };
    fs.leave_free(FREE);
    let out = fs.path().join("run.csv");
    let s = scenario_path("hover.toml");
    let o = quadlab(&["simulate", s.to_str().unwrap(), "--duration", "5", "--csv", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert_failed_naming(&o, &out);
    assert_eq!(names(fs.path()), ["filler"]);
}

#[test]
#[cfg(feature = "gui")] // render, record or reproduce
fn reproduce_on_a_full_disk_leaves_the_folder_as_it_was() {
    if gpu_skipped() {
        return;
    }
    // Room for the tables and a few figures (the whole report needs about 360 kB), so a writer
    // that is atomic file by file only would have replaced some of the earlier files.
    let Some(fs) = Tmpfs::mount("1m") else { return };
    // A docs/ folder from an earlier run, with a file of its own.
    let docs = fs.path().join("docs");
    std::fs::create_dir_all(docs.join("reproduction")).unwrap();
    std::fs::write(docs.join("REPRODUCTION.md"), "# the earlier report\n").unwrap();
    std::fs::write(docs.join("reproduction/indices.csv"), "earlier,numbers\n").unwrap();
    std::fs::write(docs.join("window.png"), "not ours").unwrap();
    fs.leave_free(150 * 1024);
    let before = snapshot(fs.path());
    let o = quadlab(&["reproduce", "--out", docs.to_str().unwrap(), "--duration", "2", "--figure-size", "300x200"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("No space left"), "{err}");
    assert_eq!(snapshot(fs.path()), before, "the folder changed: {err}");
}
