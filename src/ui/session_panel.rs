//! The session panel: save the session log, record it continuously, render the session as a
//! video in the background (issue 5). These are requests to the window, not commands to the
//! simulation: the panel sets them in [`SessionRequests`] and the window carries them out.

use egui::Ui;

/// What the user asked of the window this frame.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SessionRequests {
    /// Save the session log now.
    pub save_log: bool,
    /// Start or stop rewriting the session log as the session goes on.
    pub toggle_log_recording: bool,
    /// Render the session so far as a video, in the background.
    pub render_video: bool,
    /// Stop the video being rendered (nothing is left of it).
    pub cancel_video: bool,
    /// The file for the log (a script names it); `None`: a name with the time.
    pub log_path: Option<std::path::PathBuf>,
    /// The file for the video (a script names it); `None`: a name with the time.
    pub video_path: Option<std::path::PathBuf>,
}

/// What the panel shows of the window's session work (the window fills it in).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SessionStatus {
    /// The log file being rewritten as the session goes on, if recording.
    pub recording_log_to: Option<String>,
    /// Frames done and frames in all of the video being rendered.
    pub video_progress: Option<(usize, usize)>,
    /// The last outcome (a file written, or why not).
    pub message: Option<String>,
}

/// Buttons for the session log and the video; sets `requests`.
pub fn session_ui(ui: &mut Ui, requests: &mut SessionRequests, status: &SessionStatus) {
    ui.horizontal(|ui| {
        if ui.button("save log").on_hover_text("s: the scenario and every edit, to replay").clicked() {
            requests.save_log = true;
        }
        let mut recording = status.recording_log_to.is_some();
        if ui.checkbox(&mut recording, "record log").on_hover_text("l: keep the log file up to date").changed() {
            requests.toggle_log_recording = true;
        }
    });
    if let Some(p) = &status.recording_log_to {
        ui.label(format!("recording to {p}"));
    }
    match status.video_progress {
        Some((done, all)) => {
            ui.horizontal(|ui| {
                let f = if all > 0 { done as f32 / all as f32 } else { 0.0 };
                ui.add(egui::ProgressBar::new(f).desired_width(170.0).text(format!("{done}/{all} frames")));
                if ui.button("cancel").clicked() {
                    requests.cancel_video = true;
                }
            });
        }
        None => {
            if ui.button("render video").on_hover_text("v: the session so far as an .mp4, in the background").clicked()
            {
                requests.render_video = true;
            }
        }
    }
    if let Some(m) = &status.message {
        ui.label(m);
    }
}
