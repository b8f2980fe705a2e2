//! A scenario file's text to a validated [`Scenario`] (DESIGN §4.6: parse, don't validate).
//!
//! Four stages, each error located in the file: the size limit, TOML into the raw structs
//! (unknown keys, wrong types and unknown names refused by serde), raw to typed (defaults filled,
//! kind-dependent keys checked), then [`validate`]. Pure: the caller reads the file.

use super::convert::to_scenario;
use super::error::{ScenarioError, Violation, line_column};
use super::locate::{locate, path_at};
use super::model::Scenario;
use super::raw::RawScenario;
use super::validate::validate;
use serde::Deserialize;
use std::ops::Range;
use toml::de::DeTable;

/// Largest scenario file accepted (bytes): 1 MiB.
pub const MAX_FILE_BYTES: usize = 1 << 20;

/// Paper scenario 1 (spec §4.1, §12.14), built into the binary: the default scenario.
pub const PAPER_SCENARIO_1_TOML: &str = include_str!("../../../scenarios/paper-scenario-1.toml");

/// The name [`builtin_default`] gives its source in messages.
const BUILTIN_SOURCE: &str = "paper-scenario-1.toml (built in)";

/// Parse and validate a scenario file's text. `source` is the file name used in messages.
pub fn parse_scenario(source: &str, text: &str) -> Result<Scenario, ScenarioError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(ScenarioError {
            source: source.to_string(),
            line: None,
            column: None,
            field: String::new(),
            rule: format!("the file is {} bytes; at most {MAX_FILE_BYTES} (1 MiB) are accepted", text.len()),
        });
    }
    let doc = DeTable::parse(text).map_err(|e| toml_error(source, text, None, &e))?;
    let raw = RawScenario::deserialize(toml::de::Deserializer::from(doc.clone()))
        .map_err(|e| toml_error(source, text, Some(doc.get_ref()), &e))?;
    let scenario = to_scenario(&raw).map_err(|v| located(source, text, doc.get_ref(), v))?;
    validate(&scenario).map_err(|v| located(source, text, doc.get_ref(), v))?;
    Ok(scenario)
}

/// Paper scenario 1 as embedded in the binary ([`PAPER_SCENARIO_1_TOML`]).
///
/// The embedded file is tested (`tests/scenario_files.rs`), so an error here means a broken build;
/// it is returned rather than panicked on so that the caller reports it once.
pub fn builtin_default() -> Result<Scenario, ScenarioError> {
    parse_scenario(BUILTIN_SOURCE, PAPER_SCENARIO_1_TOML)
}

/// A [`ScenarioError`] at `span` of `text` (position unknown when `span` is `None`).
pub(super) fn error_at(
    source: &str,
    text: &str,
    span: Option<Range<usize>>,
    field: String,
    rule: String,
) -> ScenarioError {
    let (line, column) = span.map(|s| line_column(text, s.start)).unzip();
    ScenarioError { source: source.to_string(), line, column, field, rule }
}

/// A rule broken after parsing, placed at the key it names, or its nearest existing table, or
/// (a top-level key the file does not write) line 1, column 1: the file as a whole.
pub(crate) fn located(source: &str, text: &str, root: &DeTable<'_>, v: Violation) -> ScenarioError {
    let (field, span) = locate(root, &v.field);
    error_at(source, text, Some(span.unwrap_or(FILE_START)), field, v.rule)
}

/// Where an error about the whole file (or its top-level table) is reported: line 1, column 1.
const FILE_START: Range<usize> = 0..0;

/// A TOML syntax error (`root` = `None`) or a serde error on the parsed document.
pub(crate) fn toml_error(source: &str, text: &str, root: Option<&DeTable<'_>>, e: &toml::de::Error) -> ScenarioError {
    let message = e.message().trim_end().to_string();
    // serde reports a missing key at its table, whose span is empty for the top level (and for
    // an empty file): that one is reported at line 1, column 1.
    if let Some(name) = message.strip_prefix("missing field `").and_then(|m| m.split('`').next()) {
        let table = root.zip(e.span()).filter(|(_, s)| !s.is_empty()).and_then(|(r, s)| path_at(r, s.start));
        let field = table.map_or_else(|| name.to_string(), |t| format!("{t}.{name}"));
        let span = e.span().filter(|s| !s.is_empty()).unwrap_or(FILE_START);
        return error_at(source, text, Some(span), field, "is required".to_string());
    }
    let field = root.zip(e.span()).and_then(|(r, s)| path_at(r, s.start)).unwrap_or_default();
    // A key or table given twice is a syntax error with no document to place it in: name the
    // key from the text it points at.
    if field.is_empty() && message.starts_with("duplicate key") {
        let key = e.span().and_then(|s| text.get(s)).map(|k| k.trim().trim_matches(['[', ']', '"', '\'']).trim());
        if let Some(key) = key.filter(|k| !k.is_empty()) {
            let at = e.span().map_or(0, |s| s.start);
            let field = match enclosing_table(text, at) {
                Some(table) => format!("{table}.{key}"),
                None => key.to_string(),
            };
            return error_at(source, text, e.span(), field, "is given twice (duplicate key)".to_string());
        }
    }
    error_at(source, text, e.span(), field, message)
}

/// The table a key at byte `at` of `text` sits in: the last `[table]` or `[[array]]` header on a
/// line before it (`array[i]` for the i-th `[[array]]`), `None` at the top level or when `at`
/// is on a header itself.
fn enclosing_table(text: &str, at: usize) -> Option<String> {
    let before = text.get(..at)?;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    if before[line_start..].trim_start().starts_with('[') {
        return None;
    }
    let header = before[..line_start].lines().rev().map(str::trim).find(|l| l.starts_with('['))?;
    let header = header.split('#').next().unwrap_or(header).trim();
    if let Some(name) = header.strip_prefix("[[").and_then(|h| h.strip_suffix("]]")) {
        let name = name.trim();
        let count = before[..line_start]
            .lines()
            .filter(|l| l.trim().strip_prefix("[[").is_some_and(|h| h.trim_start().starts_with(name)))
            .count();
        return Some(format!("{name}[{}]", count.saturating_sub(1)));
    }
    header.strip_prefix('[').and_then(|h| h.strip_suffix(']')).map(|h| h.trim().to_string())
}
