//! A small sweep flown from the window (issue 14, item 5): `sweep::run::run` on a named
//! background thread, with a stop flag for cancel and its progress callback read each frame,
//! while the vehicle keeps flying. It leaves a core to the simulation thread; a cancelled (or
//! abandoned: the window closed) sweep leaves a resumable directory, and starting it again
//! resumes it.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::thread::JoinHandle;

use crate::sweep::resolved::Shard;
use crate::sweep::run::{Options, SweepError, run};
use crate::ui::robustness::SweepProgress;

/// One sweep in flight.
struct Running {
    stop: Arc<AtomicBool>,
    done: Arc<AtomicU64>,
    total: Arc<AtomicU64>,
    out: PathBuf,
    thread: JoinHandle<Result<(), String>>,
}

/// The window's background sweep, if one runs.
#[derive(Default)]
pub struct SweepJob {
    running: Option<Running>,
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
        if self.running.is_some() {
            return Err("a sweep is running already".into());
        }
        let spec = crate::sweep::load_spec(spec).map_err(|e| e.to_string())?;
        // Leave a core to the simulation thread (and the window).
        let jobs = std::thread::available_parallelism().map_or(1, |n| usize::from(n).saturating_sub(1).max(1));
        let opts = Options { out: out.to_path_buf(), shard: Shard::WHOLE, jobs, resume: true };
        let (stop, done, total) = (
            Arc::new(AtomicBool::new(false)),
            Arc::new(AtomicU64::new(0)),
            Arc::new(AtomicU64::new(spec.cell_count())),
        );
        let (s, d, t) = (Arc::clone(&stop), Arc::clone(&done), Arc::clone(&total));
        let out = out.to_path_buf();
        let thread = std::thread::Builder::new()
            .name("quadlab-sweep".into())
            .spawn(move || {
                let progress = |n: u64, of: u64| {
                    d.store(n, Ordering::Relaxed);
                    t.store(of, Ordering::Relaxed);
                };
                run(&spec, &opts, &s, &progress).map(|_| ()).map_err(|e| worded(&opts.out, e))
            })
            .map_err(|e| format!("cannot start the sweep's thread: {e}"))?;
        self.running = Some(Running { stop, done, total, out, thread });
        Ok(())
    }

    /// Ask the sweep to stop at its next cell.
    pub fn cancel(&self) {
        if let Some(r) = &self.running {
            r.stop.store(true, Ordering::Relaxed);
        }
    }

    /// Where it stands; an ended sweep is collected (its thread joined) and said once.
    pub fn poll(&mut self) -> Poll {
        let Some(r) = &self.running else { return Poll::Idle };
        if !r.thread.is_finished() {
            let cancelling = r.stop.load(Ordering::Relaxed);
            let (done, total) = (r.done.load(Ordering::Relaxed), r.total.load(Ordering::Relaxed));
            return Poll::Running(SweepProgress { done, total, cancelling });
        }
        let Some(r) = self.running.take() else { return Poll::Idle };
        let ended = r.thread.join().unwrap_or_else(|_| Err("the sweep's thread panicked".into()));
        Poll::Ended(ended.map(|()| r.out))
    }
}

impl Drop for SweepJob {
    /// The window closes: the sweep stops at its next cell, its directory resumable.
    fn drop(&mut self) {
        if let Some(r) = self.running.take() {
            r.stop.store(true, Ordering::Relaxed);
            let _ = r.thread.join();
        }
    }
}
