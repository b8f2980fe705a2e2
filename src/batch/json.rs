//! The JSON shape of runs and comparisons (issue 2, item 9; other tools read these names).

use super::run::RunOutcome;
use crate::sim::channels::{Channels, Outputs};
use crate::sim::metrics::{Chattering, ErrorIndices};
use serde::Serialize;

/// One run, as `simulate --json` prints it and `compare --json` lists it.
#[derive(Serialize)]
pub struct RunJson {
    /// Controller name.
    pub controller: &'static str,
    /// The gain set's label (`compare --gains LABEL=FILE`, a ghost's own gains); the key is
    /// left out for a run on the scenario's gains, so those runs print as before.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// Whether the run stopped early.
    pub lost_control: bool,
    /// First failing sample time (s), or null.
    pub t_fail: Option<f64>,
    /// Why it stopped, or null (an addition to the shape).
    pub reason: Option<String>,
    /// IAE, ISE, ITAE per output over the whole run.
    pub indices: Outputs<ErrorIndices>,
    /// The same over the post-fault window.
    pub post_fault_indices: Outputs<ErrorIndices>,
    /// Start of the post-fault window (s), or null without a fault (an addition).
    pub t_fault: Option<f64>,
    /// Chattering figures: the agreed `tv_u`, `tv_omega`, `hf_rms_u` (on [t_f, T], or on
    /// [5 s, T] without a fault) and the additions `tv_u_per_s`, `hf_rms_u_from_5s`,
    /// `tv_surface`.
    pub chattering: Chattering,
    /// t̄ per channel (s), null where none.
    pub t_bar: Channels<Option<f64>>,
    /// Breaches per channel.
    pub breaches: Channels<u64>,
    /// Largest adaptive gain per channel, null for fixed-gain methods (an addition).
    pub max_gain: Channels<Option<f64>>,
    /// Adaptive gain at the end of the run per channel, null for fixed-gain methods (an addition).
    pub final_gain: Channels<Option<f64>>,
    /// Largest applied rotor speed (rad/s).
    pub max_rotor_speed: f64,
    /// RK4 steps done.
    pub steps: u64,
    /// Wall-clock seconds.
    pub wall_s: f64,
}

/// A comparison: `{"scenario": str, "runs": [run, ...]}`.
#[derive(Serialize)]
pub struct CompareJson {
    /// Scenario name.
    pub scenario: String,
    /// The runs in the order asked.
    pub runs: Vec<RunJson>,
}

impl RunJson {
    /// The JSON of one outcome.
    pub fn of(o: &RunOutcome) -> RunJson {
        let r = &o.report;
        RunJson {
            controller: r.controller.name(),
            label: o.label.clone(),
            lost_control: r.lost_control.is_some(),
            t_fail: r.lost_control.map(|l| l.t_fail_s),
            reason: r.lost_control.map(|l| l.reason.to_string()),
            indices: r.indices,
            post_fault_indices: r.post_fault_indices,
            t_fault: r.fault_time_s,
            chattering: r.chattering,
            t_bar: r.t_bar_s,
            breaches: r.breaches,
            max_gain: r.max_gain,
            final_gain: r.final_gain,
            max_rotor_speed: r.max_rotor_speed_radps,
            steps: r.steps,
            wall_s: o.wall_s,
        }
    }
}
