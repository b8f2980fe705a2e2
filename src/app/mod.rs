//! The window: our own winit 0.30 event loop with egui-winit and egui-wgpu (no eframe), the
//! simulation thread behind it, frame pacing (Xvfb has no vsync), and the test hooks
//! `--frames`, `--screenshot` and `--script`.

mod background;
mod input;
mod job;
mod jobs;
mod lesson_run;
pub mod load;
pub mod remembered;
mod reset;
pub mod robustness;
mod script;
mod script_run;
mod session;
mod summary;
mod surface;
pub mod sweep_job;
mod tune;
pub mod tune_job;
mod ui_pass;
pub mod window;

pub use script::{Script, ScriptError, parse_script};

use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::WindowId;

use crate::sim::scenario::Scenario;

use session::Session;

/// How the window runs.
#[derive(Clone, Debug)]
pub struct AppOptions {
    /// The scenario flown.
    pub scenario: Scenario,
    /// Stop after this many frames (a test hook).
    pub frames: Option<u64>,
    /// Write the last frame to this PNG before exiting.
    pub screenshot: Option<PathBuf>,
    /// Timed commands applied at their simulation times.
    pub script: Option<Script>,
    /// Frame-rate cap (frames per second).
    pub max_fps: f64,
    /// Initial window size (logical px); `None`: the size the window had when it last closed
    /// (see [`remembered`]), else [`DEFAULT_SIZE`].
    pub size: Option<(u32, u32)>,
    /// The file the scenario was read from (`None`: the built-in one), remembered for the next
    /// run.
    pub scenario_path: Option<PathBuf>,
    /// The finished sweep the robustness view shows from the start (`--sweep DIR`).
    pub sweep: Option<crate::ui::robustness::model::SweepMap>,
    /// The UI scale it starts with (`--ui-scale`, in [`crate::ui::state::UI_SCALE_RANGE`]);
    /// `None`: the scale remembered from the last run (see [`remembered`]), else 1.
    pub ui_scale: Option<f32>,
    /// Start in presentation mode (`--present`).
    pub present: bool,
    /// Open paused at t = 0 (`--paused`, issue 17 item 2).
    pub paused: bool,
    /// A lesson to step through (`quadlab lesson NAME`), and whether it moves on by itself
    /// (`--auto`).
    pub lesson: Option<(crate::lesson::Lesson, bool)>,
}

/// The window's size (logical px) when neither `--size` nor the last run says otherwise.
pub const DEFAULT_SIZE: (u32, u32) = (1280, 720);

/// Why the window could not run or ended badly.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// No display, or winit refused.
    #[error("cannot open a window: {0} (is there a display? under CI use `xvfb-run`)")]
    Window(String),
    /// The GPU failed, or refused the window's size (`GpuError::Size`: a usage error).
    #[error("{0}")]
    Gpu(#[from] crate::render::GpuError),
    /// The scenario cannot be flown.
    #[error("{0}")]
    Scenario(#[from] crate::sim::scenario::Violation),
    /// A screenshot could not be written.
    #[error("{0}")]
    Png(#[from] crate::headless::png_file::PngError),
    /// SIGINT (Ctrl-C in the terminal), SIGTERM or SIGHUP: the window closed as if its close
    /// button had been pressed (a background video cancelled, its ffmpeg stopped and its
    /// temporary file removed, a recorded log left whole).
    #[error("interrupted: the window closed")]
    Interrupted,
}

struct App {
    options: AppOptions,
    session: Option<Session>,
    error: Option<AppError>,
    next_frame: Instant,
    /// Set by the signal handlers ([`crate::signals`]); the event loop closes the window when it
    /// sees it. `None`: they could not be installed, and a signal ends the process as usual.
    interrupted: Option<&'static std::sync::atomic::AtomicBool>,
    /// What the last run remembered; the next run gets what this one leaves.
    remembered: remembered::WindowState,
}

/// Open the window and run until it is closed (or `--frames` have been drawn).
pub fn run(options: AppOptions) -> Result<(), AppError> {
    let event_loop = EventLoop::new().map_err(|e| AppError::Window(e.to_string()))?;
    // Without handlers a signal kills the process on the spot, leaving a background video's
    // temporary file (and its ffmpeg) behind. Installed once per process: a second window in
    // the same process shares them.
    let interrupted = crate::signals::install().ok().map(crate::signals::Signals::flag);
    let remembered = remembered::WindowState::load();
    let mut app = App { options, session: None, error: None, next_frame: Instant::now(), interrupted, remembered };
    event_loop.run_app(&mut app).map_err(|e| AppError::Window(e.to_string()))?;
    if let Some(s) = &app.session {
        s.remember(&app.remembered).save();
    }
    // The session (and with it any background job) is dropped here, before the process ends.
    drop(app.session.take());
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

impl App {
    fn fail(&mut self, event_loop: &ActiveEventLoop, e: AppError) {
        self.error = Some(e);
        event_loop.exit();
    }

    /// The window's size (logical px): `--size` if given and allowed (else the run fails), or
    /// the remembered size if allowed (else, with a warning, [`DEFAULT_SIZE`]). See `window`.
    fn checked_size(
        &mut self,
        event_loop: &ActiveEventLoop,
        instance: &wgpu::Instance,
        backends: wgpu::Backends,
    ) -> Option<(u32, u32)> {
        let check = |size| window::check_before_creating(instance, backends, window::physical_size(event_loop, size));
        match (self.options.size, self.remembered.size) {
            (Some(size), _) => match check(size) {
                Ok(()) => Some(size),
                Err(e) => {
                    self.fail(event_loop, e.into());
                    None
                }
            },
            (None, Some(size)) if size != DEFAULT_SIZE => match check(size) {
                Ok(()) => Some(size),
                Err(e) => {
                    log::warn!("the remembered window size is ignored: {e}");
                    Some(DEFAULT_SIZE)
                }
            },
            _ => Some(DEFAULT_SIZE),
        }
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.session.is_some() {
            return;
        }
        // The display handle lets GL (EGL) present on the window's display (WGPU_BACKEND=gl).
        let display = Box::new(event_loop.owned_display_handle());
        let desc = wgpu::InstanceDescriptor::new_with_display_handle_from_env(display);
        let backends = desc.backends;
        let instance = wgpu::Instance::new(desc);
        let Some(size) = self.checked_size(event_loop, &instance, backends) else { return };
        let attrs = window::attributes(format!("quadlab - {}", self.options.scenario.name), size);
        let window = match event_loop.create_window(attrs) {
            Ok(w) => Arc::new(w),
            Err(e) => return self.fail(event_loop, AppError::Window(e.to_string())),
        };
        match Session::new(window, instance, backends, &self.options, &self.remembered) {
            Ok(mut s) => {
                if let Some((lesson, auto)) = self.options.lesson.clone() {
                    s.lesson_start(lesson, auto);
                }
                self.session = Some(s);
            }
            Err(e) => self.fail(event_loop, e),
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let Some(session) = &mut self.session else { return };
        let consumed = session.on_window_event(&event);
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => session.resize(size.width, size.height),
            WindowEvent::DroppedFile(path) => session.load_dropped(&path),
            WindowEvent::RedrawRequested => match session.frame(&self.options) {
                Ok(true) => {}
                Ok(false) => event_loop.exit(),
                Err(e) => self.fail(event_loop, e),
            },
            other => {
                if !consumed {
                    session.on_input(&other, &self.options);
                }
            }
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        if self.interrupted.is_some_and(|f| f.load(std::sync::atomic::Ordering::Relaxed)) && self.error.is_none() {
            return self.fail(event_loop, AppError::Interrupted);
        }
        let Some(session) = &self.session else { return };
        let now = Instant::now();
        if now >= self.next_frame {
            session.window().request_redraw();
            let period = Duration::from_secs_f64(1.0 / self.options.max_fps.clamp(1.0, 1000.0));
            self.next_frame = (self.next_frame + period).max(now);
            // Deliver the redraw now: waiting until the next slot first (as `WaitUntil` here
            // did) made every frame that overran its slot wait out the next one too.
            event_loop.set_control_flow(ControlFlow::Poll);
        } else {
            event_loop.set_control_flow(ControlFlow::WaitUntil(self.next_frame));
        }
    }
}
