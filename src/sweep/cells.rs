//! The cells of a sweep (issue 14, items 1 and 3): cell i's values and scenario are a pure
//! function of the spec and i, so every shard, a resumed run and a merge see the same cell i.
//! A grid's cell i is a mixed-radix number over the axes (the last axis fastest); a Monte-Carlo
//! cell draws from ChaCha8 keyed by the campaign's seed with stream i: a counter-based generator,
//! so cell i needs no draw of any other cell.

use super::keys::drop_foreign_shape_keys;
use super::spec::{Design, Distribution, SweepController, SweepSpec};
use crate::sim::scenario::{Scenario, gains_over, parse_scenario};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution as _, Normal};
use toml::Value;

/// One cell: its values (one per key of [`SweepSpec::keys`]) and its scenario, or the rule the
/// scenario breaks (the cell is then `invalid` and not flown).
#[derive(Clone, Debug)]
pub struct Cell {
    /// The cell's index in the whole sweep.
    pub index: u64,
    /// Its values, in the order of the spec's keys.
    pub values: Vec<Value>,
    /// Whether each value is in the scenario flown: a fault shape's parameter drawn for a fault
    /// of another shape is left out ([`super::keys::drop_foreign_shape_keys`]), and
    /// `results.csv` leaves its field empty.
    pub applied: Vec<bool>,
    /// The scenario flown, or the broken rule (`field: rule`).
    pub scenario: Result<Scenario, String>,
}

/// The values of cell `index` (`index < spec.cell_count()`).
pub fn values(spec: &SweepSpec, index: u64) -> Vec<Value> {
    match &spec.design {
        Design::Grid(axes) => {
            let mut rest = index;
            let mut out = vec![Value::Boolean(false); axes.len()];
            for (slot, a) in out.iter_mut().zip(axes).rev() {
                let n = a.values.len() as u64;
                *slot = a.values[(rest % n) as usize].clone();
                rest /= n;
            }
            out
        }
        Design::MonteCarlo { seed, draws, .. } => {
            let mut rng = ChaCha8Rng::seed_from_u64(*seed);
            rng.set_stream(index);
            draws.iter().map(|d| draw(&d.distribution, &mut rng)).collect()
        }
    }
}

/// One value from `d`.
fn draw(d: &Distribution, rng: &mut ChaCha8Rng) -> Value {
    Value::Float(match d {
        Distribution::Uniform(lo, hi) => lo + (hi - lo) * rng.random::<f64>(),
        Distribution::LogUniform(lo, hi) => (lo.ln() + (hi.ln() - lo.ln()) * rng.random::<f64>()).exp(),
        // sd >= 0 and finite (the spec checks it), so `Normal::new` cannot fail; a zero sd is
        // the mean itself.
        Distribution::Normal(mean, sd) => Normal::new(*mean, *sd).map_or(*mean, |n| n.sample(rng)),
        Distribution::Choice(items) => return items[rng.random_range(0..items.len())].clone(),
    })
}

/// Cell `index`: its values written into the base scenario's full table, then the scenario's
/// own rules (a cell that breaks one is `invalid`, with the rule).
pub fn cell(spec: &SweepSpec, index: u64) -> Cell {
    let values = values(spec, index);
    let mut table = spec.base_table.clone();
    let keys: Vec<_> = match &spec.design {
        Design::Grid(axes) => axes.iter().map(|a| &a.key).collect(),
        Design::MonteCarlo { draws, .. } => draws.iter().map(|d| &d.key).collect(),
    };
    let written: Result<(), String> = keys.iter().zip(&values).try_for_each(|(k, v)| k.set(&mut table, v));
    drop_foreign_shape_keys(&mut table);
    let applied = keys.iter().map(|k| k.is_in(&table)).collect();
    let scenario = written.and_then(|()| {
        let text = toml::to_string(&table).map_err(|e| e.to_string())?;
        parse_scenario(&format!("cell {index}"), &text).map_err(|e| format!("{}: {}", e.field, e.rule))
    });
    Cell { index, values, applied, scenario }
}

/// The scenario `controller` flies in a valid cell: the cell's, with the controller's gain set
/// (if any) layered over its gains; or the rule that breaks.
pub fn scenario_for(cell: &Scenario, controller: &SweepController) -> Result<Scenario, String> {
    let mut s = cell.clone();
    if let Some((label, table)) = &controller.gains {
        s.gains = gains_over(cell, table).map_err(|v| format!("gains.{label}: {}: {}", v.field, v.rule))?;
    }
    Ok(s)
}

/// A value as `results.csv` writes it: a number in Rust's shortest round-trip form, a string
/// bare.
pub fn value_text(v: &Value) -> String {
    match v {
        Value::Float(f) => format!("{f:?}"),
        Value::Integer(i) => i.to_string(),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::spec::parse_spec;
    use std::path::Path;

    const GRID: &str = r#"
base = "builtin:paper-scenario-1"
controllers = ["abftsmc"]
duration_s = 25.0
[[axis]]
key = "faults[0].amplitude"
values = [0.2, 0.6, 7.0]
[[axis]]
key = "faults[0].start_s"
values = [21.0, 22.5]
"#;

    #[test]
    fn grid_cells_count_the_last_axis_fastest_and_break_rules_alone() {
        let spec = parse_spec("g.toml", GRID, Path::new(".")).unwrap();
        assert_eq!(spec.cell_count(), 6);
        let v: Vec<String> = values(&spec, 3).iter().map(value_text).collect();
        assert_eq!(v, ["0.6", "22.5"]);
        let ok = cell(&spec, 0);
        let s = ok.scenario.unwrap();
        assert_eq!((s.duration_s, s.faults[0].start_s), (25.0, 21.0));
        // 7.0 is not an amplitude: that cell alone is invalid, naming the rule.
        let bad = cell(&spec, 4).scenario.unwrap_err();
        assert!(bad.contains("faults[0]") && bad.contains("must satisfy"), "{bad}");
    }

    #[test]
    fn monte_carlo_cells_are_a_function_of_seed_and_index() {
        let text = r#"
base = "builtin:paper-scenario-1"
controllers = ["abftsmc"]
[monte_carlo]
samples = 100
seed = 7
[[random]]
key = "uncertainty.mass_scale"
uniform = [0.8, 1.2]
[[random]]
key = "faults[0].rotor"
choice = [1, 2, 3, 4]
"#;
        let spec = parse_spec("m.toml", text, Path::new(".")).unwrap();
        let a = values(&spec, 42);
        assert_eq!(a, values(&spec, 42));
        assert_ne!(a, values(&spec, 43));
        let m = a[0].as_float().unwrap();
        assert!((0.8..1.2).contains(&m), "{m}");
        let c = cell(&spec, 42);
        assert_eq!(c.applied, [true, true]);
        let s = c.scenario.unwrap();
        assert_eq!(s.uncertainty.mass_scale, m);
        assert_eq!(i64::from(s.faults[0].actuator.number()), a[1].as_integer().unwrap());
    }
}
