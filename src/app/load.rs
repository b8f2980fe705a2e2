//! Loading a scenario file from the window: the load panel's [`LoadRequest`] and a file dropped
//! on the window both come here, after the egui pass (the panels never read files).

use std::path::Path;

use crate::runtime::Command;
use crate::ui::UiState;
use crate::ui::flight::LoadRequest;

/// The command that flies the scenario file at `path`, or the loader's message (which names the
/// file, the key and the rule).
pub fn load_command(path: &Path) -> Result<Command, String> {
    crate::files::load_scenario(path).map(|s| Command::Load(Box::new(s))).map_err(|e| e.to_string())
}

/// Carry out the load panel's request: the command that flies the file, or `None` with the
/// loader's message in `ui.load_error` (the panel shows it under its field next frame).
pub fn carry_out(ui: &mut UiState, request: &LoadRequest) -> Option<Command> {
    match load_command(&request.path) {
        Ok(c) => {
            ui.load_error = None;
            Some(c)
        }
        Err(e) => {
            ui.load_error = Some(e);
            None
        }
    }
}

impl super::session::Session {
    /// A file dropped on the window: fly it, or say why not. A sweep folder (one holding
    /// `sweep.toml`) opens in the robustness view instead.
    pub(super) fn load_dropped(&mut self, path: &Path) {
        if super::robustness::is_sweep_dir(path) {
            return self.open_sweep(path);
        }
        match load_command(path) {
            Ok(c) => {
                self.ui.load_path = path.display().to_string();
                self.scenario_path = Some(path.to_path_buf());
                self.ui.load_error = None;
                self.ui.status = Some(format!("loaded {}", path.display()));
                self.dispatch(c);
            }
            Err(e) => {
                self.ui.status = Some("load failed (see the scenario panel)".into());
                self.ui.load_error = Some(e);
            }
        }
    }

    /// The load panel's request, after the egui pass: fly the file, or show why not.
    pub(super) fn load_requested(&mut self, request: LoadRequest) {
        if let Some(c) = carry_out(&mut self.ui, &request) {
            // The panel's load field named the file.
            self.scenario_path = Some(request.path);
            self.dispatch(c);
        }
    }
}
