//! Ghosts in the rendered frame (issue 6): a primary vehicle and two ghosts, each in its own
//! colour, their trails, labels and the key. The frame is written to `target/render_ghosts.png`
//! (and the variant with a lost ghost to `target/render_ghosts_lost.png`): look at them.
#![cfg(feature = "gui")] // the renderer: only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::frames::{assert_not_blank, count_near, headless};
use glam::{Quat, Vec3};
use quadlab::bridge::{ROTOR_LAYOUT, SPIN_SENSE};
use quadlab::headless::png_file::write_png;
use quadlab::render::palette::{self, VEHICLE_HEX};
use quadlab::render::{Camera, GhostView, RgbaImage, RotorView, Scene, TrailPoint, VehicleKey, VehicleView};
use std::path::PathBuf;

const W: u32 = 720;
const H: u32 = 480;

fn vehicle(position_m: Vec3, yaw_rad: f32, l: [f32; 4]) -> VehicleView {
    let arm = 0.24;
    VehicleView {
        position_m,
        world_from_body: Quat::from_rotation_z(yaw_rad) * Quat::from_rotation_x(0.08),
        arm_m: arm,
        rotor_radius_m: 0.45 * arm,
        hover_thrust_n: 5.0,
        rotors: std::array::from_fn(|j| RotorView {
            hub_body_m: Vec3::new(ROTOR_LAYOUT[j][0] as f32 * arm, ROTOR_LAYOUT[j][1] as f32 * arm, 0.0),
            spin_sense: SPIN_SENSE[j],
            blade_angle_rad: 0.3 + j as f32,
            speed_radps: 400.0,
            effectiveness: l[j],
            thrust_n: 5.0 * l[j].max(0.3),
            thrust_range_n: [5.0 * l[j].max(0.3); 2],
        }),
    }
}

/// The path flown: a gentle arc along +x ending at `end_m`, offset sideways by `dy_m`.
fn trail(end_m: Vec3, wobble_m: f32) -> Vec<TrailPoint> {
    (0..=120)
        .map(|k| {
            let t = k as f32 / 120.0;
            let p = end_m + Vec3::new(-3.0 * (1.0 - t), wobble_m * (6.0 * t).sin(), -0.6 * (1.0 - t) * (1.0 - t));
            TrailPoint { position_m: p, age_s: 12.0 * (1.0 - t) }
        })
        .collect()
}

fn key(i: usize, label: &str) -> VehicleKey {
    VehicleKey { colour: palette::vehicle(i), label: label.into() }
}

fn scene(lost: bool) -> Scene {
    let primary = Vec3::new(0.0, 0.0, 1.2);
    let g1 = Vec3::new(-0.1, 1.0, 1.1);
    let g2 = Vec3::new(0.1, -1.0, 1.3);
    let g2_label = if lost { "ASMC: lost at 8.40 s" } else { "ASMC" };
    Scene {
        vehicle: Some(vehicle(primary, 0.1, [1.0, 0.5, 1.0, 1.0])),
        trail: trail(primary, 0.05),
        trail_fade_s: 10.0,
        desired_behind_m: (0..=30).map(|k| Vec3::new(-3.0 + 0.1 * k as f32, 0.0, 1.2)).collect(),
        desired_ahead_m: (0..=20).map(|k| Vec3::new(0.1 * k as f32, 0.0, 1.2)).collect(),
        target_m: Some(Vec3::new(0.0, 0.0, 1.2)),
        caption: vec!["paper scenario 2".into(), "t = 12.00 s".into()],
        primary_key: Some(key(0, "ABFTSMC")),
        ghosts: vec![
            GhostView {
                vehicle: Some(vehicle(g1, -0.2, [1.0; 4])),
                trail: trail(g1, 0.12),
                key: key(1, "ABFTSMC-SIGN"),
                lost: false,
            },
            GhostView {
                vehicle: Some(vehicle(g2, 0.4, [1.0, 0.5, 1.0, 1.0])),
                trail: trail(g2, 0.2),
                key: key(2, g2_label),
                lost,
            },
        ],
        ghost_note: Some("ghosts drawn 1 m apart across the path".into()),
        ..Scene::default()
    }
}

fn camera() -> Camera {
    Camera {
        target_m: Vec3::new(-0.6, 0.0, 0.9),
        distance_m: 4.0,
        azimuth_rad: -2.3,
        elevation_rad: 0.45,
        fov_y_rad: 45f32.to_radians(),
        follow: false,
    }
}

fn save(img: &RgbaImage, name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    write_png(&path, img).unwrap();
    path
}

#[test]
fn ghosts_are_drawn_each_in_its_own_colour() {
    let Some(mut h) = headless(W, H) else { return };
    let cam = camera();
    let scene = scene(false);
    let img = h.render(&scene, &cam).unwrap();
    let path = save(&img, "render_ghosts.png");
    assert_not_blank(&img);
    let vehicles = std::iter::once(scene.vehicle.unwrap()).chain(scene.ghosts.iter().filter_map(|g| g.vehicle));
    for (i, v) in vehicles.enumerate() {
        let at = cam.project_px(v.position_m, W, H).unwrap();
        let (all, near) = count_near(&img, VEHICLE_HEX[i], 60, at, 60.0);
        eprintln!("vehicle {i} ({:06X}): {all} pixels of its colour, {near} near it at {at}", VEHICLE_HEX[i]);
        // (About 180 for the primary: its rotors, white now, no longer add blue pixels.)
        assert!(all > 120, "vehicle {i}: only {all} pixels of its colour in {}", path.display());
        assert!(near > 20, "vehicle {i}: only {near} pixels of its colour near it in {}", path.display());
    }
}

#[test]
fn a_lost_ghost_is_drawn_greyed() {
    let Some(mut h) = headless(W, H) else { return };
    let cam = camera();
    let (flying, lost) = (scene(false), scene(true));
    let a = h.render(&flying, &cam).unwrap();
    let b = h.render(&lost, &cam).unwrap();
    save(&b, "render_ghosts_lost.png");
    let at = cam.project_px(lost.ghosts[1].vehicle.unwrap().position_m, W, H).unwrap();
    let (all_flying, _) = count_near(&a, VEHICLE_HEX[2], 60, at, 60.0);
    let (all_lost, _) = count_near(&b, VEHICLE_HEX[2], 60, at, 60.0);
    eprintln!("ghost 2's colour: {all_flying} pixels flying, {all_lost} lost");
    // Its colour survives only in its key swatch and label underline.
    assert!(all_lost * 3 < all_flying, "lost: {all_lost} pixels of its colour, flying {all_flying}");
    // The other ghost is untouched (counted near it only: the lost ghost's rotors, greyed with
    // it, change colour elsewhere in the frame).
    let g1 = cam.project_px(lost.ghosts[0].vehicle.unwrap().position_m, W, H).unwrap();
    assert_eq!(count_near(&a, VEHICLE_HEX[1], 60, g1, 60.0).1, count_near(&b, VEHICLE_HEX[1], 60, g1, 60.0).1);
}
