//! Off-screen composite frames of a recording: the window's layout (3D view, panels and plots)
//! or the 3D view alone, through the same `FrameRenderer` the window uses (DESIGN.md §3).

use crate::frame::{EguiFrame, FrameRenderer, egui_context, scene_viewport, viewport_in};
use crate::render::target::{OFFSCREEN_FORMAT, offscreen_raw_format};
use crate::render::{CameraPreset, FramePolicy, Gpu, GpuError, OffscreenTarget, RgbaImage, Viewport};
use crate::ui::{AppView, UiState, app_ui};

use super::flight::Flight;
use crate::headless::scenario_frame::camera_for;

/// What a recorded frame shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// The window's layout: controls on the left, plots at the bottom, the 3D view between.
    Full,
    /// The 3D view alone, over the whole frame.
    Scene,
    /// Presentation (issue 16, item 6): the 3D view over the whole width and the plots below
    /// it, no widgets (the window's presentation mode).
    Present,
}

impl Layout {
    /// Every layout, in `--help`'s order.
    pub const ALL: [Layout; 3] = [Layout::Full, Layout::Scene, Layout::Present];

    /// The name on the command line (`full`, `3d`, `present`).
    pub fn name(self) -> &'static str {
        match self {
            Layout::Full => "full",
            Layout::Scene => "3d",
            Layout::Present => "present",
        }
    }

    /// The layout of a name, or `None`.
    pub fn from_name(name: &str) -> Option<Layout> {
        Layout::ALL.into_iter().find(|l| l.name() == name)
    }
}

/// Where the time of one frame went (s), summed over a recording.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ComposeTimes {
    /// Building the UI and tessellating it (CPU).
    pub ui_s: f64,
    /// Encoding and running the GPU passes, up to the copy into the readback buffer.
    pub render_s: f64,
    /// Waiting for the readback buffer and unpadding its rows.
    pub readback_s: f64,
}

/// A GPU, the composite renderer, one off-screen target, and egui's context for the panels.
pub struct Composer {
    gpu: Gpu,
    frame: FrameRenderer,
    target: OffscreenTarget,
    ctx: egui::Context,
    layout: Layout,
    camera: CameraPreset,
    frames: u64,
    fps: f64,
    /// The panels' drafts (made at the first frame, from the flight's scenario) and how many of
    /// the flight's applied edits they follow.
    drafts: Option<(UiState, usize)>,
    /// The plot tab the panels show (`None`: the window's default).
    plot: Option<crate::ui::plots::PlotTab>,
    /// The UI scale (egui's zoom factor and the 3D text's scale).
    ui_scale: f32,
    /// A lesson's caption over the 3D view (`record --lesson`).
    lesson: Option<crate::ui::lesson::LessonView>,
    /// Time spent so far, by stage.
    pub times: ComposeTimes,
}

impl Composer {
    /// A `width × height` composer on the preferred adapter, for frames `1 / fps` s apart.
    pub fn new(width: u32, height: u32, layout: Layout, camera: CameraPreset, fps: f64) -> Result<Composer, GpuError> {
        let gpu = Gpu::headless()?;
        let target = OffscreenTarget::new(&gpu, width, height)?;
        // The window's policy (see `render::policy`): no MSAA or feathering on a CPU rasteriser.
        let policy = FramePolicy::for_adapter(&gpu, OFFSCREEN_FORMAT, crate::headless::MSAA_SAMPLES);
        let mut frame = FrameRenderer::with_policy(&gpu.device, OFFSCREEN_FORMAT, offscreen_raw_format(&gpu), &policy);
        let ctx = egui_context(&policy);
        frame.clear_to_panels(&ctx);
        gpu.check()?;
        let times = ComposeTimes::default();
        Ok(Composer {
            gpu,
            frame,
            target,
            ctx,
            layout,
            camera,
            frames: 0,
            fps,
            drafts: None,
            plot: None,
            ui_scale: 1.0,
            lesson: None,
            times,
        })
    }

    /// Show plot tab `plot` (`None`: the window's default) at UI scale `ui_scale`.
    pub fn with_look(mut self, plot: Option<crate::ui::plots::PlotTab>, ui_scale: f32) -> Composer {
        self.plot = plot;
        self.ui_scale = ui_scale;
        self.ctx.set_zoom_factor(ui_scale);
        self
    }

    /// For a lesson's step (`record --lesson`): its caption, and the tab and camera it sets.
    pub fn set_step(
        &mut self,
        caption: Option<crate::ui::lesson::LessonView>,
        plot: Option<crate::ui::plots::PlotTab>,
        camera: Option<CameraPreset>,
    ) {
        self.lesson = caption;
        if let Some(tab) = plot {
            self.plot = Some(tab);
            if let Some((s, _)) = &mut self.drafts {
                s.plot_tab = tab;
            }
        }
        if let Some(c) = camera {
            self.camera = c;
        }
    }

    /// The next frames are of another flight (a lesson loaded a scenario or jumped): the
    /// panels' drafts start again from it.
    pub fn new_flight(&mut self) {
        self.drafts = None;
    }

    /// The adapter's name, for reports.
    pub fn adapter_name(&self) -> String {
        self.gpu.adapter_name()
    }

    /// Compose the frame of `flight` as it stands, played at `speed`.
    pub fn compose(&mut self, flight: &mut Flight, speed: f64) -> Result<RgbaImage, GpuError> {
        let start = std::time::Instant::now();
        let (w, h) = self.target.size();
        let (ui, viewport) = match self.layout {
            Layout::Full | Layout::Present => {
                let (ui, rect) = self.run_ui(flight, speed);
                let viewport = rect.map_or_else(
                    || scene_viewport((w, h), ui.pixels_per_point),
                    |r| viewport_in((w, h), r, ui.pixels_per_point),
                );
                (ui, viewport)
            }
            Layout::Scene => (
                EguiFrame { primitives: Vec::new(), textures: Default::default(), pixels_per_point: 1.0 },
                Viewport { x: 0, y: 0, width: w, height: h },
            ),
        };
        flight.sync_ghosts();
        let tracker = &flight.view.primary().tracker;
        let mut scene = tracker.scene().unwrap_or_default();
        scene.text_scale = crate::frame::text_scale(self.ui_scale, self.layout == Layout::Present, h, viewport.height);
        let aspect = viewport.width as f32 / viewport.height.max(1) as f32;
        let mut camera = camera_for(tracker, self.camera, aspect);
        let primary = flight.run_state(speed).report.controller.name().to_uppercase();
        let spacing = crate::ghost_view::ghost_spacing_m(flight.scenario());
        // Every vehicle in view: the row of ghosts drawn side by side fits the frame.
        let margin = 2.0 * flight.scenario().vehicle.arm_m as f32;
        crate::ghost_view::frame_side_by_side(
            &mut camera,
            flight.view.ghosts().ghosts().len(),
            spacing,
            margin,
            aspect,
        );
        crate::ghost_view::decorate(flight.view.ghosts(), &mut scene, &primary, spacing, camera.right_m());
        let t_ui = start.elapsed().as_secs_f64();
        let (image, t_render) = self.draw(viewport, &scene, &camera, ui, start)?;
        let t_read = start.elapsed().as_secs_f64();
        self.times.ui_s += t_ui;
        self.times.render_s += t_render - t_ui;
        self.times.readback_s += t_read - t_render;
        self.frames += 1;
        image
    }

    /// One pass of the window's UI over the flight, at a fixed time step (egui's animations
    /// then depend on the frame number only: two recordings give the same frames).
    /// Draw `scene` into `viewport` and `ui` over it, and read the frame back; also when the
    /// drawing was done (s since `start`).
    fn draw(
        &mut self,
        viewport: Viewport,
        scene: &crate::render::Scene,
        camera: &crate::render::Camera,
        mut ui: EguiFrame,
        start: std::time::Instant,
    ) -> Result<(Result<RgbaImage, GpuError>, f64), GpuError> {
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        self.frame.encode(
            &self.gpu.device,
            &self.gpu.queue,
            &mut encoder,
            (self.target.view(), self.target.raw_view()),
            self.target.size(),
            viewport,
            scene,
            camera,
            &ui,
        );
        self.target.encode_copy(&mut encoder);
        self.gpu.queue.submit([encoder.finish()]);
        let t_render = start.elapsed().as_secs_f64();
        let image = self.target.read(&self.gpu);
        self.frame.free_textures(&ui);
        ui.textures.clear();
        self.gpu.check()?;
        Ok((image, t_render))
    }

    /// A title card (`record --title`, issue 16 item 6): `text` large and centred on the
    /// panels' colour, at the UI scale, the frame's size.
    pub fn title_card(&mut self, text: &str) -> Result<RgbaImage, GpuError> {
        let (w, h) = self.target.size();
        let z = self.ui_scale;
        let raw = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(w as f32 / z, h as f32 / z))),
            max_texture_side: Some(self.gpu.device.limits().max_texture_dimension_2d as usize),
            focused: false,
            ..Default::default()
        };
        let size = (h as f32 / z * 0.12).max(12.0);
        let draw = |ui: &mut egui::Ui| {
            egui::CentralPanel::default().show(ui, |ui| {
                ui.centered_and_justified(|ui| ui.label(egui::RichText::new(text).size(size).strong()));
            });
        };
        // The first pass lays the fonts out at this size; the second draws with them.
        let first = self.ctx.run_ui(raw.clone(), draw);
        let mut textures = first.textures_delta;
        let output = self.ctx.run_ui(raw, draw);
        textures.append(output.textures_delta);
        let ui = EguiFrame {
            primitives: self.ctx.tessellate(output.shapes, output.pixels_per_point),
            textures,
            pixels_per_point: output.pixels_per_point,
        };
        let nothing = Viewport { x: 0, y: 0, width: 1, height: 1 };
        let start = std::time::Instant::now();
        let (image, _) =
            self.draw(nothing, &crate::render::Scene::default(), &crate::render::Camera::default(), ui, start)?;
        image
    }

    /// Also the area the panels left for the 3D view (points).
    fn run_ui(&mut self, flight: &mut Flight, speed: f64) -> (EguiFrame, Option<egui::Rect>) {
        let (w, h) = self.target.size();
        // In points: egui draws at pixels_per_point = the UI scale.
        let z = self.ui_scale;
        let raw = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(w as f32 / z, h as f32 / z))),
            time: Some(self.frames as f64 / self.fps),
            predicted_dt: (1.0 / self.fps) as f32,
            max_texture_side: Some(self.gpu.device.limits().max_texture_dimension_2d as usize),
            focused: false,
            ..Default::default()
        };
        let run = flight.run_state(speed);
        flight.view.set_primary(run.report.controller);
        let scenario = flight.scenario();
        // The panels show what is flying: their drafts follow the edits the flight applied.
        let (layout, plot) = (self.layout, self.plot);
        let (state, followed) = self.drafts.get_or_insert_with(|| {
            let mut s = UiState::for_scenario(scenario);
            s.present = layout == Layout::Present;
            s.for_video = true;
            s.ui_scale = z;
            if let Some(tab) = plot {
                s.plot_tab = tab;
            }
            (s, 0)
        });
        for e in &flight.applied()[*followed..] {
            state.follow(&e.edit, scenario);
        }
        *followed = flight.applied().len();
        // The UI pass puts the panels' gains, the controller and t̄ in the primary vehicle's.
        let vehicles = crate::ui::plots::plot_vehicles(&flight.view);
        let view = AppView {
            run: &run,
            vehicles: &vehicles,
            scenario,
            fps: self.fps,
            panels_prefilled: true,
            lesson: self.lesson.clone(),
            lesson_names: &[],
        };
        let mut rect = None;
        // The first frame is laid out twice: egui_plot sizes an axis from the tick labels of
        // the pass before, so a single first pass draws the labels over the axis names.
        let mut textures = egui::TexturesDelta::default();
        let mut pass = |ctx: &egui::Context| {
            // A recording has no one to click: what the panels would send is dropped.
            ctx.run_ui(raw.clone(), |ui| rect = app_ui(ui, state, &view).scene_rect)
        };
        if self.frames == 0 {
            textures.append(pass(&self.ctx).textures_delta);
        }
        let mut output = pass(&self.ctx);
        textures.append(std::mem::take(&mut output.textures_delta));
        let frame = EguiFrame {
            primitives: self.ctx.tessellate(output.shapes, output.pixels_per_point),
            textures,
            pixels_per_point: output.pixels_per_point,
        };
        (frame, rect)
    }
}
