//! A change to a running simulation and a session log's entry (issue 4: live tuning).

use crate::sim::channels::Rotor;
use crate::sim::control::ControllerKind;
use crate::sim::control::gain_edit::GainEdit;
use crate::sim::disturbance::Disturbance;
use crate::sim::faults::{Fault, FaultSite};
use crate::sim::reference::Reference;
use crate::sim::scenario::Mode;
use crate::sim::vehicle::Uncertainty;

/// A change to a running simulation, applied between two steps (issue 4: live tuning). Its
/// values must keep the scenario's rules ([`check_edit`](crate::sim::scenario::check_edit)):
/// [`Sim::apply`](super::Sim::apply) applies whatever it is given, while the runtime refuses an edit that breaks
/// one (it is neither applied nor logged) and a session log's reader refuses the log.
#[derive(Clone, Debug, PartialEq)]
pub enum Edit {
    /// Switch controller, bumpless where the new law allows (see `Controller::switch`: tanh ↔
    /// sign keeps everything; the barrier methods hand Q̂ over; PID's integrator takes the last
    /// input; ABTSMC and ASMC start on their surfaces).
    Controller(ControllerKind),
    /// New gains for every law (a complete set, stored as its differences from spec §9's
    /// defaults); adaptive gains, phases and integrators carry over.
    Gains(GainEdit),
    /// Add a fault (it multiplies with any other on the same actuator).
    InjectFault(Fault),
    /// Remove every fault: all actuators healthy from the next step.
    ClearFaults,
    /// Remove the faults of one actuator.
    ClearFault(Rotor),
    /// New disturbance settings (on/off, amplitude and frequency scales), from the next step.
    Disturbance(Disturbance),
    /// New parametric uncertainty: the plant's true mass, inertias and drag change from the next
    /// step (a payload picked up or dropped); the controllers' nominal model stays (spec §4.1).
    Uncertainty(Uncertainty),
    /// A new desired trajectory, evaluated at the run's clock from the next step (a reference
    /// that is elsewhere at `t` is a step in the set point).
    Reference(Reference),
    /// Fly in position mode (the outer loop makes φ_d, θ_d) or attitude mode (they come from
    /// the reference), spec §5.3. Into position mode the outer loop starts afresh and the
    /// command filters start at the current attitude and rates, so φ_d, θ_d do not jump.
    Mode(Mode),
    /// Where faults act: on the rotors or on the virtual input channels (spec §3.5).
    Site(FaultSite),
}

impl Edit {
    /// Whether the edit changes the scenario every vehicle flies (faults, disturbance,
    /// uncertainty, reference, mode, fault site) rather than the controller of one vehicle
    /// (controller and gains). Ghosts take the shared ones only (`crate::sim::ghost`).
    pub fn is_shared(&self) -> bool {
        match self {
            Edit::Controller(_) | Edit::Gains(_) => false,
            Edit::InjectFault(_)
            | Edit::ClearFaults
            | Edit::ClearFault(_)
            | Edit::Disturbance(_)
            | Edit::Uncertainty(_)
            | Edit::Reference(_)
            | Edit::Mode(_)
            | Edit::Site(_) => true,
        }
    }
}

/// An edit as a session log keeps it: applied before step `step`, at simulation time `t_s`.
///
/// A live session is its scenario plus these, in order of `step`; `crate::runtime::replay` re-runs
/// one and `crate::sim::scenario::SessionFile` stores one.
#[derive(Clone, Debug, PartialEq)]
pub struct LoggedEdit {
    /// The index k of the first step that ran with the edit.
    pub step: u64,
    /// `t_k = k h` (s).
    pub t_s: f64,
    /// The edit.
    pub edit: Edit,
}

/// Appends `entry` to a live session's `log` unless the log already holds
/// [`MAX_EDITS`](crate::sim::scenario::MAX_EDITS), the most a session log may hold; says whether it
/// did. An edit refused here must not be applied either, or the live run and the replay of its
/// log would differ.
pub fn log_edit(log: &mut Vec<LoggedEdit>, entry: LoggedEdit) -> bool {
    if log.len() >= crate::sim::scenario::MAX_EDITS {
        return false;
    }
    log.push(entry);
    true
}
