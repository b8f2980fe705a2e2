//! `quadlab render` as a user drives it: the PNG it writes, and its refusals.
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
