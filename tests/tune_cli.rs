//! `quadlab tune` on the command line (issue 15, items 3 and 6): each bad input exits 2 naming
//! the file, field and rule, with nothing written; a short tune writes `tuned.toml` (which
//! `compare --gains` accepts), `tune.md` and the cost plot, warning when no case validates.
#![cfg(unix)]
#![allow(clippy::unwrap_used)]

mod common;

use common::outputs::quadlab;
use std::path::Path;

/// One free parameter, one training case of 21 s (the fault at 20 s), no validation.
fn spec(free: &str, extra: &str) -> String {
    format!(
        "controller = \"abftsmc\"\nfree = [{free}]\n{extra}\n[[train]]\nscenario = \"{}/scenarios/paper-scenario-1.toml\"\nduration_s = 21.0\n",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `quadlab tune SPEC --out DIR/out/tuned.toml ARGS`: exit 2, stderr holding each of
/// `wanted`, and nothing written.
#[track_caller]
fn refused(dir: &Path, text: &str, args: &[&str], wanted: &[&str]) {
    let spec = write(dir, "spec.toml", text);
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let tuned = out.join("tuned.toml");
    let o = quadlab(&[&["tune", &spec, "--out", tuned.to_str().unwrap()][..], args].concat());
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{text}: {err}");
    for w in wanted {
        assert!(err.contains(w), "`{w}` not in: {err}");
    }
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 0, "nothing written: {err}");
}

const EPS: &str = "\"controllers.barrier.z.epsilon\"";

#[test]
fn every_bad_input_exits_2_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    refused(d, &spec("", ""), &[], &["spec.toml:2:", "field `free`", "frees no parameter"]);
    let wide = spec(EPS, "[bounds]\n\"controllers.barrier.z.epsilon\" = { min = -1.0, max = 0.5 }");
    refused(d, &wide, &[], &["field `bounds.\"controllers.barrier.z.epsilon\"`", "must satisfy", "epsilon"]);
    refused(d, &spec(EPS, ""), &["--budget", "0"], &["--budget must be at least 1"]);
    let law = spec(EPS, "").replace("\"abftsmc\"", "\"abftsmx\"");
    refused(d, &law, &[], &["field `controller`", "unknown controller `abftsmx`", "the nearest is `abftsmc`"]);
    refused(
        d,
        &spec("\"controllers.barrier.all.epsilom\"", ""),
        &[],
        &["field `free[0]`", "the nearest is `controllers.barrier.all.epsilon`"],
    );
    let unbounded = spec(EPS, "[bounds]\n\"controllers.barrier.z.rho\" = { min = 1.0, max = 2.0 }");
    refused(d, &unbounded, &[], &["bounds `controllers.barrier.z.rho`, which is not free"]);
    let short = spec(EPS, "").replace("duration_s = 21.0", "duration_s = -1.0");
    refused(d, &short, &[], &["field `train[0].duration_s`", "duration_s"]);
    let broken = write(d, "broken.toml", "name = \"x\"\nduration_s = \"long\"\n");
    let bad_case =
        spec(EPS, "").replace(&format!("{}/scenarios/paper-scenario-1.toml", env!("CARGO_MANIFEST_DIR")), &broken);
    refused(d, &bad_case, &[], &["field `train[0].scenario`", "cannot be loaded", "broken.toml"]);
}

#[test]
fn a_short_tune_writes_gains_that_compare_accepts_and_warns_without_validation() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let s = write(d, "spec.toml", &spec(EPS, ""));
    let tuned = d.join("tuned.toml");
    let o = quadlab(&["tune", &s, "--out", tuned.to_str().unwrap(), "--budget", "4", "--jobs", "2"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(err.contains("warning:") && err.contains("nothing checks that the tuned gains generalise"), "{err}");
    assert!(err.contains("best so far"), "a progress line: {err}");
    let toml = std::fs::read_to_string(&tuned).unwrap();
    assert!(toml.contains("[controllers.barrier.z]\nepsilon = "), "{toml}");
    let md = std::fs::read_to_string(d.join("tune.md")).unwrap();
    for w in ["## Cost", "| controllers.barrier.z.epsilon |", "tune-cost.png", "post-fault ITAE", "TV(u_z)/s"] {
        assert!(md.contains(w), "`{w}` not in tune.md");
    }
    assert!(std::fs::read(d.join("tune-cost.png")).unwrap().starts_with(b"\x89PNG"));
    assert!(std::fs::read_to_string(d.join("tune-cost.svg")).unwrap().contains("<svg"));
    let scenario = format!("{}/scenarios/hover.toml", env!("CARGO_MANIFEST_DIR"));
    let gains = format!("tuned={}", tuned.display());
    let c = quadlab(&["compare", &scenario, "--controllers", "abftsmc", "--gains", &gains, "--duration", "0.5"]);
    assert_eq!(c.status.code(), Some(0), "{}", stderr(&c));
}

#[test]
fn sigint_writes_the_best_gains_so_far_and_exits_130() {
    use std::io::Read;
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let s = write(d, "spec.toml", &spec(EPS, ""));
    let tuned = d.join("tuned.toml");
    let mut child = common::outputs::spawn(&["tune", &s, "--out", tuned.to_str().unwrap(), "--budget", "100000"]);
    let mut pipe = child.stderr.take().unwrap();
    let seen = std::sync::Arc::new(std::sync::Mutex::new(String::new()));
    let log = seen.clone();
    let reader = std::thread::Builder::new().name("stderr".into()).spawn(move || {
        let mut buf = [0u8; 256];
        while let Ok(n @ 1..) = pipe.read(&mut buf) {
            log.lock().unwrap().push_str(&String::from_utf8_lossy(&buf[..n]));
        }
    });
    let reader = reader.unwrap();
    common::outputs::wait_for(120, "a progress line", || seen.lock().unwrap().contains("best so far"));
    common::outputs::kill("INT", child.id());
    let status = child.wait().unwrap();
    reader.join().unwrap();
    let err = seen.lock().unwrap().clone();
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(err.contains("the best so far") && err.contains("is written to"), "{err}");
    assert!(std::fs::read_to_string(&tuned).unwrap().contains("[controllers.barrier.z]"));
    assert!(!d.join("tune.md").exists(), "only the gains are written on a signal");
}
