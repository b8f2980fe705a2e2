//! The rules on the controllers' gains (spec §7, §8, §9), the outer loop and the command filter
//! (spec §5.3). Every law's gains are checked against their declarations: the built-ins'
//! ([`crate::sim::control::builtins`]) and each registered law's
//! ([`crate::sim::control::api::ParamSpec`]); the outer loop's and the filter's against
//! [`super::bounds`]. Per-channel paths name the channel: `controllers.surface.phi.beta`.

use super::bounds;
use super::model::Scenario;
use super::validate::{At, Check};
use crate::sim::channels::Channel;
use crate::sim::control::{builtins, registry};

/// Every controller's gains on every channel, then the outer loop and the command filter.
pub(super) fn validate_gains(s: &Scenario) -> Check {
    let g = &s.gains;
    for c in Channel::ALL {
        let at = |law: &str| At::new(format!("controllers.{law}.{}", c.name()));
        for t in builtins::TABLES {
            if let Err((key, rule)) = builtins::check_table(t.name, g, c) {
                return at(t.name).fail(key, rule);
            }
        }
    }
    for (id, spec) in registry::laws() {
        for c in Channel::ALL {
            let at = At::new(format!("controllers.{}.{}", spec.name, c.name()));
            if let Err((param, rule)) = spec.check(&g.laws.params(id, c)) {
                return at.fail(param, rule);
            }
        }
    }
    let (o, at) = (&s.outer_loop, At::new("outer_loop"));
    at.within("kp", o.kp, &bounds::OUTER_GAIN)?;
    at.within("kd", o.kd, &bounds::OUTER_GAIN)?;
    at.within("ki", o.ki, &bounds::OUTER_KI)?;
    at.within("a_max_mps2", o.a_max_mps2, &bounds::A_MAX)?;
    at.within("ang_max_rad", o.ang_max_rad, &bounds::ANG_MAX)?;
    let (f, at) = (&s.command_filter, At::new("command_filter"));
    at.within("omega_radps", f.omega_radps, &bounds::FILTER_OMEGA)?;
    at.within("damping", f.damping, &bounds::FILTER_DAMPING)
}
