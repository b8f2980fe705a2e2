//! The limits and the shape of a session log (issue 11, items 6 and 7): at most `MAX_EDITS`
//! edits, refused with file, line and rule above it, and a log at the limit replays; gain edits
//! stored as their differences; missing header keys located; a session log told by its shape.

use quadlab::runtime::replay;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::control::gain_edit::GainEdit;
use quadlab::sim::scenario::{
    MAX_EDITS, ScenarioError, SessionFile, parse_session, parse_session_or_scenario, scenario_to_toml, session_to_toml,
};
use quadlab::sim::simulator::Edit;

/// A session log of a 10 s hover (h = 1e-4, N = 100,000) with `edits` one-key gain edits, one
/// per step from step 1: the shape of the 31 MiB log of the issue, at a size CI parses fast.
fn one_key_gain_edits(edits: usize) -> String {
    let mut text = String::with_capacity(edits * 64 + 512);
    text.push_str("format = \"quadlab-session\"\nversion = 2\ncontroller = \"abftsmc\"\nend_step = 100000\n\n");
    text.push_str("[scenario]\nname = \"hover\"\nduration_s = 10.0\n\n[scenario.reference]\nkind = \"hover\"\n");
    text.push_str("position_m = [0.0, 0.0, 1.0]\n\n");
    for i in 0..edits {
        let step = (i + 1).min(100_000);
        let b1 = 5.0 + (i % 7) as f64;
        text.push_str(&format!(
            "[[edit]]\nstep = {step}\nt_s = {}\n[edit.gains.surface.phi]\nb1 = {b1:?}\n",
            step as f64 * 1e-4
        ));
    }
    text
}

#[test]
fn more_edits_than_the_limit_are_refused_at_the_first_one_past_it() {
    let text = one_key_gain_edits(MAX_EDITS + 1);
    let e: ScenarioError = parse_session("big.toml", &text).expect_err("over the limit");
    assert_eq!(e.field, format!("edit[{MAX_EDITS}]"), "{e}");
    assert!(e.rule.contains("at most 100000 edits (this one has 100001)"), "{e}");
    // Placed at that edit's `[[edit]]` header: the 100,001st.
    let line = e.line.expect("a line");
    let header_lines: Vec<usize> =
        text.lines().enumerate().filter(|(_, l)| *l == "[[edit]]").map(|(i, _)| i + 1).collect();
    assert_eq!(line, header_lines[MAX_EDITS], "{e}");
    assert!(e.to_string().starts_with(&format!("big.toml:{line}:")), "{e}");
}

#[test]
fn a_log_at_the_limit_reads_keeps_each_edit_small_and_replays() {
    let text = one_key_gain_edits(MAX_EDITS);
    let s: SessionFile = parse_session("limit.toml", &text).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.edits.len(), MAX_EDITS);
    // Each one-key edit stores the one gain it changes (b1 = 5 on z is the default: none).
    let Edit::Gains(g) = &s.edits[1].edit else { panic!("{:?}", s.edits[1]) };
    assert_eq!((g.changed(), g.gains().surface.phi.b1), (1, 6.0));
    assert_eq!(g.gains().surface.theta.b1, 9.0, "the other gains are spec §9's");
    let (report, _) = replay(&s.scenario, s.controller, &s.edits, Some(s.end_step)).unwrap();
    assert_eq!(report.steps, s.end_step);
    assert!(report.lost_control.is_none(), "{:?}", report.lost_control);
}

#[test]
fn a_gain_edit_holds_only_what_differs_from_the_defaults_and_writes_in_full() {
    let base = quadlab::sim::scenario::builtin_default().unwrap();
    let mut gains = base.gains;
    gains.pid.theta.kd = 17.5;
    let edit = GainEdit::of(&gains);
    assert_eq!((edit.changed(), edit.gains()), (1, gains));
    // The log still writes every gain of the edit, as before.
    let saved = SessionFile {
        scenario: base,
        controller: ControllerKind::Pid,
        edits: vec![quadlab::sim::simulator::LoggedEdit { step: 3, t_s: 3e-4, edit: Edit::Gains(edit) }],
        end_step: 3,
        ghosts: Vec::new(),
    };
    let text = session_to_toml(&saved);
    assert!(text.contains("[edit.gains.pid.theta]\nkp = 108.0\nki = 216.0\nkd = 17.5\n"), "{text}");
    assert_eq!(parse_session("s.toml", &text), Ok(saved));
}

/// A small valid log (the one of `one_key_gain_edits(1)`).
fn small() -> String {
    one_key_gain_edits(1)
}

#[test]
fn missing_header_keys_and_tables_are_located() {
    let t = small();
    for (key, field, line) in [
        ("version = 2\n", "version", 1),
        ("controller = \"abftsmc\"\n", "controller", 1),
        ("end_step = 100000\n", "end_step", 1),
        ("name = \"hover\"\n", "scenario.name", 6),
    ] {
        let e = parse_session("s.toml", &t.replacen(key, "", 1)).expect_err(key);
        assert_eq!(e.field, field, "{e}");
        assert!(e.rule.contains("is required"), "{e}");
        assert_eq!((e.line, e.column), (Some(line), Some(1)), "{e}");
    }
    let no_scenario =
        t.replacen("[scenario]\nname = \"hover\"\nduration_s = 10.0\n\n[scenario.reference]\n", "[x]\n", 1);
    let e =
        parse_session("s.toml", &no_scenario.replacen("[x]\nkind = \"hover\"\nposition_m = [0.0, 0.0, 1.0]\n", "", 1))
            .expect_err("no [scenario]");
    assert_eq!((e.field.as_str(), e.line, e.column), ("scenario", Some(1), Some(1)), "{e}");
}

#[test]
fn a_session_log_is_told_by_its_shape() {
    // A scenario file is a session of its own controller with no edits, to its end.
    let scenario = quadlab::sim::scenario::builtin_default().unwrap();
    let s = parse_session_or_scenario("s1.toml", &scenario_to_toml(&scenario)).unwrap();
    assert_eq!((s.edits.len(), s.end_step, s.controller), (0, scenario.steps(), scenario.controller));
    // A log with a misspelt or missing format is refused for that, not read as a scenario.
    let t = small();
    for (text, rule) in [
        (t.replacen("quadlab-session", "quadlab-sesion", 1), "must be \"quadlab-session\" (got \"quadlab-sesion\")"),
        (t.replacen("format = \"quadlab-session\"\n", "", 1), "is required"),
    ] {
        let e = parse_session_or_scenario("log.toml", &text).expect_err("refused");
        assert_eq!(e.field, "format", "{e}");
        assert!(e.rule.contains(rule), "{e}");
        assert!(!e.rule.contains("unknown field"), "{e}");
    }
    // Any one of the session keys is enough: a bare [[edit]] is a log without its header.
    let e = parse_session_or_scenario("edit.toml", "[[edit]]\nstep = 0\nt_s = 0.0\nclear_faults = true\n").unwrap_err();
    assert_eq!(e.field, "format", "{e}");
    assert!(quadlab::batch::is_session_log(&t) && !quadlab::batch::is_session_log("name = \"x\"\n"));
}
