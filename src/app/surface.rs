//! The window's GPU side: the adapter and device, the surface and its configuration, and two
//! composite renderers, one for the window and one for screenshots (the same pixels, off-screen).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use winit::window::Window;

use crate::frame::{EguiFrame, FrameRenderer};
use crate::headless::png_file::write_png;
use crate::render::gpu::pick_adapter;
use crate::render::target::{OFFSCREEN_FORMAT, offscreen_raw_format};
use crate::render::{Camera, FramePolicy, Gpu, GpuError, OffscreenTarget, Scene, Viewport};

use super::AppError;

/// MSAA samples the window asks for (fewer where the adapter can't; none on a CPU).
const WINDOW_MSAA_SAMPLES: u32 = 4;

/// The GPU, surface and renderers of one window.
pub(super) struct WindowGpu {
    window: Arc<Window>,
    gpu: Gpu,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    scene_format: wgpu::TextureFormat,
    policy: FramePolicy,
    frame: FrameRenderer,
    shot: FrameRenderer,
}

impl WindowGpu {
    /// The surface of `window` drawn through `instance`, on the adapter `pick_adapter` chooses
    /// for it.
    pub(super) fn new(
        window: Arc<Window>,
        instance: wgpu::Instance,
        backends: wgpu::Backends,
    ) -> Result<WindowGpu, AppError> {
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
        // The recorder's policy too (see `render::policy`): no MSAA or feathering on a CPU.
        let policy = FramePolicy::for_adapter(&gpu, scene_format, WINDOW_MSAA_SAMPLES);
        let frame = FrameRenderer::with_policy(&gpu.device, scene_format, format, &policy);
        // Screenshots are drawn without MSAA.
        let shot = FrameRenderer::new(&gpu.device, OFFSCREEN_FORMAT, offscreen_raw_format(&gpu), 1);
        Ok(WindowGpu { window, gpu, surface, config, scene_format, policy, frame, shot })
    }

    /// How frames are drawn on this adapter.
    pub(super) fn policy(&self) -> &FramePolicy {
        &self.policy
    }

    /// The largest texture side the device allows (px).
    pub(super) fn max_texture_side(&self) -> usize {
        self.gpu.device.limits().max_texture_dimension_2d as usize
    }

    /// The adapter's name, for reports.
    pub(super) fn adapter_name(&self) -> String {
        self.gpu.adapter_name()
    }

    /// An error the device reported since the last check.
    pub(super) fn check(&self) -> Result<(), GpuError> {
        self.gpu.check()
    }

    /// The window was resized to `width × height` px.
    pub(super) fn resize(&mut self, width: u32, height: u32) {
        // A minimised window reports 0 x 0: keep the old configuration and draw nothing.
        if width > 0 && height > 0 {
            self.config.width = width;
            self.config.height = height;
            self.surface.configure(&self.gpu.device, &self.config);
        }
    }

    /// The frame's size (px).
    pub(super) fn target(&self) -> (u32, u32) {
        (self.config.width, self.config.height)
    }

    /// The 3D view's rectangle: the window less the panels.
    pub(super) fn viewport(&self, pixels_per_point: f32) -> Viewport {
        crate::frame::scene_viewport(self.target(), pixels_per_point)
    }

    /// The 3D pass of both renderers clears to `ctx`'s panel colour (egui leaves them unfilled).
    pub(super) fn clear_to_panels(&mut self, ctx: &egui::Context) {
        for r in [&mut self.frame, &mut self.shot] {
            r.clear_to_panels(ctx);
        }
    }

    /// Draw and present one frame: `scene` seen by `camera` in `viewport`, `ui` over it. `false`
    /// when the surface had no texture to draw into (the frame is skipped; egui's texture changes
    /// still reach both renderers and `ui`'s are consumed).
    pub(super) fn present(&mut self, viewport: Viewport, scene: &Scene, camera: &Camera, ui: &mut EguiFrame) -> bool {
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                self.skip_frame(ui);
                return false;
            }
            _ => {
                // Outdated or lost: configure again and draw the next frame.
                self.surface.configure(&self.gpu.device, &self.config);
                self.skip_frame(ui);
                return false;
            }
        };
        let view = texture.texture.create_view(&Default::default());
        let scene_view = texture
            .texture
            .create_view(&wgpu::TextureViewDescriptor { format: Some(self.scene_format), ..Default::default() });
        let target = self.target();
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        self.frame.encode(
            &self.gpu.device,
            &self.gpu.queue,
            &mut encoder,
            (&scene_view, &view),
            target,
            viewport,
            scene,
            camera,
            ui,
        );
        self.gpu.queue.submit([encoder.finish()]);
        self.window.pre_present_notify();
        self.gpu.queue.present(texture);
        self.shot.sync_textures(&self.gpu.device, &self.gpu.queue, ui);
        true
    }

    /// The frame is done (shots taken): free the textures egui let go of, in both renderers.
    pub(super) fn end_frame(&mut self, ui: &mut EguiFrame) {
        self.frame.free_textures(ui);
        self.shot.free_textures(ui);
        ui.textures.clear();
    }

    /// A frame that could not be drawn still hands egui's texture changes to both renderers.
    fn skip_frame(&mut self, ui: &mut EguiFrame) {
        self.frame.sync_textures(&self.gpu.device, &self.gpu.queue, ui);
        self.shot.sync_textures(&self.gpu.device, &self.gpu.queue, ui);
        self.end_frame(ui);
    }

    /// Write the frame just presented to each of `paths` (an F12 or script shot, then the
    /// window's own `--screenshot`). Each shot is said in `status` and on standard error with
    /// `shows` (the time and tab the frame shows); a failed one too, and the window's own must
    /// succeed: its error is the run's.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn screenshots(
        &mut self,
        paths: [Option<PathBuf>; 2],
        shows: &str,
        viewport: Viewport,
        scene: &Scene,
        camera: &Camera,
        ui: &EguiFrame,
        status: &mut Option<String>,
    ) -> Result<(), AppError> {
        let mut failed = None;
        for (i, path) in paths.into_iter().enumerate().filter_map(|(i, p)| Some((i, p?))) {
            match self.screenshot(&path, viewport, scene, camera, ui) {
                Ok(()) => {
                    *status = Some(format!("screenshot: {}", path.display()));
                    eprintln!("screenshot: {} ({shows})", path.display());
                }
                Err(e) => {
                    log::error!("screenshot {} not written: {e}", path.display());
                    *status = Some(format!("screenshot failed: {e}"));
                    if i == 1 {
                        failed = Some(e);
                    }
                }
            }
        }
        failed.map_or(Ok(()), Err)
    }

    /// Write the frame just presented (drawn again off-screen) to the PNG `path`.
    fn screenshot(
        &mut self,
        path: &Path,
        viewport: Viewport,
        scene: &Scene,
        camera: &Camera,
        ui: &EguiFrame,
    ) -> Result<(), AppError> {
        let target = self.target();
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
        Ok(())
    }
}
