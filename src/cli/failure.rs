//! How a command fails: [`Failure`], the exit status each kind maps to and the message it
//! prints, and the `out!`/`outln!` macros that turn a closed standard output into one.

use crate::files::LoadError;
use std::process::ExitCode;

/// Exit status for a scenario that fails validation (issue 2, item 8).
const EXIT_INVALID: u8 = 2;
/// Exit status when standard output closed early (128 + SIGPIPE, as a shell reports it).
const EXIT_BROKEN_PIPE: u8 = 141;

/// A failure and the exit status it maps to.
pub enum Failure {
    /// The input file breaks a rule (exit 2).
    Invalid(LoadError),
    /// SIGINT, SIGTERM or SIGHUP: the work was stopped and nothing half-done was left (exit
    /// 128 + N, as a shell reports a process ended by signal N: 130, 143, 129).
    Interrupted(String),
    /// A flag outside its range, found after parsing (exit 2 like a rule broken in a file).
    InvalidFlag(String),
    /// Standard output closed early (`quadlab simulate --json | head`): stop quietly with
    /// status 141, as a shell reports a writer ended by SIGPIPE (Rust ignores the signal, so
    /// `println!` would panic instead).
    BrokenPipe,
    /// Anything else (exit 1).
    Other(anyhow::Error),
}

impl Failure {
    /// A failed write to standard output.
    pub fn of_stdout(e: std::io::Error) -> Failure {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            Failure::BrokenPipe
        } else {
            Failure::Other(anyhow::anyhow!("writing to standard output: {e}"))
        }
    }

    /// Print the failure's message (none for a closed standard output) and give its exit status.
    pub fn report(self) -> ExitCode {
        match self {
            Failure::Invalid(e) => {
                eprintln!("error: {e}");
                ExitCode::from(EXIT_INVALID)
            }
            Failure::Interrupted(e) => {
                let name = crate::signals::received().map_or_else(|| "interrupted".into(), |s| s.name());
                eprintln!("{name}: {e}");
                ExitCode::from(crate::signals::exit_status())
            }
            Failure::InvalidFlag(e) => {
                eprintln!("error: {e}");
                ExitCode::from(EXIT_INVALID)
            }
            Failure::BrokenPipe => ExitCode::from(EXIT_BROKEN_PIPE),
            Failure::Other(e) => {
                eprintln!("error: {e:#}");
                ExitCode::FAILURE
            }
        }
    }
}

/// `print!` that returns a [`Failure`] instead of panicking when standard output is closed.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        write!(std::io::stdout().lock(), $($arg)*).map_err($crate::cli::failure::Failure::of_stdout)?
    }};
}

/// `println!` that returns a [`Failure`] instead of panicking when standard output is closed.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*).map_err($crate::cli::failure::Failure::of_stdout)?
    }};
}

pub(crate) use {out, outln};

impl From<LoadError> for Failure {
    fn from(e: LoadError) -> Self {
        match e {
            // Its message already names the cause; `{:#}` would print the cause a second time.
            LoadError::Io { .. } => Failure::Other(anyhow::anyhow!("{e}")),
            _ => Failure::Invalid(e),
        }
    }
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Failure::Other(e)
    }
}
