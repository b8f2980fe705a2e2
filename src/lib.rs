//! quadlab: a laboratory for fault-tolerant quadrotor control.
//!
//! Rooms, lowest first; each may use only the rooms below it (`tests/layering.rs` keeps the
//! table of what each must not import):
//!
//! ```text
//!   main.rs + cli/ (clap, one function per subcommand; the binary, not a room)
//!        |
//!   app (winit event loop, window GPU, scripts, jobs)     reproduce (the paper's tables and figures)
//!        |                                                     |
//!   headless (off-screen frames, PNG, video)  <----------------+
//!        |
//!   frame (3D pass, then egui, into any view)    ghost_view (the ghosts in the 3D scene)
//!        |                                             |
//!   ui (egui panels and plots) ------------------------+
//!        |
//!   view (the view model: plot history, spectrum buffer, traces, the live view; no egui, wgpu)
//!        |
//!   bridge (sim f64/nalgebra -> render f32/glam)
//!        |            \
//!   render (wgpu)      batch (compare, replay, overrides, CSV, JSON, tables)
//!                          |
//!                      runtime (the simulation thread, commands, latest-wins hand-off)
//!                          |
//!                      sim (pure: plant, faults, controllers, indices, scenarios, ghosts)
//!
//!   files (reading scenario files and session logs, which sim parses; the one atomic writer)
//!   and signals (SIGINT, SIGTERM, SIGHUP): the rooms that read or write files or stop on a
//!   signal use them (sim never does; ui never reads files, the app loads what it asks for).
//! ```
//!
//! `sim` knows nothing of the GPU, threads, clocks or files; `render` knows nothing of `sim`;
//! `bridge` is the one module that knows both.

#[cfg(feature = "gui")]
pub mod app;
pub mod batch;
#[cfg(feature = "gui")]
pub mod bridge;
pub mod files;
#[cfg(feature = "gui")]
pub mod frame;
#[cfg(feature = "gui")]
pub mod ghost_view;
#[cfg(feature = "gui")]
pub mod headless;
#[cfg(feature = "gui")]
pub mod render;
pub mod reproduce;
pub mod runtime;
pub mod signals;
pub mod sim;
#[cfg(feature = "gui")]
pub mod ui;
#[cfg(feature = "gui")]
pub mod view;
