//! Re-running a session headlessly: the scenario, the controller, and the edits at their steps.

use crate::sim::control::ControllerKind;
use crate::sim::scenario::{Scenario, Violation};
use crate::sim::simulator::{RunReport, Sim};
use crate::sim::state::State;

use super::command::LoggedEdit;

/// Fly `scenario` under `controller` to the end (or to `until_step`), applying each edit before
/// the step it names; returns the report and the final state.
pub fn replay(
    scenario: &Scenario,
    controller: ControllerKind,
    log: &[LoggedEdit],
    until_step: Option<u64>,
) -> Result<(RunReport, State), Violation> {
    let mut sim = Sim::new(scenario, controller)?;
    let mut next = 0;
    let mut k = 0u64;
    loop {
        while next < log.len() && log[next].step <= k {
            sim.apply(&log[next].edit);
            next += 1;
        }
        if until_step.is_some_and(|end| k >= end) || sim.step().is_none() {
            break;
        }
        k += 1;
    }
    Ok((sim.report(), *sim.state()))
}
