//! How the ghosts (issue 6) join the primary vehicle's scene: drawn side by side, each in its
//! colour, named in the key. Their traces are the view model's ([`crate::view::GhostTraces`]).

use glam::Vec3;

use crate::render::palette;
use crate::render::{Camera, GhostView, Scene, VehicleKey};
use crate::sim::scenario::Scenario;
use crate::view::GhostTraces;

/// Ghosts are drawn this many arm lengths apart across the view (all vehicles fly the same
/// path, so drawn where they are they would hide one another). A vehicle spans 2.9 arms
/// across its discs: this leaves a gap of about one arm.
pub const GHOST_SPACING_ARMS: f32 = 4.0;

/// How far apart ghosts are drawn in runs of `scenario` (m).
pub fn ghost_spacing_m(scenario: &Scenario) -> f32 {
    GHOST_SPACING_ARMS * scenario.vehicle.arm_m as f32
}

/// Add `ghosts` to `scene` (the primary vehicle's): each ghost's vehicle and trail in its
/// colour, shifted `spacing_m` apart along `across_m` (a horizontal unit vector, the view's
/// right: first ghost to the right, the next to the left, then two steps out, ...; a
/// spacing of 0 draws them where they are), and the key naming every vehicle. Without
/// ghosts the scene is left as it is.
pub fn decorate(ghosts: &GhostTraces, scene: &mut Scene, primary_label: &str, spacing_m: f32, across_m: Vec3) {
    if ghosts.is_empty() {
        return;
    }
    scene.primary_key = Some(VehicleKey { colour: palette::vehicle(0), label: primary_label.to_string() });
    for (i, t) in ghosts.traces().enumerate() {
        let offset = ghost_offset(i, spacing_m) * across_m;
        let Some(own) = t.tracker.scene() else { continue };
        let mut vehicle = own.vehicle;
        if let Some(v) = &mut vehicle {
            v.position_m += offset;
        }
        let mut trail = own.trail;
        for p in &mut trail {
            p.position_m += offset;
        }
        let label = match t.lost_at_s {
            Some(at) => format!("{}: lost at {at:.2} s", t.label),
            None => t.label.clone(),
        };
        scene.ghosts.push(GhostView {
            vehicle,
            trail,
            key: VehicleKey { colour: palette::vehicle(t.colour), label },
            lost: t.lost_at_s.is_some(),
        });
    }
    if spacing_m > 0.0 {
        scene.ghost_note =
            Some(format!("ghosts drawn side by side, {spacing_m:.1} m steps across the view (same path)"));
    }
}

/// Frame a following (chase) camera so that the primary vehicle and `ghosts` drawn side by side
/// `spacing_m` apart are all in view (issue 16, item 6: a ghost was cut off at the frame's
/// edge): the target moves to the middle of the row, and the camera backs off until the row,
/// with `margin_m` either side, fits the frame's width at `aspect`. A free or top camera, or
/// no ghost, is left as it is.
pub fn frame_side_by_side(camera: &mut Camera, ghosts: usize, spacing_m: f32, margin_m: f32, aspect: f32) {
    if ghosts == 0 || spacing_m <= 0.0 || !camera.follow {
        return;
    }
    let (lo, hi) = (0..ghosts).map(|i| ghost_offset(i, spacing_m)).fold((0f32, 0f32), |(a, b), o| (a.min(o), b.max(o)));
    camera.target_m += 0.5 * (lo + hi) * camera.right_m();
    let half_width = 0.5 * (hi - lo) + margin_m;
    camera.distance_m = camera.distance_m.max(camera.fit_distance_m(half_width / aspect.max(0.1)));
}

/// How far ghost `i` (0-based) is drawn from where it flies, in multiples of the across
/// vector (m): alternately right and left, one more step out every second ghost.
pub fn ghost_offset(i: usize, spacing_m: f32) -> f32 {
    let step = (i / 2 + 1) as f32;
    let side = if i.is_multiple_of(2) { 1.0 } else { -1.0 };
    side * step * spacing_m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ghosts_alternate_sides_and_step_out() {
        let y: Vec<f32> = (0..5).map(|i| ghost_offset(i, 1.0)).collect();
        assert_eq!(y, vec![1.0, -1.0, 2.0, -2.0, 3.0]);
        assert_eq!(ghost_offset(3, 0.0), 0.0);
    }

    #[test]
    fn a_chase_camera_centres_the_row_of_vehicles_and_backs_off_to_fit_it() {
        let chase = || {
            Camera::preset(
                crate::render::CameraPreset::Chase,
                Vec3::ZERO,
                0.0,
                Vec3::splat(-1.0),
                Vec3::splat(1.0),
                16.0 / 9.0,
            )
        };
        let mut one = chase();
        frame_side_by_side(&mut one, 1, 1.0, 0.5, 16.0 / 9.0);
        // One ghost 1 m to the right: the target half-way, the row (1 m + 0.5 m each side) in view.
        assert!((one.target_m - chase().target_m - 0.5 * one.right_m()).length() < 1e-6, "{:?}", one.target_m);
        let mut five = chase();
        frame_side_by_side(&mut five, 5, 1.0, 0.5, 16.0 / 9.0);
        assert!(five.distance_m > one.distance_m, "{} <= {}", five.distance_m, one.distance_m);
        let (mut none, plain) = (chase(), chase());
        frame_side_by_side(&mut none, 0, 1.0, 0.5, 16.0 / 9.0);
        assert_eq!(none, plain, "no ghost: the camera is left as it is");
    }
}
