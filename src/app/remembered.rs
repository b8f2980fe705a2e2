//! What the window remembers between runs (issue 11): its size, which sections of the side panel
//! are open, the plot tab and time window, the UI scale, and the last scenario file flown. One TOML file,
//! `window.toml`, in quadlab's folder of the platform's configuration directory
//! (`$XDG_CONFIG_HOME/quadlab` or `~/.config/quadlab` on Linux, `~/Library/Application
//! Support/quadlab` on macOS, `%APPDATA%\quadlab` on Windows), or in `$QUADLAB_CONFIG_DIR` when
//! set: tests and CI point that at an empty folder of their own, so that nothing one run
//! remembers changes another's screenshots.
//!
//! Read once at start, written (atomically) when the window closes. A file that cannot be read
//! or parsed is ignored with a warning, never fatal; unknown keys are ignored (a newer quadlab's
//! file still opens).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::ui::UiState;
use crate::ui::plots::PlotTab;
use crate::ui::state::PlotWindow;

/// The environment variable naming the folder `window.toml` lives in (instead of the
/// platform's configuration directory).
pub const CONFIG_DIR_VAR: &str = "QUADLAB_CONFIG_DIR";
/// The file's name in that folder.
pub const FILE_NAME: &str = "window.toml";

/// The remembered state, as written in `window.toml`. Every key is optional.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct WindowState {
    /// The window's inner size (logical px) when it closed.
    pub size: Option<(u32, u32)>,
    /// The plot tab (its script name: `surfaces`, `gains`, ...).
    pub plot_tab: Option<String>,
    /// The plots' time window (`5 s`, `20 s`, `60 s`, `all`).
    pub plot_window: Option<String>,
    /// The scenario file flown last (started with, loaded or dropped): it fills the scenario
    /// panel's load field at the next start.
    pub last_scenario: Option<PathBuf>,
    /// Each section of the side panel by its title: open (`true`) or collapsed.
    pub sections: BTreeMap<String, bool>,
    /// The UI scale (egui's zoom factor) when it closed: `--ui-scale` overrides it (issue 16,
    /// item 1: a teacher who set the size for the hall finds it again).
    pub ui_scale: Option<f32>,
}

/// Why the remembered state could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum RememberError {
    /// Neither `QUADLAB_CONFIG_DIR` nor a platform configuration directory.
    #[error("no configuration directory (set {CONFIG_DIR_VAR})")]
    NoConfigDir,
    /// Reading or writing the file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The file is not the TOML this module writes.
    #[error("{path}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
}

/// Where `window.toml` lives: in `$QUADLAB_CONFIG_DIR`, else in `quadlab/` of the platform's
/// configuration directory.
pub fn state_path() -> Option<PathBuf> {
    let dir = match std::env::var_os(CONFIG_DIR_VAR).filter(|d| !d.is_empty()) {
        Some(d) => PathBuf::from(d),
        None => dirs::config_dir()?.join("quadlab"),
    };
    Some(dir.join(FILE_NAME))
}

impl WindowState {
    /// The state in `path`; a missing file is the empty state.
    pub fn read(path: &Path) -> Result<WindowState, RememberError> {
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(WindowState::default()),
            Err(source) => return Err(RememberError::Io { path: path.to_path_buf(), source }),
        };
        toml::from_str(&text).map_err(|e| RememberError::Parse { path: path.to_path_buf(), message: e.to_string() })
    }

    /// The state at [`state_path`]; any failure is a warning and the empty state.
    pub fn load() -> WindowState {
        let read = state_path().ok_or(RememberError::NoConfigDir).and_then(|p| WindowState::read(&p));
        read.unwrap_or_else(|e| {
            log::warn!("the remembered window state is ignored: {e}");
            WindowState::default()
        })
    }

    /// Write the state to `path` (its folder made if missing), atomically.
    pub fn write(&self, path: &Path) -> Result<(), RememberError> {
        let io = |source| RememberError::Io { path: path.to_path_buf(), source };
        let text = toml::to_string(self).map_err(|e| io(std::io::Error::other(e.to_string())))?;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
        crate::files::write_atomic(path, text.as_bytes()).map_err(io)
    }

    /// Write the state to [`state_path`]; a failure is a warning.
    pub fn save(&self) {
        let written = state_path().ok_or(RememberError::NoConfigDir).and_then(|p| self.write(&p));
        if let Err(e) = written {
            log::warn!("the window state is not remembered: {e}");
        }
    }

    /// Put the remembered plot choices, panel sections and last scenario into `ui`.
    pub fn apply(&self, ui: &mut UiState) {
        if let Some(tab) = self.plot_tab.as_deref().and_then(PlotTab::from_name) {
            ui.plot_tab = tab;
        }
        if let Some(w) = self.plot_window.as_deref().and_then(|l| PlotWindow::ALL.into_iter().find(|w| w.label() == l))
        {
            ui.plot_window = w;
        }
        ui.sections.extend(self.sections.iter().map(|(k, v)| (k.clone(), *v)));
        if let Some(p) = &self.last_scenario {
            ui.load_path = p.display().to_string();
        }
    }

    /// The state to remember of a window of `size` (logical px) showing `ui`, which last flew the
    /// file `scenario` (`None`: the built-in scenario, and the last file is kept).
    pub fn capture(&self, size: (u32, u32), ui: &UiState, scenario: Option<&Path>) -> WindowState {
        WindowState {
            size: Some(size),
            plot_tab: Some(ui.plot_tab.name().to_string()),
            plot_window: Some(ui.plot_window.label().to_string()),
            // Absolute: the next run may start in another folder.
            last_scenario: scenario
                .map(|p| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()))
                .or_else(|| self.last_scenario.clone()),
            sections: ui.sections.clone(),
            ui_scale: Some(ui.ui_scale),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_state_round_trips_through_its_file_and_a_broken_file_is_an_error_not_a_panic() {
        let dir = std::env::temp_dir().join(format!("quadlab-remembered-{}", std::process::id()));
        let path = dir.join("sub").join(FILE_NAME);
        let mut ui = UiState::new(Default::default());
        ui.plot_tab = PlotTab::Spectrum;
        ui.plot_window = PlotWindow::All;
        ui.sections.insert("gains".into(), false);
        ui.ui_scale = 1.75;
        let state = WindowState::default().capture((900, 600), &ui, Some(Path::new("a b.toml")));
        state.write(&path).unwrap();
        let back = WindowState::read(&path).unwrap();
        assert_eq!(back, state);
        let mut fresh = UiState::new(Default::default());
        back.apply(&mut fresh);
        let file = std::path::absolute("a b.toml").unwrap();
        assert_eq!((fresh.plot_tab, fresh.plot_window), (ui.plot_tab, ui.plot_window));
        assert_eq!(fresh.load_path, file.display().to_string());
        assert_eq!(fresh.sections.get("gains"), Some(&false));
        assert_eq!(back.ui_scale, Some(1.75));
        // The built-in scenario keeps the last file remembered.
        assert_eq!(back.capture((1, 1), &fresh, None).last_scenario, Some(file));
        std::fs::write(&path, "size = \"big\"\n[[[").unwrap();
        assert!(matches!(WindowState::read(&path), Err(RememberError::Parse { .. })));
        assert_eq!(WindowState::read(&dir.join("none.toml")).unwrap(), WindowState::default());
        // Unknown keys and unknown names are ignored.
        std::fs::write(&path, "future = 1\nplot_tab = \"nope\"\n").unwrap();
        let odd = WindowState::read(&path).unwrap();
        let mut ui = UiState::new(Default::default());
        odd.apply(&mut ui);
        assert_eq!(ui.plot_tab, PlotTab::Surfaces);
        std::fs::remove_dir_all(&dir).ok();
    }
}
