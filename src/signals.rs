//! SIGINT, SIGTERM and SIGHUP in one place: what Ctrl-C in a terminal, `kill`, `timeout`,
//! `docker stop`, systemd and a closed terminal send. [`install`] registers the handlers once per
//! process (a second call returns the same [`Signals`]); a handler only sets a flag and remembers
//! WHICH signal arrived, so the work in progress stops at its next check, removes what it had
//! half-written, and the process exits with `128 + N` as a shell reports a process ended by
//! signal N (130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP).
//!
//! A second signal while the first is being handled ends the process at once with the signal's
//! default action (the way out of a clean-up that hangs); that one may leave a temporary file.
//!
//! Built on `signal-hook` (flag registration) rather than `ctrlc`: it tells which signal
//! arrived, and it registers beside other handlers instead of owning the process's one.
//! Commands that do not install the handlers keep the default dispositions (they end at once;
//! they write nothing until their very end).

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

/// A signal number (SIGINT, SIGTERM or SIGHUP).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Signal(pub i32);

/// SIGINT: Ctrl-C in a terminal.
pub const SIGINT: Signal = Signal(signal_hook::consts::SIGINT);
/// SIGTERM: `kill`, `timeout`, `docker stop`, systemd.
pub const SIGTERM: Signal = Signal(signal_hook::consts::SIGTERM);
/// SIGHUP: the terminal closed.
#[cfg(unix)]
pub const SIGHUP: Signal = Signal(signal_hook::consts::SIGHUP);

/// The signals handled.
#[cfg(unix)]
pub const HANDLED: &[Signal] = &[SIGINT, SIGTERM, SIGHUP];
/// The signals handled (Windows has no SIGHUP).
#[cfg(not(unix))]
pub const HANDLED: &[Signal] = &[SIGINT, SIGTERM];

impl Signal {
    /// The signal's name, e.g. `SIGTERM`.
    pub fn name(self) -> String {
        match self {
            s if s == SIGINT => "SIGINT".into(),
            s if s == SIGTERM => "SIGTERM".into(),
            #[cfg(unix)]
            s if s == SIGHUP => "SIGHUP".into(),
            Signal(n) => format!("signal {n}"),
        }
    }

    /// The exit status a shell reports for a process ended by this signal: 128 + N.
    pub fn exit_status(self) -> u8 {
        u8::try_from(128 + self.0).unwrap_or(u8::MAX)
    }
}

/// The handlers' state: set by the first handled signal, never cleared.
#[derive(Debug)]
pub struct Signals {
    arrived: Arc<AtomicBool>,
    which: Arc<AtomicUsize>,
}

impl Signals {
    /// True once a handled signal arrived: the cancel flag that long work polls.
    pub fn flag(&self) -> &AtomicBool {
        &self.arrived
    }

    /// The last handled signal that arrived, if any.
    pub fn received(&self) -> Option<Signal> {
        if !self.arrived.load(Ordering::SeqCst) {
            return None;
        }
        i32::try_from(self.which.load(Ordering::SeqCst)).ok().filter(|&n| n != 0).map(Signal)
    }
}

static STATE: OnceLock<Signals> = OnceLock::new();
static INSTALLING: Mutex<()> = Mutex::new(());

/// Install the handlers for [`HANDLED`] (once per process; later calls return the same state).
pub fn install() -> std::io::Result<&'static Signals> {
    if let Some(s) = STATE.get() {
        return Ok(s);
    }
    let _one = INSTALLING.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    if let Some(s) = STATE.get() {
        return Ok(s);
    }
    let s = Signals { arrived: Arc::new(AtomicBool::new(false)), which: Arc::new(AtomicUsize::new(0)) };
    for &Signal(n) in HANDLED {
        // Registered in this order, so they run in it: a second signal (the flag already set)
        // takes the default action; the first records its number, then sets the flag.
        #[cfg(unix)]
        signal_hook::flag::register_conditional_default(n, Arc::clone(&s.arrived))?;
        signal_hook::flag::register_usize(n, Arc::clone(&s.which), usize::try_from(n).unwrap_or(0))?;
        signal_hook::flag::register(n, Arc::clone(&s.arrived))?;
    }
    Ok(STATE.get_or_init(|| s))
}

/// The handled signal that arrived, if the handlers are installed and one did.
pub fn received() -> Option<Signal> {
    STATE.get().and_then(Signals::received)
}

/// The exit status for work stopped by a signal: 128 + N of the one that arrived (130 when none
/// is known, as for Ctrl-C).
pub fn exit_status() -> u8 {
    received().unwrap_or(SIGINT).exit_status()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_statuses_are_128_plus_the_signal() {
        assert_eq!(SIGINT.exit_status(), 130);
        assert_eq!(SIGTERM.exit_status(), 143);
        #[cfg(unix)]
        assert_eq!(SIGHUP.exit_status(), 129);
        assert_eq!(SIGTERM.name(), "SIGTERM");
    }
}
