//! The `quadlab` command line (issue 13 item 4: in the library, so that another program can
//! register its own laws and hand over to it): [`main`] does everything the `quadlab` binary
//! does. Its pieces: the clap definitions (`args`) and their value parsers (`values`), the
//! command line's conventions (`support`: the parsers' listed names, the mistyped-subcommand
//! tip, the logger), how a command fails (`failure`), and one function per command
//! (`commands`: those that print text; `pictures`: those that draw, with the `gui` feature;
//! `no_gui`: their refusals without it).
//!
//! The top room of the library (DESIGN §2, `tests/layering.rs`): it may use every other room,
//! and none uses it.

use args::{Cli, Command};
use clap::Parser;
use failure::Failure;
use std::process::ExitCode;

mod args;
mod case_args;
mod commands;
mod failure;
#[cfg(not(feature = "gui"))]
mod no_gui;
#[cfg(feature = "gui")]
mod pictures;
mod support;
mod sweep;
mod tune;
mod values;

/// quadlab's command line, as the `quadlab` binary runs it: reads `std::env::args`, runs the
/// subcommand (no subcommand: the window) and gives the exit status (0; 2 for a file or flag
/// that breaks a rule; 1 for any other failure; 128 + N after signal N; 141 when standard
/// output closed early). Call it once, from `main`, before any other thread starts (it sets
/// `NODEVICE_SELECT` on a headless machine and installs the logger).
///
/// A program that brings its own law registers it first; then every command knows it by name
/// (`--controller`, `--controllers`, `[controllers.<law>.<channel>]` in scenario files, the
/// window's controller menu, `quadlab controllers`). `examples/custom_law/` is a complete one:
///
/// ```no_run
/// use quadlab::sim::control::api::LawSpec;
/// use quadlab::sim::control::registry;
///
/// /// Declares the law: its name, parameters and `build` (`registry::register` shows a small
/// /// complete one). Here: super-twisting SMC's declaration under another name.
/// fn my_law_spec() -> LawSpec {
///     LawSpec { name: "my-stsmc", ..quadlab::sim::control::stsmc::spec() }
/// }
///
/// fn main() -> std::process::ExitCode {
///     if let Err(e) = registry::register(my_law_spec()) {
///         eprintln!("error: {e}");
///         return std::process::ExitCode::FAILURE;
///     }
///     quadlab::cli::main()
/// }
/// ```
pub fn main() -> ExitCode {
    quiet_headless_vulkan();
    support::init_logging();
    #[cfg(not(feature = "gui"))]
    if let Some(f) = std::env::args_os().nth(1).and_then(|w| no_gui::refused(&w)) {
        return f.report();
    }
    let mistyped =
        |word: &std::ffi::OsStr| support::mistyped_subcommand(<Cli as clap::CommandFactory>::command(), word);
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

/// Call the command's function (no subcommand: the window).
fn run(cli: Cli) -> Result<(), Failure> {
    let Some(command) = cli.command else {
        #[cfg(feature = "gui")]
        return commands::window(cli.window);
        #[cfg(not(feature = "gui"))]
        return Err(no_gui::refusal(None));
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
        Command::Sweep(a) => sweep::sweep(a),
        Command::Tune(a) => tune::tune(a),
        #[cfg(feature = "gui")]
        Command::Record(a) => pictures::record(a),
        #[cfg(feature = "gui")]
        Command::Lesson(a) => commands::lesson(a),
    }
}

/// Mesa's Vulkan device-select layer looks for a Wayland session and prints "XDG_RUNTIME_DIR is
/// invalid" on a headless machine. It only orders the GPUs, which `render::gpu` does itself, so it
/// is switched off where there is no session.
#[allow(unsafe_code)]
fn quiet_headless_vulkan() {
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() && std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: the first thing `main` does, before any thread exists (its documented contract).
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}
