//! The rules on the controllers' gains (spec §7, §8, §9), the outer loop and the command filter
//! (spec §5.3): each value within its range of [`super::bounds`], and the relations between
//! them. Per-channel paths name the channel: `controllers.surface.phi.beta`. A registered law's
//! parameters are checked against its own declarations ([`crate::sim::control::api::ParamSpec`]).

use super::bounds;
use super::model::Scenario;
use super::validate::{At, Check};
use crate::sim::channels::Channel;
use crate::sim::control::gains::{AbtsmcGains, AsmcGains, BarrierGains, FtsmcGains, PidGains, SurfaceGains};
use crate::sim::control::registry;

/// Every controller's gains on every channel, then the outer loop and the command filter.
pub(super) fn validate_gains(s: &Scenario) -> Check {
    let g = &s.gains;
    for c in Channel::ALL {
        let at = |law: &str| At::new(format!("controllers.{law}.{}", c.name()));
        surface(&at("surface"), g.surface.get(c))?;
        barrier(&at("barrier"), g.barrier.get(c))?;
        ftsmc(&at("ftsmc"), g.ftsmc.get(c))?;
        asmc(&at("asmc"), g.asmc.get(c))?;
        abtsmc(&at("abtsmc"), g.abtsmc.get(c))?;
        pid(&at("pid"), g.pid.get(c))?;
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

/// Spec §7.1: `b1, b2 > 0`, `1 < β < 2` ([R-13]), `α > β`.
fn surface(at: &At, g: &SurfaceGains) -> Check {
    at.within("b1", g.b1, &bounds::SURFACE_B)?;
    at.within("b2", g.b2, &bounds::SURFACE_B)?;
    at.within("beta", g.beta, &bounds::SURFACE_BETA)?;
    at.within("alpha", g.alpha, &bounds::SURFACE_ALPHA)?;
    if g.alpha > g.beta {
        Ok(())
    } else {
        at.fail("alpha", format!("must satisfy alpha > beta = {} (got {})", g.beta, g.alpha))
    }
}

/// Spec §7.3: positive ρ, ε, ζ_r, Q_max; `μ ≥ 0`; `0 ≤ ζ_dz < ε/2`.
fn barrier(at: &At, g: &BarrierGains) -> Check {
    at.within("rho", g.rho, &bounds::BARRIER_RATE)?;
    at.within("mu", g.mu, &bounds::BARRIER_MU)?;
    at.within("epsilon", g.epsilon, &bounds::EPSILON)?;
    at.within("zeta_ratio", g.zeta_ratio, &bounds::ZETA_RATIO)?;
    at.within("q_max", g.q_max, &bounds::GAIN_CAP)?;
    at.within("dead_zone", g.dead_zone, &bounds::DEAD_ZONE)?;
    if g.dead_zone < g.epsilon / 2.0 {
        Ok(())
    } else {
        // Named at dead_zone: epsilon is in its range (checked above), and with the default
        // dead_zone = 0 this relation cannot fail.
        at.fail(
            "dead_zone",
            format!(
                "must satisfy dead_zone < epsilon/2 = {} (epsilon = {}, got dead_zone = {})",
                bounds::number(g.epsilon / 2.0),
                bounds::number(g.epsilon),
                bounds::number(g.dead_zone)
            ),
        )
    }
}

/// Spec §8.2: `k1, k2 ≥ 0`, `0 < ρ_f < 1`.
fn ftsmc(at: &At, g: &FtsmcGains) -> Check {
    at.within("k1", g.k1, &bounds::REACHING)?;
    at.within("k2", g.k2, &bounds::REACHING)?;
    at.within("rho_f", g.rho_f, &bounds::EXPONENT)
}

/// Spec §8.1: positive λ1, λ0, γ, K_max; `η, s_dz ≥ 0`.
fn asmc(at: &At, g: &AsmcGains) -> Check {
    at.within("lambda1", g.lambda1, &bounds::SURFACE_RATE)?;
    at.within("lambda0", g.lambda0, &bounds::SURFACE_RATE)?;
    at.within("eta", g.eta, &bounds::SWITCHING_FLOOR)?;
    at.within("gamma", g.gamma, &bounds::SURFACE_RATE)?;
    at.within("k_max", g.k_max, &bounds::GAIN_CAP)?;
    at.within("dead_zone", g.dead_zone, &bounds::DEAD_ZONE)
}

/// Spec §8.3: positive λ, k1, k2; `0 < γ_t < 1`.
fn abtsmc(at: &At, g: &AbtsmcGains) -> Check {
    at.within("lambda", g.lambda, &bounds::SURFACE_RATE)?;
    at.within("k1", g.k1, &bounds::SURFACE_RATE)?;
    at.within("k2", g.k2, &bounds::SURFACE_RATE)?;
    at.within("gamma_t", g.gamma_t, &bounds::EXPONENT)
}

/// PID: non-negative gains, positive anti-windup limit.
fn pid(at: &At, g: &PidGains) -> Check {
    at.within("kp", g.kp, &bounds::PID_GAIN)?;
    at.within("ki", g.ki, &bounds::PID_GAIN)?;
    at.within("kd", g.kd, &bounds::PID_GAIN)?;
    at.within("integral_limit", g.integral_limit, &bounds::INTEGRAL_LIMIT)
}
