//! Off-screen frames: the same renderer as the window, into a texture that is read back.
//! No window and no thread; `quadlab render` and the golden tests go through here.

pub mod figure;
pub mod png_file;
pub mod record;
pub mod scenario_frame;

use crate::render::target::OFFSCREEN_FORMAT;
use crate::render::{Camera, Gpu, GpuError, OffscreenTarget, Renderer, RgbaImage, Scene};

pub use scenario_frame::{FrameRequest, RenderError, RenderedFrame, render_scenario};

/// MSAA samples asked for when anti-aliasing is on (fewer where the adapter can't).
pub const MSAA_SAMPLES: u32 = 4;

/// A GPU, a renderer and an off-screen target of one size.
pub struct Headless {
    /// The GPU context.
    pub gpu: Gpu,
    renderer: Renderer,
    target: OffscreenTarget,
}

impl Headless {
    /// A `width × height` off-screen renderer on the preferred adapter; `msaa` turns on
    /// anti-aliasing where the adapter supports it (golden tests keep it off).
    pub fn new(width: u32, height: u32, msaa: bool) -> Result<Headless, GpuError> {
        Headless::with_gpu(Gpu::headless()?, width, height, msaa)
    }

    /// [`Headless::new`] on a GPU context already made.
    pub fn with_gpu(gpu: Gpu, width: u32, height: u32, msaa: bool) -> Result<Headless, GpuError> {
        let target = OffscreenTarget::new(&gpu, width, height)?;
        let samples = if msaa { gpu.msaa_samples(OFFSCREEN_FORMAT, MSAA_SAMPLES) } else { 1 };
        let renderer = Renderer::new(&gpu.device, OFFSCREEN_FORMAT, samples);
        gpu.check()?;
        Ok(Headless { gpu, renderer, target })
    }

    /// Frame width and height (px).
    pub fn size(&self) -> (u32, u32) {
        self.target.size()
    }

    /// MSAA samples in use (1 = off).
    pub fn samples(&self) -> u32 {
        self.renderer.samples()
    }

    /// Render `scene` through `camera` and read the frame back.
    pub fn render(&mut self, scene: &Scene, camera: &Camera) -> Result<RgbaImage, GpuError> {
        let (w, h) = self.target.size();
        let mut encoder =
            self.gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        self.renderer.encode(&self.gpu.device, &self.gpu.queue, &mut encoder, self.target.view(), w, h, scene, camera);
        self.target.encode_copy(&mut encoder);
        self.gpu.queue.submit([encoder.finish()]);
        self.target.read(&self.gpu)
    }
}
