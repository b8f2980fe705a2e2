//! The camera as plain data: an orbit about a target point, so a test or a video can set it exactly.
//!
//! The eye sits at `target + distance · (cos e cos a, cos e sin a, sin e)` for azimuth `a` and
//! elevation `e`; the view's up vector is the one orthogonal to the line of sight in the vertical
//! plane, so the top view (e = 90°) is well defined.

use glam::{Mat4, Vec2, Vec3};

/// Closest rendered distance (m). There is no far plane: the projection is infinite with reversed
/// depth (1 at the near plane, 0 at infinity), which keeps f32 depth precise at any distance.
pub const NEAR_M: f32 = 0.05;
/// Elevation limits (rad): just short of straight down and straight up.
pub const MAX_ELEVATION_RAD: f32 = 1.5706;
/// Distance limits (m).
pub const DISTANCE_RANGE_M: (f32, f32) = (0.2, 500.0);

/// Field of view of the top and side views (rad): narrow, so that they read almost like plans.
pub const ORTHO_LIKE_FOV_RAD: f32 = 0.35;

/// The preset views of issue 3.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraPreset {
    /// Behind and above the vehicle, along its heading, following it.
    Chase,
    /// Straight down on the whole path, x to the right and y up the frame.
    Top,
    /// From −y towards +y, level: altitude against x.
    Side,
    /// A three-quarter view of the whole path; free to orbit, pan and zoom.
    Free,
}

impl CameraPreset {
    /// Every preset, in the order the UI lists them.
    pub const ALL: [CameraPreset; 4] = [CameraPreset::Chase, CameraPreset::Top, CameraPreset::Side, CameraPreset::Free];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            CameraPreset::Chase => "chase",
            CameraPreset::Top => "top",
            CameraPreset::Side => "side",
            CameraPreset::Free => "free",
        }
    }

    /// The preset called `name`, if any.
    pub fn from_name(name: &str) -> Option<CameraPreset> {
        CameraPreset::ALL.into_iter().find(|p| p.name() == name)
    }
}

/// The top share of a fitted view's height kept for the caption (five lines at 720p).
const CAPTION_BAND: f32 = 0.2;
/// The bottom share kept for the key.
const KEY_BAND: f32 = 0.1;
/// How far above the vehicle (m, along the view's up) the chase camera aims: the vehicle sits
/// below the frame's centre, clear of the caption.
const CHASE_RAISE_M: f32 = 0.1;

/// An orbit camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The point looked at (m, world).
    pub target_m: Vec3,
    /// Eye-to-target distance (m).
    pub distance_m: f32,
    /// Azimuth of the eye about the target (rad, from +x towards +y).
    pub azimuth_rad: f32,
    /// Elevation of the eye above the target (rad, −π/2..π/2).
    pub elevation_rad: f32,
    /// Vertical field of view (rad).
    pub fov_y_rad: f32,
    /// Keep the vehicle centred: the caller moves `target_m` to it every frame ([`Camera::follow`]).
    pub follow: bool,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            target_m: Vec3::ZERO,
            distance_m: 6.0,
            azimuth_rad: -2.2,
            elevation_rad: 0.5,
            fov_y_rad: 45f32.to_radians(),
            follow: false,
        }
    }
}

impl Camera {
    /// The camera of `preset` for a vehicle at `vehicle_m` heading `heading_rad`, with the scene
    /// inside the box `scene_lo_m`..`scene_hi_m`, in a frame of `aspect` = width / height: the top
    /// view frames the box's x-y extent, the side view its x-z extent, the free view all of it.
    /// Non-finite inputs fall back to the origin and a 2 m box, never to a NaN camera.
    pub fn preset(
        preset: CameraPreset,
        vehicle_m: Vec3,
        heading_rad: f32,
        scene_lo_m: Vec3,
        scene_hi_m: Vec3,
        aspect: f32,
    ) -> Camera {
        let base = Camera::default();
        let (lo, hi) = if scene_lo_m.is_finite() && scene_hi_m.is_finite() {
            (scene_lo_m.min(scene_hi_m), scene_lo_m.max(scene_hi_m))
        } else {
            (Vec3::splat(-1.0), Vec3::splat(1.0))
        };
        let center = 0.5 * (lo + hi);
        let vehicle_m = if vehicle_m.is_finite() { vehicle_m } else { center };
        let heading_rad = if heading_rad.is_finite() { heading_rad } else { 0.0 };
        let aspect = if aspect.is_finite() && aspect > 0.0 { aspect } else { 16.0 / 9.0 };
        let half = 0.5 * (hi - lo);
        // Fit the frame's height and width (a horizontal half-extent r needs r / aspect of height),
        // measured from the near face of the box (depth = half the box along the view).
        // The box goes in the band between the caption (top) and the key (bottom) so that
        // neither covers the vehicle (issue 16, item 4): fitted to the band's height, with the
        // target raised so that the box's centre is the band's.
        let band = 1.0 - CAPTION_BAND - KEY_BAND;
        let fit = |c: Camera, vertical: f32, horizontal: f32, depth: f32| {
            let distance_m = c.fit_distance_m(vertical.max(horizontal / aspect) / band) + depth;
            let half_view_m = distance_m * (0.5 * c.fov_y_rad).tan();
            Camera { distance_m, target_m: c.target_m + c.up() * (CAPTION_BAND - KEY_BAND) * half_view_m, ..c }
        };
        match preset {
            // Close and low, aimed a little above the vehicle: it fills the middle of the frame
            // below the caption, with the horizon in view rather than half a frame of ground.
            CameraPreset::Chase => {
                let c = Camera {
                    target_m: vehicle_m,
                    distance_m: 1.55,
                    azimuth_rad: heading_rad + std::f32::consts::PI,
                    elevation_rad: 17f32.to_radians(),
                    follow: true,
                    ..base
                };
                Camera { target_m: vehicle_m + c.up() * CHASE_RAISE_M, ..c }
            }
            CameraPreset::Top => fit(
                Camera {
                    target_m: center,
                    azimuth_rad: -std::f32::consts::FRAC_PI_2,
                    elevation_rad: MAX_ELEVATION_RAD,
                    fov_y_rad: ORTHO_LIKE_FOV_RAD,
                    ..base
                },
                half.y,
                half.x,
                half.z,
            ),
            CameraPreset::Side => fit(
                Camera {
                    target_m: center,
                    azimuth_rad: -std::f32::consts::FRAC_PI_2,
                    elevation_rad: 4f32.to_radians(),
                    fov_y_rad: ORTHO_LIKE_FOV_RAD,
                    ..base
                },
                half.z,
                half.x,
                half.y,
            ),
            // Aimed at the upper part of the box, where the vehicle flies, not at the empty middle.
            CameraPreset::Free => fit(
                Camera {
                    target_m: center.with_z(lo.z + 0.65 * (hi.z - lo.z)),
                    azimuth_rad: -2.2,
                    elevation_rad: 32f32.to_radians(),
                    ..base
                },
                half.length(),
                half.length(),
                0.0,
            ),
        }
    }

    /// The distance at which a sphere of `radius_m` fills the frame's height with a margin.
    pub fn fit_distance_m(&self, radius_m: f32) -> f32 {
        let r = radius_m.max(0.3);
        (1.08 * r / (0.5 * self.fov_y_rad).sin()).clamp(DISTANCE_RANGE_M.0, DISTANCE_RANGE_M.1)
    }

    /// Unit vector from the target towards the eye.
    fn back(&self) -> Vec3 {
        let (se, ce) = self.elevation_rad.sin_cos();
        let (sa, ca) = self.azimuth_rad.sin_cos();
        Vec3::new(ce * ca, ce * sa, se)
    }

    /// The horizontal unit vector pointing to the right of the view (world, z = 0).
    pub fn right_m(&self) -> Vec3 {
        let (sa, ca) = self.azimuth_rad.sin_cos();
        Vec3::new(-sa, ca, 0.0)
    }

    /// The eye position (m, world).
    pub fn eye_m(&self) -> Vec3 {
        self.target_m + self.distance_m * self.back()
    }

    /// The view's up vector: orthogonal to the line of sight, in its vertical plane.
    fn up(&self) -> Vec3 {
        let (se, ce) = self.elevation_rad.sin_cos();
        let (sa, ca) = self.azimuth_rad.sin_cos();
        Vec3::new(-se * ca, -se * sa, ce)
    }

    /// World → clip for a viewport of aspect `width / height`: wgpu's clip space (depth 0..1,
    /// y up; glam's `directx` convention), reversed and infinite (depth 1 at [`NEAR_M`], 0 at
    /// infinity; the pipelines compare with `GreaterEqual` and clear to 0).
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let view = glam::camera::rh::view::look_at_mat4(self.eye_m(), self.target_m, self.up());
        let proj =
            glam::camera::rh::proj::directx::perspective_infinite_reverse(self.fov_y_rad, aspect.max(1e-3), NEAR_M);
        proj * view
    }

    /// Where `world_m` lands in a `width × height` frame, in pixels from the top-left corner;
    /// `None` when it is behind the eye.
    pub fn project_px(&self, world_m: Vec3, width: u32, height: u32) -> Option<Vec2> {
        let (w, h) = (width as f32, height as f32);
        let clip = self.view_proj(w / h) * world_m.extend(1.0);
        if clip.w <= 0.0 {
            return None;
        }
        let ndc = clip.truncate() / clip.w;
        Some(Vec2::new((ndc.x + 1.0) * 0.5 * w, (1.0 - ndc.y) * 0.5 * h))
    }

    /// Orbit by a mouse drag of (`dx_px`, `dy_px`) in a viewport `height_px` tall.
    pub fn orbit(&mut self, dx_px: f32, dy_px: f32, height_px: f32) {
        let rad_per_px = std::f32::consts::PI / height_px.max(1.0);
        self.azimuth_rad -= dx_px * rad_per_px;
        self.elevation_rad = (self.elevation_rad + dy_px * rad_per_px).clamp(-MAX_ELEVATION_RAD, MAX_ELEVATION_RAD);
    }

    /// Zoom by `steps` wheel notches (positive: closer), 10 % per notch.
    pub fn zoom(&mut self, steps: f32) {
        self.distance_m = (self.distance_m * 0.9f32.powf(steps)).clamp(DISTANCE_RANGE_M.0, DISTANCE_RANGE_M.1);
    }

    /// Pan so that the point under the cursor follows a drag of (`dx_px`, `dy_px`) in a viewport
    /// `height_px` tall. Panning ends a follow.
    pub fn pan(&mut self, dx_px: f32, dy_px: f32, height_px: f32) {
        let m_per_px = 2.0 * self.distance_m * (0.5 * self.fov_y_rad).tan() / height_px.max(1.0);
        let right = self.up().cross(self.back()).normalize_or_zero();
        self.target_m += (-dx_px * right + dy_px * self.up()) * m_per_px;
        self.follow = false;
    }

    /// Centre on the vehicle when following.
    pub fn follow(&mut self, vehicle_m: Vec3) {
        if self.follow {
            self.target_m = vehicle_m;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn the_target_projects_to_the_centre() {
        for preset in CameraPreset::ALL {
            let c = Camera::preset(
                preset,
                Vec3::new(1.0, 2.0, 3.0),
                0.3,
                Vec3::new(-1.0, -2.0, 0.0),
                Vec3::new(2.0, 2.0, 4.0),
                1.6,
            );
            let p = c.project_px(c.target_m, 320, 200).unwrap_or(Vec2::NAN);
            assert!(c.distance_m > 0.0, "{preset:?}");
            assert_relative_eq!(p.x, 160.0, epsilon = 1e-2);
            assert_relative_eq!(p.y, 100.0, epsilon = 1e-2);
        }
    }

    #[test]
    fn top_view_has_x_right_and_y_up() {
        let c = Camera::preset(CameraPreset::Top, Vec3::ZERO, 0.0, Vec3::splat(-2.0), Vec3::splat(2.0), 1.0);
        let o = c.project_px(Vec3::ZERO, 200, 200).unwrap_or(Vec2::NAN);
        let x = c.project_px(Vec3::X, 200, 200).unwrap_or(Vec2::NAN);
        let y = c.project_px(Vec3::Y, 200, 200).unwrap_or(Vec2::NAN);
        assert!(x.x > o.x + 10.0 && (x.y - o.y).abs() < 0.5, "{o} {x}");
        assert!(y.y < o.y - 10.0 && (y.x - o.x).abs() < 0.5, "{o} {y}");
    }

    #[test]
    fn chase_looks_along_the_heading() {
        let c = Camera::preset(CameraPreset::Chase, Vec3::ZERO, 0.0, Vec3::ZERO, Vec3::ONE, 1.0);
        assert!(c.eye_m().x < 0.0 && c.eye_m().z > 0.0);
        assert!(c.follow);
    }

    #[test]
    fn top_and_side_views_hold_the_box_in_a_portrait_frame_too() {
        let (lo, hi) = (Vec3::new(-4.0, -1.0, 0.0), Vec3::new(4.0, 1.0, 3.0));
        for (w, h) in [(1280u32, 720u32), (360, 640)] {
            for preset in [CameraPreset::Top, CameraPreset::Side, CameraPreset::Free] {
                let c = Camera::preset(preset, Vec3::ZERO, 0.0, lo, hi, w as f32 / h as f32);
                for corner in [lo, hi, Vec3::new(lo.x, hi.y, hi.z), Vec3::new(hi.x, lo.y, lo.z)] {
                    let p = c.project_px(corner, w, h).unwrap_or(Vec2::NAN);
                    assert!(
                        p.x >= 0.0 && p.x <= w as f32 && p.y >= 0.0 && p.y <= h as f32,
                        "{preset:?} {w}x{h}: {corner} at {p}"
                    );
                }
            }
        }
    }

    #[test]
    fn every_preset_keeps_the_vehicle_clear_of_the_caption_and_the_key() {
        // The caption takes the top fifth of the frame, the key the bottom tenth (issue 16,
        // item 4): a vehicle anywhere in the scene box shows between them in every preset.
        let (lo, hi) = (Vec3::new(-3.0, -2.0, 0.0), Vec3::new(3.0, 2.0, 3.0));
        let (w, h) = (1280u32, 720u32);
        for preset in CameraPreset::ALL {
            for vehicle in [lo, hi, Vec3::new(lo.x, hi.y, hi.z), Vec3::new(hi.x, lo.y, 1.5), 0.5 * (lo + hi)] {
                let c = Camera::preset(preset, vehicle, 0.3, lo, hi, w as f32 / h as f32);
                let p = c.project_px(vehicle, w, h).unwrap_or(Vec2::NAN);
                assert!(
                    p.y > CAPTION_BAND * h as f32 && p.y < (1.0 - KEY_BAND) * h as f32,
                    "{preset:?}: a vehicle at {vehicle} shows at {p}, under the caption or the key"
                );
            }
        }
        // Chase: below the frame's centre, where the caption is furthest away.
        let c = Camera::preset(CameraPreset::Chase, Vec3::ZERO, 0.0, lo, hi, 16.0 / 9.0);
        assert!(c.project_px(Vec3::ZERO, w, h).is_some_and(|p| p.y > 0.5 * h as f32 + 10.0));
    }

    #[test]
    fn non_finite_inputs_give_a_finite_camera() {
        for preset in CameraPreset::ALL {
            let c =
                Camera::preset(preset, Vec3::NAN, f32::NAN, Vec3::splat(f32::NEG_INFINITY), Vec3::INFINITY, f32::NAN);
            assert!(c.eye_m().is_finite() && c.view_proj(1.5).is_finite(), "{preset:?}: {c:?}");
        }
    }

    #[test]
    fn points_behind_the_eye_do_not_project() {
        let c = Camera::default();
        let behind = c.eye_m() + (c.eye_m() - c.target_m);
        assert_eq!(c.project_px(behind, 100, 100), None);
    }

    #[test]
    fn orbit_zoom_pan_stay_in_range() {
        let mut c = Camera { follow: true, ..Camera::default() };
        c.orbit(0.0, 1e6, 100.0);
        assert_eq!(c.elevation_rad, MAX_ELEVATION_RAD);
        c.zoom(1e3);
        assert_eq!(c.distance_m, DISTANCE_RANGE_M.0);
        c.zoom(-1e3);
        assert_eq!(c.distance_m, DISTANCE_RANGE_M.1);
        let before = c.target_m;
        c.pan(10.0, 0.0, 100.0);
        assert!(c.target_m != before && !c.follow);
        c.follow(Vec3::ONE);
        assert!(c.target_m != Vec3::ONE);
    }

    #[test]
    fn preset_names_round_trip() {
        for p in CameraPreset::ALL {
            assert_eq!(CameraPreset::from_name(p.name()), Some(p));
        }
        assert_eq!(CameraPreset::from_name("orbit"), None);
    }
}
