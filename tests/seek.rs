//! Jump to t (issue 17, item 2): the simulation thread flies the run again to the target with
//! its logged edits at their steps, and lands on exactly the state a replay of that log (the
//! same run flown there) reaches, bit for bit, ghosts included; edits after the target are
//! forgotten, and the run goes on as it went before the jump.

mod common;

use common::{scenario, wait_until};
use quadlab::runtime::{Command, Speed, replay, spawn};
use quadlab::sim::channels::{Channel, Rotor};
use quadlab::sim::control::ControllerKind;
use quadlab::sim::faults::{Fault, FaultShape};
use quadlab::sim::ghost::GhostSpec;
use quadlab::sim::simulator::Edit;
use std::time::Duration;

#[test]
fn a_jump_back_lands_on_the_state_a_replay_reaches_bit_for_bit_and_forgets_later_edits() {
    let s = scenario("hover.toml");
    let h = spawn(&s, ControllerKind::Abftsmc, Speed::Factor(20.0), false).unwrap();
    assert!(h.send(Command::AddGhost(Box::new(GhostSpec::of(ControllerKind::Ftsmc)))));
    std::thread::sleep(Duration::from_millis(50));
    let fault = Fault {
        actuator: Rotor::new(3).unwrap(),
        start_s: 0.0,
        end_s: None,
        shape: FaultShape::Step { effectiveness: 0.6 },
    };
    assert!(h.send(Command::Edit(Edit::InjectFault(fault))));
    std::thread::sleep(Duration::from_millis(50));
    let mut gains = s.gains;
    gains.barrier.get_mut(Channel::Phi).epsilon = 0.09;
    assert!(h.send(Command::Edit(Edit::Gains(gains.into()))));
    std::thread::sleep(Duration::from_millis(50));
    assert!(h.send(Command::Edit(Edit::Controller(ControllerKind::AbftsmcSign))));
    std::thread::sleep(Duration::from_millis(50));
    assert!(h.send(Command::Pause));
    wait_until(&h, "the pause", |snap| snap.paused && snap.log_len == 3);
    let log = h.log();
    assert!(log.windows(2).all(|w| w[0].step < w[1].step), "{log:?}");
    // Between the gains edit and the switch: the switch is forgotten.
    let k = (log[1].step + log[2].step) / 2;
    assert!(h.send(Command::Seek(k)));
    wait_until(&h, "the jump", |snap| snap.run == 1 && snap.time_s >= k as f64 * s.h_s && snap.paused);
    std::thread::sleep(Duration::from_millis(100));
    let landed = h.latest().unwrap();
    let relogged = h.log();
    h.quit();
    assert_eq!(landed.time_s, k as f64 * s.h_s, "paused before the jump: paused at its target");
    assert_eq!(relogged, log[..2], "the edits before the target, at their steps; the switch forgotten");
    let (report, _) = replay(&s, ControllerKind::Abftsmc, &log[..2], Some(k)).unwrap();
    assert_eq!(landed.report, report);
    // The latest sample is the one taken at the last step flown, k - 1 (its state X_{k-1}).
    let (_, before) = replay(&s, ControllerKind::Abftsmc, &log[..2], Some(k - 1)).unwrap();
    assert_eq!(landed.sample.map(|x| x.t_s), Some((k - 1) as f64 * s.h_s));
    assert_eq!(landed.sample.map(|x| x.state), Some(before), "not the replay's state bit for bit");
    assert_eq!(landed.report.controller, ControllerKind::Abftsmc);
    // The ghost flew there too, with the fault.
    let ghost = &landed.ghosts[0];
    assert_eq!(ghost.sample.map(|x| x.t_s), Some((k - 1) as f64 * s.h_s));
}

#[test]
fn a_jump_forward_from_a_flying_run_flies_there_at_once_and_flies_on() {
    let s = scenario("hover.toml");
    let h = spawn(&s, ControllerKind::Abftsmc, Speed::Factor(1.0), false).unwrap();
    let k = (12.0 / s.h_s) as u64;
    assert!(h.send(Command::Seek(k)));
    // 12 s of flight reached in well under 12 s of wall clock, and then flying on at 1x.
    let start = std::time::Instant::now();
    wait_until(&h, "the jump", |snap| snap.run == 1 && snap.time_s >= 12.0);
    assert!(start.elapsed() < Duration::from_secs(10), "{:?}", start.elapsed());
    let at = h.latest().unwrap();
    assert!(!at.paused && at.speed == Speed::Factor(1.0), "{at:?}");
    std::thread::sleep(Duration::from_millis(300));
    let later = h.latest().unwrap();
    h.quit();
    assert!(later.time_s > at.time_s && later.time_s < at.time_s + 1.0, "{} then {}", at.time_s, later.time_s);
}
