//! DESIGN §2, the layering: one table of (room, what it must not import) for every room of
//! `src/`, checked by a grep over the sources (comments stripped). A rule that today's code
//! breaks is listed as a known exception beside the issue item that removes it, so the test
//! passes now and the breach stays visible; an exception that no longer matches fails
//! `every_known_exception_is_still_needed`, so the table shrinks when the fix lands.
//!
//! The rooms, lowest first (each imports only rooms further up this list, never one below):
//! `signals`, `sim`, `files`, `runtime`, `batch`; `render`; `bridge`; `view`; `ui`;
//! `ghost_view`, `frame`; `headless`; `reproduce`, `app`; `cli` (the command line, on top: it
//! may use every room, and no room may use it). `main.rs` (the binary, which only calls
//! `cli::main`) is not a room of the library.
#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};

/// One row: a room (a folder or one file under `src/`) and the words its code must not contain:
/// `crate::` paths of other rooms, outside crates, std modules, macros. Words are separated by
/// white space.
type Rule = (&'static str, &'static str);

/// A breach of a rule that today's code still has: (file under `src/`, forbidden word, why).
/// The "why" names the issue item that removes it.
const KNOWN_EXCEPTIONS: &[(&str, &str, &str)] = &[];

/// The table. A room's row names every room above it in the layering (it must not reach up)
/// and the outside crates and std modules its job has no use for.
const RULES: &[Rule] = &[
    // Leaves: the embedded font's bytes, and every colour with a meaning (issue 16) with its
    // tests; plain data, used from the 3D view, the plots and the sweep maps alike.
    (
        "fonts.rs",
        "crate::cli crate::sweep crate::files crate::sim crate::runtime crate::batch crate::render crate::bridge \
         crate::ui crate::ghost_view crate::view crate::frame crate::headless crate::reproduce \
         crate::app wgpu winit egui glam rayon std::fs std::thread",
    ),
    (
        "colours.rs",
        "crate::cli crate::sweep crate::files crate::sim crate::runtime crate::batch crate::render crate::bridge \
         crate::ui crate::ghost_view crate::view crate::frame crate::headless crate::reproduce \
         crate::app wgpu winit egui glam rayon std::fs std::thread",
    ),
    (
        "colours",
        "crate::cli crate::sweep crate::files crate::sim crate::runtime crate::batch crate::render crate::bridge \
         crate::ui crate::ghost_view crate::view crate::frame crate::headless crate::reproduce \
         crate::app wgpu winit egui glam rayon std::fs std::thread",
    ),
    (
        "signals.rs",
        "crate::cli crate::sweep crate::files crate::sim crate::runtime crate::batch crate::render crate::bridge \
         crate::ui crate::ghost_view crate::view crate::frame crate::headless crate::reproduce \
         crate::app wgpu winit egui glam rayon std::fs std::thread",
    ),
    // Reading (scenario files and session logs, parsed by `sim`) and the one atomic writer.
    (
        "files",
        "crate::cli crate::sweep crate::runtime crate::batch crate::render crate::bridge crate::ui \
         crate::ghost_view crate::view crate::frame crate::headless crate::reproduce crate::app wgpu \
         winit egui glam rayon",
    ),
    // Pure and deterministic: no GPU, window, GUI, clock, threads, I/O or printing.
    (
        "sim",
        "crate::cli crate::sweep crate::signals crate::files crate::runtime crate::batch crate::render \
         crate::bridge crate::ui crate::ghost_view crate::view crate::frame crate::headless \
         crate::reproduce crate::app wgpu winit egui glam rayon std::fs std::io std::net \
         std::thread std::time std::env std::process println! eprintln! print! eprint! \
         log:: \"--",
    ),
    // The simulation thread, the commands and the hand-off: no GUI, GPU or file code.
    (
        "runtime",
        "crate::cli crate::sweep crate::signals crate::files crate::batch crate::render crate::bridge crate::ui \
         crate::ghost_view crate::view crate::frame crate::headless crate::reproduce crate::app wgpu \
         winit egui glam rayon std::fs std::io std::env std::process println! eprintln!",
    ),
    // Many runs in parallel, tables, CSV, JSON: no GUI or GPU.
    (
        "batch",
        "crate::cli crate::sweep crate::signals crate::render crate::bridge crate::ui crate::ghost_view crate::view \
         crate::frame crate::headless crate::reproduce crate::app wgpu winit egui glam",
    ),
    // wgpu only: knows nothing of the simulation (`bridge` converts), the GUI or the window.
    (
        "render",
        "crate::cli crate::sweep crate::signals crate::files crate::sim crate::runtime crate::batch crate::bridge \
         crate::ui crate::ghost_view crate::view crate::frame crate::headless crate::reproduce \
         crate::app nalgebra winit egui rayon std::fs std::thread",
    ),
    // The one place that knows both sim and render types: plain conversion, no GPU calls.
    (
        "bridge",
        "crate::cli crate::sweep crate::signals crate::files crate::runtime crate::batch crate::ui \
         crate::ghost_view crate::view crate::frame crate::headless crate::reproduce crate::app wgpu \
         winit egui std::fs std::thread",
    ),
    // The view model (issue 12 item 2): what the window and the recorder keep of a flight to
    // show it, fed from the runtime's telemetry and ghost list, with the 3D view's tracker from
    // `bridge`: no GUI, GPU or window, no files, threads or printing.
    (
        "view",
        "crate::cli crate::sweep crate::signals crate::files crate::batch crate::render crate::ui crate::ghost_view \
         crate::frame crate::headless crate::reproduce crate::app wgpu winit egui egui_plot \
         glam rayon std::fs std::io std::env std::process std::thread println! eprintln!",
    ),
    // egui panels that return commands: never read files, never touch the GPU or the window.
    (
        "ui",
        "crate::cli crate::sweep crate::signals crate::files crate::batch crate::bridge crate::ghost_view \
         crate::frame crate::headless crate::reproduce crate::app wgpu winit glam rayon \
         std::fs std::io std::env std::process std::thread File::open read_to_string",
    ),
    (
        "ghost_view.rs",
        "crate::cli crate::sweep crate::signals crate::files crate::batch crate::frame crate::headless \
         crate::reproduce crate::app wgpu winit egui std::fs std::thread",
    ),
    // The composite frame (3D scene, then egui) into any texture view: no simulation, no window.
    (
        "frame.rs",
        "crate::cli crate::sweep crate::signals crate::files crate::sim crate::runtime crate::batch crate::bridge \
         crate::ghost_view crate::view crate::headless crate::reproduce crate::app winit std::fs \
         std::thread",
    ),
    // Sweeps over the fault space (issue 14): cells, runs, results, merge and reports; on the
    // batch rooms, without the GUI, the GPU or the window (its maps are drawn with plotters).
    (
        "sweep",
        "crate::cli crate::runtime crate::render crate::bridge crate::ui crate::ghost_view \
         crate::view crate::frame crate::headless crate::reproduce crate::app wgpu winit egui glam",
    ),
    // Automatic tuning (issue 15): CMA-ES over a law's gains, flying the sweep's and batch's
    // cases; no GUI, GPU or window (its cost plot is drawn with plotters, as the sweep maps are).
    (
        "tune",
        "crate::cli crate::runtime crate::render crate::bridge crate::ui crate::ghost_view \
         crate::view crate::frame crate::headless crate::reproduce crate::app wgpu winit egui glam",
    ),
    // Off-screen frames, screenshots and video: no window, no event loop.
    ("headless", "crate::cli crate::signals crate::batch crate::reproduce crate::app winit"),
    // Lessons (issue 17): files read into plain steps; the window and the recorder play them.
    (
        "lesson",
        "crate::cli crate::signals crate::batch crate::bridge crate::ghost_view crate::view crate::frame \
         crate::headless crate::reproduce crate::app wgpu winit egui glam rayon",
    ),
    // The paper's figures and tables: batch runs and headless figures, no window or GUI.
    (
        "reproduce",
        "crate::cli crate::signals crate::runtime crate::bridge crate::ui crate::ghost_view crate::view \
         crate::frame crate::app wgpu winit egui",
    ),
    // The window, on top of every room but the command line, which alone imports it.
    ("app", "crate::reproduce crate::cli"),
    // The command line (`cli::main`, which the binary and programs that register their own
    // laws call): the top room, it may use every room.
    ("cli", ""),
];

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

/// The sources of `room` (a folder or one file under `src/`), as (path under `src/`, text).
fn room_sources(room: &str) -> Vec<(String, String)> {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src");
    let path = src.join(room);
    let mut files = Vec::new();
    if path.is_dir() {
        rust_files(&path, &mut files);
    } else {
        files.push(path);
    }
    files.sort();
    let out: Vec<_> = files
        .iter()
        .map(|f| {
            let name = f.strip_prefix(&src).unwrap().to_string_lossy().replace('\\', "/");
            (name, std::fs::read_to_string(f).unwrap())
        })
        .collect();
    assert!(!out.is_empty(), "found the sources of {room}");
    out
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Whether `code` contains `word` as a whole path (`crate::ui` does not match `crate::uix`, nor
/// `egui` `pegui`).
fn contains_word(code: &str, word: &str) -> bool {
    code.match_indices(word).any(|(i, _)| {
        let before = code[..i].chars().next_back();
        let after = code[i + word.len()..].chars().next();
        let starts = !word.starts_with(is_ident) || !before.is_some_and(is_ident);
        let ends = !word.ends_with(is_ident) || !after.is_some_and(is_ident);
        starts && ends
    })
}

/// Every (file, line number, forbidden word, line) in `text` (the source of `file`), comments
/// stripped, that is not a known exception.
fn breaches(file: &str, text: &str, forbidden: &[&str]) -> Vec<(String, usize, String, String)> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        for &word in forbidden {
            if contains_word(code, word) && !KNOWN_EXCEPTIONS.iter().any(|&(f, w, _)| f == file && w == word) {
                out.push((file.to_string(), n + 1, word.to_string(), line.trim().to_string()));
            }
        }
    }
    out
}

#[test]
fn every_room_keeps_to_its_layer() {
    let mut bad = Vec::new();
    for &(room, words) in RULES {
        let forbidden: Vec<&str> = words.split_whitespace().collect();
        for (file, text) in room_sources(room) {
            for (f, n, word, line) in breaches(&file, &text, &forbidden) {
                bad.push(format!("src/{f}:{n}: `{word}` is not allowed in {room}: {line}"));
            }
        }
    }
    assert!(bad.is_empty(), "layering broken (DESIGN §2; see the table in tests/layering.rs):\n{}", bad.join("\n"));
}

#[test]
fn every_room_of_src_has_a_rule() {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src");
    // The crate root and the binary are not rooms: `lib.rs` lists the modules, `main.rs` calls
    // `cli::main`.
    let not_rooms = ["lib.rs", "main.rs"];
    let mut missing = Vec::new();
    for e in std::fs::read_dir(&src).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        if !not_rooms.contains(&name.as_str()) && !RULES.iter().any(|&(room, _)| room == name) {
            missing.push(name);
        }
    }
    assert!(missing.is_empty(), "rooms of src/ with no row in the layering table: {missing:?}");
    for &(room, _) in RULES {
        assert!(src.join(room).exists(), "the table names {room}, which src/ no longer has");
    }
}

#[test]
fn every_known_exception_is_still_needed() {
    for &(file, word, why) in KNOWN_EXCEPTIONS {
        let room = file.split('/').next().unwrap();
        let (_, words) = RULES.iter().find(|&&(r, _)| r == room).unwrap();
        assert!(words.split_whitespace().any(|w| w == word), "exception {file} `{word}` names a word its room may use");
        let text = std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src").join(file))
            .unwrap_or_default();
        let used = text.lines().any(|l| contains_word(l.split("//").next().unwrap_or(""), word));
        assert!(used, "src/{file} no longer uses `{word}` ({why}): delete its row from KNOWN_EXCEPTIONS");
    }
}

#[test]
fn the_check_sees_a_forbidden_import_and_ignores_comments_and_longer_names() {
    let (_, words) = RULES.iter().find(|&&(r, _)| r == "sim").unwrap();
    let sim: Vec<&str> = words.split_whitespace().collect();
    let text = "use crate::render::Scene;\n// use egui::Ui;\nuse crate::sim::uix;\nfn f() { let _ = wgpu::X; }\n";
    let found: Vec<_> = breaches("sim/x.rs", text, &sim).into_iter().map(|(_, n, w, _)| (n, w)).collect();
    assert_eq!(found, [(1, "crate::render".to_string()), (4, "wgpu".to_string())]);
    assert!(!contains_word("use crate::uix;", "crate::ui") && contains_word("crate::ui::x", "crate::ui"));
    assert!(!contains_word("pegui", "egui") && contains_word("(egui::Ui)", "egui"));
    // An exception covers its own file only.
    if let Some(&(file, word, _)) = KNOWN_EXCEPTIONS.first() {
        let line = format!("let x = {word}::y;");
        assert!(breaches(file, &line, &[word]).is_empty());
        assert_eq!(breaches("ui/gains.rs", &line, &[word]).len(), 1);
    }
}
