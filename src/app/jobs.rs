//! The window's session work beside the flight: the session log (saved on request, or rewritten
//! as the session goes on) and a video of the session rendered on a background thread while the
//! user keeps flying (issue 5, item 3).

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError, channel};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, PoisonError};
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

/// Write `session` to `path` atomically ([`crate::files`]: a device or FIFO is written in place).
pub fn save_log(path: &Path, session: &SessionFile) -> Result<(), String> {
    crate::files::write_atomic(path, session_to_toml(session).as_bytes())
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// What the UI thread and a log's writer thread share.
#[derive(Default)]
struct LogState {
    /// The newest session not yet written (latest wins: an older one is dropped unwritten).
    pending: Option<SessionFile>,
    /// The writer is writing one now.
    busy: bool,
    /// The first write that failed (the recording stops on it).
    error: Option<String>,
    /// The recorder is gone: write what is pending, then end.
    closing: bool,
}

/// A session log kept up to date while the session goes on. The file is rewritten on its own
/// thread, fed latest-wins, so a slow disk (or a FIFO waiting for its reader) never stalls a
/// frame; only the final write ([`LogRecorder::update`] with `force`, at a reset and at the end)
/// waits for the disk.
pub struct LogRecorder {
    /// The file.
    pub path: PathBuf,
    written: Option<(usize, u64)>,
    written_at: Instant,
    shared: Arc<(Mutex<LogState>, Condvar)>,
    thread: Option<JoinHandle<()>>,
}

impl LogRecorder {
    /// Start recording into `path` (written at the first [`LogRecorder::update`]).
    pub fn new(path: PathBuf) -> LogRecorder {
        let shared = Arc::new((Mutex::new(LogState::default()), Condvar::new()));
        let (s, p) = (Arc::clone(&shared), path.clone());
        // Without a thread (none could be started) the writes happen here, on the UI thread.
        let thread = std::thread::Builder::new().name("quadlab-log".into()).spawn(move || log_writer(&p, &s)).ok();
        LogRecorder { path, written: None, written_at: Instant::now(), shared, thread }
    }

    /// Rewrite the file when the log grew (at most every 250 ms) or the session moved on (every
    /// second); `force` writes now (the session's last state) and waits until it is written.
    /// Nothing changed: nothing written. An error is that of the first write that failed.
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
        if due || force && self.written != Some(now) {
            if self.thread.is_none() {
                save_log(&self.path, &session())?;
            } else {
                self.state().pending = Some(session());
                self.shared.1.notify_all();
            }
            self.written = Some(now);
            self.written_at = Instant::now();
        }
        let mut state = self.state();
        while force && self.thread.is_some() && (state.pending.is_some() || state.busy) {
            state = self.shared.1.wait(state).unwrap_or_else(PoisonError::into_inner);
        }
        state.error.clone().map_or(Ok(()), Err)
    }

    fn state(&self) -> MutexGuard<'_, LogState> {
        self.shared.0.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

impl Drop for LogRecorder {
    /// The writer finishes what is pending, then ends.
    fn drop(&mut self) {
        self.state().closing = true;
        self.shared.1.notify_all();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The writer thread of a [`LogRecorder`]: write the newest pending session until closed.
fn log_writer(path: &Path, shared: &(Mutex<LogState>, Condvar)) {
    let (lock, wake) = shared;
    let mut state = lock.lock().unwrap_or_else(PoisonError::into_inner);
    loop {
        if let Some(session) = state.pending.take() {
            state.busy = true;
            drop(state);
            let result = save_log(path, &session);
            state = lock.lock().unwrap_or_else(PoisonError::into_inner);
            state.busy = false;
            if let Err(e) = result {
                state.error.get_or_insert(e);
            }
            wake.notify_all();
        } else if state.closing {
            return;
        } else {
            state = wake.wait(state).unwrap_or_else(PoisonError::into_inner);
        }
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

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use std::os::unix::fs::FileTypeExt;

    #[test]
    fn a_recorded_log_is_written_off_the_ui_thread_and_a_fifo_stays_a_fifo() {
        let dir = std::env::temp_dir().join(format!("quadlab-log-fifo-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let fifo = dir.join("log.toml");
        assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
        let scenario = crate::sim::scenario::builtin_default().unwrap();
        let session = SessionFile {
            controller: scenario.controller,
            scenario,
            edits: Vec::new(),
            end_step: 10,
            ghosts: Vec::new(),
        };
        // The FIFO has no reader for half a second: the write waits for one, the UI must not.
        let path = fifo.clone();
        let reader = std::thread::Builder::new()
            .name("fifo-reader".into())
            .spawn(move || {
                std::thread::sleep(Duration::from_millis(500));
                std::fs::read_to_string(&path).unwrap()
            })
            .unwrap();
        let mut r = LogRecorder::new(fifo.clone());
        let t = Instant::now();
        r.update(0, 10, false, || session.clone()).unwrap();
        assert!(t.elapsed() < Duration::from_millis(300), "the UI thread waited {:?} for the disk", t.elapsed());
        // The final write waits until it is written.
        r.update(0, 10, true, || session.clone()).unwrap();
        let text = reader.join().unwrap();
        let back = crate::sim::scenario::parse_session("log.toml", &text).unwrap();
        assert_eq!(back, session);
        drop(r);
        assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo(), "the FIFO was replaced");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
