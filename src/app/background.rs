//! The window's background jobs: a session log recorded as the session flies on, and a video
//! of the session rendered while the user keeps flying ([`super::jobs`] holds the workers).
//! What the session panel (or a key, or a script) asked for is carried out here.

use std::path::PathBuf;

use crate::headless::record::RecordRequest;
use crate::sim::scenario::SessionFile;
use crate::ui::UiState;
use crate::ui::session_panel::SessionRequests;

use super::jobs::{LogRecorder, VideoJob, default_name, save_log};

/// Where the session stands this frame, as the jobs need it.
pub(super) struct Moment<'a> {
    /// The scenario's name (for the default file names).
    pub scenario_name: &'a str,
    /// Edits logged so far (`Snapshot::log_len`).
    pub log_len: usize,
    /// Steps flown (`Snapshot::report.steps`).
    pub step: u64,
    /// A reset or load was sent and its run has not been seen yet.
    pub restart_pending: bool,
}

/// The log being recorded and the video being rendered, if any.
#[derive(Default)]
pub(super) struct Background {
    log_recorder: Option<LogRecorder>,
    video: Option<VideoJob>,
}

impl Background {
    /// Carry out what the session panel asked for (`ui.requests`), keep a recorded log up to
    /// date, and follow the video job; messages go to the panel (`ui.session`). `session` is the
    /// session as a log now.
    pub(super) fn work(&mut self, ui: &mut UiState, now: &Moment<'_>, session: &dyn Fn() -> SessionFile) {
        let mut req = std::mem::take(&mut ui.requests);
        if now.restart_pending && (req.save_log || req.render_video) {
            // The log is of the new run, the snapshot perhaps of the old: ask again next frame.
            ui.requests = SessionRequests {
                save_log: std::mem::take(&mut req.save_log),
                render_video: std::mem::take(&mut req.render_video),
                log_path: req.log_path.clone(),
                video_path: req.video_path.clone(),
                ..SessionRequests::default()
            };
        }
        let named = |path: &Option<PathBuf>, what: &str, ext: &str| {
            path.clone().unwrap_or_else(|| default_name(what, now.scenario_name, ext))
        };
        if req.save_log {
            let path = named(&req.log_path, "session", "toml");
            let msg = match save_log(&path, &session()) {
                Ok(()) => format!("session log: {}", path.display()),
                Err(e) => format!("session log not saved: {e}"),
            };
            eprintln!("{msg}");
            ui.session.message = Some(msg);
        }
        if req.toggle_log_recording {
            self.log_recorder = match self.log_recorder.take() {
                Some(r) => {
                    ui.session.message = Some(format!("stopped recording the log: {}", r.path.display()));
                    None
                }
                None => Some(LogRecorder::new(named(&req.log_path, "session", "toml"))),
            };
        }
        if let Some(mut r) = self.log_recorder.take().filter(|_| !now.restart_pending) {
            match r.update(now.log_len, now.step, false, session) {
                Ok(()) => self.log_recorder = Some(r),
                Err(e) => ui.session.message = Some(format!("log recording stopped: {e}")),
            }
        }
        ui.session.recording_log_to = self.log_recorder.as_ref().map(|r| r.path.display().to_string());
        if req.cancel_video
            && let Some(v) = &self.video
        {
            v.cancel();
        }
        if req.render_video && self.video.is_none() {
            self.start_video(ui, named(&req.video_path, "video", "mp4"), session());
        }
        if let Some(job) = &mut self.video {
            ui.session.video_progress = Some(job.progress());
            if let Some(r) = job.poll() {
                let msg = r.unwrap_or_else(|e| e);
                eprintln!("{msg}");
                ui.session.message = Some(msg);
                ui.session.video_progress = None;
                self.video = None;
            }
        }
    }

    fn start_video(&mut self, ui: &mut UiState, out: PathBuf, session: SessionFile) {
        if session.end_step == 0 {
            ui.session.message = Some("nothing flown yet to render".into());
            return;
        }
        // The ghosts flying now (the session holds them) fly in the video from t = 0: a ghost
        // that joined later was caught up to exactly that run (`Ghost::joining`).
        let request = RecordRequest { ghosts: session.ghosts.clone(), ..Default::default() };
        match VideoJob::start(session, request, out) {
            Ok(job) => {
                ui.session.message = Some(format!("rendering {}", job.out.display()));
                self.video = Some(job);
            }
            Err(e) => ui.session.message = Some(e),
        }
    }

    /// A reset or load is being sent: a recorded log keeps the run it recorded, so its last
    /// state is written and the recording stops. The panel's message, if one was recording.
    pub(super) fn stop_log_at_reset(&mut self, now: &Moment<'_>, session: &dyn Fn() -> SessionFile) -> Option<String> {
        let mut r = self.log_recorder.take()?;
        Some(match r.update(now.log_len, now.step, true, session) {
            Ok(()) => format!("log recording stopped at the reset: {} holds the run before it", r.path.display()),
            Err(e) => format!("log recording stopped: {e}"),
        })
    }

    /// At the end of `--frames` (a test hook, a scripted demo): a video being rendered is
    /// finished rather than dropped (closing the window instead cancels it), and a recorded log
    /// gets the session's last state.
    pub(super) fn finish(&mut self, now: &Moment<'_>, session: &dyn Fn() -> SessionFile) {
        if let Some(mut job) = self.video.take() {
            eprintln!("waiting for the video {} to finish", job.out.display());
            loop {
                if let Some(r) = job.poll() {
                    eprintln!("{}", r.unwrap_or_else(|e| e));
                    break;
                }
                std::thread::sleep(std::time::Duration::from_millis(20));
            }
        }
        if let Some(mut r) = self.log_recorder.take()
            && let Err(e) = r.update(now.log_len, now.step, true, session)
        {
            eprintln!("session log: {e}");
        }
    }
}
