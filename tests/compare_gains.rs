//! `compare --gains LABEL=FILE.toml` (issue 13, item 6): named gain sets as extra rows
//! `CONTROLLER@LABEL`, equal bit for bit to the scenario edited to those gains, and every
//! refusal naming the file, line, column, field and rule (or the flag and the rule).
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::outputs::{quadlab, scratch};
use common::scenario_path;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// The gain set the tests fly: tables as a scenario file writes them, copied verbatim.
const SOFT: &str = "[controllers.barrier.all]\nrho = 6.0\n\n[controllers.surface.z]\nb1 = 1.5\n";

fn hover() -> String {
    scenario_path("hover.toml").display().to_string()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn json(args: &[&str]) -> Value {
    let o = quadlab(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// A run's JSON without what varies from run to run (wall time) or names the row (label).
fn result_of(run: &Value) -> Value {
    let mut r = run.clone();
    let o = r.as_object_mut().unwrap();
    o.remove("wall_s");
    o.remove("label");
    r
}

/// The refusal of `args`: exit status 2 and the message on stderr.
fn refused(args: &[&str]) -> String {
    let o = quadlab(args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(o.stdout.is_empty(), "{args:?} printed a result");
    err
}

#[test]
fn a_labelled_row_flies_the_scenario_edited_to_those_gains_bit_for_bit() {
    let dir = scratch();
    let soft = write(dir.path(), "soft.toml", SOFT);
    let gains = format!("soft={}", soft.display());
    let base = ["--duration", "1", "--controllers", "abftsmc,ftsmc", "--json"];
    let labelled = json(&[&["compare", &hover(), "--gains", &gains][..], &base].concat());
    let runs = labelled["runs"].as_array().unwrap();
    let names: Vec<(&str, Option<&Value>)> =
        runs.iter().map(|r| (r["controller"].as_str().unwrap(), r.get("label"))).collect();
    let soft = Value::from("soft");
    // Plain rows have no `label` key (their JSON is as before); labelled rows name their set.
    assert_eq!(names, [("abftsmc", None), ("ftsmc", None), ("abftsmc", Some(&soft)), ("ftsmc", Some(&soft))]);
    // The scenario file with the same tables appended, flown plainly.
    let edited_text = format!("{}\n{SOFT}", std::fs::read_to_string(scenario_path("hover.toml")).unwrap());
    let edited = write(dir.path(), "hover-soft.toml", &edited_text);
    let plain = json(&[&["compare", edited.to_str().unwrap()][..], &base].concat());
    let plain = plain["runs"].as_array().unwrap();
    assert_eq!(result_of(&runs[2]), result_of(&plain[0]));
    assert_eq!(result_of(&runs[3]), result_of(&plain[1]));
    // The gains do change the flight, and the plain rows stay the scenario's.
    assert_ne!(result_of(&runs[0]), result_of(&runs[2]));
    let scenario_only = json(&[&["compare", &hover()][..], &base].concat());
    assert_eq!(result_of(&runs[0]), result_of(&scenario_only["runs"][0]));
}

#[test]
fn tables_name_the_labelled_rows_controller_at_label() {
    let dir = scratch();
    let soft = write(dir.path(), "soft.toml", SOFT);
    let stiff = write(dir.path(), "stiff.toml", "[controllers.barrier.z]\nrho = 2.0\n");
    let (soft, stiff) = (format!("soft={}", soft.display()), format!("stiff={}", stiff.display()));
    let hover = hover();
    for style in [&[][..], &["--markdown"][..]] {
        let args = [
            &["compare", &hover, "--duration", "0.5", "--controllers", "abftsmc,asmc"][..],
            &["--gains", &soft, "--gains", &stiff],
            style,
        ]
        .concat();
        let o = quadlab(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let out = String::from_utf8_lossy(&o.stdout);
        for name in ["abftsmc@soft", "asmc@soft", "abftsmc@stiff", "asmc@stiff"] {
            // Once per index table (ISE, IAE, ITAE), once in the chattering and the barrier tables.
            assert_eq!(out.matches(name).count(), 5, "{name} in:\n{out}");
        }
        // Plain rows first, then each gain set in the order given.
        let at = |n: &str| out.find(n).unwrap();
        assert!(at(" asmc ") < at("abftsmc@soft") && at("asmc@soft") < at("abftsmc@stiff"), "{out}");
    }
}

#[test]
fn a_bad_gain_set_file_is_refused_naming_file_line_column_field_and_rule() {
    let dir = scratch();
    let cases = [
        (
            "beta.toml",
            "[controllers.surface.all]\nbeta = 3\n",
            ":2:1: field `controllers.surface.all.beta`: must satisfy 1 < beta < 2",
        ),
        (
            "typo.toml",
            "[controllers.barrier.z]\nrhoo = 1\n",
            ":2:1: field `controllers.barrier.z.rhoo`: unknown field `rhoo`",
        ),
        ("negative.toml", "[controllers.barrier.phi]\nrho = -1\n", ":2:1: field `controllers.barrier.phi.rho`: must"),
        (
            "other.toml",
            "duration_s = 5\n",
            ":1:1: field `duration_s`: unknown field `duration_s`, expected `controllers`",
        ),
        ("empty.toml", "", ":1:1: field `controllers`: sets no gains"),
        ("syntax.toml", "[controllers.barrier.z]\nrho = \n", ":2:"),
    ];
    for (name, text, expected) in cases {
        let p = write(dir.path(), name, text);
        let err =
            refused(&["compare", &hover(), "--controllers", "abftsmc", "--gains", &format!("set={}", p.display())]);
        assert!(err.contains(&format!("--gains set: {}{expected}", p.display())), "{name}: {err}");
    }
}

#[test]
fn a_gain_set_for_a_law_not_flown_is_refused_naming_it() {
    let dir = scratch();
    let pid = write(dir.path(), "pid.toml", "[controllers.barrier.z]\nrho = 6\n\n[controllers.pid.z]\nkp = 3\n");
    let err =
        refused(&["compare", &hover(), "--controllers", "abftsmc,asmc", "--gains", &format!("p={}", pid.display())]);
    assert!(
        err.contains(&format!(
            "{}:4:14: field `controllers.pid`: sets pid gains, which no controller flown reads",
            pid.display()
        )) && err.contains("flown: abftsmc, asmc"),
        "{err}"
    );
    // Flown, it is fine.
    let o = quadlab(&[
        "compare",
        &hover(),
        "--duration",
        "0.1",
        "--controllers",
        "abftsmc,pid",
        "--gains",
        &format!("p={}", pid.display()),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn a_label_given_twice_or_malformed_is_refused() {
    let dir = scratch();
    let soft = write(dir.path(), "soft.toml", SOFT).display().to_string();
    let other = write(dir.path(), "other.toml", "[controllers.barrier.z]\nrho = 2\n").display().to_string();
    let hover = hover();
    let run = |values: &[String]| {
        let mut args: Vec<&str> = vec!["compare", &hover, "--controllers", "abftsmc"];
        for v in values {
            args.extend(["--gains", v]);
        }
        refused(&args)
    };
    let err = run(&[format!("soft={soft}"), format!("soft={other}")]);
    assert!(err.contains("--gains: the label `soft` is given twice"), "{err}");
    let cases: [(String, &str); 7] = [
        (soft.clone(), "is not LABEL=FILE.toml (no `=`)"),
        (format!("={soft}"), "the label is empty"),
        ("soft=".to_string(), "no file after `=`"),
        (format!("a,b={soft}"), "holds ','"),
        (format!("a@b={soft}"), "holds '@'"),
        (format!("a b={soft}"), "holds ' '"),
        (format!("a\tb={soft}"), "holds '\\t'"),
    ];
    for (value, expected) in cases {
        let err = run(std::slice::from_ref(&value));
        assert!(err.contains("--gains") && err.contains(expected), "{value:?}: {err}");
    }
}

#[test]
fn an_unreadable_gain_set_file_names_it() {
    let o = quadlab(&["compare", &hover(), "--controllers", "abftsmc", "--gains", "x=/nonexistent/gains.toml"]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--gains x: /nonexistent/gains.toml: cannot read"), "{err}");
}

#[test]
fn two_gain_sets_of_one_law_as_ghosts_are_never_both_called_by_the_law() {
    use quadlab::runtime::GhostState;
    use quadlab::sim::control::ControllerKind::{Abftsmc, AbftsmcSign};
    use quadlab::sim::ghost::{Ghost, GhostSpec};
    let mut s = common::scenario("hover.toml");
    s.duration_s = 0.2;
    let (mut a, mut b) = (s.gains, s.gains);
    a.barrier.z.rho = 6.0;
    b.barrier.z.rho = 2.0;
    let specs = vec![
        GhostSpec { controller: Abftsmc, gains: Some(a) },
        GhostSpec { controller: Abftsmc, gains: Some(b) },
        GhostSpec::of(AbftsmcSign),
    ];
    // The window's ghost list and legends (the snapshot's labels).
    let ghosts: Vec<Ghost> = specs.iter().enumerate().map(|(i, g)| Ghost::new(i as u32, &s, *g).unwrap()).collect();
    let labels: Vec<String> = GhostState::all(&ghosts).into_iter().map(|g| g.label).collect();
    assert_eq!(labels, ["ABFTSMC@gains1", "ABFTSMC@gains2", "ABFTSMC-SIGN"]);
    // A session log of them, replayed: the table's rows and the JSON labels say the same.
    let session = quadlab::sim::scenario::SessionFile {
        scenario: s.clone(),
        controller: Abftsmc,
        edits: Vec::new(),
        end_step: s.steps(),
        ghosts: specs,
    };
    let dir = scratch();
    let log = write(dir.path(), "log.toml", &quadlab::sim::scenario::session_to_toml(&session));
    let v = json(&["replay", log.to_str().unwrap(), "--json"]);
    let rows: Vec<(&str, Option<&str>)> = v["runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| (r["controller"].as_str().unwrap(), r["label"].as_str()))
        .collect();
    assert_eq!(
        rows,
        [("abftsmc", None), ("abftsmc", Some("gains1")), ("abftsmc", Some("gains2")), ("abftsmc-sign", None)]
    );
    let o = quadlab(&["replay", log.to_str().unwrap()]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("abftsmc@gains1") && out.contains("abftsmc@gains2"), "{out}");
}
