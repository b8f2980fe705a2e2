//! Sweeps over the fault space (issue 14): a spec ([`spec`]) names a base scenario, the
//! controllers and a grid of axes or a Monte-Carlo campaign over key paths of the scenario
//! schema ([`keys`]); each cell ([`cells`]) is a scenario checked by the scenario rules and
//! flown by every controller.

pub mod cells;
pub mod keys;
mod raw_spec;
pub mod spec;

pub use cells::{Cell, cell};
pub use spec::{SweepSpec, load_spec, parse_spec};
