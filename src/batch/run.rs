//! Running one controller (optionally streaming a CSV) or all of them in parallel.

use super::csv_out::CsvSink;
use crate::sim::control::ControllerKind;
use crate::sim::scenario::{Scenario, Violation, validate};
use crate::sim::simulator::{RunReport, Sim};
use rayon::prelude::*;
use std::time::Instant;

/// A report with the wall-clock time it took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunOutcome {
    /// What the simulation reports.
    pub report: RunReport,
    /// Wall-clock seconds of the run (not part of the result: it varies run to run).
    pub wall_s: f64,
}

/// Flies `controller` on a validated `scenario`, streaming decimated samples to `csv` if given.
pub fn simulate(
    scenario: &Scenario,
    controller: ControllerKind,
    csv: Option<&mut CsvSink>,
) -> std::io::Result<RunOutcome> {
    let start = Instant::now();
    let mut sim = Sim::new(scenario, controller).map_err(std::io::Error::other)?;
    let report = match csv {
        None => sim.run(|_| {}),
        Some(sink) => {
            // Stop at the first write error: the rest of the run could not be saved anyway.
            while let Some(s) = sim.step() {
                sink.push(&s)?;
            }
            sim.report()
        }
    };
    Ok(RunOutcome { report, wall_s: start.elapsed().as_secs_f64() })
}

/// Flies `controller` on `scenario` and streams it to the CSV file `path`, a row every
/// `every_s` seconds, written in full or not at all (see [`CsvSink`]). `on_size` hears the
/// number of rows before the run starts (for a warning about huge files).
pub fn simulate_to_csv(
    scenario: &Scenario,
    controller: ControllerKind,
    path: &std::path::Path,
    every_s: f64,
    on_size: impl FnOnce(u64),
) -> Result<RunOutcome, CsvRunError> {
    let at = |stage: &'static str| move |source| CsvRunError { path: path.display().to_string(), stage, source };
    let mut sink = CsvSink::create(path, every_s, scenario.h_s).map_err(at("creating"))?;
    on_size(sink.rows_for(scenario.steps()));
    let outcome = simulate(scenario, controller, Some(&mut sink)).map_err(at("writing"))?;
    sink.finish().map_err(at("finishing"))?;
    Ok(outcome)
}

/// A CSV run that could not be written.
#[derive(Debug, thiserror::Error)]
#[error("{stage} {path}: {source}")]
pub struct CsvRunError {
    /// The file.
    pub path: String,
    /// `creating`, `writing` or `finishing`.
    pub stage: &'static str,
    /// The I/O error.
    pub source: std::io::Error,
}

/// Flies every controller of `controllers` on the same scenario, in parallel (rayon: one run
/// per task, as many threads as cores), and returns the outcomes in the order asked. Each run is
/// independent and single-threaded, so the results do not depend on the number of threads.
pub fn compare(scenario: &Scenario, controllers: &[ControllerKind]) -> Result<Vec<RunOutcome>, Violation> {
    validate(scenario)?;
    controllers
        .par_iter()
        .map(|&k| {
            let start = Instant::now();
            let report = Sim::new(scenario, k)?.run(|_| {});
            Ok(RunOutcome { report, wall_s: start.elapsed().as_secs_f64() })
        })
        .collect()
}

/// Re-runs a session log headlessly: its scenario and controller with every edit at its step,
/// to where the live session stopped (or on to the scenario's end with `to_end`), then each of
/// its ghosts with the shared edits. The vehicle's outcome comes first; every report equals
/// the live session's bit for bit (issues 5 and 6).
pub fn replay_session(session: &crate::sim::scenario::SessionFile, to_end: bool) -> Result<Vec<RunOutcome>, Violation> {
    let until = (!to_end).then_some(session.end_step);
    let vehicles =
        std::iter::once((session.controller, None)).chain(session.ghosts.iter().map(|g| (g.controller, Some(g))));
    vehicles
        .map(|(controller, ghost)| {
            let start = Instant::now();
            let scenario = ghost.map_or_else(|| session.scenario.clone(), |g| g.scenario(&session.scenario));
            // A ghost takes the shared edits only (its own gains and controller stay).
            let edits: Vec<_> = match ghost {
                None => session.edits.clone(),
                Some(_) => session.edits.iter().filter(|e| e.edit.is_shared()).cloned().collect(),
            };
            let (report, _) = crate::runtime::replay(&scenario, controller, &edits, until)?;
            Ok(RunOutcome { report, wall_s: start.elapsed().as_secs_f64() })
        })
        .collect()
}
