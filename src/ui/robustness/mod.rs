//! The robustness view (issue 14, item 5): a side-panel section to open a finished sweep (path
//! field, or a sweep folder dropped on the window) and to start a small sweep in the background,
//! and a window with the map of a chosen controller and index ([`map`]) whose cells fly in the
//! live run when clicked ([`fly`]). Opening and running are requests the app carries out
//! (`app/robustness.rs`): nothing here reads a file or starts a thread.

pub mod fly;
pub mod map;
pub mod model;

use std::path::PathBuf;

use egui::Ui;

use crate::runtime::Command;
use model::SweepMap;

/// What the view asks of the app.
#[derive(Clone, Debug, PartialEq)]
pub enum RobustRequest {
    /// Open the finished sweep in this directory.
    Open(PathBuf),
    /// Fly the sweep spec `spec` into `out` in the background (resuming what `out` holds of it).
    Start {
        /// The sweep spec (TOML).
        spec: PathBuf,
        /// The output directory.
        out: PathBuf,
    },
    /// Stop the background sweep at its next cell (the directory stays resumable).
    Cancel,
}

/// Where a background sweep stands (the app fills it in each frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepProgress {
    /// Cells written.
    pub done: u64,
    /// Cells in the sweep.
    pub total: u64,
    /// A cancel was asked for.
    pub cancelling: bool,
}

/// What the view keeps between frames.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct RobustState {
    /// The sweep directory typed into the open field.
    pub path: String,
    /// The sweep shown.
    pub map: Option<SweepMap>,
    /// Which controller's map is shown (its number in the sweep's order).
    pub controller: usize,
    /// Which numeric column colours it.
    pub column: usize,
    /// The map window is open.
    pub show_map: bool,
    /// Why the last open failed, if it did.
    pub open_error: Option<String>,
    /// What the last click on a cell did (or why it did nothing).
    pub message: Option<String>,
    /// The sweep spec typed into the run field.
    pub spec_path: String,
    /// The output directory typed into the run field.
    pub out_path: String,
    /// The background sweep, while one runs.
    pub job: Option<SweepProgress>,
    /// How the last background sweep ended.
    pub job_message: Option<String>,
}

impl RobustState {
    /// Show `map`: its first controller, coloured by the spec's index.
    pub fn show(&mut self, map: SweepMap) {
        self.path = map.dir.display().to_string();
        self.controller = 0;
        self.column = map.column(&map.index).unwrap_or(0);
        self.show_map = true;
        self.open_error = None;
        self.message = None;
        self.map = Some(map);
    }
}

const WARN: egui::Color32 = egui::Color32::from_rgb(0xD5, 0x5E, 0x00);

/// The side panel's section: open a sweep, run a small one; returns what it asked for.
pub fn robustness_ui(ui: &mut Ui, state: &mut RobustState) -> Option<RobustRequest> {
    let mut out = None;
    ui.label("open a finished sweep (or drop its folder on the window):");
    ui.horizontal(|ui| {
        let field = ui.add(egui::TextEdit::singleline(&mut state.path).hint_text("sweep folder").desired_width(180.0));
        let enter = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        if ui.button("open").clicked() || enter {
            out = Some(RobustRequest::Open(PathBuf::from(state.path.trim())));
        }
    });
    if let Some(e) = &state.open_error {
        ui.colored_label(WARN, e);
    }
    if let Some(m) = &state.map {
        let cells = m.rows.first().map_or(0, Vec::len);
        ui.label(format!("{cells} cells × {} controllers", m.controllers.len()));
        ui.checkbox(&mut state.show_map, "show the map");
    }
    ui.separator();
    ui.label("run a small sweep (in the background):");
    egui::Grid::new("sweep-run").num_columns(2).show(ui, |ui| {
        ui.label("spec");
        ui.add(egui::TextEdit::singleline(&mut state.spec_path).hint_text("sweep.toml").desired_width(180.0));
        ui.end_row();
        ui.label("out");
        ui.add(egui::TextEdit::singleline(&mut state.out_path).hint_text("folder").desired_width(180.0));
        ui.end_row();
    });
    match state.job {
        Some(p) => {
            let fraction = if p.total > 0 { p.done as f32 / p.total as f32 } else { 0.0 };
            ui.add(egui::ProgressBar::new(fraction).text(format!("{} / {} cells", p.done, p.total)));
            if ui.add_enabled(!p.cancelling, egui::Button::new("cancel")).clicked() {
                out = Some(RobustRequest::Cancel);
            }
        }
        None => {
            let ready = !state.spec_path.trim().is_empty() && !state.out_path.trim().is_empty();
            let start = ui
                .add_enabled(ready, egui::Button::new("start"))
                .on_hover_text("flies every cell on a background thread; a cancelled sweep resumes when started again");
            if start.clicked() {
                out = Some(RobustRequest::Start {
                    spec: PathBuf::from(state.spec_path.trim()),
                    out: PathBuf::from(state.out_path.trim()),
                });
            }
        }
    }
    if let Some(m) = &state.job_message {
        ui.label(m);
    }
    out
}

/// The map window's contents: the controller and index choices, the map, and what a click did.
/// `flying` are the ids of the ghosts flying now (a click replaces them). Returns the commands
/// a click on a cell sends.
pub fn map_panel_ui(ui: &mut Ui, state: &mut RobustState, flying: &[u32]) -> Vec<Command> {
    let Some(map) = &state.map else {
        ui.label("no sweep open");
        return Vec::new();
    };
    if map.columns.is_empty() || map.keys.is_empty() || map.controllers.is_empty() {
        ui.colored_label(WARN, "this sweep has no keys, controllers or numeric columns to map");
        return Vec::new();
    }
    ui.label(format!("{}", map.dir.display()));
    ui.horizontal(|ui| {
        let name = map.controllers.get(state.controller).map_or("", String::as_str);
        egui::ComboBox::new("robust-controller", "controller").selected_text(name).show_ui(ui, |ui| {
            for (i, c) in map.controllers.iter().enumerate() {
                ui.selectable_value(&mut state.controller, i, c);
            }
        });
        let column = map.columns.get(state.column).map_or("", String::as_str);
        egui::ComboBox::new("robust-index", "index").selected_text(column).height(320.0).show_ui(ui, |ui| {
            for (i, c) in map.columns.iter().enumerate() {
                ui.selectable_value(&mut state.column, i, c);
            }
        });
    });
    let clicked = map::map_ui(ui, map, state.controller, state.column);
    let mut out = Vec::new();
    if let Some(cell) = clicked {
        match fly::fly_cell(map, cell, state.controller, flying) {
            Ok(c) => {
                let ghosts = c.iter().filter(|c| matches!(c, Command::AddGhost(_))).count();
                state.message = Some(format!(
                    "flying cell {cell} with {} ({ghosts} ghosts)",
                    map.controllers.get(state.controller).map_or("", String::as_str)
                ));
                out = c;
            }
            Err(e) => state.message = Some(e),
        }
    }
    match &state.message {
        Some(m) => ui.label(m),
        None => ui.weak("hover a cell for its row; click it to fly it"),
    };
    out
}
