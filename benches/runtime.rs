//! The simulation thread's responsiveness: the delay from sending a gain edit to the step that
//! uses it (target, issue 4: within one 60 Hz frame, 16.7 ms), while flying paper scenario 1 in
//! real time at h = 1e-4 (10 kHz).
//!
//! `cargo bench --bench runtime` prints the median and largest delay of 200 edits, then what
//! ghosts cost (issue 6): paper scenario 1 flown flat out with 0, 1 and 5 ghosts (must stay
//! well above real time: six vehicles at 10 kHz), and the stall of a ghost joining at 48 s.
#![allow(clippy::unwrap_used)]

use quadlab::files::load_scenario;
use quadlab::runtime::{Command, Speed, spawn};
use quadlab::sim::channels::Channel;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::ghost::{Ghost, GhostSpec};
use quadlab::sim::simulator::Edit;
use quadlab::sim::simulator::Status;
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
        assert!(h.send(Command::Edit(Edit::Gains(gains.into()))));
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
    ghosts(&s);
}

/// The whole run at full speed with `n` ghosts, and a ghost catching up 48 s of flight.
fn ghosts(s: &quadlab::sim::scenario::Scenario) {
    let kinds = [
        ControllerKind::AbftsmcSign,
        ControllerKind::Asmc,
        ControllerKind::Ftsmc,
        ControllerKind::Abtsmc,
        ControllerKind::Pid,
    ];
    for n in [0, 1, 5] {
        let h = spawn(s, ControllerKind::Abftsmc, Speed::Max, true).unwrap();
        for k in &kinds[..n] {
            assert!(h.send(Command::AddGhost(Box::new(GhostSpec::of(*k)))));
        }
        let start = Instant::now();
        assert!(h.send(Command::Resume));
        loop {
            // Drain the telemetry as the window does, so that the queue never holds the run back.
            while h.telemetry.try_recv().is_ok() {}
            if h.latest().is_some_and(|snap| snap.status != Status::Running && snap.ghosts.len() == n) {
                break;
            }
            std::thread::sleep(Duration::from_millis(2));
        }
        let wall = start.elapsed().as_secs_f64();
        h.quit();
        println!(
            "{} vehicle(s) flat out: {:.0} s of flight in {wall:.2} s ({:.0}x real time at h = {} s)",
            n + 1,
            s.duration_s,
            s.duration_s / wall,
            s.h_s
        );
    }
    let at = (48.0 / s.h_s).round() as u64;
    let start = Instant::now();
    let g = Ghost::joining(0, s, GhostSpec::of(ControllerKind::AbftsmcSign), &[], at).unwrap();
    println!(
        "a ghost joining at 48 s: caught up in {:.0} ms (the simulation thread's stall)",
        start.elapsed().as_secs_f64() * 1e3
    );
    assert_eq!(g.sim().step_index(), at);
}
