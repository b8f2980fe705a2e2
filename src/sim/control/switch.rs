//! The live switch between controllers (issue 4): what each law saw at the last sample and
//! how a law of another family starts from it.

use super::barrier;
use super::gains::ControllerGains;
use super::laws::Switching;
use super::{ChannelLaw, Controller, ControllerKind};
use crate::sim::channels::Channel;

/// What one channel's law saw and commanded at the last control sample: the point a live
/// switch starts the next law from (issue 4).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct LastSample {
    /// Error `e = y − r` (m for z, rad for φ, θ, ψ; spec §5.1).
    pub e: f64,
    /// Error rate `ė` (m/s, rad/s).
    pub e_dot: f64,
    /// Virtual acceleration `v` (m/s², rad/s²; spec §5.1).
    pub v: f64,
}

impl ChannelLaw {
    /// Starts this freshly built law, which replaces a law of another family in a live switch,
    /// from the `last` sample of the law it replaces and that law's adaptive barrier, if it had
    /// one (see [`Controller::switch`]).
    pub(super) fn start_from(&mut self, last: &LastSample, barrier: Option<barrier::AdaptiveBarrier>) {
        match self {
            ChannelLaw::Pid(l) => l.match_output(last.e, last.e_dot, last.v),
            ChannelLaw::Abtsmc(l) => {
                if let Some(b) = barrier {
                    l.take_barrier(b);
                }
                l.start_on_surface();
            }
            ChannelLaw::Abftsmc(l) => {
                if let Some(b) = barrier {
                    l.take_barrier(b, last.e, last.e_dot);
                }
            }
            // ASMC sets I at its first sample so that s = 0 (spec §12.12); FTSMC has no state.
            ChannelLaw::Asmc(_) | ChannelLaw::Ftsmc(_) => {}
            // A registered law hands over through its API (spec §13.1 for `stsmc`).
            ChannelLaw::Registered(l) => l.law.hand_over(last),
        }
    }
}

impl Controller {
    /// Switch to `kind` with `gains`, live, without a reset (issue 4): the new law starts from
    /// the last sample's `e`, `ė` and `v` (see [`Self::control`]) without a jump in the commanded
    /// inputs where its law allows. Every method shares the cancellation `u = (−F + r̈ + v) / G`
    /// (spec §5.1), so a continuous `v` gives a continuous `u` up to one step's change of the
    /// state.
    ///
    /// * The same kind again only retunes (see [`Self::retune`]).
    /// * Between ABFTSMC (tanh) and ABFTSMC-sign only the switching function S changes
    ///   (spec §7.2, §8.4): the surface, the adaptive gain and its phase carry over.
    /// * To PID: `∫e` is set so that `−k_p e − k_d ė − k_i ∫e` is the last `v` exactly, clamped
    ///   to the anti-windup limit `|k_i ∫e| ≤ integral_limit`; with `k_i = 0` nothing can be
    ///   set ([`super::laws::PidLaw::match_output`]).
    /// * Between the barrier methods (ABFTSMC, ABFTSMC-sign, ABTSMC) the adaptive barrier
    ///   (spec §7.3, §7.4) carries over, retuned with the new gains: `Q̂`, `Q_a`, t̄, the breach
    ///   count and the largest `Q̂`; the phase is re-derived from the new surface
    ///   ([`barrier::AdaptiveBarrier::resurface`], which says why this is sound).
    /// * To ABTSMC: `I` is set at its first sample so that `σ = s + I = 0`, as ASMC's integral
    ///   makes `s(0) = 0` (spec §12.12): its switching term is `(Q̂ + μ) sign(σ)` (§8.3), and
    ///   σ = 0 starts it on the surface with no switching jump
    ///   ([`super::laws::AbtsmcLaw::start_on_surface`]).
    /// * To ASMC: its `I` is already set at its first sample so that `s = 0` (spec §8.1,
    ///   §12.12), with K̂ from 0; nothing more to set. To FTSMC: it has no state (spec §8.2),
    ///   nothing to set. To ABFTSMC from a method without a barrier: it has no state but the
    ///   barrier, which starts afresh (δ is a function of e and ė, §7.1).
    ///
    /// The continuous parts of the laws differ (ASMC's and ABTSMC's integrals enter `v` only
    /// through sign(s), sign(σ); FTSMC and ABFTSMC have no integral), so those switches still
    /// change `v` by the difference of the two laws at the same `(e, ė)`. A switch before the
    /// first sample starts the new law fresh, as [`Self::new`] does. Switching reads and sets
    /// plain values only, so a replayed edit log gives the same run bit for bit.
    pub fn switch(&mut self, kind: ControllerKind, gains: &ControllerGains) {
        let abftsmc = |k: ControllerKind| matches!(k, ControllerKind::Abftsmc | ControllerKind::AbftsmcSign);
        if kind == self.kind {
            self.retune(gains);
        } else if abftsmc(self.kind) && abftsmc(kind) {
            let switching = if kind == ControllerKind::Abftsmc { Switching::Tanh } else { Switching::Sign };
            for c in Channel::ALL {
                if let ChannelLaw::Abftsmc(l) = self.laws.get_mut(c) {
                    l.switching = switching;
                }
            }
            self.retune(gains);
            self.kind = kind;
        } else if let Some(last) = self.last_sample {
            let mut next = Controller::new(kind, gains);
            for c in Channel::ALL {
                let barrier = self.laws.get(c).barrier().copied();
                next.laws.get_mut(c).start_from(last.get(c), barrier);
            }
            // The last sample stays the one the plant was driven by: a second switch before the
            // next sample starts from it too.
            next.last_sample = Some(last);
            *self = next;
        } else {
            *self = Controller::new(kind, gains);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::channels::Channels;
    use barrier::Phase;

    const H_S: f64 = 1e-4;

    fn errors(e: f64) -> Channels<f64> {
        Channels::from_fn(|_| e)
    }

    /// `kind` driven for `n` samples at constant errors `e` (m, rad) and rates `e_dot`.
    fn driven(kind: ControllerKind, g: &ControllerGains, n: u32, e: f64, e_dot: f64) -> Controller {
        let mut ctl = Controller::new(kind, g);
        for k in 0..n {
            ctl.control(f64::from(k) * H_S, &errors(e), &errors(e_dot));
            ctl.advance(H_S);
        }
        ctl
    }

    fn v_of(ctl: &mut Controller, t_s: f64, e: f64, e_dot: f64) -> Channels<f64> {
        ctl.control(t_s, &errors(e), &errors(e_dot)).map(|s| s.v)
    }

    #[test]
    fn control_remembers_the_last_sample() {
        let g = ControllerGains::default();
        let mut ctl = Controller::new(ControllerKind::Abftsmc, &g);
        assert!(ctl.last_sample().is_none());
        let v = v_of(&mut ctl, 0.0, 0.01, -0.2);
        for c in Channel::ALL {
            assert_eq!(*ctl.last_sample().unwrap().get(c), LastSample { e: 0.01, e_dot: -0.2, v: *v.get(c) });
        }
    }

    #[test]
    fn pid_starts_at_the_last_virtual_acceleration() {
        let g = ControllerGains::default();
        for from in [ControllerKind::Abftsmc, ControllerKind::Abtsmc, ControllerKind::Asmc, ControllerKind::Ftsmc] {
            let mut ctl = driven(from, &g, 50, 0.002, 0.01);
            let v_last = ctl.last_sample().unwrap().map(|s| s.v);
            ctl.switch(ControllerKind::Pid, &g);
            let v = v_of(&mut ctl, 50.0 * H_S, 0.002, 0.01);
            for c in Channel::ALL {
                let (a, b) = (*v.get(c), *v_last.get(c));
                assert!((a - b).abs() <= 1e-12 * (1.0 + b.abs()), "{from} {c:?}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn pid_start_is_clamped_to_the_anti_windup_limit_and_needs_k_i() {
        let mut g = ControllerGains::default();
        // ABFTSMC far from its surface commands ±(Q̂ + μ) ≈ ±μ beyond v_eq; a small limit binds.
        let mut ctl = driven(ControllerKind::Abftsmc, &g, 1, 0.5, 0.0);
        let p = g.pid.z;
        let wanted = -(ctl.last_sample().unwrap().z.v + p.kp * 0.5);
        g.pid.z.integral_limit = 0.5 * wanted.abs();
        g.pid.phi.ki = 0.0;
        ctl.switch(ControllerKind::Pid, &g);
        let ChannelLaw::Pid(z) = ctl.laws().z else { panic!("PID") };
        assert_eq!(z.integral() * p.ki, 0.5 * wanted, "|k_i ∫e| = integral_limit, on the side of −v − k_p e");
        let ChannelLaw::Pid(phi) = ctl.laws().phi else { panic!("PID") };
        assert_eq!(phi.integral(), 0.0, "k_i = 0: the integral cannot act");
    }

    #[test]
    fn abtsmc_takes_the_barrier_and_starts_on_its_surface() {
        let g = ControllerGains::default();
        let mut ctl = driven(ControllerKind::Abftsmc, &g, 200, 0.001, 0.0);
        let before = *ctl.laws().z.barrier().unwrap();
        assert_eq!(before.phase(), Phase::Barrier);
        ctl.switch(ControllerKind::Abtsmc, &g);
        assert_eq!(ctl.kind(), ControllerKind::Abtsmc);
        assert_eq!(*ctl.laws().z.barrier().unwrap(), before);
        let s = ctl.control(200.0 * H_S, &errors(0.3), &errors(-1.0));
        for c in Channel::ALL {
            let s = s.get(c);
            assert_eq!(s.surface, Some(0.0), "{c:?}: σ = 0 exactly");
            assert_eq!(s.integrator, Some(-(-1.0 + g.abtsmc.get(c).lambda * 0.3)), "{c:?}: I = −s");
        }
        // A fresh ABTSMC starts with I(0) = 0 (spec §8.3), so σ = s.
        let mut fresh = Controller::new(ControllerKind::Abtsmc, &g);
        let s = fresh.control(0.0, &errors(0.3), &errors(-1.0));
        assert_eq!(s.z.surface, Some(-1.0 + 2.0 * 0.3));
    }

    #[test]
    fn abftsmc_after_abtsmc_rederives_the_phase_from_delta() {
        let g = ControllerGains::default();
        let mut ctl = driven(ControllerKind::Abftsmc, &g, 200, 0.001, 0.0);
        ctl.switch(ControllerKind::Abtsmc, &g);
        // ABTSMC on σ = 0 stays in phase B; then e = 0.1 m, where δ = 0.1 + 5 · 0.01 > ε/2.
        for k in 200..210 {
            ctl.control(f64::from(k) * H_S, &errors(0.1), &errors(0.0));
            ctl.advance(H_S);
        }
        let under_abtsmc = *ctl.laws().z.barrier().unwrap();
        assert_eq!(under_abtsmc.phase(), Phase::Barrier);
        ctl.switch(ControllerKind::Abftsmc, &g);
        let b = ctl.laws().z.barrier().unwrap();
        assert_eq!(b.phase(), Phase::Reaching, "δ starts outside the barrier: reaching again");
        assert_eq!((b.t_bar_s(), b.breaches(), b.q_a()), (under_abtsmc.t_bar_s(), 0, under_abtsmc.q_a()));
        // Near δ = 0 the phase carries over.
        let mut near = driven(ControllerKind::Abftsmc, &g, 200, 0.001, 0.0);
        near.switch(ControllerKind::Abtsmc, &g);
        near.control(200.0 * H_S, &errors(0.001), &errors(0.0));
        near.advance(H_S);
        near.switch(ControllerKind::Abftsmc, &g);
        assert_eq!(near.laws().z.barrier().unwrap().phase(), Phase::Barrier);
    }

    #[test]
    fn the_same_kind_again_only_retunes() {
        let g = ControllerGains::default();
        for kind in ControllerKind::ALL {
            let mut ctl = driven(kind, &g, 100, 0.01, 0.1);
            let before = ctl.clone();
            ctl.switch(kind, &g);
            assert_eq!(ctl, before, "{kind}");
        }
    }

    #[test]
    fn a_second_switch_before_the_next_sample_starts_from_the_same_sample() {
        let g = ControllerGains::default();
        let mut ctl = driven(ControllerKind::Abftsmc, &g, 50, 0.002, 0.01);
        let last = *ctl.last_sample().unwrap();
        ctl.switch(ControllerKind::Asmc, &g);
        ctl.switch(ControllerKind::Pid, &g);
        assert_eq!(*ctl.last_sample().unwrap(), last);
        let v = v_of(&mut ctl, 50.0 * H_S, 0.002, 0.01);
        assert!((v.theta - last.theta.v).abs() <= 1e-12 * (1.0 + last.theta.v.abs()));
    }

    #[test]
    fn a_switch_before_any_sample_is_a_fresh_law() {
        let g = ControllerGains::default();
        for from in ControllerKind::ALL {
            for to in ControllerKind::ALL {
                let mut ctl = Controller::new(from, &g);
                ctl.switch(to, &g);
                assert_eq!(ctl, Controller::new(to, &g), "{from} -> {to}");
            }
        }
    }
}
