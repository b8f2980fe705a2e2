//! The per-channel control laws: each returns a virtual acceleration `v` (spec §5.1) so that
//! the closed loop is `ë = v + D`, and updates its internal state by forward Euler after the
//! step (spec §1 step 6, §12.2).

use super::barrier::{AdaptiveBarrier, Phase};
use super::gains::{AbtsmcGains, AsmcGains, BarrierGains, BreachPolicy, FtsmcGains, PidGains, SurfaceGains};
use super::surface::FastTerminalSurface;
use crate::sim::math::{Exponent, sign};

/// The switching function S(δ) of ABFTSMC (spec §7.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Switching {
    /// `sign(δ)` (paper eq. 20; the `abftsmc-sign` ablation).
    Sign,
    /// `tanh(δ / ζ_bl)` with `ζ_bl = ζ_r ε` (paper eq. 36; the proposed method).
    Tanh,
}

/// What one channel law reports at one sample, besides its virtual acceleration.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ChannelSignals {
    /// Virtual acceleration v (m/s² or rad/s²).
    pub v: f64,
    /// The sliding variable the switching acts on (δ, σ or s); `None` for PID.
    pub surface: Option<f64>,
    /// The adaptive gain (Q̂ or K̂); `None` for fixed-gain laws.
    pub gain: Option<f64>,
    /// The barrier phase; `None` for laws without a barrier.
    pub phase: Option<Phase>,
    /// The law's integrator state (ASMC I, ABTSMC I, PID ∫e); `None` if it has none.
    pub integrator: Option<f64>,
    /// t̄ (s) once the barrier phase has begun; `None` before, and for laws without a barrier.
    pub t_bar_s: Option<f64>,
}

/// ABFTSMC on one channel: fast terminal surface + adaptive barrier (spec §7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AbftsmcLaw {
    surface: FastTerminalSurface,
    /// The adaptive barrier gain.
    pub barrier: AdaptiveBarrier,
    /// The switching function.
    pub switching: Switching,
    inv_boundary_layer: f64,
    delta: f64,
}

impl AbftsmcLaw {
    /// A law at its initial state.
    pub fn new(s: &SurfaceGains, b: &BarrierGains, policy: BreachPolicy, switching: Switching) -> Self {
        AbftsmcLaw {
            surface: FastTerminalSurface::new(s),
            barrier: AdaptiveBarrier::new(*b, policy),
            switching,
            inv_boundary_layer: 1.0 / (b.zeta_ratio * b.epsilon),
            delta: 0.0,
        }
    }

    /// `v = v_eq − (Q̂ + μ) S(δ)` (spec §7.2).
    #[inline]
    pub fn control(&mut self, t_s: f64, e: f64, e_dot: f64) -> ChannelSignals {
        let s = self.surface.sample(e, e_dot);
        let q = self.barrier.gain(t_s, s.delta);
        let g = self.barrier.gains();
        let sw = match self.switching {
            Switching::Tanh => (s.delta * self.inv_boundary_layer).tanh(), // std tanh, spec §5.2
            Switching::Sign => sign(s.delta),
        };
        self.delta = s.delta;
        ChannelSignals {
            v: s.v_eq - (q + g.mu) * sw,
            surface: Some(s.delta),
            gain: Some(q),
            phase: Some(self.barrier.phase()),
            integrator: None,
            t_bar_s: self.barrier.t_bar_s(),
        }
    }

    /// Euler update of the reaching gain.
    pub fn advance(&mut self, h_s: f64) {
        self.barrier.advance(h_s, self.delta);
    }

    /// New gains, keeping the adaptive gain's state (live tuning).
    pub fn retune(&mut self, s: &SurfaceGains, b: &BarrierGains, policy: BreachPolicy) {
        self.surface = FastTerminalSurface::new(s);
        self.barrier.retune(*b, policy);
        self.inv_boundary_layer = 1.0 / (b.zeta_ratio * b.epsilon);
    }

    /// Takes over `barrier` from the barrier method this law replaces (a live switch from
    /// ABTSMC, issue 4), retuned to this law's gains; its phase is re-derived from δ at the last
    /// sample's error `e` and rate `e_dot` ([`AdaptiveBarrier::resurface`]). δ itself is a
    /// function of `(e, ė)` (spec §7.1): no state of this law can set it.
    pub fn take_barrier(&mut self, barrier: AdaptiveBarrier, e: f64, e_dot: f64) {
        let (gains, policy) = (*self.barrier.gains(), self.barrier.policy());
        self.barrier = barrier;
        self.barrier.retune(gains, policy);
        self.barrier.resurface(self.surface.sample(e, e_dot).delta);
    }
}

/// FTSMC on one channel: the same surface with a fixed continuous reaching law (spec §8.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FtsmcLaw {
    surface: FastTerminalSurface,
    gains: FtsmcGains,
    rho_f: Exponent,
}

impl FtsmcLaw {
    /// A law of validated gains.
    pub fn new(s: &SurfaceGains, g: &FtsmcGains) -> Self {
        FtsmcLaw { surface: FastTerminalSurface::new(s), gains: *g, rho_f: Exponent::new(g.rho_f) }
    }

    /// `v = v_eq − k1 δ − k2 sig^ρ_f(δ)`.
    #[inline]
    pub fn control(&self, e: f64, e_dot: f64) -> ChannelSignals {
        let s = self.surface.sample(e, e_dot);
        let g = &self.gains;
        ChannelSignals {
            v: s.v_eq - g.k1 * s.delta - g.k2 * self.rho_f.sig(s.delta),
            surface: Some(s.delta),
            ..ChannelSignals::default()
        }
    }
}

/// ASMC on one channel: integral surface, adaptive switching gain (spec §8.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AsmcLaw {
    gains: AsmcGains,
    integral: f64,
    k_hat: f64,
    k_used: f64,
    started: bool,
    s: f64,
    e: f64,
}

impl AsmcLaw {
    /// A law at its initial state; `I(0)` is set at the first sample so that `s(0) = 0`.
    pub fn new(g: &AsmcGains) -> Self {
        AsmcLaw { gains: *g, integral: 0.0, k_hat: 0.0, k_used: 0.0, started: false, s: 0.0, e: 0.0 }
    }

    /// `v = −λ1 ė − λ0 e − (K̂ + η) sign(s)`, `s = ė + λ1 e + λ0 I`.
    #[inline]
    pub fn control(&mut self, e: f64, e_dot: f64) -> ChannelSignals {
        let g = &self.gains;
        let s = if self.started {
            e_dot + g.lambda1 * e + g.lambda0 * self.integral
        } else {
            // Spec §12.12: s(0) = 0 exactly (the sum below would leave a round-off residue whose
            // sign would switch the full gain on at t = 0).
            self.integral = -(e_dot + g.lambda1 * e) / g.lambda0;
            self.started = true;
            0.0
        };
        self.s = s;
        self.e = e;
        self.k_used = self.k_hat;
        ChannelSignals {
            v: -g.lambda1 * e_dot - g.lambda0 * e - (self.k_hat + g.eta) * sign(s),
            surface: Some(s),
            gain: Some(self.k_hat),
            integrator: Some(self.integral),
            ..ChannelSignals::default()
        }
    }

    /// The gain K̂ of the last sample; K̂ never decreases, so it is also the largest so far.
    pub fn k_hat_used(&self) -> f64 {
        self.k_used
    }

    /// New gains, keeping `I` and `K̂` (capped at the new K_max).
    pub fn retune(&mut self, g: &AsmcGains) {
        self.gains = *g;
        self.k_hat = self.k_hat.min(g.k_max);
    }

    /// `İ = e`; `K̂̇ = γ|s|` outside the dead zone, capped at K_max.
    pub fn advance(&mut self, h_s: f64) {
        let g = &self.gains;
        self.integral += h_s * self.e;
        if self.s.abs() > g.dead_zone {
            self.k_hat = (self.k_hat + g.gamma * self.s.abs() * h_s).min(g.k_max);
        }
    }
}

/// ABTSMC on one channel: linear surface, integral terminal surface, barrier gain (spec §8.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AbtsmcLaw {
    gains: AbtsmcGains,
    gamma_t: Exponent,
    /// The adaptive barrier gain, acting on σ.
    pub barrier: AdaptiveBarrier,
    integral: f64,
    sigma: f64,
    reach: f64,
    start_on_surface: bool,
}

impl AbtsmcLaw {
    /// A law at its initial state, `I(0) = 0` (spec §8.3).
    pub fn new(g: &AbtsmcGains, b: &BarrierGains, policy: BreachPolicy) -> Self {
        AbtsmcLaw {
            gains: *g,
            gamma_t: Exponent::new(g.gamma_t),
            barrier: AdaptiveBarrier::new(*b, policy),
            integral: 0.0,
            sigma: 0.0,
            reach: 0.0,
            start_on_surface: false,
        }
    }

    /// Starts this law on its surface (a live switch to ABTSMC, issue 4): at the next sample `I`
    /// is set to `−s`, so that `σ = s + I = 0` exactly, as ASMC's `I(0)` makes `s(0) = 0`
    /// (spec §12.12). On σ = 0 the switching term `(Q̂ + μ) sign(σ)` is 0 (`sign(0) = 0`,
    /// spec §5.2): the first sample commands the continuous part `−λ ė − k1 s − k2 sig^γt(s)`
    /// alone, with no switching jump of ±(Q̂ + μ), and σ then grows from 0 as `σ̇ = D − (Q̂ + μ)
    /// sign(σ)` (§8.3) instead of starting at the full `s` with `I` = 0. `I` is the law's only
    /// state and enters `v` only through sign(σ), so this is as close to the last input as the
    /// law allows.
    pub fn start_on_surface(&mut self) {
        self.start_on_surface = true;
    }

    /// Takes over `barrier` from the barrier method this law replaces (a live switch from
    /// ABFTSMC or ABFTSMC-sign, issue 4), retuned to this law's gains. σ starts at 0
    /// ([`Self::start_on_surface`]), inside the barrier, so the phase carries over
    /// ([`AdaptiveBarrier::resurface`]).
    pub fn take_barrier(&mut self, barrier: AdaptiveBarrier) {
        let (gains, policy) = (*self.barrier.gains(), self.barrier.policy());
        self.barrier = barrier;
        self.barrier.retune(gains, policy);
        self.barrier.resurface(0.0);
    }

    /// `v = −λ ė − k1 s − k2 sig^γt(s) − (Q̂ + μ) sign(σ)`, `σ = s + I`, `s = ė + λ e`.
    #[inline]
    pub fn control(&mut self, t_s: f64, e: f64, e_dot: f64) -> ChannelSignals {
        let g = &self.gains;
        let s = e_dot + g.lambda * e;
        let reach = g.k1 * s + g.k2 * self.gamma_t.sig(s);
        let sigma = if self.start_on_surface {
            // σ = 0 exactly: the sum would leave a round-off residue whose sign switches the
            // full gain on (as for ASMC, spec §12.12).
            self.integral = -s;
            self.start_on_surface = false;
            0.0
        } else {
            s + self.integral
        };
        let q = self.barrier.gain(t_s, sigma);
        self.sigma = sigma;
        self.reach = reach;
        ChannelSignals {
            v: -g.lambda * e_dot - reach - (q + self.barrier.gains().mu) * sign(sigma),
            surface: Some(sigma),
            gain: Some(q),
            phase: Some(self.barrier.phase()),
            integrator: Some(self.integral),
            t_bar_s: self.barrier.t_bar_s(),
        }
    }

    /// New gains, keeping `I` and the adaptive gain's state.
    pub fn retune(&mut self, g: &AbtsmcGains, b: &BarrierGains, policy: BreachPolicy) {
        self.gains = *g;
        self.gamma_t = Exponent::new(g.gamma_t);
        self.barrier.retune(*b, policy);
    }

    /// `İ = k1 s + k2 sig^γt(s)`; the barrier's reaching adaptation on σ.
    pub fn advance(&mut self, h_s: f64) {
        self.integral += h_s * self.reach;
        self.barrier.advance(h_s, self.sigma);
    }
}

/// PID on one channel with anti-windup (quadlab's reference law, not in the paper).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PidLaw {
    gains: PidGains,
    integral: f64,
    e: f64,
}

impl PidLaw {
    /// A law at its initial state, `∫e = 0`.
    pub fn new(g: &PidGains) -> Self {
        PidLaw { gains: *g, integral: 0.0, e: 0.0 }
    }

    /// `v = −k_p e − k_d ė − k_i ∫e`.
    #[inline]
    pub fn control(&mut self, e: f64, e_dot: f64) -> ChannelSignals {
        let g = &self.gains;
        self.e = e;
        ChannelSignals {
            v: -g.kp * e - g.kd * e_dot - g.ki * self.integral,
            integrator: Some(self.integral),
            ..ChannelSignals::default()
        }
    }

    /// New gains, keeping `∫e`.
    pub fn retune(&mut self, g: &PidGains) {
        self.gains = *g;
    }

    /// Sets `∫e` so that this law commands `v` (m/s² or rad/s²) at error `e` (m or rad) and
    /// rate `e_dot` (m/s or rad/s): `−k_p e − k_d ė − k_i ∫e = v`, the bumpless start of a live
    /// switch to PID (issue 4). `∫e` is clamped to the anti-windup limit `|k_i ∫e| ≤
    /// integral_limit` of [`Self::advance`], where `v` is then not met; with `k_i = 0` the
    /// integral cannot act and stays as it is (as it does for a non-finite target).
    pub fn match_output(&mut self, e: f64, e_dot: f64, v: f64) {
        let g = &self.gains;
        if g.ki > 0.0 {
            let integral = -(v + g.kp * e + g.kd * e_dot) / g.ki;
            if integral.is_finite() {
                let limit = g.integral_limit / g.ki;
                self.integral = integral.clamp(-limit, limit);
            }
        }
    }

    /// `∫e` (m s or rad s).
    pub fn integral(&self) -> f64 {
        self.integral
    }

    /// `∫e += h e`, clamped so that `|k_i ∫e| ≤ integral_limit`.
    pub fn advance(&mut self, h_s: f64) {
        let g = &self.gains;
        let limit = if g.ki > 0.0 { g.integral_limit / g.ki } else { f64::INFINITY };
        self.integral = (self.integral + h_s * self.e).clamp(-limit, limit);
    }
}
