//! The two-phase adaptive barrier gain with discrete-time breach handling
//! (spec §7.3, §7.4, §12.3, §12.4, [R-7]; paper eqs. 21, 22, 37).

use super::gains::{BarrierGains, BreachPolicy};

/// Phase of the adaptive barrier gain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// A: reaching, `Q̂ = Q_a` with `Q̇_a = ρ|δ|`.
    Reaching,
    /// B: barrier, `Q̂ = |δ| / (ε − |δ|)`.
    Barrier,
    /// H: hold `Q_max` after a breach until `|δ| ≤ ε/2`.
    Hold,
}

impl Phase {
    /// A one-word name for telemetry and CSV.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Reaching => "reaching",
            Phase::Barrier => "barrier",
            Phase::Hold => "hold",
        }
    }
}

/// Positive semi-definite barrier `Q_psb(δ) = |δ| / (ε − |δ|)` for `|δ| < ε`, else +∞.
#[inline]
pub fn barrier_gain(delta: f64, epsilon: f64) -> f64 {
    let d = delta.abs();
    if d < epsilon { d / (epsilon - d) } else { f64::INFINITY }
}

/// The adaptive gain state of one channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveBarrier {
    gains: BarrierGains,
    policy: BreachPolicy,
    phase: Phase,
    q_a: f64,
    q_hat: f64,
    max_q_hat: f64,
    t_bar_s: Option<f64>,
    breaches: u64,
    breached_before: bool,
}

impl AdaptiveBarrier {
    /// A fresh gain: phase A, `Q̂(0) = Q_a(0) = 0` (spec ).
    pub fn new(gains: BarrierGains, policy: BreachPolicy) -> Self {
        AdaptiveBarrier {
            gains,
            policy,
            phase: Phase::Reaching,
            q_a: 0.0,
            q_hat: 0.0,
            max_q_hat: 0.0,
            t_bar_s: None,
            breaches: 0,
            breached_before: false,
        }
    }

    /// New gains and policy for a running gain (live tuning): the phase, `Q̂`, `Q_a`, t̄ and the
    /// breach count carry over; `Q̂` and `Q_a` are capped at the new `Q_max`.
    pub fn retune(&mut self, gains: BarrierGains, policy: BreachPolicy) {
        self.gains = gains;
        self.policy = policy;
        self.q_hat = self.q_hat.min(gains.q_max);
        self.q_a = self.q_a.min(gains.q_max);
    }

    /// Hands this gain to a law that drives another surface (a live switch between ABFTSMC or
    /// ABFTSMC-sign and ABTSMC, issue 4), whose value at the switch is `surface`: δ at the last
    /// sample's e and ė, or σ = 0 for ABTSMC, which starts on its surface.
    ///
    /// Why carrying is sound: `Q̂` stands against the same lumped perturbation D in both closed
    /// loops, in the same units (virtual acceleration): `δ̇ = β b2 |ė|^(β−1) (D − (Q̂ + μ) S(δ))`
    /// (spec §7.2) and `σ̇ = D − (Q̂ + μ) sign(σ)` (spec §8.3). So `Q̂`, the largest `Q̂`, `Q_a`,
    /// t̄ (the first entry into the barrier, recorded once per run, §7.3) and the breach count
    /// (§12.4) carry over, and the run's report goes on from them. The phase, though, says where
    /// the surface stands (§7.3, §7.4), and the new surface has its own value: in phase B or H a
    /// surface outside the detection band `|·| ≤ ε/2` goes back to phase A, keeping `Q_a` (it has
    /// never been inside this barrier: holding `Q_max` for it or counting a breach would report a
    /// violation the switch made, not the controller); inside the band the phase carries over,
    /// and H's exit rule (§7.4) acts at the next sample. The rising-edge memory of `cap` belongs
    /// to the old surface and is cleared (the new surface is not breached inside the band, and in
    /// phase A `cap` does not count).
    pub fn resurface(&mut self, surface: f64) {
        if self.phase != Phase::Reaching && surface.abs() > 0.5 * self.gains.epsilon {
            self.phase = Phase::Reaching;
        }
        self.breached_before = false;
    }

    /// The gain `Q̂` for the sample at `t_s` with surface value `delta`; moves the phase.
    pub fn gain(&mut self, t_s: f64, delta: f64) -> f64 {
        let g = self.gains;
        let d = delta.abs();
        let near = d <= 0.5 * g.epsilon;
        let q_psb = barrier_gain(delta, g.epsilon);
        let breached = q_psb >= g.q_max; // also true for |δ| ≥ ε, where Q_psb = ∞
        let q = match (self.phase, self.policy) {
            (Phase::Reaching, _) => {
                if near {
                    self.t_bar_s.get_or_insert(t_s);
                    self.phase = Phase::Barrier;
                    q_psb
                } else {
                    self.q_a
                }
            }
            (_, BreachPolicy::Cap) => {
                if breached && !self.breached_before {
                    self.breaches += 1;
                }
                self.breached_before = breached;
                q_psb.min(g.q_max)
            }
            (Phase::Barrier, BreachPolicy::Hold) => {
                if breached {
                    self.breaches += 1;
                    self.phase = Phase::Hold;
                    g.q_max
                } else {
                    q_psb
                }
            }
            (Phase::Barrier, BreachPolicy::Rearm) => {
                if breached {
                    // Spec §12.3/§12.4: the breach sample already uses Q_max; back to A with
                    // Q_a = the previous sample's gain (integrated after this sample).
                    self.breaches += 1;
                    self.phase = Phase::Reaching;
                    self.q_a = self.q_hat;
                    g.q_max
                } else {
                    q_psb
                }
            }
            (Phase::Hold, _) => {
                if near {
                    self.phase = Phase::Barrier;
                    q_psb
                } else {
                    g.q_max
                }
            }
        };
        self.q_hat = q;
        self.max_q_hat = self.max_q_hat.max(q);
        q
    }

    /// Forward-Euler update after the step: `Q_a += ρ|δ| h` (capped) if the sample ended in A.
    pub fn advance(&mut self, h_s: f64, delta: f64) {
        let g = self.gains;
        if self.phase == Phase::Reaching && delta.abs() >= g.dead_zone {
            self.q_a = (self.q_a + g.rho * delta.abs() * h_s).min(g.q_max);
        }
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The last gain returned by [`Self::gain`].
    pub fn q_hat(&self) -> f64 {
        self.q_hat
    }

    /// The largest gain returned so far.
    pub fn max_q_hat(&self) -> f64 {
        self.max_q_hat
    }

    /// The reaching-phase gain `Q_a`.
    pub fn q_a(&self) -> f64 {
        self.q_a
    }

    /// t̄ (s): the first sample with `|δ| ≤ ε/2` in phase A; `None` until then.
    pub fn t_bar_s(&self) -> Option<f64> {
        self.t_bar_s
    }

    /// Breach count under the policy's counting rule (spec §12.4).
    pub fn breaches(&self) -> u64 {
        self.breaches
    }

    /// The gains this barrier runs with.
    pub fn gains(&self) -> &BarrierGains {
        &self.gains
    }

    /// The breach policy this barrier runs with.
    pub fn policy(&self) -> BreachPolicy {
        self.policy
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn barrier(policy: BreachPolicy) -> AdaptiveBarrier {
        AdaptiveBarrier::new(BarrierGains::default(), policy)
    }

    #[test]
    fn barrier_function_shape() {
        let eps = 0.05;
        assert_eq!(barrier_gain(0.0, eps), 0.0);
        assert!((barrier_gain(eps / 2.0, eps) - 1.0).abs() < 1e-15);
        assert!((barrier_gain(-eps / 2.0, eps) - 1.0).abs() < 1e-15);
        let mut last = -1.0;
        for i in 0..100 {
            let q = barrier_gain(eps * f64::from(i) / 100.0, eps);
            assert!(q > last);
            last = q;
        }
        assert_eq!(barrier_gain(eps, eps), f64::INFINITY);
    }

    #[test]
    fn reaching_adapts_linearly_then_detects_t_bar_once() {
        let mut b = barrier(BreachPolicy::Hold);
        assert_eq!(b.gain(0.0, 0.5), 0.0);
        b.advance(1e-3, 0.5);
        assert!((b.q_a() - 5.0 * 0.5 * 1e-3).abs() < 1e-15);
        assert_eq!(b.gain(0.001, 0.5), b.q_a());
        b.advance(1e-3, 0.5);
        // The detection sample already uses Q_psb (spec §12.3) and does not integrate Q_a.
        let q = b.gain(0.002, 0.02);
        assert_eq!(b.phase(), Phase::Barrier);
        assert_eq!(b.t_bar_s(), Some(0.002));
        assert!((q - 0.02 / 0.03).abs() < 1e-15);
        let qa = b.q_a();
        b.advance(1e-3, 0.02);
        assert_eq!(b.q_a(), qa);
        // Hold on breach, back to B at |δ| ≤ ε/2, t̄ unchanged.
        assert_eq!(b.gain(0.003, 0.06), 200.0);
        assert_eq!((b.phase(), b.breaches()), (Phase::Hold, 1));
        assert_eq!(b.gain(0.004, 0.03), 200.0);
        assert_eq!(b.phase(), Phase::Hold);
        let q = b.gain(0.005, 0.01);
        assert_eq!(b.phase(), Phase::Barrier);
        assert!((q - 0.01 / 0.04).abs() < 1e-15);
        assert_eq!(b.t_bar_s(), Some(0.002));
    }

    #[test]
    fn breach_threshold_is_where_q_psb_reaches_q_max() {
        let mut b = barrier(BreachPolicy::Hold);
        b.gain(0.0, 0.0);
        // Q_psb = Q_max at |δ| = ε Q_max / (1 + Q_max), just inside ε.
        let edge = 0.05 * 200.0 / 201.0;
        assert!(b.gain(0.1, edge * 0.999) < 200.0);
        assert_eq!(b.phase(), Phase::Barrier);
        assert_eq!(b.gain(0.2, edge * 1.0001), 200.0);
        assert_eq!(b.phase(), Phase::Hold);
    }

    #[test]
    fn reaching_gain_is_capped() {
        let mut b = barrier(BreachPolicy::Hold);
        for k in 0..100_000 {
            b.gain(f64::from(k) * 1e-3, 10.0);
            b.advance(1e-3, 10.0);
        }
        assert_eq!(b.q_a(), 200.0);
    }

    #[test]
    fn cap_counts_rising_edges_and_never_changes_phase() {
        let mut b = barrier(BreachPolicy::Cap);
        b.gain(0.0, 0.0);
        assert_eq!(b.gain(0.1, 0.07), 200.0);
        assert_eq!(b.gain(0.2, 0.08), 200.0);
        assert!(b.gain(0.3, 0.04) < 200.0);
        assert_eq!(b.gain(0.4, 0.09), 200.0);
        assert_eq!((b.breaches(), b.phase()), (2, Phase::Barrier));
    }

    #[test]
    fn rearm_returns_to_reaching_with_the_last_gain() {
        let mut b = barrier(BreachPolicy::Rearm);
        b.gain(0.0, 0.0);
        let q_prev = b.gain(0.1, 0.04);
        let q = b.gain(0.2, 0.06);
        assert_eq!((b.phase(), b.breaches()), (Phase::Reaching, 1));
        assert_eq!(q, 200.0, "the breach sample uses Q_max (spec §12.3)");
        b.advance(0.01, 0.06);
        assert!((b.q_a() - (q_prev + 5.0 * 0.06 * 0.01)).abs() < 1e-12);
        assert_eq!(b.gain(0.25, 0.04), b.q_a(), "then phase A's gain");
        b.gain(0.3, 0.01);
        assert_eq!(b.phase(), Phase::Barrier);
        assert_eq!(b.t_bar_s(), Some(0.0), "t̄ is recorded once");
    }

    #[test]
    fn resurface_keeps_the_records_and_rederives_the_phase() {
        for policy in [BreachPolicy::Hold, BreachPolicy::Cap, BreachPolicy::Rearm] {
            let mut b = barrier(policy);
            b.gain(0.0, 0.5);
            b.advance(1e-3, 0.5);
            b.gain(0.001, 0.01);
            b.gain(0.002, 0.07);
            let before = b;
            // A new surface inside ε/2: the phase and every record carry over.
            b.resurface(0.02);
            assert_eq!((b.phase(), b.q_hat(), b.q_a()), (before.phase(), before.q_hat(), before.q_a()), "{policy:?}");
            assert_eq!((b.t_bar_s(), b.breaches(), b.max_q_hat()), (Some(0.001), before.breaches(), 200.0));
            // Outside ε/2 phase B or H restarts reaching with the learnt Q_a; no breach counted.
            b.resurface(-0.04);
            assert_eq!(b.phase(), Phase::Reaching, "{policy:?}");
            assert_eq!((b.q_a(), b.breaches(), b.t_bar_s()), (before.q_a(), before.breaches(), Some(0.001)));
            assert_eq!(b.gain(0.003, -0.04), b.q_a(), "{policy:?}: phase A's gain");
            b.gain(0.004, 0.01);
            assert_eq!((b.phase(), b.t_bar_s()), (Phase::Barrier, Some(0.001)), "{policy:?}: t̄ is kept");
        }
    }

    #[test]
    fn resurface_clears_the_cap_edge_memory() {
        let mut b = barrier(BreachPolicy::Cap);
        b.gain(0.0, 0.0);
        b.gain(0.1, 0.07);
        assert_eq!(b.breaches(), 1);
        b.resurface(0.01);
        assert_eq!(b.phase(), Phase::Barrier);
        b.gain(0.2, 0.07);
        assert_eq!(b.breaches(), 2, "the new surface's first breach is a rising edge");
    }

    #[test]
    fn dead_zone_stops_reaching_adaptation() {
        let gains = BarrierGains { dead_zone: 0.02, ..BarrierGains::default() };
        let mut b = AdaptiveBarrier::new(gains, BreachPolicy::Hold);
        b.gain(0.0, 0.03);
        b.advance(1e-3, 0.015);
        assert_eq!(b.q_a(), 0.0);
    }
}
