//! quadlab: a laboratory for fault-tolerant quadrotor control.
//!
//! Layers (each may use only those below it):
//!
//! ```text
//!   main.rs (clap)  ->  batch (files, CSV, JSON, tables, threads)
//!                           |
//!                          sim (pure: plant, faults, controllers, indices, scenarios)
//! ```
//!
//! The renderer, the window and video join in later issues; `sim` stays free of them.

pub mod batch;
pub mod sim;
