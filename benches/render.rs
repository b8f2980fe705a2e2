//! Off-screen render throughput: frames per second at 1280x720 including the readback, on the
//! adapter `render::gpu` picks (here: Mesa's lavapipe on the CPU). Target (issue 3): at least 60
//! frames per second for the 3D scene.
//!
//! `cargo bench --bench render` prints the figures; `QUADLAB_BENCH_FRAMES` sets the frames per
//! case (default 120). The scene is paper scenario 2 at 21 s (two faulty rotors, trail, desired
//! path, labels, caption) through the chase and top cameras, with and without MSAA.
#![allow(clippy::unwrap_used)]

use quadlab::files::load_scenario;
use quadlab::headless::scenario_frame::{camera_for, fly_to};
use quadlab::headless::{FrameRequest, Headless};
use quadlab::render::CameraPreset;
use quadlab::render::draw_list;
use quadlab::sim::control::ControllerKind;
use std::path::PathBuf;
use std::time::Instant;

fn main() {
    let frames: usize = std::env::var("QUADLAB_BENCH_FRAMES").ok().and_then(|v| v.parse().ok()).unwrap_or(120);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper-scenario-2.toml");
    let s = load_scenario(&path).unwrap_or_else(|e| panic!("{e}"));
    let (w, h) = (1280, 720);
    let req = FrameRequest {
        time_s: 21.0,
        width: w,
        height: h,
        camera: CameraPreset::Chase,
        controller: ControllerKind::Abftsmc,
        msaa: true,
        body_axes: false,
        ghosts: Vec::new(),
    };
    let tracker = fly_to(&s, &req).unwrap().tracker;
    let scene = tracker.scene().unwrap();
    println!("render throughput at {w}x{h}, {frames} frames per case, readback included");
    for msaa in [true, false] {
        let mut headless = Headless::new(w, h, msaa).unwrap_or_else(|e| panic!("{e}"));
        if msaa {
            println!("adapter: {}", headless.gpu.adapter_name());
        }
        for preset in [CameraPreset::Chase, CameraPreset::Top] {
            let camera = camera_for(&tracker, preset, w as f32 / h as f32);
            let list = draw_list::build(&scene, &camera, w, h);
            // Warm-up: pipelines compiled, buffers grown.
            for _ in 0..5 {
                headless.render(&scene, &camera).unwrap();
            }
            let t0 = Instant::now();
            for _ in 0..frames {
                headless.render(&scene, &camera).unwrap();
            }
            let secs = t0.elapsed().as_secs_f64();
            let t1 = Instant::now();
            for _ in 0..frames {
                std::hint::black_box(draw_list::build(&scene, &camera, w, h));
            }
            let build_us = t1.elapsed().as_secs_f64() / frames as f64 * 1e6;
            println!(
                "{:<6} msaa x{:<2} {:>7.1} frames/s  {:>6.2} ms/frame  (draw list on the CPU {:.0} us: {} meshes, {} line segments)",
                preset.name(),
                headless.samples(),
                frames as f64 / secs,
                secs / frames as f64 * 1e3,
                build_us,
                list.instance_count(),
                list.world_lines.len() + list.overlay_lines.len()
            );
        }
    }
}
