//! Where the run stands, as the panels show it: the clock, the status, the pace, the report
//! and the ghosts. The window takes it from each of the simulation thread's snapshots, the
//! recorder from the session it re-flies (a recording has a pace but no thread: nothing is
//! dropped, and it runs at the speed asked for).

use crate::runtime::{GhostState, Snapshot, Speed};
use crate::sim::simulator::{RunReport, Status};
use crate::sim::telemetry::Sample;

/// What the panels show of the run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunState {
    /// The latest sample of the primary vehicle (`None` before the first step).
    pub sample: Option<Sample>,
    /// The run's clock `k h` (s): the primary vehicle's time, or past it while ghosts fly on
    /// after it ended.
    pub time_s: f64,
    /// The primary vehicle's report so far.
    pub report: RunReport,
    /// Where the primary vehicle's run stands.
    pub status: Status,
    /// Paused, or every vehicle's run has ended.
    pub paused: bool,
    /// The pace asked for.
    pub speed: Speed,
    /// Simulated seconds per wall second (a recording: its speed).
    pub real_time_factor: f64,
    /// Telemetry batches dropped because the view did not drain them.
    pub dropped_batches: u64,
    /// The ghosts flying beside the primary vehicle, in the order they were added.
    pub ghosts: Vec<GhostState>,
}

impl RunState {
    /// What the panels show of the simulation thread's snapshot `s`.
    pub fn of(s: &Snapshot) -> RunState {
        RunState {
            sample: s.sample,
            time_s: s.time_s,
            report: s.report,
            status: s.status,
            paused: s.paused,
            speed: s.speed,
            real_time_factor: s.real_time_factor,
            dropped_batches: s.dropped_batches,
            ghosts: s.ghosts.clone(),
        }
    }
}
