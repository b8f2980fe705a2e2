//! The pure, deterministic simulation core: no clock, threads, I/O, GPU or GUI.
//!
//! f64 throughout, typed state, every number from `shared/spec/control-spec.md`.

pub mod channels;
pub mod control;
pub mod disturbance;
pub mod faults;
pub mod fleet;
pub mod ghost;
pub mod math;
pub mod metrics;
pub mod mixer;
pub mod outer_loop;
pub mod plant;
pub mod reference;
pub mod scenario;
pub mod simulator;
pub mod state;
pub mod telemetry;
pub mod trig;
pub mod vehicle;
