//! What the UI (or a script) asks of the simulation thread.

use crate::sim::simulator::Edit;

/// How fast simulated time runs against the wall clock.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Speed {
    /// Simulated seconds per wall-clock second, 0.1 to 100.
    Factor(f64),
    /// As fast as the machine steps.
    Max,
}

impl Speed {
    /// Slowest and fastest factors offered.
    pub const RANGE: (f64, f64) = (0.1, 100.0);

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
    /// Change the simulation itself, between two steps; logged.
    Edit(Edit),
    /// End the thread.
    Quit,
}

/// An edit as the log keeps it: applied before step `step`, at simulation time `t_s`.
#[derive(Clone, Debug, PartialEq)]
pub struct LoggedEdit {
    /// The index k of the first step that ran with the edit.
    pub step: u64,
    /// `t_k = k h` (s).
    pub t_s: f64,
    /// The edit.
    pub edit: Edit,
}
