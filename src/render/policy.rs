//! What a frame may cost on the adapter in use, decided once for every composite frame: the
//! window's and the recorder's alike (DESIGN.md §3: the same pixels the user sees).
//!
//! A CPU rasteriser (llvmpipe, lavapipe, WARP) pays for anti-aliasing by the pixel: MSAA cost it
//! three times the frame time (see the render benchmark), and egui's feathering (its
//! anti-aliasing of shapes and lines) about a fifth of the frame. Both are off there; text keeps
//! its anti-aliasing. The clear colour is not the adapter's to decide: on every adapter the 3D
//! pass clears the whole frame to the panels' colour (`frame::FrameRenderer::clear_to_panels`)
//! and egui leaves the panels unfilled.

use super::Gpu;

/// How the composite frames of one adapter are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FramePolicy {
    /// MSAA samples of the 3D pass (1 = off).
    pub samples: u32,
    /// Whether egui feathers its shapes and lines.
    pub feathering: bool,
}

impl FramePolicy {
    /// The policy of `gpu`'s adapter for a 3D pass into `format`, asking for up to
    /// `wanted_samples` MSAA samples (fewer where the format or adapter can't, none on a CPU).
    pub fn for_adapter(gpu: &Gpu, format: wgpu::TextureFormat, wanted_samples: u32) -> FramePolicy {
        let cpu = gpu.info.device_type == wgpu::DeviceType::Cpu;
        FramePolicy { samples: if cpu { 1 } else { gpu.msaa_samples(format, wanted_samples) }, feathering: !cpu }
    }
}
