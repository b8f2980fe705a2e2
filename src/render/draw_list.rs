//! Scene → what to draw: mesh instances and line segments, computed on the CPU without a GPU,
//! so the picture's content can be tested directly.
//!
//! Draw order (one pass): opaque meshes, the background where they left the far plane, world lines (grid, trajectories, drop line,
//! target), translucent meshes back to front (rotor discs, shadow), then overlay text.

use glam::{Mat4, Quat, Vec2, Vec3};

use super::camera::Camera;
use super::font::{self, Align};
use super::gpu_types::{LineInstance, MeshInstance};
use super::mesh::MeshKind;
use super::palette::{self, Rgba};
use super::scene::{GhostView, Scene, TrailPoint, VehicleKey, VehicleView};

/// Everything one frame draws, grouped by pipeline.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DrawList {
    /// Opaque instances per mesh, indexed like [`MeshKind::ALL`].
    pub opaque: [Vec<MeshInstance>; 4],
    /// Translucent instances per mesh, back to front within each mesh.
    pub translucent: [Vec<MeshInstance>; 4],
    /// Depth-tested, blended segments.
    pub world_lines: Vec<LineInstance>,
    /// Text and captions, drawn last over everything.
    pub overlay_lines: Vec<LineInstance>,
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

    /// Text anchored at a world point, with a light halo so it reads on any background.
    fn label(&mut self, anchor: Vec3, text: &str, cap_px: f32, offset_px: Vec2) {
        let (ink, halo) = palette::text();
        let strokes = font::strokes(text, cap_px, Align::Center);
        let w = (cap_px / 7.0).max(1.0);
        for (a, b) in &strokes {
            self.overlay_lines.push(LineInstance::anchored(anchor, *a + offset_px, *b + offset_px, w + 2.5, halo));
        }
        for (a, b) in &strokes {
            self.overlay_lines.push(LineInstance::anchored(anchor, *a + offset_px, *b + offset_px, w, ink));
        }
    }

    /// Text at a pixel position from the top-left corner (its baseline's left end).
    fn caption_line(&mut self, left_baseline_px: Vec2, text: &str, cap_px: f32) {
        let (ink, halo) = palette::text();
        let strokes = font::strokes(text, cap_px, Align::Left);
        let w = (cap_px / 7.0).max(1.0);
        let flip = |p: Vec2| left_baseline_px + Vec2::new(p.x, -p.y);
        for (width, color) in [(w + 2.5, halo), (w, ink)] {
            for (a, b) in &strokes {
                self.overlay_lines.push(LineInstance::screen(flip(*a), flip(*b), width, color));
            }
        }
    }

    /// The mesh instances of all kinds, opaque then translucent (for tests).
    pub fn instance_count(&self) -> usize {
        self.opaque.iter().chain(&self.translucent).map(Vec::len).sum()
    }
}

/// A cylinder (or cone) of `radius` from `from` to `to`.
fn along(from: Vec3, to: Vec3, radius: f32) -> Option<Mat4> {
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
fn arrow(list: &mut DrawList, from: Vec3, to: Vec3, shaft_radius: f32, color: Rgba) {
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

/// Build the draw list of `scene` seen by `camera` in a `width × height` frame.
pub fn build(scene: &Scene, camera: &Camera, width: u32, height: u32) -> DrawList {
    let mut list = DrawList::default();
    let s = px_scale(height);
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

/// How one vehicle is painted: the plain look, or tinted in its key colour when several fly
/// (issue 6), faded towards grey once lost.
#[derive(Clone, Copy, Debug)]
struct Look {
    /// The flat box of the body.
    body: Rgba,
    /// The dome on the body.
    dome: Rgba,
    /// The side and rear arms (the front one stays white: the heading cue).
    arm: Rgba,
    /// How far every colour is mixed towards [`palette::lost`] (0: not at all).
    fade: f32,
    /// Alpha of the rotor discs relative to the plain look's.
    disc_alpha: f32,
    /// The shadow disc.
    shadow: Rgba,
    /// The drop line.
    drop: Rgba,
    /// Draw the body axes when the scene asks (the primary vehicle only).
    axes: bool,
}

impl Look {
    /// The single vehicle as it has always looked.
    fn plain() -> Look {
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
    fn primary(key: &VehicleKey) -> Look {
        Look { body: key.colour, dome: dome_of(key.colour), arm: arm_of(key.colour), ..Look::plain() }
    }

    /// A ghost: tinted like the primary, a lighter shadow, a drop line in its colour; greyed
    /// and with fainter discs once lost.
    fn ghost(key: &VehicleKey, lost: bool) -> Look {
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
    fn paint(&self, c: Rgba) -> Rgba {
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

/// A ghost's name just above it on screen, underlined in its colour (greyed once lost); below
/// it where above would run into the caption or the key (`reserved`).
fn ghost_label(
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
    let mut top_px = centre.y;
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
        // Below the vehicle: as far under the centre as the top is above it.
        let below = -(centre.y - top_px).clamp(0.0, h as f32 / 3.0) - 0.4 * cap;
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
fn altitude_label(list: &mut DrawList, v: &VehicleView, camera: &Camera, (w, h): (u32, u32), s: f32) {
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
fn rotor_numbers(list: &mut DrawList, v: &VehicleView, camera: &Camera, (w, h): (u32, u32), s: f32) {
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
struct KeyEntry {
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
struct KeyLayout {
    /// Cap height of the key's text (px).
    cap_px: f32,
    /// Left edge of the key (px).
    x0_px: f32,
    /// Each row's baseline (px from the top) and its entries.
    rows: Vec<(f32, Vec<KeyEntry>)>,
    /// The baseline of the rotor-effectiveness row, when shown (px from the top).
    rotor_baseline_px: Option<f32>,
    /// The box (min, max px) that grid labels keep out of.
    box_px: (Vec2, Vec2),
}

/// Lay out the key: with one vehicle, "flown" and "desired"; when ghosts fly, one swatch and
/// name per vehicle (the primary first), then "desired", wrapped into as many rows as the
/// frame's width needs; the rotor colours per effectiveness under them.
fn key_layout(scene: &Scene, width: u32, height: u32, s: f32) -> KeyLayout {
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
    let entries = match &scene.primary_key {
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
    // Between swatch and name: the thick vehicle swatches' round ends want a little more room.
    let gap = if scene.primary_key.is_some() { 0.9 * cap } else { 0.6 * cap };
    // Wrap where the next entry would run past the frame's right edge.
    let right_limit = width as f32 - x0;
    let mut rows: Vec<Vec<KeyEntry>> = vec![Vec::new()];
    let mut x = x0;
    let mut widest: f32 = 0.0;
    for mut e in entries {
        let text_w = font::width_px(&e.name, cap);
        // (Summed in the order the one-vehicle key always was, so its pixels stay the same.)
        let end = |x: f32| x + (swatch + gap) + text_w;
        // (One vehicle's key never wraps: it looks as it always has.)
        if scene.primary_key.is_some() && end(x) > right_limit && rows.last().is_some_and(|r| !r.is_empty()) {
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
    let key_w = if scene.primary_key.is_some() { (420.0 * s).max(widest + x0) } else { 420.0 * s };
    KeyLayout {
        cap_px: cap,
        x0_px: x0,
        rows,
        rotor_baseline_px: scene.show_rotor_key.then_some(y_rotor),
        box_px: (Vec2::new(0.0, height as f32 - key_h), Vec2::new(key_w, height as f32)),
    }
}

/// Draw the key laid out by [`key_layout`].
fn legend(list: &mut DrawList, key: &KeyLayout) {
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
    x += font::width_px(title, cap) + 0.8 * cap;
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

/// A light ground plate under the grid, just below z = 0 so the grid lines stay on top; it
/// reaches well past the grid so that no view shows sky below the horizon.
fn ground(list: &mut DrawList, scene: &Scene) {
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

fn grid(list: &mut DrawList, scene: &Scene, camera: &Camera, size: (u32, u32), s: f32, reserved: &[(Vec2, Vec2)]) {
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
fn ghost_trail(list: &mut DrawList, scene: &Scene, ghost: &GhostView, s: f32) {
    let colour = Look::ghost(&ghost.key, ghost.lost).paint(ghost.key.colour);
    trail_lines(list, &ghost.trail, scene.trail_fade_s, colour, (2.2 * s).max(1.5));
}

fn trajectories(list: &mut DrawList, scene: &Scene, s: f32) {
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

fn vehicle(list: &mut DrawList, scene: &Scene, v: &VehicleView, s: f32, look: &Look) {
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
            if lo.is_finite() && hi.is_finite() && hi - lo > THRUST_BAND_MIN * v.hover_thrust_n {
                let (a, b) = (base + body_z * len_of(lo), base + body_z * len_of(hi));
                if let Some(m) = along(a, b, 0.06 * l) {
                    list.clear(MeshKind::Cylinder, m, palette::with_alpha(look.paint(palette::thrust()), 0.35));
                }
            }
        }
    }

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
    use super::*;
    use crate::render::scene::RotorView;

    pub(crate) fn vehicle_at(p: Vec3) -> VehicleView {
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

    #[test]
    fn a_vehicle_adds_meshes_and_labels() {
        let cam = Camera::default();
        let empty = build(&Scene::default(), &cam, 256, 192);
        assert_eq!(empty.instance_count(), 1, "the ground plate");
        let scene = Scene { vehicle: Some(vehicle_at(Vec3::new(0.0, 0.0, 1.0))), ..Scene::default() };
        let full = build(&scene, &cam, 256, 192);
        // body, dome, nose; per rotor arm, motor, blades, disc, thrust shaft + head; shadow.
        assert_eq!(full.instance_count(), 1 + 3 + 4 * 6 + 1);
        assert!(full.overlay_lines.len() > empty.overlay_lines.len());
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

    fn key(i: usize, label: &str) -> VehicleKey {
        VehicleKey { colour: palette::vehicle(i), label: label.into() }
    }

    fn ghost(i: usize, label: &str, p: Vec3, lost: bool) -> GhostView {
        let trail = (0..=10)
            .map(|k| TrailPoint { position_m: p + Vec3::new(k as f32 * 0.1 - 1.0, 0.0, 0.0), age_s: (10 - k) as f32 })
            .collect();
        GhostView { vehicle: Some(vehicle_at(p)), trail, key: key(i, label), lost }
    }

    /// A primary vehicle and two ghosts, one of them lost.
    fn ghost_scene() -> Scene {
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

    fn rgb(c: Rgba) -> [f32; 3] {
        [c[0], c[1], c[2]]
    }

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
        let names = ["ABFTSMC-SIGN", "ABFTSMC-SAT", "NFTSMC lost at 12.3 s", "FTSMC", "SMC", "ASMC lost at 8.0 s"];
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
        let no_note = build(&Scene { ghost_note: None, show_legend: false, ..scene }, &cam, 640, 480);
        assert!(on.overlay_lines.len() > no_note.overlay_lines.len());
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

    #[test]
    fn grid_labels_name_metres() {
        assert_eq!(fmt_m(2.0), "2");
        assert_eq!(fmt_m(-0.5), "-0.5");
    }
}
