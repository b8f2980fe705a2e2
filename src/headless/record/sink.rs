//! Where a recording's frames go: an `ffmpeg` subprocess fed raw RGBA frames on its standard
//! input (`.mp4` as H.264, `.gif` with a palette), or a folder of numbered PNGs. Every sink
//! writes under a temporary name beside the output and renames it into place only when the last
//! frame is in, so an interrupted or failed recording leaves nothing under the output name.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;
use std::time::Instant;

use crate::headless::png_file::write_png;
use crate::render::RgbaImage;

use super::RecordError;

/// Frames queued for the writer thread at most (the renderer runs ahead by this much).
const QUEUE_FRAMES: usize = 3;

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

/// The temporary name `out` is written under: hidden, beside it, same extension.
fn partial_path(out: &Path) -> PathBuf {
    let name = out.file_name().map_or_else(|| "recording".into(), |n| n.to_string_lossy().into_owned());
    let partial = match out.extension() {
        Some(ext) => format!(".{}.partial.{}", name, ext.to_string_lossy()),
        None => format!(".{name}.partial"),
    };
    out.with_file_name(partial)
}

/// Time spent by the writer thread (s): waiting on ffmpeg's input pipe, or encoding PNGs.
pub type EncodeSeconds = f64;

/// An open output: frames go to a writer thread through a short queue.
pub struct Sink {
    kind: OutputKind,
    out: PathBuf,
    partial: PathBuf,
    frames: Option<SyncSender<RgbaImage>>,
    writer: Option<JoinHandle<Result<EncodeSeconds, String>>>,
    ffmpeg: Option<Child>,
    ffmpeg_log: Option<JoinHandle<String>>,
    done: bool,
}

impl Sink {
    /// Open `out` for `width × height` frames at `fps` frames per second.
    pub fn open(out: &Path, width: u32, height: u32, fps: f64) -> Result<Sink, RecordError> {
        let kind = OutputKind::of(out)?;
        let partial = partial_path(out);
        if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty())
            && !parent.is_dir()
        {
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
        if out.is_file() && kind == OutputKind::PngFolder {
            return Err(RecordError::Usage(format!("--out {}: is a file, not a folder", out.display())));
        }
        remove_partial(&partial);
        let (tx, rx) = sync_channel::<RgbaImage>(QUEUE_FRAMES);
        let (writer, ffmpeg, ffmpeg_log) = match kind {
            OutputKind::PngFolder => {
                std::fs::create_dir_all(&partial)
                    .map_err(|e| RecordError::Io(format!("{}: {e}", partial.display())))?;
                let dir = partial.clone();
                (spawn_writer(move || write_pngs(&dir, rx))?, None, None)
            }
            OutputKind::Mp4 | OutputKind::Gif => {
                let mut child = spawn_ffmpeg(kind, &partial, width, height, fps)?;
                let stdin = child.stdin.take().ok_or_else(|| RecordError::Io("ffmpeg: no standard input".into()))?;
                let log = child.stderr.take().map(|mut e| {
                    std::thread::spawn(move || {
                        let mut s = String::new();
                        let _ = e.read_to_string(&mut s);
                        s
                    })
                });
                (spawn_writer(move || pipe_frames(stdin, rx))?, Some(child), log)
            }
        };
        Ok(Sink {
            kind,
            out: out.to_path_buf(),
            partial,
            frames: Some(tx),
            writer: Some(writer),
            ffmpeg,
            ffmpeg_log,
            done: false,
        })
    }

    /// What is being written.
    pub fn kind(&self) -> OutputKind {
        self.kind
    }

    /// Queue one frame (blocks while the queue is full: the encoder sets the pace).
    pub fn push(&mut self, image: RgbaImage) -> Result<(), RecordError> {
        let sent = self.frames.as_ref().is_some_and(|tx| tx.send(image).is_ok());
        if sent {
            return Ok(());
        }
        // The writer stopped: its error says why.
        Err(self.join_writer().err().unwrap_or_else(|| RecordError::Io("the frame writer stopped".into())))
    }

    fn join_writer(&mut self) -> Result<EncodeSeconds, RecordError> {
        self.frames = None;
        let Some(w) = self.writer.take() else { return Ok(0.0) };
        let result = w.join().map_err(|_| RecordError::Io("the frame writer panicked".into()))?;
        result.map_err(|e| self.ffmpeg_error(e))
    }

    fn ffmpeg_error(&mut self, e: String) -> RecordError {
        match self.ffmpeg.take() {
            Some(mut child) => {
                let _ = child.kill();
                let _ = child.wait();
                let log = self.ffmpeg_log.take().and_then(|l| l.join().ok()).unwrap_or_default();
                RecordError::Encoder(format!("{e}; ffmpeg said: {}", log.trim()))
            }
            None => RecordError::Io(e),
        }
    }

    /// All frames are in: finish encoding and move the file (or folder) into place. Returns the
    /// writer thread's encoding time (s).
    pub fn finish(mut self) -> Result<EncodeSeconds, RecordError> {
        let encode_s = self.join_writer()?;
        let wait = Instant::now();
        if let Some(mut child) = self.ffmpeg.take() {
            let status = child.wait().map_err(|e| RecordError::Encoder(format!("ffmpeg: {e}")))?;
            let log = self.ffmpeg_log.take().and_then(|l| l.join().ok()).unwrap_or_default();
            if !status.success() {
                return Err(RecordError::Encoder(format!("ffmpeg failed ({status}): {}", log.trim())));
            }
        }
        let encode_s = encode_s + wait.elapsed().as_secs_f64();
        if self.kind == OutputKind::PngFolder && self.out.is_dir() {
            // An empty folder (checked at open) is replaced.
            std::fs::remove_dir(&self.out).map_err(|e| RecordError::Io(format!("{}: {e}", self.out.display())))?;
        }
        std::fs::rename(&self.partial, &self.out).map_err(|e| {
            RecordError::Io(format!("cannot move {} to {}: {e}", self.partial.display(), self.out.display()))
        })?;
        self.done = true;
        Ok(encode_s)
    }
}

impl Drop for Sink {
    /// Not finished (an error, Ctrl-C): stop the encoder and leave nothing behind.
    fn drop(&mut self) {
        if self.done {
            return;
        }
        self.frames = None;
        if let Some(mut child) = self.ffmpeg.take() {
            let _ = child.kill();
            let _ = child.wait();
        }
        if let Some(w) = self.writer.take() {
            let _ = w.join();
        }
        remove_partial(&self.partial);
    }
}

fn remove_partial(partial: &Path) {
    if partial.is_dir() {
        let _ = std::fs::remove_dir_all(partial);
    } else if partial.exists() {
        let _ = std::fs::remove_file(partial);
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

fn spawn_ffmpeg(kind: OutputKind, partial: &Path, width: u32, height: u32, fps: f64) -> Result<Child, RecordError> {
    let mut cmd = Command::new("ffmpeg");
    cmd.args(["-hide_banner", "-loglevel", "error", "-nostdin", "-y"])
        .args(["-f", "rawvideo", "-pix_fmt", "rgba", "-s", &format!("{width}x{height}")])
        .args(["-framerate", &format!("{fps}"), "-i", "-"]);
    match kind {
        // yuv420p (what players expect) needs even sizes: pad odd ones by a pixel.
        OutputKind::Mp4 => cmd
            .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "veryfast", "-crf", "20"])
            .args(["-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"]),
        OutputKind::Gif => cmd
            // A palette per frame: the filter streams (one palette for the whole clip would make
            // ffmpeg hold every frame until the end, gigabytes for a minute at 1280x720).
            .args([
                "-vf",
                "split[a][b];[a]palettegen=stats_mode=single[p];[b][p]paletteuse=new=1:dither=bayer:bayer_scale=3",
            ])
            .args(["-loop", "0", "-f", "gif"]),
        OutputKind::PngFolder => &mut cmd,
    };
    cmd.arg(partial).stdin(Stdio::piped()).stdout(Stdio::null()).stderr(Stdio::piped());
    // Its own process group: a terminal's Ctrl-C reaches quadlab only, which stops between
    // frames and removes the partial file (ffmpeg interrupted by itself would fail mid-file).
    std::os::unix::process::CommandExt::process_group(&mut cmd, 0);
    cmd.spawn().map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => RecordError::FfmpegMissing,
        _ => RecordError::Encoder(format!("cannot start ffmpeg: {e}")),
    })
}

fn pipe_frames(mut stdin: ChildStdin, rx: Receiver<RgbaImage>) -> Result<EncodeSeconds, String> {
    let mut busy = 0.0;
    for image in rx {
        let t = Instant::now();
        stdin.write_all(&image.pixels).map_err(|e| format!("writing a frame to ffmpeg: {e}"))?;
        busy += t.elapsed().as_secs_f64();
    }
    drop(stdin);
    Ok(busy)
}

fn write_pngs(dir: &Path, rx: Receiver<RgbaImage>) -> Result<EncodeSeconds, String> {
    let mut busy = 0.0;
    for (i, image) in rx.into_iter().enumerate() {
        let t = Instant::now();
        write_png(&dir.join(png_name(i)), &image).map_err(|e| e.to_string())?;
        busy += t.elapsed().as_secs_f64();
    }
    Ok(busy)
}
