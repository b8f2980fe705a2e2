//! egui panels and plots. Each `*_ui` function draws its part and returns the commands (and
//! requests the app carries out, such as a file to load) it produced; nothing here talks to the simulation thread directly, so the panels can be tested
//! with egui_kittest alone (DESIGN.md §2).

pub mod flight;
pub mod gains;
pub mod indices;
pub mod layout;
pub mod lesson;
pub mod overlays;
pub mod plots;
pub mod robustness;
pub mod run;
pub mod session_panel;
pub mod state;
pub mod tune;

pub use layout::{AppView, UiOutput, app_ui};
pub use state::UiState;
