//! The long-lived render pipelines, built once per target format and sample count.

use super::gpu_types::{FrameUniforms, LineInstance, MeshInstance};
use super::mesh::Vertex;

/// Depth buffer format.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The WGSL sources, read at build time; each is prefixed with the shared uniforms.
pub(crate) fn shader(device: &wgpu::Device, label: &str, body: &str) -> wgpu::ShaderModule {
    let source = format!("{}\n{}", include_str!("../../shaders/frame.wgsl"), body);
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    })
}

/// All pipelines of the 3D pass and the layout of their uniforms.
pub struct Pipelines {
    /// Layout of bind group 0 (the frame uniforms).
    pub frame_layout: wgpu::BindGroupLayout,
    /// The background gradient.
    pub background: wgpu::RenderPipeline,
    /// Opaque meshes, depth write on.
    pub mesh_opaque: wgpu::RenderPipeline,
    /// Blended meshes, depth test without write.
    pub mesh_translucent: wgpu::RenderPipeline,
    /// Blended world lines, depth test without write.
    pub lines: wgpu::RenderPipeline,
    /// Blended lines over everything (text).
    pub overlay: wgpu::RenderPipeline,
}

const MESH_ATTRS: [wgpu::VertexAttribute; 2] = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
const MESH_INSTANCE_ATTRS: [wgpu::VertexAttribute; 9] = wgpu::vertex_attr_array![
    2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
    6 => Float32x4, 7 => Float32x4, 8 => Float32x4, 9 => Float32x4, 10 => Float32x4
];
const LINE_ATTRS: [wgpu::VertexAttribute; 6] = wgpu::vertex_attr_array![
    0 => Float32x4, 1 => Float32x4, 2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4
];

pub(crate) fn depth(write: bool, compare: wgpu::CompareFunction) -> Option<wgpu::DepthStencilState> {
    Some(wgpu::DepthStencilState {
        format: DEPTH_FORMAT,
        depth_write_enabled: Some(write),
        depth_compare: Some(compare),
        stencil: wgpu::StencilState::default(),
        bias: wgpu::DepthBiasState::default(),
    })
}

struct Stage<'a> {
    module: &'a wgpu::ShaderModule,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    blend: Option<wgpu::BlendState>,
    depth: Option<wgpu::DepthStencilState>,
    cull: Option<wgpu::Face>,
}

impl Pipelines {
    /// Build every pipeline for colour `format` and `samples` MSAA samples (1 = off).
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, samples: u32) -> Pipelines {
        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("frame uniforms"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(size_of::<FrameUniforms>() as u64),
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("3d"),
            bind_group_layouts: &[Some(&frame_layout)],
            immediate_size: 0,
        });
        let make = |label: &str, s: Stage<'_>| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: s.module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: s.buffers,
                },
                primitive: wgpu::PrimitiveState { cull_mode: s.cull, ..Default::default() },
                depth_stencil: s.depth,
                multisample: wgpu::MultisampleState { count: samples, ..Default::default() },
                fragment: Some(wgpu::FragmentState {
                    module: s.module,
                    entry_point: Some("fs_main"),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: s.blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let mesh_buffers = [
            Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &MESH_ATTRS,
            }),
            Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<MeshInstance>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &MESH_INSTANCE_ATTRS,
            }),
        ];
        let line_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: size_of::<LineInstance>() as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &LINE_ATTRS,
        })];
        let mesh = shader(device, "mesh.wgsl", include_str!("../../shaders/mesh.wgsl"));
        let line = shader(device, "line.wgsl", include_str!("../../shaders/line.wgsl"));
        let background = shader(device, "background.wgsl", include_str!("../../shaders/background.wgsl"));
        let blend = Some(wgpu::BlendState::ALPHA_BLENDING);
        // Reversed depth (see `Camera::view_proj`): nearer is greater.
        use wgpu::CompareFunction::{Always, GreaterEqual};
        Pipelines {
            background: make(
                "background",
                Stage { module: &background, buffers: &[], blend: None, depth: depth(false, GreaterEqual), cull: None },
            ),
            mesh_opaque: make(
                "mesh opaque",
                Stage {
                    module: &mesh,
                    buffers: &mesh_buffers,
                    blend: None,
                    depth: depth(true, GreaterEqual),
                    cull: Some(wgpu::Face::Back),
                },
            ),
            mesh_translucent: make(
                "mesh translucent",
                Stage { module: &mesh, buffers: &mesh_buffers, blend, depth: depth(false, GreaterEqual), cull: None },
            ),
            lines: make(
                "lines",
                Stage { module: &line, buffers: &line_buffers, blend, depth: depth(false, GreaterEqual), cull: None },
            ),
            overlay: make(
                "overlay",
                Stage { module: &line, buffers: &line_buffers, blend, depth: depth(false, Always), cull: None },
            ),
            frame_layout,
        }
    }
}
