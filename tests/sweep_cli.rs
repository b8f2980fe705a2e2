//! `quadlab sweep` and `sweep merge` on the command line (issue 14, item 7): each bad input is
//! refused with exit 2 naming the file, field and rule (an unknown key path with the nearest
//! valid one); a full disk exits 1 naming the file and leaves a resumable directory; SIGINT
//! mid-sweep exits 130 and `--resume` then ends with the bytes of an uninterrupted run.
#![cfg(unix)]
#![allow(clippy::unwrap_used)]

mod common;

use common::outputs::{Tmpfs, kill, quadlab, spawn, wait_for};
use std::path::Path;

/// A 2 × 2 grid, two controllers, 21 s runs: the sweep the tests fly.
const SPEC: &str = r#"
base = "builtin:paper-scenario-1"
controllers = ["abftsmc", "pid"]
duration_s = 21.0
[[axis]]
key = "faults[0].amplitude"
values = [0.2, 0.6]
[[axis]]
key = "uncertainty.mass_scale"
values = [0.9, 1.1]
"#;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `quadlab sweep ARGS`: exit 2 and stderr holding every one of `wanted`.
#[track_caller]
fn refused(args: &[&str], wanted: &[&str]) {
    let o = quadlab(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    for w in wanted {
        assert!(err.contains(w), "{args:?}: `{w}` not in: {err}");
    }
}

#[test]
fn bad_specs_and_flags_are_refused_before_anything_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let out = d.join("out");
    let o = out.to_str().unwrap();
    let typo = write(d, "typo.toml", &SPEC.replace("faults[0].amplitude", "faults[0].amplitud"));
    refused(
        &["sweep", &typo, "--out", o],
        &[
            "typo.toml:6:1",
            "field `axis[0].key`",
            "unknown key path `faults[0].amplitud`",
            "nearest valid key is `faults[0].amplitude`",
        ],
    );
    let empty = write(d, "empty.toml", &SPEC.replace("values = [0.2, 0.6]", "values = []"));
    refused(&["sweep", &empty, "--out", o], &["empty.toml:7:1", "axis[0].values", "at least one value"]);
    let unknown = write(d, "unknown.toml", &format!("colour = 3\n{SPEC}"));
    refused(&["sweep", &unknown, "--out", o], &["unknown.toml:1:1", "unknown field `colour`"]);
    let law = write(d, "law.toml", &SPEC.replace("\"pid\"", "\"lqr\""));
    refused(&["sweep", &law, "--out", o], &["law.toml:3:", "controllers[1]", "unknown controller `lqr`"]);
    let gains = write(
        d,
        "gains.toml",
        &format!("{}\n[gains.stiff.barrier.z]\nrho = -1\n", SPEC.replace("\"pid\"", "\"abftsmc@stiff\"")),
    );
    refused(&["sweep", &gains, "--out", o], &["gains.toml:13:1", "gains.stiff.barrier.z.rho", "must satisfy"]);
    let spec = write(d, "spec.toml", SPEC);
    for shard in ["2/2", "0/0", "3", "-1/2"] {
        refused(&["sweep", &spec, "--out", o, &format!("--shard={shard}")], &["--shard", "0 <= K < N"]);
    }
    assert!(!out.exists(), "a refused sweep writes nothing");
    // A directory holding something else.
    std::fs::create_dir_all(d.join("busy")).unwrap();
    write(&d.join("busy"), "notes.txt", "mine");
    refused(&["sweep", &spec, "--out", d.join("busy").to_str().unwrap()], &["is not empty and holds no sweep"]);
}

#[test]
fn a_cell_that_breaks_a_rule_is_written_invalid_and_the_sweep_goes_on() {
    let tmp = tempfile::tempdir().unwrap();
    let spec = write(tmp.path(), "s.toml", &SPEC.replace("[0.9, 1.1]", "[0.9, 1000.0]"));
    let out = tmp.path().join("out");
    let o = quadlab(&["sweep", &spec, "--out", out.to_str().unwrap(), "--jobs", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let results = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let invalid: Vec<&str> = results.lines().filter(|l| l.contains(",invalid,")).collect();
    assert_eq!(invalid.len(), 4, "{results}");
    assert!(
        invalid[0].contains("uncertainty.mass_scale: must satisfy 0.01 <= mass_scale <= 100 (got 1000)"),
        "{}",
        invalid[0]
    );
    assert_eq!(results.lines().filter(|l| l.contains(",ok,")).count(), 4, "{results}");
}

#[test]
fn merging_parts_of_different_sweeps_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let a = write(d, "a.toml", SPEC);
    let b = write(d, "b.toml", &SPEC.replace("0.9, 1.1", "0.9, 1.2"));
    let (pa, pb) = (d.join("pa"), d.join("pb"));
    for (spec, part, shard) in [(&a, &pa, "0/2"), (&b, &pb, "1/2")] {
        let o = quadlab(&["sweep", spec, "--out", part.to_str().unwrap(), "--shard", shard]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    refused(
        &["sweep", "merge", pa.to_str().unwrap(), pb.to_str().unwrap(), "--out", d.join("m").to_str().unwrap()],
        &["of another sweep"],
    );
    refused(&["sweep", "merge", pa.to_str().unwrap(), "--out", d.join("m").to_str().unwrap()], &["parts missing: 1/2"]);
}

#[test]
fn a_full_disk_fails_naming_the_file_and_the_directory_resumes() {
    // Room, once the filler is gone, for the finished directory's maps too.
    let Some(fs) = Tmpfs::mount("8m") else { return };
    let spec = {
        let tmp = fs.path().join("spec.toml");
        std::fs::write(&tmp, SPEC).unwrap();
        tmp
    };
    // Room for sweep.toml and the first rows (tmpfs counts 4 KiB pages): the disk fills in the
    // middle of the results.
    fs.leave_free(12 * 1024);
    let out = fs.path().join("out");
    let o = quadlab(&["sweep", spec.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", "1"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    let partial = out.join("results.csv.partial");
    assert!(
        err.contains("No space left") && err.contains(partial.to_str().unwrap()) && err.contains("--resume"),
        "{err}"
    );
    assert!(!out.join("results.csv").exists() && partial.exists());
    // Room again: --resume finishes it, with the bytes of a run that never stopped.
    std::fs::remove_file(fs.path().join("filler")).unwrap();
    let o = quadlab(&["sweep", spec.to_str().unwrap(), "--out", out.to_str().unwrap(), "--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let clean = tempfile::tempdir().unwrap();
    let o = quadlab(&["sweep", spec.to_str().unwrap(), "--out", clean.path().join("o").to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let read = |p: &Path| std::fs::read_to_string(p).unwrap();
    assert_eq!(read(&out.join("results.csv")), read(&clean.path().join("o/results.csv")));
}

#[test]
fn sigint_mid_sweep_leaves_a_directory_that_resumes_to_the_same_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    // 8 cells, so that the signal finds the sweep in its middle.
    let spec = write(tmp.path(), "s.toml", &SPEC.replace("[0.9, 1.1]", "[0.9, 0.95, 1.05, 1.1]"));
    let out = tmp.path().join("out");
    let child = spawn(&["sweep", &spec, "--out", out.to_str().unwrap(), "--jobs", "1"]);
    let partial = out.join("results.csv.partial");
    wait_for(120, "the first cell's rows", || std::fs::read_to_string(&partial).is_ok_and(|t| t.lines().count() >= 3));
    kill("INT", child.id());
    let o = child.wait_with_output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(err.contains("--resume"), "{err}");
    assert!(!out.join("results.csv").exists(), "no results under the final name");
    let o = quadlab(&["sweep", &spec, "--out", out.to_str().unwrap(), "--resume", "--jobs", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let clean = tmp.path().join("clean");
    let o = quadlab(&["sweep", &spec, "--out", clean.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let read = |p: &Path| std::fs::read_to_string(p).unwrap();
    assert_eq!(read(&out.join("results.csv")), read(&clean.join("results.csv")));
    assert_eq!(read(&out.join("summary.md")), read(&clean.join("summary.md")));
}
