//! The world around the vehicles: the ground plate and grid with its scale labels, the flown
//! trails, the desired path and the target, and each vehicle's body axes, shadow and drop line.

use glam::{Mat4, Quat, Vec2, Vec3};

use super::vehicle::{Look, arrow};
use super::{DrawList, slot};
use crate::render::camera::Camera;
use crate::render::gpu_types::{LineInstance, MeshInstance};
use crate::render::mesh::MeshKind;
use crate::render::palette::{self, Rgba};
use crate::render::scene::{GhostView, Scene, TrailPoint, VehicleView};
use crate::render::text as font;

/// A light ground plate under the grid, just below z = 0 so the grid lines stay on top; it
/// reaches well past the grid so that no view shows sky below the horizon.
pub(super) fn ground(list: &mut DrawList, scene: &Scene) {
    let g = &scene.grid;
    let side = 2.0 * (3.0 * g.half_extent_m).max(30.0);
    if !side.is_finite() || !g.center_m.is_finite() {
        return;
    }
    let m = Mat4::from_scale_rotation_translation(
        Vec3::new(side, side, 0.01),
        Quat::IDENTITY,
        Vec3::new(g.center_m.x, g.center_m.y, -0.025),
    );
    list.opaque[slot(MeshKind::Cube)].push(MeshInstance::new(m, palette::ground()).unlit(0.7));
}

/// Scale labels along one edge, each dropped where it would crowd the last one drawn on screen.
struct LabelRow<'a> {
    camera: &'a Camera,
    reserved: &'a [(Vec2, Vec2)],
    size: (u32, u32),
    cap: f32,
    last_px: Option<Vec2>,
    last_width_px: f32,
}

impl LabelRow<'_> {
    fn place(&mut self, list: &mut DrawList, anchor: Vec3, text: &str, offset: Vec2) {
        let Some(p) = self.camera.project_px(anchor, self.size.0, self.size.1) else { return };
        let p = p + Vec2::new(offset.x, -offset.y);
        let width = font::width_px(text, self.cap);
        let half = Vec2::new(0.5 * width, 0.5 * self.cap);
        if self
            .reserved
            .iter()
            .any(|(lo, hi)| p.x + half.x > lo.x && p.x - half.x < hi.x && p.y + half.y > lo.y && p.y - half.y < hi.y)
        {
            return;
        }
        if let Some(q) = self.last_px
            && p.distance(q) < 0.5 * (width + self.last_width_px) + self.cap
        {
            return;
        }
        list.label(anchor, text, self.cap, offset);
        self.last_px = Some(p);
        self.last_width_px = width;
    }
}

/// The ground grid, its scale labels along two edges (clear of `reserved`) and the axes' names.
pub(super) fn grid(
    list: &mut DrawList,
    scene: &Scene,
    camera: &Camera,
    size: (u32, u32),
    s: f32,
    reserved: &[(Vec2, Vec2)],
) {
    let g = &scene.grid;
    if !g.center_m.is_finite() || !g.half_extent_m.is_finite() {
        return;
    }
    let step = if g.spacing_m.is_finite() && g.spacing_m > 0.0 { g.spacing_m } else { 1.0 };
    // At most 200 lines a side, whatever the scene asks.
    let half = g.half_extent_m.clamp(step, 100.0 * step);
    let (minor, major) = palette::grid();
    let n_lo = ((g.center_m.x - half) / step).floor() as i64;
    let n_hi = ((g.center_m.x + half) / step).ceil() as i64;
    let m_lo = ((g.center_m.y - half) / step).floor() as i64;
    let m_hi = ((g.center_m.y + half) / step).ceil() as i64;
    let (x0, x1) = (n_lo as f32 * step, n_hi as f32 * step);
    let (y0, y1) = (m_lo as f32 * step, m_hi as f32 * step);
    let label_x = if g.labels_at_m.x.is_finite() { g.labels_at_m.x.clamp(x0, x1) } else { x0 };
    let label_y = if g.labels_at_m.y.is_finite() { g.labels_at_m.y.clamp(y0, y1) } else { y0 };
    let cap = (11.0 * s).max(6.0);
    let line = |list: &mut DrawList, a: Vec3, b: Vec3, k: i64| {
        let (c, w) = if k % 5 == 0 { (major, 1.6 * s) } else { (minor, 1.0 * s) };
        list.world_lines.push(LineInstance::world(a, b, w.max(1.0), c, c));
    };
    let mut row = LabelRow { camera, reserved, size, cap, last_px: None, last_width_px: 0.0 };
    for n in n_lo..=n_hi {
        let x = n as f32 * step;
        line(list, Vec3::new(x, y0, 0.0), Vec3::new(x, y1, 0.0), n);
        if scene.show_labels {
            row.place(list, Vec3::new(x, label_y, 0.0), &fmt_m(x), Vec2::new(0.0, -1.3 * cap));
        }
    }
    if scene.show_labels {
        row.place(list, Vec3::new(x1 + step, label_y, 0.0), "x (m)", Vec2::new(0.0, -1.3 * cap));
    }
    let mut row = LabelRow { camera, reserved, size, cap, last_px: None, last_width_px: 0.0 };
    for m in m_lo..=m_hi {
        let y = m as f32 * step;
        line(list, Vec3::new(x0, y, 0.0), Vec3::new(x1, y, 0.0), m);
        if scene.show_labels && y != label_y {
            let text = fmt_m(y);
            let dx = 0.5 * font::width_px(&text, cap) + cap;
            row.place(list, Vec3::new(label_x, y, 0.0), &text, Vec2::new(-dx, 0.0));
        }
    }
    if scene.show_labels {
        let dx = 0.5 * font::width_px("y (m)", cap) + cap;
        row.place(list, Vec3::new(label_x, y1 + step, 0.0), "y (m)", Vec2::new(-dx, 0.0));
    }
}

/// A grid coordinate as written on the grid: whole metres without decimals.
fn fmt_m(v: f32) -> String {
    let r = (v * 100.0).round() / 100.0;
    if r == r.trunc() { format!("{}", r as i64) } else { format!("{r}") }
}

/// A flown trail in `colour`, fading out with age over `fade_s`.
fn trail_lines(list: &mut DrawList, trail: &[TrailPoint], fade_s: f32, colour: Rgba, width_px: f32) {
    let fade = fade_s.max(1e-3);
    for pair in trail.windows(2) {
        let alpha = |age: f32| (1.0 - age / fade).clamp(0.0, 1.0);
        let (a, b) = (pair[0], pair[1]);
        if alpha(a.age_s) <= 0.0 && alpha(b.age_s) <= 0.0 {
            continue;
        }
        list.world_lines.push(LineInstance::world(
            a.position_m,
            b.position_m,
            width_px,
            palette::with_alpha(colour, alpha(a.age_s)),
            palette::with_alpha(colour, alpha(b.age_s)),
        ));
    }
}

/// A ghost's trail in its colour (greyed once lost), a little thinner than the primary's.
pub(super) fn ghost_trail(list: &mut DrawList, scene: &Scene, ghost: &GhostView, s: f32) {
    let colour = Look::ghost(&ghost.key, ghost.lost).paint(ghost.key.colour);
    trail_lines(list, &ghost.trail, scene.trail_fade_s, colour, (2.2 * s).max(1.5));
}

/// The primary's trail, the desired path behind and ahead, and the target marker.
pub(super) fn trajectories(list: &mut DrawList, scene: &Scene, s: f32) {
    let trail = scene.primary_key.as_ref().map_or_else(palette::trail, |k| k.colour);
    trail_lines(list, &scene.trail, scene.trail_fade_s, trail, (2.6 * s).max(1.5));
    let desired = palette::desired();
    let behind = palette::with_alpha(desired, 0.55);
    for pair in scene.desired_behind_m.windows(2) {
        list.world_lines.push(LineInstance::world(pair[0], pair[1], (2.2 * s).max(1.0), behind, behind));
    }
    for pair in scene.desired_ahead_m.windows(2) {
        list.world_lines.push(LineInstance::world(pair[0], pair[1], (3.4 * s).max(1.5), desired, desired));
    }
    if let Some(t) = scene.target_m {
        let r = (9.0 * s).max(5.0);
        let corners = [Vec2::new(r, 0.0), Vec2::new(0.0, r), Vec2::new(-r, 0.0), Vec2::new(0.0, -r)];
        for k in 0..4 {
            let (a, b) = (corners[k], corners[(k + 1) % 4]);
            list.world_lines.push(LineInstance::anchored(t, a, b, (2.6 * s).max(1.5), desired));
        }
        let dot = 0.35 * r;
        list.world_lines.push(LineInstance::anchored(t, Vec2::new(-dot, 0.0), Vec2::new(dot, 0.0), 2.0 * dot, desired));
    }
}

/// The body axes X, Y, Z as arrows, named when labels are on (when the scene and `look` ask).
pub(super) fn body_axes(list: &mut DrawList, scene: &Scene, v: &VehicleView, s: f32, look: &Look) {
    let l = v.arm_m.max(1e-3);
    let world_from_body = Mat4::from_rotation_translation(v.world_from_body, v.position_m);
    let to_world = |p: Vec3| world_from_body.transform_point3(p);
    if scene.show_body_axes && look.axes {
        let [cx, cy, cz] = palette::axes();
        for (axis, colour, name) in [(Vec3::X, cx, "X"), (Vec3::Y, cy, "Y"), (Vec3::Z, cz, "Z")] {
            let tip = to_world(axis * 1.7 * l);
            arrow(list, v.position_m, tip, 0.02 * l, colour);
            if scene.show_labels {
                list.label(tip + (tip - v.position_m) * 0.12, name, (12.0 * s).max(7.0), Vec2::ZERO);
            }
        }
    }
}

/// Depth cues under a vehicle in flight: its shadow on the ground and a dashed drop line.
pub(super) fn depth_cues(list: &mut DrawList, v: &VehicleView, s: f32, look: &Look) {
    let l = v.arm_m.max(1e-3);
    // Depth cues: a soft shadow straight below and a dashed drop line.
    let p = v.position_m;
    if p.z > 0.0 && p.is_finite() {
        let r = 0.8 * (l + v.rotor_radius_m);
        list.clear(
            MeshKind::Cylinder,
            Mat4::from_scale_rotation_translation(Vec3::new(r, r, 0.001), Quat::IDENTITY, Vec3::new(p.x, p.y, 0.002)),
            look.shadow,
        );
        let dash = 0.08f32.max(p.z / 60.0);
        let drop = look.paint(look.drop);
        let mut z = p.z - 0.6 * l;
        while z > 0.0 {
            let z1 = (z - dash).max(0.0);
            list.world_lines.push(LineInstance::world(
                Vec3::new(p.x, p.y, z),
                Vec3::new(p.x, p.y, z1),
                (1.5 * s).max(1.0),
                drop,
                drop,
            ));
            z -= 2.0 * dash;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::build;
    use super::super::fixtures::{ghost_scene, key, rgb};
    use super::*;

    #[test]
    fn the_trail_fades_with_age_and_ends_transparent() {
        let pts: Vec<_> = (0..=10)
            .map(|k| TrailPoint { position_m: Vec3::new(k as f32, 0.0, 1.0), age_s: (10 - k) as f32 })
            .collect();
        let scene = Scene { trail: pts, trail_fade_s: 5.0, show_labels: false, show_legend: false, ..Scene::default() };
        let list = build(&scene, &Camera::default(), 256, 192);
        let trail: Vec<_> = list.world_lines.iter().filter(|l| l.a[2] == 1.0).collect();
        // Segments wholly older than the fade time are dropped; alpha rises towards the newest.
        assert_eq!(trail.len(), 5);
        assert!(trail.windows(2).all(|w| w[1].color_b[3] > w[0].color_b[3]));
        assert_eq!(trail.last().map(|l| l.color_b[3]), Some(1.0));
    }

    #[test]
    fn trails_carry_their_vehicles_colours() {
        let scene = Scene { show_labels: false, show_legend: false, ..ghost_scene() };
        let list = build(&scene, &Camera::default(), 640, 480);
        let coloured = |c: Rgba| list.world_lines.iter().filter(|l| rgb(l.color_b) == rgb(c)).count();
        // Ghost 1's ten segments (and its drop line is not exactly its colour).
        assert_eq!(coloured(palette::vehicle(1)), 10);
        // The lost ghost's trail is greyed like its body.
        assert_eq!(coloured(palette::vehicle(2)), 0);
        assert_eq!(coloured(Look::ghost(&key(2, ""), true).paint(palette::vehicle(2))), 10);
        // The primary's trail (none here) would be in its colour; the plain trail colour is gone.
        let with_trail = Scene {
            trail: (0..=4).map(|k| TrailPoint { position_m: Vec3::splat(k as f32), age_s: 0.0 }).collect(),
            ..scene
        };
        let list = build(&with_trail, &Camera::default(), 640, 480);
        assert_eq!(list.world_lines.iter().filter(|l| rgb(l.color_b) == rgb(palette::vehicle(0))).count(), 4);
        assert!(list.world_lines.iter().all(|l| rgb(l.color_b) != rgb(palette::trail())));
    }

    #[test]
    fn grid_labels_name_metres() {
        assert_eq!(fmt_m(2.0), "2");
        assert_eq!(fmt_m(-0.5), "-0.5");
    }
}
