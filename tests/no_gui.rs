//! The binary built without the `gui` feature (`cargo test --no-default-features`, issue 13,
//! item 5): the batch commands work, `--help` lists only them, and the window, `render`,
//! `record` and `reproduce` are refused with exit 2 and a message that names the feature and
//! how to get it (instead of clap's "unrecognized subcommand", which would offer `replay` for
//! `render`). The default build's command line is tested in `cli.rs`.
#![cfg(not(feature = "gui"))]
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::process::{Command, Output};

fn quadlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quadlab")).args(args).output().expect("runs")
}

fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

/// The refusal names what was asked for, the feature, how to build it, and what this build has.
fn assert_refused(args: &[&str], what: &str) {
    let o = quadlab(args);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.is_empty(), "{args:?}: {out}");
    assert!(err.starts_with(&format!("error: {what} needs the `gui` feature")), "{args:?}: {err}");
    assert!(err.contains("`cargo build`"), "{args:?}: {err}");
    let has = err.split_once("This build has the batch commands: ").map_or("", |(_, l)| l);
    for batch in ["check", "simulate", "compare", "replay"] {
        assert!(has.contains(batch), "{args:?}: {err}");
    }
    assert!(!has.contains("render") && !has.contains("record"), "{args:?}: {err}");
    assert!(!err.contains("unrecognized") && !err.contains("similar"), "{args:?}: {err}");
}

#[test]
fn the_drawing_commands_and_the_window_are_refused_naming_the_feature() {
    for command in ["render", "record", "reproduce"] {
        let what = format!("`quadlab {command}`");
        assert_refused(&[command], &what);
        assert_refused(&[command, "--help"], &what);
        assert_refused(&[command, "scenarios/hover.toml", "--out", "x.png", "--time", "1"], &what);
    }
    assert_refused(&[], "the window");
    assert_refused(&["scenarios/hover.toml", "--frames", "2"], "the window");
}

#[test]
fn help_lists_the_batch_commands_and_says_what_is_left_out() {
    let o = quadlab(&["--help"]);
    let help = text(&o).0;
    assert!(o.status.success());
    for command in ["check", "simulate", "compare", "replay"] {
        assert!(help.contains(&format!("\n  {command} ")), "{command} missing: {help}");
    }
    for command in ["render", "record", "reproduce"] {
        assert!(!help.contains(&format!("\n  {command} ")), "{command} listed: {help}");
    }
    assert!(!help.contains("--frames") && !help.contains("--screenshot"), "the window's options: {help}");
    assert!(help.contains("without the `gui` feature"), "{help}");
    assert!(
        help.contains("Left out of this build (no `gui` feature): the window, render, record and reproduce"),
        "{help}"
    );
}

#[test]
fn the_batch_commands_fly_without_the_gpu() {
    let o = quadlab(&["check", "scenarios/hover.toml"]);
    assert!(o.status.success() && text(&o).0.contains(": ok:"), "{}", text(&o).1);
    let o = quadlab(&["simulate", "scenarios/hover.toml", "--duration", "0.2", "--json"]);
    assert!(o.status.success(), "{}", text(&o).1);
    let v: serde_json::Value = serde_json::from_str(&text(&o).0).unwrap();
    assert_eq!(v["steps"], 2000, "{v}");
    let o = quadlab(&["compare", "scenarios/hover.toml", "--duration", "0.2", "--controllers", "abftsmc,pid"]);
    assert!(o.status.success(), "{}", text(&o).1);
    assert!(text(&o).0.contains("pid"), "{}", text(&o).0);
    // A mistyped batch command still gets clap's tip.
    let o = quadlab(&["comapre"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).1.contains("a similar subcommand exists: 'compare'"), "{}", text(&o).1);
}
