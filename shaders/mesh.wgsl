// Lit, instanced triangle meshes: ambient + one directional light (spec-free, DESIGN.md §2).
// The frame uniforms come from frame.wgsl, prepended at build time.

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
};

struct InstanceIn {
    // world_from_model, column by column.
    @location(2) m0: vec4<f32>,
    @location(3) m1: vec4<f32>,
    @location(4) m2: vec4<f32>,
    @location(5) m3: vec4<f32>,
    // The inverse transpose of the upper 3x3 (for normals), column by column.
    @location(6) n0: vec4<f32>,
    @location(7) n1: vec4<f32>,
    @location(8) n2: vec4<f32>,
    // Linear RGB and alpha.
    @location(9) color: vec4<f32>,
    // x: how unlit the surface is (0 lit, 1 flat colour).
    @location(10) params: vec4<f32>,
};

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) color: vec4<f32>,
    @location(2) unlit: f32,
};

@vertex
fn vs_main(v: VertexIn, i: InstanceIn) -> VsOut {
    let world_from_model = mat4x4<f32>(i.m0, i.m1, i.m2, i.m3);
    let normal_from_model = mat3x3<f32>(i.n0.xyz, i.n1.xyz, i.n2.xyz);
    var out: VsOut;
    out.clip = frame.view_proj * world_from_model * vec4<f32>(v.position, 1.0);
    out.normal = normal_from_model * v.normal;
    out.color = i.color;
    out.unlit = i.params.x;
    return out;
}

@fragment
fn fs_main(in: VsOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var n = normalize(in.normal);
    if !front {
        n = -n;
    }
    let sun = max(dot(n, frame.sun_dir.xyz), 0.0);
    // Sky light from above, a little bounce from the ground below.
    let hemi = 0.5 + 0.5 * n.z;
    let light = 0.28 + 0.12 * hemi + 0.6 * sun;
    let rgb = mix(in.color.rgb * light, in.color.rgb, in.unlit);
    return vec4<f32>(rgb, in.color.a);
}
