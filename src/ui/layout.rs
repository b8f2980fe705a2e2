//! The window's layout: controls on the left, plots at the bottom, the 3D view in the middle
//! (drawn underneath by the renderer; the central panel is transparent).

use egui::Ui;

use crate::render::CameraPreset;
use crate::runtime::Command;
use crate::sim::channels::Channel;
use crate::sim::scenario::Scenario;
use crate::view::RunState;

use super::flight::{LoadRequest, flight_ui, load_ui, uncertainty_ui};
use super::gains::gains_ui;
use super::plots::{PlotTab, PlotVehicle, plots_ui};
use super::run::{controller_ui, disturbance_ui, faults_ui, ghosts_ui, run_ui};
use super::state::{PlotWindow, UiState};

/// What the UI shows this frame.
pub struct AppView<'a> {
    /// Where the run stands (the window's latest snapshot, or the recorder's flight).
    pub run: &'a RunState,
    /// What the plots show of each vehicle, the primary one first (then its ghosts). The
    /// primary's gains, controller and t̄ are taken from the panels' draft and the run state.
    pub vehicles: &'a [PlotVehicle<'a>],
    /// The scenario flown.
    pub scenario: &'a Scenario,
    /// Frames per second of the window (for the status line).
    pub fps: f64,
    /// The renderer has already painted [`panel_fill`] under the panels, so egui leaves them
    /// unfilled. On a CPU rasteriser filling the panels was a third of egui's cost per frame;
    /// a clear is nearly free.
    pub panels_prefilled: bool,
    /// The lesson under way, if one is (issue 17): its caption over the 3D view.
    pub lesson: Option<super::lesson::LessonView>,
    /// The lessons the menu offers.
    pub lesson_names: &'a [&'a str],
}

/// What the UI produced in one frame: commands for the simulation thread, and what the app
/// must carry out itself (the panels never read files).
#[derive(Debug, Default)]
pub struct UiOutput {
    /// Commands for the simulation thread, in the order the panels sent them.
    pub commands: Vec<Command>,
    /// The load panel asked to fly a scenario file.
    pub load: Option<LoadRequest>,
    /// The robustness view asked to open a sweep, or to start or cancel one.
    pub robust: Option<super::robustness::RobustRequest>,
    /// The tune panel asked to start or cancel a search.
    pub tune: Option<super::tune::TuneRequest>,
    /// The plot row's freeze button: freeze the vehicle's traces (`true`) or drop them.
    pub freeze: Option<bool>,
    /// The lessons menu or the caption's buttons.
    pub lesson: Option<super::lesson::LessonRequest>,
    /// The area the panels left for the 3D view (points): the frame less the panels as they
    /// were drawn this frame (resized, scaled, or folded away in presentation mode).
    pub scene_rect: Option<egui::Rect>,
}

/// The panels' background colour (egui's own, for the theme in use).
pub fn panel_fill(ctx: &egui::Context) -> egui::Color32 {
    ctx.global_style().visuals.panel_fill
}

/// Width of the left panel (points), as it starts; the user may drag it between
/// [`SIDE_PANEL_RANGE`]'s ends.
pub const SIDE_PANEL_WIDTH: f32 = 300.0;
/// The side panel's narrowest and widest (points).
pub const SIDE_PANEL_RANGE: (f32, f32) = (220.0, 640.0);
/// Height of the plot panel (points).
pub const PLOT_PANEL_HEIGHT: f32 = 230.0;
/// The plot panel's share of the window's height in presentation mode.
pub const PRESENT_PLOT_SHARE: f32 = 0.5;

/// A collapsible section of the side panel titled `name`: it starts open or collapsed as
/// `state.sections` has it (what the window remembered), else as `default_open`, and
/// `state.sections` follows the user's clicks.
fn section(ui: &mut Ui, state: &mut UiState, name: &str, default_open: bool, add: impl FnOnce(&mut Ui, &mut UiState)) {
    let open = state.sections.get(name).copied().unwrap_or(default_open);
    let shown = egui::CollapsingHeader::new(name).default_open(open).show(ui, |ui| add(ui, state));
    let now = shown.openness > 0.5;
    if state.sections.get(name) != Some(&now) {
        state.sections.insert(name.to_string(), now);
    }
}

/// The whole UI for one frame; returns the commands and requests it produced.
pub fn app_ui(ui: &mut Ui, state: &mut UiState, view: &AppView<'_>) -> UiOutput {
    let mut out = Vec::new();
    let mut load = None;
    let mut robust = None;
    let mut tune = None;
    let mut freeze = None;
    let mut lesson = None;
    let snap = view.run;
    let panel_frame = {
        let frame = egui::Frame::side_top_panel(ui.style());
        if view.panels_prefilled { frame.fill(egui::Color32::TRANSPARENT) } else { frame }
    };
    let side = egui::Panel::left("controls")
        .resizable(true)
        .default_size(SIDE_PANEL_WIDTH)
        .size_range(SIDE_PANEL_RANGE.0..=SIDE_PANEL_RANGE.1)
        .frame(panel_frame);
    if !state.present {
        side.show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                ui.heading(&view.scenario.name);
                if !view.scenario.description.is_empty() {
                    ui.label(&view.scenario.description);
                }
                ui.separator();
                let controls = super::run::RunControls {
                    keep_ghosts: &mut state.reset_keeps_ghosts,
                    seek_s: &mut state.seek_s,
                    h_s: view.scenario.h_s,
                    duration_s: view.scenario.duration_s,
                };
                out.extend(run_ui(ui, snap, controls));
                if let crate::sim::simulator::Status::Lost(l) = snap.status {
                    ui.colored_label(
                        egui::Color32::from_rgb(0xD5, 0x5E, 0x00),
                        format!("lost control at t = {:.3} s: {}. Reset (r) to fly again.", l.t_fail_s, l.reason),
                    );
                }
                ui.separator();
                let kind = snap.report.controller;
                if let Some(c) = controller_ui(ui, kind) {
                    out.push(c);
                }
                section(ui, state, "lessons", false, |ui, _| {
                    lesson = super::lesson::menu_ui(ui, view.lesson_names, view.lesson.as_ref());
                });
                section(ui, state, "ghosts: fly others beside it", true, |ui, state| {
                    out.extend(ghosts_ui(ui, state, snap, kind));
                });
                section(ui, state, "gains", true, |ui, state| {
                    if let Some(c) = gains_ui(ui, state, view.scenario, kind) {
                        out.push(c);
                    }
                });
                section(ui, state, "faults", true, |ui, state| {
                    let site = state.flight.site;
                    out.extend(faults_ui(ui, state, snap, site));
                });
                section(ui, state, "disturbances and uncertainty", false, |ui, state| {
                    if let Some(c) = disturbance_ui(ui, state) {
                        out.push(c);
                    }
                    ui.separator();
                    if let Some(c) = uncertainty_ui(ui, state, view.scenario) {
                        out.push(c);
                    }
                });
                section(ui, state, "reference, mode and site", false, |ui, state| {
                    out.extend(flight_ui(ui, state, view.scenario));
                });
                section(ui, state, "session log and video", false, |ui, state| {
                    super::session_panel::session_ui(ui, &mut state.requests, &state.session);
                });
                section(ui, state, "display", false, |ui, state| {
                    ui.horizontal(|ui| {
                        let name = ui.label("text size");
                        let (lo, hi) = super::state::UI_SCALE_RANGE;
                        ui.add(
                            egui::Slider::new(&mut state.ui_scale, lo..=hi)
                                .step_by(0.05)
                                .custom_formatter(|v, _| format!("{:.0} %", 100.0 * v)),
                        )
                        .labelled_by(name.id)
                        .on_hover_text(
                            "every text and widget, and the 3D view's caption (Ctrl+plus, Ctrl+minus, Ctrl+0)",
                        );
                    });
                    ui.checkbox(&mut state.present, "presentation mode (p): the 3D view and one large plot");
                });
                section(ui, state, "camera", false, |ui, state| {
                    ui.horizontal(|ui| {
                        for p in CameraPreset::ALL {
                            if ui.selectable_label(state.camera_preset == p, p.name()).clicked() {
                                state.camera_preset = p;
                                state.camera.follow = p == CameraPreset::Chase;
                                state.status = Some(format!("camera: {}", p.name()));
                            }
                        }
                    });
                    ui.checkbox(&mut state.camera.follow, "follow the vehicle");
                });
                section(ui, state, "scenario", false, |ui, state| {
                    let s = view.scenario;
                    ui.label(format!(
                        "in the file: {} mode, {} site, h = {} s, T = {} s",
                        s.mode.name(),
                        s.site.name(),
                        s.h_s,
                        s.duration_s
                    ));
                    ui.label(format!("{} fault(s) in the file", s.faults.len()));
                    ui.label("load another (it flies from t = 0):");
                    load = load_ui(ui, state);
                });
                section(ui, state, "robustness", false, |ui, state| {
                    robust = super::robustness::robustness_ui(ui, &mut state.robust);
                });
                section(ui, state, "tune", false, |ui, state| {
                    let (request, commands) = super::tune::tune_ui(ui, state, view.scenario, kind);
                    tune = request;
                    out.extend(commands);
                });
                section(ui, state, "indices", true, |ui, state| super::indices::indices_ui(ui, state, snap));
                ui.separator();
                ui.label(format!("{:.0} frames/s", view.fps));
                if let Some(s) = &state.status {
                    ui.label(s);
                }
            });
        });
    }
    let plots = egui::Panel::bottom("plots").frame(panel_frame);
    let plots = if state.present {
        plots.exact_size(PRESENT_PLOT_SHARE * ui.available_height())
    } else {
        // Not resizable: the plots fill whatever height they are given, which would grow a
        // resizable panel to its limit.
        plots.exact_size(PLOT_PANEL_HEIGHT)
    };
    plots.show(ui, |ui| {
        // Wrapped: at a large UI scale the buttons take a second row, never the window's edge.
        // A video in the present layout shows the plots alone.
        if !(state.present && state.for_video) {
            ui.horizontal_wrapped(|ui| {
                for (tab, name) in [
                    (PlotTab::Surfaces, "sliding surfaces"),
                    (PlotTab::Gains, "adaptive gain"),
                    (PlotTab::Tracking, "tracking"),
                    (PlotTab::Inputs, "inputs and rotors"),
                    (PlotTab::Spectrum, "spectrum"),
                    (PlotTab::Portrait, "phase portrait"),
                ] {
                    ui.selectable_value(&mut state.plot_tab, tab, name).on_hover_text(super::overlays::explain(tab));
                }
                ui.separator();
                for w in PlotWindow::ALL {
                    ui.selectable_value(&mut state.plot_window, w, w.label());
                }
                ui.separator();
                let frozen = view.vehicles.iter().any(|v| v.frozen);
                let (label, hint) = if frozen {
                    ("unfreeze", "drop the frozen traces")
                } else {
                    ("freeze", "keep the vehicle's traces as they are now, white, under the plots: compare before and after an edit or a reset")
                };
                if ui.button(label).on_hover_text(hint).clicked() {
                    freeze = Some(!frozen);
                }
                ui.checkbox(&mut state.plot_legends, "legends in plots").on_hover_text(
                    "a legend covers part of a small plot, where the newest data are: off (the default), one key row \
                     above the plots names the colours and marks",
                );
                if state.present {
                    ui.separator();
                    ui.weak("presentation mode: p to leave");
                }
            });
        }
        // The primary vehicle's plots follow the gains being edited and the live report.
        let draft = state.gains;
        let mut vehicles = view.vehicles.to_vec();
        if let Some(v) = vehicles.first_mut() {
            v.gains = &draft;
            v.kind = snap.report.controller;
            v.t_bar = Channel::ALL.map(|c| *snap.report.t_bar_s.get(c));
        }
        plots_ui(ui, state.plot_tab, &vehicles, state.plot_window.seconds(), state.plot_legends);
    });
    super::overlays::banners(ui, &snap.status, snap.time_s, SIDE_PANEL_WIDTH, &mut out);
    if state.robust.map.is_some() && state.robust.show_map {
        let flying: Vec<u32> = snap.ghosts.iter().map(|g| g.id).collect();
        let mut open = true;
        egui::Window::new("robustness map")
            .open(&mut open)
            // At the right, leaving the vehicle (in the middle of the 3D view) in sight.
            .default_pos(egui::pos2(ui.ctx().content_rect().right() - 500.0, 12.0))
            .default_width(480.0)
            .show(ui.ctx(), |ui| out.extend(super::robustness::map_panel_ui(ui, &mut state.robust, &flying)));
        state.robust.show_map = open;
    }
    if state.show_help {
        super::overlays::help_window(ui.ctx(), &mut state.show_help);
    }
    let scene = ui.available_rect_before_wrap();
    // The 3D key, bottom-left of the view, explained on hover (issue 17, item 3).
    let key = egui::Rect::from_min_max(
        egui::pos2(scene.left(), scene.bottom() - 70.0),
        egui::pos2(scene.left() + 460.0_f32.min(scene.width()), scene.bottom()),
    );
    if scene.height() > 140.0 {
        ui.interact(key, egui::Id::unique("3d-key"), egui::Sense::hover()).on_hover_text(super::overlays::KEY_3D);
    }
    let scene_rect = Some(scene);
    if let Some(l) = &view.lesson {
        lesson = super::lesson::caption_ui(ui.ctx(), scene, l).or(lesson);
    }
    UiOutput { commands: out, load, robust, tune, freeze, lesson, scene_rect }
}
