//! The `quadlab` binary as a user drives it: exit codes, messages, JSON names, CSV.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::scenario_path;
use std::path::PathBuf;
use std::process::{Command, Output};

fn quadlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quadlab")).args(args).output().expect("runs")
}

fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("quadlab-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn check_accepts_every_shipped_scenario() {
    for e in std::fs::read_dir(scenario_path("")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "toml") {
            let o = quadlab(&["check", p.to_str().unwrap()]);
            assert!(o.status.success(), "{}: {}", p.display(), text(&o).1);
            assert!(text(&o).0.contains(": ok:"));
        }
    }
}

#[test]
fn check_refuses_a_bad_file_with_status_2_and_file_line_column_field_rule() {
    let p = tmp("bad-beta.toml");
    std::fs::write(&p, "name = \"bad\"\n\n[controllers.surface.phi]\nbeta = 3.0\n").unwrap();
    let o = quadlab(&["check", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o).1;
    assert!(err.contains("bad-beta.toml:4:"), "{err}");
    assert!(err.contains("controllers.surface.phi.beta"), "{err}");
    assert!(err.contains("1 < beta < 2"), "{err}");
}

#[test]
fn a_missing_file_is_an_io_error_not_a_validation_error() {
    let o = quadlab(&["check", "/nonexistent/scenario.toml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("/nonexistent/scenario.toml"));
}

#[test]
fn an_override_that_breaks_a_rule_exits_2_naming_the_flag() {
    let s1 = scenario_path("paper-scenario-1.toml");
    // The faults start at 20 s: a 10 s run leaves them outside.
    let o = quadlab(&["simulate", s1.to_str().unwrap(), "--duration", "10"]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o).1;
    assert!(err.contains("--duration") && err.contains("faults[0].start_s"), "{err}");
    let o = quadlab(&["simulate", s1.to_str().unwrap(), "--h", "-1"]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o).1;
    assert!(err.contains("--h: field `h_s`: must satisfy 1e-6 <= h_s <= 0.1 (got -1)"), "{err}");
    let o = quadlab(&["simulate", "--controller", "lqr"]);
    assert_eq!(o.status.code(), Some(2), "clap usage errors exit 2 too");
    assert!(text(&o).1.contains("abftsmc-sign"), "the message lists the controllers");
    let o = quadlab(&["simulate", "--csv", "/tmp/x.csv", "--every=-1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).1.contains("--every"));
}

#[test]
fn simulate_json_has_the_agreed_names() {
    let hover = scenario_path("hover.toml");
    let o = quadlab(&["simulate", hover.to_str().unwrap(), "--json", "--duration", "2", "--controller", "abtsmc"]);
    assert!(o.status.success(), "{}", text(&o).1);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["controller"], "abtsmc");
    assert_eq!(v["lost_control"], false);
    assert!(v["t_fail"].is_null());
    for out in ["x", "y", "z", "phi", "theta", "psi"] {
        for k in ["iae", "ise", "itae"] {
            assert!(v["indices"][out][k].is_f64(), "indices.{out}.{k}");
            assert!(v["post_fault_indices"][out][k].is_f64(), "post_fault_indices.{out}.{k}");
        }
    }
    for c in ["z", "phi", "theta", "psi"] {
        assert!(v["chattering"]["tv_u"][c].is_f64());
        assert!(v["chattering"]["hf_rms_u"][c].is_f64());
        assert!(v["t_bar"][c].is_f64(), "abtsmc finds t_bar on {c}");
        assert!(v["breaches"][c].is_u64());
    }
    assert!(v["chattering"]["tv_omega"].is_f64());
    assert!(v["max_rotor_speed"].is_f64() && v["wall_s"].is_f64());
    assert_eq!(v["steps"], 20_000);
}

#[test]
fn compare_json_lists_the_asked_controllers_in_order() {
    let o = quadlab(&[
        "compare",
        "--json",
        "--duration",
        "21",
        "--controllers",
        "pid,abftsmc",
        "--mode",
        "attitude",
        "--site",
        "channel",
    ]);
    assert!(o.status.success(), "{}", text(&o).1);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["scenario"], "paper-scenario-1");
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    assert_eq!(runs[0]["controller"], "pid");
    assert_eq!(runs[1]["controller"], "abftsmc");
    assert!(runs[0]["t_bar"]["z"].is_null(), "non-barrier methods report t_bar = null");
    assert_eq!(runs[0]["breaches"]["z"], 0);
}

#[test]
fn compare_markdown_prints_the_paper_shaped_tables() {
    let o = quadlab(&["compare", "--markdown", "--duration", "20.5", "--controllers", "asmc,abftsmc"]);
    assert!(o.status.success(), "{}", text(&o).1);
    let out = text(&o).0;
    assert!(out.contains("| index | method | x | y | z | phi | theta | psi |"), "{out}");
    for row in ["| ISE | asmc |", "| IAE | abftsmc |", "| ITAE | asmc |"] {
        assert!(out.contains(row), "missing {row}");
    }
    assert!(out.contains("TV(u_z)") && out.contains("t_bar z") && out.contains("breaches psi"));
    assert!(out.contains("after the fault (t >= 20 s)"), "{out}");
}

#[test]
fn simulate_streams_a_csv_with_every_column_and_the_asked_spacing() {
    let csv = tmp("run.csv");
    let hover = scenario_path("hover.toml");
    let o = quadlab(&[
        "simulate",
        hover.to_str().unwrap(),
        "--duration",
        "1",
        "--csv",
        csv.to_str().unwrap(),
        "--every",
        "0.1",
    ]);
    assert!(o.status.success(), "{}", text(&o).1);
    let body = std::fs::read_to_string(&csv).unwrap();
    let mut lines = body.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    // The sampled columns, then min and max of u, Ω and the sliding variables, then TV(u).
    assert_eq!(head.len(), 1 + 12 + 6 + 4 + 4 + 4 + 4 + 4 + 4 + 2 * 12 + 4);
    for col in [
        "t_s",
        "psi_dot_radps",
        "ref_theta_rad",
        "u_psi_nm",
        "omega_4_radps",
        "delta_z",
        "q_hat_psi_radps2",
        "phase_phi",
        "l_4",
        "u_z_n_min",
        "omega_1_radps_max",
        "delta_theta_max",
        "tv_u_z_n",
    ] {
        assert!(head.contains(&col), "missing column {col}");
    }
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 10, "t = 0, 0.1, …, 0.9 s");
    assert!(rows[1].starts_with("0.1,"), "{}", rows[1]);
    assert!(!csv.with_extension("csv.partial").exists());
}

#[test]
fn a_csv_that_cannot_be_written_leaves_nothing_behind() {
    let hover = scenario_path("hover.toml");
    let o = quadlab(&["simulate", hover.to_str().unwrap(), "--duration", "1", "--csv", "/nonexistent-dir/run.csv"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("/nonexistent-dir/run.csv"));
    // A directory is refused before the run, and nothing is created beside it.
    let dir = tmp("a-directory");
    std::fs::create_dir_all(&dir).unwrap();
    let o = quadlab(&["simulate", hover.to_str().unwrap(), "--duration", "1", "--csv", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).1.contains("is a directory"), "{}", text(&o).1);
    let partial = PathBuf::from(format!("{}.partial", dir.display()));
    assert!(!partial.exists(), "left {}", partial.display());
    assert!(dir.is_dir());
}

#[test]
fn a_csv_to_a_pipe_is_written_in_place() {
    // /dev/stdout is not a regular file: it must be written directly, never renamed over.
    let hover = scenario_path("hover.toml");
    let o = quadlab(&[
        "simulate",
        hover.to_str().unwrap(),
        "--duration",
        "0.05",
        "--csv",
        "/dev/stdout",
        "--every",
        "0.01",
        "--json",
    ]);
    assert!(o.status.success(), "{}", text(&o).1);
    let out = text(&o).0;
    assert!(out.starts_with("t_s,x_m,y_m,z_m,"), "{out}");
    assert_eq!(out.lines().filter(|l| l.starts_with("0.0")).count(), 4, "rows at 0.01 … 0.04 s: {out}");
    assert!(out.contains("\"controller\""));
}

#[test]
fn a_closed_pipe_ends_quietly_with_status_141_not_a_panic() {
    use std::process::Stdio;
    let hover = scenario_path("hover.toml");
    let hover = hover.to_str().unwrap();
    for args in [&["simulate", hover, "--json"][..], &["compare", hover, "--duration", "2"][..]] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_quadlab"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // The reader goes away before the run ends (`quadlab ... | head -0`).
        drop(child.stdout.take());
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert_eq!(o.status.code(), Some(141), "{args:?}: {err}");
    }
}

#[test]
#[cfg(feature = "gui")] // its cases include `record`
fn a_mistyped_subcommand_is_suggested_instead_of_read_as_a_scenario() {
    for (typed, meant) in [("comapre", "compare"), ("simualte", "simulate"), ("reocrd", "record")] {
        // Alone, and with the arguments the subcommand would take.
        for args in [vec![typed], vec![typed, "--json"], vec![typed, "scenarios/hover.toml"]] {
            let o = quadlab(&args);
            let err = text(&o).1;
            assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
            assert!(err.contains(&format!("unrecognized subcommand '{typed}'")), "{args:?}: {err}");
            assert!(err.contains(&format!("a similar subcommand exists: '{meant}'")), "{args:?}: {err}");
            assert!(!err.contains("cannot read"), "{args:?} was read as a scenario path: {err}");
        }
    }
    // A file name is a missing scenario, not a typo, however close to a subcommand.
    let o = quadlab(&["record.toml"]);
    let err = text(&o).1;
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("record.toml: cannot read") && !err.contains("subcommand"), "{err}");
}

#[test]
#[cfg(feature = "gui")] // its cases include render and record
fn every_enumerated_flag_lists_its_values_in_help() {
    let controllers = "[possible values: asmc, ftsmc, abtsmc, abftsmc-sign, abftsmc, pid, stsmc]";
    let cameras = "[possible values: chase, top, side, free]";
    for (command, flag, values) in [
        ("simulate", "--controller", controllers),
        ("simulate", "--mode", "[possible values: position, attitude]"),
        ("simulate", "--site", "[possible values: rotor, channel]"),
        ("compare", "--controllers", controllers),
        ("compare", "--mode", "[possible values: position, attitude]"),
        ("render", "--controller", controllers),
        ("render", "--controllers", controllers),
        ("render", "--camera", cameras),
        ("record", "--controller", controllers),
        ("record", "--controllers", controllers),
        ("record", "--camera", cameras),
        ("record", "--layout", "[possible values: full, 3d, present]"),
        ("record", "--plot", "surfaces, gains, tracking, inputs, spectrum or portrait"),
    ] {
        let o = quadlab(&[command, "--help"]);
        let help = text(&o).0;
        assert!(o.status.success(), "{command} --help");
        // clap's help puts an option's values at the end of its own lines.
        let start = help.find(&format!("{flag} <")).unwrap_or_else(|| panic!("{command} --help has no {flag}: {help}"));
        let entry = help[start..].split("\n      --").next().unwrap();
        assert!(entry.contains(values), "{command} {flag}: {entry}");
    }
}

/// The CSV `path` as a header and rows of fields.
fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<String>>) {
    let body = std::fs::read_to_string(path).unwrap();
    let mut lines = body.lines().map(|l| l.split(',').map(str::to_owned).collect::<Vec<_>>());
    let head = lines.next().unwrap();
    (head, lines.collect())
}

#[test]
fn decimated_rows_keep_chattering_and_a_sidecar_records_what_flew() {
    // Sign switching chatters: rows every 10 ms must still show it.
    let csv = tmp("sign.csv");
    let _ = std::fs::remove_file(&csv);
    let hover = scenario_path("hover.toml");
    let run = |out: &std::path::Path, scenario: &std::path::Path| {
        let (out, scenario) = (out.to_str().unwrap(), scenario.to_str().unwrap());
        let o =
            quadlab(&["simulate", scenario, "--controller", "abftsmc-sign", "--duration", "3", "--csv", out, "--json"]);
        assert!(o.status.success(), "{}", text(&o).1);
        serde_json::from_str::<serde_json::Value>(&text(&o).0).unwrap()
    };
    let report = run(&csv, &hover);
    let (head, rows) = read_csv(&csv);
    let col = |name: &str| head.iter().position(|h| h == name).unwrap_or_else(|| panic!("no {name}"));
    let num = |r: &[String], c: usize| r[c].parse::<f64>().unwrap();
    assert_eq!(rows.len(), 300, "rows at 0, 0.01, … 2.99 s");
    // The tv column sums to the run's TV(u) (to rounding), where the sampled u alone gives far less.
    let (u, tv, lo, hi) = (col("u_z_n"), col("tv_u_z_n"), col("u_z_n_min"), col("u_z_n_max"));
    let summed: f64 = rows.iter().map(|r| num(r, tv)).sum();
    let total = report["chattering"]["tv_u"]["z"].as_f64().unwrap();
    assert!((summed - total).abs() <= 1e-9 * total, "sum of tv_u_z_n {summed} vs the run's {total}");
    let sampled: f64 = rows.windows(2).map(|w| (num(&w[1], u) - num(&w[0], u)).abs()).sum();
    assert!(sampled < 0.5 * total, "the sampled u shows {sampled} of {total}: no chattering lost to decimation?");
    for r in &rows {
        assert!(num(r, lo) <= num(r, u) && num(r, u) <= num(r, hi), "{r:?}");
    }
    // The sidecar names the version, controller, gains and scenario; its scenario flies the same CSV.
    let side: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp("sign.csv.json")).unwrap()).unwrap();
    assert_eq!(side["quadlab_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(side["controller"], "abftsmc-sign");
    assert_eq!(side["csv"], "sign.csv");
    assert_eq!(side["gains"]["barrier"]["phi"]["epsilon"], 0.05, "{}", side["gains"]);
    assert_eq!(side["columns"].as_array().unwrap().len(), head.len());
    assert_eq!(side["columns"][col("u_phi_nm")]["unit"], "N m");
    let again = tmp("sign-again.toml");
    std::fs::write(&again, side["scenario_toml"].as_str().unwrap()).unwrap();
    let csv2 = tmp("sign-again.csv");
    run(&csv2, &again);
    assert_eq!(std::fs::read(&csv).unwrap(), std::fs::read(&csv2).unwrap(), "the recorded scenario flies another run");
    // Standard output gets no sidecar.
    assert!(!tmp("-.json").exists());
}

#[test]
fn a_sidecar_that_cannot_be_written_takes_the_csv_with_it() {
    let csv = tmp("blocked.csv");
    let _ = std::fs::remove_file(&csv);
    // A folder where the sidecar would go: it cannot be written.
    let side = tmp("blocked.csv.json");
    std::fs::create_dir_all(&side).unwrap();
    let hover = scenario_path("hover.toml");
    let o = quadlab(&["simulate", hover.to_str().unwrap(), "--duration", "0.1", "--csv", csv.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o).1);
    assert!(text(&o).1.contains("blocked.csv.json"), "{}", text(&o).1);
    assert!(!csv.exists(), "the CSV stayed without its sidecar");
    assert!(side.is_dir(), "the folder in the way is left as it was");
}
