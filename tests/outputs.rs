//! Outputs that are not plain new files (issue 11, items 1 and 4): a device or FIFO given as an
//! output is written in place, never replaced or removed; a symbolic link is followed; `--csv -`
//! is standard output; a pipe that closes early ends the run with status 141 and no message.
//! Device nodes are copies made with mknod in a scratch folder, never the machine's own.
#![cfg_attr(not(feature = "gui"), allow(dead_code, unused_imports))] // helpers of the render, record and reproduce tests
#![cfg(unix)]
#![allow(clippy::unwrap_used)]

mod common;

use common::outputs::{char_device, fifo, is_char_device, names, quadlab, read_fifo, scratch};
use common::scenario_path;
use quadlab::files::{AtomicFile, write_atomic};
use std::io::{Read, Write};
use std::process::{Command, Stdio};

fn gpu_skipped() -> bool {
    std::env::var("QUADLAB_SKIP_GPU_TESTS").as_deref() == Ok("1")
}

fn render_to(out: &std::path::Path) -> std::process::Output {
    let s = scenario_path("hover.toml");
    quadlab(&["render", s.to_str().unwrap(), "--time", "0.5", "--size", "64x48", "--out", out.to_str().unwrap()])
}

#[test]
#[cfg(feature = "gui")] // render, record or reproduce
fn render_to_a_copy_of_dev_null_exits_0_and_leaves_the_char_device() {
    if gpu_skipped() {
        return;
    }
    let d = scratch();
    let Some(null) = char_device(d.path(), "null", 3) else { return };
    let o = render_to(&null);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(is_char_device(&null, 3), "the device was replaced");
    assert_eq!(names(d.path()), ["null"], "nothing beside it");
}

#[test]
#[cfg(feature = "gui")] // render, record or reproduce
fn writing_to_a_copy_of_dev_full_fails_clearly_and_leaves_the_device() {
    let d = scratch();
    let Some(full) = char_device(d.path(), "full", 7) else { return };
    let hover = scenario_path("hover.toml");
    let o = quadlab(&["simulate", hover.to_str().unwrap(), "--duration", "1", "--csv", full.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains(full.to_str().unwrap()) && err.contains("No space left on device"), "{err}");
    assert!(is_char_device(&full, 7), "the device was replaced");
    // The library's writer (every PNG, log and report goes through it) says the same.
    let e = write_atomic(&full, b"a session log").unwrap_err();
    assert_eq!(e.raw_os_error(), Some(28), "{e}");
    assert!(is_char_device(&full, 7));
    if !gpu_skipped() {
        let o = render_to(&full);
        assert_eq!(o.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&o.stderr).contains("No space left on device"));
        assert!(is_char_device(&full, 7));
    }
    assert_eq!(names(d.path()), ["full"], "nothing beside it");
}

#[test]
#[cfg(feature = "gui")] // render
fn a_fifo_given_as_out_gets_a_valid_png_and_stays_a_fifo() {
    if gpu_skipped() {
        return;
    }
    let d = scratch();
    let f = fifo(d.path(), "frame.png");
    let reader = read_fifo(&f);
    let o = render_to(&f);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = reader(10);
    let copy = d.path().join("copy.png");
    std::fs::write(&copy, &bytes).unwrap();
    let img = quadlab::headless::png_file::read_png(&copy).unwrap();
    assert_eq!((img.width, img.height), (64, 48));
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::symlink_metadata(&f).unwrap().file_type().is_fifo(), "the FIFO was replaced");
}

#[test]
fn a_symbolic_link_is_followed_and_stays_a_link() {
    let d = scratch();
    let real = d.path().join("real.toml");
    std::fs::write(&real, b"old").unwrap();
    let link = d.path().join("link.toml");
    std::os::unix::fs::symlink("real.toml", &link).unwrap();
    write_atomic(&link, b"new").unwrap();
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    assert_eq!(std::fs::read(&real).unwrap(), b"new");
    // A dangling link makes the file it names.
    let dangling = d.path().join("dangling");
    std::os::unix::fs::symlink("made.toml", &dangling).unwrap();
    write_atomic(&dangling, b"made").unwrap();
    assert_eq!(std::fs::read(d.path().join("made.toml")).unwrap(), b"made");
    assert_eq!(names(d.path()), ["dangling", "link.toml", "made.toml", "real.toml"]);
}

#[test]
fn temporary_names_are_unique_hidden_and_removed_and_modes_are_kept() {
    use std::os::unix::fs::PermissionsExt;
    let d = scratch();
    let target = d.path().join("out.csv");
    let (mut a, b) = (AtomicFile::create(&target).unwrap(), AtomicFile::create(&target).unwrap());
    let (ta, tb) = (a.temp_path().unwrap().to_path_buf(), b.temp_path().unwrap().to_path_buf());
    assert_ne!(ta, tb, "two writers of one file share no temporary");
    assert!(ta.file_name().unwrap().to_string_lossy().starts_with(".out.csv."));
    drop(b);
    assert!(!tb.exists(), "an abandoned temporary is removed");
    a.write_all(b"x").unwrap();
    a.commit().unwrap();
    assert_eq!(names(d.path()), ["out.csv"]);
    // A new file gets the umask's mode (not tempfile's 0600); a replaced one keeps its own.
    let mode = |p: &std::path::Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    assert_ne!(mode(&target) & 0o044, 0, "group and others may read a new file (umask 022)");
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o640)).unwrap();
    write_atomic(&target, b"y").unwrap();
    assert_eq!(mode(&target), 0o640);
}

#[test]
fn csv_dash_is_standard_output_and_no_file_named_dash() {
    let d = scratch();
    let hover = scenario_path("hover.toml");
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["simulate", hover.to_str().unwrap(), "--duration", "0.05", "--csv", "-"])
        .current_dir(d.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.starts_with("t_s,x_m,y_m,z_m,"), "{out}");
    assert_eq!(out.lines().count(), 1 + 5, "the header and rows at 0 … 0.04 s, nothing else: {out}");
    assert!(String::from_utf8_lossy(&o.stderr).contains("steps in"), "the indices go to stderr");
    assert!(names(d.path()).is_empty(), "a file was made: {:?}", names(d.path()));
}

#[test]
fn a_csv_pipe_that_closes_early_exits_141_without_a_message() {
    let hover = scenario_path("hover.toml");
    let hover = hover.to_str().unwrap();
    for target in ["-", "/dev/stdout"] {
        // `quadlab simulate --csv - | head -1`: read one line, then go away.
        let mut child = Command::new(env!("CARGO_BIN_EXE_quadlab"))
            .args(["simulate", hover, "--duration", "20", "--every", "0", "--csv", target])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut first = [0u8; 4];
        child.stdout.as_mut().unwrap().read_exact(&mut first).unwrap();
        assert_eq!(&first, b"t_s,");
        drop(child.stdout.take());
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(141), "--csv {target}: {err}");
        assert!(err.trim().is_empty(), "--csv {target}: {err}");
    }
}

#[test]
#[cfg(feature = "gui")] // render, record or reproduce
fn record_writes_a_device_and_a_fifo_in_place() {
    if gpu_skipped() {
        return;
    }
    let d = scratch();
    let Some(null) = char_device(d.path(), "null.mp4", 3) else { return };
    let s = scenario_path("hover.toml");
    let record = |out: &std::path::Path| {
        let args = ["record", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--size", "160x120"];
        quadlab(&[&args[..], &["--to", "1", "--layout", "3d"]].concat())
    };
    let o = record(&null);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(is_char_device(&null, 3), "the device was replaced");
    let f = fifo(d.path(), "clip.gif");
    let reader = read_fifo(&f);
    let o = record(&f);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let gif = reader(10);
    assert!(gif.starts_with(b"GIF89a") && gif.ends_with(b";"), "{} bytes", gif.len());
    assert_eq!(names(d.path()), ["clip.gif", "null.mp4"], "nothing beside them");
}
