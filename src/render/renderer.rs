//! The renderer: pipelines and meshes made once, buffers that grow as needed, and one
//! [`Renderer::encode`] that draws a [`Scene`] into any colour view of the format it was made for.

use glam::Vec3;
use wgpu::util::DeviceExt;

use super::camera::Camera;
use super::draw_list::{self, DrawList};
use super::gpu_types::{FrameUniforms, LineInstance, MeshInstance};
use super::growable::Growable;
use super::mesh::{MeshData, MeshKind};
use super::palette;
use super::pipelines::{DEPTH_FORMAT, Pipelines};
use super::scene::Scene;
use super::text::gpu::TextLayer;

struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
}

/// A rectangle of the target in pixels, from the top-left corner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    /// Left edge (px).
    pub x: u32,
    /// Top edge (px).
    pub y: u32,
    /// Width (px, ≥ 1 once clamped).
    pub width: u32,
    /// Height (px, ≥ 1 once clamped).
    pub height: u32,
}

impl Viewport {
    /// This rectangle inside a `target` (w, h), at least 1 × 1.
    pub fn clamped(self, target: (u32, u32)) -> Viewport {
        let (tw, th) = (target.0.max(1), target.1.max(1));
        let x = self.x.min(tw - 1);
        let y = self.y.min(th - 1);
        Viewport { x, y, width: self.width.clamp(1, tw - x), height: self.height.clamp(1, th - y) }
    }
}

/// Depth and multisampled colour attachments for one frame size.
struct Attachments {
    size: (u32, u32),
    depth: wgpu::TextureView,
    msaa: Option<wgpu::TextureView>,
}

/// Draws scenes; owns every GPU resource of the 3D pass.
pub struct Renderer {
    format: wgpu::TextureFormat,
    samples: u32,
    pipelines: Pipelines,
    meshes: Vec<GpuMesh>,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    instances: Growable,
    lines: Growable,
    text: TextLayer,
    attachments: Option<Attachments>,
    dropped_last_frame: usize,
    clear: wgpu::Color,
}

impl Renderer {
    /// A renderer drawing into views of `format` with `samples` MSAA samples (1 = off; the
    /// caller checks support, e.g. with [`super::Gpu::msaa_samples`]).
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, samples: u32) -> Renderer {
        let pipelines = Pipelines::new(device, format, samples);
        let meshes = MeshKind::ALL
            .iter()
            .map(|&kind| {
                let data = MeshData::of(kind);
                GpuMesh {
                    vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some("mesh vertices"),
                        contents: bytemuck::cast_slice(&data.vertices),
                        usage: wgpu::BufferUsages::VERTEX,
                    }),
                    indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some("mesh indices"),
                        contents: bytemuck::cast_slice(&data.indices),
                        usage: wgpu::BufferUsages::INDEX,
                    }),
                    index_count: data.indices.len() as u32,
                }
            })
            .collect();
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("frame uniforms"),
            size: size_of::<FrameUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("frame uniforms"),
            layout: &pipelines.frame_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: uniforms.as_entire_binding() }],
        });
        let text = TextLayer::new(device, format, samples, &pipelines.frame_layout);
        Renderer {
            format,
            samples,
            pipelines,
            meshes,
            uniforms,
            bind_group,
            instances: Growable::new("mesh instances"),
            lines: Growable::new("line instances"),
            text,
            attachments: None,
            dropped_last_frame: 0,
            clear: wgpu::Color::WHITE,
        }
    }

    /// Instances and segments the last frame left out because the device's buffer limit could
    /// not hold them (0 for any scene the bridge builds).
    pub fn dropped_last_frame(&self) -> usize {
        self.dropped_last_frame
    }

    /// The linear colour the whole target is cleared to before the 3D view is drawn into its
    /// viewport (white by default). The window clears to its panels' colour, so that egui need
    /// not fill the panels itself (see `frame.rs`).
    pub fn set_clear_colour(&mut self, linear_rgb: [f64; 3]) {
        let [r, g, b] = linear_rgb;
        self.clear = wgpu::Color { r, g, b, a: 1.0 };
    }

    /// The colour format this renderer draws into.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    /// MSAA samples per pixel (1 = off).
    pub fn samples(&self) -> u32 {
        self.samples
    }

    fn ensure_attachments(&mut self, device: &wgpu::Device, width: u32, height: u32) {
        if self.attachments.as_ref().is_none_or(|a| a.size != (width, height)) {
            let size = wgpu::Extent3d { width, height, depth_or_array_layers: 1 };
            let texture = |label, format| {
                device
                    .create_texture(&wgpu::TextureDescriptor {
                        label: Some(label),
                        size,
                        mip_level_count: 1,
                        sample_count: self.samples,
                        dimension: wgpu::TextureDimension::D2,
                        format,
                        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                        view_formats: &[],
                    })
                    .create_view(&Default::default())
            };
            let depth = texture("depth", DEPTH_FORMAT);
            let msaa = (self.samples > 1).then(|| texture("msaa colour", self.format));
            self.attachments = Some(Attachments { size: (width, height), depth, msaa });
        }
    }

    /// Encode the 3D pass of `scene` seen by `camera` into `view` (`width × height`, this
    /// renderer's format), clearing it first. The caller submits `encoder`.
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        width: u32,
        height: u32,
        scene: &Scene,
        camera: &Camera,
    ) {
        let viewport = Viewport { x: 0, y: 0, width, height };
        self.encode_viewport(device, queue, encoder, view, (width, height), viewport, scene, camera);
    }

    /// [`Renderer::encode`] into the rectangle `viewport` of a `target` (w, h) view: the window
    /// draws the 3D view between its panels.
    #[allow(clippy::too_many_arguments)]
    pub fn encode_viewport(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        target: (u32, u32),
        viewport: Viewport,
        scene: &Scene,
        camera: &Camera,
    ) {
        let v = viewport.clamped(target);
        let list = draw_list::build(scene, camera, v.width, v.height);
        self.encode_list(device, queue, encoder, view, target, v, camera, &list);
    }

    /// [`Renderer::encode_viewport`] of an already built draw list.
    #[allow(clippy::too_many_arguments)]
    pub fn encode_list(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        target: (u32, u32),
        viewport: Viewport,
        camera: &Camera,
        list: &DrawList,
    ) {
        let (width, height) = (viewport.width, viewport.height);
        let (w, h) = (width.max(1), height.max(1));
        let (sky_top, sky_bottom) = palette::sky();
        let sun = Vec3::new(-0.35, -0.5, 0.8).normalize();
        let uniforms = FrameUniforms {
            view_proj: camera.view_proj(w as f32 / h as f32).to_cols_array_2d(),
            eye_m: camera.eye_m().extend(1.0).into(),
            sun_dir: sun.extend(0.0).into(),
            viewport: [w as f32, h as f32, 1.0 / w as f32, 1.0 / h as f32],
            sky_top,
            sky_bottom,
        };
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&uniforms));

        // One instance buffer for all meshes: opaque groups, then translucent groups.
        let mut mesh_bytes: Vec<MeshInstance> = Vec::with_capacity(list.instance_count());
        let mut ranges = Vec::new();
        for (pass, groups) in [(0, &list.opaque), (1, &list.translucent)] {
            for (k, group) in groups.iter().enumerate() {
                let start = mesh_bytes.len() as u32;
                mesh_bytes.extend_from_slice(group);
                ranges.push((pass, k, start..mesh_bytes.len() as u32));
            }
        }
        let item = size_of::<MeshInstance>();
        let dropped_meshes = self.instances.upload(device, queue, bytemuck::cast_slice(&mesh_bytes), item);
        let kept_meshes = (mesh_bytes.len() - dropped_meshes) as u32;
        for (_, _, range) in &mut ranges {
            *range = range.start.min(kept_meshes)..range.end.min(kept_meshes);
        }
        let mut line_data: Vec<LineInstance> = Vec::with_capacity(list.world_lines.len() + list.overlay_lines.len());
        line_data.extend_from_slice(&list.world_lines);
        line_data.extend_from_slice(&list.overlay_lines);
        let dropped_lines =
            self.lines.upload(device, queue, bytemuck::cast_slice(&line_data), size_of::<LineInstance>());
        let kept_lines = (line_data.len() - dropped_lines) as u32;
        let world_lines = 0..(list.world_lines.len() as u32).min(kept_lines);
        let overlay_lines = world_lines.end..kept_lines;
        let (glyphs, dropped_glyphs) = self.text.prepare(device, queue, &list.overlay_text, camera, (w, h));
        self.dropped_last_frame = dropped_meshes + dropped_lines + dropped_glyphs;

        self.ensure_attachments(device, target.0.max(1), target.1.max(1));
        let Some(attachments) = &self.attachments else { return };
        let (target, resolve) = match &attachments.msaa {
            Some(msaa) => (msaa, Some(view)),
            None => (view, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("3d"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target,
                depth_slice: None,
                resolve_target: resolve,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(self.clear), store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &attachments.depth,
                // Reversed depth: 0 is infinitely far.
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(0.0), store: wgpu::StoreOp::Discard }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.set_viewport(viewport.x as f32, viewport.y as f32, w as f32, h as f32, 0.0, 1.0);

        let draw_meshes = |pass: &mut wgpu::RenderPass<'_>, which: i32| {
            let Some(instances) = &self.instances.buffer else { return };
            for (p, k, range) in &ranges {
                if *p != which || range.is_empty() {
                    continue;
                }
                let mesh = &self.meshes[*k];
                pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                pass.set_vertex_buffer(1, instances.slice(..));
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, range.clone());
            }
        };
        pass.set_pipeline(&self.pipelines.mesh_opaque);
        draw_meshes(&mut pass, 0);
        // The background after the opaque meshes, at infinite depth: it fills only the pixels they
        // left empty (one full-screen fill fewer when the ground covers the frame).
        pass.set_pipeline(&self.pipelines.background);
        pass.draw(0..3, 0..1);
        if let Some(lines) = &self.lines.buffer
            && !world_lines.is_empty()
        {
            pass.set_pipeline(&self.pipelines.lines);
            pass.set_vertex_buffer(0, lines.slice(..));
            pass.draw(0..6, world_lines);
        }
        pass.set_pipeline(&self.pipelines.mesh_translucent);
        draw_meshes(&mut pass, 1);
        if let Some(lines) = &self.lines.buffer
            && !overlay_lines.is_empty()
        {
            pass.set_pipeline(&self.pipelines.overlay);
            pass.set_vertex_buffer(0, lines.slice(..));
            pass.draw(0..6, overlay_lines);
        }
        self.text.draw(&mut pass, glyphs);
    }
}
