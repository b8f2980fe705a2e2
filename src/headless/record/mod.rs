//! Recording a session as a video (issue 5): re-fly the scenario with the log's edits, and at
//! fixed simulation times compose the window's frame off-screen and hand it to a sink (ffmpeg
//! for `.mp4` and `.gif`, or a PNG folder). Frames are taken at simulation times, never at
//! wall-clock times (DESIGN.md §3), so two recordings of one log are the same frames.

pub mod check;
pub mod composer;
pub mod ffmpeg;
pub mod flight;
pub mod lesson;
pub mod sink;

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use crate::render::{CameraPreset, GpuError, RgbaImage};
use crate::sim::scenario::{SessionFile, Violation};

pub use composer::{ComposeTimes, Composer, Layout};
pub use flight::Flight;
pub use sink::{OutputKind, Sink, png_name};

/// Seconds of video after the vehicle lost control (the banner says why), when `--to` is not given.
pub const LOST_TAIL_S: f64 = 2.0;

/// How long a title card (`--title`) shows before the flight (s).
pub const TITLE_CARD_S: f64 = 2.0;

/// What to record and how.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordRequest {
    /// Frames per second of the video, (0, 240].
    pub fps: f64,
    /// Frame size (px).
    pub size: (u32, u32),
    /// First frame's simulation time (s).
    pub from_s: f64,
    /// Last simulation time covered (s); `None`: the session's end.
    pub to_s: Option<f64>,
    /// Simulated seconds per video second, (0, 1000].
    pub speed: f64,
    /// The window's layout or the 3D view alone.
    pub layout: Layout,
    /// The camera preset.
    pub camera: CameraPreset,
    /// The plot tab the full and present layouts show (`None`: sliding surfaces).
    pub plot: Option<crate::ui::plots::PlotTab>,
    /// The UI scale of the panels and the 3D text (1 = the window's default).
    pub ui_scale: f32,
    /// A title card shown for [`TITLE_CARD_S`] before the flight (`--title`).
    pub title: Option<String>,
    /// Ghosts flying beside the session's vehicle (issue 6: `--controllers a,b,...` names the
    /// primary vehicle first and these after it).
    pub ghosts: Vec<crate::sim::ghost::GhostSpec>,
}

impl Default for RecordRequest {
    fn default() -> Self {
        RecordRequest {
            fps: 30.0,
            size: (1280, 720),
            from_s: 0.0,
            to_s: None,
            speed: 1.0,
            layout: Layout::Full,
            camera: CameraPreset::Chase,
            plot: None,
            ui_scale: 1.0,
            title: None,
            ghosts: Vec::new(),
        }
    }
}

/// Why a recording failed.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// A flag out of range, or an output name quadlab cannot write.
    #[error("{0}")]
    Usage(String),
    /// ffmpeg is not installed.
    #[error(
        "ffmpeg not found: .mp4 and .gif need it (Debian/Ubuntu: apt-get install ffmpeg); or write a PNG sequence with --out FOLDER"
    )]
    FfmpegMissing,
    /// ffmpeg refused or failed.
    #[error("{0}")]
    Encoder(String),
    /// A file or folder could not be written.
    #[error("{0}")]
    Io(String),
    /// A signal (SIGINT, SIGTERM, SIGHUP) or the window's cancel: nothing was left under the
    /// output name, and ffmpeg was stopped.
    #[error("interrupted: nothing written")]
    Interrupted,
    /// The scenario cannot be flown.
    #[error("{0}")]
    Scenario(#[from] Violation),
    /// The GPU failed.
    #[error("{0}")]
    Gpu(#[from] GpuError),
}

/// Where a recording's time went (s), and what it made.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RecordStats {
    /// Frames written.
    pub frames: usize,
    /// Wall time of the whole recording (s).
    pub wall_s: f64,
    /// Stepping the simulation (s).
    pub simulation_s: f64,
    /// Rendering stages (s).
    pub compose: ComposeTimes,
    /// The encoder's own time on its thread (s): pipe writes to ffmpeg, or PNG encoding.
    pub encode_s: f64,
    /// Waiting for the encoder's queue (s): the renderer ran ahead of it.
    pub queue_wait_s: f64,
    /// The adapter that drew the frames.
    pub adapter: String,
}

/// The frame times `from + k · speed / fps`, k = 0 .. n−1, covering `[from, to)`.
pub fn frame_times(req: &RecordRequest, end_s: f64) -> Result<Vec<f64>, RecordError> {
    let to = req.to_s.unwrap_or(end_s);
    let usage = |m: String| Err(RecordError::Usage(m));
    if !(req.fps.is_finite() && req.fps > 0.0 && req.fps <= 240.0) {
        return usage(format!("--fps {}: must be in (0, 240] frames per second", req.fps));
    }
    if !(req.speed.is_finite() && req.speed > 0.0 && req.speed <= 1000.0) {
        return usage(format!("--speed {}: must be in (0, 1000] simulated seconds per video second", req.speed));
    }
    if !(req.from_s.is_finite() && req.from_s >= 0.0 && req.from_s < end_s) {
        return usage(format!("--from {}: must be in [0, {end_s}) s (the session's end)", req.from_s));
    }
    if !(to.is_finite() && to > req.from_s && to <= end_s) {
        return usage(format!(
            "--to {to}: must be in ({}, {end_s}] s (after --from, up to the session's end)",
            req.from_s
        ));
    }
    let step = req.speed / req.fps;
    let n = ((to - req.from_s) / step).round().max(1.0) as usize;
    Ok((0..n).map(|k| req.from_s + k as f64 * step).collect())
}

/// Record `session` as `req` asks, handing every frame to `sink` in order; `progress` is told
/// (frames done, frames in all) after each frame; `cancel` stops it between frames.
pub fn record_frames(
    session: &SessionFile,
    req: &RecordRequest,
    sink: &mut dyn FnMut(RgbaImage) -> Result<(), RecordError>,
    progress: &mut dyn FnMut(usize, usize),
    cancel: &AtomicBool,
) -> Result<RecordStats, RecordError> {
    let start = Instant::now();
    let h = session.scenario.h_s;
    let mut end_s = (session.end_step as f64 * h).min(session.scenario.duration_s);
    if req.to_s.is_none() {
        // A run that loses control stops there: the video ends 2 s later, not on a frozen
        // vehicle for the rest of the scenario (a headless run finds out, in a fraction of a
        // second).
        // With ghosts the video runs until the last vehicle has stopped: a ghost flies on
        // after the primary vehicle lost control.
        let mut fleet = crate::sim::fleet::Fleet::new(&session.scenario, session.controller, &req.ghosts)?;
        fleet.replay(&session.edits, Some(session.end_step));
        let stop_s = fleet
            .reports()
            .iter()
            .try_fold(f64::NEG_INFINITY, |stop, r| r.lost_control.map(|l| stop.max(l.t_fail_s + LOST_TAIL_S)));
        if let Some(stop) = stop_s {
            end_s = end_s.min(stop);
        }
    }
    let times = frame_times(req, end_s)?;
    let (w, hgt) = req.size;
    if w == 0 || hgt == 0 || w > 8192 || hgt > 8192 {
        return Err(RecordError::Usage(format!("--size {w}x{hgt}: each side must be 1 to 8192 px")));
    }
    let mut flight =
        Flight::new(&session.scenario, session.controller, &session.edits, Some(session.end_step), &req.ghosts)?;
    let mut composer = Composer::new(w, hgt, req.layout, req.camera, req.fps)?.with_look(req.plot, req.ui_scale);
    let mut stats = RecordStats { adapter: composer.adapter_name(), ..RecordStats::default() };
    // The title card's frames first: the same image, TITLE_CARD_S long.
    let card_frames = if req.title.is_some() { (TITLE_CARD_S * req.fps).round() as usize } else { 0 };
    let total = card_frames + times.len();
    if let Some(title) = &req.title {
        let card = composer.title_card(title)?;
        for i in 0..card_frames {
            if cancel.load(Ordering::Relaxed) {
                return Err(RecordError::Interrupted);
            }
            sink(card.clone())?;
            stats.frames = i + 1;
            progress(i + 1, total);
        }
    }
    for (i, t) in times.iter().enumerate() {
        if cancel.load(Ordering::Relaxed) {
            return Err(RecordError::Interrupted);
        }
        let t_sim = Instant::now();
        flight.advance_to(*t);
        stats.simulation_s += t_sim.elapsed().as_secs_f64();
        let image = composer.compose(&mut flight, req.speed)?;
        let t_queue = Instant::now();
        sink(image)?;
        stats.queue_wait_s += t_queue.elapsed().as_secs_f64();
        stats.frames = card_frames + i + 1;
        progress(card_frames + i + 1, total);
    }
    stats.compose = composer.times;
    stats.wall_s = start.elapsed().as_secs_f64();
    Ok(stats)
}

/// Record `session` into `out` (`.mp4`, `.gif`, or a folder of PNGs): nothing is left under
/// `out` unless every frame made it and the file is complete; `cancel` stops it between frames
/// and while it waits for the encoder.
pub fn record(
    session: &SessionFile,
    req: &RecordRequest,
    out: &std::path::Path,
    progress: &mut dyn FnMut(usize, usize),
    cancel: &AtomicBool,
) -> Result<RecordStats, RecordError> {
    into_sink(out, req, cancel, |sink| record_frames(session, req, sink, progress, cancel))
}

/// The frames `frames` makes, encoded into `out` as `req` says: nothing is left under `out`
/// unless every frame made it and the file is complete.
pub fn into_sink(
    out: &std::path::Path,
    req: &RecordRequest,
    cancel: &AtomicBool,
    frames: impl FnOnce(&mut dyn FnMut(RgbaImage) -> Result<(), RecordError>) -> Result<RecordStats, RecordError>,
) -> Result<RecordStats, RecordError> {
    let start = Instant::now();
    let mut sink = Sink::open(out, req.size.0, req.size.1, req.fps)?;
    let mut stats = frames(&mut |image| sink.push(image, cancel))?;
    stats.encode_s = sink.finish(cancel)?;
    stats.wall_s = start.elapsed().as_secs_f64();
    Ok(stats)
}
