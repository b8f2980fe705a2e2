//! Re-running a session headlessly: the scenario, the controller, and the edits at their steps.

use crate::sim::control::ControllerKind;
use crate::sim::fleet::Fleet;
use crate::sim::scenario::{Scenario, SessionFile, Violation};
use crate::sim::simulator::{RunReport, Status};
use crate::sim::state::State;

use super::command::LoggedEdit;

/// Fly `scenario` under `controller` to the end (or to `until_step`), applying each edit before
/// the step it names ([`Fleet::replay`], the loop the live run flies); returns the report and
/// the final state.
pub fn replay(
    scenario: &Scenario,
    controller: ControllerKind,
    log: &[LoggedEdit],
    until_step: Option<u64>,
) -> Result<(RunReport, State), Violation> {
    let mut fleet = Fleet::new(scenario, controller, &[])?;
    fleet.replay(log, until_step);
    Ok((fleet.report(), *fleet.primary().state()))
}

/// A live session as a log: `scenario` (as loaded: a reset or load starts the log again),
/// `controller` (the one it started with), every edit, and where it stands according to `snapshot`: its
/// step count while it runs, the end of the run once it has ended (finished or lost control:
/// a replay stops there by itself).
pub fn session_file(
    scenario: &Scenario,
    controller: ControllerKind,
    edits: Vec<LoggedEdit>,
    snapshot: &super::Snapshot,
) -> SessionFile {
    let n = scenario.steps();
    // While any vehicle flies (ghosts fly on after the vehicle lost control), the log stops
    // at the run's clock; once every run has ended, at the end (a replay stops by itself).
    let flying = snapshot.status == Status::Running || snapshot.ghosts.iter().any(|g| g.status == Status::Running);
    let reached = if flying { (snapshot.time_s / scenario.h_s).round() as u64 } else { n };
    // An edit may have landed after the snapshot was published: the log covers it.
    let end_step = edits.last().map_or(reached, |e| reached.max(e.step)).min(n);
    let ghosts = snapshot.ghosts.iter().map(|g| g.spec).collect();
    SessionFile { scenario: scenario.clone(), controller, edits, end_step, ghosts }
}
