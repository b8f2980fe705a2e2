//! `--script FILE`: timed commands, applied by the window when the simulation reaches their
//! time (at frame granularity; the log records the exact step, so a replay is exact).
//!
//! ```toml
//! [[command]]
//! t = 1.0
//! action = "controller"      # pause resume step reset speed controller clear_faults
//! value = "abftsmc-sign"     #   inject_fault set_epsilon set_zeta camera screenshot mode site load
//!                            #   save_log record_log render_video (value: a file, optional)
//!                            #   plot (value: surfaces gains tracking inputs spectrum portrait)
//!                            #   add_ghost remove_ghost (value: a controller)
//!                            #   seek (value: a time in s: the run flies again to it)
//!                            #   freeze unfreeze (the vehicle's traces kept, white, in the plots)
//!                            #   tune (value: a gain or a list, as a tune spec's `free`;
//!                            #     optional budget = candidates) tune_cancel tune_ghost tune_apply
//! ```
//!
//! `tune` ticks the gains in the tune panel and starts a search on the law flying;
//! `tune_ghost` and `tune_apply` wait (the script holds) until the search has ended, then fly
//! its result as a ghost or apply it, as the panel's buttons do.
//!
//! Times are of the run in flight: after a `reset` or a `load` the clock starts again at 0. The
//! file's order of runs is kept: a `reset` or `load` ends a run segment, the commands after it in
//! the file belong to the next run, and commands are sorted by `t` only within their segment.
//! A command written before a `reset`/`load` with a later `t` than it could never run (its run
//! ends first) and is refused. A `load` reads and checks its scenario file when the script is
//! read.
//!
//! Errors name the file, line, column, the key (`command[2].value`) and the rule, like a
//! scenario file's (the same locator); numbers obey the scenario's ranges (`t` that of a time,
//! `set_epsilon` that of `controllers.barrier.<ch>.epsilon`, `speed` [`Speed::RANGE`]).

use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::de::{DeTable, Deserializer};

use crate::files::load_scenario;
use crate::render::CameraPreset;
use crate::runtime::{Command, Speed};
use crate::sim::channels::Rotor;
use crate::sim::control::{ControllerKind, builtins};
use crate::sim::faults::{Fault, FaultShape, FaultSite};
use crate::sim::scenario::bounds::{self, Bound, End};
use crate::sim::scenario::{MAX_FILE_BYTES, Mode, ScenarioError, Violation, located, toml_error};
use crate::sim::simulator::Edit;

/// One action of a script.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// A command for the simulation thread.
    Sim(Command),
    /// ε of every channel (an edit of the gains the window holds).
    SetEpsilon(f64),
    /// ζ (the boundary layer's share of ε) of every channel.
    SetZeta(f64),
    /// Freeze the vehicle's traces (`true`) or drop the frozen ones (issue 17, item 2).
    Freeze(bool),
    /// Jump to this time (s): fly the run again there with its edits, as a replay does
    /// (issue 17, item 2; [`Command::Seek`]).
    Seek(f64),
    /// Switch the camera preset.
    Camera(CameraPreset),
    /// Write a screenshot now.
    Screenshot(PathBuf),
    /// Show one of the plot tabs.
    Plot(crate::ui::plots::PlotTab),
    /// Save the session log now (to this file, or a name with the time).
    SaveLog(Option<PathBuf>),
    /// Start or stop recording the session log continuously.
    RecordLog(Option<PathBuf>),
    /// Render the session so far as a video in the background.
    RenderVideo(Option<PathBuf>),
    /// Fly a ghost of this controller (scenario gains) beside the vehicle.
    AddGhost(ControllerKind),
    /// Stop the first ghost flying this controller.
    RemoveGhost(ControllerKind),
    /// Tick these gains in the tune panel and start a search (this budget, else the panel's).
    Tune {
        /// Entries as in a tune spec's `free` (`controllers.barrier.all.epsilon`).
        entries: Vec<String>,
        /// At most this many candidates.
        budget: Option<usize>,
    },
    /// Stop the search at the end of its generation.
    TuneCancel,
    /// Fly the search's result as a ghost (once it has ended).
    TuneGhost,
    /// Apply the search's result (once it has ended).
    TuneApply,
}

impl Action {
    /// Whether the action ends the run in flight (the next commands belong to a new run).
    fn ends_run(&self) -> bool {
        matches!(self, Action::Sim(Command::Reset | Command::Load(_)))
    }
}

/// A parsed script: actions in the order they run.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Script {
    /// (simulation time of its run (s), action): the runs in file order, each sorted by time.
    pub steps: Vec<(f64, Action)>,
}

/// Why a script was refused: the file, and where known the line, column, key
/// (`command[2].value`) and rule, as for a scenario file.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct ScriptError(pub ScenarioError);

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScript {
    #[serde(default)]
    command: Vec<RawCommand>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCommand {
    t: f64,
    action: String,
    #[serde(default)]
    value: Option<toml::Value>,
    #[serde(default)]
    rotor: Option<i64>,
    #[serde(default)]
    budget: Option<i64>,
}

/// The range of a `speed` factor: [`Speed::RANGE`].
const SPEED: Bound = Bound {
    keys: "a script's speed",
    min: End::Closed(Speed::RANGE.0),
    max: End::Closed(Speed::RANGE.1),
    unit: "",
    why: "the factors the window offers (or \"max\")",
};

/// Read and check a script file (at most 1 MiB, as a scenario file).
pub fn parse_script(path: &Path) -> Result<Script, ScriptError> {
    let name = path.display().to_string();
    let text = crate::files::read_text(path, MAX_FILE_BYTES, "script").map_err(|e| {
        let rule = e.to_string().strip_prefix(&format!("{name}: ")).map(str::to_owned).unwrap_or_else(|| e.to_string());
        ScriptError(ScenarioError { source: name.clone(), line: None, column: None, field: String::new(), rule })
    })?;
    let doc = DeTable::parse(&text).map_err(|e| ScriptError(toml_error(&name, &text, None, &e)))?;
    let root = doc.get_ref();
    let raw = RawScript::deserialize(Deserializer::from(doc.clone()))
        .map_err(|e| ScriptError(toml_error(&name, &text, Some(root), &e)))?;
    let fail = |v: Violation| ScriptError(located(&name, &text, root, v));
    let mut steps = Vec::with_capacity(raw.command.len());
    // The commands of the run in flight: (index in the file, t, action).
    let mut segment: Vec<(usize, f64, Action)> = Vec::new();
    for (i, c) in raw.command.iter().enumerate() {
        let key = |k: &str| format!("command[{i}].{k}");
        bounds::TIME_S.check("t", c.t).map_err(|rule| fail(Violation::new(key("t"), rule)))?;
        let action = to_action(path, c).map_err(|(k, rule)| fail(Violation::new(key(k), rule)))?;
        if action.ends_run() {
            if let Some((j, t, _)) = segment.iter().find(|(_, t, _)| *t > c.t) {
                return Err(fail(Violation::new(
                    format!("command[{j}].t"),
                    format!(
                        "is {t}, after the `{}` of command[{i}] at t = {}, but written before it: that ends \
                         the run first, so this command could never run (times restart at 0 after it; move \
                         the command below it to run in the next run)",
                        c.action, c.t
                    ),
                )));
            }
            segment.push((i, c.t, action));
            flush(&mut segment, &mut steps);
        } else {
            segment.push((i, c.t, action));
        }
    }
    flush(&mut segment, &mut steps);
    Ok(Script { steps })
}

/// Moves one run's commands into `steps`, sorted by time (stable: equal times keep file order;
/// a closing `reset`/`load` has the largest time of its segment, so it stays last).
fn flush(segment: &mut Vec<(usize, f64, Action)>, steps: &mut Vec<(f64, Action)>) {
    segment.sort_by(|a, b| a.1.total_cmp(&b.1));
    steps.extend(segment.drain(..).map(|(_, t, a)| (t, a)));
}

/// The action of one command, or the key (`value`, `rotor`) and the rule it breaks.
fn to_action(path: &Path, c: &RawCommand) -> Result<Action, (&'static str, String)> {
    let num = || c.value.as_ref().and_then(|v| v.as_float().or(v.as_integer().map(|i| i as f64)));
    let text = || c.value.as_ref().and_then(|v| v.as_str().map(str::to_owned));
    let value = |rule: String| ("value", format!("`{}` takes {rule}", c.action));
    Ok(match c.action.as_str() {
        "pause" => Action::Sim(Command::Pause),
        "resume" => Action::Sim(Command::Resume),
        "step" => Action::Sim(Command::Step),
        "reset" => Action::Sim(Command::Reset),
        "freeze" => Action::Freeze(true),
        "unfreeze" => Action::Freeze(false),
        "seek" => {
            let t = num().ok_or_else(|| value("a time in seconds".to_string()))?;
            bounds::TIME_S.check("value", t).map_err(|rule| value(format!("a time in seconds: {rule}")))?;
            Action::Seek(t)
        }
        "clear_faults" => Action::Sim(Command::Edit(Edit::ClearFaults)),
        "speed" => match (num(), text().as_deref()) {
            (Some(f), _) => {
                SPEED.check("value", f).map_err(|rule| value(format!("a factor or \"max\": {rule}")))?;
                Action::Sim(Command::SetSpeed(Speed::Factor(f)))
            }
            (_, Some("max")) => Action::Sim(Command::SetSpeed(Speed::Max)),
            _ => return Err(value(format!("a factor {} or \"max\"", SPEED.inequality("value")))),
        },
        "controller" | "add_ghost" | "remove_ghost" => {
            let name = text().unwrap_or_default();
            let k = ControllerKind::from_name(&name).ok_or_else(|| {
                let known: Vec<&str> = ControllerKind::names();
                value(format!("a controller; unknown controller `{name}` (known: {})", known.join(", ")))
            })?;
            match c.action.as_str() {
                "add_ghost" => Action::AddGhost(k),
                "remove_ghost" => Action::RemoveGhost(k),
                _ => Action::Sim(Command::Edit(Edit::Controller(k))),
            }
        }
        "inject_fault" => {
            let rotor = c.rotor.ok_or(("rotor", "`inject_fault` needs `rotor` (actuator 1..4)".to_string()))?;
            let actuator = u8::try_from(rotor)
                .ok()
                .and_then(Rotor::new)
                .ok_or(("rotor", format!("must be an actuator number 1..4 (got {rotor})")))?;
            let l = num().ok_or_else(|| value("the effectiveness, a number in [0, 1]".to_string()))?;
            bounds::EFFECTIVENESS.check("value", l).map_err(|rule| value(format!("the effectiveness: {rule}")))?;
            let shape = FaultShape::Step { effectiveness: l };
            Action::Sim(Command::Edit(Edit::InjectFault(Fault { actuator, start_s: c.t, end_s: None, shape })))
        }
        "set_epsilon" => {
            let e = num().ok_or_else(|| value("epsilon, a number".to_string()))?;
            // The barrier's declared ε (builtins' test keeps it declared).
            let eps = builtins::find("barrier", "epsilon");
            eps.map_or(Ok(()), |p| p.spec.check_range(e, p.why))
                .map_err(|rule| value(format!("epsilon, which {rule}")))?;
            Action::SetEpsilon(e)
        }
        "set_zeta" => {
            let z = num().ok_or_else(|| value("zeta, a number".to_string()))?;
            let p = builtins::find("barrier", "zeta_ratio");
            p.map_or(Ok(()), |p| p.spec.check_range(z, p.why)).map_err(|rule| value(format!("zeta, which {rule}")))?;
            Action::SetZeta(z)
        }
        "camera" => {
            let name = text().unwrap_or_default();
            Action::Camera(CameraPreset::from_name(&name).ok_or_else(|| value("chase, top, side or free".into()))?)
        }
        "mode" => match text().as_deref() {
            Some("position") => Action::Sim(Command::Edit(Edit::Mode(Mode::Position))),
            Some("attitude") => Action::Sim(Command::Edit(Edit::Mode(Mode::Attitude))),
            _ => return Err(value("\"position\" or \"attitude\"".into())),
        },
        "site" => match text().as_deref() {
            Some("rotor") => Action::Sim(Command::Edit(Edit::Site(FaultSite::Rotor))),
            Some("channel") => Action::Sim(Command::Edit(Edit::Site(FaultSite::Channel))),
            _ => return Err(value("\"rotor\" or \"channel\"".into())),
        },
        "load" => {
            let file = text().ok_or_else(|| value("a scenario file".into()))?;
            // Relative to the script's folder, as a user writing the script expects.
            let file = path.parent().map_or_else(|| PathBuf::from(&file), |d| d.join(&file));
            let s = load_scenario(&file).map_err(|e| value(format!("a scenario file: {e}")))?;
            Action::Sim(Command::Load(Box::new(s)))
        }
        "plot" => {
            let name = text().unwrap_or_default();
            Action::Plot(
                crate::ui::plots::PlotTab::from_name(&name)
                    .ok_or_else(|| value("surfaces, gains, tracking, inputs, spectrum or portrait".into()))?,
            )
        }
        "save_log" => Action::SaveLog(text().map(PathBuf::from)),
        "record_log" => Action::RecordLog(text().map(PathBuf::from)),
        "render_video" => Action::RenderVideo(text().map(PathBuf::from)),
        "tune" => tune_action(c)?,
        "tune_cancel" => Action::TuneCancel,
        "tune_ghost" => Action::TuneGhost,
        "tune_apply" => Action::TuneApply,
        "screenshot" => Action::Screenshot(PathBuf::from(text().ok_or_else(|| value("a file name".into()))?)),
        other => return Err(("action", format!("unknown action `{other}`"))),
    })
}

/// A `tune` command: its entries (each a parameter of some law: which one flies is known only
/// when it runs) and its budget.
fn tune_action(c: &RawCommand) -> Result<Action, (&'static str, String)> {
    let rule = "`tune` takes a gain or a list of gains, as a tune spec's `free` (controllers.barrier.all.epsilon)";
    let entries: Vec<String> = match &c.value {
        Some(toml::Value::String(e)) => vec![e.clone()],
        Some(toml::Value::Array(a)) => {
            a.iter().map(|v| v.as_str().map(str::to_owned)).collect::<Option<_>>().unwrap_or_default()
        }
        _ => Vec::new(),
    };
    if entries.is_empty() {
        return Err(("value", rule.into()));
    }
    for e in &entries {
        let mut known = ControllerKind::names().into_iter().filter_map(ControllerKind::from_name);
        if !known.any(|k| crate::tune::params::expand(k, e).is_ok()) {
            return Err(("value", format!("{rule}; `{e}` is no parameter of any controller")));
        }
    }
    let max = crate::ui::tune::MAX_BUDGET as i64;
    let budget = match c.budget {
        None => None,
        Some(b) if (2..=max).contains(&b) => Some(b as usize),
        Some(b) => return Err(("budget", format!("must be a whole number of candidates in [2, {max}] (got {b})"))),
    };
    Ok(Action::Tune { entries, budget })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_segment_is_sorted_by_time_and_its_reset_stays_last() {
        let mut steps = Vec::new();
        let mut segment = vec![
            (0, 2.0, Action::Sim(Command::Pause)),
            (1, 1.0, Action::Sim(Command::Step)),
            (2, 2.0, Action::Sim(Command::Reset)),
        ];
        flush(&mut segment, &mut steps);
        let order: Vec<f64> = steps.iter().map(|(t, _)| *t).collect();
        assert_eq!(order, [1.0, 2.0, 2.0]);
        assert_eq!(steps[2].1, Action::Sim(Command::Reset));
        assert!(segment.is_empty());
    }
}
