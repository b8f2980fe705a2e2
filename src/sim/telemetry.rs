//! Plain data samples of one control step: everything a plot, a CSV or a test may watch.

use super::channels::{Channels, Outputs};
use super::control::laws::ChannelSignals;
use super::reference::RefPoint;
use super::state::State;

/// The signals of control step k at `t_k` (the state before the step).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// `t_k = k h` (s).
    pub t_s: f64,
    /// The sampled state `X_k`.
    pub state: State,
    /// The references of the six outputs fed to the controller and the indices (in position
    /// mode φ and θ are the command-filter outputs, spec §12.10).
    pub reference: Outputs<RefPoint>,
    /// Commanded virtual inputs `u` (N, N m).
    pub u_cmd: Channels<f64>,
    /// Inputs that reached the airframe after faults and clamping (N, N m).
    pub u_applied: Channels<f64>,
    /// Applied rotor speeds Ω_1..Ω_4 (rad/s).
    pub rotor_speed_radps: [f64; 4],
    /// Actuator effectiveness l_1..l_4 in [0, 1].
    pub effectiveness: [f64; 4],
    /// Per-channel controller internals: v, δ (or σ, s), Q̂ (or K̂), phase, integrator.
    pub channels: Channels<ChannelSignals>,
    /// The outer loop's integrators `(∫e_x, ∫e_y)` (m s); zero in attitude mode.
    pub outer_integrators: (f64, f64),
}

impl Sample {
    /// Tracking errors `y − r` of the six outputs.
    pub fn errors(&self) -> Outputs<f64> {
        tracking_errors(&self.state, &self.reference)
    }
}

/// Tracking errors `y − r` of the six outputs of state `x`.
#[inline]
pub fn tracking_errors(x: &State, r: &Outputs<RefPoint>) -> Outputs<f64> {
    Outputs {
        x: x.position_m.x - r.x.value,
        y: x.position_m.y - r.y.value,
        z: x.position_m.z - r.z.value,
        phi: x.euler_rad.x - r.phi.value,
        theta: x.euler_rad.y - r.theta.value,
        psi: x.euler_rad.z - r.psi.value,
    }
}
