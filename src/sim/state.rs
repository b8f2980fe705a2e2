//! The 12-state vector of the quadrotor (spec §3.1), typed.
//!
//! `X = [x, y, z, φ, θ, ψ, ẋ, ẏ, ż, φ̇, θ̇, ψ̇]`, inertial z up, ZYX Euler angles. This is the only
//! module that knows the numeric order of the twelve components.

use nalgebra::Vector3;

/// The quadrotor's state, or (with the same layout) its time derivative.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct State {
    /// Position `(x, y, z)` in the inertial frame (m), z up.
    pub position_m: Vector3<f64>,
    /// Euler angles `(φ, θ, ψ)` (rad), ZYX convention.
    pub euler_rad: Vector3<f64>,
    /// Velocity `(ẋ, ẏ, ż)` (m/s).
    pub velocity_mps: Vector3<f64>,
    /// Euler-angle rates `(φ̇, θ̇, ψ̇)` (rad/s); the paper's model uses them directly.
    pub euler_rate_radps: Vector3<f64>,
}

/// Names of the twelve components in the order of [`State::to_array`].
pub const STATE_NAMES: [&str; 12] =
    ["x", "y", "z", "phi", "theta", "psi", "vx", "vy", "vz", "phi_dot", "theta_dot", "psi_dot"];

impl State {
    /// `self + k * d`, the RK4 stage combination.
    #[inline]
    pub fn add_scaled(&self, k: f64, d: &State) -> State {
        State {
            position_m: self.position_m + d.position_m * k,
            euler_rad: self.euler_rad + d.euler_rad * k,
            velocity_mps: self.velocity_mps + d.velocity_mps * k,
            euler_rate_radps: self.euler_rate_radps + d.euler_rate_radps * k,
        }
    }

    /// The twelve components in the spec's order.
    pub fn to_array(&self) -> [f64; 12] {
        let (p, e, v, w) = (&self.position_m, &self.euler_rad, &self.velocity_mps, &self.euler_rate_radps);
        [p.x, p.y, p.z, e.x, e.y, e.z, v.x, v.y, v.z, w.x, w.y, w.z]
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
}
