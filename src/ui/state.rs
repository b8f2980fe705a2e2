//! What the UI remembers between frames: drafts being edited, the camera, the plot window.

use crate::render::{Camera, CameraPreset};
use crate::sim::channels::{Channel, Rotor};
use crate::sim::control::gains::ControllerGains;
use crate::sim::disturbance::Disturbance;
use crate::sim::faults::FaultShape;

/// Time window of the plots.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlotWindow {
    /// The last 5 s.
    Last5,
    /// The last 20 s.
    Last20,
    /// The last 60 s.
    Last60,
    /// Everything kept.
    All,
}

impl PlotWindow {
    /// Every choice, in menu order.
    pub const ALL: [PlotWindow; 4] = [PlotWindow::Last5, PlotWindow::Last20, PlotWindow::Last60, PlotWindow::All];

    /// Seconds shown (`None`: all).
    pub fn seconds(self) -> Option<f64> {
        match self {
            PlotWindow::Last5 => Some(5.0),
            PlotWindow::Last20 => Some(20.0),
            PlotWindow::Last60 => Some(60.0),
            PlotWindow::All => None,
        }
    }

    /// The menu label.
    pub fn label(self) -> &'static str {
        match self {
            PlotWindow::Last5 => "5 s",
            PlotWindow::Last20 => "20 s",
            PlotWindow::Last60 => "60 s",
            PlotWindow::All => "all",
        }
    }
}

/// A fault being composed in the faults panel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaultDraft {
    /// The rotor (or channel at the channel site).
    pub actuator: Rotor,
    /// The time law.
    pub shape: FaultShape,
    /// Start now (`None`) or at this simulation time (s).
    pub start_s: Option<f64>,
}

/// A ghost being composed in the controller panel (issue 6).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GhostDraft {
    /// Its controller.
    pub controller: crate::sim::control::ControllerKind,
    /// Fly the gains being edited now (a copy: later edits tune the primary vehicle only)
    /// rather than the scenario's.
    pub with_edited_gains: bool,
}

/// The UI's own state.
#[derive(Clone, Debug, PartialEq)]
pub struct UiState {
    /// Gains as edited; sent when valid.
    pub gains: ControllerGains,
    /// The channel whose gains are shown.
    pub gains_channel: Channel,
    /// The gains panel's "all" tab (issue 17, item 2): one edit sets the gain on all four
    /// channels; the fields show [`UiState::gains_channel`]'s values.
    pub gains_all: bool,
    /// Whether a reset keeps the ghosts (the run panel's "keep ghosts" box; issue 17, item 2).
    pub reset_keeps_ghosts: bool,
    /// The run panel's "jump to" field (s).
    pub seek_s: f64,
    /// The last validation message of the gains panel, if the draft is invalid.
    pub gains_error: Option<String>,
    /// The fault being composed.
    pub fault: FaultDraft,
    /// The 3D camera.
    pub camera: Camera,
    /// The preset the camera came from (`Free` once the user moved it).
    pub camera_preset: CameraPreset,
    /// Plot time window.
    pub plot_window: PlotWindow,
    /// Which plot is shown.
    pub plot_tab: super::plots::PlotTab,
    /// Show the key help overlay.
    pub show_help: bool,
    /// A line for the status bar (screenshot written, command refused, ...).
    pub status: Option<String>,
    /// The disturbance settings as last sent.
    pub disturbance: Disturbance,
    /// Uncertainty, reference, mode and site as last sent.
    pub flight: super::flight::FlightDraft,
    /// The scenario file path typed into the load field.
    pub load_path: String,
    /// Why the last load failed, if it did.
    pub load_error: Option<String>,
    /// What the session panel asked of the window this frame (the window clears it).
    pub requests: super::session_panel::SessionRequests,
    /// What the session panel shows (the window fills it in).
    pub session: super::session_panel::SessionStatus,
    /// The ghost the controller panel would add.
    pub ghost: GhostDraft,
    /// Which index the side-by-side table shows with ghosts: 0 IAE, 1 ISE, 2 ITAE.
    pub compare_index: usize,
    /// Draw the ghosts side by side (they fly the same path and would hide one another) rather
    /// than where they are.
    pub spread_ghosts: bool,
    /// The side panel's sections by title: open or collapsed, as the user left them (the window
    /// remembers them between runs; a section not in here has its default).
    pub sections: std::collections::BTreeMap<String, bool>,
    /// The robustness view: the sweep shown, its choices, a background sweep (issue 14).
    pub robust: super::robustness::RobustState,
    /// The tune panel: the gains ticked, the budget, a search and its result (issue 15).
    pub tune: super::tune::TuneState,
    /// The UI scale: egui's zoom factor (1 = 100 %), which the window applies; the 3D view's
    /// text follows it (issue 16, item 1).
    pub ui_scale: f32,
    /// Presentation mode (`--present`, key `p`): the side panel folded away, the 3D view and
    /// one large plot tab.
    pub present: bool,
    /// The panels are drawn for a video (`record --layout present`): no buttons in the plot
    /// panel, only the plots.
    pub for_video: bool,
    /// Draw the plots' legends (the plot row's "legends" box).
    pub plot_legends: bool,
}

/// The UI scales the text-size control offers.
pub const UI_SCALE_RANGE: (f32, f32) = (0.5, 3.0);

impl UiState {
    /// The state for a session starting with `gains` (and the default disturbance; see
    /// [`UiState::for_scenario`]).
    pub fn new(gains: ControllerGains) -> UiState {
        UiState {
            gains,
            gains_channel: Channel::Phi,
            gains_all: false,
            reset_keeps_ghosts: true,
            seek_s: 0.0,
            gains_error: None,
            fault: FaultDraft {
                actuator: Rotor::new(1).unwrap_or_else(|| unreachable!("rotor 1 exists")),
                shape: FaultShape::Step { effectiveness: 0.5 },
                start_s: None,
            },
            camera: Camera { follow: true, ..Camera::default() },
            camera_preset: CameraPreset::Chase,
            plot_window: PlotWindow::Last20,
            plot_tab: super::plots::PlotTab::Surfaces,
            show_help: false,
            status: None,
            disturbance: Disturbance::default(),
            flight: super::flight::FlightDraft {
                uncertainty: crate::sim::vehicle::Uncertainty::default(),
                reference: super::flight::ReferenceChoice::Scenario,
                mode: crate::sim::scenario::Mode::Position,
                site: crate::sim::faults::FaultSite::Rotor,
            },
            load_path: String::new(),
            load_error: None,
            requests: Default::default(),
            session: Default::default(),
            ghost: GhostDraft {
                controller: crate::sim::control::ControllerKind::AbftsmcSign,
                with_edited_gains: false,
            },
            compare_index: 0,
            spread_ghosts: true,
            sections: Default::default(),
            robust: Default::default(),
            tune: Default::default(),
            ui_scale: 1.0,
            present: false,
            for_video: false,
            plot_legends: false,
        }
    }

    /// The state for a session of `scenario`: its gains, disturbance and flight settings.
    pub fn for_scenario(scenario: &crate::sim::scenario::Scenario) -> UiState {
        UiState {
            disturbance: scenario.disturbance,
            flight: super::flight::FlightDraft::of(scenario),
            ..UiState::new(scenario.gains)
        }
    }

    /// Keep the drafts in step with an edit that did not come from the panels (a script, a
    /// replayed session log), so that the panels show what is flying in a run of `scenario`.
    pub fn follow(&mut self, edit: &crate::sim::simulator::Edit, scenario: &crate::sim::scenario::Scenario) {
        use crate::sim::simulator::Edit;
        if let Edit::Reference(r) = edit
            && *r == scenario.reference
        {
            // The scenario's own reference is shown as the scenario's, not as an equal preset.
            self.flight.reference = super::flight::ReferenceChoice::Scenario;
            return;
        }
        match edit {
            Edit::Gains(g) => {
                self.gains = g.gains();
                self.gains_error = None;
            }
            Edit::Disturbance(d) => self.disturbance = *d,
            Edit::Uncertainty(u) => self.flight.uncertainty = *u,
            Edit::Mode(m) => self.flight.mode = *m,
            Edit::Site(s) => self.flight.site = *s,
            Edit::Reference(r) => self.flight.reference = super::flight::ReferenceChoice::of(r),
            Edit::Controller(_) | Edit::InjectFault(_) | Edit::ClearFaults | Edit::ClearFault(_) => {}
        }
    }

    /// Back to `scenario`'s settings after a reset or a load; the camera, the plot choices and
    /// the load field stay as the user left them.
    pub fn restart(&mut self, scenario: &crate::sim::scenario::Scenario) {
        self.gains = scenario.gains;
        self.gains_error = None;
        self.disturbance = scenario.disturbance;
        self.flight = super::flight::FlightDraft::of(scenario);
    }
}
