// A vertical gradient behind the scene: one full-screen triangle, no vertex buffer.
// The frame uniforms come from frame.wgsl, prepended at build time.

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) v: f32,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32) -> VsOut {
    var xs = array<f32, 3>(-1.0, 3.0, -1.0);
    var ys = array<f32, 3>(-1.0, -1.0, 3.0);
    var out: VsOut;
    // Depth 0: infinitely far under the reversed projection, behind everything drawn.
    out.clip = vec4<f32>(xs[vi], ys[vi], 0.0, 1.0);
    out.v = 0.5 * (ys[vi] + 1.0);
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let t = clamp(in.v, 0.0, 1.0);
    return vec4<f32>(mix(frame.sky_bottom.rgb, frame.sky_top.rgb, t), 1.0);
}
