//! Raw file structs to the typed [`Scenario`]: defaults filled in (spec §9 and the `Default`
//! impls of the typed code), names resolved. Range rules are [`super::validate`]'s job; this step
//! only refuses what the typed model cannot represent.

use super::error::Violation;
use super::model::{Mode, Scenario};
use super::raw::{Apply, RawDisturbance, RawMode, RawPreset, RawScenario, RawSite, RawUncertainty, RawVehicle};
use super::raw_gains::{RawControllers, RawOuterLaw, RawPolicy};
use super::shapes::{to_fault, to_reference};
use crate::sim::channels::Channel;
use crate::sim::control::gains::{BreachPolicy, ControllerGains};
use crate::sim::control::{ControllerKind, builtins, registry};
use crate::sim::disturbance::Disturbance;
use crate::sim::faults::FaultSite;
use crate::sim::outer_loop::{CommandFilterGains, OuterLaw, OuterLoopGains};
use crate::sim::vehicle::{Uncertainty, Vehicle};

/// Run length T when the file gives none (s, spec §4.1 ).
pub(crate) const DEFAULT_DURATION_S: f64 = 60.0;
/// Step h when the file gives none (s, spec §4.1 ).
pub(crate) const DEFAULT_H_S: f64 = 1e-4;

/// The typed scenario of a file's raw contents, before [`super::validate`].
pub(crate) fn to_scenario(raw: &RawScenario) -> Result<Scenario, Violation> {
    let duration_s = raw.duration_s.unwrap_or(DEFAULT_DURATION_S);
    let faults =
        raw.faults.iter().enumerate().map(|(i, f)| to_fault(i, f, Some(duration_s))).collect::<Result<Vec<_>, _>>()?;
    let mut outer_loop = OuterLoopGains::default();
    raw.outer_loop.apply(&mut outer_loop);
    outer_loop.law = match raw.outer_loop.law {
        None | Some(RawOuterLaw::Pid) => OuterLaw::Pid,
        Some(RawOuterLaw::SameMethod) => OuterLaw::SameMethod,
    };
    let mut command_filter = CommandFilterGains::default();
    raw.command_filter.apply(&mut command_filter);
    Ok(Scenario {
        name: raw.name.clone(),
        description: raw.description.clone().unwrap_or_default(),
        vehicle: to_vehicle(&raw.vehicle),
        uncertainty: to_uncertainty(&raw.uncertainty),
        omega_max_radps: raw.vehicle.omega_max_radps,
        disturbance: to_disturbance(&raw.disturbance),
        reference: to_reference(raw.reference.as_ref())?,
        faults,
        site: raw.site.map_or(FaultSite::Rotor, to_site),
        mode: raw.mode.map_or(Mode::Position, to_mode),
        controller: to_controller(raw.controller.as_deref())?,
        gains: to_gains(&raw.controllers)?,
        outer_loop,
        command_filter,
        h_s: raw.h_s.unwrap_or(DEFAULT_H_S),
        duration_s,
    })
}

/// `[uncertainty]` over the spec §2.2 defaults.
pub(super) fn to_uncertainty(raw: &RawUncertainty) -> Uncertainty {
    let mut uncertainty = Uncertainty::default();
    raw.apply(&mut uncertainty);
    uncertainty
}

/// `[disturbance]` over the defaults (on, unit scales).
pub(super) fn to_disturbance(raw: &RawDisturbance) -> Disturbance {
    let mut disturbance = Disturbance::default();
    raw.apply(&mut disturbance);
    if let Some(enabled) = raw.enabled {
        disturbance.enabled = enabled;
    }
    disturbance
}

/// The site a `site` key names.
pub(super) fn to_site(raw: RawSite) -> FaultSite {
    match raw {
        RawSite::Rotor => FaultSite::Rotor,
        RawSite::Channel => FaultSite::Channel,
    }
}

/// The mode a `mode` key names.
pub(super) fn to_mode(raw: RawMode) -> Mode {
    match raw {
        RawMode::Position => Mode::Position,
        RawMode::Attitude => Mode::Attitude,
    }
}

/// The preset (paper column by default, spec §2.1) with the file's overrides.
fn to_vehicle(raw: &RawVehicle) -> Vehicle {
    let mut v = match raw.preset {
        None | Some(RawPreset::Paper) => Vehicle::PAPER,
        Some(RawPreset::Canonical) => Vehicle::CANONICAL,
    };
    raw.apply(&mut v);
    v
}

/// The controller named in the file (ABFTSMC by default); an unknown name lists every
/// registered one.
pub(super) fn to_controller(name: Option<&str>) -> Result<ControllerKind, Violation> {
    let Some(name) = name else { return Ok(ControllerKind::Abftsmc) };
    ControllerKind::lookup(name).map_err(|rule| Violation::new("controller", rule))
}

/// Every controller's gains: spec §9 defaults (a registered law's declared defaults), then
/// `all`, then each channel's own table. A key a registered law does not declare is refused.
pub(super) fn to_gains(raw: &RawControllers) -> Result<ControllerGains, Violation> {
    to_gains_over(&ControllerGains::default(), raw)
}

/// `base` with `raw` layered over it: `all`, then each channel's own table (a gain set over a
/// scenario's gains). A key the law's declarations do not hold is refused, at the key.
pub(super) fn to_gains_over(base: &ControllerGains, raw: &RawControllers) -> Result<ControllerGains, Violation> {
    let mut g = *base;
    g.breach_policy = match raw.policy {
        None => g.breach_policy,
        Some(RawPolicy::Hold) => BreachPolicy::Hold,
        Some(RawPolicy::Cap) => BreachPolicy::Cap,
        Some(RawPolicy::Rearm) => BreachPolicy::Rearm,
    };
    for (name, tables) in &raw.tables {
        let law = registry::find(name);
        let declared: Vec<&str> = match law {
            Some((_, spec)) => spec.params.iter().map(|p| p.name).collect(),
            None => builtins::of_table(name).map(|p| p.spec.name).collect(),
        };
        if law.is_none() && declared.is_empty() {
            return Err(Violation::new(
                format!("controllers.{name}"),
                format!("unknown controller `{name}`; expected one of {}", ControllerKind::names().join(", ")),
            ));
        }
        for c in Channel::ALL {
            for (layer, table) in ["all", c.name()].into_iter().zip(tables.layers(c)) {
                for (key, v) in table.into_iter().flat_map(|t| &t.0) {
                    let unknown = || {
                        Violation::new(
                            format!("controllers.{name}.{layer}.{key}"),
                            format!("unknown field `{key}`: {name} declares {}", declared.join(", ")),
                        )
                    };
                    match law {
                        Some((id, spec)) => g.laws.set(id, c, spec.param_index(key).ok_or_else(unknown)?, *v),
                        None => (builtins::find(name, key).ok_or_else(unknown)?.set)(&mut g, c, *v),
                    }
                }
            }
        }
    }
    Ok(g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::scenario::raw_gains::{PerChannel, RawParams};

    #[test]
    fn channel_tables_apply_after_all() {
        let params =
            |kv: &[(&str, f64)]| Some(Box::new(RawParams(kv.iter().map(|(k, v)| (k.to_string(), *v)).collect())));
        let surface =
            PerChannel { all: params(&[("b1", 1.0), ("b2", 2.0)]), phi: params(&[("b1", 7.0)]), ..Default::default() };
        let raw = RawControllers { policy: None, tables: vec![("surface".to_string(), surface)] };
        let g = to_gains(&raw).map(|g| g.surface).unwrap_or_else(|v| panic!("{v:?}"));
        assert_eq!((g.z.b1, g.z.b2, g.z.alpha), (1.0, 2.0, 2.0));
        assert_eq!((g.phi.b1, g.phi.b2), (7.0, 2.0));
        assert_eq!(g.psi.beta, 5.0 / 3.0);
    }

    #[test]
    fn unknown_controller_names_the_choices() {
        let v = to_controller(Some("lqr")).err();
        assert!(v.is_some_and(|v| v.field == "controller" && v.rule.contains("abftsmc-sign")));
        assert_eq!(to_controller(None), Ok(ControllerKind::Abftsmc));
        assert_eq!(to_controller(Some("abftsmc-sign")), Ok(ControllerKind::AbftsmcSign));
    }
}
