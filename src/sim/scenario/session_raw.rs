//! The session log as written: serde structs with `deny_unknown_fields` (DESIGN §4.6), and the
//! typed → raw half of the edits. [`super::session_edits`] is the raw → typed half.

use super::raw::{RawDisturbance, RawFault, RawMode, RawReference, RawScenario, RawSite, RawUncertainty};
use super::raw_gains::RawControllers;
use super::write::{raw_controllers, raw_disturbance, raw_mode, raw_site, raw_uncertainty};
use super::write_shapes::{raw_fault, raw_reference};
use crate::sim::simulator::{Edit, LoggedEdit};
use serde::{Deserialize, Serialize};

/// The two keys read before anything else, so that a file of another format or version is
/// refused as such rather than for keys this build does not know.
#[derive(Debug, Deserialize)]
pub(super) struct RawHeader {
    pub(super) format: Option<String>,
    pub(super) version: Option<i64>,
}

/// The whole session file.
#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSession {
    pub(super) format: String,
    pub(super) version: i64,
    pub(super) controller: String,
    pub(super) end_step: u64,
    /// Informational (`end_step * h_s`); read and ignored.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) end_t_s: Option<f64>,
    pub(super) scenario: RawScenario,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub(super) edit: Vec<RawEdit>,
    /// Ghosts flying beside the vehicle (version 2).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub(super) ghost: Vec<RawGhost>,
}

/// One `[[ghost]]`: a controller and, when it flies a gain set of its own, its gains (a
/// `[controllers]` table).
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawGhost {
    pub(super) controller: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) gains: Option<RawControllers>,
}

/// The `[[ghost]]` table of `g`.
pub(super) fn raw_ghost(g: &crate::sim::ghost::GhostSpec) -> RawGhost {
    RawGhost { controller: g.controller.name().to_string(), gains: g.gains.as_ref().map(raw_controllers) }
}

/// One `[[edit]]`: its step, its (informational) time and exactly one edit key.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawEdit {
    pub(super) step: u64,
    pub(super) t_s: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) controller: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) clear_faults: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) clear_fault: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) mode: Option<RawMode>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) site: Option<RawSite>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) gains: Option<Box<RawControllers>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) inject_fault: Option<Box<RawFault>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) disturbance: Option<RawDisturbance>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) uncertainty: Option<RawUncertainty>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) reference: Option<Box<RawReference>>,
}

impl RawEdit {
    /// The edit keys, in the order the refusals list them.
    pub(super) const KEYS: [&str; 10] = [
        "controller",
        "gains",
        "inject_fault",
        "clear_faults",
        "clear_fault",
        "disturbance",
        "uncertainty",
        "reference",
        "mode",
        "site",
    ];

    /// The edit keys this table holds, in the order of [`RawEdit::KEYS`].
    pub(super) fn present(&self) -> Vec<&'static str> {
        let set = [
            self.controller.is_some(),
            self.gains.is_some(),
            self.inject_fault.is_some(),
            self.clear_faults.is_some(),
            self.clear_fault.is_some(),
            self.disturbance.is_some(),
            self.uncertainty.is_some(),
            self.reference.is_some(),
            self.mode.is_some(),
            self.site.is_some(),
        ];
        Self::KEYS.into_iter().zip(set).filter_map(|(k, on)| on.then_some(k)).collect()
    }
}

/// A step as TOML writes it: an integer of at most `i64::MAX`. A larger one (far beyond
/// [`MAX_STEPS`](super::MAX_STEPS), so refused when read) is written as `i64::MAX`.
pub(super) fn raw_step(step: u64) -> u64 {
    step.min(i64::MAX.unsigned_abs())
}

/// The `[[edit]]` table of `e`, with every value of its edit explicit.
pub(super) fn raw_edit(e: &LoggedEdit) -> RawEdit {
    let base = RawEdit { step: raw_step(e.step), t_s: e.t_s, ..RawEdit::default() };
    match &e.edit {
        Edit::Controller(kind) => RawEdit { controller: Some(kind.name().to_string()), ..base },
        Edit::Gains(g) => RawEdit { gains: Some(Box::new(raw_controllers(&g.gains()))), ..base },
        Edit::InjectFault(f) => RawEdit { inject_fault: Some(Box::new(raw_fault(f))), ..base },
        Edit::ClearFaults => RawEdit { clear_faults: Some(true), ..base },
        Edit::ClearFault(r) => RawEdit { clear_fault: Some(i64::from(r.number())), ..base },
        Edit::Disturbance(d) => RawEdit { disturbance: Some(raw_disturbance(d)), ..base },
        Edit::Uncertainty(u) => RawEdit { uncertainty: Some(raw_uncertainty(u)), ..base },
        Edit::Reference(r) => RawEdit { reference: Some(Box::new(raw_reference(r))), ..base },
        Edit::Mode(m) => RawEdit { mode: Some(raw_mode(*m)), ..base },
        Edit::Site(s) => RawEdit { site: Some(raw_site(*s)), ..base },
    }
}
