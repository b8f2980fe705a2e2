//! The inputs an adversarial trial of the binary got through (issue 11, items 5 and 6), each now
//! refused with file, line, column, field and rule, or flown with only numbers in its JSON.
#![allow(clippy::unwrap_used, clippy::expect_used)]

#[path = "common/json_nulls.rs"]
mod json_nulls;

use std::path::PathBuf;
use std::process::{Command, Output};

fn quadlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quadlab")).args(args).output().expect("runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `text` written to a file of this test binary's folder.
fn file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("quadlab-cli-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
#[cfg(feature = "gui")] // render and record
fn compare_takes_the_controller_list_render_and_record_take() {
    for list in ["pid,pid", "asmc,ftsmc,abtsmc,abftsmc-sign,abftsmc,pid,asmc"] {
        let o = quadlab(&["compare", "--controllers", list, "--duration", "0.1"]);
        assert_eq!(o.status.code(), Some(2), "{list}: {}", stderr(&o));
        let render = quadlab(&["render", "--time", "0", "--out", "/nonexistent/x.png", "--controllers", list]);
        assert_eq!(o.status.code(), render.status.code());
        assert!(stderr(&o).contains("is named twice"), "{}", stderr(&o));
        // The same parser, so the same words (after clap's own prefix).
        let rule = |o: &Output| stderr(o).split("--controllers: ").nth(1).map(|r| r.lines().next().map(str::to_owned));
        assert_eq!(rule(&o), rule(&render), "{}\n{}", stderr(&o), stderr(&render));
    }
    let hover = file("hover.toml", "name = \"h\"\nduration_s = 0.1\n");
    let o = quadlab(&["compare", hover.to_str().unwrap(), "--controllers", "pid,asmc", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(json["runs"].as_array().map(Vec::len), Some(2));
}

#[test]
fn arrays_of_more_than_three_numbers_are_refused_not_truncated() {
    for value in ["[0, 1, 1, 1]", "[1, 0, 1, \"x\"]"] {
        let p = file("array.toml", &format!("name = \"t\"\n[reference]\nkind = \"hover\"\nposition_m = {value}\n"));
        let o = quadlab(&["check", p.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{value} was flown");
        let e = stderr(&o);
        assert!(e.contains("array.toml:4:14: field `reference.position_m`: invalid length 4"), "{e}");
        assert!(e.contains("exactly 3 numbers"), "{e}");
    }
}

#[test]
fn finite_but_huge_values_are_refused_with_their_range() {
    let cases = [
        ("[controllers.barrier.all]\nq_max = 1.7e308\n", "controllers.barrier.all.q_max", "1e-6 <= q_max <= 1e6"),
        ("[controllers.barrier.phi]\nmu = 1e300\n", "controllers.barrier.phi.mu", "0 <= mu <= 10000"),
        (
            "[reference]\nkind = \"hover\"\nposition_m = [0, 0, 1]\nyaw_rad = 1e300\n",
            "reference.yaw_rad",
            "-1000 <= yaw_rad <= 1000",
        ),
        ("[vehicle]\nmass_kg = 1e300\n", "vehicle.mass_kg", "0.001 <= mass_kg <= 10000"),
        ("[controllers.surface.z]\nb1 = 1e300\n", "controllers.surface.z.b1", "1e-6 <= b1 <= 10000"),
        (
            "[reference]\nkind = \"hover\"\nposition_m = [1e7, 0, 1]\n",
            "reference.position_m",
            "-1e6 <= position_m[0] <= 1e6",
        ),
    ];
    for (body, field, rule) in cases {
        let text = format!("name = \"t\"\n{body}");
        let p = file("huge.toml", &text);
        let o = quadlab(&["check", p.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{body}");
        let e = stderr(&o);
        let line = text.lines().count();
        assert!(e.contains(&format!("huge.toml:{line}:")), "{e}");
        assert!(e.contains(&format!("field `{field}`: must satisfy {rule} (got")), "{e}");
    }
    // The command line's --h and --duration go through the same rules.
    let o = quadlab(&["simulate", "--duration", "1e300"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--duration: field `duration_s`: must satisfy 0 < duration_s <= 1e6"),
        "{}",
        stderr(&o)
    );
    let o = quadlab(&["simulate", "--h", "1e-300"]);
    assert!(stderr(&o).contains("--h: field `h_s`: must satisfy 1e-6 <= h_s <= 0.1 (got 1e-300)"), "{}", stderr(&o));
}

/// A valid scenario whose run overflowed the indices while the plant was still flying: a command
/// filter far faster than the step diverges, and the ISE of φ squared past f64::MAX (found by
/// tests/proptest_scenarios.rs with the saturation taken out).
const OVERFLOWING: &str = "name = \"filter-faster-than-the-step\"\nduration_s = 1.41\nh_s = 0.005\n\
                           controller = \"asmc\"\n[vehicle]\nmass_kg = 203.16981981135694\narm_m = 0.001\n\
                           omega_max_radps = 1000.0\n[reference]\nkind = \"table2\"\nsmooth = true\n\
                           [[faults]]\nrotor = 1\nstart_s = 0.0\nend_s = 0.0141\nshape = \"raised_cosine\"\n\
                           amplitude = 0.5\n[command_filter]\nomega_radps = 10000.0\n";

#[test]
fn simulate_json_holds_a_number_wherever_one_is_promised() {
    let p = file("overflow.toml", OVERFLOWING);
    let o = quadlab(&["simulate", p.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(json_nulls::misplaced_null(&json, ""), None, "{json:#}");
    // The index that overflowed reads the largest double: "at least this much".
    assert_eq!(json["indices"]["phi"]["ise"].as_f64(), Some(f64::MAX), "{json:#}");
    assert_eq!(json["lost_control"], true);
}

#[test]
fn missing_keys_and_empty_files_get_a_line_and_a_column() {
    let p = file("empty.toml", "");
    let o = quadlab(&["check", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("empty.toml:1:1: field `name`: is required"), "{}", stderr(&o));
}

#[test]
fn a_session_log_with_a_wrong_or_missing_format_is_refused_as_one() {
    let log = "format = \"quadlab-sesion\"\nversion = 2\ncontroller = \"pid\"\nend_step = 0\n\n\
               [scenario]\nname = \"h\"\nduration_s = 1\n\n[[edit]]\nstep = 0\nt_s = 0.0\nclear_faults = true\n";
    let p = file("typo.toml", log);
    let o = quadlab(&["replay", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("typo.toml:1:1: field `format`: must be \"quadlab-session\""), "{e}");
    assert!(!e.contains("unknown field"), "{e}");
    let p = file("no-format.toml", &log.replacen("format = \"quadlab-sesion\"\n", "", 1));
    let o = quadlab(&["replay", p.to_str().unwrap()]);
    let e = stderr(&o);
    assert!(e.contains("no-format.toml:1:1: field `format`: is required"), "{e}");
    assert!(e.contains("format = \"quadlab-session\""), "{e}");
}
