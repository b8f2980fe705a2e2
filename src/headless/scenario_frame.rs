//! One frame of a scenario at a simulation time: fly to it, build the scene, render it.

use crate::bridge::{BridgeOptions, SceneTracker};
use crate::render::{Camera, CameraPreset, GpuError, RgbaImage};
use crate::runtime::GhostState;
use crate::sim::control::ControllerKind;
use crate::sim::fleet::{Fleet, Seat};
use crate::sim::ghost::{Ghost, GhostSpec};
use crate::sim::scenario::{Scenario, Violation};
use crate::sim::simulator::{LostControl, Status};
use crate::view::GhostTraces;

use super::Headless;

/// What frame to render.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameRequest {
    /// Simulation time of the frame (s), in [0, T].
    pub time_s: f64,
    /// Frame width (px).
    pub width: u32,
    /// Frame height (px).
    pub height: u32,
    /// The camera.
    pub camera: CameraPreset,
    /// The controller flown.
    pub controller: ControllerKind,
    /// Anti-aliasing on (where the adapter supports it).
    pub msaa: bool,
    /// Draw the body axes.
    pub body_axes: bool,
    /// Ghosts flying beside the vehicle, each in its own colour (issue 6).
    pub ghosts: Vec<GhostSpec>,
}

/// A rendered frame and what it shows.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderedFrame {
    /// The pixels.
    pub image: RgbaImage,
    /// The simulation time shown (s): the requested one, or the last sample before control was lost.
    pub shown_time_s: f64,
    /// Set when the run lost control before the requested time.
    pub lost: Option<LostControl>,
    /// The adapter that drew it.
    pub adapter: String,
}

/// Why no frame was made.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// `--time` outside the run.
    #[error("--time {time_s}: must be a finite number of seconds in [0, {duration_s}] (the scenario's duration)")]
    Time {
        /// Requested time (s).
        time_s: f64,
        /// The scenario's T (s).
        duration_s: f64,
    },
    /// The scenario cannot be flown.
    #[error("{0}")]
    Scenario(#[from] Violation),
    /// The GPU failed or refused.
    #[error("{0}")]
    Gpu(#[from] GpuError),
}

/// A run flown to the frame's time.
#[derive(Clone, Debug)]
pub struct Flown {
    /// The primary vehicle's 3D view.
    pub tracker: SceneTracker,
    /// The ghosts' views.
    pub ghosts: GhostTraces,
    /// Set when the primary vehicle lost control before the requested time.
    pub lost: Option<LostControl>,
}

/// Fly `scenario` under the request's controller (and its ghosts, in lockstep) to `time_s`
/// and return what the frame shows there (no GPU needed).
pub fn fly_to(scenario: &Scenario, req: &FrameRequest) -> Result<Flown, RenderError> {
    if !req.time_s.is_finite() || req.time_s < 0.0 || req.time_s > scenario.duration_s {
        return Err(RenderError::Time { time_s: req.time_s, duration_s: scenario.duration_s });
    }
    let mut fleet = Fleet::new(scenario, req.controller, &req.ghosts)?;
    let mut tracker = SceneTracker::new(scenario, req.controller.name(), BridgeOptions::default());
    let mut ghosts = GhostTraces::new(scenario);
    let states = |fleet: &[Ghost]| -> Vec<GhostState> { GhostState::all(fleet) };
    ghosts.sync(scenario, &states(fleet.ghosts()));
    // Samples are taken at t_k = k h; the frame shows the last one at or before time_s.
    let last_k = (req.time_s / scenario.h_s + 1e-9).floor() as u64;
    for _ in 0..=last_k {
        // Each vehicle ends on its own: ghosts fly on after the primary vehicle lost control.
        let stepped = fleet.step(|seat, s| match seat {
            Seat::Primary => tracker.observe(s),
            Seat::Ghost { id, .. } => ghosts.observe(id, s),
        });
        if !stepped {
            break;
        }
    }
    ghosts.sync(scenario, &states(fleet.ghosts()));
    let lost = match fleet.status() {
        Status::Lost(l) => Some(l),
        _ => None,
    };
    Ok(Flown { tracker, ghosts, lost })
}

/// The camera of `preset` for the tracker's last sample, in a frame of `aspect` = width / height.
pub fn camera_for(tracker: &SceneTracker, preset: CameraPreset, aspect: f32) -> Camera {
    let (vehicle, heading) = tracker.pose();
    let (lo, hi) = tracker.framing();
    Camera::preset(preset, vehicle, heading, lo, hi, aspect)
}

/// Render the frame of `scenario` that `req` asks for.
pub fn render_scenario(scenario: &Scenario, req: &FrameRequest) -> Result<RenderedFrame, RenderError> {
    let Flown { tracker, ghosts, lost } = fly_to(scenario, req)?;
    let mut headless = Headless::new(req.width, req.height, req.msaa)?;
    let mut scene = tracker.scene().ok_or(RenderError::Time { time_s: req.time_s, duration_s: scenario.duration_s })?;
    scene.show_body_axes = req.body_axes;

    if let Some(l) = lost {
        scene.caption.push(format!("lost control at t = {:.3} s", l.t_fail_s));
    }
    let aspect = req.width as f32 / req.height as f32;
    let mut camera = camera_for(&tracker, req.camera, aspect);
    let spacing = crate::ghost_view::ghost_spacing_m(scenario);
    // Every vehicle in view: the row of ghosts drawn side by side fits the frame.
    let margin = 2.0 * scenario.vehicle.arm_m as f32;
    crate::ghost_view::frame_side_by_side(&mut camera, ghosts.ghosts().len(), spacing, margin, aspect);
    crate::ghost_view::decorate(&ghosts, &mut scene, &req.controller.name().to_uppercase(), spacing, camera.right_m());
    let image = headless.render(&scene, &camera)?;
    Ok(RenderedFrame {
        image,
        shown_time_s: tracker.last().map_or(0.0, |s| s.t_s),
        lost,
        adapter: headless.gpu.adapter_name(),
    })
}
