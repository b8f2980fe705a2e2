//! The byte layouts shared with the shaders: per-frame uniforms and the two instance kinds.
//! Each struct matches its WGSL counterpart in `shaders/` field by field.

use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Mat4, Vec2, Vec3};

use super::palette::Rgba;

/// `Frame` in `shaders/frame.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct FrameUniforms {
    /// World → clip.
    pub view_proj: [[f32; 4]; 4],
    /// Eye position (m).
    pub eye_m: [f32; 4],
    /// Unit vector towards the sun.
    pub sun_dir: [f32; 4],
    /// Width, height (px), 1/width, 1/height.
    pub viewport: [f32; 4],
    /// Background at the top of the frame (linear RGB).
    pub sky_top: [f32; 4],
    /// Background at the bottom of the frame (linear RGB).
    pub sky_bottom: [f32; 4],
}

/// `InstanceIn` in `shaders/mesh.wgsl`: one placed, coloured mesh.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct MeshInstance {
    /// world_from_model, columns.
    pub model: [[f32; 4]; 4],
    /// Inverse transpose of the upper 3 × 3, columns (w unused).
    pub normal: [[f32; 4]; 3],
    /// Linear RGB and alpha.
    pub color: Rgba,
    /// x: 0 lit … 1 flat colour.
    pub params: [f32; 4],
}

impl MeshInstance {
    /// A lit instance of a mesh placed by `world_from_model`.
    pub fn new(world_from_model: Mat4, color: Rgba) -> MeshInstance {
        let n = Mat3::from_mat4(world_from_model).inverse().transpose();
        let n = if n.is_finite() { n } else { Mat3::IDENTITY };
        MeshInstance {
            model: world_from_model.to_cols_array_2d(),
            normal: [n.x_axis.extend(0.0).into(), n.y_axis.extend(0.0).into(), n.z_axis.extend(0.0).into()],
            color,
            params: [0.0; 4],
        }
    }

    /// The same instance drawn in flat colour (`unlit` 1) or partly lit.
    pub fn unlit(mut self, unlit: f32) -> MeshInstance {
        self.params[0] = unlit;
        self
    }
}

/// Where a line's ends live.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineSpace {
    /// World metres, depth-tested, clipped at the near plane.
    World,
    /// Pixels from the top-left corner, in front of everything.
    Screen,
}

/// `LineIn` in `shaders/line.wgsl`: one thick segment.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct LineInstance {
    /// First end (m, world; or px for screen lines).
    pub a: [f32; 4],
    /// Second end.
    pub b: [f32; 4],
    /// Pixel offsets of the two ends (y up): a.xy, b.xy.
    pub offset_px: [f32; 4],
    /// Colour at the first end.
    pub color_a: Rgba,
    /// Colour at the second end.
    pub color_b: Rgba,
    /// x: width (px); y: 0 world, 1 screen.
    pub params: [f32; 4],
}

impl LineInstance {
    /// A world segment from `a` to `b` of `width_px`, shaded from `color_a` to `color_b`.
    pub fn world(a: Vec3, b: Vec3, width_px: f32, color_a: Rgba, color_b: Rgba) -> LineInstance {
        LineInstance {
            a: a.extend(1.0).into(),
            b: b.extend(1.0).into(),
            offset_px: [0.0; 4],
            color_a,
            color_b,
            params: [width_px, 0.0, 0.0, 0.0],
        }
    }

    /// A stroke of text: pixel offsets `da`, `db` (y up) about a world `anchor`.
    pub fn anchored(anchor: Vec3, da: Vec2, db: Vec2, width_px: f32, color: Rgba) -> LineInstance {
        LineInstance {
            offset_px: [da.x, da.y, db.x, db.y],
            ..LineInstance::world(anchor, anchor, width_px, color, color)
        }
    }

    /// A screen segment between pixel positions (from the top-left corner, y down).
    pub fn screen(a_px: Vec2, b_px: Vec2, width_px: f32, color: Rgba) -> LineInstance {
        LineInstance {
            a: [a_px.x, a_px.y, 0.0, 1.0],
            b: [b_px.x, b_px.y, 0.0, 1.0],
            offset_px: [0.0; 4],
            color_a: color,
            color_b: color,
            params: [width_px, 1.0, 0.0, 0.0],
        }
    }

    /// Which space this segment's ends live in.
    pub fn space(&self) -> LineSpace {
        if self.params[1] > 0.5 { LineSpace::Screen } else { LineSpace::World }
    }
}

/// `GlyphIn` in `shaders/text.wgsl`: one glyph of text, a screen rectangle of atlas texels
/// (`crate::render::text`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct GlyphInstance {
    /// Left, top, right, bottom (px from the viewport's top-left corner).
    pub rect_px: [f32; 4],
    /// The same corners in atlas texels.
    pub texel: [f32; 4],
    /// The letters' colour.
    pub ink: Rgba,
    /// The halo's colour.
    pub halo: Rgba,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layouts_match_the_shaders() {
        // WGSL sizes: Frame 5 vec4 + mat4; InstanceIn 9 vec4 + ... (see shaders/).
        assert_eq!(size_of::<FrameUniforms>(), 64 + 5 * 16);
        assert_eq!(size_of::<MeshInstance>(), 64 + 48 + 16 + 16);
        assert_eq!(size_of::<LineInstance>(), 6 * 16);
        assert_eq!(size_of::<GlyphInstance>(), 4 * 16);
    }

    #[test]
    fn normals_of_a_squashed_mesh_stay_perpendicular() {
        let m = Mat4::from_scale(Vec3::new(4.0, 1.0, 0.25));
        let i = MeshInstance::new(m, [1.0; 4]);
        let n = Mat3::from_cols(
            Vec3::from_slice(&i.normal[0][..3]),
            Vec3::from_slice(&i.normal[1][..3]),
            Vec3::from_slice(&i.normal[2][..3]),
        );
        // A surface tangent (1, 0, -1) of the unit shape maps to (4, 0, -0.25); the normal (1, 0, 1)
        // must stay orthogonal to it.
        let t = Mat3::from_mat4(m) * Vec3::new(1.0, 0.0, -1.0);
        assert!((n * Vec3::new(1.0, 0.0, 1.0)).dot(t).abs() < 1e-5);
    }
}
