//! The rules on the controllers' gains (spec §7, §8, §9), the outer loop and the command filter
//! (spec §5.3). Per-channel paths name the channel: `controllers.surface.phi.beta`.

use super::model::Scenario;
use super::validate::{At, Check};
use crate::sim::channels::Channel;
use crate::sim::control::gains::{AbtsmcGains, AsmcGains, BarrierGains, FtsmcGains, PidGains, SurfaceGains};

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
    let (o, at) = (&s.outer_loop, At::new("outer_loop"));
    at.positive("kp", o.kp)?;
    at.positive("kd", o.kd)?;
    at.non_negative("ki", o.ki)?;
    at.positive("a_max_mps2", o.a_max_mps2)?;
    at.open("ang_max_rad", 0.0, o.ang_max_rad, 1.5)?;
    let (f, at) = (&s.command_filter, At::new("command_filter"));
    at.positive("omega_radps", f.omega_radps)?;
    at.positive("damping", f.damping)
}

/// Spec §7.1: `b1, b2 > 0`, `1 < β < 2` ([R-13]), `α > β`.
fn surface(at: &At, g: &SurfaceGains) -> Check {
    at.positive("b1", g.b1)?;
    at.positive("b2", g.b2)?;
    at.open("beta", 1.0, g.beta, 2.0)?;
    at.finite("alpha", g.alpha)?;
    if g.alpha > g.beta {
        Ok(())
    } else {
        at.fail("alpha", format!("must satisfy alpha > beta = {} (got {})", g.beta, g.alpha))
    }
}

/// Spec §7.3: positive ρ, ε, ζ_r, Q_max; `μ ≥ 0`; `0 ≤ ζ_dz < ε/2`.
fn barrier(at: &At, g: &BarrierGains) -> Check {
    at.positive("rho", g.rho)?;
    at.non_negative("mu", g.mu)?;
    at.positive("epsilon", g.epsilon)?;
    at.positive("zeta_ratio", g.zeta_ratio)?;
    at.positive("q_max", g.q_max)?;
    at.non_negative("dead_zone", g.dead_zone)?;
    if g.dead_zone < g.epsilon / 2.0 {
        Ok(())
    } else {
        at.fail("dead_zone", format!("must satisfy dead_zone < epsilon/2 = {} (got {})", g.epsilon / 2.0, g.dead_zone))
    }
}

/// Spec §8.2: `k1, k2 ≥ 0`, `0 < ρ_f < 1`.
fn ftsmc(at: &At, g: &FtsmcGains) -> Check {
    at.non_negative("k1", g.k1)?;
    at.non_negative("k2", g.k2)?;
    at.open("rho_f", 0.0, g.rho_f, 1.0)
}

/// Spec §8.1: positive λ1, λ0, γ, K_max; `η, s_dz ≥ 0`.
fn asmc(at: &At, g: &AsmcGains) -> Check {
    at.positive("lambda1", g.lambda1)?;
    at.positive("lambda0", g.lambda0)?;
    at.non_negative("eta", g.eta)?;
    at.positive("gamma", g.gamma)?;
    at.positive("k_max", g.k_max)?;
    at.non_negative("dead_zone", g.dead_zone)
}

/// Spec §8.3: positive λ, k1, k2; `0 < γ_t < 1`.
fn abtsmc(at: &At, g: &AbtsmcGains) -> Check {
    at.positive("lambda", g.lambda)?;
    at.positive("k1", g.k1)?;
    at.positive("k2", g.k2)?;
    at.open("gamma_t", 0.0, g.gamma_t, 1.0)
}

/// PID: non-negative gains, positive anti-windup limit.
fn pid(at: &At, g: &PidGains) -> Check {
    at.non_negative("kp", g.kp)?;
    at.non_negative("ki", g.ki)?;
    at.non_negative("kd", g.kd)?;
    at.positive("integral_limit", g.integral_limit)
}
