//! The scenario writer (issue 5): `parse_scenario(name, &scenario_to_toml(&s)) == Ok(s)` bit for
//! bit, for every shipped file, the built-in default and scenarios changed in code (every
//! reference kind, every fault shape, both sites and modes, a rotor speed limit, odd floats).
//! A session log embeds its scenario this way, so a replay starts from exactly the same numbers.

mod common;

use quadlab::sim::channels::Rotor;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::control::gains::BreachPolicy;
use quadlab::sim::faults::{Fault, FaultShape, FaultSite};
use quadlab::sim::outer_loop::OuterLaw;
use quadlab::sim::reference::{Reference, Waypoint};
use quadlab::sim::scenario::{Mode, Scenario, builtin_default, parse_scenario, scenario_to_toml};
use quadlab::sim::vehicle::Vehicle;
use std::path::{Path, PathBuf};

fn scenarios_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios")
}

fn rotor(n: u8) -> Rotor {
    Rotor::new(n).unwrap_or_else(|| panic!("no rotor {n}"))
}

fn base() -> Scenario {
    builtin_default().unwrap_or_else(|e| panic!("{e}"))
}

/// Writes `s`, reads it back and checks that nothing changed: `PartialEq` for the values and the
/// `Debug` text for the bits (it prints each `f64` in its shortest round-trip form, so `-0.0`
/// and `0.0` or two neighbouring floats differ there). Writing the result again gives the same
/// text. Returns the text.
fn assert_round_trip(what: &str, s: &Scenario) -> String {
    let text = scenario_to_toml(s);
    let back = parse_scenario(&format!("{what}.toml"), &text).unwrap_or_else(|e| panic!("{what}: {e}\n{text}"));
    assert_eq!(&back, s, "{what}");
    assert_eq!(format!("{back:?}"), format!("{s:?}"), "{what}: bits");
    assert_eq!(scenario_to_toml(&back), text, "{what}: writing is stable");
    text
}

#[test]
fn every_shipped_scenario_round_trips() {
    let names = common::shipped_scenario_names();
    assert!(names.len() >= 3, "found the shipped scenarios: {names:?}");
    for name in &names {
        let path = scenarios_dir().join(name);
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let s = parse_scenario(name, &text).unwrap_or_else(|e| panic!("{e}"));
        assert_round_trip(name, &s);
    }
}

#[test]
fn the_builtin_default_round_trips_and_is_written_in_full() {
    let text = assert_round_trip("builtin", &base());
    // Every value explicit: the vehicle's parameters, not a preset; each channel, not `all`.
    assert!(!text.contains("preset"), "{text}");
    assert!(!text.contains(".all]"), "{text}");
    for key in ["[vehicle]", "drag_coeff", "[controllers.pid.psi]", "policy", "law", "[command_filter]", "kind"] {
        assert!(text.contains(key), "{key} missing:\n{text}");
    }
    assert!(text.contains("omega_radps = 1.0"), "fault frequencies are written though they are defaults");
    assert!(text.starts_with('#'), "a comment says what wrote the file");
}

#[test]
fn every_reference_kind_round_trips() {
    let references = [
        Reference::Table2 { smooth: true },
        Reference::Table2 { smooth: false },
        Reference::Hover { position_m: [0.5, -1.25, 2.0], yaw_rad: -0.0 },
        Reference::Step { from_m: [0.0, 0.0, 1.0], to_m: [1.0, 2.0, 3.0], at_s: 0.1 + 0.2, yaw_rad: 0.3 },
        Reference::Circle { center_m: [0.0, 0.0, 2.0], radius_m: 1e-3 + 1e-15, period_s: 12.5, yaw_rad: 0.0 },
        Reference::FigureEight {
            center_m: [1.0, 1.0, 1.5],
            half_width_m: 2.0,
            half_height_m: 1.0 / 3.0,
            period_s: 20.0,
            yaw_rad: std::f64::consts::FRAC_PI_4,
        },
        Reference::Helix { center_m: [0.0, 0.0, 1.0], radius_m: 1.5, period_s: 10.0, climb_mps: -0.05, yaw_rad: 1.0 },
        Reference::Waypoints {
            points: vec![
                Waypoint { time_s: 0.0, position_m: [0.0, 0.0, 1.0], yaw_rad: 0.0 },
                Waypoint { time_s: 5.0, position_m: [1.0, 0.1 + 0.2, 1.0], yaw_rad: 0.5 },
                Waypoint { time_s: 12.5, position_m: [-1.0, 2.0, 3.0], yaw_rad: -1e-7 },
            ],
        },
    ];
    for (i, r) in references.into_iter().enumerate() {
        let s = Scenario { reference: r, ..base() };
        assert_round_trip(&format!("reference-{i}"), &s);
    }
}

#[test]
fn every_fault_shape_round_trips_with_and_without_an_end() {
    let faults = vec![
        Fault { actuator: rotor(1), start_s: 0.0, end_s: None, shape: FaultShape::Step { effectiveness: 0.5 } },
        Fault {
            actuator: rotor(2),
            start_s: 0.1 + 0.2,
            end_s: Some(7.5),
            shape: FaultShape::Sinusoid { amplitude: 0.4, omega_radps: 1e-6 + 1e-17 },
        },
        Fault {
            actuator: rotor(3),
            start_s: 10.0,
            end_s: Some(59.999999999999),
            shape: FaultShape::RaisedCosine { amplitude: 1.0, omega_radps: 2.0 },
        },
        Fault {
            actuator: rotor(4),
            start_s: 30.0,
            end_s: None,
            shape: FaultShape::Ramp { effectiveness: 0.0, ramp_s: 2.5 },
        },
    ];
    assert_round_trip("faults", &Scenario { faults, ..base() });
    assert_round_trip("no-faults", &Scenario { faults: Vec::new(), ..base() });
}

#[test]
fn sites_modes_limits_and_every_setting_round_trip() {
    let mut s = base();
    s.name = "odd \"name\" with ünïcode".into();
    s.description = "two\nlines, a tab\tand a backslash \\".into();
    s.site = FaultSite::Channel;
    s.mode = Mode::Attitude;
    s.controller = ControllerKind::AbftsmcSign;
    s.omega_max_radps = Some(1000.0 / 3.0);
    s.vehicle = Vehicle { mass_kg: 0.1 + 0.2, ..Vehicle::CANONICAL };
    s.uncertainty.linear_drag_nspm = 1e-7;
    s.uncertainty.mass_scale = 1.0 + f64::EPSILON;
    s.disturbance.enabled = false;
    s.disturbance.frequency_scale = 0.0;
    s.gains.breach_policy = BreachPolicy::Rearm;
    s.gains.surface.phi.beta = 1.0 + 1e-12;
    s.gains.surface.psi.b1 = 1_234.567_891_234_568;
    s.gains.pid.theta.ki = 0.0;
    s.gains.barrier.z.dead_zone = 1e-300;
    s.outer_loop.law = OuterLaw::SameMethod;
    s.outer_loop.ki = 5e-324; // the smallest subnormal
    s.command_filter.damping = std::f64::consts::FRAC_1_SQRT_2;
    s.h_s = 2e-4;
    s.duration_s = 30.0;
    assert_round_trip("settings", &s);
    s.gains.breach_policy = BreachPolicy::Cap;
    s.omega_max_radps = None;
    s.description.clear();
    assert_round_trip("settings-2", &s);
}
