//! quadlab: a laboratory for fault-tolerant quadrotor control.
//!
//! Layers (each may use only those below it):
//!
//! ```text
//!   main.rs (clap)  ->  batch (files, CSV, JSON, tables, threads)      headless (off-screen frames, PNG)
//!                           |                                            |            |
//!                           |                                          bridge ----> render (wgpu only)
//!                           |                                            |
//!                          sim (pure: plant, faults, controllers, indices, scenarios)
//! ```
//!
//! `sim` knows nothing of the GPU; `render` knows nothing of `sim`; `bridge` is the one module
//! that knows both. The window joins in a later issue.

pub mod app;
pub mod batch;
pub mod bridge;
pub mod files;
pub mod frame;
pub mod ghost_view;
pub mod headless;
pub mod render;
pub mod reproduce;
pub mod runtime;
pub mod signals;
pub mod sim;
pub mod ui;
