//! Batch commands without a window: apply command-line overrides, run one or several
//! controllers (in parallel) and write CSV, JSON and tables. Files are read by [`crate::files`].
//!
//! This layer does the I/O and threading that `sim` must not; it holds no simulation logic.

pub mod csv_out;
pub mod csv_sidecar;
pub mod format;
pub mod gain_sets;
pub mod json;
pub mod overrides;
pub mod run;
pub mod table;

pub use crate::sim::scenario::is_session_log;
pub use overrides::Overrides;
pub use run::{CsvRunError, Flight, RunOutcome, compare, compare_flights, replay_session, simulate, simulate_to_csv};
