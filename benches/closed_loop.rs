//! Closed-loop throughput: RK4 steps per second for each controller at h = 1e-4 on the paper
//! scenarios (one core), and the wall time of `compare` of all six (all cores); `stsmc`'s row
//! shows the cost of a registered law's dynamic dispatch.
//!
//! `cargo bench --bench closed_loop` prints the figures; targets (issue 2): at least 3 million
//! ABFTSMC steps per second (600,000 steps in under 0.2 s) and `compare` under 1 s.
#![allow(clippy::unwrap_used)]

use quadlab::batch::compare;
use quadlab::files::load_scenario;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::simulator::Sim;
use std::path::PathBuf;
use std::time::Instant;

fn reps() -> usize {
    std::env::var("QUADLAB_BENCH_REPS").ok().and_then(|v| v.parse().ok()).unwrap_or(5)
}

fn main() {
    // `cargo bench` passes `--bench`; a filter argument, if any, is ignored.
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let n = reps();
    println!("closed-loop throughput, best of {n} runs, one thread per run");
    for file in ["paper-scenario-1.toml", "paper-scenario-2.toml"] {
        let s = load_scenario(&dir.join(file)).unwrap_or_else(|e| panic!("{e}"));
        println!("\n{file} ({} mode, {} site, h = {} s, T = {} s)", s.mode.name(), s.site.name(), s.h_s, s.duration_s);
        println!("{:<13} {:>10} {:>12} {:>13}  note", "controller", "ns/step", "Msteps/s", "60 s run (s)");
        // The six built-ins (static dispatch), then stsmc through the law API (a boxed law).
        for k in ControllerKind::ALL.into_iter().chain([ControllerKind::STSMC]) {
            let mut best = f64::INFINITY;
            let mut lost = None;
            for _ in 0..n {
                let t0 = Instant::now();
                let r = Sim::new(&s, k).unwrap().run(|_| {});
                best = best.min(t0.elapsed().as_secs_f64() / r.steps as f64);
                lost = r.lost_control;
            }
            let note = lost.map_or(String::new(), |l| format!("lost control at {:.2} s (fewer steps)", l.t_fail_s));
            println!(
                "{:<13} {:>10.1} {:>12.2} {:>13.3}  {note}",
                k.name(),
                best * 1e9,
                1e-6 / best,
                best * s.steps() as f64
            );
        }
        let mut best = f64::INFINITY;
        for _ in 0..n {
            let t0 = Instant::now();
            let runs = compare(&s, &ControllerKind::ALL).unwrap();
            best = best.min(t0.elapsed().as_secs_f64());
            assert_eq!(runs.len(), 6);
        }
        println!("compare, all six controllers, {} threads: {best:.3} s", rayon::current_num_threads());
    }
}
