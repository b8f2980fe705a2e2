//! The reports of a finished sweep directory (an unsharded run's or a merge's): `summary.md`
//! (and the maps), computed from `sweep.toml` and `results.csv` alone, so that the same results
//! give the same bytes however they were made.

use super::outdir::{DirError, RESULTS, SWEEP_TOML, io_at};
use super::resolved::{read_spec_table, read_stamp};
use super::summary::{Table, summary};
use crate::files::write_atomic;
use std::path::Path;
use toml::Value;

/// `DIR/summary.md`.
pub const SUMMARY: &str = "summary.md";

/// What a finished directory's reports are made from.
pub struct Finished {
    /// The rows.
    pub results: Table,
    /// The controllers, in the spec's order.
    pub controllers: Vec<String>,
    /// The swept key paths.
    pub keys: Vec<String>,
    /// The index the summary ranks by.
    pub index: String,
    /// The spec's hash.
    pub hash: String,
    /// The resolved spec.
    pub spec: toml::Table,
}

/// Reads a finished directory's `sweep.toml` and `results.csv`.
pub fn read_finished(dir: &Path) -> Result<Finished, DirError> {
    let stamp_path = dir.join(SWEEP_TOML);
    let text = std::fs::read_to_string(&stamp_path).map_err(io_at(&stamp_path))?;
    let bad = |e: String| DirError::Refused(format!("{}: {e}", stamp_path.display()));
    let stamp = read_stamp(&text).map_err(bad)?;
    let spec = read_spec_table(&text).map_err(bad)?;
    let results_path = dir.join(RESULTS);
    let csv = std::fs::read_to_string(&results_path).map_err(io_at(&results_path))?;
    let results = Table::parse(&csv).map_err(|e| DirError::Refused(format!("{}: {e}", results_path.display())))?;
    let controllers = spec
        .get("controllers")
        .and_then(Value::as_array)
        .map(|a| a.iter().filter_map(Value::as_str).map(String::from).collect())
        .unwrap_or_default();
    let index = spec.get("index").and_then(Value::as_str).unwrap_or(super::spec::DEFAULT_INDEX).to_string();
    let (from, to) = (results.column("controller").map_or(2, |c| c + 1), results.column("status").unwrap_or(2));
    let keys = results.header.get(from..to).map(<[String]>::to_vec).unwrap_or_default();
    Ok(Finished { results, controllers, keys, index, hash: stamp.hash, spec })
}

/// Writes `DIR/summary.md` and the maps (`DIR/maps/`, [`super::maps`]), each atomically, from
/// the directory's results.
pub fn write_reports(dir: &Path) -> Result<(), DirError> {
    let f = read_finished(dir)?;
    let text = summary(&f.results, &f.controllers, &f.keys, &f.index, &f.hash);
    let path = dir.join(SUMMARY);
    write_atomic(&path, text.as_bytes()).map_err(io_at(&path))?;
    super::maps::write_maps(dir, &f).map(|_| ())
}
