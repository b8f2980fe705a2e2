//! One open window: what the view shows of the simulation thread, and the frame that ties the
//! window's parts together: its GPU and surface ([`super::surface`]), egui, the background jobs
//! ([`super::background`]), the script runner ([`super::script_run`]) and loading files
//! ([`super::load`]), the robustness view's sweeps ([`super::robustness`]); the egui pass and
//! what it asks for are in [`super::ui_pass`].

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use winit::event::WindowEvent;
use winit::window::Window;

use crate::render::{Camera, CameraPreset, Scene, Viewport};
use crate::runtime::{Command, SimHandle, Snapshot, Speed, spawn};
use crate::sim::scenario::Scenario;
use crate::ui::UiState;
use crate::view::LiveView;

use super::background::{Background, Moment};
use super::script_run::ScriptRunner;
use super::surface::WindowGpu;
use super::{AppError, AppOptions};

/// Everything one window holds.
pub struct Session {
    pub(super) window: Arc<Window>,
    gpu: WindowGpu,
    pub(super) egui_ctx: egui::Context,
    pub(super) egui_state: egui_winit::State,
    pub(super) sim: SimHandle,
    pub(super) scenario: Scenario,
    pub(super) snapshot: Snapshot,
    /// What the view keeps of the run: every vehicle's plots and 3D view.
    pub(super) view: LiveView,
    pub(super) ui: UiState,
    pub(super) frames: u64,
    pub(super) fps: (Instant, u64, f64),
    pub(super) drag: Option<(winit::event::MouseButton, (f64, f64))>,
    pub(super) cursor: (f64, f64),
    pub(super) pending_screenshot: Option<PathBuf>,
    /// The run whose samples the view shows (see `Snapshot::run`).
    pub(super) run: u64,
    /// A scenario sent with `Command::Load`, flown from the next run on.
    pending_scenario: Option<Scenario>,
    applied_preset: Option<CameraPreset>,
    pub(super) script: ScriptRunner,
    /// The lesson under way, if one is (issue 17).
    pub(super) lesson: Option<super::lesson_run::LessonRun>,
    /// A reset or load was sent and its run has not been seen yet: the log, the snapshot and
    /// the scenario do not belong together until it is.
    restart_pending: bool,
    /// The edits a jump (seek) replays, for the panels and plots to follow at its new run.
    refollow: Vec<crate::runtime::command::LoggedEdit>,
    jobs: Background,
    started: Instant,
    /// The file of the scenario flying (`None`: the built-in one), remembered for the next run.
    pub(super) scenario_path: Option<PathBuf>,
    /// A sweep flown from the robustness view, if one runs.
    pub(super) sweep_job: super::sweep_job::SweepJob,
    /// A tune flown from the tune panel, if one runs.
    pub(super) tune_job: super::tune_job::TuneJob,
    /// The UI scale last applied to egui (its zoom factor).
    pub(super) applied_scale: f32,
}

fn snapshot_now(sim: &SimHandle) -> Snapshot {
    // The thread publishes once before its first step; wait for that (milliseconds).
    let start = Instant::now();
    loop {
        if let Some(s) = sim.latest() {
            return s;
        }
        if start.elapsed().as_secs() > 5 {
            unreachable!("the simulation thread publishes at start");
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
}

/// The session as a log: the scenario flown, the controller it started with, every edit, and
/// where it stands (the end of the run once it has ended: a replay stops there itself).
fn session_file(scenario: &Scenario, sim: &SimHandle, snapshot: &Snapshot) -> crate::sim::scenario::SessionFile {
    // The window starts every run (at start, reset and load) with the scenario's controller.
    crate::runtime::session_file(scenario, scenario.controller, sim.log(), snapshot)
}

/// Where the session stands, for the background jobs.
fn moment<'a>(scenario: &'a Scenario, snapshot: &Snapshot, restart_pending: bool) -> Moment<'a> {
    Moment { scenario_name: &scenario.name, log_len: snapshot.log_len, step: snapshot.report.steps, restart_pending }
}

impl Session {
    /// The session of `window`, drawn through `instance`, starting with what the last run left
    /// in `remembered`.
    pub fn new(
        window: Arc<Window>,
        instance: wgpu::Instance,
        backends: wgpu::Backends,
        options: &AppOptions,
        remembered: &super::remembered::WindowState,
    ) -> Result<Session, AppError> {
        let gpu = WindowGpu::new(Arc::clone(&window), instance, backends)?;
        let egui_ctx = crate::frame::egui_context(gpu.policy());
        let max_side = gpu.max_texture_side();
        let egui_state = egui_winit::State::new(
            egui_ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(max_side),
        );
        let scenario = options.scenario.clone();
        let sim = spawn(&scenario, scenario.controller, Speed::Factor(1.0), options.paused)?;
        let snapshot = snapshot_now(&sim);
        let view = LiveView::new(&scenario, scenario.controller);
        gpu.check()?;
        let mut ui = UiState::for_scenario(&scenario);
        remembered.apply(&mut ui);
        let (lo, hi) = crate::ui::state::UI_SCALE_RANGE;
        let scale = options.ui_scale.or(remembered.ui_scale.filter(|s| s.is_finite())).unwrap_or(1.0).clamp(lo, hi);
        ui.ui_scale = scale;
        ui.present = options.present;
        egui_ctx.set_zoom_factor(scale);
        if let Some(map) = options.sweep.clone() {
            ui.sections.insert("robustness".into(), true);
            ui.robust.show(map);
        }
        Ok(Session {
            window,
            gpu,
            egui_ctx,
            egui_state,
            sim,
            ui,
            scenario,
            snapshot,
            view,
            frames: 0,
            fps: (Instant::now(), 0, 0.0),
            drag: None,
            cursor: (0.0, 0.0),
            pending_screenshot: options.screenshot.clone().filter(|_| options.frames.is_none()),
            run: 0,
            pending_scenario: None,
            applied_preset: None,
            script: ScriptRunner::default(),
            lesson: None,
            restart_pending: false,
            refollow: Vec::new(),
            jobs: Background::default(),
            started: Instant::now(),
            scenario_path: options.scenario_path.clone(),
            sweep_job: Default::default(),
            tune_job: Default::default(),
            applied_scale: scale,
        })
    }

    /// What to remember of this window for the next run (see `remembered`).
    pub(super) fn remember(&self, old: &super::remembered::WindowState) -> super::remembered::WindowState {
        let size = self.window.inner_size().to_logical::<u32>(self.window.scale_factor());
        old.capture((size.width, size.height), &self.ui, self.scenario_path.as_deref())
    }

    /// The window.
    pub fn window(&self) -> &Window {
        &self.window
    }

    /// Hand the event to egui; `true` if egui used it.
    pub fn on_window_event(&mut self, event: &WindowEvent) -> bool {
        self.egui_state.on_window_event(&self.window, event).consumed
    }

    /// The window was resized to `width × height` px.
    pub fn resize(&mut self, width: u32, height: u32) {
        self.gpu.resize(width, height);
    }

    /// Queue `c` (a refusal is said in the status line).
    pub(super) fn send(&mut self, c: Command) {
        self.try_send(c);
    }

    /// Queue `c`; `false` (and a word in the status line) if the queue refused it.
    pub(super) fn try_send(&mut self, c: Command) -> bool {
        let sent = self.sim.send(c);
        if !sent {
            self.ui.status = Some("command queue full: command dropped".into());
        }
        sent
    }

    fn drain_telemetry(&mut self) {
        // The ghosts the batches may carry: a ghost added since the last frame needs its trace
        // before its samples arrive.
        if let Some(s) = self.sim.latest().filter(|s| s.run == self.run) {
            self.view.sync_ghosts(&self.scenario, &s.ghosts);
        }
        while let Ok(batch) = self.sim.telemetry.try_recv() {
            // Samples of a run before a reset or load may still be queued: skip them.
            if batch.run < self.run {
                continue;
            }
            if batch.run > self.run {
                self.restart_view(batch.run);
            }
            for s in &batch.samples {
                self.view.observe(s);
            }
            for g in &batch.ghosts {
                if !self.view.ghosts().knows(g.id) {
                    // Added after the snapshot read above: its batch came first.
                    if let Some(snap) = self.sim.latest().filter(|s| s.run == batch.run) {
                        self.view.sync_ghosts(&self.scenario, &snap.ghosts);
                    }
                }
                for s in &g.samples {
                    self.view.observe_ghost(g.id, s);
                }
            }
        }
        if let Some(s) = self.sim.latest() {
            if s.run > self.run {
                self.restart_view(s.run);
            }
            self.view.sync_ghosts(&self.scenario, &s.ghosts);
            self.snapshot = s;
        }
    }

    /// A new run began (reset or load): the drafts follow its scenario, the view starts empty.
    fn restart_view(&mut self, run: u64) {
        self.run = run;
        self.restart_pending = false;
        if let Some(s) = self.pending_scenario.take() {
            self.window.set_title(&format!("quadlab - {}", s.name));
            self.scenario = s;
            self.applied_preset = None;
        }
        self.ui.restart(&self.scenario);
        self.view.restart(&self.scenario, self.snapshot.report.controller);
        // After a jump: the edits the run replays, each marked at its own time.
        for e in std::mem::take(&mut self.refollow) {
            self.ui.follow(&e.edit, &self.scenario);
            self.view.follow_at(&e.edit, e.t_s);
        }
    }

    /// Send `c`, keeping what the view needs to know of it: a loaded scenario, a live change
    /// of the flight's mode, site or reference.
    pub(super) fn dispatch(&mut self, c: Command) {
        if c == Command::Reset {
            self.drop_ghosts_at_reset();
        }
        if let Command::Seek(k) = c {
            // The new run replays these: the panels and plots follow them as it begins.
            self.refollow = self.sim.log().into_iter().filter(|e| e.step < k).collect();
        }
        if matches!(c, Command::Reset | Command::Load(_)) {
            // A recorded log keeps the run it recorded: write its last state, then stop.
            let now = moment(&self.scenario, &self.snapshot, self.restart_pending);
            let session = || session_file(&self.scenario, &self.sim, &self.snapshot);
            if let Some(msg) = self.jobs.stop_log_at_reset(&now, &session) {
                self.ui.session.message = Some(msg);
            }
        }
        // Nothing of the view changes for a command the queue refused.
        if !self.try_send(c.clone()) {
            return;
        }
        match &c {
            Command::Reset | Command::Seek(_) => self.restart_pending = true,
            Command::Load(s) => {
                self.pending_scenario = Some((**s).clone());
                self.restart_pending = true;
            }
            Command::Edit(e) => {
                // The panels set their drafts themselves; a script's edits must set them too.
                self.ui.follow(e, &self.scenario);
                self.view.follow(e);
            }
            _ => {}
        }
    }

    /// Carry out what the session panel (or a key) asked for, keep a recorded log up to date,
    /// and follow the video job.
    fn session_work(&mut self) {
        let now = moment(&self.scenario, &self.snapshot, self.restart_pending);
        let session = || session_file(&self.scenario, &self.sim, &self.snapshot);
        self.jobs.work(&mut self.ui, &now, &session);
    }

    fn update_camera(&mut self, viewport: Viewport) {
        let aspect = viewport.width as f32 / viewport.height as f32;
        let (vehicle, heading) = self.view.primary().tracker.pose();
        let (lo, hi) = self.view.primary().tracker.framing();
        let preset = self.ui.camera_preset;
        if self.applied_preset != Some(preset) {
            self.ui.camera = Camera::preset(preset, vehicle, heading, lo, hi, aspect);
            self.applied_preset = Some(preset);
        } else if preset == CameraPreset::Chase && self.ui.camera.follow && self.drag.is_none() {
            // Stay behind the vehicle as it turns, at the distance the user chose.
            let d = self.ui.camera.distance_m;
            self.ui.camera = Camera { distance_m: d, ..Camera::preset(preset, vehicle, heading, lo, hi, aspect) };
        }
        self.ui.camera.follow(vehicle);
    }

    /// Draw one frame; `Ok(false)` when the window should close (`--frames` reached).
    pub fn frame(&mut self, options: &AppOptions) -> Result<bool, AppError> {
        self.drain_telemetry();
        self.run_script(options);
        self.lesson_frame();
        let (mut ui, requested) = self.egui_pass();
        let scene_rect = requested.scene_rect;
        self.carry_out(requested);
        self.follow_sweep();
        self.follow_tune();
        self.session_work();
        let viewport = match scene_rect {
            Some(r) => crate::frame::viewport_in(self.gpu.target(), r, ui.pixels_per_point),
            None => self.gpu.viewport(ui.pixels_per_point),
        };
        let scene = self.scene(viewport);
        let camera = self.ui.camera;
        if !self.gpu.present(viewport, &scene, &camera, &mut ui) {
            return Ok(true);
        }
        self.frames += 1;
        // (With --frames, an --auto lesson also ends the window once its last step has run.)
        let last = options.frames.is_some_and(|n| self.frames >= n || self.lesson_over());
        // An F12 or script shot asked for now, then at the end of --frames the window's own.
        let paths = [self.pending_screenshot.take(), options.screenshot.clone().filter(|_| last)];
        // What the frame shows, said with each shot: a test reads the time from it.
        let shows = format!("t = {:.4} s, plot tab {}", self.snapshot.time_s, self.ui.plot_tab.name());
        let shots = self.gpu.screenshots(paths, &shows, viewport, &scene, &camera, &ui, &mut self.ui.status);
        self.gpu.end_frame(&mut ui);
        shots?;
        self.gpu.check()?;
        self.count_fps();
        if last {
            self.finish();
        }
        Ok(!last)
    }

    /// The 3D scene of this frame in `viewport`, the camera following the vehicle.
    fn scene(&mut self, viewport: Viewport) -> Scene {
        // The 3D pass clears the whole frame to the panels' colour (egui leaves them unfilled).
        self.gpu.clear_to_panels(&self.egui_ctx);
        self.view.set_primary(self.snapshot.report.controller);
        self.update_camera(viewport);
        let mut scene = self.view.primary().tracker.scene().unwrap_or_default();
        scene.text_scale =
            crate::frame::text_scale(self.ui.ui_scale, self.ui.present, self.gpu.target().1, viewport.height);
        let spacing = if self.ui.spread_ghosts { crate::ghost_view::ghost_spacing_m(&self.scenario) } else { 0.0 };
        let across = self.ui.camera.right_m();
        let primary = self.snapshot.report.controller.name().to_uppercase();
        crate::ghost_view::decorate(self.view.ghosts(), &mut scene, &primary, spacing, across);
        scene
    }

    /// The frame rate shown in the panel, measured over half a second or more.
    fn count_fps(&mut self) {
        let (t0, n0, _) = self.fps;
        let dt = t0.elapsed().as_secs_f64();
        if dt >= 0.5 {
            self.fps = (Instant::now(), self.frames, (self.frames - n0) as f64 / dt);
        }
    }

    /// The end of `--frames`: the background jobs finish (a video being rendered, the last
    /// state of a recorded log), and the run is summed up on standard error.
    fn finish(&mut self) {
        let now = moment(&self.scenario, &self.snapshot, self.restart_pending);
        let session = || session_file(&self.scenario, &self.sim, &self.snapshot);
        self.jobs.finish(&now, &session);
        let wall = self.started.elapsed().as_secs_f64();
        let adapter = self.gpu.adapter_name();
        for line in
            super::summary::lines(self.frames, wall, &adapter, &self.scenario, &self.snapshot, self.ui.flight.mode)
        {
            eprintln!("{line}");
        }
    }
}
