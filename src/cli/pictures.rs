//! The commands that draw: `render` (one frame), `record` (a video) and `reproduce` (the
//! paper's tables and figures), with the frame-size check they run before any work.

use super::args::{RecordArgs, RenderArgs, ReproduceArgs};
use super::commands::{scenario_of, signals};
use super::failure::{Failure, outln};
use crate::files::load_session;
use crate::headless::png_file::write_png;
use crate::headless::record::{RecordError, RecordRequest, RecordStats, record as record_video};
use crate::headless::{FrameRequest, RenderError, render_scenario};
use crate::render::GpuError;

/// `render`: fly a scenario to a time and write that frame of the 3D view as a PNG.
pub fn render(a: RenderArgs) -> Result<(), Failure> {
    let RenderArgs { scenario, time, out, size, camera, vehicles, no_msaa, body_axes, overrides } = a;
    check_frame_size("--size", size)?;
    let s = scenario_of(scenario.as_ref(), &overrides)?;
    let (controller, ghosts) = vehicles.resolve(s.controller, Vec::new());
    let req = FrameRequest {
        time_s: time,
        width: size.0,
        height: size.1,
        camera,
        controller,
        msaa: !no_msaa,
        body_axes,
        ghosts,
    };
    let signals = signals()?;
    let frame = render_scenario(&s, &req).map_err(|e| match e {
        RenderError::Time { .. } => Failure::InvalidFlag(e.to_string()),
        _ => Failure::Other(anyhow::anyhow!("{e}")),
    })?;
    // A signal during the rendering: stop before writing anything.
    if signals.received().is_some() {
        return Err(Failure::Interrupted(format!("{}: interrupted: nothing written", out.display())));
    }
    write_png(&out, &frame.image).map_err(|e| anyhow::anyhow!("{e}"))?;
    if let Some(l) = frame.lost {
        log::warn!(
            "{} lost control at t = {:.4} s ({}); the frame shows t = {:.4} s",
            req.controller,
            l.t_fail_s,
            l.reason,
            frame.shown_time_s
        );
    }
    outln!(
        "{}: {}x{} frame at t = {:.4} s, {} camera, {}, drawn on {}",
        out.display(),
        size.0,
        size.1,
        frame.shown_time_s,
        camera.name(),
        req.controller,
        frame.adapter
    );
    Ok(())
}

/// `record`: render a scenario or a session log as a video.
pub fn record(a: RecordArgs) -> Result<(), Failure> {
    let RecordArgs { input, lesson, out, fps, size, from, to, speed, layout, plot, ui_scale, title, camera, vehicles } =
        a;
    check_frame_size("--size", size)?;
    super::values::check_ui_scale(ui_scale).map_err(Failure::InvalidFlag)?;
    if let Some(name) = lesson {
        // The lesson sets the tab, camera, speed and vehicles of each step.
        let lesson = crate::lesson::load(&name).map_err(|e| Failure::InvalidFlag(e.to_string()))?;
        let req = RecordRequest { fps, size, layout, camera, plot, ui_scale, ..RecordRequest::default() };
        let stats = record_with_progress(&out, |progress, cancel| {
            crate::headless::record::lesson::record_lesson(&lesson, &req, &out, progress, cancel)
        })?;
        return print_record_stats(&out, &req, &stats);
    }
    let Some(input) = input else {
        return Err(Failure::InvalidFlag("give a scenario, a session log or --lesson".into()));
    };
    let mut session = load_session(&input)?;
    // --controllers replaces the log's vehicles; without it the log's ghosts fly.
    let (controller, ghosts) = vehicles.resolve(session.controller, session.ghosts.clone());
    session.controller = controller;
    if title.as_deref().is_some_and(|t| t.trim().is_empty() || t.len() > 400) {
        return Err(Failure::InvalidFlag("--title: must be 1 to 400 bytes of text".into()));
    }
    // `\n` typed in the text breaks the line, as a line break does.
    let title = title.map(|t| t.replace("\\n", "\n"));
    let req = RecordRequest { fps, size, from_s: from, to_s: to, speed, layout, camera, plot, ui_scale, title, ghosts };
    let stats = record_with_progress(&out, |progress, cancel| record_video(&session, &req, &out, progress, cancel))?;
    print_record_stats(&out, &req, &stats)
}

/// `reproduce`: fly both paper scenarios under every controller and write tables, figures and
/// REPRODUCTION.md.
pub fn reproduce(a: ReproduceArgs) -> Result<(), Failure> {
    let ReproduceArgs { out, duration, figure_size } = a;
    check_frame_size("--figure-size", figure_size)?;
    let req = crate::reproduce::ReproduceRequest { out_dir: out, duration_s: duration, figure_size };
    let summary = crate::reproduce::reproduce(&req, signals()?.flag()).map_err(|e| match e {
        crate::reproduce::ReproduceError::Scenario(v) => Failure::InvalidFlag(format!("--duration: {v}")),
        crate::reproduce::ReproduceError::Interrupted(_) => Failure::Interrupted(e.to_string()),
        other => Failure::Other(anyhow::anyhow!("{other}")),
    })?;
    for f in &summary.files {
        outln!("{}", f.display());
    }
    outln!("{} runs and {} files in {:.1} s", summary.runs, summary.files.len(), summary.wall_s);
    Ok(())
}

/// Refuse a frame size (`flag`) the GPU cannot draw and read back, before any work (exit 2,
/// naming the limit and the adapter).
fn check_frame_size(flag: &str, (width, height): (u32, u32)) -> Result<(), Failure> {
    match crate::render::gpu::check_headless_size(width, height) {
        Err(e @ GpuError::Size { .. }) => Err(Failure::InvalidFlag(format!("{flag}: {e}"))),
        // No adapter at all: the command itself says so, with what to install.
        _ => Ok(()),
    }
}

/// `record` with a progress bar on a terminal (hidden otherwise) and SIGINT, SIGTERM and SIGHUP
/// handled: an interrupted recording leaves nothing under the output name, and no ffmpeg.
fn record_with_progress(
    out: &std::path::Path,
    run: impl FnOnce(&mut dyn FnMut(usize, usize), &std::sync::atomic::AtomicBool) -> Result<RecordStats, RecordError>,
) -> Result<RecordStats, Failure> {
    let cancel = signals()?.flag();
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames  {elapsed} elapsed, ETA {eta}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let result = run(
        &mut |done, all| {
            bar.set_length(all as u64);
            bar.set_position(done as u64);
        },
        cancel,
    );
    bar.finish_and_clear();
    result.map_err(|e| match e {
        RecordError::Usage(_) => Failure::InvalidFlag(e.to_string()),
        RecordError::Interrupted => Failure::Interrupted(format!("{}: {e}", out.display())),
        _ => Failure::Other(anyhow::anyhow!("{e}")),
    })
}

fn print_record_stats(out: &std::path::Path, req: &RecordRequest, st: &RecordStats) -> Result<(), Failure> {
    let video_s = st.frames as f64 / req.fps;
    outln!(
        "{}: {} frames, {}x{} at {} frames/s ({video_s:.2} s of video), {} layout, drawn on {}",
        out.display(),
        st.frames,
        req.size.0,
        req.size.1,
        req.fps,
        req.layout.name(),
        st.adapter
    );
    let c = &st.compose;
    outln!(
        "wall {:.2} s ({:.2}x real time): simulation {:.2} s, UI {:.2} s, rendering {:.2} s, readback {:.2} s, \
         waiting for the encoder {:.2} s (encoder thread busy {:.2} s)",
        st.wall_s,
        video_s / st.wall_s.max(1e-9),
        st.simulation_s,
        c.ui_s,
        c.render_s,
        c.readback_s,
        st.queue_wait_s,
        st.encode_s
    );
    Ok(())
}
