//! The fleet's lockstep, its edits and its joining ghosts.

use super::*;
use crate::sim::channels::{Channel, Rotor};
use crate::sim::faults::{Fault, FaultShape};

/// The built-in scenario, cut short (a debug-build unit test flies it several times).
fn short() -> Scenario {
    let mut s = crate::sim::scenario::builtin_default().unwrap_or_else(|e| panic!("{e}"));
    s.duration_s = 0.2;
    s.faults.clear();
    s
}

fn fault(effectiveness: f64) -> Edit {
    let actuator = Rotor::new(2).unwrap_or_else(|| panic!("rotor 2"));
    Edit::InjectFault(Fault { actuator, start_s: 0.0, end_s: None, shape: FaultShape::Step { effectiveness } })
}

fn own_gains(s: &Scenario) -> GhostSpec {
    let mut g = s.gains;
    g.barrier.get_mut(Channel::Phi).epsilon *= 2.0;
    GhostSpec { controller: ControllerKind::Asmc, gains: Some(g) }
}

fn logged(s: &Scenario, step: u64, edit: Edit) -> LoggedEdit {
    LoggedEdit { step, t_s: step as f64 * s.h_s, edit }
}

#[test]
fn a_fleet_with_two_ghosts_steps_in_lockstep() {
    let s = short();
    let specs = [GhostSpec::of(ControllerKind::Pid), own_gains(&s)];
    let mut fleet = Fleet::new(&s, ControllerKind::Abftsmc, &specs).unwrap_or_else(|e| panic!("{e}"));
    let mut seen = Vec::new();
    for k in 0..3u64 {
        assert_eq!(fleet.clock_k(), k);
        assert!(fleet.step(|seat, sample| seen.push((seat, sample.t_s))));
    }
    let order: Vec<Seat> = seen.iter().take(3).map(|(seat, _)| *seat).collect();
    assert_eq!(order, [Seat::Primary, Seat::Ghost { index: 0, id: 0 }, Seat::Ghost { index: 1, id: 1 }]);
    assert!(seen.chunks(3).enumerate().all(|(k, c)| c.iter().all(|(_, t)| *t == k as f64 * s.h_s)));
    assert_eq!(fleet.clock_s(), 3.0 * s.h_s);
    while fleet.step(|_, _| {}) {}
    assert!(!fleet.any_running());
    assert_eq!(fleet.clock_k(), s.steps());
    // Each vehicle flew exactly its solo run.
    let solo = |k: ControllerKind, sc: &Scenario| Sim::new(sc, k).unwrap_or_else(|e| panic!("{e}")).run(|_| {});
    let reports = fleet.reports();
    assert_eq!(reports[0], solo(ControllerKind::Abftsmc, &s));
    assert_eq!(reports[1], solo(ControllerKind::Pid, &s));
    assert_eq!(reports[2], solo(ControllerKind::Asmc, &specs[1].scenario(&s)));
}

#[test]
fn a_shared_edit_reaches_every_vehicle_and_a_gain_edit_the_primary_only() {
    let s = short();
    let mut fleet = Fleet::new(&s, ControllerKind::Abftsmc, &[GhostSpec::of(ControllerKind::Pid)])
        .unwrap_or_else(|e| panic!("{e}"));
    fleet.step(|_, _| {});
    let edit = fault(0.6);
    assert_eq!(fleet.check(&edit), Ok(()));
    fleet.apply(&edit);
    assert_eq!(fleet.primary().faults().len(), 1);
    assert_eq!(fleet.ghosts()[0].sim().faults().len(), 1);
    let mut gains = s.gains;
    gains.barrier.get_mut(Channel::Phi).epsilon = 0.08;
    fleet.apply(&Edit::Gains(gains.into()));
    assert_eq!(fleet.primary().gains().barrier.get(Channel::Phi).epsilon, 0.08);
    assert_eq!(fleet.ghosts()[0].sim().gains(), &s.gains, "a ghost keeps its own gains");
}

#[test]
fn a_ghost_joining_at_step_k_equals_one_that_flew_from_the_start() {
    let s = short();
    let log = vec![logged(&s, 0, fault(0.8)), logged(&s, 40, fault(0.5)), logged(&s, 90, Edit::ClearFaults)];
    let spec = own_gains(&s);
    // From the start, the log replayed.
    let mut from_start = Fleet::new(&s, ControllerKind::Abftsmc, &[spec]).unwrap_or_else(|e| panic!("{e}"));
    from_start.replay(&log, None);
    // Joining at step 60: the edits so far are those logged at steps up to 60.
    let mut joined = Fleet::new(&s, ControllerKind::Abftsmc, &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut cursor = EditCursor::new(&log[..]);
    while joined.clock_k() < 60 {
        joined.apply_due(&mut cursor);
        joined.step(|_, _| {});
    }
    joined.apply_due(&mut cursor);
    let so_far = &log[..cursor.handed_out()];
    assert_eq!(joined.add_ghost(spec, so_far), Ok(0));
    assert_eq!(joined.ghosts()[0].sim().step_index(), 60);
    loop {
        joined.apply_due(&mut cursor);
        if !joined.step(|_, _| {}) {
            break;
        }
    }
    assert_eq!(joined.reports(), from_start.reports(), "bit for bit");
    assert_eq!(joined.ghosts()[0].sim().state(), from_start.ghosts()[0].sim().state());
}

#[test]
fn ghosts_come_and_go_keeping_numbers_and_colours_and_the_scene_is_bounded() {
    let s = short();
    let mut fleet = Fleet::new(&s, ControllerKind::Abftsmc, &[]).unwrap_or_else(|e| panic!("{e}"));
    for _ in 1..MAX_VEHICLES {
        assert!(fleet.add_ghost(GhostSpec::of(ControllerKind::Pid), &[]).is_ok());
    }
    assert_eq!(fleet.add_ghost(GhostSpec::of(ControllerKind::Pid), &[]), Err(JoinError::Full));
    assert_eq!(fleet.remove_ghost(1), Some(1));
    assert_eq!(fleet.remove_ghost(1), None);
    assert_eq!(fleet.add_ghost(GhostSpec::of(ControllerKind::Asmc), &[]), Ok(4));
    let g = &fleet.ghosts()[4];
    assert_eq!((g.id, g.colour), (5, 2), "a new number, the colour set free");
    fleet.step(|_, _| {});
    fleet.restart();
    assert_eq!(fleet.clock_k(), 0);
    let ids: Vec<(u32, usize)> = fleet.ghosts().iter().map(|g| (g.id, g.colour)).collect();
    assert_eq!(ids, [(0, 1), (2, 3), (3, 4), (4, 5), (5, 2)]);
}
