//! The tune spec (issue 15, item 1): the law, its free parameters ([`super::params`]), optional
//! `[bounds]`, the training and validation cases and the cost's weights. Read with
//! `deny_unknown_fields`; every error names the file, line, column, field and rule, as a sweep
//! spec's do. Nothing flies before the whole spec is checked: every case is loaded and checked
//! by the scenario rules with the law's starting gains.

use super::cost::Weights;
use super::params::{FreeParam, bounded, expand};
use crate::files::LoadError;
use crate::sim::control::ControllerKind;
use crate::sim::scenario::{MAX_FILE_BYTES, Scenario, ScenarioError, Violation, located, toml_error, validate};
use crate::sim::simulator::Sim;
use crate::sweep::keys::nearest;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;
use toml::de::DeTable;

/// At most this many cases in one set (each candidate flies every training case).
pub const MAX_CASES: u64 = 10_000;

/// The whole spec file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpec {
    controller: String,
    free: Vec<String>,
    #[serde(default)]
    bounds: BTreeMap<String, RawBound>,
    #[serde(default)]
    train: Vec<RawCase>,
    #[serde(default)]
    validate: Vec<RawCase>,
    #[serde(default)]
    cost: Weights,
}

/// A `[bounds]` entry.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBound {
    min: f64,
    max: f64,
    #[serde(default)]
    log: bool,
}

/// A `[[train]]` or `[[validate]]` table: a scenario file (its `duration_s` optionally
/// replaced) or a sweep spec's first `samples` cells (all of them by default).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    scenario: Option<String>,
    sweep: Option<String>,
    duration_s: Option<f64>,
    samples: Option<u64>,
}

/// One case: a scenario flown with its own gains, the free ones replaced by a candidate's.
#[derive(Clone, Debug)]
pub struct Case {
    /// Its name in tables: the file, or `sweep.toml#cell`.
    pub name: String,
    /// The scenario, with its starting gains.
    pub scenario: Scenario,
}

/// A checked tune spec.
#[derive(Clone, Debug)]
pub struct TuneSpec {
    /// The law tuned.
    pub kind: ControllerKind,
    /// The free parameters, in the order of `free` (expanded), each once.
    pub free: Vec<FreeParam>,
    /// The cases the optimiser sees.
    pub train: Vec<Case>,
    /// The cases it never sees (may be empty).
    pub validate: Vec<Case>,
    /// The cost's weights.
    pub weights: Weights,
}

impl TuneSpec {
    /// The starting values of the free parameters: the first training case's gains.
    pub fn start(&self) -> Vec<f64> {
        let g = &self.train[0].scenario.gains;
        self.free.iter().map(|p| p.get(g)).collect()
    }
}

/// Reads and checks the spec at `path`; cases are found relative to its folder.
pub fn load_spec(path: &Path) -> Result<TuneSpec, LoadError> {
    let text = crate::files::read_text(path, MAX_FILE_BYTES, "tune spec")?;
    Ok(parse_spec(&path.display().to_string(), &text, path.parent().unwrap_or(Path::new(".")))?)
}

/// Parses and checks the spec `text` (named `source` in messages); `dir` is where relative
/// case files are found.
pub fn parse_spec(source: &str, text: &str, dir: &Path) -> Result<TuneSpec, ScenarioError> {
    let doc = DeTable::parse(text).map_err(|e| toml_error(source, text, None, &e))?;
    let raw = RawSpec::deserialize(toml::de::Deserializer::from(doc.clone()))
        .map_err(|e| toml_error(source, text, Some(doc.get_ref()), &e))?;
    let at = |v: Violation| located(source, text, doc.get_ref(), v);
    let kind = ControllerKind::lookup(&raw.controller).map_err(|rule| {
        let names: Vec<String> = ControllerKind::names().iter().map(|n| n.to_string()).collect();
        let hint = nearest(&raw.controller, &names).map_or_else(String::new, |n| format!("; the nearest is `{n}`"));
        at(Violation::new("controller", format!("{rule}{hint}")))
    })?;
    let free = free_params(kind, &raw).map_err(at)?;
    raw.cost.check().map_err(at)?;
    let train = cases("train", &raw.train, dir, kind).map_err(at)?;
    if train.is_empty() {
        return Err(at(Violation::new(
            "train",
            "needs at least one case: [[train]] with scenario = FILE or sweep = FILE",
        )));
    }
    let validate = cases("validate", &raw.validate, dir, kind).map_err(at)?;
    Ok(TuneSpec { kind, free, train, validate, weights: raw.cost })
}

/// `free` expanded, each parameter once, with `[bounds]` applied.
fn free_params(kind: ControllerKind, raw: &RawSpec) -> Result<Vec<FreeParam>, Violation> {
    if raw.free.is_empty() {
        return Err(Violation::new(
            "free",
            "frees no parameter: name key paths such as controllers.barrier.all.epsilon",
        ));
    }
    let mut free: Vec<FreeParam> = Vec::new();
    for (i, entry) in raw.free.iter().enumerate() {
        for p in expand(kind, entry).map_err(|rule| Violation::new(format!("free[{i}]"), rule))? {
            if free.iter().any(|q| q.key == p.key) {
                return Err(Violation::new(format!("free[{i}]"), format!("frees `{}`, which is free already", p.key)));
            }
            free.push(p);
        }
    }
    for (key, b) in &raw.bounds {
        let field = format!("bounds.\"{key}\"");
        let (head, ch, tail) = split_channel(key);
        let hits: Vec<usize> = (0..free.len())
            .filter(|&i| {
                let (h, c, t) = split_channel(&free[i].key);
                h == head && t == tail && (ch == "all" || ch == c)
            })
            .collect();
        if hits.is_empty() {
            let keys: Vec<String> = free.iter().map(|p| p.key.clone()).collect();
            let hint = nearest(key, &keys).map_or_else(String::new, |n| format!("; the nearest free one is `{n}`"));
            return Err(Violation::new(field, format!("bounds `{key}`, which is not free{hint}")));
        }
        for i in hits {
            free[i].search =
                bounded(&free[i], b.min, b.max, b.log).map_err(|rule| Violation::new(field.clone(), rule))?;
        }
    }
    Ok(free)
}

/// `controllers.<table>.<ch>.<key>` as (`controllers.<table>`, ch, key).
fn split_channel(key: &str) -> (String, &str, &str) {
    let parts: Vec<&str> = key.split('.').collect();
    match parts.as_slice() {
        [a, b, ch, k] => (format!("{a}.{b}"), ch, k),
        _ => (key.to_string(), "", ""),
    }
}

/// The cases of `set`, each checked by the scenario rules and by the law flying it.
fn cases(set: &str, raw: &[RawCase], dir: &Path, kind: ControllerKind) -> Result<Vec<Case>, Violation> {
    let mut out = Vec::new();
    for (i, c) in raw.iter().enumerate() {
        let field = |k: &str| format!("{set}[{i}].{k}");
        let mut more = match (&c.scenario, &c.sweep) {
            (Some(file), None) => {
                if c.samples.is_some() {
                    return Err(Violation::new(field("samples"), "is for a sweep's cells, not a scenario file"));
                }
                let mut s = crate::files::load_scenario(&dir.join(file))
                    .map_err(|e| Violation::new(field("scenario"), format!("cannot be loaded: {e}")))?;
                if let Some(d) = c.duration_s {
                    s.duration_s = d;
                    validate(&s)
                        .map_err(|v| Violation::new(field("duration_s"), format!("{}: {}", v.field, v.rule)))?;
                }
                vec![Case { name: file.clone(), scenario: s }]
            }
            (None, Some(file)) => sweep_cases(file, c, dir).map_err(|rule| Violation::new(field("sweep"), rule))?,
            _ => return Err(Violation::new(field("scenario"), "a case has exactly one of scenario, sweep")),
        };
        for case in &more {
            Sim::new(&case.scenario, kind)
                .map_err(|v| Violation::new(field("scenario"), format!("{}: {}: {}", case.name, v.field, v.rule)))?;
        }
        out.append(&mut more);
        if out.len() as u64 > MAX_CASES {
            return Err(Violation::new(set, format!("has more than {MAX_CASES} cases")));
        }
    }
    Ok(out)
}

/// The first `samples` cells (default all) of the sweep spec `file`, each valid.
fn sweep_cases(file: &str, c: &RawCase, dir: &Path) -> Result<Vec<Case>, String> {
    if c.duration_s.is_some() {
        return Err("a sweep's cells fly the sweep spec's duration_s; set it there".into());
    }
    let spec = crate::sweep::load_spec(&dir.join(file)).map_err(|e| format!("cannot be loaded: {e}"))?;
    let n = c.samples.unwrap_or(spec.cell_count()).min(spec.cell_count());
    if n > MAX_CASES {
        return Err(format!("has {n} cells; at most {MAX_CASES} are taken (set samples)"));
    }
    (0..n)
        .map(|i| {
            let cell = crate::sweep::cell(&spec, i);
            let scenario = cell.scenario.map_err(|rule| format!("cell {i} breaks a rule: {rule}"))?;
            Ok(Case { name: format!("{file}#{i}"), scenario })
        })
        .collect()
}
