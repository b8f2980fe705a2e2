//! Named gain sets for `compare --gains LABEL=FILE.toml` (issue 13, item 6): the flag's value,
//! the label's rules, and the rows they add: for each gain set, each controller flown again
//! with those gains, named `CONTROLLER@LABEL` in the tables.

use super::run::Flight;
use crate::files::{LoadError, load_gain_set};
use crate::sim::control::ControllerKind;
use crate::sim::scenario::Scenario;
use std::path::PathBuf;

/// The longest label accepted (characters): a table column stays readable.
pub const MAX_LABEL_CHARS: usize = 32;

/// One `--gains LABEL=FILE` value: the label and the gain-set file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GainSetArg {
    /// The name its rows carry after `@`.
    pub label: String,
    /// The gain-set file (a scenario's `[controllers]` tables).
    pub path: PathBuf,
}

/// Why the gain sets asked for cannot fly.
#[derive(Debug, thiserror::Error)]
pub enum GainSetError {
    /// Two `--gains` with one label.
    #[error("--gains: the label `{0}` is given twice; each gain set needs its own label")]
    LabelTwice(String),
    /// A gain-set file that cannot be read or breaks a rule.
    #[error("--gains {label}: {source}")]
    File {
        /// The label it was given under.
        label: String,
        /// Why it was refused (file, line, column, field and rule); boxed, as the error is large.
        source: Box<LoadError>,
    },
}

/// Whether `label` may name a gain set: not empty, at most [`MAX_LABEL_CHARS`] characters, each
/// a letter, a digit, `-`, `_` or `.` (a comma, `@`, `|`, quotes or whitespace would break the
/// `CONTROLLER@LABEL` row names, the tables or a CSV built from them). The error words the rule.
pub fn check_label(label: &str) -> Result<(), String> {
    if label.is_empty() {
        return Err("the label is empty; write LABEL=FILE.toml, e.g. soft=soft-gains.toml".to_string());
    }
    let n = label.chars().count();
    if n > MAX_LABEL_CHARS {
        return Err(format!("the label `{label}` has {n} characters; at most {MAX_LABEL_CHARS}"));
    }
    match label.chars().find(|c| !(c.is_alphanumeric() || matches!(c, '-' | '_' | '.'))) {
        Some(c) => {
            Err(format!("the label {label:?} holds {c:?}; a label holds only letters, digits, '-', '_' and '.'"))
        }
        None => Ok(()),
    }
}

/// Parse one `--gains` value, `LABEL=FILE.toml` (split at the first `=`; the label checked by
/// [`check_label`]).
pub fn parse_gain_set_arg(s: &str) -> Result<GainSetArg, String> {
    let Some((label, path)) = s.split_once('=') else {
        return Err(format!("`{s}` is not LABEL=FILE.toml (no `=`), e.g. soft=soft-gains.toml"));
    };
    check_label(label).map_err(|e| format!("`{s}`: {e}"))?;
    if path.is_empty() {
        return Err(format!("`{s}`: no file after `=`; write LABEL=FILE.toml"));
    }
    Ok(GainSetArg { label: label.to_string(), path: PathBuf::from(path) })
}

/// The rows of a comparison: each of `controllers` on the scenario's gains, then, for each gain
/// set in the order given, each of `controllers` on it. Refused: a label given twice, a file
/// that cannot be read, that breaks a rule, or that sets gains none of `controllers` reads.
pub fn flights(
    scenario: &Scenario,
    controllers: &[ControllerKind],
    sets: &[GainSetArg],
) -> Result<Vec<Flight>, GainSetError> {
    let mut rows: Vec<Flight> = controllers.iter().map(|&k| Flight::plain(k)).collect();
    for (i, set) in sets.iter().enumerate() {
        if sets[..i].iter().any(|s| s.label == set.label) {
            return Err(GainSetError::LabelTwice(set.label.clone()));
        }
    }
    for set in sets {
        let gains = load_gain_set(&set.path, scenario, controllers)
            .map_err(|e| GainSetError::File { label: set.label.clone(), source: Box::new(e) })?;
        rows.extend(controllers.iter().map(|&k| Flight { controller: k, gains: Some((set.label.clone(), gains)) }));
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_keep_to_letters_digits_and_three_marks() {
        assert_eq!(check_label("soft-2_b.v1"), Ok(()));
        assert_eq!(check_label("weich"), Ok(()));
        for bad in ["", "a,b", "a@b", "a b", "a\tb", "a|b", "a\"b"] {
            assert!(check_label(bad).is_err(), "{bad:?} accepted");
        }
        assert!(check_label(&"x".repeat(MAX_LABEL_CHARS + 1)).is_err());
    }

    #[test]
    fn values_split_at_the_first_equals_sign() {
        let a = parse_gain_set_arg("soft=dir/a=b.toml");
        assert_eq!(a, Ok(GainSetArg { label: "soft".into(), path: PathBuf::from("dir/a=b.toml") }));
        let e = |s: &str| parse_gain_set_arg(s).err().unwrap_or_else(|| panic!("{s} accepted"));
        assert!(e("soft.toml").contains("not LABEL=FILE.toml"));
        assert!(e("=soft.toml").contains("empty"));
        assert!(e("soft=").contains("no file"));
        assert!(e("a b=x.toml").contains("' '"));
    }
}
