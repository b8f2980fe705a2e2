//! Where a recording's frames go: an `ffmpeg` subprocess fed raw RGBA frames on its standard
//! input (`.mp4` as H.264, `.gif` with a palette), or a folder of numbered PNGs. Every sink
//! writes through [`crate::files`]: under a unique hidden temporary name beside the output,
//! checked ([`super::check`]) and renamed into place only when the last frame is in, so an
//! interrupted, failed or stalled recording leaves nothing under the output name (a device or
//! FIFO is written in place). ffmpeg runs with `-xerror` in its own process group; a sink that
//! is dropped unfinished kills and reaps it, and one that sees no progress for
//! [`super::ffmpeg::stall_limit`] (ffmpeg stopped reading) kills it and fails naming the stall.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError, sync_channel};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::files::{AtomicFile, StagingDir};
use crate::headless::png_file::{PngError, write_png};
use crate::render::RgbaImage;

use super::RecordError;
use super::ffmpeg::{EXIT_GRACE, Ffmpeg, pipe_frames, stall_limit};

/// Frames queued for the writer thread at most (the renderer runs ahead by this much).
const QUEUE_FRAMES: usize = 3;
/// How often a waiting sink looks at the cancel flag and at progress.
const POLL: Duration = Duration::from_millis(2);
/// What the output name asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputKind {
    /// H.264 in MP4, through ffmpeg.
    Mp4,
    /// An animated GIF, through ffmpeg.
    Gif,
    /// A folder of `frame-000000.png`, `frame-000001.png`, ...
    PngFolder,
}

impl OutputKind {
    /// The kind `path` names: `.mp4`, `.gif`, or no extension (a folder).
    pub fn of(path: &Path) -> Result<OutputKind, RecordError> {
        match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
            Some("mp4") => Ok(OutputKind::Mp4),
            Some("gif") => Ok(OutputKind::Gif),
            None => Ok(OutputKind::PngFolder),
            Some(other) => Err(RecordError::Usage(format!(
                "--out {}: `.{other}` is not a format quadlab writes; use .mp4, .gif or a folder name (PNG sequence)",
                path.display()
            ))),
        }
    }
}

/// The PNG file name of frame `i` in a sequence.
pub fn png_name(i: usize) -> String {
    format!("frame-{i:06}.png")
}

/// Time spent by the writer thread (s): waiting on ffmpeg's input pipe, or encoding PNGs.
pub type EncodeSeconds = f64;

/// What the frames are written into until the output is complete.
enum Staging {
    /// The video file (ffmpeg writes the temporary path, or the device handed to it).
    File(AtomicFile),
    /// The PNG sequence's hidden folder.
    Folder(StagingDir),
}

/// Counts no progress for longer than a limit.
struct Watchdog {
    last: u64,
    since: Instant,
    limit: Duration,
}

impl Watchdog {
    fn new(limit: Duration, progress: u64) -> Watchdog {
        Watchdog { last: progress, since: Instant::now(), limit }
    }

    /// True when `progress` has not changed for the limit.
    fn stalled(&mut self, progress: u64) -> bool {
        if progress != self.last {
            self.last = progress;
            self.since = Instant::now();
        }
        self.since.elapsed() >= self.limit
    }
}

/// An open output: frames go to a writer thread through a short queue.
pub struct Sink {
    kind: OutputKind,
    out: PathBuf,
    staging: Option<Staging>,
    frames: Option<SyncSender<RgbaImage>>,
    writer: Option<JoinHandle<Result<EncodeSeconds, String>>>,
    /// Bytes handed to ffmpeg, or PNG frames written, so far.
    progress: Arc<AtomicU64>,
    ffmpeg: Option<Ffmpeg>,
    stall: Duration,
}

impl Sink {
    /// Open `out` for `width × height` frames at `fps` frames per second.
    pub fn open(out: &Path, width: u32, height: u32, fps: f64) -> Result<Sink, RecordError> {
        let kind = OutputKind::of(out)?;
        let io = |e: std::io::Error| RecordError::Io(format!("{}: {e}", out.display()));
        let parent = match out.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        if !parent.is_dir() {
            return Err(RecordError::Usage(format!(
                "--out {}: the folder {} does not exist",
                out.display(),
                parent.display()
            )));
        }
        if kind == OutputKind::PngFolder && out.is_dir() && std::fs::read_dir(out).is_ok_and(|mut d| d.next().is_some())
        {
            return Err(RecordError::Usage(format!(
                "--out {}: the folder exists and is not empty; name a new or empty folder",
                out.display()
            )));
        }
        if kind == OutputKind::PngFolder && out.exists() && !out.is_dir() {
            return Err(RecordError::Usage(format!("--out {}: is a file, not a folder", out.display())));
        }
        let (tx, rx) = sync_channel::<RgbaImage>(QUEUE_FRAMES);
        let progress = Arc::new(AtomicU64::new(0));
        let counted = Arc::clone(&progress);
        let (staging, writer, ffmpeg) = match kind {
            OutputKind::PngFolder => {
                let dir = StagingDir::new_in(parent, &out.file_name().map_or("frames".into(), |n| n.to_string_lossy()))
                    .map_err(io)?;
                let path = dir.path().to_path_buf();
                (Staging::Folder(dir), spawn_writer(move || write_pngs(&path, rx, &counted))?, None)
            }
            OutputKind::Mp4 | OutputKind::Gif => {
                let file = AtomicFile::create(out).map_err(io)?;
                let (ffmpeg, stdin) = Ffmpeg::spawn(kind, &file, out, width, height, fps)?;
                (Staging::File(file), spawn_writer(move || pipe_frames(stdin, rx, &counted))?, Some(ffmpeg))
            }
        };
        Ok(Sink {
            kind,
            out: out.to_path_buf(),
            staging: Some(staging),
            frames: Some(tx),
            writer: Some(writer),
            progress,
            ffmpeg,
            stall: stall_limit(),
        })
    }

    /// What is being written.
    pub fn kind(&self) -> OutputKind {
        self.kind
    }

    /// Progress so far: bytes piped or frames written, and what ffmpeg has written.
    fn progress(&self) -> u64 {
        let file = match &self.staging {
            Some(Staging::File(f)) => f.temp_path().and_then(|p| std::fs::metadata(p).ok()).map_or(0, |m| m.len()),
            _ => 0,
        };
        self.progress.load(Ordering::Relaxed).wrapping_add(file)
    }

    /// Wait until `done` says so, looking at `cancel` and (for ffmpeg) at progress every few ms.
    fn wait(&mut self, cancel: &AtomicBool, mut done: impl FnMut(&mut Sink) -> bool) -> Result<(), RecordError> {
        let mut dog = Watchdog::new(self.stall, self.progress());
        while !done(self) {
            if cancel.load(Ordering::Relaxed) {
                return Err(RecordError::Interrupted);
            }
            if self.ffmpeg.is_some() && dog.stalled(self.progress()) {
                let log = self.ffmpeg.take().map(Ffmpeg::stop).unwrap_or_default();
                return Err(RecordError::Encoder(format!(
                    "{}: ffmpeg stalled: no progress for {:.1} s, so it was stopped (nothing written){}",
                    self.out.display(),
                    self.stall.as_secs_f64(),
                    said(&log)
                )));
            }
            std::thread::sleep(POLL);
        }
        Ok(())
    }

    /// Queue one frame (waits while the queue is full: the encoder sets the pace). `cancel`
    /// stops the wait; a stalled ffmpeg is killed and named.
    pub fn push(&mut self, image: RgbaImage, cancel: &AtomicBool) -> Result<(), RecordError> {
        let mut image = Some(image);
        let mut gone = false;
        self.wait(cancel, |sink| {
            let Some((tx, img)) = sink.frames.as_ref().zip(image.take()) else {
                gone = true;
                return true;
            };
            match tx.try_send(img) {
                Ok(()) => true,
                Err(TrySendError::Full(back)) => {
                    image = Some(back);
                    false
                }
                Err(TrySendError::Disconnected(_)) => {
                    gone = true;
                    true
                }
            }
        })?;
        if gone {
            // The writer stopped: its error says why.
            return Err(self
                .join_writer(cancel)
                .err()
                .unwrap_or_else(|| RecordError::Io("the frame writer stopped".into())));
        }
        Ok(())
    }

    fn join_writer(&mut self, cancel: &AtomicBool) -> Result<EncodeSeconds, RecordError> {
        self.frames = None;
        self.wait(cancel, |sink| sink.writer.as_ref().is_none_or(JoinHandle::is_finished))?;
        let Some(w) = self.writer.take() else { return Ok(0.0) };
        let result = w.join().map_err(|_| RecordError::Io("the frame writer panicked".into()))?;
        result.map_err(|e| self.writer_error(e))
    }

    /// The writer's error; with ffmpeg, what ffmpeg said (its own failure comes first: with
    /// `-xerror` it exits at the first error, and the pipe then breaks).
    fn writer_error(&mut self, e: String) -> RecordError {
        let out = self.out.display();
        match self.ffmpeg.take() {
            Some(mut f) => {
                let deadline = Instant::now() + EXIT_GRACE;
                let status = loop {
                    match f.child.try_wait() {
                        Ok(None) if Instant::now() < deadline => std::thread::sleep(POLL),
                        Ok(s) => break s,
                        Err(_) => break None,
                    }
                };
                let log = f.stop();
                match status.filter(|s| !s.success()) {
                    Some(s) => RecordError::Encoder(format!("{out}: ffmpeg failed ({s}){}", said(&log))),
                    None => RecordError::Encoder(format!("{out}: {e}{}", said(&log))),
                }
            }
            None => RecordError::Io(format!("{out}: {e}")),
        }
    }

    /// All frames are in: let ffmpeg finish, check the file, and move the file (or folder) into
    /// place. Returns the writer thread's encoding time (s).
    pub fn finish(mut self, cancel: &AtomicBool) -> Result<EncodeSeconds, RecordError> {
        let encode_s = self.join_writer(cancel)?;
        let wait = Instant::now();
        let out = self.out.clone();
        if self.ffmpeg.is_some() {
            self.wait(cancel, |sink| sink.ffmpeg.as_mut().is_none_or(|f| !matches!(f.child.try_wait(), Ok(None))))?;
            if let Some(mut f) = self.ffmpeg.take() {
                let status =
                    f.child.wait().map_err(|e| RecordError::Encoder(format!("{}: ffmpeg: {e}", out.display())))?;
                let log = f.stop();
                if !status.success() {
                    return Err(RecordError::Encoder(format!(
                        "{}: ffmpeg failed ({status}){}",
                        out.display(),
                        said(&log)
                    )));
                }
                if let Some(Staging::File(file)) = &self.staging
                    && let Some(why) = file.temp_path().and_then(|p| super::check::incomplete(p, self.kind))
                {
                    return Err(RecordError::Encoder(format!(
                        "{}: ffmpeg exited but the file is incomplete: {why} (is the disk full?){}",
                        out.display(),
                        said(&log)
                    )));
                }
            }
        }
        let encode_s = encode_s + wait.elapsed().as_secs_f64();
        if cancel.load(Ordering::Relaxed) {
            return Err(RecordError::Interrupted);
        }
        let moved = match self.staging.take() {
            Some(Staging::File(f)) => f.commit(),
            Some(Staging::Folder(d)) => d.persist(&out),
            None => Ok(()),
        };
        moved.map_err(|e| RecordError::Io(format!("{}: {e}", out.display())))?;
        Ok(encode_s)
    }
}

/// `; ffmpeg said: …` when it said something.
fn said(log: &str) -> String {
    let log = log.trim();
    if log.is_empty() { String::new() } else { format!("; ffmpeg said: {log}") }
}

impl Drop for Sink {
    /// Not finished (an error, a signal): stop the encoder (killed and reaped) and leave nothing
    /// behind (the staging file or folder removes itself).
    fn drop(&mut self) {
        self.frames = None;
        if let Some(f) = self.ffmpeg.take() {
            f.stop();
        }
        if let Some(w) = self.writer.take() {
            let _ = w.join();
        }
    }
}

fn spawn_writer(
    f: impl FnOnce() -> Result<EncodeSeconds, String> + Send + 'static,
) -> Result<JoinHandle<Result<EncodeSeconds, String>>, RecordError> {
    std::thread::Builder::new()
        .name("quadlab-frames".into())
        .spawn(f)
        .map_err(|e| RecordError::Io(format!("cannot start the frame writer: {e}")))
}

fn write_pngs(dir: &Path, rx: Receiver<RgbaImage>, progress: &AtomicU64) -> Result<EncodeSeconds, String> {
    let mut busy = 0.0;
    for (i, image) in rx.into_iter().enumerate() {
        let t = Instant::now();
        write_png(&dir.join(png_name(i)), &image).map_err(|e| match e {
            // The folder is the hidden staging one: the frame's name says enough.
            PngError::Io { source, .. } => format!("{}: {source}", png_name(i)),
            other => other.to_string(),
        })?;
        progress.fetch_add(1, Ordering::Relaxed);
        busy += t.elapsed().as_secs_f64();
    }
    Ok(busy)
}
