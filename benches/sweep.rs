//! Sweep throughput (issue 14, item 6): cells per second, steps per second, and the ratio of the
//! sweep's steps per second to cores × the single-run step rate (target at least 0.9); and
//! the peak memory of a sweep of N and of 4N cells (flat: rows are streamed).
//!
//! `cargo bench --bench sweep` prints the figures. The sweep flies paper scenario 2 for 10 s
//! (the fault at 5 s) under every controller on a grid over the rotor-1 loss.
#![allow(clippy::unwrap_used)]

use quadlab::files::load_scenario;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::simulator::Sim;
use quadlab::sweep::parse_spec;
use quadlab::sweep::resolved::Shard;
use quadlab::sweep::run::{Options, run};
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// The bench's spec: `n` cells of 10 s runs, every controller.
fn spec_text(n: usize) -> String {
    format!(
        r#"
base = "paper-scenario-2.toml"
controllers = ["abftsmc", "abftsmc-sign", "abtsmc", "asmc", "ftsmc", "pid", "stsmc"]
duration_s = 10.0
[[axis]]
key = "faults[0].start_s"
values = [5.0]
[[axis]]
key = "faults[1].start_s"
values = [5.0]
[[axis]]
key = "faults[0].effectiveness"
linspace = {{ from = 0.4, to = 0.9, n = {n} }}
"#
    )
}

/// The peak resident memory of this process so far (kB), from /proc (Linux).
fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status.lines().find(|l| l.starts_with("VmHWM:"))?.split_whitespace().nth(1)?.parse().ok()
}

fn main() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    // The single-run rate: each controller once on the same 10 s flight, one thread.
    let mut s = load_scenario(&dir.join("paper-scenario-2.toml")).unwrap();
    s.duration_s = 10.0;
    for f in &mut s.faults {
        f.start_s = 5.0;
    }
    // Best of 3: the ratio below is then against the fastest single-thread rate seen.
    let mut single = 0.0_f64;
    for _ in 0..3 {
        let (mut steps, t0) = (0u64, Instant::now());
        for k in ControllerKind::ALL.into_iter().chain([ControllerKind::STSMC]) {
            steps += Sim::new(&s, k).unwrap().run(|_| {}).steps;
        }
        single = single.max(steps as f64 / t0.elapsed().as_secs_f64());
    }
    println!("single run, one thread, the 7 controllers in turn (best of 3): {single:.3e} steps/s");
    let tmp = tempfile::tempdir().unwrap();
    let mut first_peak = None;
    for n in [8 * cores, 32 * cores] {
        let spec = parse_spec("bench.toml", &spec_text(n), &dir).unwrap();
        let out = tmp.path().join(format!("n{n}"));
        let opts = Options { out, shard: Shard::WHOLE, jobs: cores, resume: false };
        let done = run(&spec, &opts, &AtomicBool::new(false), &|_, _| {}).unwrap();
        let rate = done.steps as f64 / done.wall_s;
        let peak = peak_rss_kb();
        first_peak = first_peak.or(peak);
        println!(
            "sweep of {n} cells x 7 controllers on {cores} threads: {:.2} s, {:.2} cells/s, {:.3e} steps/s, \
             ratio to {cores} x single {:.3}, peak RSS {} kB",
            done.wall_s,
            done.cells as f64 / done.wall_s,
            rate,
            rate / (cores as f64 * single),
            peak.map_or_else(|| "?".to_string(), |p| p.to_string())
        );
    }
    if let (Some(a), Some(b)) = (first_peak, peak_rss_kb()) {
        println!(
            "peak RSS grew by {} kB from the sweep of {} cells to the one of {} (flat: rows are streamed)",
            b.saturating_sub(a),
            8 * cores,
            32 * cores
        );
    }
}
