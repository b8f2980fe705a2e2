//! `record --lesson NAME` (issue 17, item 1): a lesson played unattended into a video, as
//! `--auto` plays it in the window: each step for its `seconds` of flight at its speed, with its
//! caption over the 3D view (full and present layouts; a step's pause and freeze do not apply
//! to a video). The flight is deterministic: at each
//! step the session is flown again from t = 0 (or from its scenario's start after a load) with
//! every edit the lesson made so far at its step, its ghosts beside it, so that a jump, a load
//! or a ghost joining need nothing the recorder does not already do for a session log.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use super::{Composer, Flight, RecordError, RecordRequest, RecordStats};
use crate::lesson::Lesson;
use crate::render::RgbaImage;
use crate::runtime::{LoggedEdit, Speed};
use crate::sim::faults::{Fault, FaultShape};
use crate::sim::ghost::GhostSpec;
use crate::sim::simulator::Edit;
use crate::ui::lesson::LessonView;

/// Simulated seconds per video second of a step flown at speed "max".
pub const MAX_SPEED_IN_VIDEO: f64 = 4.0;

/// Record `lesson` into `out` (`.mp4`, `.gif` or a PNG folder) as `req` asks (its size, fps,
/// layout, UI scale; the lesson sets the tab, camera and speed of each step).
pub fn record_lesson(
    lesson: &Lesson,
    req: &RecordRequest,
    out: &std::path::Path,
    progress: &mut dyn FnMut(usize, usize),
    cancel: &AtomicBool,
) -> Result<RecordStats, RecordError> {
    super::into_sink(out, req, cancel, |sink| lesson_frames(lesson, req, sink, progress, cancel))
}

/// Simulated seconds per video second of a step flown at `speed`.
fn video_speed(speed: Speed) -> f64 {
    match speed {
        Speed::Factor(f) => f,
        Speed::Max => MAX_SPEED_IN_VIDEO,
    }
}

/// How many frames step `seconds` at `speed` take.
fn frames_of(seconds: f64, speed: Speed, fps: f64) -> usize {
    (seconds / video_speed(speed) * fps).round().max(1.0) as usize
}

/// [`record_lesson`]'s frames, handed to `sink` in order.
pub fn lesson_frames(
    lesson: &Lesson,
    req: &RecordRequest,
    sink: &mut dyn FnMut(RgbaImage) -> Result<(), RecordError>,
    progress: &mut dyn FnMut(usize, usize),
    cancel: &AtomicBool,
) -> Result<RecordStats, RecordError> {
    let start = Instant::now();
    let (w, h) = req.size;
    if w == 0 || h == 0 || w > 8192 || h > 8192 {
        return Err(RecordError::Usage(format!("--size {w}x{h}: each side must be 1 to 8192 px")));
    }
    if !(req.fps.is_finite() && req.fps > 0.0 && req.fps <= 240.0) {
        return Err(RecordError::Usage(format!("--fps {}: must be in (0, 240] frames per second", req.fps)));
    }
    // The frames of every step, for the progress bar.
    let mut speed = Speed::Factor(1.0);
    let total: usize = lesson
        .steps
        .iter()
        .map(|s| {
            speed = s.setup.speed.unwrap_or(speed);
            frames_of(s.seconds, speed, req.fps)
        })
        .sum();
    let mut composer = Composer::new(w, h, req.layout, req.camera, req.fps)?.with_look(req.plot, req.ui_scale);
    let mut stats = RecordStats { adapter: composer.adapter_name(), ..RecordStats::default() };
    let mut scenario = lesson.scenario.clone();
    let mut controller = scenario.controller;
    let mut edits: Vec<LoggedEdit> = Vec::new();
    let mut ghosts: Vec<GhostSpec> = Vec::new();
    let mut gains = scenario.gains;
    let (mut t, mut speed) = (0.0, Speed::Factor(1.0));
    for (k, step) in lesson.steps.iter().enumerate() {
        let setup = &step.setup;
        if let Some(s) = &step.load {
            scenario = (**s).clone();
            (controller, gains, t) = (scenario.controller, scenario.gains, 0.0);
            edits.clear();
        }
        if let Some(ts) = setup.seek_s {
            // Back (or on) to ts: the edits before it stay, at their steps.
            edits.retain(|e| e.t_s < ts);
            let last = edits.iter().rev().find_map(|e| match &e.edit {
                Edit::Gains(g) => Some(g.gains()),
                _ => None,
            });
            gains = last.unwrap_or(scenario.gains);
            t = ts;
        }
        let gains_now = &mut gains;
        let step_k = (t / scenario.h_s).round() as u64;
        let mut log = |edit: Edit| edits.push(LoggedEdit { step: step_k, t_s: step_k as f64 * scenario.h_s, edit });
        if let Some(c) = setup.controller {
            log(Edit::Controller(c));
        }
        if setup.epsilon.is_some() || setup.zeta.is_some() {
            for c in crate::sim::channels::Channel::ALL {
                let b = gains_now.barrier.get_mut(c);
                b.epsilon = setup.epsilon.unwrap_or(b.epsilon);
                b.zeta_ratio = setup.zeta.unwrap_or(b.zeta_ratio);
            }
            log(Edit::Gains((*gains_now).into()));
        }
        if let Some((rotor, l)) = step.fault_now {
            log(Edit::ClearFaults);
            let shape = FaultShape::Step { effectiveness: l };
            log(Edit::InjectFault(Fault {
                actuator: rotor,
                start_s: step_k as f64 * scenario.h_s,
                end_s: None,
                shape,
            }));
        }
        if let Some(g) = &step.ghosts {
            ghosts = g.iter().map(|k| GhostSpec::of(*k)).collect();
        }
        speed = setup.speed.unwrap_or(speed);
        // The session so far, flown again to the step's start (no frames).
        let t_sim = Instant::now();
        let mut flight = Flight::new(&scenario, controller, &edits, None, &ghosts)?;
        flight.advance_to(t - 1e-9);
        stats.simulation_s += t_sim.elapsed().as_secs_f64();
        composer.new_flight();
        let caption = LessonView {
            title: lesson.title.clone(),
            step: k,
            steps: lesson.steps.len(),
            caption: step.caption.clone(),
            auto: true,
            buttons: false,
        };
        composer.set_step(Some(caption), setup.tab, setup.camera);
        let (n, v) = (frames_of(step.seconds, speed, req.fps), video_speed(speed));
        for i in 0..n {
            if cancel.load(Ordering::Relaxed) {
                return Err(RecordError::Interrupted);
            }
            let t_sim = Instant::now();
            flight.advance_to(t + i as f64 * v / req.fps);
            stats.simulation_s += t_sim.elapsed().as_secs_f64();
            let image = composer.compose(&mut flight, v)?;
            let t_queue = Instant::now();
            sink(image)?;
            stats.queue_wait_s += t_queue.elapsed().as_secs_f64();
            stats.frames += 1;
            progress(stats.frames, total);
        }
        t += step.seconds;
    }
    stats.compose = composer.times;
    stats.wall_s = start.elapsed().as_secs_f64();
    Ok(stats)
}
