//! What a run reports (spec §6) and how it stands: lost control and its reasons (spec §5.2,
//! §12.7), the run report, the status.

use crate::sim::channels::{Channel, Channels, Outputs};
use crate::sim::control::ControllerKind;
use crate::sim::metrics::{Chattering, ErrorIndices};

/// |φ| or |θ| at or beyond this ends the run (rad), spec §5.2.
pub const MAX_TILT_RAD: f64 = 1.5;
/// Position error beyond this ends a position-mode run (m), spec §5.2.
pub const MAX_POSITION_ERROR_M: f64 = 100.0;

/// Why a run stopped early.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LostReason {
    /// A state component became NaN or infinite.
    NonFiniteState,
    /// The controller asked for a NaN or infinite input on a channel.
    NonFiniteCommand(Channel),
    /// The commanded inputs overflowed the rotor speeds or applied inputs.
    NonFiniteRotorSpeed,
    /// Roll reached ±1.5 rad (the value, rad).
    RollLimit(f64),
    /// Pitch reached ±1.5 rad (the value, rad).
    PitchLimit(f64),
    /// The position error exceeded 100 m (the error, m).
    PositionError(f64),
    /// In attitude mode, the altitude error exceeded 100 m (the error, m).
    AltitudeError(f64),
}

impl std::fmt::Display for LostReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LostReason::NonFiniteState => write!(f, "the state became non-finite"),
            LostReason::NonFiniteCommand(c) => write!(f, "the {} input became non-finite", c.name()),
            LostReason::NonFiniteRotorSpeed => write!(f, "the rotor speeds became non-finite"),
            LostReason::RollLimit(v) => write!(f, "roll reached {v:.3} rad (limit ±{MAX_TILT_RAD})"),
            LostReason::PitchLimit(v) => write!(f, "pitch reached {v:.3} rad (limit ±{MAX_TILT_RAD})"),
            LostReason::PositionError(v) => {
                write!(f, "position error reached {v:.1} m (limit {MAX_POSITION_ERROR_M} m)")
            }
            LostReason::AltitudeError(v) => {
                write!(f, "altitude error reached {v:.1} m (limit {MAX_POSITION_ERROR_M} m)")
            }
        }
    }
}

/// A run that lost control: when and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LostControl {
    /// The first failing sample time `t_k` (s).
    pub t_fail_s: f64,
    /// What failed.
    pub reason: LostReason,
}

/// Everything a run reports (spec §6), up to `t_fail` when it lost control.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunReport {
    /// The controller flown.
    pub controller: ControllerKind,
    /// `Some` if the run stopped early.
    pub lost_control: Option<LostControl>,
    /// IAE, ISE, ITAE over the whole run.
    pub indices: Outputs<ErrorIndices>,
    /// The same over `[t_f, T]` (zero without a fault or before it).
    pub post_fault_indices: Outputs<ErrorIndices>,
    /// Start of the post-fault window (s), `None` without a fault.
    pub fault_time_s: Option<f64>,
    /// TV and HF-RMS figures.
    pub chattering: Chattering,
    /// t̄ per channel (barrier methods; `None` otherwise or when never reached).
    pub t_bar_s: Channels<Option<f64>>,
    /// Barrier breaches per channel (zero for methods without a barrier).
    pub breaches: Channels<u64>,
    /// Largest adaptive gain seen per channel (`None` for fixed-gain methods).
    pub max_gain: Channels<Option<f64>>,
    /// The adaptive gain of the last control sample per channel (`None` for fixed-gain methods).
    pub final_gain: Channels<Option<f64>>,
    /// Largest applied rotor speed (rad/s).
    pub max_rotor_speed_radps: f64,
    /// RK4 steps done.
    pub steps: u64,
    /// Simulated time covered (s): T, or `t_fail`.
    pub flown_s: f64,
}

/// Where a run stands.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Status {
    /// More steps to go.
    Running,
    /// All N steps done.
    Finished,
    /// Stopped early.
    Lost(LostControl),
}
