//! Scene → what to draw: mesh instances and line segments, computed on the CPU without a GPU,
//! so the picture's content can be tested directly.
//!
//! Draw order (one pass): opaque meshes, the background where they left the far plane, world lines (grid, trajectories, drop line,
//! target), translucent meshes back to front (rotor discs, shadow), then overlay text.
//!
//! This file holds the list itself and the frame's assembly; the parts live beside it:
//! `vehicle.rs` (body, dome, arms, rotors, thrust arrows and sleeves, the ghosts' tints),
//! `overlay.rs` (caption, labels, key) and `world.rs` (ground, grid, trails, paths, axes,
//! shadows and drop lines).

mod overlay;
mod vehicle;
mod world;

use glam::{Mat4, Vec2, Vec3};

use super::camera::Camera;
use super::gpu_types::{LineInstance, MeshInstance};
use super::mesh::MeshKind;
use super::palette::Rgba;
use super::scene::Scene;
use super::text::{self as font, TextRun};
use overlay::{altitude_label, ghost_label, key_layout, legend, rotor_numbers};
use vehicle::{Look, vehicle};
use world::{ghost_trail, grid, ground, trajectories};

/// Everything one frame draws, grouped by pipeline.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DrawList {
    /// Opaque instances per mesh, indexed like [`MeshKind::ALL`].
    pub opaque: [Vec<MeshInstance>; 4],
    /// Translucent instances per mesh, back to front within each mesh.
    pub translucent: [Vec<MeshInstance>; 4],
    /// Depth-tested, blended segments.
    pub world_lines: Vec<LineInstance>,
    /// Screen lines over everything: the key's swatches, the ghosts' underlines.
    pub overlay_lines: Vec<LineInstance>,
    /// Text over everything: the caption, the key's names and the labels (`super::text`).
    pub overlay_text: Vec<TextRun>,
}

/// A rotor whose thrust swung by more than this fraction of hover thrust over the scene's
/// thrust range gets a chattering sleeve on its arrow (tanh flight stays under 1 %, sign
/// switching swings by 100 % or more).
pub const THRUST_BAND_MIN: f32 = 0.05;

fn slot(kind: MeshKind) -> usize {
    MeshKind::ALL.iter().position(|k| *k == kind).unwrap_or(0)
}

/// Pixel sizes of a `height_px` frame: widths and text grow with the frame, 720 px = 1.
fn px_scale(height_px: u32) -> f32 {
    (height_px as f32 / 720.0).max(0.35)
}

/// Frames shorter than this (px) have no key: it would cover the picture.
pub const MIN_LEGEND_HEIGHT_PX: u32 = 240;

impl DrawList {
    fn solid(&mut self, kind: MeshKind, m: Mat4, color: Rgba) {
        self.opaque[slot(kind)].push(MeshInstance::new(m, color));
    }

    fn clear(&mut self, kind: MeshKind, m: Mat4, color: Rgba) {
        self.translucent[slot(kind)].push(MeshInstance::new(m, color));
    }

    /// The mesh instances of all kinds, opaque then translucent (for tests).
    pub fn instance_count(&self) -> usize {
        self.opaque.iter().chain(&self.translucent).map(Vec::len).sum()
    }
}

/// Build the draw list of `scene` seen by `camera` in a `width × height` frame.
pub fn build(scene: &Scene, camera: &Camera, width: u32, height: u32) -> DrawList {
    let mut list = DrawList::default();
    let text_scale = if scene.text_scale.is_finite() { scene.text_scale.clamp(0.25, 4.0) } else { 1.0 };
    let s = px_scale(height) * text_scale;
    let cap = (15.0 * s).max(6.0);
    // The caption's lines: the scene's, then the ghosts' note.
    let caption: Vec<&str> = scene.caption.iter().map(String::as_str).chain(scene.ghost_note.as_deref()).collect();
    // Screen boxes (min, max px) of the caption and the key: grid labels keep out of them.
    let caption_w = caption.iter().map(|l| font::width_px(l, cap)).fold(0.0, f32::max);
    let mut reserved =
        vec![(Vec2::ZERO, Vec2::new(24.0 * s + caption_w, 12.0 * s + (caption.len() as f32 * 1.7 + 0.8) * cap))];
    let key = (scene.show_legend && height >= MIN_LEGEND_HEIGHT_PX).then(|| key_layout(scene, width, height, s));
    if let Some(key) = &key {
        reserved.push(key.box_px);
    }
    ground(&mut list, scene);
    grid(&mut list, scene, camera, (width, height), s, &reserved);
    trajectories(&mut list, scene, s);
    for ghost in &scene.ghosts {
        ghost_trail(&mut list, scene, ghost, s);
        if let Some(v) = &ghost.vehicle {
            vehicle(&mut list, scene, v, s, &Look::ghost(&ghost.key, ghost.lost));
            if scene.show_labels {
                ghost_label(&mut list, scene, (v, ghost), camera, (width, height), s, &reserved);
            }
        }
    }
    if let Some(v) = &scene.vehicle {
        let look = scene.primary_key.as_ref().map_or_else(Look::plain, Look::primary);
        vehicle(&mut list, scene, v, s, &look);
        if scene.show_labels {
            rotor_numbers(&mut list, v, camera, (width, height), s);
            altitude_label(&mut list, v, camera, (width, height), s);
        }
    }
    // Every translucent instance, the ghosts' included, is sorted here: back to front.
    let eye = camera.eye_m();
    for group in &mut list.translucent {
        let depth = |i: &MeshInstance| eye.distance(Vec3::from_slice(&i.model[3][..3]));
        group.sort_by(|a, b| depth(b).total_cmp(&depth(a)));
    }
    for (k, line) in caption.iter().enumerate() {
        list.caption_line(Vec2::new(12.0 * s, 12.0 * s + cap + k as f32 * 1.7 * cap), line, cap);
    }
    if let Some(key) = &key {
        legend(&mut list, key);
    }
    list
}

#[cfg(test)]
mod fixtures {
    //! Scenes the unit tests of every part share.

    use glam::{Quat, Vec3};

    use crate::render::palette;
    use crate::render::scene::{GhostView, RotorView, Scene, TrailPoint, VehicleKey, VehicleView};

    use super::Rgba;

    pub(super) fn vehicle_at(p: Vec3) -> VehicleView {
        let rotor = |x: f32, y: f32, sense: f32| RotorView {
            hub_body_m: Vec3::new(x, y, 0.0),
            spin_sense: sense,
            blade_angle_rad: 0.3,
            speed_radps: 400.0,
            effectiveness: 1.0,
            thrust_n: 5.0,
            thrust_range_n: [5.0, 5.0],
        };
        VehicleView {
            position_m: p,
            world_from_body: Quat::IDENTITY,
            arm_m: 0.24,
            rotor_radius_m: 0.11,
            hover_thrust_n: 5.0,
            rotors: [rotor(-0.24, 0.0, 1.0), rotor(0.0, 0.24, -1.0), rotor(0.24, 0.0, 1.0), rotor(0.0, -0.24, -1.0)],
        }
    }

    pub(super) fn key(i: usize, label: &str) -> VehicleKey {
        VehicleKey { colour: palette::vehicle(i), label: label.into() }
    }

    pub(super) fn ghost(i: usize, label: &str, p: Vec3, lost: bool) -> GhostView {
        let trail = (0..=10)
            .map(|k| TrailPoint { position_m: p + Vec3::new(k as f32 * 0.1 - 1.0, 0.0, 0.0), age_s: (10 - k) as f32 })
            .collect();
        GhostView { vehicle: Some(vehicle_at(p)), trail, key: key(i, label), lost }
    }

    /// A primary vehicle and two ghosts, one of them lost.
    pub(super) fn ghost_scene() -> Scene {
        Scene {
            vehicle: Some(vehicle_at(Vec3::new(0.0, 0.0, 1.0))),
            primary_key: Some(key(0, "ABFTSMC")),
            ghosts: vec![
                ghost(1, "NFTSMC", Vec3::new(0.0, 1.0, 1.0), false),
                ghost(2, "SMC lost at 3.2 s", Vec3::new(0.0, -1.0, 0.5), true),
            ],
            ghost_note: Some("ghosts drawn 1 m apart across the path".into()),
            ..Scene::default()
        }
    }

    pub(super) fn rgb(c: Rgba) -> [f32; 3] {
        [c[0], c[1], c[2]]
    }
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::fixtures::{ghost, ghost_scene, key, rgb, vehicle_at};
    use super::overlay::key_layout;
    use super::*;
    use crate::render::palette;
    use crate::render::scene::TrailPoint;

    #[test]
    fn ghosts_add_meshes_like_the_primary_and_their_translucent_parts_are_sorted() {
        let cam = Camera::default();
        let scene = ghost_scene();
        let list = build(&scene, &cam, 640, 480);
        // The ground plate, then per vehicle 3 body parts, 6 per rotor and a shadow.
        assert_eq!(list.instance_count(), 1 + 3 * (3 + 4 * 6 + 1));
        // The tinted bodies: each vehicle's box in its colour (the lost one greyed, so not).
        let boxes: Vec<_> = list.opaque[slot(MeshKind::Cube)].iter().map(|i| rgb(i.color)).collect();
        assert!(boxes.contains(&rgb(palette::vehicle(0))) && boxes.contains(&rgb(palette::vehicle(1))));
        assert!(!boxes.contains(&rgb(palette::vehicle(2))) && !boxes.contains(&rgb(palette::body())));
        let eye = cam.eye_m();
        for group in &list.translucent {
            let d: Vec<_> = group.iter().map(|i| eye.distance(Vec3::from_slice(&i.model[3][..3]))).collect();
            assert!(d.windows(2).all(|w| w[0] >= w[1]), "not back to front: {d:?}");
        }
        // Twelve discs and three shadows, all in one sorted list.
        assert_eq!(list.translucent[slot(MeshKind::Cylinder)].len(), 3 * 5);
    }

    #[test]
    fn without_a_primary_key_or_ghosts_the_picture_is_the_plain_one() {
        let cam = Camera::default();
        let v = vehicle_at(Vec3::new(0.0, 0.0, 1.0));
        let trail = vec![
            TrailPoint { position_m: Vec3::ZERO, age_s: 1.0 },
            TrailPoint { position_m: Vec3::new(1.0, 0.0, 1.0), age_s: 0.0 },
        ];
        let plain = Scene { vehicle: Some(v), trail, caption: vec!["t = 1 s".into()], ..Scene::default() };
        let list = build(&plain, &cam, 640, 480);
        assert_eq!(list.instance_count(), 1 + 3 + 4 * 6 + 1);
        assert_eq!(list.opaque[slot(MeshKind::Cube)][1].color, palette::body());
        assert_eq!(list.opaque[slot(MeshKind::Sphere)][0].color, palette::arm());
        assert!(list.world_lines.iter().any(|l| rgb(l.color_b) == rgb(palette::trail())));
        // The key is the plain one.
        let layout = key_layout(&plain, 640, 480, px_scale(480));
        assert_eq!(layout.rows.len(), 1);
        assert_eq!(layout.box_px.1.x, 420.0 * px_scale(480));
        // A primary key changes colours only; ghosts without a vehicle add their trail alone.
        let keyed = build(&Scene { primary_key: Some(key(0, "A")), ..plain.clone() }, &cam, 640, 480);
        assert_eq!(keyed.instance_count(), list.instance_count());
        assert_eq!(keyed.world_lines.len(), list.world_lines.len());
        let mut trail_only = ghost(1, "B", Vec3::Z, false);
        trail_only.vehicle = None;
        let with_ghost = build(&Scene { ghosts: vec![trail_only], ..plain }, &cam, 640, 480);
        assert_eq!(with_ghost.instance_count(), list.instance_count());
        assert_eq!(with_ghost.world_lines.len(), list.world_lines.len() + 10);
    }
}
