//! Live flight settings (uncertainty, reference, mode, fault site) and asking to load another
//! scenario file from the window (issue 4, panels: "disturbances and uncertainty ... reference
//! trajectory choice; mode and site", "load a scenario file"). The panel never reads the file:
//! it returns a [`LoadRequest`] that the app carries out after the egui pass.

use std::path::PathBuf;

use egui::Ui;

use crate::runtime::Command;
use crate::sim::faults::FaultSite;
use crate::sim::reference::Reference;
use crate::sim::scenario::{Mode, Scenario, check_edit};
use crate::sim::simulator::Edit;
use crate::sim::vehicle::Uncertainty;

use super::state::UiState;

/// The trajectories the reference menu offers: the scenario file's own, and quadlab's presets
/// (centred on the paper's 3 m altitude; waypoint paths and steps come from files only).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReferenceChoice {
    /// Whatever the scenario file set.
    Scenario,
    /// Paper Table 2 (with the absolute values).
    Table2,
    /// Table 2 without the absolute values (spec ablation).
    Table2Smooth,
    /// Hold (0, 0, 3) m, yaw 0.
    Hover,
    /// A 2 m circle at 3 m, 20 s per lap.
    Circle,
    /// A 4 m × 2 m figure eight at 3 m, 20 s per figure.
    FigureEight,
    /// A 2 m helix from 1 m, 20 s per turn, climbing 0.1 m/s.
    Helix,
    /// Set by a script or a session log, and none of the above (not offered in the menu).
    Other,
}

impl ReferenceChoice {
    /// Every choice, in menu order.
    pub const ALL: [ReferenceChoice; 7] = [
        ReferenceChoice::Scenario,
        ReferenceChoice::Table2,
        ReferenceChoice::Table2Smooth,
        ReferenceChoice::Hover,
        ReferenceChoice::Circle,
        ReferenceChoice::FigureEight,
        ReferenceChoice::Helix,
    ];

    /// The menu label.
    pub fn label(self) -> &'static str {
        match self {
            ReferenceChoice::Scenario => "the scenario's",
            ReferenceChoice::Table2 => "Table 2 (paper)",
            ReferenceChoice::Table2Smooth => "Table 2, smooth",
            ReferenceChoice::Hover => "hover at 3 m",
            ReferenceChoice::Circle => "circle, r 2 m, 20 s",
            ReferenceChoice::FigureEight => "figure eight, 4 × 2 m, 20 s",
            ReferenceChoice::Helix => "helix, r 2 m, 0.1 m/s climb",
            ReferenceChoice::Other => "set by a script or log",
        }
    }

    /// The choice that flies `r`: a preset equal to it, else [`ReferenceChoice::Other`] (the
    /// scenario's own reference is not told apart from an equal preset).
    pub fn of(r: &Reference) -> ReferenceChoice {
        ReferenceChoice::ALL.into_iter().find(|c| c.preset().as_ref() == Some(r)).unwrap_or(ReferenceChoice::Other)
    }

    /// The trajectory of this choice for a session of `scenario`.
    pub fn reference(self, scenario: &Scenario) -> Reference {
        self.preset().unwrap_or_else(|| scenario.reference.clone())
    }

    /// The preset's trajectory (`None` for the scenario's own and for `Other`).
    pub fn preset(self) -> Option<Reference> {
        let c = [0.0, 0.0, 3.0];
        Some(match self {
            ReferenceChoice::Scenario | ReferenceChoice::Other => return None,
            ReferenceChoice::Table2 => Reference::Table2 { smooth: false },
            ReferenceChoice::Table2Smooth => Reference::Table2 { smooth: true },
            ReferenceChoice::Hover => Reference::Hover { position_m: c, yaw_rad: 0.0 },
            ReferenceChoice::Circle => Reference::Circle { center_m: c, radius_m: 2.0, period_s: 20.0, yaw_rad: 0.0 },
            ReferenceChoice::FigureEight => Reference::FigureEight {
                center_m: c,
                half_width_m: 2.0,
                half_height_m: 1.0,
                period_s: 20.0,
                yaw_rad: 0.0,
            },
            ReferenceChoice::Helix => Reference::Helix {
                center_m: [0.0, 0.0, 1.0],
                radius_m: 2.0,
                period_s: 20.0,
                climb_mps: 0.1,
                yaw_rad: 0.0,
            },
        })
    }
}

/// The live flight settings as last sent (reset to the scenario's at every reset or load).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightDraft {
    /// Parametric uncertainty of the plant.
    pub uncertainty: Uncertainty,
    /// The reference flown.
    pub reference: ReferenceChoice,
    /// Position or attitude mode.
    pub mode: Mode,
    /// Where faults act.
    pub site: FaultSite,
}

impl FlightDraft {
    /// The settings `scenario` starts with.
    pub fn of(scenario: &Scenario) -> FlightDraft {
        FlightDraft {
            uncertainty: scenario.uncertainty,
            reference: ReferenceChoice::Scenario,
            mode: scenario.mode,
            site: scenario.site,
        }
    }
}

/// Uncertainty scales and drag; one command per change, checked by the scenario rules.
pub fn uncertainty_ui(ui: &mut Ui, state: &mut UiState, scenario: &Scenario) -> Option<Command> {
    let mut u = state.flight.uncertainty;
    let mut changed = false;
    ui.label("parametric uncertainty (plant / nominal)");
    changed |= ui.add(egui::Slider::new(&mut u.mass_scale, 0.5..=2.0).text("mass ×")).changed();
    changed |= ui.add(egui::Slider::new(&mut u.inertia_scale, 0.5..=2.0).text("inertia ×")).changed();
    changed |= ui.add(egui::Slider::new(&mut u.linear_drag_nspm, 0.0..=2.0).text("drag (N s/m)")).changed();
    if !changed {
        return None;
    }
    let edit = Edit::Uncertainty(u);
    match check_edit(scenario, &edit) {
        Ok(()) => {
            state.flight.uncertainty = u;
            Some(Command::Edit(edit))
        }
        Err(e) => {
            state.status = Some(format!("uncertainty refused: {e}"));
            None
        }
    }
}

/// The reference, mode and fault site; one command per change.
pub fn flight_ui(ui: &mut Ui, state: &mut UiState, scenario: &Scenario) -> Vec<Command> {
    let mut out = Vec::new();
    let f = &mut state.flight;
    let mut choice = f.reference;
    egui::ComboBox::from_label("reference").selected_text(choice.label()).show_ui(ui, |ui| {
        for c in ReferenceChoice::ALL {
            ui.selectable_value(&mut choice, c, c.label());
        }
    });
    if choice != f.reference {
        let edit = Edit::Reference(choice.reference(scenario));
        match check_edit(scenario, &edit) {
            Ok(()) => {
                f.reference = choice;
                out.push(Command::Edit(edit));
            }
            Err(e) => state.status = Some(format!("reference refused: {e}")),
        }
    }
    let f = &mut state.flight;
    ui.horizontal(|ui| {
        ui.label("mode");
        for m in [Mode::Position, Mode::Attitude] {
            if ui.radio(f.mode == m, m.name()).clicked() && f.mode != m {
                f.mode = m;
                out.push(Command::Edit(Edit::Mode(m)));
            }
        }
    });
    ui.horizontal(|ui| {
        ui.label("fault site");
        for s in [FaultSite::Rotor, FaultSite::Channel] {
            if ui.radio(f.site == s, s.name()).clicked() && f.site != s {
                f.site = s;
                out.push(Command::Edit(Edit::Site(s)));
            }
        }
    });
    out
}

/// The load panel asked to fly the scenario file at `path` (the app reads it and, if it cannot,
/// puts the loader's message in [`UiState::load_error`], which the panel shows).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoadRequest {
    /// The file named in the panel's field (trimmed).
    pub path: PathBuf,
}

/// A path field and a load button (files can also be dropped on the window).
pub fn load_ui(ui: &mut Ui, state: &mut UiState) -> Option<LoadRequest> {
    let mut out = None;
    ui.horizontal(|ui| {
        let field =
            ui.add(egui::TextEdit::singleline(&mut state.load_path).hint_text("scenario.toml").desired_width(180.0));
        let enter = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        if ui.button("load").on_hover_text("or drop a .toml file on the window").clicked() || enter {
            out = Some(LoadRequest { path: PathBuf::from(state.load_path.trim()) });
        }
    });
    if let Some(e) = &state.load_error {
        ui.colored_label(egui::Color32::from_rgb(0xD5, 0x5E, 0x00), e);
    }
    out
}
