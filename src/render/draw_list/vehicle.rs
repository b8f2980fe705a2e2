//! A vehicle's meshes: the body and its dome, the arms, the motors, blades and rotor discs, the
//! thrust arrows and their chattering sleeves, and the look that tints a vehicle in its key
//! colour when ghosts fly.

use glam::{Mat4, Quat, Vec3};

use super::world::{body_axes, depth_cues};
use super::{DrawList, THRUST_BAND_MIN};
use crate::render::mesh::MeshKind;
use crate::render::palette::{self, Rgba};
use crate::render::scene::{RotorView, Scene, VehicleKey, VehicleView};

/// A cylinder (or cone) of `radius` from `from` to `to`.
pub(super) fn along(from: Vec3, to: Vec3, radius: f32) -> Option<Mat4> {
    let d = to - from;
    let len = d.length();
    (len > 1e-6).then(|| {
        Mat4::from_scale_rotation_translation(
            Vec3::new(radius, radius, len),
            Quat::from_rotation_arc(Vec3::Z, d / len),
            from,
        )
    })
}

/// An arrow from `from` to `to` with a cone head.
pub(super) fn arrow(list: &mut DrawList, from: Vec3, to: Vec3, shaft_radius: f32, color: Rgba) {
    let d = to - from;
    let len = d.length();
    if len < 1e-4 {
        return;
    }
    let head = (shaft_radius * 5.0).min(0.45 * len);
    let neck = to - d / len * head;
    if let Some(m) = along(from, neck, shaft_radius) {
        list.solid(MeshKind::Cylinder, m, color);
    }
    if let Some(m) = along(neck, to, shaft_radius * 2.6) {
        list.solid(MeshKind::Cone, m, color);
    }
}

/// How one vehicle is painted: the plain look, or tinted in its key colour when several fly
/// (issue 6), faded towards grey once lost.
#[derive(Clone, Copy, Debug)]
pub(super) struct Look {
    /// The flat box of the body.
    pub(super) body: Rgba,
    /// The dome on the body.
    pub(super) dome: Rgba,
    /// The side and rear arms (the front one stays white: the heading cue).
    pub(super) arm: Rgba,
    /// How far every colour is mixed towards [`palette::lost`] (0: not at all).
    pub(super) fade: f32,
    /// Alpha of the rotor discs relative to the plain look's.
    pub(super) disc_alpha: f32,
    /// The shadow disc.
    pub(super) shadow: Rgba,
    /// The drop line.
    pub(super) drop: Rgba,
    /// Draw the body axes when the scene asks (the primary vehicle only).
    pub(super) axes: bool,
}

impl Look {
    /// The single vehicle as it has always looked.
    pub(super) fn plain() -> Look {
        Look {
            body: palette::body(),
            dome: palette::arm(),
            arm: palette::arm(),
            fade: 0.0,
            disc_alpha: 1.0,
            shadow: palette::shadow(),
            drop: palette::with_alpha(palette::arm(), 0.8),
            axes: true,
        }
    }

    /// The primary vehicle when ghosts fly: body and dome in its colour.
    pub(super) fn primary(key: &VehicleKey) -> Look {
        Look { body: key.colour, dome: dome_of(key.colour), arm: arm_of(key.colour), ..Look::plain() }
    }

    /// A ghost: tinted like the primary, a lighter shadow, a drop line in its colour; greyed
    /// and with fainter discs once lost.
    pub(super) fn ghost(key: &VehicleKey, lost: bool) -> Look {
        let drop = palette::with_alpha(palette::mix(key.colour, palette::arm(), 0.35), 0.7);
        let look = Look {
            body: key.colour,
            dome: dome_of(key.colour),
            arm: arm_of(key.colour),
            shadow: palette::ghost_shadow(),
            drop,
            axes: false,
            ..Look::plain()
        };
        if lost { Look { fade: palette::LOST_FADE, disc_alpha: 0.45, ..look } } else { look }
    }

    /// `c` as this look paints it: mixed towards grey by the fade, its alpha kept.
    pub(super) fn paint(&self, c: Rgba) -> Rgba {
        if self.fade > 0.0 { palette::mix(c, palette::with_alpha(palette::lost(), c[3]), self.fade) } else { c }
    }
}

/// The arms of a tinted vehicle: its colour a little dulled, so that the vehicle reads as its
/// colour from afar while the box stays the strongest.
fn arm_of(colour: Rgba) -> Rgba {
    palette::mix(colour, palette::arm(), 0.25)
}

/// The dome of a tinted body: its colour lightened, so the body reads as one shape from above.
fn dome_of(colour: Rgba) -> Rgba {
    palette::mix(colour, palette::nose(), 0.35)
}

/// One vehicle's meshes in `look`, then its body axes and its depth cues (in `world.rs`).
pub(super) fn vehicle(list: &mut DrawList, scene: &Scene, v: &VehicleView, s: f32, look: &Look) {
    let l = v.arm_m.max(1e-3);
    let world_from_body = Mat4::from_rotation_translation(v.world_from_body, v.position_m);
    let to_world = |p: Vec3| world_from_body.transform_point3(p);
    let body_z = v.world_from_body * Vec3::Z;
    let place =
        |scale: Vec3, rot: Quat, at: Vec3| world_from_body * Mat4::from_scale_rotation_translation(scale, rot, at);

    // Body: a flat box with a dome, and a white nose cone on top pointing forward (+x).
    list.solid(
        MeshKind::Cube,
        place(Vec3::new(0.5 * l, 0.42 * l, 0.16 * l), Quat::IDENTITY, Vec3::ZERO),
        look.paint(look.body),
    );
    list.solid(
        MeshKind::Sphere,
        place(Vec3::new(0.2 * l, 0.17 * l, 0.1 * l), Quat::IDENTITY, Vec3::new(0.0, 0.0, 0.08 * l)),
        look.paint(look.dome),
    );
    let nose_rot = Quat::from_rotation_arc(Vec3::Z, Vec3::X);
    list.solid(
        MeshKind::Cone,
        place(Vec3::new(0.09 * l, 0.09 * l, 0.38 * l), nose_rot, Vec3::new(0.12 * l, 0.0, 0.1 * l)),
        look.paint(palette::nose()),
    );

    for r in &v.rotors {
        let hub = r.hub_body_m;
        let out = Vec3::new(hub.x, hub.y, 0.0).normalize_or(Vec3::X);
        let colour = look.paint(palette::effectiveness(r.effectiveness));
        // Arm from the body to the motor.
        let yaw = Quat::from_rotation_z(out.y.atan2(out.x));
        // The front arm (+x) is white like the nose, so the heading reads from any side.
        let arm_colour = look.paint(if hub.x > 0.5 * hub.length() { palette::nose() } else { look.arm });
        list.solid(MeshKind::Cube, place(Vec3::new(hub.length(), 0.07 * l, 0.05 * l), yaw, hub * 0.5), arm_colour);
        // Motor housing, in the rotor's effectiveness colour.
        list.solid(
            MeshKind::Cylinder,
            place(Vec3::new(0.085 * l, 0.085 * l, 0.16 * l), Quat::IDENTITY, hub - Vec3::Z * 0.04 * l),
            colour,
        );
        let disc_z = hub + Vec3::Z * 0.13 * l;
        // Two blades at the integrated angle.
        let blade_rot = Quat::from_rotation_z(r.blade_angle_rad);
        list.solid(
            MeshKind::Cube,
            place(Vec3::new(1.9 * v.rotor_radius_m, 0.1 * v.rotor_radius_m, 0.012 * l), blade_rot, disc_z),
            look.paint(palette::blade()),
        );
        // The blurred disc: more opaque the faster it spins, always tinted by l.
        let spin = (r.speed_radps.abs() / 300.0).clamp(0.0, 1.0);
        list.clear(
            MeshKind::Cylinder,
            place(Vec3::new(v.rotor_radius_m, v.rotor_radius_m, 0.01 * l), Quat::IDENTITY, disc_z),
            palette::with_alpha(colour, (0.3 + 0.35 * spin) * look.disc_alpha),
        );
        if scene.show_thrust && v.hover_thrust_n > 0.0 && r.thrust_n.is_finite() && r.thrust_n > 0.0 {
            // 0.8 arm at hover thrust, at most two arms (a rotor at Ω_max after a failure).
            let len_of = |thrust_n: f32| (0.8 * thrust_n.max(0.0) / v.hover_thrust_n).min(2.0) * l;
            let len = len_of(r.thrust_n);
            let base = to_world(disc_z + Vec3::Z * 0.02 * l);
            arrow(list, base, base + body_z * len, 0.018 * l, look.paint(palette::thrust()));
            // Chattering: the thrust swung over the last tens of milliseconds by more than
            // THRUST_BAND_MIN of hover thrust. A translucent sleeve from the least to the
            // greatest length shows the swing that one frame's arrow cannot.
            let [lo, hi] = r.thrust_range_n;
            if swings(v, r) {
                let (a, b) = (base + body_z * len_of(lo), base + body_z * len_of(hi));
                if let Some(m) = along(a, b, 0.06 * l) {
                    list.clear(MeshKind::Cylinder, m, palette::with_alpha(look.paint(palette::thrust()), 0.35));
                }
            }
        }
    }

    body_axes(list, scene, v, s, look);
    depth_cues(list, v, s, look);
}

/// Whether rotor `r` of `v` swung enough to get a sleeve: by more than [`THRUST_BAND_MIN`] of
/// hover thrust over its thrust range.
pub(super) fn swings(v: &VehicleView, r: &RotorView) -> bool {
    let [lo, hi] = r.thrust_range_n;
    lo.is_finite() && hi.is_finite() && hi - lo > THRUST_BAND_MIN * v.hover_thrust_n
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::super::fixtures::{ghost_scene, vehicle_at};
    use super::super::{DrawList, build, slot};
    use super::*;
    use crate::render::camera::Camera;

    #[test]
    fn a_vehicle_adds_meshes_and_labels() {
        let cam = Camera::default();
        let empty = build(&Scene::default(), &cam, 256, 192);
        assert_eq!(empty.instance_count(), 1, "the ground plate");
        let scene = Scene { vehicle: Some(vehicle_at(Vec3::new(0.0, 0.0, 1.0))), ..Scene::default() };
        let full = build(&scene, &cam, 256, 192);
        // body, dome, nose; per rotor arm, motor, blades, disc, thrust shaft + head; shadow.
        assert_eq!(full.instance_count(), 1 + 3 + 4 * 6 + 1);
        // The rotor numbers.
        for k in ["1", "2", "3", "4"] {
            assert!(full.overlay_text.iter().any(|t| t.text == k), "no rotor label {k}");
        }
        assert!(full.overlay_text.len() >= empty.overlay_text.len() + 4);
    }

    #[test]
    fn thrust_arrows_follow_the_flag_and_the_thrust() {
        let cam = Camera::default();
        let mut v = vehicle_at(Vec3::Z);
        v.rotors[0].thrust_n = 0.0;
        let on = build(&Scene { vehicle: Some(v), ..Scene::default() }, &cam, 256, 192);
        let off = build(&Scene { vehicle: Some(v), show_thrust: false, ..Scene::default() }, &cam, 256, 192);
        assert_eq!(on.instance_count() - off.instance_count(), 3 * 2);
    }

    #[test]
    fn a_thrust_that_swung_gets_a_sleeve_and_a_steady_one_none() {
        let cam = Camera::default();
        let mut v = vehicle_at(Vec3::Z);
        let clear = |l: &DrawList| l.translucent.iter().map(Vec::len).sum::<usize>();
        let steady = build(&Scene { vehicle: Some(v), ..Scene::default() }, &cam, 256, 192);
        // A swing under THRUST_BAND_MIN of hover thrust is not chattering worth a sleeve.
        v.rotors[1].thrust_range_n = [4.9, 5.1];
        let small = build(&Scene { vehicle: Some(v), ..Scene::default() }, &cam, 256, 192);
        v.rotors[1].thrust_range_n = [1.0, 9.0];
        let swung = build(&Scene { vehicle: Some(v), ..Scene::default() }, &cam, 256, 192);
        assert_eq!(clear(&small), clear(&steady));
        assert_eq!(clear(&swung), clear(&steady) + 1);
        let no_thrust = build(&Scene { vehicle: Some(v), show_thrust: false, ..Scene::default() }, &cam, 256, 192);
        assert_eq!(clear(&no_thrust) + 1, clear(&swung));
    }

    #[test]
    fn a_lost_ghost_is_greyed_and_its_discs_fainter() {
        let cam = Camera::default();
        let mut scene = ghost_scene();
        scene.ghosts.truncate(1);
        scene.vehicle = None;
        scene.primary_key = None;
        let flying = build(&scene, &cam, 640, 480);
        scene.ghosts[0].lost = true;
        let lost = build(&scene, &cam, 640, 480);
        let saturation = |c: Rgba| c[0].max(c[1]).max(c[2]) - c[0].min(c[1]).min(c[2]);
        let body = |l: &DrawList| l.opaque[slot(MeshKind::Cube)][1].color;
        assert!(saturation(body(&lost)) < 0.5 * saturation(body(&flying)));
        let max_disc_alpha =
            |l: &DrawList| l.translucent[slot(MeshKind::Cylinder)].iter().map(|i| i.color[3]).fold(0.0, f32::max);
        assert!(max_disc_alpha(&lost) < 0.6 * max_disc_alpha(&flying));
    }
}
