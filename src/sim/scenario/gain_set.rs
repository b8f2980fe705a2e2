//! A gain-set file (`compare --gains LABEL=FILE.toml`): a scenario file's `[controllers]` tables
//! and nothing else, any subset of their keys, layered over a scenario's gains and checked by the
//! scenario's rules. Errors are [`ScenarioError`]s, located in the gain-set file as a scenario's
//! are in its own: file, line, column, field (`controllers.barrier.z.rho`) and rule.

use super::check_edit::check_edit;
use super::convert::to_gains_over;
use super::error::{ScenarioError, Violation};
use super::locate::locate;
use super::model::Scenario;
use super::parse::{MAX_FILE_BYTES, error_at, located, toml_error};
use super::raw_gains::RawControllers;
use crate::sim::control::gains::ControllerGains;
use crate::sim::control::{ControllerKind, builtins};
use crate::sim::simulator::Edit;
use serde::Deserialize;
use toml::de::DeTable;

/// The whole gain-set file: `[controllers.<table>.<channel>]` as a scenario file writes them.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGainSet {
    #[serde(default)]
    controllers: RawControllers,
}

/// The controllers that read the `[controllers.<table>]` of `table`: the built-ins by their
/// tables ([`builtins::tables`]: the sliding surface is ABFTSMC's and FTSMC's, the adaptive
/// barrier ABFTSMC's and ABTSMC's, spec §7, §8), a registered law its own table.
fn readers(table: &str) -> Vec<ControllerKind> {
    ControllerKind::all()
        .into_iter()
        .filter(|&k| match k {
            ControllerKind::Registered(_) => k.name() == table,
            _ => builtins::tables(k).contains(&table),
        })
        .collect()
}

/// Parse the gain-set file `text` (named `source` in messages) and layer it over `base`'s
/// gains. Refused: a file over [`MAX_FILE_BYTES`], TOML errors, keys other than a scenario's
/// `[controllers]` tables, a file that sets no gains, a table that none of `flown` reads (named
/// with the controllers that do), and gains that break the scenario's rules.
pub fn parse_gain_set(
    source: &str,
    text: &str,
    base: &Scenario,
    flown: &[ControllerKind],
) -> Result<ControllerGains, ScenarioError> {
    if text.len() > MAX_FILE_BYTES {
        let rule = format!("the file is {} bytes; at most {MAX_FILE_BYTES} (1 MiB) are accepted", text.len());
        return Err(error_at(source, text, None, String::new(), rule));
    }
    let doc = DeTable::parse(text).map_err(|e| toml_error(source, text, None, &e))?;
    let raw = RawGainSet::deserialize(toml::de::Deserializer::from(doc.clone()))
        .map_err(|e| toml_error(source, text, Some(doc.get_ref()), &e))?;
    let root = doc.get_ref();
    let tables: Vec<String> = root
        .get("controllers")
        .and_then(|c| c.get_ref().as_table())
        .map(|t| t.iter().map(|(k, _)| k.get_ref().to_string()).collect())
        .unwrap_or_default();
    if tables.is_empty() {
        let (field, span) = locate(root, "controllers");
        let rule = "sets no gains: a gain set holds tables of a scenario's [controllers], e.g. \
                    [controllers.barrier.z] with rho = 6"
            .to_string();
        return Err(error_at(source, text, Some(span.unwrap_or(0..0)), field, rule));
    }
    for table in &tables {
        let readers = readers(table);
        if !readers.iter().any(|k| flown.contains(k)) {
            let (field, span) = locate(root, &format!("controllers.{table}"));
            let names = |ks: &[ControllerKind]| ks.iter().map(|k| k.name()).collect::<Vec<_>>().join(", ");
            let rule = format!(
                "sets {table} gains, which no controller flown reads (flown: {}; {table} is read by {})",
                names(flown),
                names(&readers)
            );
            return Err(error_at(source, text, span, field, rule));
        }
    }
    let gains = to_gains_over(&base.gains, &raw.controllers).map_err(|v| located(source, text, root, v))?;
    check_edit(base, &Edit::Gains(gains.into())).map_err(|v| located(source, text, root, v))?;
    Ok(gains)
}

/// `base`'s gains with `table`, shaped as a scenario's `[controllers]` (`barrier.z.rho = 6`),
/// layered over them and checked by the scenario's rules: a sweep spec's `[gains.LABEL]`.
/// The violation's field starts with `controllers.` (the caller rebases it to where the table
/// is written).
pub fn gains_over(base: &Scenario, table: &toml::Table) -> Result<ControllerGains, Violation> {
    let raw = RawControllers::deserialize(toml::Value::Table(table.clone()))
        .map_err(|e| Violation::new("controllers", e.message().to_string()))?;
    let gains = to_gains_over(&base.gains, &raw)?;
    check_edit(base, &Edit::Gains(gains.into()))?;
    Ok(gains)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_table_is_read_by_some_controller() {
        for table in builtins::TABLES {
            assert!(!readers(table.name).is_empty(), "{}", table.name);
        }
        // And every controller reads at least one table.
        for k in ControllerKind::ALL {
            assert!(builtins::TABLES.iter().any(|t| readers(t.name).contains(&k)), "{k}");
        }
    }
}
