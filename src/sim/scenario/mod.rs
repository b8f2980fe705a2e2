//! Scenario files: TOML with `deny_unknown_fields`, parsed into validated types (DESIGN §4.6).
//!
//! [`parse_scenario`] turns a file's text into a [`Scenario`]; [`validate`] checks a typed one
//! again (after command-line overrides). Both name the offending key by its dotted path as the
//! file spells it (`controllers.surface.phi.beta`, `faults[1].start_s`); a file error adds the
//! file name, line and column. [`scenario_to_toml`] writes a scenario back, every value explicit;
//! [`session_to_toml`] and [`parse_session`] write and read a live session's log (a scenario plus
//! its edits). This module reads no files: the caller passes the text.

pub mod bounds;
mod check_edit;
mod convert;
mod error;
mod gain_set;
mod locate;
mod model;
mod parse;
mod raw;
mod raw_gains;
mod session_edits;
mod session_file;
mod session_raw;
mod session_read;
mod shapes;
mod validate;
mod validate_gains;
mod write;
mod write_shapes;

pub use check_edit::check_edit;
pub use error::{ScenarioError, Violation};
pub use gain_set::{gains_over, parse_gain_set};
pub use model::{MAX_FAULTS, MAX_STEPS, Mode, Scenario};
pub use parse::{MAX_FILE_BYTES, PAPER_SCENARIO_1_TOML, builtin_default, parse_scenario};
#[cfg_attr(not(feature = "gui"), allow(unused_imports))] // the window's scripts use them
pub(crate) use parse::{located, toml_error};
pub use session_file::{
    MAX_EDITS, MAX_SESSION_FILE_BYTES, SESSION_FORMAT, SESSION_FORMAT_VERSION, SessionFile, is_session_log,
    parse_session, parse_session_or_scenario, session_to_toml,
};
pub use validate::validate;
pub use write::scenario_to_toml;
