//! Key paths into the scenario schema (issue 14): `faults[0].effectiveness`,
//! `uncertainty.mass_scale`, `controllers.barrier.all.epsilon`. A sweep's axis or random draw
//! names one; [`KeyPath::set`] writes a value at it in a scenario's full TOML table (every
//! value explicit, as `scenario_to_toml` writes it), which the scenario rules then check like
//! any file.
//!
//! The valid keys of a base scenario ([`valid_keys`]) are the leaves of its full table, a
//! gain's `all` channel (`controllers.<table>.all.<key>`: the four channels at once), every
//! registered law's parameters, and each fault's parameters of every shape (a shape's
//! parameters apply only to a fault of that shape: [`drop_foreign_shape_keys`]).

use crate::sim::control::{builtins, registry};
use crate::sim::scenario::bounds::BOUNDS;
use toml::{Table, Value};

/// The channels of a gain table, as files name them.
const CHANNELS: [&str; 4] = ["z", "phi", "theta", "psi"];

/// The parameters each fault shape takes (spec §3.3; `faults[i].shape`).
const SHAPE_KEYS: &[(&str, &[&str])] = &[
    ("step", &["effectiveness"]),
    ("sinusoid", &["amplitude", "omega_radps"]),
    ("raised_cosine", &["amplitude", "omega_radps"]),
    ("ramp", &["effectiveness", "ramp_s"]),
];

/// One segment of a key path: a key, and an index into the array it names.
#[derive(Clone, Debug, PartialEq)]
struct Segment {
    key: String,
    index: Option<usize>,
}

/// A parsed key path.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyPath {
    text: String,
    segments: Vec<Segment>,
}

impl KeyPath {
    /// `text` parsed: dot-separated keys, each optionally followed by `[i]`.
    pub fn parse(text: &str) -> Result<KeyPath, String> {
        let bad = || format!("`{text}` is not a key path (keys joined by `.`, an array element as `faults[0]`)");
        let mut segments = Vec::new();
        for part in text.split('.') {
            let (key, index) = match part.split_once('[') {
                None => (part, None),
                Some((key, rest)) => {
                    let i = rest.strip_suffix(']').and_then(|n| n.parse::<usize>().ok()).ok_or_else(bad)?;
                    (key, Some(i))
                }
            };
            if key.is_empty() || !key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-') {
                return Err(bad());
            }
            segments.push(Segment { key: key.to_string(), index });
        }
        Ok(KeyPath { text: text.to_string(), segments })
    }

    /// The path as written.
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// The paths [`Self::set`] writes: a gain's `all` channel is its four channels.
    fn expanded(&self) -> Vec<Vec<Segment>> {
        let s = &self.segments;
        if s.len() == 4 && s[0].key == "controllers" && s[2].key == "all" && s[2].index.is_none() {
            return CHANNELS
                .iter()
                .map(|ch| {
                    let mut p = s.clone();
                    p[2].key = ch.to_string();
                    p
                })
                .collect();
        }
        vec![s.clone()]
    }

    /// Writes `value` at this path in `table`, creating the tables on the way (not array
    /// elements: `faults[3]` of a scenario with one fault is an error). A whole-number float
    /// written where the table holds an integer (`faults[0].rotor = 2.0`) is written as one.
    pub fn set(&self, table: &mut Table, value: &Value) -> Result<(), String> {
        for path in self.expanded() {
            set_at(table, &path, value).map_err(|e| format!("`{}`: {e}", self.text))?;
        }
        Ok(())
    }
}

impl KeyPath {
    /// Whether `table` holds a value at this path (for a gain's `all` channel: at every
    /// channel).
    pub fn is_in(&self, table: &Table) -> bool {
        self.expanded().iter().all(|path| {
            let mut v: Option<&Value> = None;
            let mut t = Some(table);
            for seg in path {
                let Some(inner) = t else { return false };
                v = inner.get(&seg.key);
                if let Some(i) = seg.index {
                    v = v.and_then(Value::as_array).and_then(|a| a.get(i));
                }
                t = v.and_then(Value::as_table);
            }
            v.is_some()
        })
    }
}

/// [`KeyPath::set`] on one path.
fn set_at(table: &mut Table, path: &[Segment], value: &Value) -> Result<(), String> {
    let Some((last, parents)) = path.split_last() else { return Err("empty key path".into()) };
    let mut t = table;
    for seg in parents {
        let entry = t.entry(seg.key.clone()).or_insert_with(|| Value::Table(Table::new()));
        let next = match (seg.index, entry) {
            (None, Value::Table(inner)) => inner,
            (Some(i), Value::Array(items)) => match items.get_mut(i) {
                Some(Value::Table(inner)) => inner,
                _ => return Err(format!("`{}` has no element {i}", seg.key)),
            },
            _ => return Err(format!("`{}` is not a table", seg.key)),
        };
        t = next;
    }
    let slot = t.entry(last.key.clone());
    match last.index {
        None => {
            let old = match &slot {
                toml::map::Entry::Occupied(o) => Some(o.get().clone()),
                toml::map::Entry::Vacant(_) => None,
            };
            let v = like(old.as_ref(), value);
            match slot {
                toml::map::Entry::Occupied(mut o) => {
                    o.insert(v);
                }
                toml::map::Entry::Vacant(e) => {
                    e.insert(v);
                }
            }
        }
        Some(i) => match slot {
            toml::map::Entry::Occupied(mut o) => match o.get_mut() {
                Value::Array(items) if i < items.len() => {
                    let v = like(Some(&items[i]), value);
                    items[i] = v;
                }
                _ => return Err(format!("`{}` has no element {i}", last.key)),
            },
            toml::map::Entry::Vacant(_) => return Err(format!("`{}` has no element {i}", last.key)),
        },
    }
    Ok(())
}

/// `value` in the type of `old`: a whole-number float as an integer where `old` is one.
fn like(old: Option<&Value>, value: &Value) -> Value {
    match (old, value) {
        (Some(Value::Integer(_)), Value::Float(f)) if f.fract() == 0.0 && f.abs() < 9e15 => Value::Integer(*f as i64),
        _ => value.clone(),
    }
}

/// Removes from each fault of `table` the shape parameters its shape does not take, so that a
/// sweep over `faults[0].shape` can draw every shape's parameters and each cell keeps its own.
pub fn drop_foreign_shape_keys(table: &mut Table) {
    let Some(Value::Array(faults)) = table.get_mut("faults") else { return };
    for fault in faults.iter_mut() {
        let Value::Table(f) = fault else { continue };
        let Some(shape) = f.get("shape").and_then(Value::as_str).map(str::to_string) else { continue };
        let Some((_, own)) = SHAPE_KEYS.iter().find(|(s, _)| *s == shape) else { continue };
        for (_, keys) in SHAPE_KEYS {
            for k in keys.iter().filter(|k| !own.contains(k)) {
                f.remove(*k);
            }
        }
    }
}

/// Every key path a sweep may set on the scenario whose full table is `full`.
pub fn valid_keys(full: &Table) -> Vec<String> {
    let mut out = Vec::new();
    leaves(full, "", &mut out);
    for p in builtins::PARAMS {
        out.push(format!("controllers.{}.all.{}", p.table, p.spec.name));
    }
    for (_, law) in registry::laws() {
        for p in &law.params {
            for ch in CHANNELS.iter().chain(&["all"]) {
                out.push(format!("controllers.{}.{ch}.{}", law.name, p.name));
            }
        }
    }
    if let Some(Value::Array(faults)) = full.get("faults") {
        for i in 0..faults.len() {
            for (_, keys) in SHAPE_KEYS {
                out.extend(keys.iter().map(|k| format!("faults[{i}].{k}")));
            }
        }
    }
    out.sort();
    out.dedup();
    out
}

/// The leaf paths under `t` (prefixed by `prefix`): tables walked, arrays of tables indexed,
/// an array of numbers both whole (`position_m`) and by element (`position_m[1]`).
fn leaves(t: &Table, prefix: &str, out: &mut Vec<String>) {
    for (k, v) in t {
        let path = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
        match v {
            Value::Table(inner) => leaves(inner, &path, out),
            Value::Array(items) if items.iter().all(Value::is_table) => {
                for (i, item) in items.iter().enumerate() {
                    if let Value::Table(inner) = item {
                        leaves(inner, &format!("{path}[{i}]"), out);
                    }
                }
            }
            Value::Array(items) => {
                out.extend((0..items.len()).map(|i| format!("{path}[{i}]")));
                out.push(path);
            }
            _ => out.push(path),
        }
    }
}

/// `path` with every array index written `[i]`, as the bounds table spells keys
/// (`faults[0].start_s` -> `faults[i].start_s`).
fn generic(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    let mut in_index = false;
    for c in path.chars() {
        match c {
            '[' => {
                in_index = true;
                out.push_str("[i");
            }
            ']' => {
                in_index = false;
                out.push(']');
            }
            _ if in_index => {}
            _ => out.push(c),
        }
    }
    out
}

/// The key paths one row of the bounds table names: its `keys` text split at commas, a bare
/// name taking the table of the first path (`vehicle.ix_kgm2, iy_kgm2` names `vehicle.iy_kgm2`),
/// prose (`a script's t`) dropped.
fn bound_paths(keys: &str) -> Vec<String> {
    let mut prefix = String::new();
    let mut out = Vec::new();
    for part in keys.split(',').map(str::trim) {
        let part = part.strip_prefix("each component of ").unwrap_or(part);
        if part.contains(' ') {
            continue;
        }
        match part.rsplit_once('.') {
            Some((table, _)) => {
                prefix = table.to_string();
                out.push(part.to_string());
            }
            None if prefix.is_empty() => out.push(part.to_string()),
            None => out.push(format!("{prefix}.{part}")),
        }
    }
    out
}

/// The unit of the value at `key_path` (`faults[0].start_s` -> `s`), empty for a pure number
/// or a key no table declares: from the scenario's bounds table ([`BOUNDS`], spec §3) and the
/// gains' declarations (the built-in tables' [`builtins::PARAMS`] and every registered law's
/// parameters, spec §9). An element of a vector (`reference.position_m[1]`) has the vector's.
pub fn unit_of(key_path: &str) -> &'static str {
    let s: Vec<&str> = key_path.split('.').collect();
    if let ["controllers", table, _channel, name] = s[..] {
        if let Some(p) = builtins::PARAMS.iter().find(|p| p.table == table && p.spec.name == name) {
            return p.spec.unit;
        }
        let laws = registry::laws();
        let law = laws.iter().find(|(_, l)| l.name == table);
        return law.and_then(|(_, l)| l.params.iter().find(|p| p.name == name)).map_or("", |p| p.unit);
    }
    let path = generic(key_path);
    let whole = path.strip_suffix("[i]").unwrap_or(&path);
    BOUNDS.iter().find(|b| bound_paths(b.keys).iter().any(|k| k == &path || k == whole)).map_or("", |b| b.unit)
}

/// The valid key nearest to `key` (edit distance), for "did you mean".
pub fn nearest<'a>(key: &str, valid: &'a [String]) -> Option<&'a str> {
    valid.iter().min_by_key(|v| strsim::levenshtein(key, v)).map(String::as_str)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::scenario::{builtin_default, scenario_to_toml};

    fn full() -> Table {
        let s = builtin_default().unwrap_or_else(|e| panic!("{e}"));
        toml::from_str(&scenario_to_toml(&s)).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn the_paper_scenario_offers_its_leaves_and_the_gains_all_channel() {
        let keys = valid_keys(&full());
        for k in [
            "faults[0].effectiveness",
            "faults[0].amplitude",
            "faults[0].start_s",
            "uncertainty.mass_scale",
            "controllers.barrier.all.epsilon",
            "controllers.barrier.phi.epsilon",
            "controllers.stsmc.all.k2",
            "duration_s",
        ] {
            assert!(keys.iter().any(|v| v == k), "{k} missing");
        }
        assert_eq!(nearest("faults[0].efectiveness", &keys), Some("faults[0].effectiveness"));
    }

    #[test]
    fn set_writes_the_four_channels_and_keeps_integers_whole() {
        let mut t = full();
        KeyPath::parse("controllers.barrier.all.epsilon").and_then(|k| k.set(&mut t, &Value::Float(0.2))).unwrap();
        for ch in CHANNELS {
            assert_eq!(t["controllers"]["barrier"][ch]["epsilon"].as_float(), Some(0.2), "{ch}");
        }
        KeyPath::parse("faults[0].rotor").and_then(|k| k.set(&mut t, &Value::Float(3.0))).unwrap();
        assert_eq!(t["faults"][0]["rotor"].as_integer(), Some(3));
        let e = KeyPath::parse("faults[7].rotor").and_then(|k| k.set(&mut t, &Value::Float(3.0)));
        assert!(e.is_err_and(|e| e.contains("no element 7")));
        assert!(KeyPath::parse("faults[x].rotor").is_err());
        assert!(KeyPath::parse("a..b").is_err());
    }

    #[test]
    fn a_fault_keeps_only_its_shapes_parameters() {
        let mut t = full();
        KeyPath::parse("faults[0].shape").and_then(|k| k.set(&mut t, &Value::String("step".into()))).unwrap();
        KeyPath::parse("faults[0].effectiveness").and_then(|k| k.set(&mut t, &Value::Float(0.3))).unwrap();
        drop_foreign_shape_keys(&mut t);
        let f = t["faults"][0].as_table().unwrap();
        assert!(f.contains_key("effectiveness") && !f.contains_key("amplitude") && !f.contains_key("omega_radps"));
    }

    #[test]
    fn units_come_from_the_bounds_table_and_the_gain_declarations() {
        assert_eq!(unit_of("faults[0].start_s"), "s");
        assert_eq!(unit_of("faults[2].omega_radps"), "rad/s");
        assert_eq!(unit_of("uncertainty.mass_scale"), "");
        assert_eq!(unit_of("uncertainty.inertia_scale"), "");
        assert_eq!(unit_of("vehicle.iy_kgm2"), "kg m²");
        assert_eq!(unit_of("reference.position_m[1]"), "m");
        assert_eq!(unit_of("reference.points[3].time_s"), "s");
        let declared = |table: &str, name: &str| {
            builtins::PARAMS.iter().find(|p| p.table == table && p.spec.name == name).map(|p| p.spec.unit)
        };
        assert_eq!(Some(unit_of("controllers.barrier.all.epsilon")), declared("barrier", "epsilon"));
        assert_eq!(unit_of("controllers.barrier.phi.rho"), "1/s");
        assert_eq!(unit_of("controllers.asmc.all.eta"), "m/s²");
        assert_eq!(unit_of("no.such.key"), "");
    }
}
