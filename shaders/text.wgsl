// Text over the 3D view (src/render/text): one screen quad per glyph, its texels read from the
// glyph atlas without filtering (quads sit on whole pixels, one texel per pixel).
// Red: the glyph's coverage; green: its halo. The frame uniforms come from frame.wgsl.

struct GlyphIn {
    // Left, top, right, bottom: px from the viewport's top-left corner.
    @location(0) rect_px: vec4<f32>,
    // The same corners in atlas texels.
    @location(1) texel: vec4<f32>,
    @location(2) ink: vec4<f32>,
    @location(3) halo: vec4<f32>,
};

@group(1) @binding(0) var atlas: texture_2d<f32>;

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) texel: vec2<f32>,
    @location(1) ink: vec4<f32>,
    @location(2) halo: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, g: GlyphIn) -> VsOut {
    var xs = array<f32, 6>(0.0, 1.0, 1.0, 0.0, 1.0, 0.0);
    var ys = array<f32, 6>(0.0, 0.0, 1.0, 0.0, 1.0, 1.0);
    let c = vec2<f32>(xs[vi], ys[vi]);
    let p = mix(g.rect_px.xy, g.rect_px.zw, c);
    var out: VsOut;
    out.clip = vec4<f32>(2.0 * p.x * frame.viewport.z - 1.0, 1.0 - 2.0 * p.y * frame.viewport.w, 0.0, 1.0);
    out.texel = mix(g.texel.xy, g.texel.zw, c);
    out.ink = g.ink;
    out.halo = g.halo;
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let t = textureLoad(atlas, vec2<i32>(floor(in.texel)), 0);
    let ink_a = t.r * in.ink.a;
    let halo_a = t.g * in.halo.a * (1.0 - ink_a);
    let a = ink_a + halo_a;
    if a <= 0.0 {
        discard;
    }
    return vec4<f32>((in.ink.rgb * ink_a + in.halo.rgb * halo_a) / a, a);
}
