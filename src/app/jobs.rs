//! The window's session work beside the flight: the session log (saved on request, or rewritten
//! as the session goes on) and a video of the session rendered on a background thread while the
//! user keeps flying (issue 5, item 3).

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError, channel};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::headless::record::{RecordRequest, record};
use crate::sim::scenario::{SessionFile, session_to_toml};

/// How often a recorded log is rewritten while the session flies on (the end step moves).
pub const LOG_REWRITE_EVERY: Duration = Duration::from_secs(1);
/// The shortest time between two rewrites (a dragged slider sends an edit every frame).
pub const LOG_REWRITE_MIN: Duration = Duration::from_millis(250);

/// A default file name beside the working directory: `quadlab-<what>-<scenario>-<unix s>.<ext>`.
pub fn default_name(what: &str, scenario: &str, ext: &str) -> PathBuf {
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs());
    PathBuf::from(format!("quadlab-{what}-{scenario}-{secs}.{ext}"))
}

/// Write `session` to `path` atomically.
pub fn save_log(path: &Path, session: &SessionFile) -> Result<(), String> {
    crate::files::write_atomic(path, session_to_toml(session).as_bytes())
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// A session log kept up to date while the session goes on.
pub struct LogRecorder {
    /// The file.
    pub path: PathBuf,
    written: Option<(usize, u64)>,
    written_at: Instant,
}

impl LogRecorder {
    /// Start recording into `path` (written at the first [`LogRecorder::update`]).
    pub fn new(path: PathBuf) -> LogRecorder {
        LogRecorder { path, written: None, written_at: Instant::now() }
    }

    /// Rewrite the file when the log grew (at most every 250 ms) or the session moved on (every
    /// second); `force` writes now (the session's last state). Nothing changed: nothing written.
    pub fn update(
        &mut self,
        log_len: usize,
        step: u64,
        force: bool,
        session: impl FnOnce() -> SessionFile,
    ) -> Result<(), String> {
        let now = (log_len, step);
        let due = match self.written {
            None => true,
            Some(w) if w == now => false,
            Some((len, _)) => {
                let wait = if len != log_len { LOG_REWRITE_MIN } else { LOG_REWRITE_EVERY };
                self.written_at.elapsed() >= wait
            }
        };
        if !(due || force && self.written != Some(now)) {
            return Ok(());
        }
        save_log(&self.path, &session())?;
        self.written = Some(now);
        self.written_at = Instant::now();
        Ok(())
    }
}

/// A video being rendered on its own thread.
pub struct VideoJob {
    /// The output file.
    pub out: PathBuf,
    done: Arc<AtomicUsize>,
    total: Arc<AtomicUsize>,
    cancel: Arc<AtomicBool>,
    result: Receiver<Result<String, String>>,
    thread: Option<JoinHandle<()>>,
}

impl VideoJob {
    /// Start rendering `session` into `out` as `req` asks.
    pub fn start(session: SessionFile, req: RecordRequest, out: PathBuf) -> Result<VideoJob, String> {
        let done = Arc::new(AtomicUsize::new(0));
        let total = Arc::new(AtomicUsize::new(0));
        let cancel = Arc::new(AtomicBool::new(false));
        let (tx, result) = channel();
        let (d, t, c, o) = (Arc::clone(&done), Arc::clone(&total), Arc::clone(&cancel), out.clone());
        let thread = std::thread::Builder::new()
            .name("quadlab-video".into())
            .spawn(move || {
                let r = record(
                    &session,
                    &req,
                    &o,
                    &mut |k, n| {
                        d.store(k, Ordering::Relaxed);
                        t.store(n, Ordering::Relaxed);
                    },
                    &c,
                );
                let _ = tx.send(match r {
                    Ok(s) => Ok(format!("video: {} ({} frames in {:.1} s)", o.display(), s.frames, s.wall_s)),
                    Err(e) => Err(format!("video not written: {e}")),
                });
            })
            .map_err(|e| format!("cannot start the video thread: {e}"))?;
        Ok(VideoJob { out, done, total, cancel, result, thread: Some(thread) })
    }

    /// Frames done and frames in all (0 of 0 until the job has counted them).
    pub fn progress(&self) -> (usize, usize) {
        (self.done.load(Ordering::Relaxed), self.total.load(Ordering::Relaxed))
    }

    /// Stop between frames; nothing is left under the output name.
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    /// The job's outcome once it has ended.
    pub fn poll(&mut self) -> Option<Result<String, String>> {
        let r = match self.result.try_recv() {
            Ok(r) => r,
            Err(TryRecvError::Empty) => return None,
            // The thread ended without a word: it panicked.
            Err(TryRecvError::Disconnected) => Err("video not written: the video thread stopped unexpectedly".into()),
        };
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
        Some(r)
    }
}

impl Drop for VideoJob {
    /// Closing the window stops the job (its partial file is removed).
    fn drop(&mut self) {
        self.cancel();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}
