//! What the simulation thread hands the UI: the latest [`Snapshot`] (latest wins) and the
//! telemetry [`Batch`]es of every vehicle.

use crate::sim::ghost::{Ghost, GhostSpec};
use crate::sim::simulator::{RunReport, Status};
use crate::sim::telemetry::Sample;

use super::command::Speed;

/// Consecutive samples of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct Batch {
    /// The run they belong to (see [`Snapshot::run`]).
    pub run: u64,
    /// The samples, in step order.
    pub samples: Vec<Sample>,
    /// The ghosts' samples of the same steps (a ghost that lost control has fewer).
    pub ghosts: Vec<GhostBatch>,
}

/// One ghost's samples in a [`Batch`].
#[derive(Clone, Debug, PartialEq)]
pub struct GhostBatch {
    /// The ghost ([`GhostState::id`]).
    pub id: u32,
    /// Its samples, in step order.
    pub samples: Vec<Sample>,
}

/// What the UI sees of one ghost.
#[derive(Clone, Debug, PartialEq)]
pub struct GhostState {
    /// Its number, unique within the session.
    pub id: u32,
    /// What it flies.
    pub spec: GhostSpec,
    /// Its name in legends, the ghost list and summaries (see [`GhostSpec::label`]).
    pub label: String,
    /// Its latest sample.
    pub sample: Option<Sample>,
    /// Its report so far.
    pub report: RunReport,
    /// Where its run stands.
    pub status: Status,
    /// Its colour: index into the vehicles' colours (1..6; 0 is the primary vehicle's), kept
    /// while other ghosts come and go.
    pub colour: usize,
}

impl GhostState {
    /// What `ghost` looks like now, named `gain_set` when it flies a gain set of its own.
    fn with_name(ghost: &Ghost, gain_set: Option<&str>) -> GhostState {
        GhostState {
            id: ghost.id,
            colour: ghost.colour,
            spec: ghost.spec,
            label: ghost.spec.label(gain_set),
            sample: ghost.last().copied(),
            report: ghost.report(),
            status: ghost.status(),
        }
    }

    /// What `ghost` looks like now, alone beside the vehicle.
    pub fn of(ghost: &Ghost) -> GhostState {
        let name = crate::sim::ghost::gain_set_names(&[ghost.spec]).into_iter().flatten().next();
        GhostState::with_name(ghost, name.as_deref())
    }

    /// What each of `ghosts` looks like now, in order, each own gain set named by
    /// [`gain_set_names`](crate::sim::ghost::gain_set_names) over the whole list.
    pub fn all(ghosts: &[Ghost]) -> Vec<GhostState> {
        let specs: Vec<_> = ghosts.iter().map(|g| g.spec).collect();
        let names = crate::sim::ghost::gain_set_names(&specs);
        ghosts.iter().zip(names).map(|(g, n)| GhostState::with_name(g, n.as_deref())).collect()
    }
}

/// What the UI sees of the simulation, replaced wholesale at every publication.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    /// Which run this is: 0 at start, one more at every reset or load. Batches of an earlier
    /// run may still be queued after a reset; the UI tells them apart by this number.
    pub run: u64,
    /// The latest sample of the primary vehicle (`None` before the first step).
    pub sample: Option<Sample>,
    /// The run's clock `k h` (s): the primary vehicle's time, or past it while ghosts fly on
    /// after it ended.
    pub time_s: f64,
    /// The report so far.
    pub report: RunReport,
    /// Where the run stands.
    pub status: Status,
    /// Paused by a command, or every vehicle's run has ended.
    pub paused: bool,
    /// The pace asked for.
    pub speed: Speed,
    /// Simulated seconds per wall second over the last publication interval.
    pub real_time_factor: f64,
    /// How many edits the log holds ([`SimHandle::log`](super::SimHandle::log) returns them). Only the count travels
    /// with every snapshot: a long tuning session logs thousands of edits, and the snapshot is
    /// published hundreds of times a second.
    pub log_len: usize,
    /// Telemetry batches dropped because the UI did not drain them.
    pub dropped_batches: u64,
    /// The ghosts flying beside the primary vehicle, in the order they were added.
    pub ghosts: Vec<GhostState>,
}
