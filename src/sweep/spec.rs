//! The sweep spec (issue 14, item 1): a TOML file naming a base scenario, the controllers to fly
//! and either a grid of axes or a Monte-Carlo campaign over key paths of the scenario schema.
//! Read with `deny_unknown_fields`; every error names the file, line, column, field and rule,
//! and an unknown key path names the nearest valid one. Nothing runs before the whole spec is
//! checked.

use super::keys::{KeyPath, nearest, valid_keys};
use super::raw_spec::{RawAxis, RawRandom, RawSpec};
use crate::files::LoadError;
use crate::sim::control::ControllerKind;
use crate::sim::scenario::{
    MAX_FILE_BYTES, PAPER_SCENARIO_1_TOML, Scenario, ScenarioError, Violation, bounds, gains_over, located,
    parse_scenario, scenario_to_toml, toml_error,
};
use serde::Deserialize;
use std::path::Path;
use toml::de::DeTable;
use toml::{Table, Value};

/// The built-in base scenario's name in a spec.
pub const BUILTIN_PAPER_1: &str = "builtin:paper-scenario-1";
/// The index the summary and maps use when the spec names none.
pub const DEFAULT_INDEX: &str = "post_itae_z";
/// At most this many cells (runs per controller) in one sweep.
pub const MAX_CELLS: u64 = 10_000_000;

/// One controller a sweep flies: a law on the cell's gains, or `LAW@LABEL` on `[gains.LABEL]`
/// layered over them.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepController {
    /// The name in `results.csv` (`abftsmc`, `abftsmc@tuned`).
    pub name: String,
    /// The law.
    pub kind: ControllerKind,
    /// The gain set's label and its `[controllers]`-shaped table.
    pub gains: Option<(String, Table)>,
}

/// A distribution of one Monte-Carlo draw.
#[derive(Clone, Debug, PartialEq)]
pub enum Distribution {
    /// Uniform on `[lo, hi)`.
    Uniform(f64, f64),
    /// Normal with mean and standard deviation.
    Normal(f64, f64),
    /// `exp` of a uniform on `[ln lo, ln hi)`.
    LogUniform(f64, f64),
    /// One of the values, each equally likely.
    Choice(Vec<Value>),
}

/// One grid axis: a key path and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Where the values go.
    pub key: KeyPath,
    /// The values, in order.
    pub values: Vec<Value>,
}

/// One random draw of a Monte-Carlo campaign.
#[derive(Clone, Debug, PartialEq)]
pub struct Draw {
    /// Where the value goes.
    pub key: KeyPath,
    /// What it is drawn from.
    pub distribution: Distribution,
}

/// The cells of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub enum Design {
    /// The cartesian product of the axes (the last axis varies fastest).
    Grid(Vec<Axis>),
    /// `samples` cells, cell i drawn from a generator keyed by `seed` and i.
    MonteCarlo {
        /// How many cells.
        samples: u64,
        /// The campaign's seed.
        seed: u64,
        /// The draws of each cell, in order.
        draws: Vec<Draw>,
    },
}

/// A checked sweep spec.
#[derive(Clone, Debug)]
pub struct SweepSpec {
    /// The base scenario, with the spec's `duration_s`.
    pub base: Scenario,
    /// The base scenario's full table (every value explicit), into which cells write.
    pub base_table: Table,
    /// The controllers, in the spec's order (the order of each cell's rows).
    pub controllers: Vec<SweepController>,
    /// The cells.
    pub design: Design,
    /// The index the summary ranks by and the maps colour (a numeric column of
    /// `results.csv`; default `post_itae_z`).
    pub index: String,
}

impl SweepSpec {
    /// How many cells.
    pub fn cell_count(&self) -> u64 {
        match &self.design {
            Design::Grid(axes) => axes.iter().map(|a| a.values.len() as u64).product(),
            Design::MonteCarlo { samples, .. } => *samples,
        }
    }

    /// The key paths of the cells' varied values (the columns after `controller`).
    pub fn keys(&self) -> Vec<&str> {
        match &self.design {
            Design::Grid(axes) => axes.iter().map(|a| a.key.as_str()).collect(),
            Design::MonteCarlo { draws, .. } => draws.iter().map(|d| d.key.as_str()).collect(),
        }
    }
}

/// Reads and checks the spec file at `path`; `base` is resolved relative to its folder.
pub fn load_spec(path: &Path) -> Result<SweepSpec, LoadError> {
    let text = crate::files::read_text(path, MAX_FILE_BYTES, "sweep spec")?;
    Ok(parse_spec(&path.display().to_string(), &text, path.parent().unwrap_or(Path::new(".")))?)
}

/// Parses and checks the spec `text` (named `source` in messages); `dir` is where a relative
/// `base` is found.
pub fn parse_spec(source: &str, text: &str, dir: &Path) -> Result<SweepSpec, ScenarioError> {
    parse_with_base(source, text, |base| load_base(base, dir))
}

/// The spec of a finished sweep's `sweep.toml`: its resolved `[spec]` table (the base written
/// out in full), as [`parse_spec`] would have read it. What the window's robustness view
/// rebuilds a cell's scenario from.
pub fn from_resolved(source: &str, resolved: &Table) -> Result<SweepSpec, ScenarioError> {
    let mut t = resolved.clone();
    let base = t.remove("base").and_then(|b| b.as_table().cloned()).unwrap_or_default();
    if let Some(Value::Table(mc)) = t.get_mut("monte_carlo") {
        for k in ["samples", "seed"] {
            if let Some(n) = mc.get(k).and_then(Value::as_str).and_then(|v| v.parse::<i64>().ok()) {
                mc.insert(k.into(), Value::Integer(n));
            }
        }
    }
    t.insert("base".into(), Value::String("[spec.base]".into()));
    let text = toml::to_string(&t).unwrap_or_default();
    let base_text = toml::to_string(&base).unwrap_or_default();
    parse_with_base(source, &text, |_| {
        parse_scenario(&format!("{source} [spec.base]"), &base_text).map_err(|e| e.to_string())
    })
}

/// [`parse_spec`] with `base` turning the spec's `base` into the scenario.
fn parse_with_base(
    source: &str,
    text: &str,
    base: impl FnOnce(&str) -> Result<Scenario, String>,
) -> Result<SweepSpec, ScenarioError> {
    let doc = DeTable::parse(text).map_err(|e| toml_error(source, text, None, &e))?;
    let raw = RawSpec::deserialize(toml::de::Deserializer::from(doc.clone()))
        .map_err(|e| toml_error(source, text, Some(doc.get_ref()), &e))?;
    let at = |v: Violation| located(source, text, doc.get_ref(), v);
    let file_base = base(&raw.base).map_err(|rule| at(Violation::new("base", rule)))?;
    let mut base = file_base.clone();
    if let Some(d) = raw.duration_s {
        // The base with the new duration is not checked as a whole: a fault it starts after
        // the new end may be moved by an axis. Each cell is checked by every rule.
        bounds::DURATION_S.check("duration_s", d).map_err(|rule| at(Violation::new("duration_s", rule)))?;
        base.duration_s = d;
    }
    let base_table: Table = toml::from_str(&scenario_to_toml(&base))
        .map_err(|e| at(Violation::new("base", format!("cannot be written back: {e}"))))?;
    let controllers = controllers(&raw, &file_base).map_err(at)?;
    let valid = valid_keys(&base_table);
    let key = |field: String, k: &str| -> Result<KeyPath, Violation> {
        let path = KeyPath::parse(k).map_err(|rule| Violation::new(field.clone(), rule))?;
        if valid.iter().any(|v| v == k) {
            return Ok(path);
        }
        let hint = nearest(k, &valid).map_or_else(String::new, |n| format!("; the nearest valid key is `{n}`"));
        Err(Violation::new(field, format!("unknown key path `{k}` in the base scenario{hint}")))
    };
    let design = match (&raw.monte_carlo, raw.axis.is_empty()) {
        (Some(_), false) => {
            return Err(at(Violation::new("monte_carlo", "a spec has [[axis]] or [monte_carlo], not both")));
        }
        (None, true) => {
            return Err(at(Violation::new(
                "axis",
                "is required: [[axis]] tables (a grid) or [monte_carlo] with [[random]] draws",
            )));
        }
        (None, false) => {
            if !raw.random.is_empty() {
                return Err(at(Violation::new("random", "[[random]] draws need [monte_carlo] (samples, seed)")));
            }
            let axes = raw.axis.iter().enumerate().map(|(i, a)| axis(i, a, &key)).collect::<Result<Vec<_>, _>>();
            Design::Grid(axes.map_err(at)?)
        }
        (Some(mc), true) => {
            if mc.samples == 0 || mc.samples > MAX_CELLS {
                return Err(at(Violation::new(
                    "monte_carlo.samples",
                    format!("must satisfy 1 <= samples <= {MAX_CELLS}"),
                )));
            }
            if raw.random.is_empty() {
                return Err(at(Violation::new(
                    "random",
                    "is required with [monte_carlo]: one [[random]] table per drawn key",
                )));
            }
            let draws = raw.random.iter().enumerate().map(|(i, r)| draw(i, r, &key)).collect::<Result<Vec<_>, _>>();
            Design::MonteCarlo { samples: mc.samples, seed: mc.seed, draws: draws.map_err(at)? }
        }
    };
    let index = raw.index.clone().unwrap_or_else(|| DEFAULT_INDEX.to_string());
    let numeric = super::rows::numeric_columns();
    if !numeric.contains(&index) {
        let hint = nearest(&index, &numeric).map_or_else(String::new, |n| format!("; the nearest is `{n}`"));
        return Err(at(Violation::new("index", format!("`{index}` is not a numeric column of results.csv{hint}"))));
    }
    let spec = SweepSpec { base, base_table, controllers, design, index };
    let keys = spec.keys();
    if let Some((i, k)) = keys.iter().enumerate().find(|(i, k)| keys[..*i].contains(k)) {
        let field =
            if matches!(spec.design, Design::Grid(_)) { format!("axis[{i}].key") } else { format!("random[{i}].key") };
        return Err(at(Violation::new(field, format!("sets `{k}`, which an earlier table sets already"))));
    }
    let cells = match &spec.design {
        Design::Grid(axes) => axes.iter().try_fold(1u64, |n, a| n.checked_mul(a.values.len() as u64)),
        Design::MonteCarlo { samples, .. } => Some(*samples),
    };
    if cells.is_none_or(|n| n > MAX_CELLS) {
        return Err(at(Violation::new("axis", format!("the grid has more than {MAX_CELLS} cells"))));
    }
    Ok(spec)
}

/// The base scenario: the built-in paper scenario 1, or a file relative to `dir`.
fn load_base(base: &str, dir: &Path) -> Result<Scenario, String> {
    if base == BUILTIN_PAPER_1 {
        return parse_scenario("paper-scenario-1.toml (built in)", PAPER_SCENARIO_1_TOML).map_err(|e| e.to_string());
    }
    if let Some(other) = base.strip_prefix("builtin:") {
        return Err(format!("unknown built-in scenario `{other}`; the built-in one is `{BUILTIN_PAPER_1}`"));
    }
    crate::files::load_scenario(&dir.join(base)).map_err(|e| format!("cannot be loaded: {e}"))
}

/// The controllers: each a registered name, or `LAW@LABEL` with a `[gains.LABEL]` table; none
/// twice, every gain set flown.
fn controllers(raw: &RawSpec, base: &Scenario) -> Result<Vec<SweepController>, Violation> {
    if raw.controllers.is_empty() {
        return Err(Violation::new(
            "controllers",
            format!("names no controller; expected some of {}", ControllerKind::names().join(", ")),
        ));
    }
    let mut out: Vec<SweepController> = Vec::new();
    for (i, name) in raw.controllers.iter().enumerate() {
        let field = format!("controllers[{i}]");
        let (law, label) = match name.split_once('@') {
            Some((law, label)) => (law, Some(label)),
            None => (name.as_str(), None),
        };
        let kind = ControllerKind::lookup(law).map_err(|rule| Violation::new(field.clone(), rule))?;
        let gains = match label {
            None => None,
            Some(label) => {
                let Some(table) = raw.gains.get(label) else {
                    return Err(Violation::new(
                        field,
                        format!("names the gain set `{label}`, which no [gains.{label}] table defines"),
                    ));
                };
                gains_over(base, table).map_err(|v| rebase(v, &format!("gains.{label}")))?;
                Some((label.to_string(), table.clone()))
            }
        };
        if out.iter().any(|c| c.name == *name) {
            return Err(Violation::new(field, format!("flies `{name}` twice")));
        }
        out.push(SweepController { name: name.clone(), kind, gains });
    }
    if let Some(unused) = raw.gains.keys().find(|l| !out.iter().any(|c| c.gains.as_ref().is_some_and(|(x, _)| x == *l)))
    {
        return Err(Violation::new(
            format!("gains.{unused}"),
            format!("is flown by no controller (name it as LAW@{unused} in controllers)"),
        ));
    }
    Ok(out)
}

/// A gain-set violation (`controllers.barrier.z.rho`) at the spec's table (`gains.LABEL...`).
fn rebase(v: Violation, to: &str) -> Violation {
    let rest = v.field.strip_prefix("controllers").unwrap_or(&v.field);
    Violation::new(format!("{to}{rest}"), v.rule)
}

/// Axis `i`: exactly one of `values`, `linspace`, `logspace`, with at least one value.
fn axis(i: usize, a: &RawAxis, key: &impl Fn(String, &str) -> Result<KeyPath, Violation>) -> Result<Axis, Violation> {
    let field = |k: &str| format!("axis[{i}].{k}");
    let key = key(field("key"), &a.key)?;
    let values = match (&a.values, &a.linspace, &a.logspace) {
        (Some(v), None, None) => v.clone(),
        (None, Some(r), None) => r.points(false).map_err(|rule| Violation::new(field("linspace"), rule))?,
        (None, None, Some(r)) => r.points(true).map_err(|rule| Violation::new(field("logspace"), rule))?,
        _ => return Err(Violation::new(field("values"), "an axis has exactly one of values, linspace, logspace")),
    };
    if values.is_empty() {
        return Err(Violation::new(field("values"), "an axis needs at least one value"));
    }
    Ok(Axis { key, values })
}

/// Draw `i`: exactly one distribution, with valid parameters.
fn draw(i: usize, r: &RawRandom, key: &impl Fn(String, &str) -> Result<KeyPath, Violation>) -> Result<Draw, Violation> {
    let field = |k: &str| format!("random[{i}].{k}");
    let key = key(field("key"), &r.key)?;
    let finite = |[a, b]: [f64; 2]| a.is_finite() && b.is_finite();
    let d = match (r.uniform, r.normal, r.log_uniform, &r.choice) {
        (Some(u), None, None, None) if finite(u) && u[0] < u[1] => Distribution::Uniform(u[0], u[1]),
        (Some(_), None, None, None) => {
            return Err(Violation::new(field("uniform"), "must be [lo, hi], finite, with lo < hi"));
        }
        (None, Some(n), None, None) if finite(n) && n[1] >= 0.0 => Distribution::Normal(n[0], n[1]),
        (None, Some(_), None, None) => {
            return Err(Violation::new(field("normal"), "must be [mean, sd], finite, with sd >= 0"));
        }
        (None, None, Some(l), None) if finite(l) && 0.0 < l[0] && l[0] < l[1] => Distribution::LogUniform(l[0], l[1]),
        (None, None, Some(_), None) => {
            return Err(Violation::new(field("log_uniform"), "must be [lo, hi], finite, with 0 < lo < hi"));
        }
        (None, None, None, Some(c)) if !c.is_empty() => Distribution::Choice(c.clone()),
        (None, None, None, Some(_)) => return Err(Violation::new(field("choice"), "needs at least one value")),
        _ => {
            return Err(Violation::new(
                field("uniform"),
                "a draw has exactly one of uniform, normal, log_uniform, choice",
            ));
        }
    };
    Ok(Draw { key, distribution: d })
}
