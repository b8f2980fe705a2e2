//! DESIGN §2: `src/sim` is pure (no GPU, window, GUI, clock, threads or I/O), and `src/main.rs`
//! holds no simulation logic. A grep over the sources keeps it true.
#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn the_simulation_core_imports_nothing_impure() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_files(&root.join("src/sim"), &mut files);
    assert!(files.len() > 10, "found the sim sources");
    let forbidden = [
        "wgpu",
        "winit",
        "egui",
        "glam",
        "rayon",
        "std::fs",
        "std::io",
        "std::net",
        "std::thread",
        "std::time",
        "std::env",
        "std::process",
        "println!",
        "eprintln!",
        "crate::batch",
    ];
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for word in forbidden {
                assert!(!code.contains(word), "{}:{}: `{word}` in the pure core: {line}", f.display(), n + 1);
            }
        }
    }
}

/// Lines of Rust code (comments stripped) under `dir` that contain any of `words`.
fn offending_lines(dir: &str, words: &[&str]) -> Vec<String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_files(&root.join(dir), &mut files);
    assert!(!files.is_empty(), "found the sources of {dir}");
    let mut out = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for word in words {
                if code.contains(word) {
                    out.push(format!("{}:{}: `{word}`: {line}", f.display(), n + 1));
                }
            }
        }
    }
    out
}

#[test]
fn the_renderer_knows_nothing_of_the_simulation_or_the_ui() {
    // DESIGN §2: `src/render` is wgpu only; `bridge.rs` is the one place that knows both sides.
    let bad =
        offending_lines("src/render", &["crate::sim", "crate::bridge", "crate::batch", "nalgebra", "egui", "winit"]);
    assert!(bad.is_empty(), "{bad:#?}");
    let bad = offending_lines("src/sim", &["crate::render", "crate::bridge", "crate::headless"]);
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn the_runtime_has_no_gui_or_gpu_code() {
    // DESIGN §2: `src/runtime` is the simulation thread, the commands and the hand-off only.
    let bad = offending_lines("src/runtime", &["egui", "winit", "wgpu", "crate::render", "crate::bridge"]);
    assert!(bad.is_empty(), "{bad:#?}");
}
