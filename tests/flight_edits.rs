//! Live changes of the flight itself (issue 4: uncertainty, reference, mode and site): an edit
//! before the first step flies exactly the scenario that sets it in the file, and a switch into
//! position mode mid-flight does not jump the attitude command.
#![allow(clippy::unwrap_used)]

mod common;

use common::scenario;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::faults::FaultSite;
use quadlab::sim::reference::Reference;
use quadlab::sim::scenario::{Mode, Scenario};
use quadlab::sim::simulator::{Edit, Sim};
use quadlab::sim::vehicle::Uncertainty;

/// A 6 s run of paper scenario 1 with the fault moved to 2 s, so that every edit meets it.
fn base() -> Scenario {
    let mut s = scenario("paper-scenario-1.toml");
    s.duration_s = 6.0;
    for f in &mut s.faults {
        f.start_s = 2.0;
    }
    s
}

/// The run of `edited` from the file equals the run of `base` with `edit` applied at t = 0.
fn same_as_file(edit: Edit, edited: &Scenario) {
    for kind in [ControllerKind::Abftsmc, ControllerKind::Pid] {
        let mut live = Sim::new(&base(), kind).unwrap();
        live.apply(&edit);
        let mut from_file = Sim::new(edited, kind).unwrap();
        let (mut a, mut b) = (Vec::new(), Vec::new());
        let ra = live.run(|s| a.push(*s));
        let rb = from_file.run(|s| b.push(*s));
        assert_eq!(a.len(), b.len(), "{kind} {edit:?}");
        assert!(a == b, "{kind} {edit:?}: the samples differ");
        assert_eq!(ra, rb, "{kind} {edit:?}");
    }
}

#[test]
fn an_uncertainty_edit_at_the_start_flies_the_file_that_sets_it() {
    let u = Uncertainty { mass_scale: 1.4, inertia_scale: 0.8, linear_drag_nspm: 0.3 };
    let mut s = base();
    s.uncertainty = u;
    same_as_file(Edit::Uncertainty(u), &s);
}

#[test]
fn a_reference_edit_at_the_start_flies_the_file_that_sets_it() {
    let r = Reference::Circle { center_m: [0.0, 0.0, 3.0], radius_m: 2.0, period_s: 20.0, yaw_rad: 0.0 };
    let mut s = base();
    s.reference = r.clone();
    same_as_file(Edit::Reference(r), &s);
}

#[test]
fn a_site_edit_at_the_start_flies_the_file_that_sets_it() {
    let mut s = base();
    s.site = FaultSite::Channel;
    same_as_file(Edit::Site(FaultSite::Channel), &s);
}

#[test]
fn a_mode_edit_at_the_start_flies_the_file_that_sets_it() {
    let mut s = base();
    s.mode = Mode::Attitude;
    same_as_file(Edit::Mode(Mode::Attitude), &s);
    // And back: attitude → position at t = 0 starts the outer loop and filters as a file does.
    let mut live = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
    live.apply(&Edit::Mode(Mode::Position));
    let mut from_file = Sim::new(&base(), ControllerKind::Abftsmc).unwrap();
    assert_eq!(live.run(|_| {}), from_file.run(|_| {}));
}

#[test]
fn a_heavier_plant_needs_more_thrust_from_the_next_step() {
    let mut sim = Sim::new(&base(), ControllerKind::Abftsmc).unwrap();
    let mut last = None;
    for _ in 0..15_000 {
        last = sim.step();
    }
    let before = last.unwrap().u_cmd.z;
    sim.apply(&Edit::Uncertainty(Uncertainty { mass_scale: 1.6, ..Uncertainty::default() }));
    assert_eq!(sim.uncertainty().mass_scale, 1.6);
    let mut after = 0.0;
    for _ in 0..20_000 {
        after = sim.step().unwrap().u_cmd.z;
    }
    // Hovering needs u_z ≈ m_true g: 1.6 against 1.1 times the nominal mass.
    assert!(after > 1.3 * before, "u_z {before} -> {after}");
    assert!(sim.run(|_| {}).lost_control.is_none());
}

#[test]
fn into_position_mode_mid_flight_the_attitude_command_starts_at_the_attitude_flown() {
    let mut s = base();
    s.mode = Mode::Attitude;
    let mut sim = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
    let mut last = None;
    for _ in 0..30_000 {
        last = sim.step();
    }
    let last = last.unwrap();
    // Table 2 asks for φ_d = |cos 0.2 t| ≈ 0.82 rad at 3 s: far from level.
    assert!(last.state.euler_rad.x > 0.5, "φ = {}", last.state.euler_rad.x);
    sim.apply(&Edit::Mode(Mode::Position));
    assert_eq!(sim.mode(), Mode::Position);
    let next = sim.step().unwrap();
    // The filter starts at the flown attitude and rate: the first command is one step from them.
    let h = 1e-4;
    let want = last.state.euler_rad.x + h * last.state.euler_rate_radps.x;
    assert!((next.reference.phi.value - want).abs() < 1e-3, "φ_d {} vs φ {want}", next.reference.phi.value);
    assert!((next.reference.theta.value - next.state.euler_rad.y).abs() < 1e-3);
}

#[test]
fn into_position_mode_after_a_second_of_attitude_flight_it_flies_back_to_the_path() {
    // Three seconds at Table 2's φ_d ≈ 0.8 rad carry the vehicle some 45 m away at 30 m/s:
    // more than the outer loop's 100 m budget can stop (the run is then lost, correctly). After
    // one second it comes back.
    let mut s = base();
    s.mode = Mode::Attitude;
    let mut sim = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
    for _ in 0..10_000 {
        sim.step();
    }
    sim.apply(&Edit::Mode(Mode::Position));
    let mut last = None;
    sim.run(|x| last = Some(*x));
    let report = sim.report();
    assert!(report.lost_control.is_none(), "{:?}", report.lost_control);
    let x = last.unwrap();
    let err = (x.state.position_m.x - x.reference.x.value).hypot(x.state.position_m.y - x.reference.y.value);
    // 1.0 m at the end of the 6 s run (and falling): well inside 2 m.
    assert!(err < 2.0, "still {err} m off the path at the end");
}
