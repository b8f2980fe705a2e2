//! A session re-flown for a recording: the vehicle and its ghosts ([`Fleet`]) with the log's
//! edits at their steps ([`EditCursor`], as `runtime::replay` applies them), and everything the
//! window would show of it at a frame time: the live view (every vehicle's plots and 3D view),
//! the edits applied so far and where the run stands.

use crate::runtime::LoggedEdit;
use crate::runtime::{GhostState, Speed};
use crate::sim::control::ControllerKind;
use crate::sim::fleet::{EditCursor, Fleet, Seat};
use crate::sim::ghost::GhostSpec;
use crate::sim::scenario::{Scenario, Violation};
use crate::sim::simulator::{Edit, Status};
use crate::sim::telemetry::Sample;
use crate::view::{LiveView, RunState};

/// A session being re-flown frame by frame.
pub struct Flight {
    /// The vehicle and the ghosts flying beside it (issue 6), in lockstep.
    fleet: Fleet,
    edits: EditCursor<'static>,
    end_step: Option<u64>,
    scenario: Scenario,
    last: Option<Sample>,
    /// What the window would show of every vehicle (the primary one and the ghosts).
    pub view: LiveView,
}

impl Flight {
    /// `scenario` under `controller` with `edits` (in step order), stopping at `end_step` when
    /// given (where a saved live session stopped), with `ghosts` flying beside it (they take
    /// the log's scenario-level edits, not its controller and gain edits).
    pub fn new(
        scenario: &Scenario,
        controller: ControllerKind,
        edits: &[LoggedEdit],
        end_step: Option<u64>,
        ghosts: &[GhostSpec],
    ) -> Result<Flight, Violation> {
        let mut edits = edits.to_vec();
        // Stable: edits of one step keep their order.
        edits.sort_by_key(|e| e.step);
        let mut flight = Flight {
            fleet: Fleet::new(scenario, controller, ghosts)?,
            edits: EditCursor::new(edits),
            end_step,
            scenario: scenario.clone(),
            last: None,
            view: LiveView::new(scenario, controller),
        };
        let states = flight.ghost_states();
        flight.view.sync_ghosts(scenario, &states);
        Ok(flight)
    }

    fn ghost_states(&self) -> Vec<GhostState> {
        GhostState::all(self.fleet.ghosts())
    }

    /// The scenario flown.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// Step until the last sample at or before `t_s` has been taken (samples are at `k h`);
    /// returns the wall-clock-free count of steps taken.
    pub fn advance_to(&mut self, t_s: f64) -> u64 {
        let h = self.scenario.h_s;
        let last_k = (t_s / h + 1e-9).floor() as u64;
        // A session that ran to its end stops by itself; only an earlier end step (a log saved
        // mid-flight) cuts it, before the step it names.
        let end = self.end_step.filter(|&e| e < self.scenario.steps());
        let mut n = 0;
        while self.fleet.clock_k() <= last_k {
            let k = self.fleet.clock_k();
            if end.is_some_and(|end| k >= end) {
                break;
            }
            // Cloned: following an edit changes the views beside the fleet.
            for e in self.edits.due(k).to_vec() {
                self.apply(&e.edit);
            }
            let (view, last) = (&mut self.view, &mut self.last);
            let stepped = self.fleet.step(|seat, s| match seat {
                Seat::Primary => {
                    view.observe(s);
                    *last = Some(*s);
                }
                Seat::Ghost { id, .. } => view.observe_ghost(id, s),
            });
            if !stepped {
                break;
            }
            n += 1;
        }
        n
    }

    /// The time of the run's clock (s): the last step taken by any vehicle.
    pub fn time_s(&self) -> f64 {
        self.fleet.clock_k().saturating_sub(1) as f64 * self.scenario.h_s
    }

    fn apply(&mut self, edit: &Edit) {
        self.fleet.apply(edit);
        self.view.follow(edit);
    }

    /// Where the run stands now, for a recording played at `speed`: the panels show it.
    pub fn run_state(&self, speed: f64) -> RunState {
        RunState {
            sample: self.last,
            time_s: self.time_s(),
            report: self.fleet.report(),
            status: self.fleet.status(),
            paused: !self.fleet.any_running(),
            speed: Speed::Factor(speed),
            real_time_factor: speed,
            dropped_batches: 0,
            ghosts: self.ghost_states(),
        }
    }

    /// The log's edits applied so far, in the order they were applied (the panels' drafts
    /// follow them).
    pub fn applied(&self) -> &[LoggedEdit] {
        &self.edits.log()[..self.edits.handed_out()]
    }

    /// The latest sample, if a step was taken.
    pub fn last(&self) -> Option<&Sample> {
        self.last.as_ref()
    }

    /// Where the run stands.
    pub fn status(&self) -> Status {
        self.fleet.status()
    }

    /// Bring the ghosts' labels, t̄ and status in the views up to date (once per frame).
    pub fn sync_ghosts(&mut self) {
        let states = self.ghost_states();
        self.view.sync_ghosts(&self.scenario, &states);
    }
}
