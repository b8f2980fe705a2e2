//! The plain per-frame description of what to draw; built by `crate::bridge`, read by the renderer.
//! Metres, radians and newtons, world frame z up (see the module doc of `crate::render`).

use glam::{Quat, Vec2, Vec3};

/// One rotor as drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorView {
    /// Hub position in the body frame (m, true size).
    pub hub_body_m: Vec3,
    /// Spin sense about body +z: +1 counter-clockwise seen from above, −1 clockwise.
    pub spin_sense: f32,
    /// Blade angle about the hub (rad), the integral of the rotor speed.
    pub blade_angle_rad: f32,
    /// Rotor speed Ω (rad/s); the disc blur grows with it.
    pub speed_radps: f32,
    /// Effectiveness l in [0, 1]; sets the colour.
    pub effectiveness: f32,
    /// Thrust this rotor delivers (N); sets the arrow's length.
    pub thrust_n: f32,
    /// The least and greatest thrust over the last few tens of milliseconds (N; both equal
    /// to `thrust_n` when unknown): a wide range is chattering, which one frame's thrust
    /// cannot show, and is drawn as a translucent band along the arrow.
    pub thrust_range_n: [f32; 2],
}

/// The vehicle as drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VehicleView {
    /// Centre of mass (m, world).
    pub position_m: Vec3,
    /// Attitude: body → world.
    pub world_from_body: Quat,
    /// Arm length ℓ (m): the hub distance from the centre.
    pub arm_m: f32,
    /// Rotor radius (m).
    pub rotor_radius_m: f32,
    /// Thrust that one rotor gives at hover (N): an arrow of this thrust is one arm long.
    pub hover_thrust_n: f32,
    /// Rotors 1-4.
    pub rotors: [RotorView; 4],
}

/// One point of the flown trail.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrailPoint {
    /// Position (m, world).
    pub position_m: Vec3,
    /// How long ago the vehicle was here (s, ≥ 0).
    pub age_s: f32,
}

/// A vehicle's name and colour, for the key of a scene where several fly (issue 6).
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleKey {
    /// Its colour (linear RGB): body tint, trail and key swatch.
    pub colour: super::palette::Rgba,
    /// Its name, e.g. "ABFTSMC-SIGN" (and "lost at 12.3 s" once it lost control).
    pub label: String,
}

/// Another vehicle flying the same scenario beside the primary one (a ghost, issue 6).
#[derive(Clone, Debug, PartialEq)]
pub struct GhostView {
    /// The vehicle as drawn (its position already includes any display offset), `None` when
    /// not drawn.
    pub vehicle: Option<VehicleView>,
    /// Its flown trail, oldest first (same offset as the vehicle).
    pub trail: Vec<TrailPoint>,
    /// Its name and colour.
    pub key: VehicleKey,
    /// It lost control: drawn frozen where it stopped, faded.
    pub lost: bool,
}

/// The ground grid: square, on z = 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// Centre (m, world; z ignored).
    pub center_m: Vec3,
    /// Half the side (m).
    pub half_extent_m: f32,
    /// Spacing of the minor lines (m); every fifth line is major.
    pub spacing_m: f32,
    /// Where the scale is written: x numbers along y = `labels_at_m.y`, y numbers along
    /// x = `labels_at_m.x` (clamped to the grid).
    pub labels_at_m: Vec2,
}

/// Everything one frame shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The vehicle, or `None` to draw the world alone.
    pub vehicle: Option<VehicleView>,
    /// The flown trail, oldest first.
    pub trail: Vec<TrailPoint>,
    /// Age at which the trail has faded out (s).
    pub trail_fade_s: f32,
    /// The desired trajectory already passed, oldest first, ending at the target.
    pub desired_behind_m: Vec<Vec3>,
    /// The desired trajectory still ahead, starting at the target.
    pub desired_ahead_m: Vec<Vec3>,
    /// The current target point (m, world).
    pub target_m: Option<Vec3>,
    /// The ground grid.
    pub grid: Grid,
    /// Draw one thrust arrow per rotor.
    pub show_thrust: bool,
    /// Draw the body axes x, y, z.
    pub show_body_axes: bool,
    /// Draw the rotor numbers and the grid scale.
    pub show_labels: bool,
    /// Lines of text at the top-left corner.
    pub caption: Vec<String>,
    /// A key at the bottom-left corner: the two trajectories (frames at least 240 px tall).
    pub show_legend: bool,
    /// Add the rotor colours per effectiveness to the key.
    pub show_rotor_key: bool,
    /// When ghosts fly: the primary vehicle's name and colour (its body tint and trail colour,
    /// and the first line of the vehicles' key). `None`: one vehicle, the plain look.
    pub primary_key: Option<VehicleKey>,
    /// The ghosts, each in its own colour.
    pub ghosts: Vec<GhostView>,
    /// A line under the caption saying how the ghosts are placed (e.g. "ghosts drawn 1 m
    /// apart across the path"), `None` without ghosts.
    pub ghost_note: Option<String>,
    /// The window's UI scale (its text-size control, Ctrl+plus and minus, `--ui-scale`): the
    /// caption, key and labels grow with it as egui's text does (issue 16, item 1).
    pub text_scale: f32,
    /// How long (ms) the rotors' thrust ranges span (`RotorView::thrust_range_n`): the key
    /// names the sleeves "thrust swing, last N ms" (issue 16, item 4).
    pub thrust_range_ms: f32,
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            vehicle: None,
            trail: Vec::new(),
            trail_fade_s: 10.0,
            desired_behind_m: Vec::new(),
            desired_ahead_m: Vec::new(),
            target_m: None,
            grid: Grid { center_m: Vec3::ZERO, half_extent_m: 5.0, spacing_m: 1.0, labels_at_m: Vec2::splat(-5.0) },
            show_thrust: true,
            show_body_axes: false,
            show_labels: true,
            caption: Vec::new(),
            show_legend: true,
            show_rotor_key: true,
            primary_key: None,
            ghosts: Vec::new(),
            ghost_note: None,
            text_scale: 1.0,
            thrust_range_ms: 40.0,
        }
    }
}
