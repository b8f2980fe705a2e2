//! The view model (issue 12, item 2): what the window and the recorder keep of a flight to show
//! it, with no egui, no wgpu and no window. The decimated plot history, the full-rate spectrum
//! buffer, one [`Trace`] per vehicle (the primary one and each ghost alike) and the
//! [`LiveView`] that follows a run: it observes samples, follows edits, restarts, and lists the
//! vehicles for the plots; and the [`RunState`] the panels show. `ui` draws it, `app` and `headless` feed it.

pub mod history;
pub mod live;
pub mod run_state;
pub mod spectrum;
pub mod trace;

pub use history::PlotHistory;
pub use live::LiveView;
pub use run_state::RunState;
pub use spectrum::FullRate;
pub use trace::{GhostTraces, Trace};
