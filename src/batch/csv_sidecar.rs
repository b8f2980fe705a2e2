//! The sidecar of `simulate --csv FILE` (issue 16, item 8): `FILE.json` beside the CSV, naming
//! what made it: the quadlab version, the controller, its gains (its declared parameters on
//! every channel), the scenario as flown (a full scenario file that flies the same run), the
//! time step, the row spacing, and every column with its unit. Written atomically after the
//! CSV, only for a regular file (not `-`, a pipe or a device); if it cannot be written the CSV
//! is removed too, so the two are there together or not at all.

use super::csv_out::header;
use crate::sim::channels::Channel;
use crate::sim::control::{ControllerKind, builtins, registry};
use crate::sim::scenario::{Scenario, scenario_to_toml};
use serde_json::{Map, Value, json};
use std::path::{Path, PathBuf};

/// Where the sidecar of `csv` goes: `run.csv` → `run.csv.json`.
pub fn sidecar_path(csv: &Path) -> PathBuf {
    let mut name = csv.as_os_str().to_owned();
    name.push(".json");
    PathBuf::from(name)
}

/// Whether `csv` gets a sidecar: a regular file (or one not there yet), not `-`, a FIFO or a
/// device.
pub fn wants_sidecar(csv: &Path) -> bool {
    csv != Path::new("-") && std::fs::metadata(csv).map_or(true, |m| m.is_file())
}

/// The unit of a column, from its name's suffix (`_m`, `_radps`, …).
fn unit_of(column: &str) -> &'static str {
    let base = column.trim_end_matches("_min").trim_end_matches("_max");
    const UNITS: [(&str, &str); 7] = [
        ("_mps2", "m/s²"),
        ("_radps2", "rad/s²"),
        ("_radps", "rad/s"),
        ("_mps", "m/s"),
        ("_rad", "rad"),
        ("_nm", "N m"),
        ("_n", "N"),
    ];
    if let Some((_, u)) = UNITS.iter().find(|(s, _)| base.ends_with(s)) {
        return u;
    }
    if base.ends_with("_m") {
        return "m";
    }
    if base.ends_with("_s") {
        return "s";
    }
    if base.starts_with("delta_") {
        return "the law's sliding variable: δ in m or rad, σ and s in m/s or rad/s";
    }
    if base.starts_with("l_") {
        return "1 (effectiveness, 0 to 1)";
    }
    ""
}

/// The flown law's gains: `{table: {channel: {key: value}}}` from its declarations.
fn gains(s: &Scenario, kind: ControllerKind) -> Value {
    let mut tables = Map::new();
    let mut put = |table: &str, key: &str, c: Channel, v: f64| {
        let t = tables.entry(table.to_string()).or_insert_with(|| Value::Object(Map::new()));
        if let Some(t) = t.as_object_mut() {
            let ch = t.entry(c.name().to_string()).or_insert_with(|| Value::Object(Map::new()));
            if let Some(ch) = ch.as_object_mut() {
                ch.insert(key.to_string(), json!(v));
            }
        }
    };
    match kind {
        ControllerKind::Registered(id) => {
            if let Some(spec) = registry::spec(id) {
                for (i, p) in spec.params.iter().enumerate() {
                    for c in Channel::ALL {
                        put(spec.name, p.name, c, s.gains.laws.get(id, c, i));
                    }
                }
            }
        }
        k => {
            for p in builtins::of_controller(k) {
                for c in Channel::ALL {
                    put(p.table, p.spec.name, c, (p.get)(&s.gains, c));
                }
            }
        }
    }
    Value::Object(tables)
}

/// The sidecar's JSON for the CSV `csv` of `scenario` flown by `kind`.
pub fn sidecar_json(csv: &Path, scenario: &Scenario, kind: ControllerKind, every_s: f64, rows: u64) -> String {
    let columns: Vec<Value> = header().iter().map(|c| json!({ "name": c, "unit": unit_of(c) })).collect();
    let mut flown = scenario.clone();
    flown.controller = kind;
    let v = json!({
        "quadlab_version": env!("CARGO_PKG_VERSION"),
        "csv": csv.file_name().map(|n| n.to_string_lossy().into_owned()),
        "controller": kind.name(),
        "scenario": scenario.name,
        "h_s": scenario.h_s,
        "every_s": every_s,
        "rows": rows,
        "rows_are": "the sample at the start of each interval; _min, _max and tv_u_* over the interval's steps",
        "gains": gains(scenario, kind),
        "scenario_toml": scenario_to_toml(&flown),
        "columns": columns,
    });
    let mut text = serde_json::to_string_pretty(&v).unwrap_or_default();
    text.push('\n');
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_column_has_a_unit_and_the_path_is_beside_the_csv() {
        for c in header() {
            assert!(!unit_of(&c).is_empty() || c.starts_with("phase_"), "{c} has no unit");
        }
        assert_eq!(unit_of("u_z_n_min"), "N");
        assert_eq!(unit_of("tv_u_phi_nm"), "N m");
        assert_eq!(unit_of("q_hat_z_mps2"), "m/s²");
        assert_eq!(unit_of("vx_mps"), "m/s");
        assert_eq!(unit_of("phi_dot_radps"), "rad/s");
        assert_eq!(sidecar_path(Path::new("out/run.csv")), Path::new("out/run.csv.json"));
        assert!(!wants_sidecar(Path::new("-")));
    }
}
