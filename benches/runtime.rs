//! The simulation thread's responsiveness: the delay from sending a gain edit to the step that
//! uses it (target, issue 4: within one 60 Hz frame, 16.7 ms), while flying paper scenario 1 in
//! real time at h = 1e-4 (10 kHz).
//!
//! `cargo bench --bench runtime` prints the median and largest delay of 200 edits.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use quadlab::batch::load_scenario;
use quadlab::runtime::{Command, Speed, spawn};
use quadlab::sim::channels::Channel;
use quadlab::sim::simulator::Edit;
use std::path::PathBuf;
use std::time::{Duration, Instant};

fn main() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper-scenario-1.toml");
    let s = load_scenario(&path).unwrap_or_else(|e| panic!("{e}"));
    let h = spawn(&s, s.controller, Speed::Factor(1.0), false).unwrap();
    std::thread::sleep(Duration::from_millis(300));
    let mut delays = Vec::new();
    let mut gains = s.gains;
    for k in 0..200 {
        gains.barrier.get_mut(Channel::Phi).epsilon = 0.05 + 1e-4 * (k % 2) as f64;
        let sent = Instant::now();
        assert!(h.send(Command::Edit(Edit::Gains(Box::new(gains)))));
        loop {
            if h.latest().is_some_and(|snap| snap.log_len > k) {
                break;
            }
            std::thread::sleep(Duration::from_micros(100));
        }
        delays.push(sent.elapsed().as_secs_f64() * 1e3);
        std::thread::sleep(Duration::from_millis(7));
    }
    let snap = h.latest().unwrap();
    h.quit();
    delays.sort_by(f64::total_cmp);
    println!(
        "gain edit to the step that uses it, 200 edits at 10 kHz real time: median {:.2} ms, 95th percentile {:.2} ms, largest {:.2} ms (real-time factor {:.2})",
        delays[100], delays[190], delays[199], snap.real_time_factor
    );
}
