//! Reading a scenario file or a session log from the disk: refused over its size limit before
//! it is read whole, refused if not UTF-8, then parsed and checked by the scenario rules.
//! [`LoadError`] also carries the command line's override errors (`batch::Overrides`), so that
//! everything wrong with "the scenario the user asked for" is one type with one set of messages.

use crate::sim::control::ControllerKind;
use crate::sim::control::gains::ControllerGains;
use crate::sim::scenario::{
    MAX_FILE_BYTES, MAX_SESSION_FILE_BYTES, Scenario, ScenarioError, SessionFile, Violation, parse_gain_set,
    parse_scenario, parse_session_or_scenario,
};
use std::io::Read;
use std::path::Path;

/// Why a scenario could not be loaded or overridden.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be read.
    #[error("{path}: cannot read: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is larger than its kind's limit.
    #[error("{path}: file is larger than {limit_bytes} bytes, the limit for a {what}")]
    TooLarge {
        /// The file.
        path: String,
        /// The limit (bytes).
        limit_bytes: usize,
        /// "scenario", "session log" or "gain set".
        what: &'static str,
    },
    /// The file is not UTF-8 text.
    #[error("{path}: not UTF-8 text: {source}")]
    NotText {
        /// The file.
        path: String,
        /// Where decoding failed.
        source: std::string::FromUtf8Error,
    },
    /// The file broke a rule.
    #[error("{0}")]
    Invalid(#[from] ScenarioError),
    /// A command-line override broke a rule.
    #[error("{flag}: {violation}")]
    Override {
        /// The flag that was applied last, e.g. `--duration`.
        flag: String,
        /// The rule broken after applying the overrides.
        violation: Violation,
    },
}

/// The text of `path`, refusing files over `limit_bytes` before reading them whole.
pub fn read_text(path: &Path, limit_bytes: usize, what: &'static str) -> Result<String, LoadError> {
    let name = path.display().to_string();
    let io = |source| LoadError::Io { path: name.clone(), source };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    // Read one byte past the limit: a file that grows between stat and read is still caught.
    file.take(limit_bytes as u64 + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() > limit_bytes {
        return Err(LoadError::TooLarge { path: name, limit_bytes, what });
    }
    String::from_utf8(bytes).map_err(|source| LoadError::NotText { path: name.clone(), source })
}

/// Reads and validates the scenario file at `path`, refusing files over 1 MiB before reading.
///
/// ```
/// use quadlab::files::load_scenario;
///
/// let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
/// let hover = load_scenario(&dir.join("scenarios/hover.toml"))?;
/// assert_eq!((hover.name.as_str(), hover.duration_s, hover.faults.len()), ("hover", 20.0, 0));
/// // A file that breaks a rule is refused, naming the file, line, column, field and rule.
/// let bad = tempfile::NamedTempFile::new()?;
/// std::fs::write(bad.path(), "name = \"short\"\nduration_s = -1.0\n")?;
/// let e = load_scenario(bad.path()).unwrap_err().to_string();
/// assert!(e.contains(":2:1: field `duration_s`: must satisfy 0 < duration_s"), "{e}");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn load_scenario(path: &Path) -> Result<Scenario, LoadError> {
    let text = read_text(path, MAX_FILE_BYTES, "scenario")?;
    Ok(parse_scenario(&path.display().to_string(), &text)?)
}

/// Reads the gain-set file at `path` (a scenario's `[controllers]` tables, see
/// [`parse_gain_set`]) and layers it over `base`'s gains; `flown` are the controllers it is for.
pub fn load_gain_set(path: &Path, base: &Scenario, flown: &[ControllerKind]) -> Result<ControllerGains, LoadError> {
    let text = read_text(path, MAX_FILE_BYTES, "gain set")?;
    Ok(parse_gain_set(&path.display().to_string(), &text, base, flown)?)
}

/// Reads a session log, or a scenario file as the session of its own controller with no
/// edits, to its end (`quadlab replay` and `quadlab record` take either). A session log is told
/// by its shape (see [`parse_session_or_scenario`]), so one with a wrong or missing `format` is
/// refused for that, not read as a scenario.
pub fn load_session(path: &Path) -> Result<SessionFile, LoadError> {
    let text = read_text(path, MAX_SESSION_FILE_BYTES, "session log")?;
    Ok(parse_session_or_scenario(&path.display().to_string(), &text)?)
}
