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
