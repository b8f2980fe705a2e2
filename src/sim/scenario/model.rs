//! The validated, typed scenario: everything one run needs (spec §2–§9).

use crate::sim::control::ControllerKind;
use crate::sim::control::gains::ControllerGains;
use crate::sim::disturbance::Disturbance;
use crate::sim::faults::{Fault, FaultSite};
use crate::sim::outer_loop::{CommandFilterGains, OuterLoopGains};
use crate::sim::reference::Reference;
use crate::sim::vehicle::{Uncertainty, Vehicle};

/// How the references reach the inner loop (spec §1, [R-16]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// The outer x/y loop makes φ_d, θ_d through the command filter (default, physical).
    Position,
    /// φ_d, θ_d, ψ_d, z_d straight from the reference; x, y uncontrolled (paper-literal).
    Attitude,
}

impl Mode {
    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Position => "position",
            Mode::Attitude => "attitude",
        }
    }
}

/// Maximum number of steps a scenario may ask for (issue 2, rule 8).
pub const MAX_STEPS: u64 = 100_000_000;

/// Maximum number of faults: each costs a little on every step, and four rotors with a few
/// episodes each need far fewer (quadlab's rule: 15,000 faults fit in 1 MiB and slowed a run
/// a hundredfold).
pub const MAX_FAULTS: usize = 64;

/// A complete, validated scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Short name (shown in tables and JSON).
    pub name: String,
    /// One or more sentences on what the scenario shows.
    pub description: String,
    /// Nominal vehicle (the controllers' model).
    pub vehicle: Vehicle,
    /// Plant mismatch (spec §2.2).
    pub uncertainty: Uncertainty,
    /// Upper rotor speed limit Ω_max (rad/s); `None` is unlimited (spec §3.2).
    pub omega_max_radps: Option<f64>,
    /// Table 2 disturbance (spec §4.3).
    pub disturbance: Disturbance,
    /// Desired trajectory (spec §4.2).
    pub reference: Reference,
    /// Faults, any number, on any actuators.
    pub faults: Vec<Fault>,
    /// Where the faults act.
    pub site: FaultSite,
    /// Reference mode.
    pub mode: Mode,
    /// The controller `simulate` flies by default.
    pub controller: ControllerKind,
    /// Every controller's gains.
    pub gains: ControllerGains,
    /// Outer position loop (position mode).
    pub outer_loop: OuterLoopGains,
    /// Attitude command filter (position mode).
    pub command_filter: CommandFilterGains,
    /// Control and integration step h (s).
    pub h_s: f64,
    /// Run length T (s).
    pub duration_s: f64,
}

impl Scenario {
    /// Number of steps `N = round(T / h)` (spec §12.1).
    pub fn steps(&self) -> u64 {
        // Validation keeps T/h within 1..=MAX_STEPS, so the cast is exact.
        (self.duration_s / self.h_s).round() as u64
    }

    /// The time of the earliest fault, if any: the start of the post-fault index window.
    pub fn fault_time_s(&self) -> Option<f64> {
        crate::sim::faults::first_fault_time_s(&self.faults)
    }
}
