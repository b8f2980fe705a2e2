//! The live view of a run (issue 12, item 2): the primary vehicle's trace and the ghosts',
//! fed sample by sample, following the run's edits and restarts. The window feeds it from the
//! simulation thread's telemetry, the recorder from a re-flown session; both hand its traces
//! to the same panels.

use crate::runtime::GhostState;
use crate::sim::control::ControllerKind;
use crate::sim::faults::FaultSite;
use crate::sim::reference::Reference;
use crate::sim::scenario::{Mode, Scenario};
use crate::sim::simulator::Edit;
use crate::sim::telemetry::Sample;

use super::trace::{GhostTraces, Trace};

/// What the views keep of a run: every vehicle's trace and the flight they follow.
#[derive(Clone, Debug)]
pub struct LiveView {
    /// The primary vehicle.
    primary: Trace,
    /// The ghosts flying beside it.
    ghosts: GhostTraces,
    /// The primary vehicle's traces as they were when frozen (issue 17, item 2): a fixed grey
    /// overlay in the plots, kept through edits and resets until unfrozen.
    frozen: Option<Trace>,
    h_s: f64,
    duration_s: f64,
    scenario_name: String,
    /// The mode, fault site and reference flown now (the scenario's, or a live choice).
    mode: Mode,
    site: FaultSite,
    reference: Reference,
}

impl LiveView {
    /// An empty view of `scenario` flown under `controller`.
    pub fn new(scenario: &Scenario, controller: ControllerKind) -> LiveView {
        LiveView {
            primary: primary_trace(scenario, controller),
            ghosts: GhostTraces::new(scenario),
            frozen: None,
            h_s: scenario.h_s,
            duration_s: scenario.duration_s,
            scenario_name: scenario.name.clone(),
            mode: scenario.mode,
            site: scenario.site,
            reference: scenario.reference.clone(),
        }
    }

    /// Take in one sample of the primary vehicle.
    pub fn observe(&mut self, s: &Sample) {
        self.primary.observe(s, self.h_s);
        if let Some(f) = &mut self.frozen {
            f.history.align_end(Some(s.t_s));
        }
    }

    /// Freeze the primary vehicle's traces as they are now (replacing an earlier freeze).
    pub fn freeze(&mut self) {
        let mut f = self.primary.clone();
        let t = f.history.window(Some(0.0)).next().map_or(0.0, |b| b.t_s);
        f.label = format!("{} frozen at {t:.1} s", f.label);
        f.history.align_end(Some(t));
        self.frozen = Some(f);
    }

    /// Drop the frozen traces.
    pub fn unfreeze(&mut self) {
        self.frozen = None;
    }

    /// The frozen traces, if any.
    pub fn frozen(&self) -> Option<&Trace> {
        self.frozen.as_ref()
    }

    /// Take in one sample of ghost `id`.
    pub fn observe_ghost(&mut self, id: u32, s: &Sample) {
        self.ghosts.observe(id, s);
    }

    /// Follow the ghosts a snapshot lists (see [`GhostTraces::sync`]).
    pub fn sync_ghosts(&mut self, scenario: &Scenario, ghosts: &[GhostState]) {
        self.ghosts.sync(scenario, ghosts);
    }

    /// Follow an edit applied to the run: a change of mode, fault site or reference reaches
    /// every vehicle's 3D view, a change of controller the primary vehicle's.
    pub fn follow(&mut self, edit: &Edit) {
        self.follow_marked(edit, None);
    }

    /// [`LiveView::follow`] of an edit logged at `t_s` (a jump replays it): its mark at its time.
    pub fn follow_at(&mut self, edit: &Edit, t_s: f64) {
        self.follow_marked(edit, Some(t_s));
    }

    fn follow_marked(&mut self, edit: &Edit, at_s: Option<f64>) {
        let mark = |h: &mut crate::view::history::PlotHistory, what: String| match at_s {
            Some(t) => h.mark_edit_at(t, what),
            None => h.mark_edit(what),
        };
        match edit {
            Edit::Mode(m) => self.mode = *m,
            Edit::Site(s) => self.site = *s,
            Edit::Reference(r) => self.reference = r.clone(),
            Edit::Controller(k) => {
                self.primary.tracker.set_controller(&self.scenario_name, k.name());
                mark(&mut self.primary.history, format!("controller {}", k.name()));
                return;
            }
            Edit::Gains(_) => {
                mark(&mut self.primary.history, "gains edited".into());
                return;
            }
            _ => return,
        }
        self.primary.tracker.set_flight(self.mode, self.site, &self.reference, self.duration_s);
        self.ghosts.set_flight(self.mode, self.site, &self.reference, self.duration_s);
    }

    /// A new run of `scenario` under `controller` began (a reset or a load): every trace
    /// starts empty, the flight is the scenario's again.
    pub fn restart(&mut self, scenario: &Scenario, controller: ControllerKind) {
        self.h_s = scenario.h_s;
        self.duration_s = scenario.duration_s;
        scenario.name.clone_into(&mut self.scenario_name);
        self.mode = scenario.mode;
        self.site = scenario.site;
        self.reference = scenario.reference.clone();
        self.primary = primary_trace(scenario, controller);
        self.ghosts.restart(scenario);
        // Kept across the reset, to compare the new run with it from its start.
        if let Some(f) = &mut self.frozen {
            f.history.align_end(Some(0.0));
        }
    }

    /// The primary vehicle's controller is `kind` (as the latest snapshot reports it): its
    /// label and its 3D view's caption follow.
    pub fn set_primary(&mut self, kind: ControllerKind) {
        if self.primary.kind != kind {
            self.primary.kind = kind;
            self.primary.label = kind.name().to_uppercase();
        }
        self.primary.tracker.set_controller(&self.scenario_name, kind.name());
    }

    /// The primary vehicle's trace.
    pub fn primary(&self) -> &Trace {
        &self.primary
    }

    /// The ghosts' traces.
    pub fn ghosts(&self) -> &GhostTraces {
        &self.ghosts
    }

    /// The vehicles for the plots: the primary one first, then every ghost.
    pub fn traces(&self) -> impl Iterator<Item = &Trace> {
        std::iter::once(&self.primary).chain(self.ghosts.traces())
    }

    /// The reference flown now.
    pub fn reference(&self) -> &Reference {
        &self.reference
    }
}

/// The primary vehicle's empty trace: colour 0, the scenario's gains (the panels put their
/// drafts in), no t̄ (the panels take it from the snapshot).
fn primary_trace(scenario: &Scenario, controller: ControllerKind) -> Trace {
    Trace::new(scenario, controller.name().to_uppercase(), controller, 0, scenario.gains)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::ghost::{Ghost, GhostSpec};
    use crate::sim::scenario::builtin_default;
    use crate::sim::simulator::Sim;

    /// A view of the default scenario under ABFTSMC with one PID ghost, fed `steps` steps.
    fn flown(steps: usize) -> (Scenario, LiveView) {
        let s = builtin_default().unwrap_or_else(|e| panic!("{e}"));
        let mut sim = Sim::new(&s, ControllerKind::Abftsmc).unwrap_or_else(|e| panic!("{e}"));
        let mut ghost = Ghost::new(0, &s, GhostSpec::of(ControllerKind::Pid)).unwrap_or_else(|e| panic!("{e}"));
        let mut view = LiveView::new(&s, ControllerKind::Abftsmc);
        view.sync_ghosts(&s, &[GhostState::of(&ghost)]);
        for _ in 0..steps {
            if let Some(x) = sim.step() {
                view.observe(&x);
            }
            if let Some(x) = ghost.step() {
                view.observe_ghost(0, &x);
            }
        }
        (s, view)
    }

    #[test]
    fn the_plots_list_the_primary_vehicle_first_then_the_ghosts() {
        let (_, view) = flown(100);
        let labels: Vec<&str> = view.traces().map(|t| t.label.as_str()).collect();
        assert_eq!(labels[0], "ABFTSMC");
        assert_eq!(labels.len(), 2);
        assert!(view.traces().all(|t| !t.history.is_empty() && t.full_rate.len() == 100));
        assert_eq!((view.primary().colour, view.ghosts().ghosts()[0].trace.kind), (0, ControllerKind::Pid));
    }

    #[test]
    fn an_edit_of_the_flight_is_followed_and_a_restart_empties_every_trace() {
        let (s, mut view) = flown(100);
        let hover = Reference::Hover { position_m: [1.0, 0.0, 2.0], yaw_rad: 0.0 };
        view.follow(&Edit::Mode(Mode::Attitude));
        view.follow(&Edit::Reference(hover.clone()));
        assert_eq!((view.mode, view.reference()), (Mode::Attitude, &hover));
        view.follow(&Edit::Controller(ControllerKind::Asmc));
        view.set_primary(ControllerKind::Asmc);
        assert_eq!(view.primary().label, "ASMC");
        view.restart(&s, ControllerKind::Abftsmc);
        assert_eq!((view.mode, view.reference()), (s.mode, &s.reference));
        assert!(view.traces().all(|t| t.history.is_empty() && t.full_rate.is_empty()));
        // The ghost stays, to fly again from t = 0.
        assert_eq!(view.traces().count(), 2);
    }

    #[test]
    fn frozen_traces_stay_as_they_were_through_edits_and_a_reset_and_follow_the_live_clock() {
        let (s, mut view) = flown(2000);
        view.freeze();
        let frozen_len = view.frozen().map(|f| f.history.len());
        assert!(
            view.frozen().is_some_and(|f| f.label.contains("frozen at 0.2 s")),
            "{:?}",
            view.frozen().map(|f| &f.label)
        );
        // Later flight and edits change the live trace, never the frozen one.
        let mut sim = Sim::new(&s, ControllerKind::AbftsmcSign).unwrap_or_else(|e| panic!("{e}"));
        view.follow(&Edit::Controller(ControllerKind::AbftsmcSign));
        for _ in 0..3000 {
            if let Some(x) = sim.step() {
                view.observe(&x);
            }
        }
        assert_eq!(view.frozen().map(|f| f.history.len()), frozen_len);
        assert!(view.frozen().is_some_and(|f| f.history.edit_marks(None).is_empty()), "the switch was marked on it");
        // Its windows end at the live clock: the same span as the live trace's.
        let live_end = view.primary().history.window(Some(0.0)).next().map(|b| b.t_s);
        let frozen_window: Vec<f64> =
            view.frozen().map(|f| f.history.window(Some(0.25)).map(|b| b.t_s).collect()).unwrap_or_default();
        assert!(frozen_window.iter().all(|t| live_end.is_some_and(|e| *t >= e - 0.25 - 1e-9)), "{frozen_window:?}");
        // Kept across a reset; dropped when unfrozen.
        view.restart(&s, ControllerKind::Abftsmc);
        assert_eq!(view.frozen().map(|f| f.history.len()), frozen_len);
        view.unfreeze();
        assert!(view.frozen().is_none());
    }
}
