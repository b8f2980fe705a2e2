//! Frame sizes the device cannot draw or read back are refused before any work, with status 2,
//! naming the limit and the adapter (issue 11, item 4): `render --size`, `record --size` and
//! `reproduce --figure-size`. (The window's `--size`: tests/window.rs.)
#![cfg(feature = "gui")] // frame sizes of render, record and the window: only with the `gui` feature
#![allow(clippy::unwrap_used)]

use std::path::PathBuf;
use std::process::Command;

fn gpu_skipped() -> bool {
    std::env::var("QUADLAB_SKIP_GPU_TESTS").as_deref() == Ok("1")
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("quadlab-sizes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn a_size_beyond_the_device_exits_2_naming_the_limit_before_any_work() {
    if gpu_skipped() {
        return;
    }
    let hover = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/hover.toml");
    let hover = hover.to_str().unwrap();
    let (png, mp4, dir) = (tmp("frame.png"), tmp("video.mp4"), tmp("report"));
    let (png, mp4, dir) = (png.to_str().unwrap(), mp4.to_str().unwrap(), dir.to_str().unwrap());
    // 8192 x 8193 is within every device's side limit (at least 8192), but its readback, 32768
    // bytes a row, is 32 kB over the 256 MiB buffers quadlab asks for. No adapter has a side of
    // 65536.
    let readback = "max_buffer_size of 268435456 bytes";
    let side = "max_texture_dimension_2d";
    for (args, needle) in [
        (vec!["render", hover, "--time", "1", "--out", png, "--size", "8192x8193"], readback),
        (vec!["render", hover, "--time", "1", "--out", png, "--size", "65536x100"], side),
        (vec!["render", hover, "--time", "1", "--out", png, "--size", "100x70000"], side),
        (vec!["record", hover, "--out", mp4, "--size", "8192x8193"], readback),
        (vec!["record", hover, "--out", mp4, "--size", "65536x100"], side),
        (vec!["reproduce", "--out", dir, "--figure-size", "8192x8193"], readback),
        (vec!["reproduce", "--out", dir, "--figure-size", "65536x100"], side),
    ] {
        let start = std::time::Instant::now();
        let o = Command::new(env!("CARGO_BIN_EXE_quadlab")).args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(!err.contains("panicked") && !err.contains("Validation Error"), "{args:?}: {err}");
        let flag = args.iter().find(|a| a.ends_with("size")).unwrap();
        assert!(err.contains(&format!("error: {flag}: frame size")) && err.contains(needle), "{args:?}: {err}");
        assert!(err.contains(" on ") && err.contains("):"), "{args:?} does not name the adapter: {err}");
        // Up front: no run of reproduce's 24 flights, no file, no folder.
        assert!(start.elapsed().as_secs() < 20, "{args:?} took {:?}", start.elapsed());
    }
    for p in [png, mp4, dir] {
        assert!(!std::path::Path::new(p).exists(), "{p} was made");
    }
}
