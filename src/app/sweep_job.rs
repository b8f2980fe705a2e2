//! A small sweep flown from the window (issue 14, item 5): `sweep::run::run` on a named
//! background thread, with a stop flag for cancel and its progress callback read each frame,
//! while the vehicle keeps flying. It leaves a core to the simulation thread; a cancelled (or
//! abandoned: the window closed) sweep leaves a resumable directory, and starting it again
//! resumes it.

use std::path::{Path, PathBuf};
use std::sync::PoisonError;

use super::job::{JobSlot, Polled};
use crate::sweep::resolved::Shard;
use crate::sweep::run::{Options, SweepError, run};
use crate::ui::robustness::SweepProgress;

/// The window's background sweep, if one runs (the slot is [`super::job::JobSlot`], as the
/// tune's).
#[derive(Default)]
pub struct SweepJob {
    slot: JobSlot<PathBuf, SweepProgress>,
}

/// Where the background sweep stands this frame.
pub enum Poll {
    /// None runs.
    Idle,
    /// It runs.
    Running(SweepProgress),
    /// It ended: its directory, or why it stopped.
    Ended(Result<PathBuf, String>),
}

/// How a sweep's end is said in the panel.
fn worded(out: &Path, e: SweepError) -> String {
    match e {
        SweepError::Refused(m) => m,
        SweepError::Io(m) => format!("{m} (the directory is resumable: start again)"),
        SweepError::Interrupted { done, total } => {
            format!("{}: cancelled after {done} of {total} cells; start again to resume", out.display())
        }
    }
}

impl SweepJob {
    /// Fly the spec at `spec` into `out` (resuming what `out` holds of the same sweep); the
    /// spec's error if it cannot be read.
    pub fn start(&mut self, spec: &Path, out: &Path) -> Result<(), String> {
        let spec = crate::sweep::load_spec(spec).map_err(|e| e.to_string())?;
        // Leave a core to the simulation thread (and the window).
        let jobs = super::tune_job::window_jobs();
        let opts = Options { out: out.to_path_buf(), shard: Shard::WHOLE, jobs, resume: true };
        let first = SweepProgress { done: 0, total: spec.cell_count(), cancelling: false };
        self.slot.start("quadlab-sweep", "sweep", first, move |stop, shared| {
            let progress = |n: u64, of: u64| {
                let mut p = shared.lock().unwrap_or_else(PoisonError::into_inner);
                (p.done, p.total) = (n, of);
            };
            run(&spec, &opts, stop, &progress).map(|_| opts.out.clone()).map_err(|e| worded(&opts.out, e))
        })
    }

    /// Ask the sweep to stop at its next cell.
    pub fn cancel(&self) {
        self.slot.cancel();
    }

    /// Where it stands; an ended sweep is collected (its thread joined) and said once.
    pub fn poll(&mut self) -> Poll {
        match self.slot.poll() {
            Polled::Idle => Poll::Idle,
            Polled::Running(p, cancelling) => Poll::Running(SweepProgress { cancelling, ..p }),
            Polled::Ended(r) => Poll::Ended(r),
        }
    }
}
