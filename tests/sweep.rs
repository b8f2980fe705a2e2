//! Sweeps (issue 14) through the library: shards merge to the unsharded bytes, a resume after a
//! stop ends with the uninterrupted bytes, a torn line is dropped, and a directory of another
//! sweep is refused.

use quadlab::sweep::merge::merge;
use quadlab::sweep::resolved::Shard;
use quadlab::sweep::run::{Options, SweepError, run};
use quadlab::sweep::{SweepSpec, parse_spec};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

/// Two controllers on a 2 × 3 grid of 21 s runs of paper scenario 1 (the fault at 20 s).
const SPEC: &str = r#"
base = "builtin:paper-scenario-1"
controllers = ["abftsmc", "pid"]
duration_s = 21.0
[[axis]]
key = "faults[0].amplitude"
values = [0.2, 0.6]
[[axis]]
key = "uncertainty.mass_scale"
values = [0.9, 1.1, 500.0]
"#;

fn spec() -> SweepSpec {
    parse_spec("grid.toml", SPEC, Path::new(".")).unwrap_or_else(|e| panic!("{e}"))
}

fn opts(out: &Path, shard: Shard, jobs: usize, resume: bool) -> Options {
    Options { out: out.to_path_buf(), shard, jobs, resume }
}

fn fly(spec: &SweepSpec, o: &Options) -> Result<quadlab::sweep::run::Done, SweepError> {
    run(spec, o, &AtomicBool::new(false), &|_, _| {})
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn shards_merge_to_the_unsharded_bytes_and_bad_cells_are_written_invalid() {
    let spec = spec();
    let tmp = tempfile::tempdir().unwrap();
    let whole = tmp.path().join("whole");
    let done = fly(&spec, &opts(&whole, Shard::WHOLE, 2, false)).unwrap();
    assert_eq!((done.cells, done.runs), (6, 12));
    let results = read(&whole.join("results.csv"));
    assert_eq!(results.lines().count(), 1 + 12, "{results}");
    // mass_scale = 500 breaks its range: that cell is invalid for both controllers, with the rule.
    let invalid: Vec<&str> = results.lines().filter(|l| l.contains(",invalid,")).collect();
    assert_eq!(invalid.len(), 4, "{results}");
    assert!(invalid.iter().all(|l| l.contains("uncertainty.mass_scale: must satisfy")), "{invalid:?}");
    let summary = read(&whole.join("summary.md"));
    // sweep.toml holds the whole spec: the same cells come back from it alone.
    let resolved = quadlab::sweep::resolved::read_spec_table(&read(&whole.join("sweep.toml"))).unwrap();
    let again = quadlab::sweep::from_resolved("sweep.toml", &resolved).unwrap();
    assert_eq!(quadlab::sweep::resolved::spec_hash(&again), quadlab::sweep::resolved::spec_hash(&spec));
    for i in 0..6 {
        let (a, b) = (quadlab::sweep::cell(&spec, i), quadlab::sweep::cell(&again, i));
        assert_eq!(
            (a.values, a.scenario.map_err(|e| e.to_string())),
            (b.values, b.scenario.map_err(|e| e.to_string()))
        );
    }
    assert!(summary.contains("| abftsmc | 4 | 0 | 2 | 100.0 % |"), "{summary}");
    // Three shards, flown with different job counts, merge to the same bytes.
    let parts: Vec<_> = (0..3).map(|k| tmp.path().join(format!("part{k}"))).collect();
    for (k, p) in parts.iter().enumerate() {
        fly(&spec, &opts(p, Shard { k: k as u64, n: 3 }, 1 + k % 2, false)).unwrap();
    }
    let merged = tmp.path().join("merged");
    merge(&parts, &merged).unwrap();
    assert_eq!(read(&merged.join("results.csv")), results);
    assert_eq!(read(&merged.join("summary.md")), summary);
    // A part missing, or given twice, is refused by name.
    let e = merge(&parts[..2], &tmp.path().join("m2")).unwrap_err().to_string();
    assert!(e.contains("parts missing: 2/3"), "{e}");
    let twice = [parts[0].clone(), parts[1].clone(), parts[1].clone()];
    let e = merge(&twice, &tmp.path().join("m3")).unwrap_err().to_string();
    assert!(e.contains("part 1/3 is given twice"), "{e}");
}

#[test]
fn a_stopped_sweep_resumes_to_the_uninterrupted_bytes() {
    let spec = spec();
    let tmp = tempfile::tempdir().unwrap();
    let whole = tmp.path().join("whole");
    fly(&spec, &opts(&whole, Shard::WHOLE, 1, false)).unwrap();
    let cut = tmp.path().join("cut");
    // Stop after the second cell is written, as a signal would.
    let stop = AtomicBool::new(false);
    let e = run(&spec, &opts(&cut, Shard::WHOLE, 1, false), &stop, &|done, _| {
        if done == 2 {
            stop.store(true, Ordering::Relaxed);
        }
    })
    .unwrap_err();
    // The worker may have flown the next cell already: it is written too.
    let SweepError::Interrupted { done: stopped_at, total: 6 } = e else { panic!("{e:?}") };
    assert!((2..6).contains(&stopped_at), "{stopped_at}");
    assert!(!cut.join("results.csv").exists(), "no results under the final name before the end");
    // A cell cut short (its first row only) and a torn last line are dropped on resume.
    let partial = cut.join("results.csv.partial");
    let mut text = read(&partial);
    let next_row = read(&whole.join("results.csv")).lines().nth(1 + 2 * stopped_at as usize).unwrap().to_string();
    text.push_str(&format!("{next_row}\n{stopped_at},pid,0.2,1."));
    std::fs::write(&partial, text).unwrap();
    // Without --resume the directory is refused: it holds a sweep.
    let e = fly(&spec, &opts(&cut, Shard::WHOLE, 1, false)).unwrap_err();
    assert!(matches!(&e, SweepError::Refused(m) if m.contains("--resume")), "{e:?}");
    let done = fly(&spec, &opts(&cut, Shard::WHOLE, 2, true)).unwrap();
    assert_eq!(done.flown_cells, 6 - stopped_at, "the cell cut short is flown again");
    assert_eq!(read(&cut.join("results.csv")), read(&whole.join("results.csv")));
    assert_eq!(read(&cut.join("summary.md")), read(&whole.join("summary.md")));
    // Another sweep's directory is refused even with --resume.
    let other = parse_spec("o.toml", &SPEC.replace("21.0", "20.5"), Path::new(".")).unwrap();
    let e = fly(&other, &opts(&cut, Shard::WHOLE, 1, true)).unwrap_err();
    assert!(matches!(&e, SweepError::Refused(m) if m.contains("holds another sweep")), "{e:?}");
}

#[test]
fn the_shipped_sweeps_parse_with_the_cells_the_readme_names() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/sweeps");
    let envelope = quadlab::sweep::load_spec(&dir.join("fault-envelope.toml")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((envelope.cell_count(), envelope.controllers.len()), (105, 7));
    assert_eq!(envelope.keys(), ["faults[0].effectiveness", "faults[0].start_s"]);
    let mc = quadlab::sweep::load_spec(&dir.join("monte-carlo.toml")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((mc.cell_count(), mc.controllers.len(), mc.base.faults.len()), (500, 7, 1));
    let train = quadlab::sweep::load_spec(&dir.join("mc-train.toml")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((train.cell_count(), train.controllers.len()), (500, 1));
    // Every Monte-Carlo cell is a valid scenario: the draws stay inside the rules.
    for i in 0..mc.cell_count() {
        let c = quadlab::sweep::cell(&mc, i);
        assert!(c.scenario.is_ok(), "cell {i}: {:?}", c.scenario.err());
    }
}
