//! The shipped scenarios: every `scenarios/*.toml` parses and validates (a new file is covered by
//! being there), the two paper files carry the spec's numbers (§4.1, §9, §12.14), and the built-in
//! default is `scenarios/paper-scenario-1.toml`.

mod common;

use quadlab::sim::channels::Rotor;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::control::gains::ControllerGains;
use quadlab::sim::disturbance::Disturbance;
use quadlab::sim::faults::{Fault, FaultShape, FaultSite};
use quadlab::sim::outer_loop::{CommandFilterGains, OuterLoopGains};
use quadlab::sim::reference::Reference;
use quadlab::sim::scenario::{Mode, PAPER_SCENARIO_1_TOML, Scenario, builtin_default, parse_scenario, validate};
use quadlab::sim::vehicle::{Uncertainty, Vehicle};
use std::path::{Path, PathBuf};

fn scenarios_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios")
}

fn read(name: &str) -> String {
    let path = scenarios_dir().join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn load(name: &str) -> Scenario {
    parse_scenario(name, &read(name)).unwrap_or_else(|e| panic!("{e}"))
}

fn rotor(n: u8) -> Rotor {
    Rotor::new(n).unwrap_or_else(|| panic!("no rotor {n}"))
}

#[test]
fn every_shipped_scenario_parses_and_validates() {
    let names = common::shipped_scenario_names();
    for required in ["paper-scenario-1.toml", "paper-scenario-2.toml", "hover.toml"] {
        assert!(names.iter().any(|n| n == required), "scenarios/{required} is missing");
    }
    for file in &names {
        let s = load(file);
        assert_eq!(validate(&s), Ok(()), "{file}");
        // The file name and the scenario's name agree, and every file says what it shows.
        assert_eq!(format!("{}.toml", s.name), *file, "{file}: name");
        assert!(!s.description.trim().is_empty(), "{file}: description");
        assert!(read(file).starts_with('#'), "{file}: comment header");
    }
}

/// The setup both paper scenarios share (spec §4.1, §12.14, §9 defaults).
fn assert_paper_setup(s: &Scenario) {
    assert_eq!(s.duration_s, 60.0);
    assert_eq!(s.h_s, 1e-4);
    assert_eq!(s.steps(), 600_000);
    assert_eq!(s.mode, Mode::Position);
    assert_eq!(s.site, FaultSite::Rotor);
    assert_eq!(s.controller, ControllerKind::Abftsmc);
    assert_eq!(s.vehicle, Vehicle::PAPER);
    assert_eq!(s.uncertainty, Uncertainty { mass_scale: 1.10, inertia_scale: 1.10, linear_drag_nspm: 0.0 });
    assert_eq!(s.omega_max_radps, None);
    assert_eq!(s.disturbance, Disturbance { enabled: true, amplitude_scale: 1.0, frequency_scale: 1.0 });
    assert_eq!(s.reference, Reference::Table2 { smooth: false });
    assert_eq!(s.gains, ControllerGains::default());
    assert_eq!(s.gains.surface.z.beta, 5.0 / 3.0);
    assert_eq!(s.outer_loop, OuterLoopGains::default());
    assert_eq!(s.command_filter, CommandFilterGains::default());
    assert_eq!(s.fault_time_s(), Some(20.0));
}

#[test]
fn paper_scenario_1_is_the_sinusoidal_loss_on_actuators_2_and_3() {
    let s = load("paper-scenario-1.toml");
    assert_paper_setup(&s);
    let shape = FaultShape::Sinusoid { amplitude: 0.4, omega_radps: 1.0 };
    let fault = |n| Fault { actuator: rotor(n), start_s: 20.0, end_s: None, shape };
    assert_eq!(s.faults, vec![fault(2), fault(3)]);
}

#[test]
fn paper_scenario_2_is_the_half_step_loss_on_actuators_1_and_2() {
    let s = load("paper-scenario-2.toml");
    assert_paper_setup(&s);
    let shape = FaultShape::Step { effectiveness: 0.5 };
    let fault = |n| Fault { actuator: rotor(n), start_s: 20.0, end_s: None, shape };
    assert_eq!(s.faults, vec![fault(1), fault(2)]);
}

#[test]
fn builtin_default_is_the_shipped_paper_scenario_1() {
    assert_eq!(PAPER_SCENARIO_1_TOML, read("paper-scenario-1.toml"));
    let builtin = builtin_default().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(builtin, load("paper-scenario-1.toml"));
}

#[test]
fn the_other_shipped_scenarios_say_what_their_headers_say() {
    let hover = load("hover.toml");
    assert_eq!(hover.reference, Reference::Hover { position_m: [0.0, 0.0, 1.0], yaw_rad: 0.0 });
    assert!(hover.faults.is_empty() && !hover.disturbance.enabled);
    assert_eq!(hover.duration_s, 20.0);

    let eight = load("figure-eight-ramp.toml");
    assert!(matches!(
        eight.reference,
        Reference::FigureEight { half_width_m: 3.0, half_height_m: 1.5, period_s: 20.0, .. }
    ));
    let ramp = FaultShape::Ramp { effectiveness: 0.6, ramp_s: 5.0 };
    assert_eq!(eight.faults, vec![Fault { actuator: rotor(4), start_s: 15.0, end_s: None, shape: ramp }]);
    assert!(eight.disturbance.enabled);
    assert_eq!(eight.duration_s, 40.0);

    let failure = load("rotor-failure.toml");
    let off = FaultShape::Step { effectiveness: 0.0 };
    assert_eq!(failure.faults, vec![Fault { actuator: rotor(1), start_s: 5.0, end_s: None, shape: off }]);
    assert!(matches!(failure.reference, Reference::Hover { .. }));
    assert_eq!(failure.duration_s, 15.0);
    assert!(failure.description.contains("lost_control"));
}

#[test]
fn a_file_with_only_a_name_takes_every_default() {
    let s = parse_scenario("minimal.toml", "name = \"minimal\"\n").unwrap_or_else(|e| panic!("{e}"));
    let paper = builtin_default().unwrap_or_else(|e| panic!("{e}"));
    // The paper scenario is the defaults plus its faults and texts.
    assert_eq!(
        Scenario {
            name: paper.name.clone(),
            description: paper.description.clone(),
            faults: paper.faults.clone(),
            ..s
        },
        paper
    );
    let canonical = parse_scenario("c.toml", "name = \"c\"\n[vehicle]\npreset = \"canonical\"\nmass_kg = 1.2\n");
    let v = canonical.unwrap_or_else(|e| panic!("{e}")).vehicle;
    assert_eq!(v, Vehicle { mass_kg: 1.2, ..Vehicle::CANONICAL });
}
