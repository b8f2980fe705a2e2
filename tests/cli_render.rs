//! `quadlab render` as a user drives it: the PNG it writes, and its refusals.
#![cfg(feature = "gui")] // the renderer: only with the `gui` feature
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::frames::{assert_not_blank, count_near};
use common::scenario_path;
use quadlab::headless::png_file::read_png;
use std::path::PathBuf;
use std::process::{Command, Output};

fn quadlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quadlab")).args(args).output().expect("runs")
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("quadlab-cli-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn gpu_skipped() -> bool {
    std::env::var("QUADLAB_SKIP_GPU_TESTS").as_deref() == Ok("1")
}

#[test]
fn render_writes_the_frame_it_names() {
    if gpu_skipped() {
        return;
    }
    let out = tmp("frame.png");
    let s = scenario_path("paper-scenario-2.toml");
    let o = quadlab(&[
        "render",
        s.to_str().unwrap(),
        "--time",
        "20.5",
        "--out",
        out.to_str().unwrap(),
        "--size",
        "200x120",
        "--camera",
        "top",
        "--controller",
        "abtsmc",
        "--body-axes",
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout.contains("200x120") && stdout.contains("t = 20.5000 s") && stdout.contains("abtsmc"), "{stdout}");
    let img = read_png(&out).unwrap();
    assert_eq!((img.width, img.height), (200, 120));
    assert_not_blank(&img);
    assert!(!out.with_file_name("frame.png.partial").exists());
}

#[test]
fn render_refuses_bad_flags_with_status_2_and_names_them() {
    let out = tmp("never.png");
    let o = out.to_str().unwrap();
    for (args, needle) in [
        (vec!["render", "--time", "-1", "--out", o], "--time -1"),
        (vec!["render", "--time", "61", "--out", o], "[0, 60]"),
        (vec!["render", "--time", "1", "--out", o, "--size", "0x10"], "at least 1 pixel"),
        (vec!["render", "--time", "1", "--out", o, "--size", "big"], "WIDTHxHEIGHT"),
        (vec!["render", "--time", "1", "--out", o, "--camera", "orbit"], "chase, top, side, free"),
        (vec!["render", "--time", "1", "--out", o, "--controller", "lqr"], "unknown controller"),
    ] {
        let r = quadlab(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    assert!(!out.exists());
}

#[test]
fn render_into_a_directory_fails_and_leaves_nothing() {
    if gpu_skipped() {
        return;
    }
    let dir = tmp("a-directory");
    std::fs::create_dir_all(&dir).unwrap();
    let r = quadlab(&["render", "--time", "0.5", "--out", dir.to_str().unwrap(), "--size", "32x32"]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(1), "{err}");
    assert!(err.contains("a-directory") && err.contains("directory"), "{err}");
    assert!(!dir.with_file_name("a-directory.partial").exists());
}

#[cfg(target_os = "linux")]
#[test]
fn without_an_adapter_render_says_what_to_install() {
    // There is no Metal on Linux: limiting wgpu to it leaves no adapter at all.
    let out = tmp("no-adapter.png");
    let r = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["render", "--time", "1", "--out", out.to_str().unwrap()])
        .env("WGPU_BACKEND", "metal")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(1), "{err}");
    assert!(err.contains("no usable GPU adapter") && err.contains("mesa-vulkan-drivers"), "{err}");
    assert!(!out.exists());
}

#[test]
fn an_adapter_name_that_matches_nothing_lists_the_adapters() {
    if gpu_skipped() {
        return;
    }
    let r = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["render", "--time", "1", "--out", tmp("unnamed.png").to_str().unwrap()])
        .env("WGPU_ADAPTER_NAME", "no-such-gpu-anywhere")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(1), "{err}");
    assert!(err.contains("no-such-gpu-anywhere") && err.contains("available:"), "{err}");
}

#[test]
fn render_with_controllers_draws_every_vehicle_in_its_colour() {
    if gpu_skipped() {
        return;
    }
    let out = tmp("ghosts.png");
    let s = scenario_path("paper-scenario-1.toml");
    let o = quadlab(&[
        "render",
        s.to_str().unwrap(),
        "--time",
        "6",
        "--out",
        out.to_str().unwrap(),
        "--size",
        "640x400",
        "--controllers",
        "abftsmc,abftsmc-sign,asmc",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = read_png(&out).unwrap();
    assert_not_blank(&img);
    let colours = quadlab::render::palette::VEHICLE_HEX;
    for (i, hex) in colours.iter().take(3).enumerate() {
        let n = count_near(&img, *hex, 60, glam::Vec2::ZERO, 0.0).0;
        assert!(n > 100, "vehicle {i} ({hex:06X}): {n} pixels of its colour");
    }
    // A vehicle not flown leaves its colour out.
    assert!(count_near(&img, colours[3], 30, glam::Vec2::ZERO, 0.0).0 < 20);
}

#[test]
fn bad_controller_lists_are_refused_with_status_2() {
    let out = tmp("never-ghosts.png");
    let o = out.to_str().unwrap();
    for (args, needle) in [
        (vec!["render", "--time", "1", "--out", o, "--controllers", "abftsmc,abftsmc"], "named twice"),
        (vec!["render", "--time", "1", "--out", o, "--controllers", "abftsmc,lqr"], "unknown controller \"lqr\""),
        (
            vec!["render", "--time", "1", "--out", o, "--controller", "pid", "--controllers", "asmc,pid"],
            "cannot be used",
        ),
        (vec!["record", "x.toml", "--out", o, "--controllers", "asmc,,pid"], "unknown controller \"\""),
    ] {
        let r = quadlab(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    assert!(!out.exists());
}

#[test]
fn rust_log_shows_the_dependencies_records_and_a_plain_run_prints_no_noise() {
    if gpu_skipped() {
        return;
    }
    let out = tmp("logged.png");
    let args = ["render", "--time", "1", "--out", out.to_str().unwrap(), "--size", "64x48"];
    // Without RUST_LOG: quadlab's own lines only (none for a frame that flew cleanly).
    let plain = Command::new(env!("CARGO_BIN_EXE_quadlab")).args(args).env_remove("RUST_LOG").output().unwrap();
    let err = String::from_utf8_lossy(&plain.stderr);
    assert!(plain.status.success(), "{err}");
    assert!(err.trim().is_empty(), "a plain render printed: {err}");
    // With RUST_LOG=debug: wgpu's records, which were dropped before quadlab had a logger.
    let debug = Command::new(env!("CARGO_BIN_EXE_quadlab")).args(args).env("RUST_LOG", "debug").output().unwrap();
    let err = String::from_utf8_lossy(&debug.stderr);
    assert!(debug.status.success(), "{err}");
    assert!(err.lines().any(|l| l.starts_with("[DEBUG wgpu") || l.starts_with("[INFO wgpu")), "{err:.2000}");
    assert!(err.lines().any(|l| l.starts_with("[DEBUG naga")), "{err:.2000}");
}

#[test]
fn quadlabs_own_warnings_show_without_rust_log_and_keep_their_words() {
    if gpu_skipped() {
        return;
    }
    // Rotor 1 dies at 5 s: the frame at 14 s is the last sample before control was lost.
    let out = tmp("lost.png");
    let s = scenario_path("rotor-failure.toml");
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["render", s.to_str().unwrap(), "--time", "14", "--out", out.to_str().unwrap(), "--size", "64x48"])
        .env_remove("RUST_LOG")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.starts_with("warning: abftsmc lost control at t = ") && err.contains("the frame shows t = "), "{err}");
    // RUST_LOG=off silences it: it went through the logger.
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["render", s.to_str().unwrap(), "--time", "14", "--out", out.to_str().unwrap(), "--size", "64x48"])
        .env("RUST_LOG", "off")
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&o.stderr).trim().is_empty());
}

#[test]
fn render_on_mesas_gl_driver_draws_the_same_frame_as_vulkan() {
    if gpu_skipped() {
        return;
    }
    // llvmpipe through GL has no view formats (DownlevelFlags::VIEW_FORMATS): the off-screen
    // target is an sRGB texture itself.
    let s = scenario_path("paper-scenario-1.toml");
    let frame = |backend: &str| {
        let out = tmp(&format!("backend-{backend}.png"));
        let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
            .args(["render", s.to_str().unwrap(), "--time", "21", "--out", out.to_str().unwrap()])
            .args(["--size", "320x200", "--no-msaa"])
            .env("WGPU_BACKEND", backend)
            .env_remove("WGPU_ADAPTER_NAME")
            .output()
            .unwrap();
        let (stdout, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
        assert!(o.status.success(), "WGPU_BACKEND={backend}: {err}");
        (stdout.into_owned(), read_png(&out).unwrap())
    };
    let (said, gl) = frame("gl");
    assert!(said.contains(", Gl)"), "not drawn through GL: {said}");
    assert_not_blank(&gl);
    let (said, vulkan) = frame("vulkan");
    assert!(said.contains(", Vulkan)"), "{said}");
    // The same pixels but for rasterisation details: not a darker (doubly encoded) or lighter
    // (never encoded) sRGB frame.
    let d = common::frames::difference(&gl, &vulkan, 24);
    assert!(d.pixels_over * 100 < (320 * 200), "{} of 64000 pixels differ by more than 24", d.pixels_over);
}

#[test]
fn record_on_mesas_gl_driver_writes_its_frames_too() {
    if gpu_skipped() {
        return;
    }
    // The recorder's egui pass drew into the raw view's format, which GL lacks (a pipeline
    // format mismatch): it must take the target's format as `render` does.
    let dir = tmp("record-gl");
    let _ = std::fs::remove_dir_all(&dir);
    let s = scenario_path("paper-scenario-1.toml");
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["record", s.to_str().unwrap(), "--out", dir.to_str().unwrap()])
        .args(["--from", "20", "--to", "20.1", "--fps", "10", "--size", "320x200"])
        .env("WGPU_BACKEND", "gl")
        .env_remove("WGPU_ADAPTER_NAME")
        .output()
        .unwrap();
    let (said, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "{err}");
    assert!(said.contains(", Gl)"), "not drawn through GL: {said}");
    assert_not_blank(&read_png(&dir.join("frame-000000.png")).unwrap());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn record_refuses_a_bad_plot_tab_or_ui_scale_with_status_2_naming_the_flag() {
    let p1 = scenario_path("paper-scenario-1.toml");
    let out = tmp("never.mp4");
    for (flag, value, needle) in [
        ("--plot", "bogus", "choose surfaces, gains, tracking, inputs, spectrum or portrait"),
        ("--ui-scale", "9", "[0.5, 3]"),
        ("--layout", "wide", "full, 3d or present"),
    ] {
        let o = quadlab(&["record", p1.to_str().unwrap(), "--out", out.to_str().unwrap(), flag, value]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}: {err}");
        assert!(err.contains(needle), "{flag} {value}: {err}");
        assert!(!out.exists());
    }
}
