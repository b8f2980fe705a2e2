//! `quadlab record` and the recorder behind it (issue 5): ffprobe confirms what an mp4 holds, a
//! PNG sequence has the right count and names, two recordings of one session are the same
//! frames, and an interrupted or failed recording leaves nothing under the output name.
#![cfg(feature = "gui")] // the recorder: only with the `gui` feature
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::frames::assert_not_blank;
use common::scenario_path;
use quadlab::files::load_session;
use quadlab::headless::png_file::read_png;
use quadlab::headless::record::{Layout, RecordError, RecordRequest, png_name, record, record_frames};
use quadlab::render::CameraPreset;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::{AtomicBool, Ordering};

fn gpu_skipped() -> bool {
    std::env::var("QUADLAB_SKIP_GPU_TESTS").as_deref() == Ok("1")
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("quadlab-record-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn quadlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quadlab")).args(args).output().expect("runs")
}

/// Every entry of `d` (to check that nothing was left behind).
fn entries(d: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(d).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

fn ffprobe(path: &Path, entries: &str) -> String {
    let o = Command::new("ffprobe")
        .args(["-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries", entries])
        .args(["-of", "default=noprint_wrappers=1"])
        .arg(path)
        .output()
        .expect("ffprobe is installed (.ci/run installs ffmpeg)");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn small(layout: Layout) -> RecordRequest {
    RecordRequest {
        fps: 10.0,
        size: (320, 240),
        from_s: 0.5,
        to_s: Some(1.5),
        speed: 1.0,
        layout,
        camera: CameraPreset::Chase,
        plot: None,
        ui_scale: 1.0,
        title: None,
        ghosts: Vec::new(),
    }
}

#[test]
fn an_mp4_holds_the_frames_size_rate_and_duration_asked_for() {
    if gpu_skipped() {
        return;
    }
    let d = dir("mp4");
    let out = d.join("clip.mp4");
    let s = scenario_path("hover.toml");
    let o = quadlab(&[
        "record",
        s.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--fps",
        "12",
        "--size",
        "322x182",
        "--from",
        "1",
        "--to",
        "3",
        "--layout",
        "3d",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("24 frames") && stdout.contains("simulation"), "{stdout}");
    let probe = ffprobe(&out, "stream=codec_name,width,height,r_frame_rate,nb_read_frames:format=duration");
    for want in ["codec_name=h264", "width=322", "height=182", "r_frame_rate=12/1", "nb_read_frames=24"] {
        assert!(probe.contains(want), "{want} not in\n{probe}");
    }
    let duration: f64 = probe.lines().find_map(|l| l.strip_prefix("duration=")).unwrap().parse().unwrap();
    assert!((duration - 2.0).abs() < 0.05, "{duration} s");
    assert_eq!(entries(&d), vec!["clip.mp4"], "no temporary file is left beside it");
}

#[test]
fn a_gif_is_written_through_ffmpeg_too() {
    if gpu_skipped() {
        return;
    }
    let d = dir("gif");
    let out = d.join("clip.gif");
    let session = load_session(&scenario_path("hover.toml")).unwrap();
    let req = RecordRequest { to_s: Some(1.0), ..small(Layout::Scene) };
    let stats = record(&session, &req, &out, &mut |_, _| {}, &AtomicBool::new(false)).unwrap();
    assert_eq!(stats.frames, 5);
    let probe = ffprobe(&out, "stream=codec_name,width,height,nb_read_frames");
    for want in ["codec_name=gif", "width=320", "height=240", "nb_read_frames=5"] {
        assert!(probe.contains(want), "{want} not in\n{probe}");
    }
}

#[test]
fn a_png_sequence_has_the_right_count_and_names_and_shows_the_window() {
    if gpu_skipped() {
        return;
    }
    let d = dir("png");
    let out = d.join("frames");
    let session = load_session(&scenario_path("paper-scenario-1.toml")).unwrap();
    let req = RecordRequest { size: (640, 400), ..small(Layout::Full) };
    let stats = record(&session, &req, &out, &mut |_, _| {}, &AtomicBool::new(false)).unwrap();
    assert_eq!(stats.frames, 10);
    let want: Vec<String> = (0..10).map(png_name).collect();
    assert_eq!(entries(&out), want);
    assert_eq!(want[0], "frame-000000.png");
    assert_eq!(entries(&d), vec!["frames"], "no temporary folder is left beside it");
    let img = read_png(&out.join(&want[9])).unwrap();
    assert_eq!((img.width, img.height), (640, 400));
    assert_not_blank(&img);
    // The full layout: the side panel's dark theme on the left, the 3D view's light sky right.
    let dark = img.pixel(150, 200).unwrap();
    let sky = img.pixel(620, 5).unwrap();
    assert!(dark[..3].iter().all(|&c| c < 70), "side panel {dark:?}");
    assert!(sky[..3].iter().all(|&c| c > 150), "3D view {sky:?}");
    // A folder that exists and is not empty is refused before any work.
    let again = record(&session, &req, &out, &mut |_, _| {}, &AtomicBool::new(false));
    assert!(matches!(&again, Err(RecordError::Usage(m)) if m.contains("not empty")), "{again:?}");
}

#[test]
fn a_title_card_opens_the_video_for_two_seconds() {
    if gpu_skipped() {
        return;
    }
    let d = dir("title");
    let out = d.join("talk.mp4");
    let s = scenario_path("hover.toml");
    let o = quadlab(&[
        "record",
        s.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--fps",
        "10",
        "--size",
        "320x180",
        "--from",
        "1",
        "--to",
        "2",
        "--layout",
        "present",
        "--title",
        "Chattering\\nand tanh",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // 2 s of card at 10 frames/s, then the flight's 10 frames.
    let probe = ffprobe(&out, "stream=nb_read_frames");
    assert!(probe.contains("nb_read_frames=30"), "{probe}");
    // The card's frame: the title's text over the panels' colour (the PNG path, same frames).
    let frames = d.join("frames");
    let session = load_session(&s).unwrap();
    let req = RecordRequest {
        fps: 10.0,
        size: (320, 180),
        from_s: 1.0,
        to_s: Some(1.2),
        title: Some("Chattering\nand tanh".into()),
        ..small(Layout::Present)
    };
    record(&session, &req, &frames, &mut |_, _| {}, &AtomicBool::new(false)).unwrap();
    assert_eq!(entries(&frames).len(), 22);
    let card = read_png(&frames.join(png_name(0))).unwrap();
    if let Ok(keep) = std::env::var("QUADLAB_KEEP_SHOT") {
        std::fs::copy(frames.join(png_name(0)), keep).unwrap();
    }
    // Light text on the dark panel colour: some pixels bright, the corners dark.
    let bright = card.pixels.chunks_exact(4).filter(|p| p[..3].iter().all(|&c| c > 180)).count();
    assert!(bright > 200, "no title text: {bright} bright pixels");
    assert!(card.pixel(2, 2).unwrap()[..3].iter().all(|&c| c < 70), "{:?}", card.pixel(2, 2));
    // The flight follows: the 3D view's light sky at the top of frame 20.
    let flight = read_png(&frames.join(png_name(20))).unwrap();
    assert!(flight.pixel(300, 3).unwrap()[..3].iter().all(|&c| c > 150), "{:?}", flight.pixel(300, 3));
}

#[test]
fn the_present_layout_has_no_side_panel_and_shows_the_asked_plot_at_the_asked_scale() {
    if gpu_skipped() {
        return;
    }
    let d = dir("present");
    let out = d.join("frames");
    let session = load_session(&scenario_path("paper-scenario-1.toml")).unwrap();
    let req = RecordRequest {
        size: (640, 400),
        to_s: Some(0.7),
        plot: Some(quadlab::ui::plots::PlotTab::Spectrum),
        ui_scale: 1.5,
        ..small(Layout::Present)
    };
    record(&session, &req, &out, &mut |_, _| {}, &AtomicBool::new(false)).unwrap();
    let img = read_png(&out.join(png_name(1))).unwrap();
    assert_not_blank(&img);
    if let Ok(keep) = std::env::var("QUADLAB_KEEP_SHOT") {
        std::fs::copy(out.join(png_name(1)), keep).unwrap();
    }
    // No side panel: the 3D view's light ground reaches the left edge, the plots (dark) fill the
    // lower half.
    let left = img.pixel(5, 120).unwrap();
    assert!(left[..3].iter().all(|&c| c > 150), "the 3D view at the left edge: {left:?}");
    let low = img.pixel(320, 330).unwrap();
    assert!(low[..3].iter().all(|&c| c < 90), "the plot panel below: {low:?}");
}

#[test]
fn two_recordings_of_one_session_are_the_same_frames() {
    if gpu_skipped() {
        return;
    }
    let session = load_session(&scenario_path("paper-scenario-1.toml")).unwrap();
    let req = RecordRequest { size: (480, 300), from_s: 19.8, to_s: Some(20.4), ..small(Layout::Full) };
    let hashes = || {
        let mut v = Vec::new();
        record_frames(
            &session,
            &req,
            &mut |img| {
                use std::hash::{Hash, Hasher};
                let mut h = std::collections::hash_map::DefaultHasher::new();
                img.pixels.hash(&mut h);
                v.push(h.finish());
                Ok(())
            },
            &mut |_, _| {},
            &AtomicBool::new(false),
        )
        .unwrap();
        v
    };
    let (a, b) = (hashes(), hashes());
    assert_eq!(a.len(), 6);
    assert_eq!(a, b, "the raw frames differ between two recordings");
    assert!(a.windows(2).all(|w| w[0] != w[1]), "the frames should move: {a:?}");
}

#[test]
fn an_interrupted_recording_leaves_nothing() {
    if gpu_skipped() {
        return;
    }
    let session = load_session(&scenario_path("hover.toml")).unwrap();
    for name in ["cut.mp4", "cut"] {
        let d = dir(&format!("cut-{name}"));
        let out = d.join(name);
        let cancel = AtomicBool::new(false);
        let r = record(
            &session,
            &small(Layout::Scene),
            &out,
            &mut |done, _| {
                if done == 3 {
                    cancel.store(true, Ordering::Relaxed);
                }
            },
            &cancel,
        );
        assert!(matches!(r, Err(RecordError::Interrupted)), "{r:?}");
        assert!(entries(&d).is_empty(), "{name}: left behind {:?}", entries(&d));
    }
}

#[test]
fn bad_flags_and_a_missing_ffmpeg_are_named() {
    let d = dir("flags");
    let s = scenario_path("hover.toml");
    let out = d.join("x.mp4");
    for (args, needle) in [
        (vec!["--fps", "0"], "--fps 0"),
        (vec!["--from", "30"], "--from 30"),
        (vec!["--to", "0.5", "--from", "1"], "--to 0.5"),
        (vec!["--speed", "-2"], "--speed -2"),
        (vec!["--layout", "split"], "unknown layout `split`"),
    ] {
        let mut all = vec!["record", s.to_str().unwrap(), "--out", out.to_str().unwrap()];
        all.extend(args);
        let o = quadlab(&all);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{all:?}: {err}");
        assert!(err.contains(needle), "{all:?}: {err}");
    }
    let nowhere = d.join("missing").join("x.mp4");
    let o = quadlab(&["record", s.to_str().unwrap(), "--out", nowhere.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.code() == Some(2) && err.contains("does not exist"), "{err}");
    let avi = d.join("x.avi");
    let o = quadlab(&["record", s.to_str().unwrap(), "--out", avi.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("`.avi` is not a format"), "{o:?}");
    if gpu_skipped() {
        return;
    }
    // No ffmpeg on the PATH: the message names the package, and nothing is written.
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["record", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--to", "0.5"])
        .env("PATH", d.to_str().unwrap())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("ffmpeg not found") && err.contains("apt-get install ffmpeg"), "{err}");
    assert!(entries(&d).is_empty(), "left behind {:?}", entries(&d));
}

#[test]
fn ctrl_c_during_a_recording_leaves_nothing_and_exits_130() {
    if gpu_skipped() {
        return;
    }
    let d = dir("sigint");
    let out = d.join("long.mp4");
    let s = scenario_path("paper-scenario-1.toml");
    let child = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["record", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--size", "640x400"])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Let it get going (ffmpeg started, frames flowing), then interrupt it as a terminal would.
    // Its hidden temporary file beside the output: `.long.mp4.XXXXXX.partial`.
    let started = || entries(&d).iter().any(|n| n.starts_with(".long.mp4.") && n.ends_with(".partial"));
    let start = std::time::Instant::now();
    while !started() && start.elapsed().as_secs() < 20 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert!(started(), "the recording never started writing");
    std::thread::sleep(std::time::Duration::from_millis(300));
    let kill = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(kill.success());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted: nothing written"), "{err}");
    assert!(entries(&d).is_empty(), "left behind {:?}", entries(&d));
}

#[test]
fn a_recording_of_a_run_that_loses_control_ends_two_seconds_after() {
    if gpu_skipped() {
        return;
    }
    // rotor-failure.toml loses control at 5.14 s (a rotor dies): 7.14 s of video, not 30.
    let session = load_session(&scenario_path("rotor-failure.toml")).unwrap();
    let req = RecordRequest { fps: 5.0, from_s: 0.0, to_s: None, ..small(Layout::Scene) };
    let mut n = 0;
    record_frames(
        &session,
        &req,
        &mut |_| {
            n += 1;
            Ok(())
        },
        &mut |_, _| {},
        &AtomicBool::new(false),
    )
    .unwrap();
    assert_eq!(n, (7.1418_f64 * 5.0).round() as usize, "{n} frames");
}
