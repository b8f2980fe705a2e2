//! Per-channel gains of every controller with the defaults of spec §9.

use super::law_gains::LawGains;
use crate::sim::channels::{Channel, Channels};

/// The fast terminal surface `δ = e + b1 sig^α(e) + b2 sig^β(ė)` (paper eq. 17, spec §7.1),
/// shared by ABFTSMC, ABFTSMC-sign and FTSMC.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceGains {
    /// b1 > 0.
    pub b1: f64,
    /// b2 > 0.
    pub b2: f64,
    /// α > β.
    pub alpha: f64,
    /// 1 < β < 2 (spec: Table 1's β = 3 is singular).
    pub beta: f64,
}

/// The two-phase adaptive barrier gain (spec §7.3, §7.4), shared by ABFTSMC and ABTSMC.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarrierGains {
    /// Reaching-phase adaptation rate ρ (1/s), positive: `Q̇_a = ρ|δ|`.
    pub rho: f64,
    /// Constant switching floor μ (≥ 0).
    pub mu: f64,
    /// Barrier half-width ε, positive.
    pub epsilon: f64,
    /// Boundary layer as a ratio of ε: `ζ_bl = ζ_r ε` (spec ), positive.
    pub zeta_ratio: f64,
    /// Gain cap Q_max, positive.
    pub q_max: f64,
    /// Optional dead zone ζ_dz of paper eq. 37 on the reaching adaptation, `0 ≤ ζ_dz < ε/2`.
    pub dead_zone: f64,
}

/// What the barrier gain does when the discrete-time surface leaves the barrier (spec §7.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BreachPolicy {
    /// Hold `Q_max` until `|δ| ≤ ε/2`, then return to the barrier phase (default).
    Hold,
    /// `Q̂ = min(Q_psb, Q_max)`, `Q_max` outside ε, no phase change.
    Cap,
    /// Return to the reaching phase with `Q_a` = the last gain.
    Rearm,
}

impl BreachPolicy {
    /// The name used in files.
    pub fn name(self) -> &'static str {
        match self {
            BreachPolicy::Hold => "hold",
            BreachPolicy::Cap => "cap",
            BreachPolicy::Rearm => "rearm",
        }
    }
}

/// FTSMC's fixed continuous reaching law `−k1 δ − k2 sig^ρ_f(δ)` (spec §8.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FtsmcGains {
    /// Linear reaching gain k1 ≥ 0.
    pub k1: f64,
    /// Power reaching gain k2 ≥ 0.
    pub k2: f64,
    /// Reaching exponent ρ_f, in (0, 1).
    pub rho_f: f64,
}

/// ASMC with an integral surface `s = ė + λ1 e + λ0 I` (spec §8.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AsmcGains {
    /// λ1 > 0 (1/s).
    pub lambda1: f64,
    /// λ0 > 0 (1/s²).
    pub lambda0: f64,
    /// Switching floor η ≥ 0.
    pub eta: f64,
    /// Adaptation rate γ > 0.
    pub gamma: f64,
    /// Gain cap K_max > 0.
    pub k_max: f64,
    /// Adaptation dead zone s_dz ≥ 0.
    pub dead_zone: f64,
}

/// ABTSMC: linear surface, integral nonsingular terminal surface, barrier gain (spec §8.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AbtsmcGains {
    /// λ > 0 of `s = ė + λ e`.
    pub lambda: f64,
    /// k1 > 0.
    pub k1: f64,
    /// k2 > 0.
    pub k2: f64,
    /// γ_t, in (0, 1).
    pub gamma_t: f64,
}

/// The plain PID reference law `v = −k_p e − k_d ė − k_i ∫e` (quadlab's addition).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PidGains {
    /// k_p ≥ 0 (1/s²).
    pub kp: f64,
    /// k_i ≥ 0 (1/s³).
    pub ki: f64,
    /// k_d ≥ 0 (1/s).
    pub kd: f64,
    /// Anti-windup: `|k_i ∫e|` is held below this (virtual acceleration units), positive.
    pub integral_limit: f64,
}

/// All controllers' gains, per channel, so one scenario can fly every controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerGains {
    /// Fast terminal surface (ABFTSMC, ABFTSMC-sign, FTSMC).
    pub surface: Channels<SurfaceGains>,
    /// Adaptive barrier gain (ABFTSMC, ABFTSMC-sign, ABTSMC).
    pub barrier: Channels<BarrierGains>,
    /// Breach policy of the barrier gain, all channels.
    pub breach_policy: BreachPolicy,
    /// FTSMC reaching law.
    pub ftsmc: Channels<FtsmcGains>,
    /// ASMC.
    pub asmc: Channels<AsmcGains>,
    /// ABTSMC.
    pub abtsmc: Channels<AbtsmcGains>,
    /// PID.
    pub pid: Channels<PidGains>,
    /// The registered laws' parameters ([`super::registry`]; `stsmc` among them).
    pub laws: LawGains,
}

// The defaults are `const fn`s so that the declarations of [`super::builtins`] read them at
// compile time: spec §9's numbers are written here once.

impl SurfaceGains {
    /// Spec §9: b1 = b2 = 5 (z), 9 (φ, θ, ψ); α = 2; β = 5/3.
    pub const fn default_for(c: Channel) -> Self {
        let b = if matches!(c, Channel::Z) { 5.0 } else { 9.0 };
        SurfaceGains { b1: b, b2: b, alpha: 2.0, beta: 5.0 / 3.0 }
    }
}

impl BarrierGains {
    /// Spec §9: ρ = μ = 5, ε = 0.05, ζ_r = 1, Q_max = 200, no dead zone (every channel).
    pub const fn default_for(_c: Channel) -> Self {
        BarrierGains { rho: 5.0, mu: 5.0, epsilon: 0.05, zeta_ratio: 1.0, q_max: 200.0, dead_zone: 0.0 }
    }
}

impl Default for BarrierGains {
    fn default() -> Self {
        Self::default_for(Channel::Z)
    }
}

impl FtsmcGains {
    /// Spec §9: k1 = 2, k2 = 10, ρ_f = 0.5 (every channel).
    pub const fn default_for(_c: Channel) -> Self {
        FtsmcGains { k1: 2.0, k2: 10.0, rho_f: 0.5 }
    }
}

impl Default for FtsmcGains {
    fn default() -> Self {
        Self::default_for(Channel::Z)
    }
}

impl AsmcGains {
    /// Spec §9: λ1, λ0 = 6, 9 (z) and 12, 36 (attitude); η = γ = 5; K_max = 200.
    pub const fn default_for(c: Channel) -> Self {
        let (lambda1, lambda0) = if matches!(c, Channel::Z) { (6.0, 9.0) } else { (12.0, 36.0) };
        AsmcGains { lambda1, lambda0, eta: 5.0, gamma: 5.0, k_max: 200.0, dead_zone: 0.0 }
    }
}

impl AbtsmcGains {
    /// Spec §9: λ = k1 = k2 = 2, γ_t = 0.6 (every channel).
    pub const fn default_for(_c: Channel) -> Self {
        AbtsmcGains { lambda: 2.0, k1: 2.0, k2: 2.0, gamma_t: 0.6 }
    }
}

impl Default for AbtsmcGains {
    fn default() -> Self {
        Self::default_for(Channel::Z)
    }
}

impl PidGains {
    /// Chosen here (not in the spec) by pole placement on `ë = v`: `s³ + k_d s² + k_p s + k_i`
    /// = `(s + p)³`, a triple pole at p = 2 rad/s for z (k_d, k_p, k_i = 6, 12, 8) and at
    /// p = 6 rad/s for the attitude (18, 108, 216). The integral limits (20 m/s², 100 rad/s²)
    /// exceed the rotor-site fault's torque deficit (about 36 rad/s², spec §4.1), so the integral
    /// can cancel it.
    pub const fn default_for(c: Channel) -> Self {
        if matches!(c, Channel::Z) {
            PidGains { kp: 12.0, ki: 8.0, kd: 6.0, integral_limit: 20.0 }
        } else {
            PidGains { kp: 108.0, ki: 216.0, kd: 18.0, integral_limit: 100.0 }
        }
    }
}

impl Default for ControllerGains {
    fn default() -> Self {
        ControllerGains {
            surface: Channels::from_fn(SurfaceGains::default_for),
            barrier: Channels::from_fn(BarrierGains::default_for),
            breach_policy: BreachPolicy::Hold,
            ftsmc: Channels::from_fn(FtsmcGains::default_for),
            asmc: Channels::from_fn(AsmcGains::default_for),
            abtsmc: Channels::from_fn(AbtsmcGains::default_for),
            pid: Channels::from_fn(PidGains::default_for),
            laws: LawGains::default(),
        }
    }
}
