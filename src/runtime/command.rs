//! What the UI (or a script) asks of the simulation thread.

use crate::sim::simulator::Edit;

// Plain data about a `Sim`: it lives beside it (a session file stores it) and is re-exported here.
pub use crate::sim::simulator::LoggedEdit;

/// How fast simulated time runs against the wall clock.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Speed {
    /// Simulated seconds per wall-clock second, 0.01 (slow motion: a chattering input seen
    /// switch by switch) to 100.
    Factor(f64),
    /// As fast as the machine steps.
    Max,
}

impl Speed {
    /// Slowest and fastest factors offered.
    pub const RANGE: (f64, f64) = (0.01, 100.0);

    /// The factor clamped to [`Speed::RANGE`]; non-finite factors become 1.
    pub fn clamped(self) -> Speed {
        match self {
            Speed::Factor(f) if f.is_finite() => Speed::Factor(f.clamp(Self::RANGE.0, Self::RANGE.1)),
            Speed::Factor(_) => Speed::Factor(1.0),
            Speed::Max => Speed::Max,
        }
    }
}

/// One command to the simulation thread.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Stop stepping (the state is kept).
    Pause,
    /// Step again, paced.
    Resume,
    /// One step, then stay paused.
    Step,
    /// Back to t = 0 with the scenario as loaded (the log starts again).
    Reset,
    /// Fly another scenario from t = 0, under its own controller (the log starts again).
    Load(Box<crate::sim::scenario::Scenario>),
    /// Change the pace.
    SetSpeed(Speed),
    /// Change the simulation itself, between two steps; logged. Scenario-level edits reach the
    /// ghosts too, controller and gain edits the primary vehicle only (`Edit::is_shared`).
    Edit(Edit),
    /// Fly another vehicle beside the primary one (issue 6). Added mid-run, it is first flown
    /// from t = 0 to the current step with the logged scenario-level edits, so it is where a
    /// ghost flying from the start would be. Refused beyond `MAX_VEHICLES`.
    AddGhost(Box<crate::sim::ghost::GhostSpec>),
    /// Stop flying the ghost with this id.
    RemoveGhost(u32),
    /// Step no further than step k of the run (`t_k = k h`): the simulation waits there, paced
    /// or at speed max, until the hold moves or is released. It outlives a reset or load, so a
    /// script's next action holds the new run too. A script holds at each action's time so that
    /// its screenshots show exactly that time (issue 16, item 5).
    HoldAt(u64),
    /// Drop the hold: step on as the pace says.
    Release,
    /// Jump to step k (issue 17, item 2): fly the run again from t = 0 at speed max, its
    /// logged edits before step k at their steps (as a replay does; the ghosts too), then
    /// pause there at the pace it had. Edits logged at or after step k are forgotten.
    Seek(u64),
    /// End the thread.
    Quit,
}
