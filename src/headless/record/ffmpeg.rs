//! The ffmpeg subprocess of a recording: started with `-xerror` in its own process group, fed
//! raw RGBA frames on its standard input in chunks (each one counted, so a stall shows), killed
//! and reaped when the recording ends early, and the time without progress after which it counts
//! as stalled.

use std::io::{Read, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::Receiver;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::files::AtomicFile;
use crate::render::RgbaImage;

use super::sink::EncodeSeconds;
use super::{OutputKind, RecordError};

/// Bytes per write to ffmpeg's input: progress is counted after each.
const PIPE_CHUNK: usize = 256 * 1024;
/// No progress for this long means ffmpeg has stalled (default; see [`stall_limit`]).
pub const STALL_DEFAULT: Duration = Duration::from_secs(30);
/// The environment variable that sets the stall limit in seconds (the tests use about 2 s).
pub const STALL_ENV: &str = "QUADLAB_FFMPEG_STALL_S";
/// How long a failed ffmpeg gets to exit (and say why) before it is killed.
pub(super) const EXIT_GRACE: Duration = Duration::from_secs(2);

/// How long the sink waits for ffmpeg to take a frame or finish the file without any sign of
/// progress before it kills it: [`STALL_ENV`] seconds when set to a positive number, else
/// [`STALL_DEFAULT`].
pub fn stall_limit() -> Duration {
    std::env::var(STALL_ENV)
        .ok()
        .and_then(|v| v.trim().parse::<f64>().ok())
        .filter(|s| s.is_finite() && *s > 0.0)
        .map_or(STALL_DEFAULT, Duration::from_secs_f64)
}

/// An ffmpeg child and the thread collecting what it says on stderr.
pub(super) struct Ffmpeg {
    pub(super) child: Child,
    log: Option<JoinHandle<String>>,
}

impl Ffmpeg {
    /// Kill (if still running) and reap it; what it said.
    pub(super) fn stop(mut self) -> String {
        let _ = self.child.kill();
        let _ = self.child.wait();
        self.log.take().and_then(|l| l.join().ok()).unwrap_or_default()
    }

    /// Start ffmpeg writing `kind` into `file` (its temporary path, or for a device or FIFO
    /// `out` itself); its stderr is collected.
    pub(super) fn spawn(
        kind: OutputKind,
        file: &AtomicFile,
        out: &Path,
        width: u32,
        height: u32,
        fps: f64,
    ) -> Result<(Ffmpeg, ChildStdin), RecordError> {
        let mut child = command(kind, file, out, width, height, fps).spawn().map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => RecordError::FfmpegMissing,
            _ => RecordError::Encoder(format!("cannot start ffmpeg: {e}")),
        })?;
        let log = child.stderr.take().map(|mut e| {
            std::thread::Builder::new().name("quadlab-ffmpeg-log".into()).spawn(move || {
                let mut s = String::new();
                let _ = e.read_to_string(&mut s);
                s
            })
        });
        let (log, log_error) = match log {
            Some(Ok(handle)) => (Some(handle), None),
            Some(Err(e)) => (None, Some(e)),
            None => (None, None),
        };
        let stdin = child.stdin.take();
        let ffmpeg = Ffmpeg { child, log };
        // Nothing would read ffmpeg's stderr: stop it, as for a missing stdin.
        if let Some(e) = log_error {
            ffmpeg.stop();
            return Err(RecordError::Encoder(format!("cannot start ffmpeg's log reader: {e}")));
        }
        match stdin {
            Some(stdin) => Ok((ffmpeg, stdin)),
            None => {
                ffmpeg.stop();
                Err(RecordError::Io("ffmpeg: no standard input".into()))
            }
        }
    }
}

fn command(kind: OutputKind, file: &AtomicFile, out: &Path, width: u32, height: u32, fps: f64) -> Command {
    let mut cmd = Command::new("ffmpeg");
    // -xerror: stop at the first error (a full disk) with a failing status, not carry on.
    cmd.args(["-hide_banner", "-loglevel", "error", "-xerror", "-nostdin", "-y"])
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
    // The temporary file, or (a device or FIFO, which quadlab holds open) the output itself;
    // `file:` so that a `:` in the name is not read as a protocol.
    let mut target = std::ffi::OsString::from("file:");
    target.push(file.temp_path().unwrap_or(out));
    cmd.arg(target).stdout(Stdio::null());
    cmd.stdin(Stdio::piped()).stderr(Stdio::piped());
    // Its own process group: a terminal's Ctrl-C reaches quadlab only, which stops between
    // frames, kills ffmpeg and removes the partial file (ffmpeg interrupted by itself would
    // finish a truncated file).
    #[cfg(unix)]
    std::os::unix::process::CommandExt::process_group(&mut cmd, 0);
    cmd
}

/// Feed every frame of `rx` to ffmpeg, counting the bytes in `progress`.
pub(super) fn pipe_frames(
    mut stdin: ChildStdin,
    rx: Receiver<RgbaImage>,
    progress: &AtomicU64,
) -> Result<EncodeSeconds, String> {
    let mut busy = 0.0;
    for image in rx {
        let t = Instant::now();
        for chunk in image.pixels.chunks(PIPE_CHUNK) {
            stdin.write_all(chunk).map_err(|e| format!("writing a frame to ffmpeg: {e}"))?;
            progress.fetch_add(chunk.len() as u64, Ordering::Relaxed);
        }
        busy += t.elapsed().as_secs_f64();
    }
    drop(stdin);
    Ok(busy)
}
