//! Ghosts (issue 6): more vehicles flying the same scenario beside the primary one, each under
//! its own controller or gain set, stepped in lockstep with it.
//!
//! A ghost is an independent [`Sim`]: it shares nothing with the primary vehicle but the
//! scenario and the scenario-level edits (faults, disturbance, uncertainty, reference, mode and
//! fault site; [`Edit::is_shared`]). Controller and gain edits tune the primary vehicle alone.
//! Its indices are therefore exactly those of a solo run of the same scenario under the
//! ghost's controller and gains with the same shared edits (`tests/ghosts.rs` checks it bit for
//! bit).

use super::control::ControllerKind;
use super::control::gains::ControllerGains;
use super::fleet::EditCursor;
use super::scenario::{Scenario, Violation};
use super::simulator::{Edit, LoggedEdit, RunReport, Sim, Status};
use super::telemetry::Sample;

/// Vehicles in one scene at most: the primary one and five ghosts.
pub const MAX_VEHICLES: usize = 6;

/// What a ghost flies: a controller, and the scenario's gains or a gain set of its own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GhostSpec {
    /// The controller.
    pub controller: ControllerKind,
    /// Its own gains (a copy taken when it was added), or `None` for the scenario's.
    pub gains: Option<ControllerGains>,
}

impl GhostSpec {
    /// A ghost of `controller` with the scenario's gains.
    pub fn of(controller: ControllerKind) -> GhostSpec {
        GhostSpec { controller, gains: None }
    }

    /// The name shown in legends, lists and tables: the controller, and `@NAME` when it flies a
    /// gain set of its own named `gain_set` (see [`gain_set_names`]): `ABFTSMC@gains1`.
    pub fn label(&self, gain_set: Option<&str>) -> String {
        let name = self.controller.name().to_uppercase();
        match gain_set {
            Some(set) => format!("{name}@{set}"),
            None => name,
        }
    }

    /// The scenario this ghost flies as a solo run: `scenario` with the ghost's gains.
    pub fn scenario(&self, scenario: &Scenario) -> Scenario {
        let mut s = scenario.clone();
        if let Some(g) = self.gains {
            s.gains = g;
        }
        s
    }
}

/// The gain-set name of each ghost of `specs`, in order: `None` for one on the scenario's gains
/// (`gains` left out), else `gainsN` for one flying a gain set of its own (the window's copy of
/// the gains being edited, a log's `[[ghost]]` gains), N numbering the distinct gain sets from 1
/// in the order the ghosts are listed; ghosts flying equal gains share their N. A copy is named
/// even while it equals the scenario's gains: the vehicle it was copied beside is then retuned.
/// So two gain sets of one law never bear the same name, and the window, a session log's replay
/// and a recording, listing the ghosts alike, name them alike (the log holds the gains, not the
/// names).
pub fn gain_set_names(specs: &[GhostSpec]) -> Vec<Option<String>> {
    let mut sets: Vec<ControllerGains> = Vec::new();
    specs
        .iter()
        .map(|spec| {
            let g = spec.gains?;
            let n = match sets.iter().position(|s| *s == g) {
                Some(i) => i + 1,
                None => {
                    sets.push(g);
                    sets.len()
                }
            };
            Some(format!("gains{n}"))
        })
        .collect()
}

/// Why a list of controllers (the primary vehicle's, then its ghosts') cannot fly. The
/// command line words it for its option (`crate::cli` in the binary).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ControllerListError {
    /// A name that is no controller's (as written).
    #[error("unknown controller {0:?}")]
    Unknown(String),
    /// A controller named a second time (as written): two vehicles on the same gains fly
    /// identically.
    #[error("{0} is named twice")]
    Twice(String),
    /// More controllers than [`MAX_VEHICLES`] (how many were named).
    #[error("{0} controllers named, at most {MAX_VEHICLES} fly at once")]
    TooMany(usize),
}

/// Parse a list `a,b,...` of controller names (spaces around a name allowed): the first names
/// the primary vehicle, the others its ghosts (scenario gains), each at most once, at most
/// [`MAX_VEHICLES`] in all.
pub fn parse_controller_list(list: &str) -> Result<Vec<ControllerKind>, ControllerListError> {
    let names: Vec<&str> = list.split(',').map(str::trim).collect();
    let mut kinds = Vec::with_capacity(names.len());
    for name in names {
        let kind = ControllerKind::from_name(name).ok_or_else(|| ControllerListError::Unknown(name.to_string()))?;
        if kinds.contains(&kind) {
            return Err(ControllerListError::Twice(name.to_string()));
        }
        kinds.push(kind);
    }
    if kinds.len() > MAX_VEHICLES {
        return Err(ControllerListError::TooMany(kinds.len()));
    }
    Ok(kinds)
}

/// One ghost: its number in the run (stable while ghosts come and go), what it flies, and its
/// simulation.
#[derive(Clone, Debug)]
pub struct Ghost {
    /// Its number: unique within a session, never reused.
    pub id: u32,
    /// What it flies.
    pub spec: GhostSpec,
    /// Its colour in the views: an index into the vehicles' colours (1.., 0 being the primary
    /// vehicle's), set by whoever adds it and kept while others come and go.
    pub colour: usize,
    sim: Sim,
    last: Option<Sample>,
}

impl Ghost {
    /// A ghost starting at t = 0 of `scenario`.
    pub fn new(id: u32, scenario: &Scenario, spec: GhostSpec) -> Result<Ghost, Violation> {
        let sim = Sim::new(&spec.scenario(scenario), spec.controller)?;
        Ok(Ghost { id, spec, colour: id as usize % (MAX_VEHICLES - 1) + 1, sim, last: None })
    }

    /// A ghost joining a run of `scenario` that has reached step `at_step`: flown from t = 0 to
    /// there with the shared edits of `log` at their steps, as if it had flown from the start
    /// (`u64::MAX`: to the end of its run, the call that ends it included).
    pub fn joining(
        id: u32,
        scenario: &Scenario,
        spec: GhostSpec,
        log: &[LoggedEdit],
        at_step: u64,
    ) -> Result<Ghost, Violation> {
        let mut ghost = Ghost::new(id, scenario, spec)?;
        let mut cursor = EditCursor::new(log);
        while ghost.sim.step_index() < at_step {
            for e in cursor.due(ghost.sim.step_index()) {
                ghost.apply(&e.edit);
            }
            if ghost.step().is_none() {
                break;
            }
        }
        if at_step == u64::MAX {
            return Ok(ghost);
        }
        // Edits logged at the step reached apply before the next step, as for the primary.
        for e in cursor.rest() {
            ghost.apply(&e.edit);
        }
        Ok(ghost)
    }

    /// Apply `edit` if it is a scenario-level one (see [`Edit::is_shared`]); controller and gain
    /// edits are the primary vehicle's.
    pub fn apply(&mut self, edit: &Edit) {
        if edit.is_shared() {
            self.sim.apply(edit);
        }
    }

    /// One step, `None` once its run has ended (it then stays where it stopped).
    pub fn step(&mut self) -> Option<Sample> {
        let s = self.sim.step()?;
        self.last = Some(s);
        Some(s)
    }

    /// The latest sample.
    pub fn last(&self) -> Option<&Sample> {
        self.last.as_ref()
    }

    /// Its report so far.
    pub fn report(&self) -> RunReport {
        self.sim.report()
    }

    /// Where its run stands.
    pub fn status(&self) -> Status {
        self.sim.status()
    }

    /// Its simulation.
    pub fn sim(&self) -> &Sim {
        &self.sim
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controller_lists_say_which_rule_they_break() {
        assert_eq!(
            parse_controller_list("abftsmc, abftsmc-sign"),
            Ok(vec![ControllerKind::Abftsmc, ControllerKind::AbftsmcSign])
        );
        assert_eq!(parse_controller_list("abftsmc,foo"), Err(ControllerListError::Unknown("foo".into())));
        assert_eq!(parse_controller_list("asmc,asmc"), Err(ControllerListError::Twice("asmc".into())));
        assert_eq!(
            parse_controller_list("asmc,ftsmc,abtsmc,abftsmc,abftsmc-sign,pid,asmc"),
            Err(ControllerListError::Twice("asmc".into()))
        );
    }

    #[test]
    fn ghosts_with_gain_sets_of_their_own_are_named_by_set() {
        let s = crate::sim::scenario::builtin_default().unwrap_or_else(|e| panic!("{e}"));
        let own = |k, g| GhostSpec { controller: k, gains: Some(g) };
        let (mut a, mut b) = (s.gains, s.gains);
        a.barrier.phi.epsilon *= 2.0;
        b.barrier.z.rho *= 0.5;
        let specs = [
            GhostSpec::of(ControllerKind::AbftsmcSign),
            own(ControllerKind::Abftsmc, a),
            own(ControllerKind::Abftsmc, b),
            // A copy equal to the scenario's gains is named too (the vehicle is retuned after).
            own(ControllerKind::Asmc, s.gains),
            // The same set again shares its name.
            own(ControllerKind::Abtsmc, a),
        ];
        let names = gain_set_names(&specs);
        let labels: Vec<String> = specs.iter().zip(&names).map(|(g, n)| g.label(n.as_deref())).collect();
        assert_eq!(labels, ["ABFTSMC-SIGN", "ABFTSMC@gains1", "ABFTSMC@gains2", "ASMC@gains3", "ABTSMC@gains1"]);
        assert_eq!(names[1].as_deref(), Some("gains1"));
    }
}
