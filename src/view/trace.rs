//! One vehicle as the views know it, the primary vehicle and each ghost alike (issue 6): its
//! plot history, full-rate samples and scene tracker, and the ghosts' traces in the order they
//! were added.

use crate::bridge::{BridgeOptions, SceneTracker};
use crate::runtime::GhostState;
use crate::sim::control::ControllerKind;
use crate::sim::control::gains::ControllerGains;
use crate::sim::faults::FaultSite;
use crate::sim::ghost::GhostSpec;
use crate::sim::reference::Reference;
use crate::sim::scenario::{Mode, Scenario};
use crate::sim::simulator::Status;
use crate::sim::telemetry::Sample;

use super::history::PlotHistory;
use super::spectrum::FullRate;

/// What the views keep of one vehicle.
#[derive(Clone, Debug)]
pub struct Trace {
    /// Its name in legends, e.g. "ABFTSMC" or "ABFTSMC-SIGN".
    pub label: String,
    /// Its controller.
    pub kind: ControllerKind,
    /// Its colour (index into the vehicles' colours; 0 is the primary vehicle's).
    pub colour: usize,
    /// Its gains (ε, ζ and the surface of the barrier and portrait plots).
    pub gains: ControllerGains,
    /// t̄ per channel, where reached.
    pub t_bar: [Option<f64>; 4],
    /// When it lost control (s), if it did.
    pub lost_at_s: Option<f64>,
    /// Its decimated history for the plots.
    pub history: PlotHistory,
    /// Its latest samples at the full rate, for the spectrum.
    pub full_rate: FullRate,
    /// Its 3D view.
    pub tracker: SceneTracker,
}

impl Trace {
    /// An empty trace of a vehicle flying `scenario` under `kind` with `gains`, named `label`.
    pub fn new(
        scenario: &Scenario,
        label: String,
        kind: ControllerKind,
        colour: usize,
        gains: ControllerGains,
    ) -> Trace {
        Trace {
            label,
            kind,
            colour,
            gains,
            t_bar: [None; 4],
            lost_at_s: None,
            history: PlotHistory::default(),
            full_rate: FullRate::default(),
            tracker: SceneTracker::new(scenario, kind.name(), BridgeOptions::default()),
        }
    }

    /// Take in one sample, `h_s` after the one before.
    pub fn observe(&mut self, s: &Sample, h_s: f64) {
        self.history.push(s);
        self.full_rate.push(s, h_s);
        self.tracker.observe(s);
    }

    /// Forget the past (a reset or a load: the vehicle flies again from t = 0 in `scenario`).
    pub fn restart(&mut self, scenario: &Scenario) {
        self.history.clear();
        self.full_rate.clear();
        self.tracker = SceneTracker::new(scenario, self.kind.name(), BridgeOptions::default());
        self.lost_at_s = None;
        self.t_bar = [None; 4];
    }
}

/// One ghost's trace and what it flies.
#[derive(Clone, Debug)]
pub struct GhostTrace {
    /// Its number ([`GhostState::id`]).
    pub id: u32,
    /// What it flies.
    pub spec: GhostSpec,
    /// What the views keep of it.
    pub trace: Trace,
}

/// Every ghost the views follow, in the order they were added.
#[derive(Clone, Debug, Default)]
pub struct GhostTraces {
    ghosts: Vec<GhostTrace>,
    h_s: f64,
    /// The live mode, site and reference (over the run's duration), once changed from the
    /// scenario's: a ghost added later starts its view with them.
    flight: Option<(Mode, FaultSite, Reference, f64)>,
}

impl GhostTraces {
    /// No ghost yet, for runs of `scenario`.
    pub fn new(scenario: &Scenario) -> GhostTraces {
        GhostTraces { ghosts: Vec::new(), h_s: scenario.h_s, flight: None }
    }

    /// The ghosts followed, with their numbers and specs.
    pub fn ghosts(&self) -> &[GhostTrace] {
        &self.ghosts
    }

    /// The ghosts' traces, in the order they were added.
    pub fn traces(&self) -> impl Iterator<Item = &Trace> {
        self.ghosts.iter().map(|g| &g.trace)
    }

    /// Whether the ghost `id` is followed (a batch may carry one added since the last sync).
    pub fn knows(&self, id: u32) -> bool {
        self.ghosts.iter().any(|t| t.id == id)
    }

    /// Whether no ghost flies.
    pub fn is_empty(&self) -> bool {
        self.ghosts.is_empty()
    }

    /// Follow the ghosts a snapshot lists: new ones get an empty history, gone ones are
    /// dropped, the others take the snapshot's label, t̄ and status.
    pub fn sync(&mut self, scenario: &Scenario, ghosts: &[GhostState]) {
        self.h_s = scenario.h_s;
        self.ghosts.retain(|t| ghosts.iter().any(|g| g.id == t.id));
        for g in ghosts {
            let lost_at_s = match g.status {
                Status::Lost(l) => Some(l.t_fail_s),
                Status::Running | Status::Finished => None,
            };
            let t_bar = crate::sim::channels::Channel::ALL.map(|c| *g.report.t_bar_s.get(c));
            match self.ghosts.iter_mut().find(|t| t.id == g.id) {
                Some(t) => {
                    t.trace.label.clone_from(&g.label);
                    t.trace.t_bar = t_bar;
                    t.trace.lost_at_s = lost_at_s;
                }
                None => {
                    let gains = g.spec.scenario(scenario).gains;
                    let mut trace = Trace::new(scenario, g.label.clone(), g.spec.controller, g.colour, gains);
                    if let Some((mode, site, reference, duration_s)) = &self.flight {
                        trace.tracker.set_flight(*mode, *site, reference, *duration_s);
                    }
                    trace.t_bar = t_bar;
                    trace.lost_at_s = lost_at_s;
                    self.ghosts.push(GhostTrace { id: g.id, spec: g.spec, trace });
                }
            }
        }
        // Keep the order of the snapshot (the order they were added).
        self.ghosts.sort_by_key(|t| ghosts.iter().position(|g| g.id == t.id));
    }

    /// Take in one sample of ghost `id`.
    pub fn observe(&mut self, id: u32, s: &Sample) {
        if let Some(t) = self.ghosts.iter_mut().find(|t| t.id == id) {
            t.trace.observe(s, self.h_s);
        }
    }

    /// Forget every ghost's past (a reset or a load: the ghosts fly again from t = 0).
    pub fn restart(&mut self, scenario: &Scenario) {
        self.h_s = scenario.h_s;
        self.flight = None;
        for t in &mut self.ghosts {
            // A ghost on the scenario's gains takes a newly loaded scenario's.
            t.trace.gains = t.spec.scenario(scenario).gains;
            t.trace.restart(scenario);
        }
    }

    /// Follow a live change of mode, fault site or reference (as the primary's tracker does).
    pub fn set_flight(&mut self, mode: Mode, site: FaultSite, reference: &Reference, duration_s: f64) {
        self.flight = Some((mode, site, reference.clone(), duration_s));
        for t in &mut self.ghosts {
            t.trace.tracker.set_flight(mode, site, reference, duration_s);
        }
    }
}
