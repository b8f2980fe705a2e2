//! Reading scenario files (at most 1 MiB, UTF-8) and applying command-line overrides.

use crate::sim::faults::FaultSite;
use crate::sim::scenario::{
    MAX_FILE_BYTES, MAX_SESSION_FILE_BYTES, Mode, Scenario, ScenarioError, SessionFile, Violation, parse_scenario,
    parse_session_or_scenario, validate,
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
        /// "scenario" or "session log".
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
pub(crate) fn read_text(path: &Path, limit_bytes: usize, what: &'static str) -> Result<String, LoadError> {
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
pub fn load_scenario(path: &Path) -> Result<Scenario, LoadError> {
    let text = read_text(path, MAX_FILE_BYTES, "scenario")?;
    Ok(parse_scenario(&path.display().to_string(), &text)?)
}

/// Reads a session log, or a scenario file as the session of its own controller with no
/// edits, to its end (`quadlab replay` and `quadlab record` take either). A session log is told
/// by its shape (see [`parse_session_or_scenario`]), so one with a wrong or missing `format` is
/// refused for that, not read as a scenario.
pub fn load_session(path: &Path) -> Result<SessionFile, LoadError> {
    let text = read_text(path, MAX_SESSION_FILE_BYTES, "session log")?;
    Ok(parse_session_or_scenario(&path.display().to_string(), &text)?)
}

/// Values given on the command line that replace the file's (`--h`, `--duration`, `--mode`,
/// `--site`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Overrides {
    /// `--h`: step h (s).
    pub h_s: Option<f64>,
    /// `--duration`: run length T (s).
    pub duration_s: Option<f64>,
    /// `--mode`.
    pub mode: Option<Mode>,
    /// `--site`.
    pub site: Option<FaultSite>,
}

impl Overrides {
    /// Applies the overrides to `s` and validates the result again (e.g. a fault time beyond a
    /// shortened `--duration` is refused). On error `s` is unchanged.
    pub fn apply(&self, s: &mut Scenario) -> Result<(), LoadError> {
        let mut out = s.clone();
        let mut flags = Vec::new();
        if let Some(h) = self.h_s {
            out.h_s = h;
            flags.push("--h");
        }
        if let Some(d) = self.duration_s {
            out.duration_s = d;
            flags.push("--duration");
        }
        if let Some(m) = self.mode {
            out.mode = m;
            flags.push("--mode");
        }
        if let Some(site) = self.site {
            out.site = site;
            flags.push("--site");
        }
        validate(&out).map_err(|violation| {
            let flag = match violation.field.as_str() {
                "h_s" if self.h_s.is_some() => "--h".to_string(),
                "duration_s" if self.duration_s.is_some() => "--duration".to_string(),
                _ => format!("after {}", flags.join(", ")),
            };
            LoadError::Override { flag, violation }
        })?;
        *s = out;
        Ok(())
    }
}
