//! The two errors of the scenario front end: a broken rule on typed data ([`Violation`]) and the
//! same located in a file ([`ScenarioError`], DESIGN §4.6: file, line, column, field, rule).

use std::fmt;

/// A rule broken by a typed [`Scenario`](super::Scenario), or by a file's contents while it is
/// turned into one.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("field `{field}`: {rule}")]
pub struct Violation {
    /// Dotted path of the offending key as a scenario file spells it, e.g.
    /// `controllers.surface.phi.beta`, `faults[1].start_s`, `duration_s`.
    pub field: String,
    /// The rule and the value that broke it, e.g. `must satisfy 1 < beta < 2 (got 3)`.
    pub rule: String,
}

impl Violation {
    /// A violation of `rule` at `field`.
    pub fn new(field: impl Into<String>, rule: impl Into<String>) -> Self {
        Violation { field: field.into(), rule: rule.into() }
    }
}

/// Why a scenario file was refused: where (file, line, column), which key and which rule.
///
/// `Display` is `{source}:{line}:{column}: field `{field}`: {rule}`; the line and column part is
/// left out when the position is unknown and the field part when no key is involved (a syntax
/// error between keys, a file over [`MAX_FILE_BYTES`](super::MAX_FILE_BYTES)).
// `Display` and `Error` are written by hand: thiserror would take the field named `source` for
// the error's cause, and a file name is not an error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    /// The file name given to [`parse_scenario`](super::parse_scenario).
    pub source: String,
    /// 1-based line of the offending key or value, when known.
    pub line: Option<usize>,
    /// 1-based column (in characters) of the offending key or value, when known.
    pub column: Option<usize>,
    /// Dotted path of the offending key (see [`Violation::field`]); empty when none applies.
    pub field: String,
    /// The rule broken, or the TOML parser's message.
    pub rule: String,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:", self.source)?;
        match (self.line, self.column) {
            (Some(line), Some(column)) => write!(f, "{line}:{column}: ")?,
            (Some(line), None) => write!(f, "{line}: ")?,
            _ => f.write_str(" ")?,
        }
        if !self.field.is_empty() {
            write!(f, "field `{}`: ", self.field)?;
        }
        f.write_str(&self.rule)
    }
}

impl std::error::Error for ScenarioError {}

/// 1-based line and column (in characters) of byte `offset` in `text`.
pub(crate) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line = before.matches('\n').count() + 1;
    let column = before[line_start..].chars().count() + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_are_one_based_and_count_characters() {
        let text = "a = 1\nφψ = 2\n";
        assert_eq!(line_column(text, 0), (1, 1));
        assert_eq!(line_column(text, 4), (1, 5));
        assert_eq!(line_column(text, 6), (2, 1));
        // 'φ' and 'ψ' are two bytes each: the '=' after "φψ " is the fourth character.
        assert_eq!(line_column(text, 11), (2, 4));
        assert_eq!(line_column(text, 1000), (3, 1));
    }

    #[test]
    fn display_leaves_out_what_is_unknown() {
        let mut e = ScenarioError {
            source: "s.toml".into(),
            line: Some(3),
            column: Some(7),
            field: "duration_s".into(),
            rule: "must be > 0 (got -1)".into(),
        };
        assert_eq!(e.to_string(), "s.toml:3:7: field `duration_s`: must be > 0 (got -1)");
        e.line = None;
        e.column = None;
        assert_eq!(e.to_string(), "s.toml: field `duration_s`: must be > 0 (got -1)");
        e.field.clear();
        assert_eq!(e.to_string(), "s.toml: must be > 0 (got -1)");
        let v = Violation::new("h_s", "must be > 0 (got 0)");
        assert_eq!(v.to_string(), "field `h_s`: must be > 0 (got 0)");
    }
}
