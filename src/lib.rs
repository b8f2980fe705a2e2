//! quadlab: a laboratory for fault-tolerant quadrotor control: the 12-state quadrotor of
//! Najafi et al. (2022) with rotor faults, disturbances and model error, under ABFTSMC and its
//! baselines, with the paper's indices; a window to fly and tune it live, and batch runs.
//!
//! ```
//! use quadlab::files::load_scenario;
//! use quadlab::sim::simulator::Sim;
//!
//! let mut scenario = load_scenario(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/hover.toml").as_ref())?;
//! scenario.duration_s = 0.5; // a short run: 5000 steps
//! let mut worst_tilt_rad = 0.0_f64;
//! let report = Sim::new(&scenario, scenario.controller)?
//!     .run(|sample| worst_tilt_rad = worst_tilt_rad.max(sample.state.euler_rad.x.abs()));
//! assert!(report.lost_control.is_none());
//! println!("IAE(z) = {}, worst |φ| = {worst_tilt_rad} rad", report.indices.z.iae);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! `examples/simulate.rs` goes further (the samples, the report, `batch::compare`).
//! `examples/custom_law/` brings a law of its own (`sim::control::api`), registers it
//! (`sim::control::registry::register`) and hands over to quadlab's command line
//! ([`cli::main`]), where it flies like a built-in.
//!
//! # Features
//!
//! - `gui` (default): the window (`app`), the renderer (`render`, `bridge`, `frame`,
//!   `ghost_view`), the panels and plots (`ui`, `view`), off-screen frames and video
//!   (`headless`) and `reproduce`'s figures, with wgpu, winit and egui. Without it
//!   (`default-features = false`) the crate is `sim`, `batch`, `runtime`, `files`, `signals`,
//!   `reproduce`'s runs and tables and `cli` with the batch commands: no GPU driver, no
//!   display, 73 crates instead of 267.
//!
//! # Rooms
//!
//! Rooms, highest first; each may use only the rooms below it (`tests/layering.rs` keeps the
//! table of what each must not import):
//!
//! ```text
//!   cli (the command line: clap, one function per subcommand, `cli::main`; the top room,
//!        |     which `main.rs`, the binary, and a program with its own laws call)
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
//!   render (wgpu)      tune (CMA-ES over a law's gains, train and validate cases)
//!                          |
//!                      sweep (grids and Monte-Carlo campaigns: cells, shards, results, merge)
//!                          |
//!                      batch (compare, replay, overrides, CSV, JSON, tables)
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
//! `bridge` is the one module that knows both. `app`, `headless`, `frame`, `ghost_view`, `ui`,
//! `view`, `bridge` and `render`, and `reproduce`'s figures, need the `gui` feature.

#[cfg(feature = "gui")]
pub mod app;
pub mod batch;
#[cfg(feature = "gui")]
pub mod bridge;
pub mod cli;
pub mod colours;
pub mod files;
pub mod fonts;
#[cfg(feature = "gui")]
pub mod frame;
#[cfg(feature = "gui")]
pub mod ghost_view;
#[cfg(feature = "gui")]
pub mod headless;
#[cfg(feature = "gui")]
pub mod lesson;
#[cfg(feature = "gui")]
pub mod render;
pub mod reproduce;
pub mod runtime;
pub mod signals;
pub mod sim;
pub mod sweep;
pub mod tune;
#[cfg(feature = "gui")]
pub mod ui;
#[cfg(feature = "gui")]
pub mod view;
