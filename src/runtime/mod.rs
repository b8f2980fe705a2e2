//! The runtime: a named simulation thread that owns the vehicles (`sim::fleet::Fleet`), applies commands only between
//! steps and logs them with their step and simulation time, paces itself to wall clock × speed,
//! hands the latest state to the UI (latest wins) and telemetry in bounded batches (DESIGN.md §3).
//! No GUI code here; the window (`app`) and the tests drive it through [`SimHandle`].
//!
//! A session is its scenario plus the command log: [`replay()`] re-runs a log headlessly, step for
//! step, and gives the same numbers bit for bit.

pub mod command;
pub mod replay;
pub mod snapshot;
pub mod thread;

pub use command::{Command, LoggedEdit, Speed};
pub use replay::{replay, session_file};
pub use snapshot::{Batch, GhostBatch, GhostState, Snapshot};
pub use thread::{SimHandle, spawn};
