//! Running one controller (optionally streaming a CSV) or all of them in parallel.

use super::csv_out::CsvSink;
use crate::sim::control::ControllerKind;
use crate::sim::control::gains::ControllerGains;
use crate::sim::fleet::Fleet;
use crate::sim::scenario::{Scenario, Violation, validate};
use crate::sim::simulator::{RunReport, Sim};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Steps between two looks at the cancel flag of a CSV run (a fraction of a millisecond).
const CANCEL_EVERY_STEPS: u64 = 1024;

/// A report with the wall-clock time it took.
#[derive(Clone, Debug, PartialEq)]
pub struct RunOutcome {
    /// What the simulation reports.
    pub report: RunReport,
    /// Wall-clock seconds of the run (not part of the result: it varies run to run).
    pub wall_s: f64,
    /// The name of the gain set flown (`compare --gains LABEL=FILE`, a ghost's own gains), or
    /// `None` for the scenario's gains. Tables show the row as `CONTROLLER@LABEL`.
    pub label: Option<String>,
}

impl RunOutcome {
    /// The row's name in tables: the controller, and `@LABEL` when it flew a named gain set.
    pub fn name(&self) -> String {
        match &self.label {
            Some(l) => format!("{}@{l}", self.report.controller),
            None => self.report.controller.name().to_string(),
        }
    }
}

/// One row of a comparison: a controller on the scenario's gains, or on a named gain set.
#[derive(Clone, Debug, PartialEq)]
pub struct Flight {
    /// The controller.
    pub controller: ControllerKind,
    /// The gain set's label and gains, or `None` for the scenario's.
    pub gains: Option<(String, ControllerGains)>,
}

impl Flight {
    /// `controller` on the scenario's gains.
    pub fn plain(controller: ControllerKind) -> Flight {
        Flight { controller, gains: None }
    }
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
        Some(sink) => fly_to_csv(&mut sim, sink, &AtomicBool::new(false))?,
    };
    Ok(RunOutcome { report, wall_s: start.elapsed().as_secs_f64(), label: None })
}

/// Step `sim` to its end, pushing every sample to `sink`; stop at the first write error (the
/// rest of the run could not be saved anyway) or, with an `Interrupted` error, once `cancel` is
/// set (looked at every [`CANCEL_EVERY_STEPS`] steps).
fn fly_to_csv(sim: &mut Sim, sink: &mut CsvSink, cancel: &AtomicBool) -> std::io::Result<RunReport> {
    let mut n = 0u64;
    while let Some(s) = sim.step() {
        sink.push(&s)?;
        n += 1;
        if n.is_multiple_of(CANCEL_EVERY_STEPS) && cancel.load(Ordering::Relaxed) {
            return Err(std::io::Error::new(std::io::ErrorKind::Interrupted, "interrupted: nothing written"));
        }
    }
    Ok(sim.report())
}

/// Flies `controller` on `scenario` and streams it to the CSV file `path` (`-`: standard
/// output), a row every `every_s` seconds, written in full or not at all (see [`CsvSink`]).
/// `on_size` hears the number of rows before the run starts (for a warning about huge files).
/// A regular file gets its sidecar `FILE.json` ([`super::csv_sidecar`]).
/// Once `cancel` is set the run stops, nothing is left under `path`, and the error's source is
/// of kind `Interrupted` ([`CsvRunError::interrupted`]).
pub fn simulate_to_csv(
    scenario: &Scenario,
    controller: ControllerKind,
    path: &std::path::Path,
    every_s: f64,
    on_size: impl FnOnce(u64),
    cancel: &AtomicBool,
) -> Result<RunOutcome, CsvRunError> {
    let at = |stage: &'static str| move |source| CsvRunError { path: path.display().to_string(), stage, source };
    let start = Instant::now();
    let mut sim = Sim::new(scenario, controller).map_err(|v| at("creating")(std::io::Error::other(v)))?;
    let mut sink = CsvSink::create(path, every_s, scenario.h_s).map_err(at("creating"))?;
    on_size(sink.rows_for(scenario.steps()));
    let sidecar = super::csv_sidecar::wants_sidecar(path);
    let rows = sink.rows_for(scenario.steps());
    let report = fly_to_csv(&mut sim, &mut sink, cancel).map_err(at("writing"))?;
    sink.finish().map_err(at("finishing"))?;
    if sidecar {
        // The sidecar beside it, or neither: a CSV without its record is removed.
        let json = super::csv_sidecar::sidecar_json(path, scenario, controller, every_s, rows);
        let side = super::csv_sidecar::sidecar_path(path);
        if let Err(e) = crate::files::write_atomic(&side, json.as_bytes()) {
            let _ = std::fs::remove_file(path);
            let _ = std::fs::remove_file(&side);
            return Err(CsvRunError { path: side.display().to_string(), stage: "writing", source: e });
        }
    }
    Ok(RunOutcome { report, wall_s: start.elapsed().as_secs_f64(), label: None })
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

impl CsvRunError {
    /// True when the run was stopped by its cancel flag (a signal), not by a failure.
    pub fn interrupted(&self) -> bool {
        self.source.kind() == std::io::ErrorKind::Interrupted
    }

    /// True when the CSV went to a pipe whose reader has gone (`--csv - | head -1`).
    pub fn broken_pipe(&self) -> bool {
        self.source.kind() == std::io::ErrorKind::BrokenPipe
    }
}

/// Flies every controller of `controllers` on the same scenario, in parallel (rayon: one run
/// per task, as many threads as cores), and returns the outcomes in the order asked. Each run is
/// independent and single-threaded, so the results do not depend on the number of threads.
///
/// ```
/// use quadlab::batch::compare;
/// use quadlab::sim::control::ControllerKind;
/// use quadlab::sim::scenario::builtin_default;
///
/// let mut scenario = builtin_default()?;
/// (scenario.duration_s, scenario.faults) = (0.5, Vec::new());
/// let outcomes = compare(&scenario, &[ControllerKind::Abftsmc, ControllerKind::Pid])?;
/// let names: Vec<_> = outcomes.iter().map(|o| o.report.controller.name()).collect();
/// assert_eq!(names, ["abftsmc", "pid"]); // in the order asked
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn compare(scenario: &Scenario, controllers: &[ControllerKind]) -> Result<Vec<RunOutcome>, Violation> {
    compare_flights(scenario, &controllers.iter().map(|&k| Flight::plain(k)).collect::<Vec<_>>())
}

/// As [`compare`], each flight on the scenario's gains or on its own gain set (the scenario
/// with those gains in place of its own, checked by the scenario's rules); a labelled
/// outcome carries its flight's label.
pub fn compare_flights(scenario: &Scenario, flights: &[Flight]) -> Result<Vec<RunOutcome>, Violation> {
    validate(scenario)?;
    flights
        .par_iter()
        .map(|f| {
            let start = Instant::now();
            let report = match &f.gains {
                None => Sim::new(scenario, f.controller)?.run(|_| {}),
                Some((_, gains)) => {
                    let mut s = scenario.clone();
                    s.gains = *gains;
                    Sim::new(&s, f.controller)?.run(|_| {})
                }
            };
            let label = f.gains.as_ref().map(|(l, _)| l.clone());
            Ok(RunOutcome { report, wall_s: start.elapsed().as_secs_f64(), label })
        })
        .collect()
}

/// Re-runs a session log headlessly: its scenario and controller and its ghosts in lockstep
/// ([`Fleet::replay`], the loop the live session flew), every edit at its step (the ghosts
/// take the shared ones), to where the live session stopped (or on to the scenario's end with
/// `to_end`). The vehicle's outcome comes first, then each ghost's, a ghost with a gain set of
/// its own labelled as the window labels it ([`gain_set_names`](crate::sim::ghost::gain_set_names));
/// every report equals the
/// live session's bit for bit (issues 5 and 6). The vehicles fly together, so each outcome's
/// wall time is the whole replay's.
pub fn replay_session(session: &crate::sim::scenario::SessionFile, to_end: bool) -> Result<Vec<RunOutcome>, Violation> {
    let start = Instant::now();
    let until = (!to_end).then_some(session.end_step);
    let mut fleet = Fleet::new(&session.scenario, session.controller, &session.ghosts)?;
    fleet.replay(&session.edits, until);
    let wall_s = start.elapsed().as_secs_f64();
    // The vehicle on the scenario's gains (and its edits), each ghost named as the window named it.
    let names = crate::sim::ghost::gain_set_names(&session.ghosts);
    let labels = std::iter::once(None).chain(names);
    Ok(fleet.reports().into_iter().zip(labels).map(|(report, label)| RunOutcome { report, wall_s, label }).collect())
}
