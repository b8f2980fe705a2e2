//! Generated unit meshes: a box, a cylinder, a cone and a sphere, with flat or smooth normals.

use bytemuck::{Pod, Zeroable};
use std::f32::consts::TAU;

/// One mesh vertex: position and normal in the model frame.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    /// Position (model units).
    pub position: [f32; 3],
    /// Unit normal.
    pub normal: [f32; 3],
}

/// The meshes the renderer keeps on the GPU.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MeshKind {
    /// The cube [−0.5, 0.5]³.
    Cube,
    /// Radius 1, from z = 0 to z = 1, capped.
    Cylinder,
    /// Base radius 1 at z = 0, apex at z = 1, capped.
    Cone,
    /// Radius 1 about the origin.
    Sphere,
}

impl MeshKind {
    /// Every mesh, in buffer order.
    pub const ALL: [MeshKind; 4] = [MeshKind::Cube, MeshKind::Cylinder, MeshKind::Cone, MeshKind::Sphere];
}

/// Triangle-list geometry of one mesh.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    /// Vertices.
    pub vertices: Vec<Vertex>,
    /// Counter-clockwise triangles, three indices each.
    pub indices: Vec<u32>,
}

impl MeshData {
    fn push(&mut self, position: [f32; 3], normal: [f32; 3]) -> u32 {
        let i = self.vertices.len() as u32;
        self.vertices.push(Vertex { position, normal });
        i
    }

    fn quad(&mut self, corners: [[f32; 3]; 4], normal: [f32; 3]) {
        let i = corners.map(|c| self.push(c, normal));
        self.indices.extend_from_slice(&[i[0], i[1], i[2], i[0], i[2], i[3]]);
    }

    /// The geometry of `kind`.
    pub fn of(kind: MeshKind) -> MeshData {
        match kind {
            MeshKind::Cube => cube(),
            MeshKind::Cylinder => cylinder(32),
            MeshKind::Cone => cone(24),
            MeshKind::Sphere => sphere(16, 24),
        }
    }
}

fn cube() -> MeshData {
    let mut m = MeshData::default();
    let h = 0.5;
    // +x, −x, +y, −y, +z, −z faces, counter-clockwise seen from outside.
    m.quad([[h, -h, -h], [h, h, -h], [h, h, h], [h, -h, h]], [1.0, 0.0, 0.0]);
    m.quad([[-h, h, -h], [-h, -h, -h], [-h, -h, h], [-h, h, h]], [-1.0, 0.0, 0.0]);
    m.quad([[h, h, -h], [-h, h, -h], [-h, h, h], [h, h, h]], [0.0, 1.0, 0.0]);
    m.quad([[-h, -h, -h], [h, -h, -h], [h, -h, h], [-h, -h, h]], [0.0, -1.0, 0.0]);
    m.quad([[-h, -h, h], [h, -h, h], [h, h, h], [-h, h, h]], [0.0, 0.0, 1.0]);
    m.quad([[-h, h, -h], [h, h, -h], [h, -h, -h], [-h, -h, -h]], [0.0, 0.0, -1.0]);
    m
}

fn ring(k: u32, n: u32) -> (f32, f32) {
    let a = TAU * k as f32 / n as f32;
    (a.cos(), a.sin())
}

fn cap(m: &mut MeshData, n: u32, z: f32, up: bool) {
    let normal = [0.0, 0.0, if up { 1.0 } else { -1.0 }];
    let centre = m.push([0.0, 0.0, z], normal);
    let first = m.vertices.len() as u32;
    for k in 0..n {
        let (c, s) = ring(k, n);
        m.push([c, s, z], normal);
    }
    for k in 0..n {
        let (a, b) = (first + k, first + (k + 1) % n);
        if up { m.indices.extend_from_slice(&[centre, a, b]) } else { m.indices.extend_from_slice(&[centre, b, a]) }
    }
}

fn cylinder(n: u32) -> MeshData {
    let mut m = MeshData::default();
    let first = m.vertices.len() as u32;
    for k in 0..n {
        let (c, s) = ring(k, n);
        m.push([c, s, 0.0], [c, s, 0.0]);
        m.push([c, s, 1.0], [c, s, 0.0]);
    }
    for k in 0..n {
        let (a0, a1) = (first + 2 * k, first + 2 * k + 1);
        let (b0, b1) = (first + 2 * ((k + 1) % n), first + 2 * ((k + 1) % n) + 1);
        m.indices.extend_from_slice(&[a0, b0, b1, a0, b1, a1]);
    }
    cap(&mut m, n, 0.0, false);
    cap(&mut m, n, 1.0, true);
    m
}

fn cone(n: u32) -> MeshData {
    let mut m = MeshData::default();
    let slope = std::f32::consts::FRAC_1_SQRT_2;
    for k in 0..n {
        let (c0, s0) = ring(k, n);
        let (c1, s1) = ring(k + 1, n);
        let (cm, sm) = ring(2 * k + 1, 2 * n);
        let a = m.push([c0, s0, 0.0], [c0 * slope, s0 * slope, slope]);
        let b = m.push([c1, s1, 0.0], [c1 * slope, s1 * slope, slope]);
        let apex = m.push([0.0, 0.0, 1.0], [cm * slope, sm * slope, slope]);
        m.indices.extend_from_slice(&[a, b, apex]);
    }
    cap(&mut m, n, 0.0, false);
    m
}

fn sphere(stacks: u32, slices: u32) -> MeshData {
    let mut m = MeshData::default();
    for i in 0..=stacks {
        let polar = std::f32::consts::PI * i as f32 / stacks as f32;
        let (sp, cp) = polar.sin_cos();
        for j in 0..=slices {
            let (c, s) = ring(j, slices);
            let p = [sp * c, sp * s, cp];
            m.push(p, p);
        }
    }
    let row = slices + 1;
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b) = (i * row + j, (i + 1) * row + j);
            m.indices.extend_from_slice(&[a, b, b + 1, a, b + 1, a + 1]);
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn every_triangle_faces_outwards_and_normals_are_unit() {
        for kind in MeshKind::ALL {
            let m = MeshData::of(kind);
            assert!(m.indices.len().is_multiple_of(3) && !m.indices.is_empty());
            let centre = match kind {
                MeshKind::Cube | MeshKind::Sphere => Vec3::ZERO,
                MeshKind::Cylinder => Vec3::new(0.0, 0.0, 0.5),
                MeshKind::Cone => Vec3::new(0.0, 0.0, 0.25),
            };
            for v in &m.vertices {
                assert!((Vec3::from(v.normal).length() - 1.0).abs() < 1e-5, "{kind:?}");
            }
            for t in m.indices.chunks(3) {
                let [a, b, c] = [t[0], t[1], t[2]].map(|i| Vec3::from(m.vertices[i as usize].position));
                let n = (b - a).cross(c - a);
                if n.length() < 1e-5 {
                    continue; // sphere poles
                }
                assert!(n.dot((a + b + c) / 3.0 - centre) > 0.0, "{kind:?}: inward triangle {a} {b} {c}");
            }
        }
    }
}
