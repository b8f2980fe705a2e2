// Per-frame uniforms shared by every pipeline (src/render/gpu_types.rs `FrameUniforms`).
struct Frame {
    view_proj: mat4x4<f32>,
    // Camera position in world metres (w unused).
    eye_m: vec4<f32>,
    // Unit vector towards the sun, world frame (w unused).
    sun_dir: vec4<f32>,
    // Viewport width, height (px) and their reciprocals.
    viewport: vec4<f32>,
    // Background gradient, linear RGB: top of the frame, bottom of the frame.
    sky_top: vec4<f32>,
    sky_bottom: vec4<f32>,
};

@group(0) @binding(0) var<uniform> frame: Frame;
