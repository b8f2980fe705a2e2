//! One open window: surface, GPU, egui, the simulation thread and what the UI keeps.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use winit::event::WindowEvent;
use winit::window::Window;

use crate::frame::{EguiFrame, FrameRenderer};
use crate::headless::png_file::write_png;
use crate::render::gpu::pick_adapter;
use crate::render::target::{OFFSCREEN_FORMAT, offscreen_raw_format};
use crate::render::{Camera, CameraPreset, Gpu, GpuError, OffscreenTarget, Scene, Viewport};
use crate::runtime::{Command, SimHandle, Snapshot, Speed, spawn};
use crate::sim::scenario::Scenario;
use crate::sim::simulator::Edit;
use crate::ui::session_panel::SessionRequests;
use crate::ui::{AppView, UiState, app_ui};
use crate::view::LiveView;

use super::{AppError, AppOptions};

/// Everything one window holds.
pub struct Session {
    window: Arc<Window>,
    gpu: Gpu,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    scene_format: wgpu::TextureFormat,
    frame: FrameRenderer,
    shot: FrameRenderer,
    pub(super) egui_ctx: egui::Context,
    egui_state: egui_winit::State,
    pub(super) sim: SimHandle,
    pub(super) scenario: Scenario,
    pub(super) snapshot: Snapshot,
    /// What the view keeps of the run: every vehicle's plots and 3D view.
    view: LiveView,
    pub(super) ui: UiState,
    frames: u64,
    fps: (Instant, u64, f64),
    pub(super) drag: Option<(winit::event::MouseButton, (f64, f64))>,
    pub(super) cursor: (f64, f64),
    pub(super) pending_screenshot: Option<PathBuf>,
    /// The run whose samples the view shows (see `Snapshot::run`).
    run: u64,
    /// A scenario sent with `Command::Load`, flown from the next run on.
    pending_scenario: Option<Scenario>,
    applied_preset: Option<CameraPreset>,
    script_next: usize,
    script_wait_run: Option<u64>,
    /// A reset or load was sent and its run has not been seen yet: the log, the snapshot and
    /// the scenario do not belong together until it is.
    restart_pending: bool,
    log_recorder: Option<super::jobs::LogRecorder>,
    video: Option<super::jobs::VideoJob>,
    started: Instant,
    /// The file of the scenario flying (`None`: the built-in one), remembered for the next run.
    scenario_path: Option<PathBuf>,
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
        let surface = instance
            .create_surface(Arc::clone(&window))
            .map_err(|e| AppError::Window(format!("no GPU surface for the window: {e}")))?;
        let adapter = pick_adapter(&instance, backends, Some(&surface))?;
        let gpu = Gpu::with_adapter(instance, adapter)?;
        let caps = surface.get_capabilities(&gpu.adapter);
        // A plain 8-bit format with an sRGB view for the 3D pass (egui then skips its sRGB
        // conversions, see `frame.rs`); else (or without view formats: GL) whatever sRGB format
        // the surface offers.
        let plain = caps
            .formats
            .iter()
            .copied()
            .filter(|_| gpu.has_view_formats())
            .find(|f| !f.is_srgb() && f.add_srgb_suffix() != *f);
        let (format, scene_format) = match plain {
            Some(f) => (f, f.add_srgb_suffix()),
            None => {
                let f = caps
                    .formats
                    .iter()
                    .copied()
                    .find(wgpu::TextureFormat::is_srgb)
                    .or(caps.formats.first().copied())
                    .ok_or_else(|| {
                        AppError::Gpu(GpuError::Device {
                            adapter: gpu.adapter_name(),
                            reason: "the surface offers no format".into(),
                        })
                    })?;
                (f, f)
            }
        };
        let size = window.inner_size();
        // The window was checked against the adapter chosen without a surface; this one draws it.
        gpu.check_size(size.width.max(1), size.height.max(1))?;
        let config = wgpu::SurfaceConfiguration {
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            format,
            color_space: wgpu::SurfaceColorSpace::Auto,
            width: size.width.max(1),
            height: size.height.max(1),
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: caps.alpha_modes.first().copied().unwrap_or(wgpu::CompositeAlphaMode::Auto),
            view_formats: if scene_format == format { vec![] } else { vec![scene_format] },
        };
        surface.configure(&gpu.device, &config);
        // MSAA costs a CPU driver three times the frame time (see the render benchmark): off there.
        let samples = if gpu.info.device_type == wgpu::DeviceType::Cpu { 1 } else { gpu.msaa_samples(scene_format, 4) };
        let frame = FrameRenderer::new(&gpu.device, scene_format, format, samples);
        let shot = FrameRenderer::new(&gpu.device, OFFSCREEN_FORMAT, offscreen_raw_format(&gpu), 1);
        let egui_ctx = egui::Context::default();
        if gpu.info.device_type == wgpu::DeviceType::Cpu {
            // Like MSAA above: egui's feathering (its anti-aliasing of shapes and lines) is about
            // a fifth of the frame on a CPU rasteriser. Text keeps its anti-aliasing.
            egui_ctx.tessellation_options_mut(|o| o.feathering = false);
        }
        let max_side = gpu.device.limits().max_texture_dimension_2d as usize;
        let egui_state = egui_winit::State::new(
            egui_ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(max_side),
        );
        let scenario = options.scenario.clone();
        let sim = spawn(&scenario, scenario.controller, Speed::Factor(1.0), false)?;
        let snapshot = snapshot_now(&sim);
        let view = LiveView::new(&scenario, scenario.controller);
        gpu.check()?;
        let mut ui = UiState::for_scenario(&scenario);
        remembered.apply(&mut ui);
        Ok(Session {
            window,
            gpu,
            surface,
            config,
            scene_format,
            frame,
            shot,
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
            script_next: 0,
            script_wait_run: None,
            restart_pending: false,
            log_recorder: None,
            video: None,
            started: Instant::now(),
            scenario_path: options.scenario_path.clone(),
        })
    }

    /// What to remember of this window for the next run (see `remembered`).
    pub(super) fn remember(&self, old: &super::remembered::WindowState) -> super::remembered::WindowState {
        let size = self.window.inner_size().to_logical::<u32>(self.window.scale_factor());
        old.capture((size.width, size.height), &self.ui, self.scenario_path.as_deref())
    }

    fn run_script(&mut self, options: &AppOptions) {
        let Some(script) = &options.script else { return };
        // After a scripted reset or load, wait for the new run: its clock starts at 0.
        if self.script_wait_run.is_some_and(|r| self.run < r) {
            return;
        }
        let t = self.snapshot.time_s;
        while let Some((at, action)) = script.steps.get(self.script_next).cloned() {
            if at > t + 1e-12 {
                break;
            }
            self.script_next += 1;
            match action {
                super::script::Action::Sim(c) => {
                    if matches!(c, Command::Reset | Command::Load(_)) {
                        self.script_wait_run = Some(self.run + 1);
                        self.dispatch(c);
                        return;
                    }
                    self.dispatch(c);
                }
                super::script::Action::SetEpsilon(e) => {
                    let mut g = self.ui.gains;
                    for c in crate::sim::channels::Channel::ALL {
                        g.barrier.get_mut(c).epsilon = e;
                    }
                    match crate::ui::gains::check_gains(&self.scenario, &g) {
                        Ok(()) => {
                            self.ui.gains = g;
                            self.send(Command::Edit(Edit::Gains(g.into())));
                        }
                        Err(e) => self.ui.status = Some(format!("script: epsilon refused: {e}")),
                    }
                }
                super::script::Action::Camera(p) => self.ui.camera_preset = p,
                super::script::Action::Screenshot(path) => self.pending_screenshot = Some(path),
                super::script::Action::Plot(tab) => self.ui.plot_tab = tab,
                super::script::Action::SaveLog(path) => {
                    self.ui.requests.save_log = true;
                    self.ui.requests.log_path = path;
                }
                super::script::Action::RecordLog(path) => {
                    self.ui.requests.toggle_log_recording = true;
                    self.ui.requests.log_path = path;
                }
                super::script::Action::RenderVideo(path) => {
                    self.ui.requests.render_video = true;
                    self.ui.requests.video_path = path;
                }
                super::script::Action::AddGhost(k) => {
                    self.dispatch(Command::AddGhost(Box::new(crate::sim::ghost::GhostSpec::of(k))));
                }
                super::script::Action::RemoveGhost(k) => {
                    if let Some(g) = self.snapshot.ghosts.iter().find(|g| g.spec.controller == k) {
                        self.dispatch(Command::RemoveGhost(g.id));
                    }
                }
            }
        }
    }

    pub fn window(&self) -> &Window {
        &self.window
    }

    /// Hand the event to egui; `true` if egui used it.
    pub fn on_window_event(&mut self, event: &WindowEvent) -> bool {
        self.egui_state.on_window_event(&self.window, event).consumed
    }

    pub fn resize(&mut self, width: u32, height: u32) {
        // A minimised window reports 0 x 0: keep the old configuration and draw nothing.
        if width > 0 && height > 0 {
            self.config.width = width;
            self.config.height = height;
            self.surface.configure(&self.gpu.device, &self.config);
        }
    }

    pub(super) fn send(&mut self, c: Command) {
        self.try_send(c);
    }

    /// Queue `c`; `false` (and a word in the status line) if the queue refused it.
    fn try_send(&mut self, c: Command) -> bool {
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
    }

    /// Send `c`, keeping what the view needs to know of it: a loaded scenario, a live change
    /// of the flight's mode, site or reference.
    pub(super) fn dispatch(&mut self, c: Command) {
        if matches!(c, Command::Reset | Command::Load(_)) {
            // A recorded log keeps the run it recorded: write its last state, then stop.
            if let Some(mut r) = self.log_recorder.take() {
                let (len, step) = (self.snapshot.log_len, self.snapshot.report.steps);
                let msg = match r.update(len, step, true, || self.session_file()) {
                    Ok(()) => {
                        format!("log recording stopped at the reset: {} holds the run before it", r.path.display())
                    }
                    Err(e) => format!("log recording stopped: {e}"),
                };
                self.ui.session.message = Some(msg);
            }
        }
        // Nothing of the view changes for a command the queue refused.
        if !self.try_send(c.clone()) {
            return;
        }
        match &c {
            Command::Reset => self.restart_pending = true,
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

    /// The session as a log: the scenario flown, the controller it started with, every edit,
    /// and where it stands (the end of the run once it has ended: a replay stops there itself).
    pub(super) fn session_file(&self) -> crate::sim::scenario::SessionFile {
        // The window starts every run (at start, reset and load) with the scenario's controller.
        crate::runtime::session_file(&self.scenario, self.scenario.controller, self.sim.log(), &self.snapshot)
    }

    /// Carry out what the session panel (or a key) asked for, keep a recorded log up to date,
    /// and follow the video job.
    fn session_work(&mut self) {
        use super::jobs::{LogRecorder, VideoJob, default_name, save_log};
        let mut req = std::mem::take(&mut self.ui.requests);
        if self.restart_pending && (req.save_log || req.render_video) {
            // The log is of the new run, the snapshot perhaps of the old: ask again next frame.
            self.ui.requests = SessionRequests {
                save_log: std::mem::take(&mut req.save_log),
                render_video: std::mem::take(&mut req.render_video),
                log_path: req.log_path.clone(),
                video_path: req.video_path.clone(),
                ..SessionRequests::default()
            };
        }
        let named = |path: &Option<PathBuf>, what: &str, ext: &str| {
            path.clone().unwrap_or_else(|| default_name(what, &self.scenario.name, ext))
        };
        if req.save_log {
            let path = named(&req.log_path, "session", "toml");
            let msg = match save_log(&path, &self.session_file()) {
                Ok(()) => format!("session log: {}", path.display()),
                Err(e) => format!("session log not saved: {e}"),
            };
            eprintln!("{msg}");
            self.ui.session.message = Some(msg);
        }
        if req.toggle_log_recording {
            self.log_recorder = match self.log_recorder.take() {
                Some(r) => {
                    self.ui.session.message = Some(format!("stopped recording the log: {}", r.path.display()));
                    None
                }
                None => Some(LogRecorder::new(named(&req.log_path, "session", "toml"))),
            };
        }
        if let Some(mut r) = self.log_recorder.take().filter(|_| !self.restart_pending) {
            let (len, step) = (self.snapshot.log_len, self.snapshot.report.steps);
            match r.update(len, step, false, || self.session_file()) {
                Ok(()) => self.log_recorder = Some(r),
                Err(e) => self.ui.session.message = Some(format!("log recording stopped: {e}")),
            }
        }
        self.ui.session.recording_log_to = self.log_recorder.as_ref().map(|r| r.path.display().to_string());
        if req.cancel_video
            && let Some(v) = &self.video
        {
            v.cancel();
        }
        if req.render_video && self.video.is_none() {
            let session = self.session_file();
            if session.end_step == 0 {
                self.ui.session.message = Some("nothing flown yet to render".into());
            } else {
                let out = named(&req.video_path, "video", "mp4");
                // The ghosts flying now (the session holds them) fly in the video from t = 0:
                // a ghost that joined later was caught up to exactly that run (`Ghost::joining`).
                let request =
                    crate::headless::record::RecordRequest { ghosts: session.ghosts.clone(), ..Default::default() };
                match VideoJob::start(session, request, out) {
                    Ok(job) => {
                        self.ui.session.message = Some(format!("rendering {}", job.out.display()));
                        self.video = Some(job);
                    }
                    Err(e) => self.ui.session.message = Some(e),
                }
            }
        }
        if let Some(job) = &mut self.video {
            self.ui.session.video_progress = Some(job.progress());
            if let Some(r) = job.poll() {
                let msg = r.unwrap_or_else(|e| e);
                eprintln!("{msg}");
                self.ui.session.message = Some(msg);
                self.ui.session.video_progress = None;
                self.video = None;
            }
        }
    }

    /// At the end of `--frames` (a test hook, a scripted demo) a video being rendered is
    /// finished rather than dropped; closing the window instead cancels it.
    fn finish_video(&mut self) {
        let Some(mut job) = self.video.take() else { return };
        eprintln!("waiting for the video {} to finish", job.out.display());
        loop {
            if let Some(r) = job.poll() {
                eprintln!("{}", r.unwrap_or_else(|e| e));
                return;
            }
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
    }

    /// A file dropped on the window: fly it, or say why not.
    pub(super) fn load_dropped(&mut self, path: &std::path::Path) {
        match crate::ui::flight::load_command(path) {
            Ok(c) => {
                self.ui.load_path = path.display().to_string();
                self.scenario_path = Some(path.to_path_buf());
                self.ui.load_error = None;
                self.ui.status = Some(format!("loaded {}", path.display()));
                self.dispatch(c);
            }
            Err(e) => {
                self.ui.status = Some("load failed (see the scenario panel)".into());
                self.ui.load_error = Some(e);
            }
        }
    }

    /// The 3D view's rectangle: the window less the panels.
    fn viewport(&self, pixels_per_point: f32) -> Viewport {
        crate::frame::scene_viewport((self.config.width, self.config.height), pixels_per_point)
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
        let raw = self.egui_state.take_egui_input(&self.window);
        let mut commands = Vec::new();
        let fps = self.fps.2;
        let output = {
            // app_ui puts the panels' gains, the controller and t̄ in the primary vehicle's.
            self.view.set_primary(self.snapshot.report.controller);
            let vehicles = crate::ui::plots::plot_vehicles(&self.view);
            let run = crate::view::RunState::of(&self.snapshot);
            let view =
                AppView { run: &run, vehicles: &vehicles, scenario: &self.scenario, fps, panels_prefilled: true };
            let ui_state = &mut self.ui;
            self.egui_ctx.run_ui(raw, |ui| commands = app_ui(ui, ui_state, &view))
        };
        self.egui_state.handle_platform_output(&self.window, output.platform_output);
        let mut ui = EguiFrame {
            primitives: self.egui_ctx.tessellate(output.shapes, output.pixels_per_point),
            textures: output.textures_delta,
            pixels_per_point: output.pixels_per_point,
        };
        for c in commands {
            if matches!(c, Command::Load(_)) {
                // The panel's load field named the file.
                self.scenario_path = Some(PathBuf::from(self.ui.load_path.trim()));
            }
            self.dispatch(c);
        }
        self.session_work();
        let viewport = self.viewport(ui.pixels_per_point);
        // The 3D pass clears the whole frame to the panels' colour (egui leaves them unfilled).
        let fill = egui::Rgba::from(crate::ui::layout::panel_fill(&self.egui_ctx));
        for r in [&mut self.frame, &mut self.shot] {
            r.scene.set_clear_colour([fill.r(), fill.g(), fill.b()].map(f64::from));
        }
        self.view.set_primary(self.snapshot.report.controller);
        self.update_camera(viewport);
        let mut scene = self.view.primary().tracker.scene().unwrap_or_default();
        let spacing = if self.ui.spread_ghosts { crate::ghost_view::ghost_spacing_m(&self.scenario) } else { 0.0 };
        let across = self.ui.camera.right_m();
        let primary = self.snapshot.report.controller.name().to_uppercase();
        crate::ghost_view::decorate(self.view.ghosts(), &mut scene, &primary, spacing, across);
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                self.skip_frame(&mut ui);
                return Ok(true);
            }
            _ => {
                // Outdated or lost: configure again and draw the next frame.
                self.surface.configure(&self.gpu.device, &self.config);
                self.skip_frame(&mut ui);
                return Ok(true);
            }
        };
        let view = texture.texture.create_view(&Default::default());
        let scene_view = texture
            .texture
            .create_view(&wgpu::TextureViewDescriptor { format: Some(self.scene_format), ..Default::default() });
        let target = (self.config.width, self.config.height);
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        let camera = self.ui.camera;
        self.frame.encode(
            &self.gpu.device,
            &self.gpu.queue,
            &mut encoder,
            (&scene_view, &view),
            target,
            viewport,
            &scene,
            &camera,
            &ui,
        );
        self.gpu.queue.submit([encoder.finish()]);
        self.window.pre_present_notify();
        self.gpu.queue.present(texture);
        self.shot.sync_textures(&self.gpu.device, &self.gpu.queue, &ui);
        self.frames += 1;
        let last = options.frames.is_some_and(|n| self.frames >= n);
        // An F12 or script shot asked for now, then at the end of --frames the window's own.
        let shots = [self.pending_screenshot.take(), options.screenshot.clone().filter(|_| last)];
        let mut failed = None;
        for (i, path) in shots.into_iter().enumerate().filter_map(|(i, p)| Some((i, p?))) {
            if let Err(e) = self.screenshot(&path, target, viewport, &scene, &camera, &ui) {
                log::error!("screenshot {} not written: {e}", path.display());
                self.ui.status = Some(format!("screenshot failed: {e}"));
                // The window's own --screenshot must succeed: the run then fails.
                if i == 1 {
                    failed = Some(e);
                }
            }
        }
        self.frame.free_textures(&ui);
        self.shot.free_textures(&ui);
        ui.textures.clear();
        if let Some(e) = failed {
            return Err(e);
        }
        self.gpu.check()?;
        let (t0, n0, _) = self.fps;
        let dt = t0.elapsed().as_secs_f64();
        if dt >= 0.5 {
            self.fps = (Instant::now(), self.frames, (self.frames - n0) as f64 / dt);
        }
        if last {
            self.finish_video();
            if let Some(mut r) = self.log_recorder.take() {
                // The last state of the session goes into a recorded log.
                let (len, step) = (self.snapshot.log_len, self.snapshot.report.steps);
                if let Err(e) = r.update(len, step, true, || self.session_file()) {
                    eprintln!("session log: {e}");
                }
            }
            let wall = self.started.elapsed().as_secs_f64();
            eprintln!(
                "{} frames in {wall:.1} s ({:.1} frames/s) on {}; {} under {} in {} mode, simulated t = {:.3} s; {} telemetry batches dropped{}",
                self.frames,
                self.frames as f64 / wall.max(1e-9),
                self.gpu.adapter_name(),
                self.scenario.name,
                self.snapshot.report.controller,
                self.ui.flight.mode.name(),
                self.snapshot.sample.map_or(0.0, |s| s.t_s),
                self.snapshot.dropped_batches,
                if self.snapshot.ghosts.is_empty() {
                    String::new()
                } else {
                    let names: Vec<&str> = self.snapshot.ghosts.iter().map(|g| g.label.as_str()).collect();
                    format!("; ghosts: {}", names.join(", "))
                }
            );
            // A run that lost control says so, as `simulate` does (its indices stop at t_fail).
            let primary = (self.snapshot.report.controller.to_string(), self.snapshot.report.lost_control);
            let ghosts = self.snapshot.ghosts.iter().map(|g| (g.label.clone(), g.report.lost_control));
            for (name, l) in std::iter::once(primary).chain(ghosts) {
                if let Some(l) = l {
                    eprintln!("{name}: lost control at t = {:.4} s: {}", l.t_fail_s, l.reason);
                }
            }
        }
        Ok(!last)
    }

    /// A frame that could not be drawn still hands egui's texture changes to both renderers.
    fn skip_frame(&mut self, ui: &mut EguiFrame) {
        self.frame.sync_textures(&self.gpu.device, &self.gpu.queue, ui);
        self.shot.sync_textures(&self.gpu.device, &self.gpu.queue, ui);
        self.frame.free_textures(ui);
        self.shot.free_textures(ui);
        ui.textures.clear();
    }

    fn screenshot(
        &mut self,
        path: &std::path::Path,
        target: (u32, u32),
        viewport: Viewport,
        scene: &Scene,
        camera: &Camera,
        ui: &EguiFrame,
    ) -> Result<(), AppError> {
        let off = OffscreenTarget::new(&self.gpu, target.0, target.1)?;
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        self.shot.encode(
            &self.gpu.device,
            &self.gpu.queue,
            &mut encoder,
            (off.view(), off.raw_view()),
            target,
            viewport,
            scene,
            camera,
            ui,
        );
        off.encode_copy(&mut encoder);
        self.gpu.queue.submit([encoder.finish()]);
        let image = off.read(&self.gpu)?;
        write_png(path, &image)?;
        self.ui.status = Some(format!("screenshot: {}", path.display()));
        eprintln!("screenshot: {}", path.display());
        Ok(())
    }
}
