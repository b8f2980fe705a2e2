//! `--script` files (issue 11, items 5 and 6): out-of-range values refused with their range
//! instead of clamped or dropped, TOML-layer errors located with the key and the rule like a
//! scenario file's, and commands kept in their run across `reset` and `load`.
#![cfg(feature = "gui")] // the window's scripts: only with the `gui` feature
#![allow(clippy::unwrap_used)]

use quadlab::app::{Script, ScriptError, parse_script};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A folder of its own for this test binary.
fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("quadlab-script-errors-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `text` written to `name` in [`dir`] and parsed.
fn parse(name: &str, text: &str) -> Result<Script, ScriptError> {
    let p = dir().join(name);
    std::fs::write(&p, text).unwrap();
    parse_script(&p)
}

/// Each step as `t: action` (the action's `Debug`: the type is the window's own).
fn steps(s: &Script) -> Vec<String> {
    s.steps.iter().map(|(t, a)| format!("{t}: {a:?}")).collect()
}

/// The refusal of `text`: its key, its rule (containing `rule`) and its line and column.
#[track_caller]
fn refused(text: &str, field: &str, rule: &str, line: usize, column: usize) -> String {
    // A file name of its own: the tests run in parallel.
    static N: AtomicUsize = AtomicUsize::new(0);
    let name = format!("s{}.toml", N.fetch_add(1, Ordering::Relaxed));
    let e = parse(&name, text).err().unwrap_or_else(|| panic!("accepted:\n{text}")).0;
    assert_eq!(e.field, field, "{e}");
    assert!(e.rule.contains(rule), "`{rule}` not in: {e}");
    assert_eq!((e.line, e.column), (Some(line), Some(column)), "{e}");
    assert!(e.to_string().starts_with(&format!("{}:{line}:{column}: field `{field}`: ", dir().join(name).display())));
    e.to_string()
}

const PAUSE: &str = "[[command]]\nt = 0.5\naction = \"pause\"\n";

#[test]
fn speed_out_of_range_is_refused_with_the_range_not_clamped() {
    let e = refused(
        &format!("{PAUSE}[[command]]\nt = 1\naction = \"speed\"\nvalue = 1000\n"),
        "command[1].value",
        "",
        7,
        1,
    );
    assert!(e.contains("0.01 <= value <= 100 (got 1000)"), "{e}");
    refused("[[command]]\nt = 1\naction = \"speed\"\nvalue = 0.005\n", "command[0].value", "(got 0.005)", 4, 1);
    refused("[[command]]\nt = 1\naction = \"speed\"\nvalue = \"fast\"\n", "command[0].value", "or \"max\"", 4, 1);
    let s = parse("speed.toml", "[[command]]\nt = 1\naction = \"speed\"\nvalue = 100\n").unwrap();
    assert_eq!(steps(&s), ["1: Sim(SetSpeed(Factor(100.0)))"]);
}

#[test]
fn set_epsilon_obeys_the_scenario_rule_for_epsilon() {
    // `inf` was taken and then dropped at apply time without a word; 5e-324 is "positive".
    for (v, got) in [("inf", "must be a finite number (got inf)"), ("5e-324", "1e-6 <= epsilon <= 1000 (got 5e-324)")] {
        let text = format!("[[command]]\nt = 1\naction = \"set_epsilon\"\nvalue = {v}\n");
        refused(&text, "command[0].value", got, 4, 1);
    }
    refused("[[command]]\nt = 1\naction = \"set_epsilon\"\nvalue = -0.1\n", "command[0].value", "epsilon", 4, 1);
    let s = parse("epsilon.toml", "[[command]]\nt = 1\naction = \"set_epsilon\"\nvalue = 0.08\n").unwrap();
    assert_eq!(steps(&s), ["1: SetEpsilon(0.08)"]);
}

#[test]
fn toml_errors_keep_their_field_and_reason() {
    // Was "TOML parse error at line 5, column 9" with neither key nor rule.
    let text = format!("{PAUSE}[[command]]\nt = 1\naction = \"inject_fault\"\nrotor = -1\nvalue = 0.5\n");
    refused(&text, "command[1].rotor", "must be an actuator number 1..4 (got -1)", 7, 1);
    refused("[[command]]\nt = \"soon\"\naction = \"pause\"\n", "command[0].t", "invalid type", 2, 5);
    refused("[[command]]\nt = 1\naction = \"pause\"\nextra = 1\n", "command[0].extra", "unknown field `extra`", 4, 1);
    refused("[[command]]\naction = \"pause\"\n", "command[0].t", "is required", 1, 1);
    let e = parse("syntax.toml", "[[command]\nt = 1\n").err().unwrap().0;
    assert_eq!(e.line, Some(1), "{e}");
}

#[test]
fn every_rule_names_the_command_key_and_place() {
    refused("[[command]]\nt = -1.0\naction = \"pause\"\n", "command[0].t", "0 <= t <= 1e6 (got -1)", 2, 1);
    refused("[[command]]\nt = 1.0\naction = \"fly\"\n", "command[0].action", "unknown action `fly`", 3, 1);
    refused("[[command]]\nt = 1\naction = \"controller\"\nvalue = \"lqr\"\n", "command[0].value", "`lqr`", 4, 1);
    refused(
        "[[command]]\nt = 1.0\naction = \"add_ghost\"\n",
        "command[0].value",
        "`add_ghost` takes a controller",
        1,
        1,
    );
    refused("[[command]]\nt = 1\naction = \"inject_fault\"\nvalue = 0.5\n", "command[0].rotor", "needs `rotor`", 1, 1);
    let fault = "[[command]]\nt = 1\naction = \"inject_fault\"\nrotor = 2\nvalue = 1.5\n";
    refused(fault, "command[0].value", "0 <= value <= 1 (got 1.5)", 5, 1);
    refused("[[command]]\nt = 1\naction = \"mode\"\nvalue = \"hover\"\n", "command[0].value", "\"attitude\"", 4, 1);
    refused(
        "[[command]]\nt = 1\naction = \"load\"\nvalue = \"nowhere.toml\"\n",
        "command[0].value",
        "cannot read",
        4,
        1,
    );
}

#[test]
fn commands_stay_in_their_run_across_reset_and_load() {
    // The command after the reset, at a smaller t, runs in the new run (it was sorted before the
    // reset and ran in the old one); within a run the commands are sorted by time.
    let text = "[[command]]\nt = 2\naction = \"pause\"\n[[command]]\nt = 1\naction = \"resume\"\n\
                [[command]]\nt = 5\naction = \"reset\"\n[[command]]\nt = 3\naction = \"controller\"\nvalue = \"pid\"\n\
                [[command]]\nt = 0.5\naction = \"step\"\n";
    let s = parse("runs.toml", text).unwrap();
    assert_eq!(
        steps(&s),
        ["1: Sim(Resume)", "2: Sim(Pause)", "5: Sim(Reset)", "0.5: Sim(Step)", "3: Sim(Edit(Controller(Pid)))"]
    );
    // A command written before the reset but timed after it could never run: refused.
    let late = "[[command]]\nt = 7\naction = \"pause\"\n[[command]]\nt = 5\naction = \"reset\"\n";
    let e = refused(late, "command[0].t", "after the `reset` of command[1] at t = 5", 2, 1);
    assert!(e.contains("could never run"), "{e}");
    // The same holds for `load`, which also starts a new run.
    let scenario = dir().join("hover.toml");
    std::fs::write(&scenario, "name = \"h\"\nduration_s = 1\n").unwrap();
    let load =
        "[[command]]\nt = 3\naction = \"pause\"\n[[command]]\nt = 2\naction = \"load\"\nvalue = \"hover.toml\"\n";
    refused(load, "command[0].t", "after the `load` of command[1]", 2, 1);
}

#[test]
fn a_script_over_one_mebibyte_is_refused_unread() {
    let text = format!("{PAUSE}#{}\n", "x".repeat(1 << 20));
    let e = parse("big.toml", &text).err().unwrap().0;
    assert!(e.rule.contains("larger than 1048576 bytes"), "{e}");
}

#[test]
fn a_tune_command_names_a_parameter_of_some_law_and_a_budget_in_range() {
    let tune = |rest: &str| format!("[[command]]\nt = 1\naction = \"tune\"\n{rest}");
    refused(&tune("value = \"controllers.barrier.all.nope\"\n"), "command[0].value", "no parameter of any", 4, 1);
    refused(&tune("value = 3\n"), "command[0].value", "a gain or a list of gains", 4, 1);
    refused(&tune(""), "command[0].value", "a gain or a list of gains", 1, 1);
    refused(&tune("value = \"controllers.barrier.all.epsilon\"\nbudget = 1\n"), "command[0].budget", "[2, 2000]", 5, 1);
    let s = parse(
        "tune.toml",
        &tune("value = [\"controllers.barrier.all.epsilon\", \"stsmc.all.*\"]\nbudget = 12\n[[command]]\nt = 2\naction = \"tune_apply\"\n"),
    )
    .unwrap();
    assert_eq!(
        steps(&s),
        [
            "1: Tune { entries: [\"controllers.barrier.all.epsilon\", \"stsmc.all.*\"], budget: Some(12) }",
            "2: TuneApply"
        ]
    );
}
