//! Session log files (issue 5): a live session saved as its scenario, the controller the run
//! started with, the edits applied at their simulation steps and the step it had reached, so
//! that `crate::runtime::replay` re-runs it bit for bit.
//!
//! The file is TOML. The scenario is written in full (every value explicit, as
//! [`scenario_to_toml`](super::scenario_to_toml) writes one) under `[scenario]`; each edit is an
//! `[[edit]]` table with `step` (the index k of the first step that runs with it), `t_s`
//! (informational, `k h`) and exactly one edit key, whose value has the shape of the scenario
//! table of the same meaning. Sub-tables are written as `[edit.<key>]` sections after their
//! `[[edit]]`; an inline table (`inject_fault = { rotor = 1, ... }`) reads the same. `gains` and
//! `disturbance`, `uncertainty`, `reference`, `inject_fault` mean what `[controllers]`,
//! `[disturbance]`, `[uncertainty]`, `[reference]` and a `[[faults]]` table mean in a scenario,
//! keys left out taking the same defaults (for `gains`, spec §9's, not the gains in force: the
//! writer leaves nothing out). For example, paper scenario 1 saved at 30 s with a
//! switch to the sign variant at 10 s and a fault injected at 25 s (the scenario abbreviated):
//!
//! ```toml
//! # quadlab session log: a scenario, the controller the run started with, and the edits applied
//! # at their simulation steps. A replay applies each [[edit]] before step `step` and runs to
//! # `end_step`; `t_s` and `end_t_s` (= step * h_s) are informational.
//!
//! format = "quadlab-session"
//! version = 2
//! controller = "abftsmc"
//! end_step = 300000
//! end_t_s = 30.0
//!
//! [scenario]
//! name = "paper-scenario-1"
//! description = "Paper scenario 1: 40 % sinusoidal intermittent loss on rotors 2 and 3 ..."
//! duration_s = 60.0
//! h_s = 0.0001
//! mode = "position"
//! site = "rotor"
//! controller = "abftsmc"
//!
//! [scenario.vehicle]
//! gravity_mps2 = 9.81
//! mass_kg = 1.0
//! # ... every parameter, then [scenario.uncertainty], [scenario.disturbance],
//! # [scenario.reference], [[scenario.faults]], [scenario.controllers.<law>.<channel>] ...
//!
//! [[edit]]
//! step = 100000
//! t_s = 10.0
//! controller = "abftsmc-sign"
//!
//! [[edit]]
//! step = 250000
//! t_s = 25.0
//!
//! [edit.inject_fault]
//! rotor = 1
//! start_s = 25.0
//! shape = "step"
//! effectiveness = 0.5
//! ```
//!
//! The other edit keys: `gains` (a `[controllers]` table, written as `[edit.gains.<law>.<channel>]`
//! sections), `clear_faults = true`, `clear_fault = 3`, `disturbance`, `uncertainty`,
//! `reference` (with its `kind`), `mode = "attitude"`, `site = "channel"`.
//!
//! Version 2 adds the ghosts that flew beside the vehicle (issue 6), after the edits: each a
//! `[[ghost]]` with `controller` and, for a ghost with a gain set of its own, `[ghost.gains.<law>.<channel>]`
//! sections. A ghost takes the scenario-level edits (faults, disturbance, uncertainty,
//! reference, mode, site), not the controller and gain edits, so these keys fix it. Version 1
//! files (no ghosts) are read as before.
//!
//! [`parse_session`] refuses, naming the file, line, column and dotted key: another `format`, a
//! `version` this build does not read, unknown keys, an invalid scenario (keys `scenario.…`), an
//! `[[edit]]` without exactly one edit key (`edit[3]`), steps that decrease or pass the
//! scenario's N, an `end_step` beyond N or before the last edit, edit values that break the
//! scenario's rules (`edit[2].gains.surface.phi.beta`) and more than [`MAX_EDITS`] edits
//! (`edit[100000]`). An injected fault obeys the `[[faults]]` rules except that its times need
//! not lie in the run (a fault injected live is shifted to the time of injection, so it may end
//! after T).
//!
//! A file is a session log by its shape (a top-level `format`, `version`, `end_step`,
//! `[scenario]`, `[[edit]]` or `[[ghost]]`; [`parse_session_or_scenario`]), so a misspelt or
//! missing `format` is reported as such. A `gains` edit is kept in memory as a
//! [`GainEdit`](crate::sim::control::gain_edit::GainEdit) (the gains that differ from spec §9's)
//! and a long log is read one `[[edit]]` at a time (`super::session_read`).

use super::error::ScenarioError;
use super::model::Scenario;
use super::parse::error_at;
use super::session_raw::{RawSession, raw_edit, raw_ghost, raw_step};
use super::write::{raw_scenario, toml_text};
use crate::sim::control::ControllerKind;
use crate::sim::simulator::LoggedEdit;

/// The `format` key of every session log.
pub const SESSION_FORMAT: &str = "quadlab-session";

/// The session format version this build writes. It reads this one and version 1 (the same
/// without ghosts).
pub const SESSION_FORMAT_VERSION: u32 = 2;

/// Largest session file accepted (bytes): 32 MiB. A gains edit is written in full (about 2 KB),
/// so this holds some 16,000 of them.
pub const MAX_SESSION_FILE_BYTES: usize = 32 << 20;

/// The comment a written session log starts with.
const HEADER: &str = "# quadlab session log: a scenario, the controller the run started with, and the edits applied\n\
                      # at their simulation steps. A replay applies each [[edit]] before step `step` and runs to\n\
                      # `end_step`; `t_s` and `end_t_s` (= step * h_s) are informational.\n\n";

/// A saved live session: everything a replay needs.
#[derive(Clone, Debug, PartialEq)]
pub struct SessionFile {
    /// The scenario as loaded when the run started (validated).
    pub scenario: Scenario,
    /// The controller the run started with (edits may switch it later).
    pub controller: ControllerKind,
    /// The edits, in order of `step` (never decreasing), each at most the scenario's N.
    pub edits: Vec<LoggedEdit>,
    /// The step the live session had reached when saved, `last edit's step ≤ end_step ≤ N`: a
    /// replay runs to it.
    pub end_step: u64,
    /// The ghosts flying beside the vehicle when it was saved (at most five); each is fixed by
    /// its spec, the scenario and the edits that are shared (`Edit::is_shared`).
    pub ghosts: Vec<crate::sim::ghost::GhostSpec>,
}

/// `s` as a session log that [`parse_session`] reads back to `s`, bit for bit.
///
/// A session that breaks a rule (built in code) is written as it is; reading it reports the rule.
pub fn session_to_toml(s: &SessionFile) -> String {
    let raw = RawSession {
        format: SESSION_FORMAT.to_string(),
        version: i64::from(SESSION_FORMAT_VERSION),
        controller: s.controller.name().to_string(),
        end_step: raw_step(s.end_step),
        end_t_s: Some(s.end_step as f64 * s.scenario.h_s),
        scenario: raw_scenario(&s.scenario),
        edit: s.edits.iter().map(raw_edit).collect(),
        ghost: s.ghosts.iter().map(raw_ghost).collect(),
    };
    format!("{HEADER}{}", toml_text(&raw))
}

/// Most `[[edit]]` tables a session log may hold: 100,000, refused above with the first edit
/// past the limit (issue 11). A session with one edit per frame at 60 Hz reaches it after 28
/// minutes of continuous dragging; a live session takes no edit past it
/// ([`crate::sim::simulator::log_edit`]), so no log it saves is refused for its edit count. (The
/// writer writes a gain edit in full, about 2 kB, so a log of more than about 16,000 gain edits
/// passes [`MAX_SESSION_FILE_BYTES`] first and is refused for its size.)
pub const MAX_EDITS: usize = 100_000;

/// Parse and check a session log's text. `file_name` is the name used in messages.
pub fn parse_session(file_name: &str, text: &str) -> Result<SessionFile, ScenarioError> {
    let session = super::session_read::read(file_name, text, false)?;
    session.ok_or_else(|| error_at(file_name, text, None, String::new(), "not a session log".to_string()))
}

/// Parse a session log, or a scenario file as the session of its own controller with no edits
/// that runs to its end (`quadlab replay` and `quadlab record` take either). A file is a session
/// log by its shape: a top-level `format`, `version`, `end_step`, `[scenario]`, `[[edit]]` or
/// `[[ghost]]`, none of which a scenario has.
pub fn parse_session_or_scenario(file_name: &str, text: &str) -> Result<SessionFile, ScenarioError> {
    if let Some(session) = super::session_read::read(file_name, text, true)? {
        return Ok(session);
    }
    let scenario = super::parse_scenario(file_name, text)?;
    Ok(SessionFile {
        controller: scenario.controller,
        edits: Vec::new(),
        end_step: scenario.steps(),
        ghosts: Vec::new(),
        scenario,
    })
}

/// Whether `text` is TOML with a session log's shape (see [`parse_session_or_scenario`]).
pub fn is_session_log(text: &str) -> bool {
    super::session_read::has_session_shape(text)
}
