//! A typed [`Scenario`] back to a scenario file: the inverse of [`super::convert`], every value
//! written explicitly so that `parse_scenario(name, &scenario_to_toml(&s)) == Ok(s)`, bit for bit.
//!
//! Nothing is left to a default: the vehicle's nine parameters rather than a preset, every
//! built-in controller's gains on every channel (no `all` table; a registered law's parameters
//! where they differ from its declared defaults), each fault's and the reference's every
//! parameter. Floats are written in Rust's shortest round-trip form, which TOML reads back to the
//! same `f64`.

use super::model::{Mode, Scenario};
use super::raw::{RawDisturbance, RawMode, RawScenario, RawSite, RawUncertainty, RawVehicle};
use super::raw_gains::{PerChannel, RawCommandFilter, RawControllers, RawOuterLaw, RawOuterLoop, RawParams, RawPolicy};
use super::write_shapes::{raw_fault, raw_reference};
use crate::sim::channels::Channel;
use crate::sim::control::gains::{BreachPolicy, ControllerGains};
use crate::sim::control::{builtins, registry};
use crate::sim::disturbance::Disturbance;
use crate::sim::faults::FaultSite;
use crate::sim::outer_loop::{OuterLaw, OuterLoopGains};
use crate::sim::vehicle::Uncertainty;
use serde::Serialize;

/// The first line of a written scenario file.
const HEADER: &str = "# quadlab scenario, written in full: every value explicit, no defaults relied on.\n\n";

/// `s` as a scenario file that [`parse_scenario`](super::parse_scenario) reads back to `s`.
///
/// A scenario that breaks a rule (built in code, never validated) is written as it is; parsing
/// it then reports the rule.
pub fn scenario_to_toml(s: &Scenario) -> String {
    format!("{HEADER}{}", toml_text(&raw_scenario(s)))
}

/// The raw tables that convert back to `s` (every key present).
pub(super) fn raw_scenario(s: &Scenario) -> RawScenario {
    let mut vehicle = RawVehicle::from_typed(&s.vehicle);
    vehicle.omega_max_radps = s.omega_max_radps;
    RawScenario {
        name: s.name.clone(),
        description: Some(s.description.clone()),
        duration_s: Some(s.duration_s),
        h_s: Some(s.h_s),
        mode: Some(raw_mode(s.mode)),
        site: Some(raw_site(s.site)),
        controller: Some(s.controller.name().to_string()),
        vehicle,
        uncertainty: raw_uncertainty(&s.uncertainty),
        disturbance: raw_disturbance(&s.disturbance),
        reference: Some(raw_reference(&s.reference)),
        faults: s.faults.iter().map(raw_fault).collect(),
        controllers: raw_controllers(&s.gains),
        outer_loop: raw_outer_loop(&s.outer_loop),
        command_filter: RawCommandFilter::from_typed(&s.command_filter),
    }
}

/// TOML text of a raw table.
pub(super) fn toml_text<T: Serialize>(raw: &T) -> String {
    match toml::to_string(raw) {
        Ok(text) => text,
        // The raw structs hold only strings, numbers, booleans, arrays and tables with string
        // keys, each of which TOML represents (non-finite floats as `inf` and `nan`), so the
        // serializer has no error to report; every round-trip test passes through here.
        Err(e) => unreachable!("a raw scenario table always serializes to TOML: {e}"),
    }
}

/// The `mode` key of `m`.
pub(super) fn raw_mode(m: Mode) -> RawMode {
    match m {
        Mode::Position => RawMode::Position,
        Mode::Attitude => RawMode::Attitude,
    }
}

/// The `site` key of `s`.
pub(super) fn raw_site(s: FaultSite) -> RawSite {
    match s {
        FaultSite::Rotor => RawSite::Rotor,
        FaultSite::Channel => RawSite::Channel,
    }
}

/// `[uncertainty]` with every key.
pub(super) fn raw_uncertainty(u: &Uncertainty) -> RawUncertainty {
    RawUncertainty::from_typed(u)
}

/// `[disturbance]` with every key, `enabled` included.
pub(super) fn raw_disturbance(d: &Disturbance) -> RawDisturbance {
    RawDisturbance { enabled: Some(d.enabled), ..RawDisturbance::from_typed(d) }
}

/// `[controllers]`: the breach policy and every built-in table on every channel, in
/// declaration order; then each registered law's table where it differs from its defaults.
pub(super) fn raw_controllers(g: &ControllerGains) -> RawControllers {
    let mut tables: Vec<(String, PerChannel<RawParams>)> = builtins::TABLES
        .iter()
        .map(|t| {
            let params = |c| {
                Some(RawParams(builtins::of_table(t.name).map(|p| (p.spec.name.to_string(), (p.get)(g, c))).collect()))
            };
            (t.name.to_string(), PerChannel::from_fn(params))
        })
        .collect();
    tables.extend(raw_laws(g));
    let policy = match g.breach_policy {
        BreachPolicy::Hold => RawPolicy::Hold,
        BreachPolicy::Cap => RawPolicy::Cap,
        BreachPolicy::Rearm => RawPolicy::Rearm,
    };
    RawControllers { policy: Some(policy), tables }
}

/// The registered laws' tables: per channel, the parameters that differ from their declared
/// defaults (a law left at its defaults writes nothing, so files of the six built-ins read as
/// before).
fn raw_laws(g: &ControllerGains) -> Vec<(String, PerChannel<RawParams>)> {
    let mut laws = Vec::new();
    for (id, spec) in registry::laws() {
        let changed = |c| {
            let params: Vec<(String, f64)> = spec
                .params
                .iter()
                .zip(g.laws.params(id, c))
                .filter(|(p, v)| v.to_bits() != p.default_for(c).to_bits())
                .map(|(p, v)| (p.name.to_string(), v))
                .collect();
            (!params.is_empty()).then_some(RawParams(params))
        };
        let tables = PerChannel::from_fn(changed);
        if Channel::ALL.iter().any(|&c| tables.layers(c)[1].is_some()) {
            laws.push((spec.name.to_string(), tables));
        }
    }
    laws
}

/// `[outer_loop]` with its law.
fn raw_outer_loop(o: &OuterLoopGains) -> RawOuterLoop {
    let law = match o.law {
        OuterLaw::Pid => RawOuterLaw::Pid,
        OuterLaw::SameMethod => RawOuterLaw::SameMethod,
    };
    RawOuterLoop { law: Some(law), ..RawOuterLoop::from_typed(o) }
}
