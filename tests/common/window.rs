//! The real binary in a real window (under Xvfb): the command with a private configuration
//! folder, a run tried again when Xvfb was resetting, and whether there is a display at all.

use std::path::Path;
use std::process::{Command, Output};

/// The window binary with a private, empty configuration folder under `dir`: nothing one run
/// remembers (size, panels, plot tab) changes another's screenshots.
pub fn window(dir: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_quadlab"));
    c.env("QUADLAB_CONFIG_DIR", dir.join("config"));
    c
}

/// Running a window command. Xvfb (as `xvfb-run` starts it, without `-noreset`) resets when its
/// last client leaves and refuses connections meanwhile: a window started just as the one
/// before it closed can find no server. Such a run is tried again (at most twice more).
pub trait Run {
    fn run(&mut self) -> Output;
}

impl Run for Command {
    fn run(&mut self) -> Output {
        for _ in 0..2 {
            let o = self.output().unwrap();
            if !String::from_utf8_lossy(&o.stderr).contains("Failed to open connection to X server") {
                return o;
            }
            std::thread::sleep(std::time::Duration::from_millis(500));
        }
        self.output().unwrap()
    }
}

pub fn have_display() -> bool {
    if std::env::var_os("DISPLAY").is_some() || std::env::var_os("WAYLAND_DISPLAY").is_some() {
        return true;
    }
    if std::env::var("QUADLAB_SKIP_WINDOW_TESTS").as_deref() == Ok("1") {
        eprintln!("skipped (QUADLAB_SKIP_WINDOW_TESTS=1): no display");
        return false;
    }
    panic!(
        "no display for the window test: run the tests under `xvfb-run -a` (as .ci/run does), or set QUADLAB_SKIP_WINDOW_TESTS=1"
    );
}
