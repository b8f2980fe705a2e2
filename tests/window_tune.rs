//! The tune panel in the real window (issue 15, item 4; under Xvfb): a script ticks ε, starts a
//! search, waits for it, flies the result as a ghost and applies it, then saves the session log.
//! The log holds the ghost and the applied gains, and those are what the library's search finds
//! on the same case (the window's seed, its thread count not mattering): the panel tunes what
//! `quadlab tune` would. The run is 30 s long, so that it is still flying when the result is
//! applied (an edit after a run's end is not logged).
#![cfg(feature = "gui")] // the window: only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::frames::assert_not_blank;
use common::window::{Run, have_display, window};
use quadlab::headless::png_file::read_png;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::simulator::Edit;
use quadlab::tune::cost::train_baselines;
use quadlab::tune::optimise::{Options, optimise};
use quadlab::tune::window::{window_spec, with_values};
use std::sync::atomic::AtomicBool;

const SCENARIO: &str = "name = \"tune-me\"\ncontroller = \"abftsmc\"\nduration_s = 30\n";
const ENTRY: &str = "controllers.barrier.all.epsilon";
const BUDGET: usize = 8;

#[test]
fn a_scripted_tune_flies_its_result_as_a_ghost_applies_it_and_logs_both() {
    if !have_display() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (scenario, script, log, shot) = (
        tmp.path().join("tune-me.toml"),
        tmp.path().join("script.toml"),
        tmp.path().join("session.toml"),
        tmp.path().join("tune.png"),
    );
    std::fs::write(&scenario, SCENARIO).unwrap();
    std::fs::write(
        &script,
        format!(
            "[[command]]\nt = 0.0\naction = \"tune\"\nvalue = \"{ENTRY}\"\nbudget = {BUDGET}\n\
             [[command]]\nt = 0.0\naction = \"tune_ghost\"\n\
             [[command]]\nt = 0.0\naction = \"tune_apply\"\n\
             [[command]]\nt = 0.0\naction = \"save_log\"\nvalue = \"{}\"\n",
            log.display()
        ),
    )
    .unwrap();
    // A started tune opens the panel's tune section: the screenshot shows its result.
    let o = window(tmp.path())
        .args([scenario.to_str().unwrap(), "--frames", "240", "--size", "1280x800"])
        .args(["--script", script.to_str().unwrap(), "--screenshot", shot.to_str().unwrap()])
        .run();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("session log:"), "the log was never saved (the tune did not end in 240 frames?): {err}");
    assert_not_blank(&read_png(&shot).unwrap());
    if let Ok(keep) = std::env::var("QUADLAB_KEEP_SHOT") {
        std::fs::copy(&shot, keep).unwrap();
    }

    // What the library finds on the same case, from the same gains.
    let s = quadlab::files::load_scenario(&scenario).unwrap();
    let spec = window_spec(&s, &s.gains, ControllerKind::Abftsmc, &[ENTRY.into()]).unwrap();
    let (train, start_cost) = train_baselines(&spec).unwrap();
    let opts = Options { budget: BUDGET, jobs: 1, seed: quadlab::app::tune_job::SEED };
    let o = optimise(&spec, &train, start_cost, opts, &AtomicBool::new(false), &mut |_, _| {}).unwrap();
    let expected = with_values(&spec, &s.gains, &o.tuned);
    assert_ne!(expected, s.gains, "8 candidates found nothing better: the test shows nothing");

    let session = quadlab::files::load_session(&log).unwrap();
    let applied: Vec<_> = session
        .edits
        .iter()
        .filter_map(|e| match &e.edit {
            Edit::Gains(g) => Some(g.gains()),
            _ => None,
        })
        .collect();
    assert_eq!(applied, [expected], "the applied edit is the search's result");
    assert_eq!(session.ghosts.len(), 1, "{:?}", session.ghosts);
    assert_eq!(session.ghosts[0].controller, ControllerKind::Abftsmc);
    assert_eq!(session.ghosts[0].gains, Some(expected), "the ghost flies the tuned gains");
}
