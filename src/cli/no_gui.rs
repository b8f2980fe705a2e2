//! The command line of a build without the `gui` feature (`cargo build --no-default-features`):
//! the batch commands only. The window (no subcommand) and the commands that draw (`render`,
//! `record`, `reproduce`, whose report is half figures) are not in `--help`, and asking for
//! one is refused with a message that names the feature and how to get it, instead of clap's
//! "unrecognized subcommand" (which would suggest `replay` for `render`).

use super::failure::Failure;

/// The commands this build leaves out, in `--help`'s order.
pub const LEFT_OUT: [&str; 3] = ["render", "record", "reproduce"];

/// `--help`'s long description in this build.
pub const LONG_ABOUT: &str = "Fault-tolerant quadrotor control laboratory: ABFTSMC and its baselines.\n\n\
                              This quadlab was built without the `gui` feature: the batch commands \
                              only, no window.";

/// What `--help` adds at its end in this build.
pub const AFTER_HELP: &str = "Left out of this build (no `gui` feature): the window, render, record and reproduce. \
                              Build quadlab with its default features (`cargo build`) for them.";

/// `word`, the first argument, names a command this build leaves out: its refusal.
pub fn refused(word: &std::ffi::OsStr) -> Option<Failure> {
    let word = word.to_str()?;
    LEFT_OUT.contains(&word).then(|| refusal(Some(word)))
}

/// The refusal of `quadlab COMMAND` (`None`: the window) in a build without the `gui` feature
/// (exit 2, as for a flag this build cannot honour).
pub fn refusal(command: Option<&str>) -> Failure {
    let what = command.map_or_else(|| "the window".to_string(), |c| format!("`quadlab {c}`"));
    let cli = <super::args::Cli as clap::CommandFactory>::command();
    let batch: Vec<&str> = cli.get_subcommands().map(clap::Command::get_name).filter(|n| *n != "help").collect();
    Failure::InvalidFlag(format!(
        "{what} needs the `gui` feature, and this quadlab was built without it \
         (`--no-default-features`); build it with its default features (`cargo build`). \
         This build has the batch commands: {} (see `quadlab --help`).",
        batch.join(", ")
    ))
}
