// Thick anti-aliased-free lines as screen-space quads, one instance per segment.
// World segments (trail, path, grid) are clipped at the near plane; text strokes are a world
// anchor plus pixel offsets; HUD strokes are pixel positions from the top-left corner.
// The frame uniforms come from frame.wgsl, prepended at build time.

struct LineIn {
    @location(0) a: vec4<f32>,
    @location(1) b: vec4<f32>,
    // Pixel offsets of the two ends: a.xy, b.xy (y up).
    @location(2) offset_px: vec4<f32>,
    @location(3) color_a: vec4<f32>,
    @location(4) color_b: vec4<f32>,
    // x: width (px); y: 0 world, 1 screen (a, b in pixels from the top-left corner).
    @location(5) params: vec4<f32>,
};

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

const NEAR_W: f32 = 0.01;

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, l: LineIn) -> VsOut {
    var out: VsOut;
    let half_vp = 0.5 * frame.viewport.xy;
    var ca: vec4<f32>;
    var cb: vec4<f32>;
    if l.params.y > 0.5 {
        // Screen space: pixels from the top-left corner, drawn in front of everything.
        ca = vec4<f32>((l.a.x - half_vp.x) / half_vp.x, (half_vp.y - l.a.y) / half_vp.y, 0.0, 1.0);
        cb = vec4<f32>((l.b.x - half_vp.x) / half_vp.x, (half_vp.y - l.b.y) / half_vp.y, 0.0, 1.0);
    } else {
        ca = frame.view_proj * vec4<f32>(l.a.xyz, 1.0);
        cb = frame.view_proj * vec4<f32>(l.b.xyz, 1.0);
        if ca.w < NEAR_W && cb.w < NEAR_W {
            out.clip = vec4<f32>(0.0, 0.0, -1.0, 1.0);
            out.color = vec4<f32>(0.0);
            return out;
        }
        if ca.w < NEAR_W {
            ca = mix(ca, cb, (NEAR_W - ca.w) / (cb.w - ca.w));
        }
        if cb.w < NEAR_W {
            cb = mix(cb, ca, (NEAR_W - cb.w) / (ca.w - cb.w));
        }
    }
    let sa = ca.xy / ca.w * half_vp + l.offset_px.xy;
    let sb = cb.xy / cb.w * half_vp + l.offset_px.zw;
    var dir = sb - sa;
    let len = length(dir);
    if len > 1e-4 {
        dir = dir / len;
    } else {
        dir = vec2<f32>(1.0, 0.0);
    }
    let normal = vec2<f32>(-dir.y, dir.x);
    // Two triangles: (a-, b-, b+), (a-, b+, a+).
    var ends = array<f32, 6>(0.0, 1.0, 1.0, 0.0, 1.0, 0.0);
    var sides = array<f32, 6>(-1.0, -1.0, 1.0, -1.0, 1.0, 1.0);
    let at_b = ends[vi];
    let side = sides[vi];
    let half_w = 0.5 * l.params.x;
    let c = mix(ca, cb, at_b);
    let s = mix(sa, sb, at_b) + normal * side * half_w + dir * (2.0 * at_b - 1.0) * half_w;
    out.clip = vec4<f32>(s / half_vp * c.w, c.z, c.w);
    out.color = mix(l.color_a, l.color_b, at_b);
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    return in.color;
}
