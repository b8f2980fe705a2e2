//! What the window says on standard error when `--frames` ends: the frame rate, the flight, and
//! every vehicle that lost control (as `simulate` does: its indices stop at t_fail).

use crate::runtime::Snapshot;
use crate::sim::scenario::{Mode, Scenario};

/// The summary's lines: `frames` drawn in `wall` s on `adapter`, flying `scenario` in `mode`,
/// as `snapshot` has it.
pub(super) fn lines(
    frames: u64,
    wall: f64,
    adapter: &str,
    scenario: &Scenario,
    snapshot: &Snapshot,
    mode: Mode,
) -> Vec<String> {
    let ghosts = if snapshot.ghosts.is_empty() {
        String::new()
    } else {
        let names: Vec<&str> = snapshot.ghosts.iter().map(|g| g.label.as_str()).collect();
        format!("; ghosts: {}", names.join(", "))
    };
    let mut out = vec![format!(
        "{} frames in {wall:.1} s ({:.1} frames/s) on {}; {} under {} in {} mode, simulated t = {:.3} s; {} telemetry batches dropped{}",
        frames,
        frames as f64 / wall.max(1e-9),
        adapter,
        scenario.name,
        snapshot.report.controller,
        mode.name(),
        snapshot.sample.map_or(0.0, |s| s.t_s),
        snapshot.dropped_batches,
        ghosts
    )];
    let primary = (snapshot.report.controller.to_string(), snapshot.report.lost_control);
    let others = snapshot.ghosts.iter().map(|g| (g.label.clone(), g.report.lost_control));
    for (name, l) in std::iter::once(primary).chain(others) {
        if let Some(l) = l {
            out.push(format!("{name}: lost control at t = {:.4} s: {}", l.t_fail_s, l.reason));
        }
    }
    out
}
