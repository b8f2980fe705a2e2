//! What the views keep of each ghost (issue 6): its scene tracker, plot history and full-rate
//! samples, fed from the telemetry (the window) or from a re-flown session (the recorder), and
//! how the ghosts join the primary vehicle's scene and plots.

use glam::Vec3;

use crate::bridge::{BridgeOptions, SceneTracker};
use crate::render::palette;
use crate::render::{GhostView, Scene, VehicleKey};
use crate::runtime::GhostState;
use crate::sim::control::ControllerKind;
use crate::sim::control::gains::ControllerGains;
use crate::sim::faults::FaultSite;
use crate::sim::reference::Reference;
use crate::sim::scenario::{Mode, Scenario};
use crate::sim::simulator::Status;
use crate::sim::telemetry::Sample;
use crate::ui::plots::{PlotHistory, PlotVehicle, vehicle_colour};
use crate::ui::spectrum::FullRate;

/// Ghosts are drawn this many arm lengths apart across the view (all vehicles fly the same
/// path, so drawn where they are they would hide one another). A vehicle spans 2.9 arms
/// across its discs: this leaves a gap of about one arm.
pub const GHOST_SPACING_ARMS: f32 = 4.0;

/// How far apart ghosts are drawn in runs of `scenario` (m).
pub fn ghost_spacing_m(scenario: &Scenario) -> f32 {
    GHOST_SPACING_ARMS * scenario.vehicle.arm_m as f32
}

/// One ghost as the views know it.
#[derive(Clone, Debug)]
pub struct GhostTrace {
    /// Its number ([`GhostState::id`]).
    pub id: u32,
    /// Its name in legends.
    pub label: String,
    /// Its controller.
    pub kind: ControllerKind,
    /// What it flies.
    pub spec: crate::sim::ghost::GhostSpec,
    /// Its colour (index into the vehicles' colours, [`GhostState::colour`]).
    pub colour: usize,
    /// Its gains.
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

/// Every ghost the views follow, in the order they were added.
#[derive(Clone, Debug, Default)]
pub struct GhostTraces {
    traces: Vec<GhostTrace>,
    h_s: f64,
    /// The live mode, site and reference (over the run's duration), once changed from the
    /// scenario's: a ghost added later starts its view with them.
    flight: Option<(Mode, FaultSite, Reference, f64)>,
}

impl GhostTraces {
    /// No ghost yet, for runs of `scenario`.
    pub fn new(scenario: &Scenario) -> GhostTraces {
        GhostTraces { traces: Vec::new(), h_s: scenario.h_s, flight: None }
    }

    /// The ghosts followed.
    pub fn traces(&self) -> &[GhostTrace] {
        &self.traces
    }

    /// Whether the ghost `id` is followed (a batch may carry one added since the last sync).
    pub fn knows(&self, id: u32) -> bool {
        self.traces.iter().any(|t| t.id == id)
    }

    /// Whether no ghost flies.
    pub fn is_empty(&self) -> bool {
        self.traces.is_empty()
    }

    /// Follow the ghosts a snapshot lists: new ones get an empty history, gone ones are
    /// dropped, the others take the snapshot's label, t̄ and status.
    pub fn sync(&mut self, scenario: &Scenario, ghosts: &[GhostState]) {
        self.h_s = scenario.h_s;
        self.traces.retain(|t| ghosts.iter().any(|g| g.id == t.id));
        for g in ghosts {
            let lost_at_s = match g.status {
                Status::Lost(l) => Some(l.t_fail_s),
                Status::Running | Status::Finished => None,
            };
            let t_bar = crate::sim::channels::Channel::ALL.map(|c| *g.report.t_bar_s.get(c));
            match self.traces.iter_mut().find(|t| t.id == g.id) {
                Some(t) => {
                    t.label.clone_from(&g.label);
                    t.t_bar = t_bar;
                    t.lost_at_s = lost_at_s;
                }
                None => {
                    let spec_scenario = g.spec.scenario(scenario);
                    let mut tracker = SceneTracker::new(scenario, g.spec.controller.name(), BridgeOptions::default());
                    if let Some((mode, site, reference, duration_s)) = &self.flight {
                        tracker.set_flight(*mode, *site, reference, *duration_s);
                    }
                    self.traces.push(GhostTrace {
                        id: g.id,
                        label: g.label.clone(),
                        kind: g.spec.controller,
                        spec: g.spec,
                        colour: g.colour,
                        gains: spec_scenario.gains,
                        t_bar,
                        lost_at_s,
                        history: PlotHistory::default(),
                        full_rate: FullRate::default(),
                        tracker,
                    });
                }
            }
        }
        // Keep the order of the snapshot (the order they were added).
        self.traces.sort_by_key(|t| ghosts.iter().position(|g| g.id == t.id));
    }

    /// Take in one sample of ghost `id`.
    pub fn observe(&mut self, id: u32, s: &Sample) {
        if let Some(t) = self.traces.iter_mut().find(|t| t.id == id) {
            t.history.push(s);
            t.full_rate.push(s, self.h_s);
            t.tracker.observe(s);
        }
    }

    /// Forget every ghost's past (a reset or a load: the ghosts fly again from t = 0).
    pub fn restart(&mut self, scenario: &Scenario) {
        self.h_s = scenario.h_s;
        self.flight = None;
        for t in &mut self.traces {
            // A ghost on the scenario's gains takes a newly loaded scenario's.
            t.gains = t.spec.scenario(scenario).gains;
            t.history.clear();
            t.full_rate.clear();
            t.tracker = SceneTracker::new(scenario, t.kind.name(), BridgeOptions::default());
            t.lost_at_s = None;
            t.t_bar = [None; 4];
        }
    }

    /// Follow a live change of mode, fault site or reference (as the primary's tracker does).
    pub fn set_flight(&mut self, mode: Mode, site: FaultSite, reference: &Reference, duration_s: f64) {
        self.flight = Some((mode, site, reference.clone(), duration_s));
        for t in &mut self.traces {
            t.tracker.set_flight(mode, site, reference, duration_s);
        }
    }

    /// Add the ghosts to `scene` (the primary vehicle's): each ghost's vehicle and trail in its
    /// colour, shifted `spacing_m` apart along `across_m` (a horizontal unit vector, the view's
    /// right: first ghost to the right, the next to the left, then two steps out, ...; a
    /// spacing of 0 draws them where they are), and the key naming every vehicle. Without
    /// ghosts the scene is left as it is.
    pub fn decorate(&self, scene: &mut Scene, primary_label: &str, spacing_m: f32, across_m: Vec3) {
        if self.traces.is_empty() {
            return;
        }
        scene.primary_key = Some(VehicleKey { colour: palette::vehicle(0), label: primary_label.to_string() });
        for (i, t) in self.traces.iter().enumerate() {
            let offset = ghost_offset(i, spacing_m) * across_m;
            let Some(own) = t.tracker.scene() else { continue };
            let mut vehicle = own.vehicle;
            if let Some(v) = &mut vehicle {
                v.position_m += offset;
            }
            let mut trail = own.trail;
            for p in &mut trail {
                p.position_m += offset;
            }
            let label = match t.lost_at_s {
                Some(at) => format!("{}: lost at {at:.2} s", t.label),
                None => t.label.clone(),
            };
            scene.ghosts.push(GhostView {
                vehicle,
                trail,
                key: VehicleKey { colour: palette::vehicle(t.colour), label },
                lost: t.lost_at_s.is_some(),
            });
        }
        if spacing_m > 0.0 {
            scene.ghost_note =
                Some(format!("ghosts drawn side by side, {spacing_m:.1} m steps across the view (same path)"));
        }
    }

    /// The plots' vehicles: `primary` first, then every ghost in its colour.
    pub fn plot_vehicles<'a>(&'a self, primary: PlotVehicle<'a>) -> Vec<PlotVehicle<'a>> {
        let mut out = vec![primary];
        for t in &self.traces {
            out.push(PlotVehicle {
                label: &t.label,
                colour: vehicle_colour(t.colour),
                history: &t.history,
                spectrum: &t.full_rate,
                kind: t.kind,
                gains: &t.gains,
                t_bar: t.t_bar,
            });
        }
        out
    }
}

/// How far ghost `i` (0-based) is drawn from where it flies, in multiples of the across
/// vector (m): alternately right and left, one more step out every second ghost.
pub fn ghost_offset(i: usize, spacing_m: f32) -> f32 {
    let step = (i / 2 + 1) as f32;
    let side = if i.is_multiple_of(2) { 1.0 } else { -1.0 };
    side * step * spacing_m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ghosts_alternate_sides_and_step_out() {
        let y: Vec<f32> = (0..5).map(|i| ghost_offset(i, 1.0)).collect();
        assert_eq!(y, vec![1.0, -1.0, 2.0, -2.0, 3.0]);
        assert_eq!(ghost_offset(3, 0.0), 0.0);
    }
}
