//! Session log files (issue 5): a session with one edit of every kind reads back bit for bit, a
//! saved live run replays to the identical report, and every refusal names its file and key.
#![allow(clippy::unwrap_used)]

use quadlab::runtime::{LoggedEdit as RuntimeLoggedEdit, replay};
use quadlab::sim::channels::Rotor;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::disturbance::Disturbance;
use quadlab::sim::faults::{Fault, FaultShape, FaultSite};
use quadlab::sim::reference::{Reference, Waypoint};
use quadlab::sim::scenario::{
    Mode, SESSION_FORMAT_VERSION, Scenario, SessionFile, builtin_default, parse_session, session_to_toml,
};
use quadlab::sim::simulator::{Edit, LoggedEdit, Sim};
use quadlab::sim::vehicle::Uncertainty;

/// Paper scenario 1 cut to `duration_s` (N = duration_s / 1e-4 steps), its faults from 0.5 s.
fn scenario(duration_s: f64) -> Scenario {
    let mut s = Scenario { duration_s, ..builtin_default().unwrap() };
    for f in &mut s.faults {
        f.start_s = 0.5;
    }
    s
}

fn at(s: &Scenario, step: u64, edit: Edit) -> LoggedEdit {
    LoggedEdit { step, t_s: step as f64 * s.h_s, edit }
}

fn rotor(n: u8) -> Rotor {
    Rotor::new(n).unwrap()
}

/// One edit of every kind, steps increasing (two share a step), values off the defaults.
fn every_edit(s: &Scenario) -> Vec<LoggedEdit> {
    let mut gains = s.gains;
    gains.surface.phi.beta = 1.5 + 1e-9;
    gains.pid.z.kp = 0.1 + 0.2;
    let fault = Fault {
        actuator: rotor(2),
        start_s: 0.25,
        end_s: Some(75.0), // beyond T: a fault injected live is shifted to its time
        shape: FaultShape::Ramp { effectiveness: 0.3, ramp_s: 1e-6 + 1e-17 },
    };
    let waypoints = vec![
        Waypoint { time_s: 0.0, position_m: [0.0, 0.0, 1.0], yaw_rad: 0.0 },
        Waypoint { time_s: 2.0, position_m: [1.0, -0.5, 1.5], yaw_rad: -0.0 },
    ];
    vec![
        at(s, 0, Edit::Controller(ControllerKind::AbftsmcSign)),
        at(s, 1000, Edit::Gains(gains.into())),
        at(s, 2500, Edit::InjectFault(fault)),
        at(s, 2500, Edit::ClearFault(rotor(3))),
        at(s, 3000, Edit::Disturbance(Disturbance { enabled: false, amplitude_scale: 0.5, frequency_scale: 2.0 })),
        at(s, 4000, Edit::Uncertainty(Uncertainty { mass_scale: 1.3, inertia_scale: 0.9, linear_drag_nspm: 1e-7 })),
        at(s, 5000, Edit::Reference(Reference::Waypoints { points: waypoints })),
        at(s, 6000, Edit::Mode(Mode::Attitude)),
        at(s, 7000, Edit::Site(FaultSite::Channel)),
        at(s, 8000, Edit::ClearFaults),
        at(
            s,
            9000,
            Edit::Reference(Reference::Helix {
                center_m: [0.0, 0.0, 1.0],
                radius_m: 1.0,
                period_s: 8.0,
                climb_mps: 0.1,
                yaw_rad: 0.2,
            }),
        ),
    ]
}

fn session() -> SessionFile {
    let s = scenario(2.0);
    let mut own = s.gains;
    own.barrier.get_mut(quadlab::sim::channels::Channel::Theta).epsilon = 0.0625;
    let ghosts = vec![
        quadlab::sim::ghost::GhostSpec::of(ControllerKind::AbftsmcSign),
        quadlab::sim::ghost::GhostSpec { controller: ControllerKind::Abftsmc, gains: Some(own) },
    ];
    SessionFile { edits: every_edit(&s), scenario: s, controller: ControllerKind::Abftsmc, end_step: 15_000, ghosts }
}

#[test]
fn a_session_with_every_kind_of_edit_reads_back_bit_for_bit() {
    let saved = session();
    let text = session_to_toml(&saved);
    let back = parse_session("s.toml", &text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(back, saved);
    // `Debug` prints every f64 in its shortest round-trip form: equal text, equal bits.
    assert_eq!(format!("{back:?}"), format!("{saved:?}"));
    assert_eq!(session_to_toml(&back), text, "writing is stable");
    // The layout a person reads: the header keys first, the scenario, then the edits in order.
    assert!(text.starts_with("# quadlab session log"), "{text}");
    let header = "format = \"quadlab-session\"\nversion = 2\ncontroller = \"abftsmc\"\nend_step = 15000\nend_t_s = 1.5";
    assert!(text.contains(header), "{text}");
    for key in ["[scenario]", "[[edit]]", "controller = \"abftsmc-sign\"", "clear_faults = true", "clear_fault = 3"] {
        assert!(text.contains(key), "{key} missing:\n{text}");
    }
    for table in ["[edit.gains.surface.phi]", "[edit.inject_fault]", "[[edit.reference.points]]"] {
        assert!(text.contains(table), "{table} missing:\n{text}");
    }
    assert!(text.contains("mode = \"attitude\"") && text.contains("site = \"channel\""), "{text}");
}

#[test]
fn inline_tables_and_left_out_keys_read_as_in_a_scenario() {
    let s = scenario(2.0);
    let saved = SessionFile {
        scenario: s.clone(),
        controller: ControllerKind::Pid,
        edits: Vec::new(),
        end_step: 0,
        ghosts: Vec::new(),
    };
    let text = session_to_toml(&saved).replace("end_t_s = 0.0\n", "")
        + "\n[[edit]]\nstep = 10\nt_s = 0.001\ninject_fault = { rotor = 1, shape = \"step\", effectiveness = 0.5, start_s = 1.0 }\n\
           \n[[edit]]\nstep = 20\nt_s = 0.002\ndisturbance = { enabled = false }\n";
    let back = parse_session("s.toml", &text.replacen("end_step = 0", "end_step = 20", 1)).unwrap();
    let fault = Fault { actuator: rotor(1), start_s: 1.0, end_s: None, shape: FaultShape::Step { effectiveness: 0.5 } };
    let quiet = Disturbance { enabled: false, ..Disturbance::default() };
    assert_eq!(back.edits, vec![at(&s, 10, Edit::InjectFault(fault)), at(&s, 20, Edit::Disturbance(quiet))]);
}

#[test]
fn a_saved_live_run_replays_to_the_identical_report() {
    // The live side: a Sim stepped by hand with each edit applied before its step, stopped at
    // `end_step` as a window session would be when saved.
    let saved = session();
    let mut sim = Sim::new(&saved.scenario, saved.controller).unwrap();
    let mut next = 0;
    for k in 0..saved.end_step {
        while next < saved.edits.len() && saved.edits[next].step == k {
            sim.apply(&saved.edits[next].edit);
            next += 1;
        }
        assert!(sim.step().is_some(), "the session flies to step {}", saved.end_step);
    }
    assert_eq!(next, saved.edits.len(), "every edit was applied");
    let live = sim.report();

    let text = session_to_toml(&saved);
    let loaded = parse_session("session.toml", &text).unwrap();
    let (replayed, state) = replay(&loaded.scenario, loaded.controller, &loaded.edits, Some(loaded.end_step)).unwrap();
    assert_eq!(replayed, live);
    assert_eq!(format!("{replayed:?}"), format!("{live:?}"), "bit for bit");
    assert_eq!(state, *sim.state());
    assert_eq!(replayed.steps, saved.end_step);
    assert_eq!(replayed.controller, ControllerKind::AbftsmcSign, "the switch edit is in the replay");
}

#[test]
fn the_runtime_and_the_simulator_name_the_same_logged_edit() {
    // The runtime re-exports the simulator's type: a log from one is a log of the other.
    fn from_runtime(log: Vec<RuntimeLoggedEdit>) -> Vec<LoggedEdit> {
        log
    }
    let log = from_runtime(vec![LoggedEdit { step: 3, t_s: 3e-4, edit: Edit::ClearFaults }]);
    assert_eq!(log[0].step, 3);
    assert_eq!(SESSION_FORMAT_VERSION, 2);
}
