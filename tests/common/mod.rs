//! Shared helpers of the integration tests.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use quadlab::batch::Overrides;
use quadlab::files::load_scenario;
use quadlab::sim::faults::FaultSite;
use quadlab::sim::scenario::{Mode, Scenario};
use std::path::PathBuf;

/// The path of a shipped scenario file.
pub fn scenario_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios").join(name)
}

/// The file names of every scenario in `scenarios/`, sorted.
pub fn shipped_scenario_names() -> Vec<String> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let entries = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let mut names: Vec<String> = entries
        .map(|e| e.unwrap_or_else(|e| panic!("scenarios/: {e}")).file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    names.sort();
    names
}

/// A shipped scenario, loaded and validated.
pub fn scenario(name: &str) -> Scenario {
    load_scenario(&scenario_path(name)).unwrap_or_else(|e| panic!("{e}"))
}

/// Paper scenario `n` (1 or 2) in the given mode and at the given site.
pub fn paper(n: u8, mode: Mode, site: FaultSite) -> Scenario {
    let mut s = scenario(&format!("paper-scenario-{n}.toml"));
    Overrides { mode: Some(mode), site: Some(site), ..Overrides::default() }.apply(&mut s).unwrap();
    s
}

/// The four combinations of mode and site.
pub const COMBOS: [(Mode, FaultSite); 4] = [
    (Mode::Position, FaultSite::Rotor),
    (Mode::Position, FaultSite::Channel),
    (Mode::Attitude, FaultSite::Rotor),
    (Mode::Attitude, FaultSite::Channel),
];
#[cfg(feature = "gui")]
pub mod frames;
#[cfg(unix)]
pub mod outputs;
pub mod small_sweep;
#[cfg(feature = "gui")]
pub mod window;

/// Wait (at most two minutes) until the simulation thread's latest snapshot satisfies `done`.
#[track_caller]
pub fn wait_until(h: &quadlab::runtime::SimHandle, what: &str, done: impl Fn(&quadlab::runtime::Snapshot) -> bool) {
    let start = std::time::Instant::now();
    loop {
        if h.latest().is_some_and(|s| done(&s)) {
            return;
        }
        assert!(start.elapsed() < std::time::Duration::from_secs(120), "timed out waiting for {what}");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
}
