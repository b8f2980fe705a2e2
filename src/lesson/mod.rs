//! Lessons (issue 17, item 1): ten-minute demonstrations as steps. A step sets up the run
//! (scenario, controller, ghosts, tab, camera, speed, a jump to a time, ε and ζ on every
//! channel, a fault) and shows a caption of one or two sentences on screen; the teacher moves
//! on with the arrow keys or the buttons, or `--auto` moves on after each step's `seconds` of
//! flight. Three are built in ([`builtin`]), embedded in the binary and shipped as commented
//! files under `scenarios/lessons/` to copy and change; `quadlab lesson FILE.toml` flies a
//! teacher's own.
//!
//! [`spec`] reads a lesson file (errors name the file, line, column, key and rule, as for a
//! scenario); the window steps through it (`app::lesson_run`) and `record --lesson` plays it
//! into a video (`headless::record::lesson`). A step is plain data ([`Setup`]): each of them
//! carries it out its own way.

pub mod builtin;
pub mod spec;

use crate::sim::channels::Rotor;
use crate::sim::control::ControllerKind;
use crate::sim::scenario::Scenario;

/// A lesson, read and checked.
#[derive(Clone, Debug)]
pub struct Lesson {
    /// Its name (`chattering`, or the file's stem).
    pub name: String,
    /// The line shown over its captions.
    pub title: String,
    /// The scenario it starts on.
    pub scenario: Scenario,
    /// Its steps, in order (at least one).
    pub steps: Vec<Step>,
}

/// One step of a lesson.
#[derive(Clone, Debug)]
pub struct Step {
    /// What the screen says (one or two sentences).
    pub caption: String,
    /// How long `--auto` shows it: simulated seconds of flight.
    pub seconds: f64,
    /// A scenario to fly from t = 0 first.
    pub load: Option<Box<Scenario>>,
    /// The ghosts flying beside the vehicle from this step on (others are removed).
    pub ghosts: Option<Vec<ControllerKind>>,
    /// A fault injected when the step begins: the rotor and its effectiveness.
    pub fault_now: Option<(Rotor, f64)>,
    /// The rest of the set-up.
    pub setup: Setup,
}

/// A step's set-up as plain data (all optional: what a step does not name stays as it is).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Setup {
    /// Jump to this time first (s).
    pub seek_s: Option<f64>,
    /// Switch the vehicle to this controller.
    pub controller: Option<ControllerKind>,
    /// ε on every channel.
    pub epsilon: Option<f64>,
    /// ζ on every channel.
    pub zeta: Option<f64>,
    /// The plot tab.
    pub tab: Option<crate::ui::plots::PlotTab>,
    /// The camera preset.
    pub camera: Option<crate::render::CameraPreset>,
    /// The pace.
    pub speed: Option<crate::runtime::Speed>,
    /// Freeze the vehicle's traces (`true`) or drop the frozen ones.
    pub freeze: Option<bool>,
    /// Pause (`true`) or resume the flight.
    pub pause: Option<bool>,
}

impl Step {
    /// The plot tab the step shows, if it sets one.
    pub fn tab(&self) -> Option<crate::ui::plots::PlotTab> {
        self.setup.tab
    }
}

/// Where a lesson is read from: a built-in name, or a file.
pub fn load(name_or_path: &str) -> Result<Lesson, crate::sim::scenario::ScenarioError> {
    match builtin::text(name_or_path) {
        Some(text) => spec::parse(&format!("{name_or_path}.toml (built in)"), text, None),
        None => {
            let path = std::path::Path::new(name_or_path);
            let text = crate::files::read_text(path, crate::sim::scenario::MAX_FILE_BYTES, "lesson").map_err(|e| {
                crate::sim::scenario::ScenarioError {
                    source: name_or_path.to_string(),
                    line: None,
                    column: None,
                    field: String::new(),
                    rule: format!("{e} (built-in lessons: {})", builtin::NAMES.join(", ")),
                }
            })?;
            spec::parse(&path.display().to_string(), &text, path.parent())
        }
    }
}
