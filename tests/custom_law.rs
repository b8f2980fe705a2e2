//! `examples/custom_law` (issue 13 item 4): a law of the user's own, `bl-smc`, registered by
//! another program that then hands over to quadlab's command line (`quadlab::cli::main`). The
//! example's binary is driven as a user would: `controllers` lists it, `compare` flies it,
//! `check` refuses a gain that breaks its declared rule, and the window flies it.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The example's binary. Cargo builds the examples before the integration tests, into
/// `target/<profile>/examples/`, beside this test's `target/<profile>/deps/`; but `cargo test
/// --test custom_law` alone does not, so a binary older than the library's or the example's
/// sources is refused rather than tested.
fn custom_law() -> Command {
    let exe = std::env::current_exe().unwrap();
    let profile_dir = exe.parent().and_then(Path::parent).unwrap();
    let bin = profile_dir.join("examples").join(format!("custom_law{}", std::env::consts::EXE_SUFFIX));
    let build = "`cargo test` builds it; alone, build it first: `cargo build --profile test --example custom_law`";
    let built = std::fs::metadata(&bin).and_then(|m| m.modified());
    let built = built.unwrap_or_else(|_| panic!("the example's binary {} is missing: {build}", bin.display()));
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    if let Some(newer) = newest_source(&root.join("src"))
        .into_iter()
        .chain(newest_source(&root.join("examples/custom_law")))
        .find(|(t, _)| *t > built)
    {
        panic!("the example's binary {} is older than {}: {build}", bin.display(), newer.1.display());
    }
    let mut c = Command::new(bin);
    c.current_dir(root);
    c
}

/// The most recently modified `.rs` file under `dir`, with its time.
fn newest_source(dir: &Path) -> Option<(std::time::SystemTime, PathBuf)> {
    let mut newest: Option<(std::time::SystemTime, PathBuf)> = None;
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        let found = if p.is_dir() {
            newest_source(&p)
        } else if p.extension().is_some_and(|x| x == "rs") {
            Some((std::fs::metadata(&p).and_then(|m| m.modified()).unwrap(), p))
        } else {
            None
        };
        if let Some(f) = found.filter(|f| newest.as_ref().is_none_or(|n| f.0 > n.0)) {
            newest = Some(f);
        }
    }
    newest
}

fn run(c: &mut Command) -> (Output, String, String) {
    let o = c.output().unwrap();
    let (out, err) = (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned());
    (o, out, err)
}

/// A fresh folder under the system's temporary folder.
fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("quadlab-custom-law-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn controllers_lists_bl_smc_with_its_three_parameters() {
    let (o, out, err) = run(custom_law().arg("controllers"));
    assert!(o.status.success(), "{err}");
    let from = out.find("bl-smc").unwrap_or_else(|| panic!("bl-smc is not listed:\n{out}"));
    let rows = &out[from..];
    for (param, unit) in [("lambda", "1/s"), ("k", "m/s² or rad/s²"), ("phi", "m/s or rad/s")] {
        let row = rows.lines().find(|l| l.split_whitespace().next() == Some(param));
        let row = row.unwrap_or_else(|| panic!("no row for {param} under bl-smc:\n{rows}"));
        assert!(row.contains(unit), "{param}'s unit `{unit}`: {row}");
    }
    // The built-ins are still there: the registered law is one more.
    assert!(out.contains("abftsmc") && out.contains("stsmc"), "{out}");
}

#[test]
fn compare_flies_bl_smc_beside_abftsmc_in_paper_scenario_1_and_it_keeps_control() {
    let args = ["compare", "scenarios/paper-scenario-1.toml", "--controllers", "bl-smc,abftsmc", "--duration", "25"];
    let (o, out, err) = run(custom_law().args(args).arg("--json"));
    assert!(o.status.success(), "{err}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    let runs = json["runs"].as_array().unwrap_or_else(|| panic!("no runs: {json}"));
    let bl = runs.iter().find(|r| r["controller"] == "bl-smc").unwrap_or_else(|| panic!("no bl-smc run: {json}"));
    assert_eq!(bl["lost_control"], false, "bl-smc lost control: {bl}");
    let indices = bl["indices"].as_object().unwrap_or_else(|| panic!("no indices: {bl}"));
    let mut numbers = 0;
    for (channel, values) in indices {
        for (index, v) in values.as_object().into_iter().flatten() {
            let v = v.as_f64().unwrap_or_else(|| panic!("bl-smc {channel}.{index} = {v} is not a number"));
            assert!(v.is_finite(), "bl-smc {channel}.{index} = {v}");
            numbers += 1;
        }
    }
    assert!(numbers >= 8, "{bl}");
    // And the tables a user reads: bl-smc's rows beside abftsmc's, its status (the last table's
    // last column) `ok`.
    let (o, out, err) = run(custom_law().args(args));
    assert!(o.status.success(), "{err}");
    let rows: Vec<&str> = out.lines().filter(|l| l.split_whitespace().any(|w| w == "bl-smc")).collect();
    assert!(rows.len() >= 6, "{out}");
    assert!(rows.iter().all(|r| !r.contains("NaN") && !r.contains("inf")), "{rows:#?}");
    let status = rows.last().unwrap();
    assert!(status.trim_start().starts_with("bl-smc") && status.trim_end().ends_with("ok"), "{status}");
    assert!(out.lines().any(|l| l.split_whitespace().any(|w| w == "abftsmc")), "{out}");
}

#[test]
fn check_refuses_a_bl_smc_gain_that_breaks_its_declared_rule() {
    let dir = temp_dir("check");
    let file = dir.join("bad.toml");
    std::fs::write(&file, "name = \"bad phi\"\ncontroller = \"bl-smc\"\n[controllers.bl-smc.phi]\nk = -1\n").unwrap();
    let (o, _, err) = run(custom_law().arg("check").arg(&file));
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("bad.toml"), "names the file: {err}");
    assert!(err.contains("controllers.bl-smc.phi.k"), "names the field: {err}");
    assert!(err.contains("0 < k"), "names the rule: {err}");
    // The same file with a good value passes, and `check` prints the gains it will fly.
    std::fs::write(&file, "name = \"good\"\ncontroller = \"bl-smc\"\n[controllers.bl-smc.phi]\nk = 250\n").unwrap();
    let (o, out, err) = run(custom_law().arg("check").arg(&file));
    assert!(o.status.success(), "{err}");
    assert!(out.contains("bl-smc"), "{out}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The window flies `bl-smc` (named in the scenario), and its screenshot shows the vehicle.
#[cfg(feature = "gui")]
#[test]
fn the_window_flies_bl_smc_and_its_screenshot_shows_the_vehicle() {
    use quadlab::headless::png_file::read_png;
    if std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none() {
        if std::env::var("QUADLAB_SKIP_WINDOW_TESTS").as_deref() == Ok("1") {
            eprintln!("skipped (QUADLAB_SKIP_WINDOW_TESTS=1): no display");
            return;
        }
        panic!("no display for the window test: run it under `xvfb-run -a`, or set QUADLAB_SKIP_WINDOW_TESTS=1");
    }
    let dir = temp_dir("window");
    let scenario = dir.join("bl.toml");
    std::fs::write(&scenario, "name = \"bl-smc in the window\"\ncontroller = \"bl-smc\"\nduration_s = 30\n").unwrap();
    let shot = dir.join("window.png");
    let mut c = custom_law();
    c.env("QUADLAB_CONFIG_DIR", dir.join("config")).arg(&scenario);
    c.args(["--frames", "45", "--size", "1024x640", "--screenshot", shot.to_str().unwrap()]);
    let mut attempt = run(&mut c);
    // Xvfb without -noreset refuses connections just after its last client left: try again.
    for _ in 0..2 {
        if !attempt.2.contains("Failed to open connection to X server") {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(500));
        attempt = run(&mut c);
    }
    let (o, _, err) = attempt;
    assert!(o.status.success(), "{err}");
    assert!(err.contains("under bl-smc"), "the summary names the law flown: {err}");
    let img = read_png(&shot).unwrap();
    // The vehicle (as tests/window.rs): something dark (airframe, blades, thrust arrows) below the caption band and
    // above the key, where the 3D view shows it; the sky and ground are light (healthy rotors
    // are white since issue 16, item 3, so they no longer tell the vehicle from the sky).
    let mut vehicle = 0;
    for y in img.height / 4..img.height * 2 / 3 {
        for x in 300..img.width {
            let p = img.pixel(x, y).unwrap();
            if u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]) < 250 {
                vehicle += 1;
            }
        }
    }
    assert!(vehicle > 500, "no vehicle in the 3D view ({vehicle} dark pixels), see {}", shot.display());
    std::fs::remove_dir_all(&dir).ok();
}
