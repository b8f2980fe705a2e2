//! The `quadlab` command line: parses arguments and calls into the library; no logic here.
//! The definitions live in [`cli::args`], one function per command in [`cli::commands`] and
//! [`cli::pictures`], the exit statuses in [`cli::failure`].

use clap::Parser;
use cli::args::{Cli, Command};
use cli::commands;
use cli::failure::Failure;
#[cfg(feature = "gui")]
use cli::pictures;
use std::process::ExitCode;

mod cli;
mod cli_support;

/// Call the command's function (no subcommand: the window).
fn run(cli: Cli) -> Result<(), Failure> {
    let Some(command) = cli.command else {
        #[cfg(feature = "gui")]
        return commands::window(cli.window);
        #[cfg(not(feature = "gui"))]
        return Err(cli::no_gui::refusal(None));
    };
    match command {
        Command::Check(a) => commands::check(a),
        Command::Controllers => commands::controllers(),
        Command::Simulate(a) => commands::simulate(a),
        Command::Compare(a) => commands::compare(a),
        #[cfg(feature = "gui")]
        Command::Render(a) => pictures::render(a),
        #[cfg(feature = "gui")]
        Command::Reproduce(a) => pictures::reproduce(a),
        Command::Replay(a) => commands::replay(a),
        #[cfg(feature = "gui")]
        Command::Record(a) => pictures::record(a),
    }
}

/// Mesa's Vulkan device-select layer looks for a Wayland session and prints "XDG_RUNTIME_DIR is
/// invalid" on a headless machine. It only orders the GPUs, which `render::gpu` does itself, so it
/// is switched off where there is no session.
#[allow(unsafe_code)]
fn quiet_headless_vulkan() {
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() && std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: the first thing `main` does, before any thread exists.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}

fn main() -> ExitCode {
    quiet_headless_vulkan();
    cli_support::init_logging();
    #[cfg(not(feature = "gui"))]
    if let Some(f) = std::env::args_os().nth(1).and_then(|w| cli::no_gui::refused(&w)) {
        return f.report();
    }
    let mistyped =
        |word: &std::ffi::OsStr| cli_support::mistyped_subcommand(<Cli as clap::CommandFactory>::command(), word);
    if let Some(e) = std::env::args_os().nth(1).and_then(|w| mistyped(&w)) {
        e.exit();
    }
    let cli = Cli::parse();
    if let Some(e) = cli.window.scenario.as_ref().and_then(|p| mistyped(p.as_os_str())) {
        e.exit();
    }
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => f.report(),
    }
}
