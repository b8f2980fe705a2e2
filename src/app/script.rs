//! `--script FILE`: timed commands, applied by the window when the simulation reaches their
//! time (at frame granularity; the log records the exact step, so a replay is exact).
//!
//! ```toml
//! [[command]]
//! t = 1.0
//! action = "controller"      # pause resume step reset speed controller clear_faults
//! value = "abftsmc-sign"     #   inject_fault set_epsilon camera screenshot mode site load
//!                            #   save_log record_log render_video (value: a file, optional)
//!                            #   plot (value: surfaces gains tracking inputs spectrum portrait)
//!                            #   add_ghost remove_ghost (value: a controller)
//! ```
//!
//! Times are of the run in flight: after a `reset` or a `load` the clock starts again at 0.
//! A `load` reads and checks its scenario file when the script is read.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::batch::load_scenario;
use crate::render::CameraPreset;
use crate::runtime::{Command, Speed};
use crate::sim::channels::Rotor;
use crate::sim::control::ControllerKind;
use crate::sim::faults::{Fault, FaultShape, FaultSite};
use crate::sim::scenario::Mode;
use crate::sim::simulator::Edit;

/// One action of a script.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// A command for the simulation thread.
    Sim(Command),
    /// ε of every channel (an edit of the gains the window holds).
    SetEpsilon(f64),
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
}

/// A parsed script: actions in time order.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Script {
    /// (simulation time (s), action), sorted by time.
    pub steps: Vec<(f64, Action)>,
}

/// Why a script was refused.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {message}")]
pub struct ScriptError {
    /// The file.
    pub path: String,
    /// What is wrong, naming the command and field.
    pub message: String,
}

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
    rotor: Option<u8>,
}

/// Read and check a script file.
pub fn parse_script(path: &Path) -> Result<Script, ScriptError> {
    let fail = |message: String| ScriptError { path: path.display().to_string(), message };
    let text = std::fs::read_to_string(path).map_err(|e| fail(format!("cannot read: {e}")))?;
    let raw: RawScript = toml::from_str(&text).map_err(|e| fail(e.to_string()))?;
    let mut steps = Vec::new();
    for (i, c) in raw.command.iter().enumerate() {
        let at = |m: &str| fail(format!("command[{i}] ({}): {m}", c.action));
        if !c.t.is_finite() || c.t < 0.0 {
            return Err(at("field `t`: must be a finite time >= 0 s"));
        }
        let num = || c.value.as_ref().and_then(|v| v.as_float().or(v.as_integer().map(|i| i as f64)));
        let text = || c.value.as_ref().and_then(|v| v.as_str().map(str::to_owned));
        let action = match c.action.as_str() {
            "pause" => Action::Sim(Command::Pause),
            "resume" => Action::Sim(Command::Resume),
            "step" => Action::Sim(Command::Step),
            "reset" => Action::Sim(Command::Reset),
            "clear_faults" => Action::Sim(Command::Edit(Edit::ClearFaults)),
            "speed" => match (num(), text().as_deref()) {
                (Some(f), _) if f > 0.0 => Action::Sim(Command::SetSpeed(Speed::Factor(f).clamped())),
                (_, Some("max")) => Action::Sim(Command::SetSpeed(Speed::Max)),
                _ => return Err(at("field `value`: a factor 0.1..100 or \"max\"")),
            },
            "controller" | "add_ghost" | "remove_ghost" => {
                let name = text().unwrap_or_default();
                let k = ControllerKind::from_name(&name)
                    .ok_or_else(|| at(&format!("field `value`: unknown controller `{name}`")))?;
                match c.action.as_str() {
                    "add_ghost" => Action::AddGhost(k),
                    "remove_ghost" => Action::RemoveGhost(k),
                    _ => Action::Sim(Command::Edit(Edit::Controller(k))),
                }
            }
            "inject_fault" => {
                let rotor = c.rotor.and_then(Rotor::new).ok_or_else(|| at("field `rotor`: 1..4"))?;
                let l = num()
                    .filter(|l| (0.0..=1.0).contains(l))
                    .ok_or_else(|| at("field `value`: effectiveness in [0, 1]"))?;
                Action::Sim(Command::Edit(Edit::InjectFault(Fault {
                    actuator: rotor,
                    start_s: c.t,
                    end_s: None,
                    shape: FaultShape::Step { effectiveness: l },
                })))
            }
            "set_epsilon" => {
                Action::SetEpsilon(num().filter(|e| *e > 0.0).ok_or_else(|| at("field `value`: epsilon > 0"))?)
            }
            "camera" => {
                let name = text().unwrap_or_default();
                Action::Camera(
                    CameraPreset::from_name(&name).ok_or_else(|| at("field `value`: chase, top, side or free"))?,
                )
            }
            "mode" => match text().as_deref() {
                Some("position") => Action::Sim(Command::Edit(Edit::Mode(Mode::Position))),
                Some("attitude") => Action::Sim(Command::Edit(Edit::Mode(Mode::Attitude))),
                _ => return Err(at("field `value`: \"position\" or \"attitude\"")),
            },
            "site" => match text().as_deref() {
                Some("rotor") => Action::Sim(Command::Edit(Edit::Site(FaultSite::Rotor))),
                Some("channel") => Action::Sim(Command::Edit(Edit::Site(FaultSite::Channel))),
                _ => return Err(at("field `value`: \"rotor\" or \"channel\"")),
            },
            "load" => {
                let file = text().ok_or_else(|| at("field `value`: a scenario file"))?;
                // Relative to the script's folder, as a user writing the script expects.
                let file = path.parent().map_or_else(|| PathBuf::from(&file), |d| d.join(&file));
                let s = load_scenario(&file).map_err(|e| at(&format!("field `value`: {e}")))?;
                Action::Sim(Command::Load(Box::new(s)))
            }
            "plot" => {
                let name = text().unwrap_or_default();
                Action::Plot(
                    crate::ui::plots::PlotTab::from_name(&name)
                        .ok_or_else(|| at("field `value`: surfaces, gains, tracking, inputs, spectrum or portrait"))?,
                )
            }
            "save_log" => Action::SaveLog(text().map(PathBuf::from)),
            "record_log" => Action::RecordLog(text().map(PathBuf::from)),
            "render_video" => Action::RenderVideo(text().map(PathBuf::from)),
            "screenshot" => Action::Screenshot(PathBuf::from(text().ok_or_else(|| at("field `value`: a file name"))?)),
            other => return Err(at(&format!("unknown action `{other}`"))),
        };
        steps.push((c.t, action));
    }
    steps.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(Script { steps })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Script, ScriptError> {
        let dir = std::env::temp_dir().join(format!("quadlab-script-{}", std::process::id()));
        let _ = std::fs::create_dir_all(&dir);
        let p = dir.join(format!("s{}.toml", text.len()));
        std::fs::write(&p, text).map_err(|e| ScriptError { path: p.display().to_string(), message: e.to_string() })?;
        parse_script(&p)
    }

    #[test]
    fn a_script_is_sorted_by_time() {
        let s = parse(
            "[[command]]\nt = 2.0\naction = \"pause\"\n[[command]]\nt = 1.0\naction = \"controller\"\nvalue = \"pid\"\n",
        );
        let s = s.unwrap_or_default();
        assert_eq!(s.steps.len(), 2);
        assert_eq!(s.steps[0], (1.0, Action::Sim(Command::Edit(Edit::Controller(ControllerKind::Pid)))));
    }

    #[test]
    fn bad_scripts_name_the_command_and_the_field() {
        for (text, needle) in [
            ("[[command]]\nt = -1.0\naction = \"pause\"\n", "command[0] (pause): field `t`"),
            ("[[command]]\nt = 1.0\naction = \"fly\"\n", "unknown action `fly`"),
            ("[[command]]\nt = 1.0\naction = \"controller\"\nvalue = \"lqr\"\n", "unknown controller `lqr`"),
            ("[[command]]\nt = 1.0\naction = \"add_ghost\"\n", "command[0] (add_ghost): field `value`"),
            ("[[command]]\nt = 1.0\naction = \"inject_fault\"\nvalue = 0.5\n", "field `rotor`"),
            ("[[command]]\nt = 1.0\naction = \"pause\"\nextra = 1\n", "unknown field"),
            ("[[command]]\nt = 1.0\naction = \"mode\"\nvalue = \"hover\"\n", "command[0] (mode): field `value`"),
            ("[[command]]\nt = 1.0\naction = \"site\"\n", "command[0] (site): field `value`"),
            ("[[command]]\nt = 1.0\naction = \"load\"\nvalue = \"nowhere.toml\"\n", "nowhere.toml: cannot read"),
        ] {
            let e = parse(text).err().map(|e| e.to_string()).unwrap_or_default();
            assert!(e.contains(needle), "{text}: {e}");
        }
    }
}
