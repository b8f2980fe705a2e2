//! Reading a lesson file: the keys, their rules, and the errors that name the file, line,
//! column, key (`step[2].tab`) and rule, as a scenario file's do.

use std::path::Path;

use serde::Deserialize;
use toml::Value;
use toml::de::{DeTable, Deserializer};

use super::{Lesson, Setup, Step, builtin};
use crate::render::CameraPreset;
use crate::runtime::Speed;
use crate::sim::channels::Rotor;
use crate::sim::control::{ControllerKind, builtins};
use crate::sim::scenario::bounds::{self, Bound, End};
use crate::sim::scenario::{Scenario, ScenarioError, Violation, located, parse_scenario, toml_error};
use crate::ui::plots::PlotTab;

/// The most steps a lesson may have.
pub const MAX_STEPS: usize = 64;
/// The most characters of one caption (two sentences fit in far fewer).
pub const MAX_CAPTION_CHARS: usize = 400;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLesson {
    name: Option<String>,
    title: String,
    scenario: String,
    #[serde(default)]
    step: Vec<RawStep>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStep {
    caption: String,
    seconds: f64,
    scenario: Option<String>,
    controller: Option<String>,
    ghosts: Option<Vec<String>>,
    tab: Option<String>,
    camera: Option<String>,
    speed: Option<Value>,
    seek: Option<f64>,
    epsilon: Option<f64>,
    zeta: Option<f64>,
    fault: Option<RawFault>,
    freeze: Option<bool>,
    pause: Option<bool>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFault {
    rotor: i64,
    effectiveness: f64,
}

/// How long a step may last under `--auto` (simulated s).
const SECONDS: Bound = Bound {
    keys: "a lesson step's seconds",
    min: End::Open(0.0),
    max: End::Closed(600.0),
    unit: " s",
    why: "a step of a ten-minute lesson",
};

/// The speed factors the window offers.
const SPEED: Bound = Bound {
    keys: "a lesson step's speed",
    min: End::Closed(Speed::RANGE.0),
    max: End::Closed(Speed::RANGE.1),
    unit: "",
    why: "the factors the window offers (or \"max\")",
};

/// Parse and check the lesson `text` read from `source`; scenario names that are not built in
/// are files relative to `dir` (the lesson file's folder).
pub fn parse(source: &str, text: &str, dir: Option<&Path>) -> Result<Lesson, ScenarioError> {
    let doc = DeTable::parse(text).map_err(|e| toml_error(source, text, None, &e))?;
    let root = doc.get_ref();
    let raw = RawLesson::deserialize(Deserializer::from(doc.clone()))
        .map_err(|e| toml_error(source, text, Some(root), &e))?;
    let fail = |v: Violation| located(source, text, root, v);
    let scenario = scenario_named(&raw.scenario, dir).map_err(|rule| fail(Violation::new("scenario", rule)))?;
    if raw.step.is_empty() || raw.step.len() > MAX_STEPS {
        return Err(fail(Violation::new(
            "step",
            format!("a lesson has 1 to {MAX_STEPS} steps (got {})", raw.step.len()),
        )));
    }
    let mut steps = Vec::with_capacity(raw.step.len());
    for (i, s) in raw.step.iter().enumerate() {
        steps.push(step(s, dir).map_err(|(k, rule)| fail(Violation::new(format!("step[{i}].{k}"), rule)))?);
    }
    let name = raw.name.clone().unwrap_or_else(|| {
        Path::new(source).file_stem().map_or_else(|| "lesson".into(), |s| s.to_string_lossy().into_owned())
    });
    Ok(Lesson { name, title: raw.title, scenario, steps })
}

/// A built-in scenario by name, or a scenario file relative to `dir`; the rule broken if not.
fn scenario_named(name: &str, dir: Option<&Path>) -> Result<Scenario, String> {
    if let Some(text) = builtin::scenario_text(name) {
        return parse_scenario(&format!("{name}.toml (built in)"), text).map_err(|e| e.to_string());
    }
    let path = dir.map_or_else(|| Path::new(name).to_path_buf(), |d| d.join(name));
    crate::files::load_scenario(&path).map_err(|e| {
        format!("is neither a built-in scenario ({}) nor a scenario file: {e}", builtin::SCENARIOS.join(", "))
    })
}

/// One step, or the key (relative to the step) and the rule it breaks.
fn step(s: &RawStep, dir: Option<&Path>) -> Result<Step, (String, String)> {
    let err = |k: &str, rule: String| (k.to_string(), rule);
    let chars = s.caption.chars().count();
    if s.caption.trim().is_empty() || chars > MAX_CAPTION_CHARS {
        return Err(err("caption", format!("one or two sentences, 1 to {MAX_CAPTION_CHARS} characters (got {chars})")));
    }
    SECONDS.check("seconds", s.seconds).map_err(|rule| err("seconds", rule))?;
    let load = match &s.scenario {
        Some(n) => Some(Box::new(scenario_named(n, dir).map_err(|rule| err("scenario", rule))?)),
        None => None,
    };
    let kind = |k: &str, name: &str| {
        ControllerKind::from_name(name)
            .ok_or_else(|| err(k, format!("`{name}` is not a controller (quadlab controllers lists them)")))
    };
    let ghosts = match &s.ghosts {
        Some(g) if g.len() > 5 => {
            return Err(err("ghosts", format!("at most 5 ghosts fly beside the vehicle (got {})", g.len())));
        }
        Some(g) => Some(g.iter().map(|n| kind("ghosts", n)).collect::<Result<Vec<_>, _>>()?),
        None => None,
    };
    let fault_now = match &s.fault {
        Some(f) => {
            let rotor = u8::try_from(f.rotor)
                .ok()
                .and_then(Rotor::new)
                .ok_or_else(|| err("fault.rotor", format!("must be a rotor number 1..4 (got {})", f.rotor)))?;
            bounds::EFFECTIVENESS
                .check("effectiveness", f.effectiveness)
                .map_err(|rule| err("fault.effectiveness", rule))?;
            Some((rotor, f.effectiveness))
        }
        None => None,
    };
    let mut setup = Setup { freeze: s.freeze, pause: s.pause, ..Setup::default() };
    if let Some(t) = s.seek {
        bounds::TIME_S.check("seek", t).map_err(|rule| err("seek", rule))?;
        setup.seek_s = Some(t);
    }
    if let Some(name) = &s.controller {
        setup.controller = Some(kind("controller", name)?);
    }
    for (key, declared, v) in [("epsilon", "epsilon", s.epsilon), ("zeta", "zeta_ratio", s.zeta)] {
        let Some(v) = v else { continue };
        if let Some(p) = builtins::find("barrier", declared) {
            p.spec.check_range(v, p.why).map_err(|rule| err(key, format!("{key} on every channel {rule}")))?;
        }
    }
    (setup.epsilon, setup.zeta) = (s.epsilon, s.zeta);
    if let Some(name) = &s.tab {
        let tab = PlotTab::from_name(name)
            .ok_or_else(|| err("tab", format!("one of {}", PlotTab::ALL.map(|(_, n)| n).join(", "))))?;
        setup.tab = Some(tab);
    }
    if let Some(name) = &s.camera {
        setup.camera =
            Some(CameraPreset::from_name(name).ok_or_else(|| err("camera", "chase, top, side or free".into()))?);
    }
    if let Some(v) = &s.speed {
        setup.speed = Some(match (v.as_float().or(v.as_integer().map(|i| i as f64)), v.as_str()) {
            (Some(f), _) => {
                SPEED.check("speed", f).map_err(|rule| err("speed", format!("a factor or \"max\": {rule}")))?;
                Speed::Factor(f)
            }
            (_, Some("max")) => Speed::Max,
            _ => return Err(err("speed", format!("a factor {} or \"max\"", SPEED.inequality("speed")))),
        });
    }
    Ok(Step { caption: s.caption.clone(), seconds: s.seconds, load, ghosts, fault_now, setup })
}

#[cfg(test)]
mod tests;
