//! Sweeps over the fault space (issue 14): a spec ([`spec`]) names a base scenario, the
//! controllers and a grid of axes or a Monte-Carlo campaign over key paths of the scenario
//! schema ([`keys`]); each cell ([`cells`]) is a scenario checked by the scenario rules and
//! flown by every controller.

pub mod cells;
pub mod keys;
pub mod maps;
pub mod merge;
pub mod outdir;
mod raw_spec;
pub mod report;
pub mod resolved;
pub mod rows;
pub mod run;
pub mod spec;
pub mod summary;

pub use cells::{Cell, cell};
pub use spec::{SweepSpec, from_resolved, load_spec, parse_spec};
