//! The text layer's GPU side: the atlas texture, its bind group, the glyph pipeline and the
//! glyph quads of one frame, drawn last in the 3D pass over everything.

use std::ops::Range;

use super::TextRun;
use super::atlas::{ATLAS_SIDE, Atlas};
use crate::render::camera::Camera;
use crate::render::gpu_types::GlyphInstance;
use crate::render::growable::Growable;
use crate::render::pipelines::{depth, shader};

const GLYPH_ATTRS: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Float32x4, 3 => Float32x4];

/// Everything the renderer needs to draw text.
pub struct TextLayer {
    atlas: Atlas,
    texture: wgpu::Texture,
    bind_group: wgpu::BindGroup,
    pipeline: wgpu::RenderPipeline,
    glyphs: Growable,
}

impl TextLayer {
    /// The layer for targets of `format` with `samples` MSAA samples, bind group 0 laid out as
    /// `frame_layout`.
    pub fn new(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        samples: u32,
        frame_layout: &wgpu::BindGroupLayout,
    ) -> TextLayer {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("glyph atlas"),
            size: wgpu::Extent3d { width: ATLAS_SIDE, height: ATLAS_SIDE, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rg8Unorm,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        let atlas_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("glyph atlas"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    multisampled: false,
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                },
                count: None,
            }],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("glyph atlas"),
            layout: &atlas_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&view) }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("text"),
            bind_group_layouts: &[Some(frame_layout), Some(&atlas_layout)],
            immediate_size: 0,
        });
        let module = shader(device, "text.wgsl", include_str!("../../../shaders/text.wgsl"));
        let buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: size_of::<GlyphInstance>() as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &GLYPH_ATTRS,
        })];
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("text"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &buffers,
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: depth(false, wgpu::CompareFunction::Always),
            multisample: wgpu::MultisampleState { count: samples, ..Default::default() },
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        TextLayer { atlas: Atlas::new(), texture, bind_group, pipeline, glyphs: Growable::new("glyph instances") }
    }

    /// Rasterise what `runs` need, upload the changed atlas rows and the glyph quads; returns
    /// the instances to draw and how many glyphs were left out (an atlas full even when
    /// cleared, or the device's buffer limit).
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        runs: &[TextRun],
        camera: &Camera,
        (w, h): (u32, u32),
    ) -> (Range<u32>, usize) {
        let project = |p| camera.project_px(p, w, h);
        let (quads, dropped) = match self.atlas.quads(runs, project) {
            Ok(q) => (q, 0),
            Err(_) => {
                // Full of other sizes' glyphs: start again with only this frame's.
                self.atlas.clear();
                match self.atlas.quads(runs, project) {
                    Ok(q) => (q, 0),
                    Err(_) => (Vec::new(), runs.iter().map(|r| r.text.chars().count()).sum()),
                }
            }
        };
        if let Some((first, end)) = self.atlas.take_dirty_rows() {
            let row_bytes = ATLAS_SIDE * 2;
            let bytes = &self.atlas.texels()[(first * row_bytes) as usize..(end * row_bytes) as usize];
            queue.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &self.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d { x: 0, y: first, z: 0 },
                    aspect: wgpu::TextureAspect::All,
                },
                bytes,
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(row_bytes),
                    rows_per_image: Some(end - first),
                },
                wgpu::Extent3d { width: ATLAS_SIDE, height: end - first, depth_or_array_layers: 1 },
            );
        }
        let over = self.glyphs.upload(device, queue, bytemuck::cast_slice(&quads), size_of::<GlyphInstance>());
        (0..(quads.len() - over) as u32, dropped + over)
    }

    /// Draw `glyphs` (from [`TextLayer::prepare`]) into `pass`, whose bind group 0 is set.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, glyphs: Range<u32>) {
        let Some(buffer) = &self.glyphs.buffer else { return };
        if glyphs.is_empty() {
            return;
        }
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(1, &self.bind_group, &[]);
        pass.set_vertex_buffer(0, buffer.slice(..));
        pass.draw(0..6, glyphs);
    }
}
