//! Overlay text, drawn last over everything: the caption, the labels on the picture (ghosts'
//! names, rotor numbers, the altitude) and the key at the bottom-left.

use glam::{Mat4, Vec2, Vec3};

use super::DrawList;
use super::vehicle::{Look, swings};
use crate::render::camera::Camera;
use crate::render::gpu_types::LineInstance;
use crate::render::palette::{self, Rgba};
use crate::render::scene::{GhostView, Scene, VehicleKey, VehicleView};
use crate::render::text::{self as font, Align, TextRun};

impl DrawList {
    /// Text centred on a world point moved by `offset_px` (y up), with a light halo so that it
    /// reads on any background.
    pub(super) fn label(&mut self, anchor: Vec3, text: &str, cap_px: f32, offset_px: Vec2) {
        let (ink, halo) = palette::text();
        self.overlay_text.push(TextRun {
            anchor_m: Some(anchor),
            at_px: offset_px,
            text: text.into(),
            cap_px,
            align: Align::Center,
            ink,
            halo,
        });
    }

    /// Text at a pixel position from the top-left corner (its baseline's left end).
    pub(super) fn caption_line(&mut self, left_baseline_px: Vec2, text: &str, cap_px: f32) {
        let (ink, halo) = palette::text();
        self.overlay_text.push(TextRun {
            anchor_m: None,
            at_px: left_baseline_px,
            text: text.into(),
            cap_px,
            align: Align::Left,
            ink,
            halo,
        });
    }
}

/// A ghost's name just above it on screen, underlined in its colour (greyed once lost); below
/// it where above would run into the caption or the key (`reserved`).
pub(super) fn ghost_label(
    list: &mut DrawList,
    scene: &Scene,
    (v, ghost): (&VehicleView, &GhostView),
    camera: &Camera,
    (w, h): (u32, u32),
    s: f32,
    reserved: &[(Vec2, Vec2)],
) {
    let p = v.position_m;
    if !p.is_finite() {
        return;
    }
    let Some(centre) = camera.project_px(p, w, h) else { return };
    let cap = (13.0 * s).max(7.0);
    // The highest point of the vehicle on screen: disc rims and, when drawn, thrust arrow tips.
    let l = v.arm_m.max(1e-3);
    let world_from_body = Mat4::from_rotation_translation(v.world_from_body, p);
    let (mut top_px, mut bottom_px) = (centre.y, centre.y);
    for r in &v.rotors {
        let disc = r.hub_body_m + Vec3::Z * 0.13 * l;
        let arrow_m = if scene.show_thrust && v.hover_thrust_n > 0.0 && r.thrust_n.is_finite() && r.thrust_n > 0.0 {
            (0.8 * r.thrust_n / v.hover_thrust_n).min(2.0) * l
        } else {
            0.0
        };
        let rr = v.rotor_radius_m;
        for d in [Vec3::X * rr, -Vec3::X * rr, Vec3::Y * rr, -Vec3::Y * rr, Vec3::Z * arrow_m] {
            if let Some(q) = camera.project_px(world_from_body.transform_point3(disc + d), w, h) {
                top_px = top_px.min(q.y);
                // (The arrows point up: the discs' rims are the lowest points.)
                if d != Vec3::Z * arrow_m {
                    bottom_px = bottom_px.max(q.y);
                }
            }
        }
    }
    // At most a third of the frame above the centre (a vehicle seen from very close).
    let mut rise_px = (centre.y - top_px).clamp(0.0, h as f32 / 3.0) + 0.9 * cap;
    let key = &ghost.key;
    let half_w = 0.5 * font::width_px(&key.label, cap) + 0.5 * cap;
    let hits = |rise: f32| {
        let (lo, hi) = (
            Vec2::new(centre.x - half_w, centre.y - rise - 1.2 * cap),
            Vec2::new(centre.x + half_w, centre.y - rise + 0.6 * cap),
        );
        reserved.iter().any(|(a, b)| lo.x < b.x && hi.x > a.x && lo.y < b.y && hi.y > a.y)
    };
    if hits(rise_px) {
        // Just below the vehicle's lowest disc rim (not as far down as its arrows reach up),
        // so that the name stays next to its vehicle; left out where that is taken too.
        let below = -(bottom_px - centre.y).clamp(0.0, h as f32 / 3.0) - 1.4 * cap;
        if hits(below) {
            return;
        }
        rise_px = below;
    }
    list.label(p, &key.label, cap, Vec2::new(0.0, rise_px));
    let half = 0.5 * font::width_px(&key.label, cap);
    let y = rise_px - 0.5 * cap - 0.45 * cap;
    let (_, halo) = palette::text();
    let width = (2.5 * s).max(2.0);
    // In the colour of its key swatch and trail: greyed once lost.
    let underline = Look::ghost(key, ghost.lost).paint(key.colour);
    for (wd, colour) in [(width + 2.0, halo), (width, underline)] {
        list.overlay_lines.push(LineInstance::anchored(p, Vec2::new(-half, y), Vec2::new(half, y), wd, colour));
    }
}

/// The altitude, halfway down the drop line; left out when the line is seen end-on (top view).
pub(super) fn altitude_label(list: &mut DrawList, v: &VehicleView, camera: &Camera, (w, h): (u32, u32), s: f32) {
    let p = v.position_m;
    if !(p.is_finite() && p.z > 0.0) {
        return;
    }
    let cap = (11.0 * s).max(6.0);
    let (Some(top), Some(foot)) = (camera.project_px(p, w, h), camera.project_px(p.with_z(0.0), w, h)) else {
        return;
    };
    // Seen from near straight above, the line is too short or foreshortened to carry a label.
    if top.distance(foot) < 6.0 * cap || camera.elevation_rad > 1.2 {
        return;
    }
    let text = format!("z {:.2} m", p.z);
    let dx = 0.5 * font::width_px(&text, cap) + 0.8 * cap;
    list.label(p.with_z(0.5 * p.z), &text, cap, Vec2::new(dx, 0.0));
}

/// Rotor numbers 1-4, each just outside its disc as seen on screen, pushed away from the
/// vehicle's centre so that they clear the arms and the thrust arrows.
pub(super) fn rotor_numbers(list: &mut DrawList, v: &VehicleView, camera: &Camera, (w, h): (u32, u32), s: f32) {
    let cap = (16.0 * s).max(8.0);
    let world_from_body = Mat4::from_rotation_translation(v.world_from_body, v.position_m);
    let centre_px = camera.project_px(v.position_m, w, h);
    for (k, r) in v.rotors.iter().enumerate() {
        let hub = world_from_body.transform_point3(r.hub_body_m + Vec3::Z * 0.13 * v.arm_m);
        let out_body = Vec3::new(r.hub_body_m.x, r.hub_body_m.y, 0.0).normalize_or(Vec3::X);
        let side_body = Vec3::new(-out_body.y, out_body.x, 0.0);
        // The disc's largest radius on screen: the longer of two perpendicular radii.
        let rim_px = |d: Vec3| {
            let rim = world_from_body.transform_point3(r.hub_body_m + Vec3::Z * 0.13 * v.arm_m + d * v.rotor_radius_m);
            camera.project_px(rim, w, h)
        };
        let offset = match (centre_px, camera.project_px(hub, w, h), rim_px(out_body), rim_px(side_body)) {
            (Some(c), Some(hp), Some(r1), Some(r2)) => {
                let away = (hp - c).normalize_or(Vec2::X);
                // Lean sideways so that a label above or below the hub clears its thrust arrow.
                let lean = if away.x >= 0.0 { 0.9 } else { -0.9 };
                let dir = (away + Vec2::new(lean, 0.0)).normalize_or(Vec2::X);
                let reach = hp.distance(r1).max(hp.distance(r2)).max(0.4 * cap) + 0.8 * cap;
                // Pixel offsets are y up; screen positions are y down.
                Vec2::new(dir.x, -dir.y) * reach
            }
            _ => Vec2::ZERO,
        };
        list.label(hub, &format!("{}", k + 1), cap, offset);
    }
}

/// One entry of the key: a line swatch and its name.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct KeyEntry {
    /// The swatch's colour.
    colour: Rgba,
    /// The swatch's thickness (px).
    thickness_px: f32,
    /// The name written after it.
    name: String,
    /// Left end of the swatch (px), set by [`key_layout`].
    swatch_x_px: f32,
    /// Left end of the name (px), set by [`key_layout`].
    name_x_px: f32,
}

/// Where the key at the bottom-left goes: the path entries in rows (top row first, each entry
/// with its swatch's left end, px), the rotor row under them, and the box it covers.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct KeyLayout {
    /// Cap height of the key's text (px).
    cap_px: f32,
    /// Left edge of the key (px).
    x0_px: f32,
    /// Each row's baseline (px from the top) and its entries.
    pub(super) rows: Vec<(f32, Vec<KeyEntry>)>,
    /// The baseline of the rotor-effectiveness row, when shown (px from the top).
    rotor_baseline_px: Option<f32>,
    /// The box (min, max px) that grid labels keep out of.
    pub(super) box_px: (Vec2, Vec2),
}

/// Lay out the key: with one vehicle, "flown" and "desired"; when ghosts fly, one swatch and
/// name per vehicle (the primary first), then "desired", wrapped into as many rows as the
/// frame's width needs; the rotor colours per effectiveness under them.
pub(super) fn key_layout(scene: &Scene, width: u32, height: u32, s: f32) -> KeyLayout {
    let cap = (12.0 * s).max(7.0);
    let x0 = 12.0 * s;
    let swatch = 3.0 * cap;
    let row = 2.0 * cap;
    let thin = (3.0 * s).max(2.0);
    let entry = |colour, thickness_px, name: &str| KeyEntry {
        colour,
        thickness_px,
        name: name.into(),
        swatch_x_px: 0.0,
        name_x_px: 0.0,
    };
    let desired = entry(palette::desired(), thin, "desired");
    let mut entries = match &scene.primary_key {
        None => vec![entry(palette::trail(), thin, "flown"), desired],
        Some(primary) => {
            let thick = (5.0 * s).max(3.0);
            let vehicle = |k: &VehicleKey, lost: bool| {
                let colour = if lost { Look::ghost(k, true).paint(k.colour) } else { k.colour };
                entry(colour, thick, &k.label)
            };
            std::iter::once(vehicle(primary, false))
                .chain(scene.ghosts.iter().map(|g| vehicle(&g.key, g.lost)))
                .chain([desired])
                .collect()
        }
    };
    // The sleeves, the view's sign of chattering (issue 16, item 4), named where one shows.
    let vehicles = scene.vehicle.iter().chain(scene.ghosts.iter().filter_map(|g| g.vehicle.as_ref()));
    if scene.show_thrust && vehicles.into_iter().any(|v| v.rotors.iter().any(|r| swings(v, r))) {
        let sleeve = palette::with_alpha(palette::thrust(), 0.35);
        entries.push(entry(sleeve, 0.8 * cap, &format!("thrust swing, last {:.0} ms", scene.thrust_range_ms)));
    }
    // Between swatch and name: the thick vehicle swatches' round ends want a little more room.
    let gap = if scene.primary_key.is_some() { 0.9 * cap } else { 0.6 * cap };
    // One vehicle's key of two entries never wraps: it looks as it always has.
    let may_wrap = entries.len() > 2;
    // Wrap where the next entry would run past the frame's right edge.
    let right_limit = width as f32 - x0;
    let mut rows: Vec<Vec<KeyEntry>> = vec![Vec::new()];
    let mut x = x0;
    let mut widest: f32 = 0.0;
    for mut e in entries {
        let text_w = font::width_px(&e.name, cap);
        // (Summed in the order the one-vehicle key always was, so its pixels stay the same.)
        let end = |x: f32| x + (swatch + gap) + text_w;
        if may_wrap && end(x) > right_limit && rows.last().is_some_and(|r| !r.is_empty()) {
            rows.push(Vec::new());
            x = x0;
        }
        let text_x = x + (swatch + gap);
        widest = widest.max(text_x + text_w);
        if let Some(r) = rows.last_mut() {
            e.swatch_x_px = x;
            e.name_x_px = text_x;
            r.push(e);
        }
        x = text_x + (text_w + 1.2 * cap);
    }
    let y_rotor = height as f32 - 12.0 * s - 0.5 * cap;
    let y_last = if scene.show_rotor_key { y_rotor - row } else { y_rotor };
    let n = rows.len();
    let rows: Vec<_> = rows.into_iter().enumerate().map(|(k, r)| (y_last - (n - 1 - k) as f32 * row, r)).collect();
    let n_rows = n + usize::from(scene.show_rotor_key);
    let key_h = n_rows as f32 * row + 24.0 * s;
    let key_w = (420.0 * s).max(widest + x0);
    KeyLayout {
        cap_px: cap,
        x0_px: x0,
        rows,
        rotor_baseline_px: scene.show_rotor_key.then_some(y_rotor),
        box_px: (Vec2::new(0.0, height as f32 - key_h), Vec2::new(key_w, height as f32)),
    }
}

/// Draw the key laid out by [`key_layout`].
pub(super) fn legend(list: &mut DrawList, key: &KeyLayout) {
    let cap = key.cap_px;
    let swatch = 3.0 * cap;
    for (y_base, entries) in &key.rows {
        let y = y_base - 0.5 * cap;
        for e in entries {
            let x = e.swatch_x_px;
            list.overlay_lines.push(LineInstance::screen(
                Vec2::new(x, y),
                Vec2::new(x + swatch, y),
                e.thickness_px,
                e.colour,
            ));
            list.caption_line(Vec2::new(e.name_x_px, *y_base), &e.name, cap);
        }
    }
    let Some(y_rotor) = key.rotor_baseline_px else { return };
    let mut x = key.x0_px;
    let title = "rotor effectiveness";
    list.caption_line(Vec2::new(x, y_rotor), title, cap);
    // (The swatch's square ends reach half its thickness past its ends.)
    x += font::width_px(title, cap) + 1.4 * cap;
    for (l, name) in [(1.0, "1"), (0.75, ".75"), (0.5, ".5"), (0.0, "0")] {
        let y = y_rotor - 0.5 * cap;
        list.overlay_lines.push(LineInstance::screen(
            Vec2::new(x, y),
            Vec2::new(x + 1.2 * cap, y),
            1.2 * cap,
            palette::effectiveness(l),
        ));
        x += 1.6 * cap + 0.6 * cap;
        list.caption_line(Vec2::new(x, y_rotor), name, cap);
        x += font::width_px(name, cap) + 1.5 * cap;
    }
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::super::fixtures::{ghost, ghost_scene, key};
    use super::super::{build, px_scale};
    use super::*;

    #[test]
    fn the_key_lists_every_vehicle_then_desired() {
        let scene = ghost_scene();
        let names = |k: &KeyLayout| -> Vec<String> {
            k.rows.iter().flat_map(|(_, r)| r.iter().map(|e| e.name.clone())).collect()
        };
        let layout = key_layout(&scene, 1280, 720, 1.0);
        assert_eq!(names(&layout), ["ABFTSMC", "NFTSMC", "SMC lost at 3.2 s", "desired"]);
        assert_eq!(layout.rows.len(), 1);
        assert_eq!(layout.rows[0].1[0].colour, palette::vehicle(0));
        let plain = key_layout(&Scene::default(), 1280, 720, 1.0);
        assert_eq!(names(&plain), ["flown", "desired"]);
        // The key is drawn: more overlay strokes than the plain key's.
        let cam = Camera::default();
        let with = build(&scene, &cam, 640, 480);
        let without = build(&Scene { show_legend: false, ..scene.clone() }, &cam, 640, 480);
        assert!(with.overlay_lines.len() > without.overlay_lines.len());
    }

    #[test]
    fn six_vehicles_wrap_the_key_inside_the_frame_and_its_box_grows() {
        let names = [
            "ABFTSMC-SIGN@tuned-paper",
            "ABFTSMC@tuned-varied",
            "STSMC@tuned-paper lost at 12.3 s",
            "FTSMC@lecture-gains",
            "ABTSMC@lecture-gains",
            "ASMC@lecture-gains lost at 8.0 s",
        ];
        let scene = Scene {
            primary_key: Some(key(0, names[0])),
            ghosts: (1..6).map(|i| ghost(i, names[i], Vec3::new(0.0, i as f32, 1.0), false)).collect(),
            ..Scene::default()
        };
        for (w, h) in [(640, 360), (1280, 720), (1920, 1080)] {
            let s = px_scale(h);
            let layout = key_layout(&scene, w, h, s);
            assert!(layout.rows.len() >= 2, "{w}x{h}: one row");
            let entries = layout.rows.iter().map(|(_, r)| r.len()).sum::<usize>();
            assert_eq!(entries, 7);
            for (_, row) in &layout.rows {
                for e in row {
                    assert!(
                        e.name_x_px + font::width_px(&e.name, layout.cap_px) <= w as f32,
                        "{w}x{h}: {} runs off",
                        e.name
                    );
                }
            }
            let plain = key_layout(&Scene::default(), w, h, s);
            assert!(layout.box_px.0.y < plain.box_px.0.y, "{w}x{h}: the box did not grow");
            // Rows sit above the rotor row, evenly, inside the box.
            let y: Vec<f32> = layout.rows.iter().map(|r| r.0).collect();
            assert!(y.windows(2).all(|p| p[1] > p[0]));
            assert!(y[0] - layout.cap_px > layout.box_px.0.y);
        }
    }

    #[test]
    fn ghost_labels_follow_the_flag_and_the_note_joins_the_caption() {
        let cam = Camera::default();
        let scene = ghost_scene();
        let on = build(&Scene { show_legend: false, ..scene.clone() }, &cam, 640, 480);
        let off = build(&Scene { show_legend: false, show_labels: false, ..scene.clone() }, &cam, 640, 480);
        // Underlines in each ghost's colour, only with labels.
        let underlined = |l: &DrawList, c: Rgba| l.overlay_lines.iter().any(|o| o.color_a == c);
        // (The lost ghost's underline is greyed like its trail and its key swatch.)
        let lost_grey = Look::ghost(&key(2, ""), true).paint(palette::vehicle(2));
        assert!(underlined(&on, palette::vehicle(1)) && underlined(&on, lost_grey));
        assert!(!underlined(&on, palette::vehicle(2)));
        assert!(!underlined(&off, palette::vehicle(1)));
        let note = scene.ghost_note.clone().unwrap_or_default();
        let no_note = build(&Scene { ghost_note: None, show_legend: false, ..scene }, &cam, 640, 480);
        assert!(on.overlay_text.iter().any(|t| t.text == note));
        assert!(!no_note.overlay_text.iter().any(|t| t.text == note));
    }
}
