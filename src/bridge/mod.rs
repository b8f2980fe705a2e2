//! The one place that knows both the simulation and the renderer: it turns samples of a run into
//! a [`Scene`](crate::render::Scene) (f64 nalgebra → f32 glam) and keeps what a frame needs from the past, the flown
//! trail and the blade angles.

use glam::{EulerRot, Quat, Vec3};

mod tracker;
pub use tracker::SceneTracker;

/// Hub directions of rotors 1-4 in the body frame (x forward, y left), in arm lengths.
///
/// They follow from the mixer of spec §3.2: `u_φ = bℓ(w2 − w4)` and `u_θ = bℓ(w1 − w3)` with the
/// torque `r × F` of a thrust `F` along body z at `r = (x, y, 0)` being `(yF, −xF, 0)` put rotor
/// 2 at +y and 4 at −y, rotor 1 at −x (behind) and 3 at +x (the front). A test checks this
/// against `Mixer::forward`.
pub const ROTOR_LAYOUT: [[f64; 2]; 4] = [[-1.0, 0.0], [0.0, 1.0], [1.0, 0.0], [0.0, -1.0]];

/// Spin sense of rotors 1-4 about body +z (+1 counter-clockwise from above). Rotors 2 and 4 give
/// the body a positive yaw reaction (spec §3.2), so they themselves turn clockwise.
pub const SPIN_SENSE: [f32; 4] = [1.0, -1.0, 1.0, -1.0];

/// Rotor radius as drawn, in arm lengths (the spec gives none; 0.45 ℓ is a common proportion).
pub const ROTOR_RADIUS_ARMS: f64 = 0.45;

/// The thrust band of each rotor covers this much of the latest flight (s): a frame of a 25
/// frames/s video and a bit more, so that chattering between frames shows in every frame.
pub const THRUST_RANGE_S: f64 = 0.04;

/// A framing box wider than this (m) is replaced by one around the vehicle.
pub const FAR_DRIFT_M: f32 = 60.0;

/// How the bridge shapes a scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BridgeOptions {
    /// Trail length kept (s of flight).
    pub trail_s: f64,
    /// Spacing of trail points (s).
    pub trail_every_s: f64,
    /// Desired trajectory drawn behind the target (s).
    pub desired_behind_s: f64,
    /// Desired trajectory drawn ahead of the target (s).
    pub desired_ahead_s: f64,
    /// Sampling of the desired trajectory (s).
    pub desired_every_s: f64,
}

impl Default for BridgeOptions {
    fn default() -> Self {
        BridgeOptions {
            trail_s: 12.0,
            trail_every_s: 0.02,
            desired_behind_s: 15.0,
            desired_ahead_s: 10.0,
            desired_every_s: 0.05,
        }
    }
}

/// f64 simulation vector → f32 render vector.
pub fn to_vec3(v: &nalgebra::Vector3<f64>) -> Vec3 {
    Vec3::new(v.x as f32, v.y as f32, v.z as f32)
}

/// Body → world rotation of ZYX Euler angles (φ, θ, ψ): `R = Rz(ψ) Ry(θ) Rx(φ)` (spec §3.4).
pub fn world_from_body(euler_rad: &nalgebra::Vector3<f64>) -> Quat {
    Quat::from_euler(EulerRot::ZYX, euler_rad.z as f32, euler_rad.y as f32, euler_rad.x as f32)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::channels::Channels;
    use crate::sim::mixer::Mixer;
    use crate::sim::vehicle::Vehicle;

    #[test]
    fn rotor_layout_matches_the_mixer_torques() {
        let v = Vehicle::PAPER;
        let mixer = Mixer::new(&v, None);
        for j in 0..4 {
            let mut w = [0.0; 4];
            w[j] = 1.0;
            let u: Channels<f64> = mixer.forward(&w);
            // τ = r × (0, 0, bw) = (y b w, −x b w, 0).
            let [x, y] = ROTOR_LAYOUT[j];
            assert!((u.phi - y * v.arm_m * v.thrust_coeff).abs() < 1e-15, "rotor {}", j + 1);
            assert!((u.theta + x * v.arm_m * v.thrust_coeff).abs() < 1e-15, "rotor {}", j + 1);
            // The reaction torque on the body opposes the rotor's spin.
            assert_eq!(u.psi.signum() as f32, -SPIN_SENSE[j], "rotor {}", j + 1);
        }
    }

    #[test]
    fn attitude_quaternion_matches_the_plant_thrust_direction() {
        let e = nalgebra::Vector3::new(0.3, -0.2, 1.1);
        let z = world_from_body(&e) * Vec3::Z;
        let (sf, cf) = e.x.sin_cos();
        let (st, ct) = e.y.sin_cos();
        let (sp, cp) = e.z.sin_cos();
        // Third column of Rz(ψ) Ry(θ) Rx(φ): the thrust direction of the plant (spec §3.4).
        let want = Vec3::new((cp * st * cf + sp * sf) as f32, (sp * st * cf - cp * sf) as f32, (ct * cf) as f32);
        assert!((z - want).length() < 1e-6, "{z} vs {want}");
        let nose = world_from_body(&nalgebra::Vector3::new(0.0, 0.0, std::f64::consts::FRAC_PI_2)) * Vec3::X;
        assert!((nose - Vec3::Y).length() < 1e-6);
    }
}
