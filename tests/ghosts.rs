//! Ghosts (issue 6): vehicles flying beside the primary one are independent runs of the same
//! scenario. Each ghost's indices equal its solo run bit for bit: flown from the start, joining
//! mid-run, in the live runtime with edits, and in the recorder's re-flown session.
#![allow(clippy::unwrap_used)]

mod common;

use common::{scenario, wait_until};
use quadlab::runtime::{Command, LoggedEdit, Speed, replay, spawn};
use quadlab::sim::channels::{Channel, Rotor};
use quadlab::sim::control::ControllerKind;
use quadlab::sim::faults::{Fault, FaultShape};
use quadlab::sim::ghost::{Ghost, GhostSpec};
use quadlab::sim::scenario::Scenario;
use quadlab::sim::simulator::{Edit, RunReport, Sim, Status};
use std::time::{Duration, Instant};

/// A short paper scenario 1 (rotor fault at 3 s of an 8 s run).
fn short() -> Scenario {
    let mut s = scenario("paper-scenario-1.toml");
    s.duration_s = 8.0;
    for f in &mut s.faults {
        f.start_s = 3.0;
        f.end_s = None;
    }
    s
}

fn solo(s: &Scenario, spec: GhostSpec, shared: &[LoggedEdit]) -> RunReport {
    replay(&spec.scenario(s), spec.controller, shared, None).unwrap().0
}

#[test]
fn a_ghost_flown_beside_the_primary_equals_its_solo_run() {
    let s = short();
    let specs = [GhostSpec::of(ControllerKind::AbftsmcSign), GhostSpec::of(ControllerKind::Asmc)];
    let mut primary = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
    let mut ghosts: Vec<Ghost> = (0u32..).zip(specs).map(|(i, g)| Ghost::new(i, &s, g).unwrap()).collect();
    loop {
        let stepped = primary.step();
        // Lockstep as the runtime does it: the step that ends the run too.
        for g in &mut ghosts {
            g.step();
        }
        if stepped.is_none() {
            break;
        }
    }
    for g in &ghosts {
        assert_eq!(g.status(), Status::Finished, "{:?}", g.spec);
        assert_eq!(g.report(), solo(&s, g.spec, &[]), "{:?}", g.spec);
    }
    // And they are different runs: sign chatters more than tanh.
    let tv = |r: &RunReport| *r.chattering.tv_u_per_s.get(Channel::Z);
    assert!(tv(&ghosts[0].report()) > 10.0 * tv(&primary.report()));
}

#[test]
fn a_ghost_joining_mid_run_is_where_one_flown_from_the_start_would_be() {
    let s = short();
    let spec = GhostSpec::of(ControllerKind::Ftsmc);
    let fault = Fault {
        actuator: Rotor::new(3).unwrap(),
        start_s: 1.0,
        end_s: None,
        shape: FaultShape::Step { effectiveness: 0.6 },
    };
    let mut gains = s.gains;
    gains.barrier.get_mut(Channel::Theta).epsilon = 0.07;
    let log = vec![
        LoggedEdit { step: 5_000, t_s: 0.5, edit: Edit::InjectFault(fault) },
        // The primary's own: the ghost ignores it.
        LoggedEdit { step: 7_000, t_s: 0.7, edit: Edit::Gains(gains.into()) },
        LoggedEdit { step: 20_000, t_s: 2.0, edit: Edit::ClearFaults },
    ];
    let joined = Ghost::joining(0, &s, spec, &log, 25_000).unwrap();
    assert_eq!(joined.sim().step_index(), 25_000);
    let mut from_start = Ghost::new(1, &s, spec).unwrap();
    let mut next = 0;
    while from_start.sim().step_index() < 25_000 {
        while next < log.len() && log[next].step <= from_start.sim().step_index() {
            from_start.apply(&log[next].edit);
            next += 1;
        }
        from_start.step();
    }
    assert_eq!(joined.report(), from_start.report());
    assert_eq!(joined.sim().state(), from_start.sim().state());
    // Flown to the end, it equals the solo run of the shared edits alone.
    let mut joined = joined;
    while joined.step().is_some() {}
    let shared: Vec<LoggedEdit> = log.iter().filter(|e| e.edit.is_shared()).cloned().collect();
    assert_eq!(shared.len(), 2);
    assert_eq!(joined.report(), solo(&s, spec, &shared));
}

#[test]
fn live_ghosts_take_the_shared_edits_and_equal_their_solo_runs() {
    let s = short();
    let h = spawn(&s, ControllerKind::Abftsmc, Speed::Factor(20.0), true).unwrap();
    let mut own = s.gains;
    own.barrier.get_mut(Channel::Phi).epsilon = 0.09;
    let specs = [
        GhostSpec::of(ControllerKind::AbftsmcSign),
        // One controller with two gain sets.
        GhostSpec { controller: ControllerKind::Abftsmc, gains: Some(own) },
    ];
    assert!(h.send(Command::AddGhost(Box::new(specs[0]))));
    assert!(h.send(Command::Resume));
    std::thread::sleep(Duration::from_millis(50));
    let fault = Fault {
        actuator: Rotor::new(2).unwrap(),
        start_s: 0.0,
        end_s: None,
        shape: FaultShape::Step { effectiveness: 0.7 },
    };
    assert!(h.send(Command::Edit(Edit::InjectFault(fault))));
    std::thread::sleep(Duration::from_millis(50));
    // Added mid-run: caught up with the fault already injected.
    assert!(h.send(Command::AddGhost(Box::new(specs[1]))));
    std::thread::sleep(Duration::from_millis(50));
    let mut gains = s.gains;
    gains.barrier.get_mut(Channel::Z).epsilon = 0.08;
    assert!(h.send(Command::Edit(Edit::Gains(gains.into()))));
    assert!(h.send(Command::SetSpeed(Speed::Max)));
    // Telemetry carried every ghost's samples with the primary's. The queue is bounded (a
    // full queue drops batches, counted), so it is drained while the run goes on: a test
    // that drained it only at the end lost ghost 1's batches on a loaded machine.
    let mut ghost_samples = [0usize; 2];
    let mut primary_samples = 0;
    let mut drain = |h: &quadlab::runtime::SimHandle| {
        while let Ok(b) = h.telemetry.try_recv() {
            primary_samples += b.samples.len();
            for g in &b.ghosts {
                ghost_samples[g.id as usize] += g.samples.len();
            }
        }
    };
    let start = Instant::now();
    while !h.latest().is_some_and(|snap| snap.status != Status::Running && snap.ghosts.len() == 2) {
        drain(&h);
        assert!(start.elapsed() < Duration::from_secs(120), "timed out waiting for the end of the run");
        std::thread::sleep(Duration::from_millis(2));
    }
    drain(&h);
    let live = h.latest().unwrap();
    assert_eq!(live.dropped_batches, 0, "telemetry batches were dropped: the counts below would not hold");
    let log = h.log();
    h.quit();

    assert_eq!(log.len(), 2, "{log:?}");
    let shared: Vec<LoggedEdit> = log.iter().filter(|e| e.edit.is_shared()).cloned().collect();
    assert_eq!(live.report, replay(&s, ControllerKind::Abftsmc, &log, None).unwrap().0);
    for (g, spec) in live.ghosts.iter().zip(specs) {
        assert_eq!(g.spec, spec);
        assert_eq!(g.status, Status::Finished);
        assert_eq!(g.report, solo(&s, spec, &shared), "ghost {}", g.label);
    }
    // Issue 13: a ghost with a gain set of its own is named by its set (was "ABFTSMC (own gains)").
    assert_eq!(live.ghosts[1].label, "ABFTSMC@gains1");
    // Saved as a session log (version 2 keeps the ghosts), read back and replayed: the same
    // numbers for the vehicle and each ghost.
    let session = quadlab::runtime::session_file(&s, ControllerKind::Abftsmc, log.clone(), &live);
    let text = quadlab::sim::scenario::session_to_toml(&session);
    let back = quadlab::sim::scenario::parse_session("s.toml", &text).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back.ghosts, specs.to_vec());
    let outcomes = quadlab::batch::replay_session(&back, false).unwrap();
    assert_eq!(outcomes.len(), 3);
    assert_eq!(outcomes[0].report, live.report);
    for (o, g) in outcomes[1..].iter().zip(&live.ghosts) {
        assert_eq!(o.report, g.report, "{}", g.label);
    }
    // The replay's rows name the ghost as the window did.
    let rows: Vec<String> = outcomes.iter().map(|o| o.name()).collect();
    assert_eq!(rows[2], "abftsmc@gains1", "{rows:?}");
    assert_eq!(outcomes[0].label, None);
    // Ghost 0 flew from the first step; ghost 1 only sends samples from where it joined.
    assert_eq!(ghost_samples[0], primary_samples);
    assert!(ghost_samples[1] > 0 && ghost_samples[1] < primary_samples);
}

#[test]
fn ghosts_are_removed_and_fly_again_from_the_start_after_a_reset() {
    let s = short();
    let h = spawn(&s, ControllerKind::Abftsmc, Speed::Max, true).unwrap();
    for k in [ControllerKind::Asmc, ControllerKind::Ftsmc, ControllerKind::Pid] {
        assert!(h.send(Command::AddGhost(Box::new(GhostSpec::of(k)))));
    }
    wait_until(&h, "three ghosts", |snap| snap.ghosts.len() == 3);
    let ids: Vec<u32> = h.latest().unwrap().ghosts.iter().map(|g| g.id).collect();
    assert!(h.send(Command::RemoveGhost(ids[1])));
    assert!(h.send(Command::Resume));
    wait_until(&h, "the end", |snap| snap.status != Status::Running && snap.ghosts.len() == 2);
    assert!(h.send(Command::Reset));
    wait_until(&h, "the new run", |snap| snap.run == 1);
    let snap = h.latest().unwrap();
    let kinds: Vec<ControllerKind> = snap.ghosts.iter().map(|g| g.spec.controller).collect();
    assert_eq!(kinds, [ControllerKind::Asmc, ControllerKind::Pid]);
    assert!(snap.ghosts.iter().all(|g| g.report.steps == snap.report.steps), "ghosts restarted with the run");
    // No more than six vehicles.
    for k in ControllerKind::ALL {
        assert!(h.send(Command::AddGhost(Box::new(GhostSpec::of(k)))));
    }
    wait_until(&h, "five ghosts", |snap| snap.ghosts.len() == 5);
    std::thread::sleep(Duration::from_millis(50));
    assert_eq!(h.latest().unwrap().ghosts.len(), 5);
    h.quit();
}

#[test]
#[cfg(feature = "gui")] // the recorder
fn the_recorders_flight_flies_the_ghosts_too() {
    let s = short();
    let ghosts = [GhostSpec::of(ControllerKind::AbftsmcSign), GhostSpec::of(ControllerKind::Abtsmc)];
    let mut flight = quadlab::headless::record::Flight::new(&s, ControllerKind::Abftsmc, &[], None, &ghosts).unwrap();
    flight.advance_to(s.duration_s);
    let snap = flight.run_state(1.0);
    assert_eq!(snap.ghosts.len(), 2);
    for (g, spec) in snap.ghosts.iter().zip(ghosts) {
        assert_eq!(g.report, solo(&s, spec, &[]), "{}", g.label);
    }
    flight.sync_ghosts();
    // The views hold every ghost's history.
    for t in flight.view.ghosts().traces() {
        assert!(!t.history.is_empty(), "{}", t.label);
    }
}

#[test]
#[cfg(feature = "gui")] // its second half flies the recorder
fn ghosts_fly_on_after_the_primary_vehicle_loses_control() {
    // Paper scenario 1 (rotor site): FTSMC loses control after the fault at 20 s, ABFTSMC keeps it.
    let s = scenario("paper-scenario-1.toml");
    let spec = GhostSpec::of(ControllerKind::Abftsmc);
    let h = spawn(&s, ControllerKind::Ftsmc, Speed::Max, false).unwrap();
    assert!(h.send(Command::AddGhost(Box::new(spec))));
    wait_until(&h, "both runs ended", |snap| {
        snap.ghosts.len() == 1 && snap.ghosts[0].status != Status::Running && snap.status != Status::Running
    });
    let live = h.latest().unwrap();
    h.quit();
    assert!(matches!(live.status, Status::Lost(_)), "{:?}", live.status);
    assert_eq!(live.ghosts[0].status, Status::Finished);
    assert_eq!(live.ghosts[0].report, solo(&s, spec, &[]));
    assert_eq!(live.report, solo(&s, GhostSpec::of(ControllerKind::Ftsmc), &[]));
    assert!(live.paused && (live.time_s - s.duration_s).abs() < 1e-9, "the clock ran to the end: {}", live.time_s);

    // The recorder's flight of the finished session: the same numbers for both, the last step
    // included (a session that ran to its end has end_step = N).
    let session = quadlab::runtime::session_file(&s, ControllerKind::Ftsmc, Vec::new(), &live);
    assert_eq!(session.end_step, s.steps());
    let mut flight = quadlab::headless::record::Flight::new(
        &s,
        ControllerKind::Ftsmc,
        &session.edits,
        Some(session.end_step),
        &[spec],
    )
    .unwrap();
    flight.advance_to(s.duration_s);
    let snap = flight.run_state(1.0);
    assert_eq!(snap.report, live.report);
    assert_eq!(snap.ghosts[0].report, live.ghosts[0].report);
    assert_eq!(snap.ghosts[0].status, Status::Finished);
}

#[test]
fn a_ghost_added_after_the_run_ended_flies_its_whole_run_and_is_shown() {
    let s = short();
    let spec = GhostSpec::of(ControllerKind::Abtsmc);
    let h = spawn(&s, ControllerKind::Abftsmc, Speed::Max, false).unwrap();
    wait_until(&h, "the end of the run", |snap| snap.status == Status::Finished);
    while h.telemetry.try_recv().is_ok() {}
    assert!(h.send(Command::AddGhost(Box::new(spec))));
    wait_until(&h, "the ghost", |snap| snap.ghosts.len() == 1);
    let live = h.latest().unwrap();
    assert_eq!(live.ghosts[0].status, Status::Finished);
    assert_eq!(live.ghosts[0].report, solo(&s, spec, &[]));
    // Its last sample reaches the views, so they can draw it.
    let start = Instant::now();
    let mut got = 0;
    while got == 0 && start.elapsed() < Duration::from_secs(10) {
        if let Ok(b) = h.telemetry.try_recv() {
            got += b.ghosts.iter().filter(|g| g.id == live.ghosts[0].id).map(|g| g.samples.len()).sum::<usize>();
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    h.quit();
    assert_eq!(got, 1);
}
