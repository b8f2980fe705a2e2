//! Live controller switches without a reset (issue 4): the new controller starts from the
//! current state without a jump in the commanded inputs where its law allows
//! (`Controller::switch`, spec §5.1, §7, §8, §12.12).
//!
//! `cargo test --release --test bumpless -- --nocapture` prints the jump table of paper
//! scenario 1 at t = 25 s.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use quadlab::sim::channels::{Channel, Channels};
use quadlab::sim::control::ControllerKind;
use quadlab::sim::control::barrier::Phase;
use quadlab::sim::scenario::builtin_default;
use quadlab::sim::simulator::{Edit, Sim};
use quadlab::sim::telemetry::Sample;

/// Where the switches happen: 25 s into paper scenario 1, 5 s after its faults began.
const SWITCH_TIME_S: f64 = 25.0;

/// How many samples before the switch set the scale of an ordinary one-step change.
const SCALE_WINDOW_SAMPLES: usize = 100;

/// Paper scenario 1 (the built-in scenario) flown under ABFTSMC up to `t_s`: the simulation,
/// its last sample, and per channel the largest one-step change `|u_k+1 − u_k|` (N, N m) over
/// the last [`SCALE_WINDOW_SAMPLES`] samples.
fn flown_to(t_s: f64) -> (Sim, Sample, Channels<f64>) {
    let s = builtin_default().unwrap();
    let mut sim = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
    let k_switch = (t_s / s.h_s).round() as u64;
    let mut samples = Vec::with_capacity(SCALE_WINDOW_SAMPLES + 1);
    while sim.step_index() < k_switch {
        let sample = sim.step().expect("ABFTSMC keeps control of paper scenario 1");
        if sim.step_index() + SCALE_WINDOW_SAMPLES as u64 > k_switch {
            samples.push(sample);
        }
    }
    let mut scale = Channels::from_fn(|_| 0.0_f64);
    for w in samples.windows(2) {
        for c in Channel::ALL {
            let du = (w[1].u_cmd.get(c) - w[0].u_cmd.get(c)).abs();
            *scale.get_mut(c) = scale.get(c).max(du);
        }
    }
    (sim, *samples.last().unwrap(), scale)
}

/// `|u_after − u_before|` per channel (N, N m).
fn jump(before: &Sample, after: &Sample) -> Channels<f64> {
    Channels::from_fn(|c| (after.u_cmd.get(c) - before.u_cmd.get(c)).abs())
}

/// The first sample after switching `sim` to `kind`.
fn first_after_switch(sim: &Sim, kind: ControllerKind) -> (Sim, Sample) {
    let mut b = sim.clone();
    b.apply(&Edit::Controller(kind));
    let first = b.step().expect("one more step");
    (b, first)
}

#[test]
fn jump_table_at_25_s_of_paper_scenario_1() {
    let (sim, last, scale) = flown_to(SWITCH_TIME_S);
    let mut plain = sim.clone();
    let next = plain.step().unwrap();
    println!(
        "\npaper scenario 1, switch from abftsmc at t = {SWITCH_TIME_S} s: |Δu| = |u(first sample after) − u(last before)|"
    );
    println!(
        "{:<14} {:>12} {:>12} {:>12} {:>12} {:>12} {:>10} {:>10}",
        "to", "|Δu_z| N", "|Δu_φ| N m", "|Δu_θ| N m", "|Δu_ψ| N m", "max |Δu|", "ratio", "own ratio"
    );
    let ratio = |d: &Channels<f64>| Channel::ALL.into_iter().map(|c| d.get(c) / scale.get(c)).fold(0.0, f64::max);
    let row = |name: &str, d: &Channels<f64>, own: Option<&Channels<f64>>| {
        let max = Channel::ALL.into_iter().map(|c| *d.get(c)).fold(0.0, f64::max);
        let own = own.map_or(String::from("-"), |o| format!("{:.3e}", ratio(o)));
        println!(
            "{name:<14} {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e} {max:>12.4e} {:>10.3e} {own:>10}",
            d.z,
            d.phi,
            d.theta,
            d.psi,
            ratio(d)
        );
    };
    row("(no switch)", &jump(&last, &next), None);
    row("(100-step max)", &scale, None);
    for kind in ControllerKind::ALL {
        let (mut b, first) = first_after_switch(&sim, kind);
        // The new law's own one-step changes over the next 100 samples (its chattering).
        let mut own = Channels::from_fn(|_| 0.0_f64);
        let mut prev = first;
        for _ in 0..SCALE_WINDOW_SAMPLES {
            let Some(next) = b.step() else { break };
            for c in Channel::ALL {
                *own.get_mut(c) = own.get(c).max(*jump(&prev, &next).get(c));
            }
            prev = next;
        }
        row(kind.name(), &jump(&last, &first), Some(&own));
    }
    println!("ratio: the largest |Δu_c| / (ABFTSMC's largest one-step |Δu_c| of the 100 samples before);");
    println!("own ratio: the same for the new law's largest one-step change over the 100 samples after.");
}

#[test]
fn abftsmc_to_pid_commands_no_jump() {
    let (sim, last, scale) = flown_to(SWITCH_TIME_S);
    let (_, first) = first_after_switch(&sim, ControllerKind::Pid);
    let d = jump(&last, &first);
    for c in Channel::ALL {
        assert!(
            *d.get(c) <= 10.0 * scale.get(c),
            "{c:?}: |Δu| = {} at the switch, one step of ABFTSMC changes it by up to {}",
            d.get(c),
            scale.get(c)
        );
    }
    // The virtual acceleration of the first PID sample is the last ABFTSMC one, up to the
    // change one step of the state makes through k_p e + k_d ė.
    let g = sim.gains();
    for c in Channel::ALL {
        let (ls, fs) = (last.channels.get(c), first.channels.get(c));
        assert!(ls.integrator.is_none() && fs.integrator.is_some());
        let p = g.pid.get(c);
        let (de, de_dot) = (e(&first, c) - e(&last, c), e_dot(&first, c) - e_dot(&last, c));
        let expected = ls.v - p.kp * de - p.kd * de_dot;
        assert!((fs.v - expected).abs() <= 1e-9 * (1.0 + ls.v.abs()), "{c:?}: v {} vs {}", fs.v, expected);
    }
}

/// `e` of channel `c` in `s` (m or rad), as the controller saw it (spec §5.1).
fn e(s: &Sample, c: Channel) -> f64 {
    let e = s.errors();
    match c {
        Channel::Z => e.z,
        Channel::Phi => e.phi,
        Channel::Theta => e.theta,
        Channel::Psi => e.psi,
    }
}

/// `ė` of channel `c` in `s` (m/s or rad/s).
fn e_dot(s: &Sample, c: Channel) -> f64 {
    let x = &s.state;
    let r = &s.reference;
    match c {
        Channel::Z => x.velocity_mps.z - r.z.rate,
        Channel::Phi => x.euler_rate_radps.x - r.phi.rate,
        Channel::Theta => x.euler_rate_radps.y - r.theta.rate,
        Channel::Psi => x.euler_rate_radps.z - r.psi.rate,
    }
}

#[test]
fn abftsmc_to_abtsmc_carries_the_barrier_and_starts_sigma_at_zero() {
    let (sim, _, _) = flown_to(SWITCH_TIME_S);
    let barrier_of = |s: &Sim, c: Channel| *s.controller().laws().get(c).barrier().unwrap();
    let mut b = sim.clone();
    b.apply(&Edit::Controller(ControllerKind::Abtsmc));
    for c in Channel::ALL {
        let (old, new) = (barrier_of(&sim, c), barrier_of(&b, c));
        assert_eq!(new.q_hat(), old.q_hat(), "{c:?}: Q̂ carries over");
        assert_eq!(new.max_q_hat(), old.max_q_hat(), "{c:?}");
        assert_eq!(new.q_a(), old.q_a(), "{c:?}");
        assert_eq!(new.t_bar_s(), old.t_bar_s(), "{c:?}: t̄ is the run's, not the switch time");
        assert_eq!(new.breaches(), old.breaches(), "{c:?}");
        assert_eq!(new.phase(), old.phase(), "{c:?}: σ starts inside the barrier");
        assert!(old.t_bar_s().is_some(), "{c:?}: 25 s in, every channel has reached its barrier");
    }
    let first = b.step().unwrap();
    for c in Channel::ALL {
        let s = first.channels.get(c);
        assert_eq!(s.surface, Some(0.0), "{c:?}: σ = s + I starts at 0");
        assert_eq!(s.phase, Some(Phase::Barrier), "{c:?}");
        // On σ = 0 the switching term (Q̂ + μ) sign(σ) is off: v is the continuous part alone.
        let g = sim.gains().abtsmc.get(c);
        let (e, e_dot) = (e(&first, c), e_dot(&first, c));
        let s_lin = e_dot + g.lambda * e;
        let reach = g.k1 * s_lin + g.k2 * s_lin.abs().powf(g.gamma_t).copysign(s_lin);
        assert!((s.v - (-g.lambda * e_dot - reach)).abs() <= 1e-12 * (1.0 + s.v.abs()), "{c:?}");
    }
    // The run goes on under ABTSMC with the carried records and keeps control.
    let report = b.run(|_| {});
    assert!(report.lost_control.is_none());
    for c in Channel::ALL {
        assert_eq!(*report.t_bar_s.get(c), barrier_of(&sim, c).t_bar_s(), "{c:?}");
        assert!(*report.breaches.get(c) >= barrier_of(&sim, c).breaches(), "{c:?}");
    }
}

#[test]
fn abtsmc_and_back_keeps_one_barrier_record() {
    let (sim, _, _) = flown_to(SWITCH_TIME_S);
    let mut b = sim.clone();
    b.apply(&Edit::Controller(ControllerKind::Abtsmc));
    for _ in 0..10_000 {
        b.step().unwrap();
    }
    b.apply(&Edit::Controller(ControllerKind::Abftsmc));
    let report = b.run(|_| {});
    assert!(report.lost_control.is_none());
    for c in Channel::ALL {
        let old = sim.controller().laws().get(c).barrier().unwrap();
        assert_eq!(*report.t_bar_s.get(c), old.t_bar_s(), "{c:?}: t̄ is recorded once per run");
        assert!(*report.breaches.get(c) >= old.breaches(), "{c:?}: breach counts never restart");
        assert!(report.max_gain.get(c).unwrap() >= old.max_q_hat(), "{c:?}");
    }
}

#[test]
fn switching_is_deterministic() {
    let (sim, _, _) = flown_to(SWITCH_TIME_S);
    for kind in ControllerKind::ALL {
        let fly = || {
            let mut b = sim.clone();
            b.apply(&Edit::Controller(kind));
            for _ in 0..5_000 {
                if b.step().is_none() {
                    break;
                }
            }
            b.apply(&Edit::Controller(ControllerKind::Abftsmc));
            b.run(|_| {})
        };
        assert_eq!(fly(), fly(), "{kind}");
    }
}

#[test]
fn a_switch_before_the_first_sample_is_a_fresh_start() {
    let s = builtin_default().unwrap();
    for kind in ControllerKind::ALL {
        let mut switched = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
        switched.apply(&Edit::Controller(kind));
        let mut fresh = Sim::new(&s, kind).unwrap();
        for _ in 0..20_000 {
            assert_eq!(switched.step(), fresh.step(), "{kind}");
        }
    }
}

#[test]
fn sign_to_abtsmc_at_10_s_carries_the_gain_and_keeps_control() {
    // The counterpart of live_edits.rs's tanh → sign → ABTSMC sequence under the carrying rule.
    let s = builtin_default().unwrap();
    let mut sim = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
    for _ in 0..100_000 {
        sim.step().unwrap();
    }
    sim.apply(&Edit::Controller(ControllerKind::AbftsmcSign));
    let q_hat = |s: &Sim| Channel::ALL.map(|c| s.controller().laws().get(c).barrier().unwrap().q_hat());
    let before = q_hat(&sim);
    sim.apply(&Edit::Controller(ControllerKind::Abtsmc));
    assert_eq!(q_hat(&sim), before);
    assert!(sim.run(|_| {}).lost_control.is_none(), "ABTSMC takes over at 10 s and keeps control");
}
