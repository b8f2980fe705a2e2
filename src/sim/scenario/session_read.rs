//! Reading a session log's text (issue 11, item 7): the header checked first, then the scenario,
//! then the edits, each converted as it is read.
//!
//! TOML's parsed document costs about 4 kB per one-key `[[edit]]` table (the 31 MiB log
//! took 4.3 GB in all), so a log is not parsed whole: its `[[edit]]` header lines cut it into
//! the head (everything before the first) and one piece per edit, each parsed and converted on
//! its own and dropped, and the edits are counted by those lines before anything is parsed. A
//! cut can only fall inside a multi-line string, which leaves a piece that does not parse; any
//! piece that does not read cleanly sends the whole file down the one-document path instead,
//! which reads the same files to the same sessions and places every error in the file.

use super::convert::{to_controller, to_scenario};
use super::error::{ScenarioError, Violation};
use super::parse::{error_at, located, toml_error};
use super::session_edits::{EditReader, check_end_step, to_ghosts, too_many_edits};
use super::session_file::{MAX_SESSION_FILE_BYTES, SESSION_FORMAT, SESSION_FORMAT_VERSION, SessionFile};
use super::session_raw::{RawEdit, RawGhost, RawHeader, RawSession};
use super::validate::{At, validate};
use serde::Deserialize;
use toml::Spanned;
use toml::de::{DeTable, Deserializer};

/// The top-level keys of a session log that no scenario file has: a file holding any of them is
/// read as a session log, so that a wrong or missing `format` is reported as such.
const SESSION_KEYS: [&str; 6] = ["format", "version", "end_step", "scenario", "edit", "ghost"];

/// One piece after the head: its `[[edit]]` tables and any `[[ghost]]` written among them.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPiece {
    edit: Vec<RawEdit>,
    #[serde(default)]
    ghost: Vec<RawGhost>,
}

/// A piece-by-piece read gave up: a piece did not read cleanly or broke a rule; the file is read
/// as one document, which reads it to the same session or places the error in the file.
struct Whole;

impl From<Violation> for Whole {
    fn from(_: Violation) -> Whole {
        Whole
    }
}

/// The session of a log's text; `None` when `only_if_session` and the text has no session key
/// (it is a scenario file).
pub(super) fn read(file_name: &str, text: &str, only_if_session: bool) -> Result<Option<SessionFile>, ScenarioError> {
    if text.len() > MAX_SESSION_FILE_BYTES {
        let rule = format!("the file is {} bytes; at most {MAX_SESSION_FILE_BYTES} (32 MiB) are accepted", text.len());
        return Err(error_at(file_name, text, None, String::new(), rule));
    }
    let cuts = edit_headers(text);
    if let Some(v) = too_many_edits(cuts.len(), true) {
        let at = cuts[super::MAX_EDITS];
        return Err(error_at(file_name, text, Some(at..at), v.field, v.rule));
    }
    if !cuts.is_empty()
        && let Some(session) = by_pieces(file_name, text, &cuts)?
    {
        return Ok(Some(session));
    }
    let doc = DeTable::parse(text).map_err(|e| toml_error(file_name, text, None, &e))?;
    if only_if_session && !doc.get_ref().iter().any(|(k, _)| SESSION_KEYS.contains(&k.get_ref().as_ref())) {
        return Ok(None);
    }
    whole(file_name, text, doc).map(Some)
}

/// Whether `text` is TOML with a session log's shape (a top-level session key).
pub(super) fn has_session_shape(text: &str) -> bool {
    !edit_headers(text).is_empty()
        || DeTable::parse(text)
            .is_ok_and(|d| d.get_ref().iter().any(|(k, _)| SESSION_KEYS.contains(&k.get_ref().as_ref())))
}

/// The byte offsets of the lines that are an `[[edit]]` header (comment allowed after it).
fn edit_headers(text: &str) -> Vec<usize> {
    let mut offset = 0;
    let mut out = Vec::new();
    for line in text.split_inclusive('\n') {
        let rest = line.trim_start().strip_prefix("[[edit]]").map(str::trim_start);
        if rest.is_some_and(|r| r.is_empty() || r.starts_with('#')) {
            out.push(offset + (line.len() - line.trim_start().len()));
        }
        offset += line.len();
    }
    out
}

/// The session read piece by piece, `None` when a piece does not read cleanly.
fn by_pieces(file_name: &str, text: &str, cuts: &[usize]) -> Result<Option<SessionFile>, ScenarioError> {
    let head_text = &text[..cuts[0]];
    let Ok(head) = DeTable::parse(head_text) else { return Ok(None) };
    // The head starts the file: its offsets, lines and columns are the file's.
    check_header(&head).map_err(|v| located(file_name, text, head.get_ref(), v))?;
    let Ok(raw) = RawSession::deserialize(Deserializer::from(head)) else { return Ok(None) };
    if !raw.edit.is_empty() {
        return Ok(None); // `edit = [...]` beside `[[edit]]` headers: the whole document says why
    }
    let pieces = cuts.iter().enumerate().map(|(i, &start)| {
        let end = cuts.get(i + 1).copied().unwrap_or(text.len());
        let doc = DeTable::parse(&text[start..end]).map_err(|_| Whole)?;
        RawPiece::deserialize(Deserializer::from(doc)).map_err(|_| Whole)
    });
    Ok(assemble(raw, pieces).ok())
}

/// The session of the whole parsed document. serde consumes `doc`; an error is placed in the
/// document parsed again (one copy in memory at a time).
fn whole(file_name: &str, text: &str, doc: Spanned<DeTable<'_>>) -> Result<SessionFile, ScenarioError> {
    let root = doc.get_ref();
    check_header(&doc).map_err(|v| located(file_name, text, root, v))?;
    let count = root.iter().find(|(k, _)| k.get_ref() == "edit").and_then(|(_, v)| v.get_ref().as_array());
    if let Some(v) = count.and_then(|a| too_many_edits(a.len(), true)) {
        return Err(located(file_name, text, root, v));
    }
    let reparsed = |place: &dyn Fn(&DeTable<'_>) -> ScenarioError| match DeTable::parse(text) {
        Ok(doc) => place(doc.get_ref()),
        Err(e) => toml_error(file_name, text, None, &e),
    };
    let raw = RawSession::deserialize(Deserializer::from(doc))
        .map_err(|e| reparsed(&|root| toml_error(file_name, text, Some(root), &e)))?;
    assemble(raw, std::iter::empty::<Result<RawPiece, Violation>>())
        .map_err(|v| reparsed(&|root| located(file_name, text, root, v.clone())))
}

/// The session of the raw head `raw` (with any edits and ghosts it holds) and the `pieces` after
/// it, in file order.
fn assemble<E: From<Violation>>(
    raw: RawSession,
    pieces: impl Iterator<Item = Result<RawPiece, E>>,
) -> Result<SessionFile, E> {
    let scenario = to_scenario(&raw.scenario)
        .and_then(|s| validate(&s).map(|()| s))
        .map_err(|v| Violation::new(format!("scenario.{}", v.field), v.rule))?;
    let controller = to_controller(Some(&raw.controller))?;
    if let Some(t) = raw.end_t_s {
        At::new("").within("end_t_s", t, &super::bounds::TIME_S)?;
    }
    let mut edits = EditReader::new(&scenario);
    let mut ghosts = raw.ghost;
    for e in raw.edit {
        edits.push(e)?;
    }
    for piece in pieces {
        let piece = piece?;
        for e in piece.edit {
            edits.push(e)?;
        }
        ghosts.extend(piece.ghost);
    }
    let edits = edits.edits;
    check_end_step(raw.end_step, &edits, &scenario)?;
    if raw.version == 1 && !ghosts.is_empty() {
        return Err(Violation::new("ghost", "needs version = 2 (version 1 logs have no ghosts)").into());
    }
    let ghosts = to_ghosts(&ghosts, &scenario)?;
    Ok(SessionFile { scenario, controller, edits, end_step: raw.end_step, ghosts })
}

/// The file says it is a session log of a version this build reads: `format` and `version`,
/// read before anything else so that a file of another format or version is refused as such
/// rather than for keys this build does not know.
fn check_header(doc: &Spanned<DeTable<'_>>) -> Result<(), Violation> {
    let mut header = DeTable::new();
    for (k, v) in doc.get_ref().iter().filter(|(k, _)| ["format", "version"].contains(&k.get_ref().as_ref())) {
        header.insert(k.clone(), v.clone());
    }
    let h = RawHeader::deserialize(Deserializer::from(Spanned::new(doc.span(), header)))
        .map_err(|e| Violation::new(header_key(doc, &e), e.message().trim_end().to_string()))?;
    match h.format.as_deref() {
        Some(SESSION_FORMAT) => {}
        Some(other) => {
            return Err(Violation::new(
                "format",
                format!("must be \"{SESSION_FORMAT}\" (got \"{other}\"): this is not a quadlab session log"),
            ));
        }
        None => {
            return Err(Violation::new(
                "format",
                format!(
                    "is required: a session log (a file with `[scenario]`, `[[edit]]`, `end_step`, ...) says \
                     format = \"{SESSION_FORMAT}\""
                ),
            ));
        }
    }
    let reads = format!("this build reads session logs of versions 1 to {SESSION_FORMAT_VERSION}");
    match h.version {
        Some(v) if (1..=i64::from(SESSION_FORMAT_VERSION)).contains(&v) => Ok(()),
        Some(v) => Err(Violation::new("version", format!("{reads} (got {v})"))),
        None => Err(Violation::new("version", format!("is required; {reads}"))),
    }
}

/// The header key a serde error on `format` or `version` points at.
fn header_key(doc: &Spanned<DeTable<'_>>, e: &toml::de::Error) -> String {
    let at = e.span().map_or(0, |s| s.start);
    let key = doc.get_ref().iter().find(|(_, v)| v.span().contains(&at)).map(|(k, _)| k.get_ref().to_string());
    key.unwrap_or_else(|| "format".to_string())
}

#[cfg(test)]
mod tests {
    use super::super::error::line_column;
    use super::*;

    /// A written log with edits of several kinds and ghosts, and text to put before its first edit.
    fn log(before_edits: &str) -> String {
        use crate::sim::simulator::{Edit, LoggedEdit};
        let Ok(scenario) = crate::sim::scenario::builtin_default() else { panic!("the built-in scenario") };
        let mut gains = scenario.gains;
        gains.pid.phi.kd = 3.5;
        let at = |step: u64, edit| LoggedEdit { step, t_s: step as f64 * 1e-4, edit };
        let edits = vec![
            at(1, Edit::Gains(gains.into())),
            at(1, Edit::ClearFaults),
            at(5, Edit::Controller(crate::sim::control::ControllerKind::Pid)),
        ];
        let ghosts = vec![crate::sim::ghost::GhostSpec::of(crate::sim::control::ControllerKind::Asmc)];
        let s = SessionFile {
            scenario,
            controller: crate::sim::control::ControllerKind::Abftsmc,
            edits,
            end_step: 9,
            ghosts,
        };
        let text = super::super::session_to_toml(&s);
        let first = text.find("[[edit]]").unwrap_or(text.len());
        format!("{}{before_edits}{}", &text[..first], &text[first..])
    }

    fn both_ways(text: &str) -> (Option<SessionFile>, Result<SessionFile, ScenarioError>) {
        let pieces = by_pieces("s.toml", text, &edit_headers(text)).map_err(|e| e.to_string());
        let Ok(doc) = DeTable::parse(text) else { panic!("TOML") };
        (pieces.unwrap_or_else(|e| panic!("{e}")), whole("s.toml", text, doc))
    }

    #[test]
    fn pieces_read_to_the_session_the_whole_document_reads() {
        let text = log("");
        let (pieces, whole) = both_ways(&text);
        assert_eq!(pieces.as_ref().map(|s| (s.edits.len(), s.ghosts.len())), Some((3, 1)));
        assert_eq!(pieces.ok_or(()), whole.map_err(|_| ()));
    }

    #[test]
    fn pieces_that_do_not_read_cleanly_leave_it_to_the_whole_document() {
        let t = log("");
        // A cut inside a multi-line string: the head does not parse.
        let line = t.lines().find(|l| l.starts_with("description = ")).unwrap_or_default();
        let in_string = t.replacen(line, "description = \'\'\'\nfirst\n[[edit]]\nlast\'\'\'", 1);
        // A head table written after the edits (TOML allows it): a piece has a key of the head.
        let start = t.find("[scenario.command_filter]").unwrap_or_default();
        let end = start + t[start..].find("\n[").unwrap_or_default() + 1;
        let ghost = t.rfind("[[ghost]]").unwrap_or_default();
        let moved = format!("{}{}{}{}", &t[..start], &t[end..ghost], &t[start..end], &t[ghost..]);
        for text in [in_string, moved] {
            let (pieces, whole) = both_ways(&text);
            assert!(pieces.is_none(), "read as pieces:\n{text}");
            let whole = whole.unwrap_or_else(|e| panic!("{e}\n{text}"));
            assert_eq!(whole.edits.len(), 3);
            assert_eq!(read("s.toml", &text, false).ok().flatten(), Some(whole), "{text}");
        }
    }

    #[test]
    fn edit_headers_are_whole_lines() {
        let text = "a = 1\n[[edit]]\nstep = 1\n  [[edit]] # two\n# [[edit]]\ns = \"[[edit]]\"\n[[edit]]x\n[[edit]]";
        let cuts = edit_headers(text);
        assert_eq!(cuts.len(), 3);
        assert!(cuts.iter().all(|&c| text[c..].starts_with("[[edit]]")));
        assert_eq!(line_column(text, cuts[1]), (4, 3));
    }
}
