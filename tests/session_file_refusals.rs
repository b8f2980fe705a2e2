//! What `parse_session` refuses (issue 5, DESIGN §4.6): each refusal names the file, the dotted
//! key as the file spells it (`edit[1].gains.surface.phi.beta`, `scenario.h_s`) and the rule, and
//! where the key is written, the line and column.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use quadlab::sim::channels::Rotor;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::faults::{Fault, FaultShape};
use quadlab::sim::reference::Reference;
use quadlab::sim::scenario::{
    MAX_SESSION_FILE_BYTES, Scenario, ScenarioError, SessionFile, builtin_default, parse_session, scenario_to_toml,
    session_to_toml,
};
use quadlab::sim::simulator::{Edit, LoggedEdit};

/// Paper scenario 1 over 2 s (N = 20,000 steps), its faults from 0.5 s.
fn scenario() -> Scenario {
    let mut s = Scenario { duration_s: 2.0, ..builtin_default().unwrap() };
    for f in &mut s.faults {
        f.start_s = 0.5;
    }
    s
}

fn at(step: u64, edit: Edit) -> LoggedEdit {
    LoggedEdit { step, t_s: step as f64 * 1e-4, edit }
}

fn step_fault() -> Fault {
    Fault {
        actuator: Rotor::new(1).unwrap(),
        start_s: 0.04,
        end_s: None,
        shape: FaultShape::Step { effectiveness: 0.5 },
    }
}

/// Five edits: `edit[0]` controller, `[1]` gains, `[2]` clear_faults, `[3]` inject_fault,
/// `[4]` reference (a circle).
fn valid() -> SessionFile {
    let s = scenario();
    let circle = Reference::Circle { center_m: [0.0, 0.0, 1.0], radius_m: 1.0, period_s: 10.0, yaw_rad: 0.0 };
    let edits = vec![
        at(100, Edit::Controller(ControllerKind::AbftsmcSign)),
        at(200, Edit::Gains(s.gains.into())),
        at(300, Edit::ClearFaults),
        at(400, Edit::InjectFault(step_fault())),
        at(500, Edit::Reference(circle)),
    ];
    SessionFile { scenario: s, controller: ControllerKind::Abftsmc, edits, end_step: 1000, ghosts: Vec::new() }
}

fn text() -> String {
    let t = session_to_toml(&valid());
    assert!(parse_session("bad.toml", &t).is_ok(), "the base session is valid");
    t
}

/// `text` with the first `from` replaced by `to` (which must be there).
fn with(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "`{from}` is not in the written session:\n{text}");
    text.replacen(from, to, 1)
}

/// The refusal of `text`, checked to name `field` and a rule containing `rule`.
fn refused(text: &str, field: &str, rule: &str) -> ScenarioError {
    let e = parse_session("bad.toml", text).expect_err("refused");
    assert_eq!(e.source, "bad.toml");
    assert_eq!(e.field, field, "{e}");
    assert!(e.rule.contains(rule), "`{rule}` not in: {e}");
    assert!(e.to_string().starts_with("bad.toml:"), "{e}");
    e
}

/// The refusal of a session built in code (the writer writes it as it is).
fn refused_session(s: &SessionFile, field: &str, rule: &str) -> ScenarioError {
    refused(&session_to_toml(s), field, rule)
}

/// The refusal's line in `text` contains `needle` (the key is where the message says).
fn assert_points_at(e: &ScenarioError, text: &str, needle: &str) {
    let line = e.line.unwrap_or_else(|| panic!("no line: {e}"));
    assert!(e.column.is_some(), "{e}");
    let written = text.lines().nth(line - 1).unwrap_or("");
    assert!(written.contains(needle), "line {line} is `{written}`, not `{needle}`: {e}");
}

#[test]
fn another_format_or_version_is_refused_as_such() {
    let t = text();
    let bad = with(&t, "format = \"quadlab-session\"", "format = \"quadlab-scenario\"");
    let e = refused(&bad, "format", "must be \"quadlab-session\"");
    assert_points_at(&e, &bad, "format =");
    // A future version is refused for its number, before any key this build does not know.
    let bad = with(&t, "version = 2", "version = 3\nwarp_factor = 9");
    let e = refused(&bad, "version", "reads session logs of versions 1 to 2 (got 3)");
    assert_points_at(&e, &bad, "version = 3");
    let scenario_file = scenario_to_toml(&scenario());
    refused(&scenario_file, "format", "is required");
    refused(&with(&t, "version = 2\n", ""), "version", "is required");
    // Version 1 (no ghosts) still reads; a ghost needs version 2.
    let v1 = with(&t, "version = 2", "version = 1");
    parse_session("s.toml", &v1).unwrap_or_else(|e| panic!("{e}"));
    let e = refused(&format!("{v1}\n[[ghost]]\ncontroller = \"asmc\"\n"), "ghost", "needs version = 2");
    assert!(e.line.is_some(), "{e}");
    // A ghost's controller and gains obey the scenario's rules, named under ghost[i].
    refused(&format!("{t}\n[[ghost]]\ncontroller = \"lqr\"\n"), "ghost[0].controller", "lqr");
    refused(
        &format!(
            "{t}\n[[ghost]]\ncontroller = \"asmc\"\n[[ghost]]\ncontroller = \"pid\"\n[ghost.gains.surface.phi]\nbeta = 3.0\n"
        ),
        "ghost[1].gains.surface.phi.beta",
        "1 < beta < 2",
    );
    let six: String = (0..6).map(|_| "\n[[ghost]]\ncontroller = \"asmc\"\n").collect();
    refused(&format!("{t}{six}"), "ghost", "at most 5");
}

#[test]
fn unknown_keys_are_refused_where_they_are() {
    let t = text();
    let bad = with(&t, "end_step = 1000", "end_step = 1000\nspeed = 2.0");
    assert_points_at(&refused(&bad, "speed", "unknown field"), &bad, "speed");
    let bad = with(&t, "clear_faults = true", "clear_faults = true\nbogus = 1");
    assert_points_at(&refused(&bad, "edit[2].bogus", "unknown field"), &bad, "bogus");
    let bad = with(&t, "[scenario.vehicle]\n", "[scenario.vehicle]\nwings = 2\n");
    assert_points_at(&refused(&bad, "scenario.vehicle.wings", "unknown field"), &bad, "wings");
    let bad = with(&t, "[edit.inject_fault]\n", "[edit.inject_fault]\ncolour = \"red\"\n");
    refused(&bad, "edit[3].inject_fault.colour", "unknown field");
}

#[test]
fn an_edit_holds_exactly_one_edit_key() {
    let t = text();
    let bad = with(&t, "clear_faults = true\n", "");
    let e = refused(&bad, "edit[2]", "holds no edit; an [[edit]] holds exactly one of controller, gains");
    assert!(e.line.is_some(), "{e}");
    let bad = with(&t, "clear_faults = true", "clear_faults = true\nmode = \"attitude\"");
    refused(&bad, "edit[2]", "holds 2 edits (`clear_faults`, `mode`)");
    let bad = with(&t, "step = 300\n", "");
    refused(&bad, "edit[2].step", "is required");
    let bad = with(&t, "step = 300\n", "step = -300\n");
    refused(&bad, "edit[2].step", "expected u64");
}

#[test]
fn steps_never_decrease_and_stay_within_the_run() {
    let mut s = valid();
    s.edits[3].step = 250;
    refused_session(&s, "edit[3].step", "must not be less than the previous edit's step = 300 (got 250)");
    let mut s = valid();
    s.edits[4].step = 20_001;
    s.end_step = 20_001;
    refused_session(&s, "edit[4].step", "N = round(duration_s / h_s) = 20000 (got 20001)");
    let mut s = valid();
    s.end_step = 20_001;
    refused_session(&s, "end_step", "N = round(duration_s / h_s) = 20000 (got 20001)");
    let mut s = valid();
    s.end_step = 499;
    refused_session(&s, "end_step", "must not be less than the last edit's step = 500 (got 499)");
    let mut s = valid();
    s.edits[1].t_s = f64::NAN;
    refused_session(&s, "edit[1].t_s", "finite");
    // The extremes are fine: an edit at step 0 and one at N, with end_step = N.
    let mut s = valid();
    s.edits[0].step = 0;
    s.edits[4].step = 20_000;
    s.end_step = 20_000;
    assert_eq!(parse_session("ok.toml", &session_to_toml(&s)), Ok(s));
}

#[test]
fn the_scenario_obeys_the_scenario_rules_under_its_own_key() {
    let mut s = valid();
    s.scenario.h_s = 0.0;
    refused_session(&s, "scenario.h_s", "must satisfy 1e-6 <= h_s <= 0.1 (got 0)");
    let mut s = valid();
    s.scenario.gains.surface.phi.beta = 3.0;
    let e = refused_session(&s, "scenario.controllers.surface.phi.beta", "1 < beta < 2 (got 3)");
    assert_points_at(&e, &session_to_toml(&s), "beta = 3.0");
    let bad = with(&text(), "name = \"paper-scenario-1\"\n", "");
    refused(&bad, "scenario.name", "is required");
    let bad = with(&text(), "controller = \"abftsmc\"\n", "controller = \"lqr\"\n");
    refused(&bad, "controller", "unknown controller `lqr`");
}

#[test]
fn edit_values_obey_the_scenario_rules_under_their_edit_key() {
    let t = text();
    let mut s = valid();
    let Edit::Gains(edit) = &s.edits[1].edit else { panic!("edit[1] is the gains edit") };
    let mut g = edit.gains();
    g.surface.phi.beta = 3.0;
    s.edits[1].edit = Edit::Gains(g.into());
    let e = refused_session(&s, "edit[1].gains.surface.phi.beta", "must satisfy 1 < beta < 2 (got 3)");
    assert_points_at(&e, &session_to_toml(&s), "beta = 3.0");
    // A value set for every channel in `all` is reported there, the key to change.
    let bad = with(&t, "clear_faults = true", "gains = { surface = { all = { beta = 3.0 } } }");
    refused(&bad, "edit[2].gains.surface.all.beta", "1 < beta < 2");

    let mut s = valid();
    s.edits[3].edit = Edit::InjectFault(Fault { shape: FaultShape::Step { effectiveness: 1.5 }, ..step_fault() });
    refused_session(&s, "edit[3].inject_fault.effectiveness", "must satisfy 0 <= effectiveness <= 1 (got 1.5)");
    s.edits[3].edit = Edit::InjectFault(Fault { end_s: Some(0.01), ..step_fault() });
    refused_session(&s, "edit[3].inject_fault.end_s", "start_s = 0.04 < end_s (got 0.01)");
    let bad = with(&t, "effectiveness = 0.5\n", "effectiveness = 0.5\namplitude = 0.2\n");
    refused(&bad, "edit[3].inject_fault.amplitude", "only sinusoid, raised_cosine take it");
    let bad = with(&t, "[edit.inject_fault]\nrotor = 1", "[edit.inject_fault]\nrotor = 5");
    refused(&bad, "edit[3].inject_fault.rotor", "actuator number 1..4 (got 5)");

    let mut s = valid();
    let circle = Reference::Circle { center_m: [0.0, 0.0, 1.0], radius_m: -1.0, period_s: 10.0, yaw_rad: 0.0 };
    s.edits[4].edit = Edit::Reference(circle);
    refused_session(&s, "edit[4].reference.radius_m", "must satisfy 0.001 <= radius_m <= 1e6 (got -1)");
    let bad = with(&t, "radius_m = 1.0\n", "");
    refused(&bad, "edit[4].reference.radius_m", "reference kind `circle` needs `radius_m`");

    let mut s = valid();
    s.edits[2].edit =
        Edit::Disturbance(quadlab::sim::disturbance::Disturbance { amplitude_scale: -1.0, ..Default::default() });
    refused_session(&s, "edit[2].disturbance.amplitude_scale", "must satisfy 0 <= amplitude_scale");
    s.edits[2].edit = Edit::Uncertainty(quadlab::sim::vehicle::Uncertainty { mass_scale: 0.0, ..Default::default() });
    refused_session(&s, "edit[2].uncertainty.mass_scale", "must satisfy 0.01 <= mass_scale <= 100");
}

#[test]
fn edit_names_are_checked() {
    let t = text();
    refused(&with(&t, "controller = \"abftsmc-sign\"", "controller = \"lqr\""), "edit[0].controller", "`lqr`");
    refused(&with(&t, "clear_faults = true", "clear_faults = false"), "edit[2].clear_faults", "must be true");
    refused(&with(&t, "clear_faults = true", "clear_fault = 7"), "edit[2].clear_fault", "1..4 (got 7)");
    refused(&with(&t, "clear_faults = true", "mode = \"sideways\""), "edit[2].mode", "unknown variant");
}

#[test]
fn broken_toml_and_oversized_files_are_refused_with_the_file_name() {
    let e = parse_session("bad.toml", &with(&text(), "\n[[edit]]\n", "\n[[edit]\n")).expect_err("syntax");
    assert!(e.line.is_some() && e.to_string().starts_with("bad.toml:"), "{e}");
    let huge = format!("{}\n#{}", text(), " ".repeat(MAX_SESSION_FILE_BYTES));
    let e = parse_session("bad.toml", &huge).expect_err("too large");
    assert!(e.rule.contains("32 MiB"), "{e}");
}
