//! An off-screen colour target with readback: the headless frames, golden tests and videos.

use super::gpu::{Gpu, GpuError};

/// The colour format the 3D pass draws off-screen frames in: 8-bit sRGB, so the bytes read back
/// are PNG-ready.
pub const OFFSCREEN_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The same texture seen without sRGB encoding, for egui, which writes gamma-encoded colours
/// itself (on a CPU rasteriser that saves two `pow` per pixel, see `frame.rs`). Only where the
/// adapter has view formats: see [`offscreen_raw_format`].
pub const OFFSCREEN_RAW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The format of [`OffscreenTarget::raw_view`] on `gpu`, which egui draws into: [`OFFSCREEN_RAW_FORMAT`] (a plain view
/// of the sRGB texture) where the adapter has view formats, else [`OFFSCREEN_FORMAT`] itself
/// (Mesa's GL driver: egui then encodes sRGB in its shader; same pixels, a little slower).
pub fn offscreen_raw_format(gpu: &Gpu) -> wgpu::TextureFormat {
    if gpu.has_view_formats() { OFFSCREEN_RAW_FORMAT } else { OFFSCREEN_FORMAT }
}

/// An RGBA8 image, rows top to bottom, no padding.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RgbaImage {
    /// Width (px).
    pub width: u32,
    /// Height (px).
    pub height: u32,
    /// `width × height × 4` bytes, sRGB, alpha last.
    pub pixels: Vec<u8>,
}

impl RgbaImage {
    /// The pixel at (`x`, `y`) from the top-left corner; `None` outside.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        (x < self.width && y < self.height).then(|| {
            let i = 4 * (y as usize * self.width as usize + x as usize);
            [self.pixels[i], self.pixels[i + 1], self.pixels[i + 2], self.pixels[i + 3]]
        })
    }
}

/// The bytes per row of a copy of `width` RGBA8 pixels, padded to 256 (a width the device
/// accepts, see `limits::check_frame_size`, always fits 32 bits).
pub fn padded_row_bytes(width: u32) -> u32 {
    u32::try_from(super::limits::padded_row_bytes_u64(width)).unwrap_or(u32::MAX)
}

/// Strip the row padding of a `width × height` readback of `padded` bytes per row.
pub fn unpad_rows(data: &[u8], width: u32, height: u32, padded: u32) -> Vec<u8> {
    let row = 4 * width as usize;
    let mut out = Vec::with_capacity(row * height as usize);
    for y in 0..height as usize {
        let start = y * padded as usize;
        out.extend_from_slice(&data[start..start + row]);
    }
    out
}

/// A texture to render into and a buffer to read it back through.
pub struct OffscreenTarget {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    raw_view: wgpu::TextureView,
    readback: wgpu::Buffer,
    width: u32,
    height: u32,
}

impl OffscreenTarget {
    /// A `width × height` target; refuses zero or over-limit sizes with [`GpuError::Size`].
    pub fn new(gpu: &Gpu, width: u32, height: u32) -> Result<OffscreenTarget, GpuError> {
        gpu.check_size(width, height)?;
        // Where views of another format are possible the texture is plain and the 3D pass sees
        // it through an sRGB view; where not (GL), the texture is sRGB and both views are one.
        let raw_format = offscreen_raw_format(gpu);
        let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("offscreen colour"),
            size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: raw_format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: if raw_format == OFFSCREEN_FORMAT { &[] } else { &[OFFSCREEN_FORMAT] },
        });
        let view =
            texture.create_view(&wgpu::TextureViewDescriptor { format: Some(OFFSCREEN_FORMAT), ..Default::default() });
        let raw_view = texture.create_view(&Default::default());
        let readback = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("offscreen readback"),
            size: super::limits::readback_bytes(width, height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Ok(OffscreenTarget { texture, view, raw_view, readback, width, height })
    }

    /// The view to render the 3D pass into ([`OFFSCREEN_FORMAT`], sRGB-encoding).
    pub fn view(&self) -> &wgpu::TextureView {
        &self.view
    }

    /// The same texture as [`offscreen_raw_format`], for egui.
    pub fn raw_view(&self) -> &wgpu::TextureView {
        &self.raw_view
    }

    /// Width and height (px).
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// Append the copy of the texture into the readback buffer to `encoder`.
    pub fn encode_copy(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &self.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded_row_bytes(self.width)),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d { width: self.width, height: self.height, depth_or_array_layers: 1 },
        );
    }

    /// Wait for the GPU, map the readback buffer (filled by [`OffscreenTarget::encode_copy`] in a
    /// submitted encoder) and return the image without row padding.
    pub fn read(&self, gpu: &Gpu) -> Result<RgbaImage, GpuError> {
        let fail = |reason: String| GpuError::Readback { adapter: gpu.adapter_name(), reason };
        let slice = self.readback.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        let polled = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        let mapped = match rx.recv() {
            Ok(Ok(())) => Ok(()),
            Ok(Err(e)) => Err(fail(e.to_string())),
            Err(_) => Err(fail("the map callback never ran".into())),
        };
        // From here on the buffer is unmapped on every path, or the next frame could not copy
        // into it ("still mapped").
        let was_mapped = mapped.is_ok();
        let pixels = mapped.and_then(|()| {
            polled.map_err(|e| fail(e.to_string()))?;
            gpu.check()?;
            let data = slice.get_mapped_range().map_err(|e| fail(e.to_string()))?;
            Ok(unpad_rows(&data, self.width, self.height, padded_row_bytes(self.width)))
        });
        if was_mapped {
            self.readback.unmap();
        }
        let pixels = pixels?;
        Ok(RgbaImage { width: self.width, height: self.height, pixels })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_padded_to_256_bytes_and_stripped_back() {
        assert_eq!(padded_row_bytes(64), 256);
        assert_eq!(padded_row_bytes(65), 512);
        assert_eq!(padded_row_bytes(1280), 5120);
        let (w, h, p) = (3u32, 2u32, padded_row_bytes(3));
        let mut data = vec![0xAAu8; (p * h) as usize];
        for y in 0..h {
            for b in 0..4 * w {
                data[(y * p + b) as usize] = (10 * y + b) as u8;
            }
        }
        let out = unpad_rows(&data, w, h, p);
        assert_eq!(out.len(), 24);
        assert!(!out.contains(&0xAA));
        assert_eq!(out[12], 10);
    }
}
