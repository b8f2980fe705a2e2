//! The renderer on Mesa's CPU drivers (or a real GPU): golden images and tests of what the
//! pixels mean. `UPDATE_SNAPSHOTS=1 cargo test --test render` rewrites the goldens; look at them.
#![cfg(feature = "gui")] // the renderer: only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::frames::{Tolerance, assert_not_blank, blank_reason, check_golden, difference, headless};
use common::scenario;
use glam::{Quat, Vec2, Vec3};
use quadlab::bridge::{ROTOR_LAYOUT, SPIN_SENSE};
use quadlab::headless::scenario_frame::{camera_for, fly_to};
use quadlab::headless::{FrameRequest, Headless};
use quadlab::render::camera::MAX_ELEVATION_RAD;
use quadlab::render::{Camera, CameraPreset, GpuError, RgbaImage, RotorView, Scene, TrailPoint, VehicleView};
use quadlab::sim::control::ControllerKind;

const W: u32 = 256;
const H: u32 = 192;

/// Same driver: identical. Another Mesa version, or llvmpipe GL instead of lavapipe Vulkan, may
/// place an edge or a text stroke one pixel over; a wrong colour or a missing part changes more
/// than 0.15 % of the pixels (74 of 49,152: a rotor number alone is about 0.3 %, a disc 2 %).
const GOLDEN: Tolerance = Tolerance {
    channel: 24,
    fraction: 0.0015,
    reason: "edges may move by a pixel across Mesa versions and backends; anything more is a change",
};

fn vehicle(position_m: Vec3, l: [f32; 4]) -> VehicleView {
    let arm = 0.24;
    VehicleView {
        position_m,
        world_from_body: Quat::IDENTITY,
        arm_m: arm,
        rotor_radius_m: 0.45 * arm,
        hover_thrust_n: 5.0,
        rotors: std::array::from_fn(|j| RotorView {
            hub_body_m: Vec3::new(ROTOR_LAYOUT[j][0] as f32 * arm, ROTOR_LAYOUT[j][1] as f32 * arm, 0.0),
            spin_sense: SPIN_SENSE[j],
            blade_angle_rad: 0.3,
            speed_radps: 400.0,
            effectiveness: l[j],
            thrust_n: 5.0 * l[j],
            thrust_range_n: [5.0 * l[j]; 2],
        }),
    }
}

fn bare() -> Scene {
    Scene { show_labels: false, show_thrust: false, ..Scene::default() }
}

fn three_quarter() -> Camera {
    Camera {
        target_m: Vec3::ZERO,
        distance_m: 2.2,
        azimuth_rad: -2.0,
        elevation_rad: 0.6,
        fov_y_rad: 45f32.to_radians(),
        follow: false,
    }
}

/// Centroid (px) of the pixels where `a` and `b` differ by more than 10 in some channel.
fn changed_centroid(a: &RgbaImage, b: &RgbaImage) -> (Vec2, usize) {
    let (mut sum, mut n) = (Vec2::ZERO, 0);
    for y in 0..a.height {
        for x in 0..a.width {
            let (p, q) = (a.pixel(x, y).unwrap(), b.pixel(x, y).unwrap());
            if (0..3).any(|i| p[i].abs_diff(q[i]) > 10) {
                sum += Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
                n += 1;
            }
        }
    }
    (sum / n.max(1) as f32, n)
}

fn mean_rgb(img: &RgbaImage, at: Vec2) -> [f32; 3] {
    let mut s = [0.0; 3];
    for dy in -1..=1 {
        for dx in -1..=1 {
            let p = img.pixel((at.x as i32 + dx) as u32, (at.y as i32 + dy) as u32).unwrap();
            for i in 0..3 {
                s[i] += f32::from(p[i]) / 9.0;
            }
        }
    }
    s
}

#[test]
fn the_vehicle_is_drawn_where_its_position_projects() {
    let Some(mut h) = headless(W, H) else { return };
    let cam = three_quarter();
    let empty = h.render(&bare(), &cam).unwrap();
    // On the ground (z = 0) there is no shadow or drop line to pull the centroid away.
    for p in [Vec3::ZERO, Vec3::new(0.5, -0.4, 0.0), Vec3::new(-0.3, 0.6, 0.0)] {
        let img = h.render(&Scene { vehicle: Some(vehicle(p, [1.0; 4])), ..bare() }, &cam).unwrap();
        let (centroid, n) = changed_centroid(&empty, &img);
        let want = cam.project_px(p, W, H).unwrap();
        assert!(n > 300, "the vehicle covers only {n} pixels");
        assert!(centroid.distance(want) < 4.0, "vehicle at {p}: drawn about {centroid}, projects to {want}");
    }
}

#[test]
fn a_rotor_at_half_effectiveness_is_coloured_differently_from_a_healthy_one() {
    let Some(mut h) = headless(W, H) else { return };
    let p = Vec3::new(0.0, 0.0, 1.0);
    let cam = Camera { target_m: p, distance_m: 1.6, elevation_rad: MAX_ELEVATION_RAD, ..three_quarter() };
    let healthy = h.render(&Scene { vehicle: Some(vehicle(p, [1.0; 4])), ..bare() }, &cam).unwrap();
    let faulty = h.render(&Scene { vehicle: Some(vehicle(p, [0.5, 1.0, 1.0, 1.0])), ..bare() }, &cam).unwrap();
    for j in 0..4 {
        // A point on the disc, between the hub and the rim, away from the blades.
        let out = Vec3::new(ROTOR_LAYOUT[j][0] as f32, ROTOR_LAYOUT[j][1] as f32, 0.0);
        let on_disc = p + out * (0.24 + 0.6 * 0.45 * 0.24) + Vec3::Z * 0.03;
        let at = cam.project_px(on_disc, W, H).unwrap();
        let (a, b) = (mean_rgb(&healthy, at), mean_rgb(&faulty, at));
        let change: f32 = (0..3).map(|i| (a[i] - b[i]).abs()).sum();
        if j == 0 {
            assert!(change > 60.0, "rotor 1: {a:?} → {b:?}");
            // (White since issue 16, item 3: a neutral no vehicle uses.)
            assert!(a.iter().all(|c| *c > 150.0) && a[2] + 40.0 > a[0], "a healthy rotor is light and neutral: {a:?}");
            assert!(b[0] > b[2] + 30.0, "a half-effective rotor is orange: {b:?}");
        } else {
            assert!(change < 3.0, "rotor {} changed: {a:?} → {b:?}", j + 1);
        }
    }
}

fn busy_scene() -> Scene {
    let trail = (0..200)
        .map(|k| {
            let t = k as f32 * 0.05;
            TrailPoint { position_m: Vec3::new(t.cos(), (2.0 * t).sin(), 1.0), age_s: 10.0 - t }
        })
        .collect();
    Scene {
        vehicle: Some(vehicle(Vec3::new(1.0, 0.0, 1.0), [1.0, 0.5, 1.0, 0.0])),
        trail,
        desired_behind_m: (0..50).map(|k| Vec3::new(1.0, k as f32 * 0.02, 1.1)).collect(),
        desired_ahead_m: (0..50).map(|k| Vec3::new(1.0 - k as f32 * 0.02, 1.0, 1.1)).collect(),
        target_m: Some(Vec3::new(1.0, 1.0, 1.1)),
        show_body_axes: true,
        caption: vec!["determinism".into(), "t = 1.00 s".into()],
        ..Scene::default()
    }
}

#[test]
fn two_renders_of_the_same_state_are_identical() {
    let Some(mut h) = headless(W, H) else { return };
    let scene = busy_scene();
    let cam = three_quarter();
    let a = h.render(&scene, &cam).unwrap();
    assert_not_blank(&a);
    let b = h.render(&scene, &cam).unwrap();
    let mut fresh = headless(W, H).unwrap();
    let c = fresh.render(&scene, &cam).unwrap();
    assert!(a == b, "the same renderer drew two different frames");
    assert!(a == c, "a fresh renderer drew a different frame");
}

#[test]
fn empty_and_black_frames_fail_the_check() {
    let black = RgbaImage { width: 16, height: 16, pixels: [0, 0, 0, 255].repeat(256) };
    let white = RgbaImage { width: 16, height: 16, pixels: [255; 4].repeat(256) };
    assert!(blank_reason(&black).unwrap().contains("black"));
    assert!(blank_reason(&white).unwrap().contains("colour"));
    // The golden check refuses a black frame before it looks for a golden: against an existing
    // golden the failure must be the blank check's own.
    let failure = std::panic::catch_unwind(|| check_golden("hover", &black, &GOLDEN)).unwrap_err();
    let message = failure.downcast_ref::<String>().cloned().unwrap_or_default();
    assert!(message.contains("black"), "{message}");
    let Some(mut h) = headless(W, H) else { return };
    // The world without a vehicle is still a picture (ground, grid, sky) ...
    let wide = Camera { distance_m: 9.0, elevation_rad: 0.25, ..three_quarter() };
    let world = h.render(&Scene::default(), &wide).unwrap();
    assert_eq!(blank_reason(&world), None);
    // ... and a camera looking away from everything at the sky alone is not.
    let sky = Camera { elevation_rad: -1.2, ..three_quarter() };
    let img = h.render(&Scene { show_labels: false, ..Scene::default() }, &sky).unwrap();
    assert!(blank_reason(&img).is_some(), "a frame of plain sky passed");
    assert!(difference(&world, &img, 8).pixels_over > 1000);
}

#[test]
fn sizes_of_zero_or_beyond_the_device_limit_are_refused() {
    let Some(h) = headless(8, 8) else { return };
    let limits = h.gpu.device.limits();
    let max = limits.max_texture_dimension_2d;
    // A side within the limit whose readback (rows padded to 256 bytes) is over max_buffer_size.
    let rows = u32::try_from(limits.max_buffer_size / u64::from(4 * max)).unwrap() + 1;
    for (w, hh, needle) in [
        (0, 100, "at least 1 px".to_string()),
        (100, 0, "at least 1 px".to_string()),
        (max + 1, 16, max.to_string()),
        (max, rows.min(max), "max_buffer_size".to_string()),
    ] {
        if rows > max && needle == "max_buffer_size" {
            continue; // this device's buffers hold any frame it can draw
        }
        let gpu = quadlab::render::Gpu::headless().unwrap();
        match Headless::with_gpu(gpu, w, hh, false) {
            Err(e @ GpuError::Size { .. }) => {
                let msg = e.to_string();
                assert!(msg.contains(&format!("{w}x{hh}")) && msg.contains(&needle), "{msg}");
            }
            Err(e) => panic!("{w}x{hh}: wrong error {e}"),
            Ok(_) => panic!("{w}x{hh} was accepted"),
        }
    }
}

/// A frame of a shipped scenario at `time_s` under ABFTSMC, through `camera`.
fn scenario_frame(
    file: &str,
    time_s: f64,
    camera: impl Fn(&quadlab::bridge::SceneTracker) -> Camera,
) -> Option<RgbaImage> {
    let s = scenario(file);
    let req = FrameRequest {
        time_s,
        width: W,
        height: H,
        camera: CameraPreset::Free,
        controller: ControllerKind::Abftsmc,
        msaa: false,
        body_axes: false,
        ghosts: Vec::new(),
    };
    let quadlab::headless::scenario_frame::Flown { tracker, lost, .. } = fly_to(&s, &req).unwrap();
    assert!(lost.is_none());
    let mut h = headless(W, H)?;
    Some(h.render(&tracker.scene().unwrap(), &camera(&tracker)).unwrap())
}

/// A fixed three-quarter camera 1.5 m from the vehicle.
fn near_vehicle(t: &quadlab::bridge::SceneTracker) -> Camera {
    Camera { target_m: t.pose().0, distance_m: 1.5, azimuth_rad: -2.3, elevation_rad: 0.5, ..Camera::default() }
}

#[test]
fn golden_hovering_vehicle() {
    let Some(img) = scenario_frame("hover.toml", 8.0, near_vehicle) else { return };
    check_golden("hover", &img, &GOLDEN);
}

#[test]
fn golden_faulted_rotors() {
    // Paper scenario 2: rotors 1 and 2 at l = 0.5 since t = 20 s.
    let Some(img) = scenario_frame("paper-scenario-2.toml", 21.0, near_vehicle) else { return };
    check_golden("faulted-rotors", &img, &GOLDEN);
}

#[test]
fn golden_trajectories_from_above() {
    // Paper scenario 1 at 30 s from the top: trail, desired path behind and ahead, the target.
    let Some(img) =
        scenario_frame("paper-scenario-1.toml", 30.0, |t| camera_for(t, CameraPreset::Top, W as f32 / H as f32))
    else {
        return;
    };
    check_golden("trajectories-top", &img, &GOLDEN);
}

#[test]
fn a_scene_of_nan_and_infinity_draws_without_panicking_and_the_next_frame_is_whole() {
    let Some(mut h) = headless(W, H) else { return };
    let cam = three_quarter();
    let good = busy_scene();
    let before = h.render(&good, &cam).unwrap();
    let mut bad = busy_scene();
    if let Some(v) = &mut bad.vehicle {
        v.position_m = Vec3::NAN;
        v.world_from_body = Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0);
        v.rotors[0].thrust_n = f32::INFINITY;
        v.rotors[1].effectiveness = f32::NAN;
    }
    bad.trail[3].position_m = Vec3::INFINITY;
    bad.trail_fade_s = f32::NAN;
    bad.grid.half_extent_m = f32::INFINITY;
    bad.target_m = Some(Vec3::NAN);
    h.render(&bad, &cam).unwrap();
    let nan_camera = Camera { distance_m: f32::NAN, ..cam };
    h.render(&good, &nan_camera).unwrap();
    assert!(h.render(&good, &cam).unwrap() == before, "a bad frame changed the next good one");
}
