//! Tuning throughput (issue 15, item 5): candidates (evaluations) per second of the CMA-ES
//! search on 1 thread and on every core, for the shipped spec `scenarios/tune/abftsmc.toml`
//! (each candidate flies paper scenarios 1 and 2 for 30 s), with the simulated steps per
//! second behind it and the ratio of the parallel rate to cores × the one-thread rate.
//!
//! `cargo bench --bench tune` prints the figures. `QUADLAB_TUNE_BENCH_BUDGET` sets the
//! candidates per search (default 40).
#![allow(clippy::unwrap_used)]

use quadlab::tune::cost::train_baselines;
use quadlab::tune::load_spec;
use quadlab::tune::optimise::{Options, optimise};
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

fn main() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/tune/abftsmc.toml");
    let spec = load_spec(&path).unwrap();
    let budget: usize = std::env::var("QUADLAB_TUNE_BENCH_BUDGET").ok().and_then(|v| v.parse().ok()).unwrap_or(40);
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let (train, start_cost) = train_baselines(&spec).unwrap();
    let steps_per_candidate: f64 = spec.train.iter().map(|c| (c.scenario.duration_s / c.scenario.h_s).round()).sum();
    let never = AtomicBool::new(false);
    let mut rates = Vec::new();
    for jobs in [1, cores] {
        let opts = Options { budget, jobs, seed: 1 };
        let t0 = Instant::now();
        let o = optimise(&spec, &train, start_cost, opts, &never, &mut |_, _| {}).unwrap();
        let s = t0.elapsed().as_secs_f64();
        let rate = o.evals as f64 / s;
        println!(
            "tune abftsmc.toml: {} candidates on {jobs} thread(s) in {s:.2} s: {rate:.2} candidates/s, {:.3e} steps/s (cost {start_cost:.4} -> {:.4})",
            o.evals,
            rate * steps_per_candidate,
            o.tuned_cost
        );
        rates.push(rate);
    }
    if cores > 1 {
        println!(
            "parallel efficiency: {:.2} ({:.2} candidates/s on {cores} threads / ({cores} x {:.2}))",
            rates[1] / (cores as f64 * rates[0]),
            rates[1],
            rates[0]
        );
    }
}
