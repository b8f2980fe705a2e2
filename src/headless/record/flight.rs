//! A session re-flown for a recording: the vehicle and its ghosts ([`Fleet`]) with the log's
//! edits at their steps ([`EditCursor`], as `runtime::replay` applies them), and everything the window would show of it at a frame time:
//! the scene tracker, the plot history, the panels' drafts and a snapshot.

use crate::bridge::{BridgeOptions, SceneTracker};
use crate::ghost_view::GhostTraces;
use crate::runtime::LoggedEdit;
use crate::runtime::{GhostState, Snapshot, Speed};
use crate::sim::control::ControllerKind;
use crate::sim::fleet::{EditCursor, Fleet, Seat};
use crate::sim::ghost::GhostSpec;
use crate::sim::reference::Reference;
use crate::sim::scenario::{Scenario, Violation};
use crate::sim::simulator::{Edit, Status};
use crate::sim::telemetry::Sample;
use crate::ui::UiState;
use crate::ui::plots::PlotHistory;

/// A session being re-flown frame by frame.
pub struct Flight {
    /// The vehicle and the ghosts flying beside it (issue 6), in lockstep.
    fleet: Fleet,
    edits: EditCursor<'static>,
    end_step: Option<u64>,
    scenario: Scenario,
    reference: Reference,
    last: Option<Sample>,
    /// The 3D view's state.
    pub tracker: SceneTracker,
    /// The plots' history (full rate in, min/max buckets kept).
    pub history: PlotHistory,
    /// The panels' drafts, following the log's edits.
    pub ui: UiState,
    /// The latest samples at the full rate (the spectrum).
    pub full_rate: crate::ui::spectrum::FullRate,
    /// What the views keep of each ghost.
    pub ghost_traces: GhostTraces,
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
            reference: scenario.reference.clone(),
            last: None,
            tracker: SceneTracker::new(scenario, controller.name(), BridgeOptions::default()),
            history: PlotHistory::default(),
            ui: UiState::for_scenario(scenario),
            full_rate: Default::default(),
            ghost_traces: GhostTraces::new(scenario),
        };
        let states = flight.ghost_states();
        flight.ghost_traces.sync(scenario, &states);
        Ok(flight)
    }

    fn ghost_states(&self) -> Vec<GhostState> {
        self.fleet.ghosts().iter().map(|g| GhostState::of(g, &self.scenario.gains)).collect()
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
            let (history, full_rate, tracker, last, traces) =
                (&mut self.history, &mut self.full_rate, &mut self.tracker, &mut self.last, &mut self.ghost_traces);
            let h = self.scenario.h_s;
            let stepped = self.fleet.step(|seat, s| match seat {
                Seat::Primary => {
                    history.push(s);
                    full_rate.push(s, h);
                    tracker.observe(s);
                    *last = Some(*s);
                }
                Seat::Ghost { id, .. } => traces.observe(id, s),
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
        self.ui.follow(edit);
        if let Edit::Reference(r) = edit {
            self.reference = r.clone();
            if *r == self.scenario.reference {
                self.ui.flight.reference = crate::ui::flight::ReferenceChoice::Scenario;
            }
        }
        if let Edit::Mode(_) | Edit::Site(_) | Edit::Reference(_) = edit {
            let f = &self.ui.flight;
            self.tracker.set_flight(f.mode, f.site, &self.reference, self.scenario.duration_s);
            self.ghost_traces.set_flight(f.mode, f.site, &self.reference, self.scenario.duration_s);
        }
        if let Edit::Controller(k) = edit {
            self.tracker.set_controller(&self.scenario.name, k.name());
        }
    }

    /// What the window's panels would be handed now, for a recording played at `speed`.
    pub fn snapshot(&self, speed: f64) -> Snapshot {
        let status = self.fleet.status();
        Snapshot {
            run: 0,
            sample: self.last,
            time_s: self.time_s(),
            report: self.fleet.report(),
            status,
            paused: !self.fleet.any_running(),
            speed: Speed::Factor(speed),
            real_time_factor: speed,
            log_len: self.edits.handed_out(),
            dropped_batches: 0,
            ghosts: self.ghost_states(),
        }
    }

    /// The scenario, the plot history, the full-rate samples, the ghosts' traces and the
    /// panels' drafts at once (the UI pass reads the first four and edits the last).
    pub fn view_parts(
        &mut self,
    ) -> (&Scenario, &PlotHistory, &crate::ui::spectrum::FullRate, &GhostTraces, &mut UiState) {
        (&self.scenario, &self.history, &self.full_rate, &self.ghost_traces, &mut self.ui)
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
        self.ghost_traces.sync(&self.scenario, &states);
    }
}
