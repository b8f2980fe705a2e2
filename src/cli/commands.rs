//! The commands that print text: the window (no subcommand), `check`, `controllers`,
//! `simulate`, `compare` and `replay`, and what they share (the scenario with its overrides, the printed indices,
//! the signal handlers).

#[cfg_attr(not(feature = "gui"), allow(unused_imports))] // WindowArgs: the window
use super::args::{CheckArgs, CompareArgs, OverrideArgs, ReplayArgs, SimulateArgs, WindowArgs};
use super::failure::{Failure, out, outln};
use crate::batch::format::exact;
use crate::batch::gain_sets::{GainSetError, flights};
use crate::batch::json::{CompareJson, RunJson};
use crate::batch::table::{Style, comparison};
use crate::batch::{RunOutcome, compare_flights, replay_session, simulate as fly, simulate_to_csv};
use crate::files::{LoadError, load_scenario, load_session};
#[cfg(feature = "gui")]
use crate::render::GpuError;
use crate::sim::control::ControllerKind;
use crate::sim::scenario::{Scenario, builtin_default};
use anyhow::Context;
use std::path::PathBuf;

/// A CSV with more rows than this gets a warning with its estimated size.
const LARGE_CSV_ROWS: u64 = 10_000_000;
/// A typical CSV row (45 numbers) in bytes, for that estimate.
const APPROX_CSV_ROW_BYTES: u64 = 750;

#[cfg(feature = "gui")]
/// No subcommand: open the window on the scenario (paper scenario 1 when left out).
pub fn window(w: WindowArgs) -> Result<(), Failure> {
    open_window(w, None)
}

#[cfg(feature = "gui")]
/// `lesson`: open the window on a lesson's scenario, stepping through the lesson.
pub fn lesson(a: super::args::LessonArgs) -> Result<(), Failure> {
    if let Some(p) = &a.window.scenario {
        return Err(Failure::InvalidFlag(format!("{}: a lesson names its own scenario", p.display())));
    }
    let lesson = crate::lesson::load(&a.lesson).map_err(|e| Failure::InvalidFlag(e.to_string()))?;
    open_window(a.window, Some((lesson, a.auto)))
}

#[cfg(feature = "gui")]
/// The window on `w`'s scenario, or on `lesson`'s.
fn open_window(w: WindowArgs, lesson: Option<(crate::lesson::Lesson, bool)>) -> Result<(), Failure> {
    let scenario = match (&lesson, &w.scenario) {
        (Some((l, _)), _) => l.scenario.clone(),
        (None, Some(p)) => load_scenario(p)?,
        (None, None) => builtin_default().map_err(LoadError::from)?,
    };
    let script = match &w.script {
        Some(p) => Some(crate::app::parse_script(p).map_err(|e| Failure::InvalidFlag(e.to_string()))?),
        None => None,
    };
    if !(w.fps.is_finite() && w.fps >= 1.0) {
        return Err(Failure::InvalidFlag(format!("--fps {}: must be at least 1 frame per second", w.fps)));
    }
    if let Some(x) = w.ui_scale {
        super::values::check_ui_scale(x).map_err(Failure::InvalidFlag)?;
    }
    let sweep = match &w.sweep {
        Some(dir) => {
            Some(crate::app::robustness::open_sweep(dir).map_err(|e| Failure::InvalidFlag(format!("--sweep: {e}")))?)
        }
        None => None,
    };
    let options = crate::app::AppOptions {
        scenario,
        frames: w.frames,
        screenshot: w.screenshot,
        script,
        max_fps: w.fps,
        size: w.size,
        scenario_path: w.scenario.clone(),
        sweep,
        ui_scale: w.ui_scale,
        present: w.present,
        paused: w.paused,
        lesson,
    };
    crate::app::run(options).map_err(|e| match e {
        crate::app::AppError::Interrupted => Failure::Interrupted(e.to_string()),
        crate::app::AppError::Gpu(g @ GpuError::Size { .. }) => Failure::InvalidFlag(format!("--size: {g}")),
        _ => Failure::Other(anyhow::anyhow!("{e}")),
    })?;
    Ok(())
}

/// `controllers`: every controller with its parameters.
pub fn controllers() -> Result<(), Failure> {
    out!("{}", crate::sim::control::listing::listing());
    Ok(())
}

/// `check`: validate a scenario file and print what it sets up, and the gains it will fly.
pub fn check(a: CheckArgs) -> Result<(), Failure> {
    let s = load_scenario(&a.scenario)?;
    outln!(
        "{}: ok: `{}`, {} mode, {} site, {} fault(s), T = {} s, h = {} s ({} steps), controller {}",
        a.scenario.display(),
        s.name,
        s.mode.name(),
        s.site.name(),
        s.faults.len(),
        exact(s.duration_s),
        exact(s.h_s),
        s.steps(),
        s.controller
    );
    out!("gains {} flies:\n{}", s.controller, crate::sim::control::listing::flown_text(s.controller, &s.gains));
    Ok(())
}

/// `simulate`: fly one controller and print its indices; with `--csv`, stream the time series.
pub fn simulate(a: SimulateArgs) -> Result<(), Failure> {
    let SimulateArgs { scenario, controller, csv, every, json, overrides } = a;
    let s = scenario_of(scenario.as_ref(), &overrides)?;
    let kind = controller.unwrap_or(s.controller);
    let outcome = match &csv {
        Some(path) => {
            let signals = signals()?;
            let warn = |rows| {
                if rows > LARGE_CSV_ROWS {
                    log::warn!(
                        "{} will have {rows} rows (about {} GB); --every sets the spacing",
                        path.display(),
                        rows * APPROX_CSV_ROW_BYTES / 1_000_000_000
                    );
                }
            };
            simulate_to_csv(&s, kind, path, every, warn, signals.flag()).map_err(|e| {
                if e.broken_pipe() {
                    Failure::BrokenPipe
                } else if e.interrupted() {
                    Failure::Interrupted(format!("{}: interrupted: nothing written", path.display()))
                } else {
                    Failure::Other(anyhow::anyhow!("{e}"))
                }
            })?
        }
        None => fly(&s, kind, None).context("running the simulation")?,
    };
    // With `--csv -` standard output holds the CSV alone: the indices go to stderr.
    print_outcome(&s, &outcome, json, csv.as_deref() == Some(std::path::Path::new("-")))
}

/// `compare`: fly several controllers in parallel and print the comparison.
pub fn compare(a: CompareArgs) -> Result<(), Failure> {
    let CompareArgs { scenario, controllers, gains, json, markdown, overrides } = a;
    let s = scenario_of(scenario.as_ref(), &overrides)?;
    let kinds = controllers.map_or_else(|| ControllerKind::ALL.to_vec(), |c| c.0);
    let rows = flights(&s, &kinds, &gains).map_err(|e| match &e {
        GainSetError::File { source, .. } if matches!(**source, LoadError::Io { .. }) => {
            Failure::Other(anyhow::anyhow!("{e}"))
        }
        _ => Failure::InvalidFlag(e.to_string()),
    })?;
    let outcomes = compare_flights(&s, &rows).map_err(|v| anyhow::anyhow!("{v}"))?;
    if json {
        print_json(&CompareJson { scenario: s.name.clone(), runs: outcomes.iter().map(RunJson::of).collect() })?;
    } else {
        let style = if markdown { Style::Markdown } else { Style::Plain };
        out!("{}", comparison(style, &s, &outcomes));
    }
    Ok(())
}

/// `replay`: re-run a session log headlessly and print its indices, as `simulate` does.
pub fn replay(a: ReplayArgs) -> Result<(), Failure> {
    let ReplayArgs { log, json, to_end } = a;
    let session = load_session(&log)?;
    let outcomes = replay_session(&session, to_end).map_err(|v| anyhow::anyhow!("{v}"))?;
    match outcomes.as_slice() {
        [one] => print_outcome(&session.scenario, one, json, false)?,
        // With ghosts: the comparison, as `compare` prints it, the vehicle first.
        all => {
            if json {
                print_json(&CompareJson {
                    scenario: session.scenario.name.clone(),
                    runs: all.iter().map(RunJson::of).collect(),
                })?;
            } else {
                out!("{}", comparison(Style::Plain, &session.scenario, all));
            }
        }
    }
    Ok(())
}

/// The scenario at `path` (paper scenario 1 when left out) with the command line's overrides.
pub fn scenario_of(path: Option<&PathBuf>, o: &OverrideArgs) -> Result<Scenario, Failure> {
    let mut s = match path {
        Some(p) => load_scenario(p)?,
        None => builtin_default().map_err(LoadError::from)?,
    };
    o.overrides().apply(&mut s)?;
    Ok(s)
}

fn print_json<T: serde::Serialize>(v: &T) -> Result<(), Failure> {
    outln!("{}", serde_json::to_string_pretty(v).context("serialising the result")?);
    Ok(())
}

/// The indices of one run, as `simulate` prints them (a table, or JSON).
/// `to_stderr`: standard output holds something else (`simulate --csv -`).
fn print_outcome(s: &Scenario, outcome: &RunOutcome, json: bool, to_stderr: bool) -> Result<(), Failure> {
    let text = if json {
        format!("{}\n", serde_json::to_string_pretty(&RunJson::of(outcome)).context("serialising the result")?)
    } else {
        format!(
            "{}\n{} steps in {:.3} s ({:.2} million steps/s)\n",
            comparison(Style::Plain, s, std::slice::from_ref(outcome)),
            outcome.report.steps,
            outcome.wall_s,
            outcome.report.steps as f64 / outcome.wall_s.max(1e-9) / 1e6
        )
    };
    if to_stderr {
        eprint!("{text}");
    } else {
        out!("{text}");
    }
    if let Some(l) = outcome.report.lost_control {
        eprintln!("{}: lost control at t = {:.4} s: {}", outcome.report.controller, l.t_fail_s, l.reason);
    }
    Ok(())
}

/// The SIGINT, SIGTERM and SIGHUP handlers ([`crate::signals`]), for a command that stops
/// cleanly when one arrives.
pub fn signals() -> Result<&'static crate::signals::Signals, Failure> {
    Ok(crate::signals::install().context("installing the signal handlers")?)
}
