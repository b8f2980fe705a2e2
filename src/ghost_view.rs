//! How the ghosts (issue 6) join the primary vehicle's scene: drawn side by side, each in its
//! colour, named in the key. Their traces are the view model's ([`crate::view::GhostTraces`]).

use glam::Vec3;

use crate::render::palette;
use crate::render::{GhostView, Scene, VehicleKey};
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
}
