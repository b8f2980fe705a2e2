//! Edits to a running simulation (issue 4: live tuning): what carries over and what does not.
#![allow(clippy::unwrap_used)]

mod common;

use common::scenario;
use quadlab::sim::channels::Channel;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::simulator::{Edit, Sim};

fn flown(file: &str, kind: ControllerKind, steps: u64) -> Sim {
    let s = scenario(file);
    let mut sim = Sim::new(&s, kind).unwrap();
    // A baseline that loses control earlier simply stops there.
    for _ in 0..steps {
        if sim.step().is_none() {
            break;
        }
    }
    sim
}

#[test]
fn retuning_with_the_same_gains_changes_nothing_at_all() {
    // The adaptive gains, phases and integrators carry over: re-sending the gains a run already
    // has must leave the rest of the run bit-identical.
    for kind in ControllerKind::ALL {
        let mut a = flown("paper-scenario-2.toml", kind, 210_000);
        let mut b = a.clone();
        let gains = *b.gains();
        b.apply(&Edit::Gains(gains.into()));
        let (ra, rb) = (a.run(|_| {}), b.run(|_| {}));
        assert_eq!(ra, rb, "{kind}");
    }
}

#[test]
fn tanh_to_sign_keeps_the_adaptive_gain_and_the_surface() {
    let mut sim = flown("paper-scenario-1.toml", ControllerKind::Abftsmc, 100_000);
    let before: Vec<_> = Channel::ALL.map(|c| sim.controller().laws().get(c).barrier().unwrap().q_hat()).to_vec();
    sim.apply(&Edit::Controller(ControllerKind::AbftsmcSign));
    assert_eq!(sim.controller().kind(), ControllerKind::AbftsmcSign);
    let after: Vec<_> = Channel::ALL.map(|c| sim.controller().laws().get(c).barrier().unwrap().q_hat()).to_vec();
    assert_eq!(before, after);
    // ABTSMC has the same adaptive barrier: it takes Q̂ over too (tests/bumpless.rs has the rest).
    sim.apply(&Edit::Controller(ControllerKind::Abtsmc));
    let carried: Vec<_> = Channel::ALL.map(|c| sim.controller().laws().get(c).barrier().unwrap().q_hat()).to_vec();
    assert_eq!(carried, before);
    assert!(sim.run(|_| {}).lost_control.is_none(), "ABTSMC takes over at 10 s and keeps control");
}

#[test]
fn a_smaller_q_max_caps_the_running_gain() {
    let mut sim = flown("paper-scenario-2.toml", ControllerKind::Abftsmc, 210_000);
    let mut g = *sim.gains();
    for c in Channel::ALL {
        g.barrier.get_mut(c).q_max = 1.0;
    }
    sim.apply(&Edit::Gains(g.into()));
    for c in Channel::ALL {
        assert!(sim.controller().laws().get(c).barrier().unwrap().q_hat() <= 1.0);
    }
}

#[test]
fn clearing_the_faults_heals_every_actuator_from_the_next_step() {
    let mut sim = flown("paper-scenario-2.toml", ControllerKind::Abftsmc, 210_000);
    assert!(sim.step().unwrap().effectiveness.iter().any(|&l| l < 1.0));
    sim.apply(&Edit::ClearFaults);
    assert_eq!(sim.step().unwrap().effectiveness, [1.0; 4]);
    assert!(sim.faults().is_empty());
}

#[test]
fn turning_the_disturbance_off_at_the_start_is_the_run_without_it() {
    let s = scenario("paper-scenario-1.toml");
    let mut live = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
    let mut off = s.disturbance;
    off.enabled = false;
    live.apply(&Edit::Disturbance(off));
    let mut quiet = s.clone();
    quiet.disturbance = off;
    let expected = Sim::new(&quiet, ControllerKind::Abftsmc).unwrap().run(|_| {});
    assert_eq!(live.run(|_| {}), expected);
}

#[test]
fn clearing_one_actuator_keeps_the_other_faults() {
    // Paper scenario 2: rotors 1 and 2 at 0.5 from 20 s.
    let mut sim = flown("paper-scenario-2.toml", ControllerKind::Abftsmc, 210_000);
    sim.apply(&Edit::ClearFault(quadlab::sim::channels::Rotor::new(1).unwrap()));
    let l = sim.step().unwrap().effectiveness;
    assert_eq!(l[0], 1.0);
    assert_eq!(l[1], 0.5);
}
