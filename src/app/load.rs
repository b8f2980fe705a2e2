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
