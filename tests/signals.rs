//! Signals (issue 11, item 3): SIGINT, SIGTERM and SIGHUP sent with `kill` to the real binary
//! in the middle of `simulate --csv`, `record` (mp4, gif, PNG folder) and `reproduce` end it
//! with 128 + N (130, 143, 129) and leave the folder exactly as it was: no partial file, no
//! staging folder, and no ffmpeg left running. A stalled ffmpeg (SIGSTOP'ed) makes `record`
//! fail within the stall limit, naming the stall.
#![cfg_attr(not(feature = "gui"), allow(dead_code, unused_imports))] // helpers of the render, record and reproduce tests
#![cfg(unix)]
#![allow(clippy::unwrap_used)]

mod common;

use common::outputs::{alive, children_of, kill, names, scratch, snapshot, spawn, wait_for};
use common::scenario_path;
use std::process::{Child, Command, Output};
use std::time::{Duration, Instant};

const SIGNALS: [(&str, i32); 3] = [("INT", 130), ("TERM", 143), ("HUP", 129)];

fn gpu_skipped() -> bool {
    std::env::var("QUADLAB_SKIP_GPU_TESTS").as_deref() == Ok("1")
}

/// True when `dir` holds a hidden temporary entry (`.NAME.XXXXXX.partial`).
fn has_temporary(dir: &std::path::Path) -> bool {
    names(dir).iter().any(|n| n.starts_with('.') && n.ends_with(".partial"))
}

/// Send `sig`, wait for the child, and check its status and stderr.
#[track_caller]
fn stop_with(child: Child, sig: &str, status: i32) -> Output {
    kill(sig, child.id());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(status), "SIG{sig}: {err}");
    assert!(err.contains(&format!("SIG{sig}")) && err.contains("interrupted"), "SIG{sig}: {err}");
    o
}

#[test]
fn a_handled_signal_is_remembered_with_its_number() {
    let s = quadlab::signals::install().unwrap();
    assert_eq!(s.received(), None);
    assert_eq!(quadlab::signals::exit_status(), 130, "none yet: as for Ctrl-C");
    kill("HUP", std::process::id());
    wait_for(5, "the handler", || s.received().is_some());
    assert_eq!(quadlab::signals::received(), Some(quadlab::signals::SIGHUP));
    assert_eq!(quadlab::signals::exit_status(), 129);
}

#[test]
fn simulate_csv_leaves_no_partial_file_after_any_signal() {
    let hover = scenario_path("hover.toml");
    for (sig, status) in SIGNALS {
        let d = scratch();
        std::fs::write(d.path().join("keep.txt"), "mine").unwrap();
        let csv = d.path().join("run.csv");
        let child = spawn(&[
            "simulate",
            hover.to_str().unwrap(),
            "--duration",
            "60",
            "--every",
            "0",
            "--csv",
            csv.to_str().unwrap(),
        ]);
        wait_for(20, "the CSV's temporary file", || has_temporary(d.path()));
        std::thread::sleep(Duration::from_millis(200));
        stop_with(child, sig, status);
        assert_eq!(names(d.path()), ["keep.txt"], "SIG{sig} left files behind");
    }
}

/// Start a long recording into `d/name`, wait until its output is being written and (for a
/// video) its ffmpeg runs; the child and ffmpeg's pid.
fn start_recording(d: &std::path::Path, name: &str, env: &[(&str, &str)]) -> (Child, Option<u32>) {
    let s = scenario_path("paper-scenario-1.toml");
    let out = d.join(name);
    let child = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["record", s.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .args(["--size", "320x240", "--layout", "3d"])
        .envs(env.iter().copied())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    wait_for(30, "the recording's temporary output", || has_temporary(d));
    let ffmpeg = if name.contains('.') {
        let pid = child.id();
        wait_for(10, "ffmpeg", || children_of(pid).iter().any(|(_, c)| c == "ffmpeg"));
        children_of(pid).into_iter().find(|(_, c)| c == "ffmpeg").map(|(p, _)| p)
    } else {
        None
    };
    std::thread::sleep(Duration::from_millis(300));
    (child, ffmpeg)
}

#[test]
#[cfg(feature = "gui")] // render, record or reproduce
fn record_leaves_nothing_and_no_ffmpeg_after_any_signal() {
    if gpu_skipped() {
        return;
    }
    for name in ["clip.mp4", "clip.gif", "frames"] {
        for (sig, status) in SIGNALS {
            let d = scratch();
            let (child, ffmpeg) = start_recording(d.path(), name, &[]);
            stop_with(child, sig, status);
            assert!(names(d.path()).is_empty(), "{name}, SIG{sig}: left {:?}", names(d.path()));
            if let Some(pid) = ffmpeg {
                assert!(!alive(pid), "{name}, SIG{sig}: ffmpeg {pid} still runs");
            }
        }
    }
}

#[test]
#[cfg(feature = "gui")] // render, record or reproduce
fn reproduce_leaves_the_folder_as_it_was_after_a_signal() {
    if gpu_skipped() {
        return;
    }
    for (sig, status) in SIGNALS {
        let d = scratch();
        let docs = d.path().join("docs");
        std::fs::create_dir_all(docs.join("reproduction")).unwrap();
        std::fs::write(docs.join("REPRODUCTION.md"), "# the earlier report\n").unwrap();
        std::fs::write(docs.join("reproduction/indices.csv"), "earlier,numbers\n").unwrap();
        std::fs::write(docs.join("window.png"), "not ours").unwrap();
        let before = snapshot(d.path());
        let child = spawn(&["reproduce", "--out", docs.to_str().unwrap(), "--duration", "20"]);
        wait_for(20, "the staging folder", || has_temporary(&docs));
        std::thread::sleep(Duration::from_millis(300));
        stop_with(child, sig, status);
        assert_eq!(snapshot(d.path()), before, "SIG{sig}: the folder changed");
    }
    // A folder that did not exist is not left behind either.
    let d = scratch();
    let fresh = d.path().join("new").join("report");
    let child = spawn(&["reproduce", "--out", fresh.to_str().unwrap(), "--duration", "20"]);
    wait_for(20, "the staging folder", || fresh.is_dir() && has_temporary(&fresh));
    stop_with(child, "TERM", 143);
    assert!(names(d.path()).is_empty(), "left {:?}", names(d.path()));
}

#[test]
#[cfg(feature = "gui")] // render, record or reproduce
fn a_stalled_ffmpeg_fails_the_recording_within_the_limit_naming_the_stall() {
    if gpu_skipped() {
        return;
    }
    let d = scratch();
    let (child, ffmpeg) = start_recording(d.path(), "clip.mp4", &[("QUADLAB_FFMPEG_STALL_S", "2")]);
    let ffmpeg = ffmpeg.unwrap();
    kill("STOP", ffmpeg);
    let stopped = Instant::now();
    let mut child = child;
    let pid = child.id();
    // A recording that hangs on the stopped ffmpeg is a failure, not a test that never ends.
    while child.try_wait().unwrap().is_none() && stopped.elapsed() < Duration::from_secs(20) {
        std::thread::sleep(Duration::from_millis(20));
    }
    let hung = child.try_wait().unwrap().is_none();
    if hung {
        let _ = child.kill();
    }
    let o = child.wait_with_output().unwrap();
    let waited = stopped.elapsed();
    // Whatever happened, leave no stopped process behind.
    if alive(ffmpeg) {
        let _ = Command::new("kill").args(["-CONT", &ffmpeg.to_string()]).status();
        let _ = Command::new("kill").args(["-KILL", &ffmpeg.to_string()]).status();
    }
    assert!(!hung, "record still waited on the stopped ffmpeg after 20 s");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("stalled") && err.contains("clip.mp4"), "{err}");
    assert!(waited < Duration::from_secs(10), "took {waited:?} with a 2 s limit");
    assert!(names(d.path()).is_empty(), "left {:?}", names(d.path()));
    assert!(!alive(ffmpeg) && children_of(pid).is_empty(), "ffmpeg was not reaped");
}
