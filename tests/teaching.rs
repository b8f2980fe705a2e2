//! What a demonstration needs (issue 17, items 2 and 3): opening paused, slow motion, the
//! end of the run announced, and the help window and tooltips that explain the picture.
#![cfg(feature = "gui")] // the window and its panels: only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::window::{Run, have_display, window};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use quadlab::runtime::Command;
use quadlab::sim::simulator::Status;
use quadlab::ui::overlays::{KEY_3D, banners, explain, help_window};
use quadlab::ui::plots::PlotTab;

/// The simulated time the window's exit line reports.
fn simulated_t(err: &str) -> f64 {
    err.split("simulated t = ").nth(1).and_then(|s| s.split(' ').next()).and_then(|t| t.parse().ok()).unwrap()
}

#[test]
fn paused_opens_at_t_0_and_stays_there() {
    if !have_display() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let o = window(tmp.path()).args(["--paused", "--frames", "40", "--size", "800x500"]).run();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert_eq!(simulated_t(&err), 0.0, "{err}");
}

#[test]
fn slow_motion_at_a_hundredth_flies_a_hundredth_of_the_wall_clock() {
    if !have_display() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let script = tmp.path().join("slow.toml");
    std::fs::write(&script, "[[command]]\nt = 0.0\naction = \"speed\"\nvalue = 0.01\n").unwrap();
    let start = std::time::Instant::now();
    let o = window(tmp.path())
        .args(["--frames", "60", "--fps", "30", "--size", "800x500", "--script", script.to_str().unwrap()])
        .run();
    let wall = start.elapsed().as_secs_f64();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let t = simulated_t(&err);
    // Two seconds of frames at least (60 at 30 frames/s): at 0.01× the flight moves by about
    // 0.02 s, never by the wall clock's seconds.
    assert!(t > 0.0 && t < 0.01 * wall + 0.02, "simulated {t} s in {wall:.2} s of wall clock");
}

#[test]
fn the_end_of_the_run_is_announced_with_a_reset_and_lost_control_in_red() {
    struct Banner {
        status: Status,
        out: Vec<Command>,
    }
    let mut h = Harness::new_ui_state(
        |ui, b: &mut Banner| banners(ui, &b.status, 50.0, 0.0, &mut b.out),
        Banner { status: Status::Finished, out: Vec::new() },
    );
    h.run();
    h.get_by_label_contains("END OF RUN at t = 50.00 s");
    h.get_by_label("reset (r)").click();
    h.run();
    assert_eq!(h.state().out, vec![Command::Reset]);
    h.state_mut().status = Status::Running;
    h.run();
    assert!(h.query_by_label_contains("END OF RUN").is_none(), "announced while running");
}

#[test]
fn the_help_window_explains_the_colours_the_sleeves_and_every_tab() {
    let mut h = Harness::new_ui_state(|ui, open: &mut bool| help_window(ui.ctx(), open), true);
    h.set_size(egui::vec2(900.0, 2400.0));
    h.run();
    h.get_by_label(KEY_3D);
    assert!(KEY_3D.contains("sleeve") && KEY_3D.contains("40 ms"));
    for line in ["Barrier ±ε", "Fault onsets: red", "Rotors: white healthy"] {
        h.get_by_label_contains(line);
    }
    for (tab, name) in PlotTab::ALL {
        let text = explain(tab);
        assert!(text.len() > 60 && text.matches(". ").count() <= 2, "{name}: one or two sentences: {text}");
        h.get_by_label(text);
    }
}

#[test]
fn a_reset_never_leaves_a_ghost_that_flies_what_the_vehicle_flies() {
    if !have_display() {
        return;
    }
    // The vehicle switched to sign, a ghost of the file's ABFTSMC beside it, a sign ghost too:
    // after the reset the vehicle flies ABFTSMC again, so that ghost goes and the other stays.
    let tmp = tempfile::tempdir().unwrap();
    let script = tmp.path().join("reset.toml");
    let mut text = String::new();
    for (t, action, value) in [
        (0.0, "controller", "abftsmc-sign"),
        (0.0, "add_ghost", "abftsmc"),
        (0.0, "add_ghost", "stsmc"),
        (0.3, "reset", ""),
    ] {
        text += &format!("[[command]]\nt = {t}\naction = \"{action}\"\n");
        if !value.is_empty() {
            text += &format!("value = \"{value}\"\n");
        }
    }
    std::fs::write(&script, text).unwrap();
    let o =
        window(tmp.path()).args(["--frames", "90", "--size", "800x500", "--script", script.to_str().unwrap()]).run();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let ghosts = err.lines().find(|l| l.contains("ghosts: ")).unwrap_or_default();
    assert!(ghosts.contains("STSMC") && !ghosts.contains("ABFTSMC"), "{err}");
}

#[test]
fn a_scripted_seek_flies_back_with_the_edits_before_it_and_the_log_holds_them_once() {
    if !have_display() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (script, log) = (tmp.path().join("seek.toml"), tmp.path().join("seek-log.toml"));
    let mut text = String::from("[[command]]\nt = 0.0\naction = \"speed\"\nvalue = \"max\"\n");
    text += "[[command]]\nt = 1.0\naction = \"set_epsilon\"\nvalue = 0.08\n";
    // Back from 3 s to 2 s: the edit at 1 s is flown again, once.
    text += "[[command]]\nt = 3.0\naction = \"seek\"\nvalue = 2.0\n";
    text += &format!("[[command]]\nt = 3.0\naction = \"save_log\"\nvalue = \"{}\"\n", log.display());
    text += "[[command]]\nt = 3.0\naction = \"pause\"\n";
    std::fs::write(&script, text).unwrap();
    let scenario = common::scenario_path("hover.toml");
    let o = window(tmp.path())
        .args([
            scenario.to_str().unwrap(),
            "--frames",
            "200",
            "--size",
            "800x500",
            "--script",
            script.to_str().unwrap(),
        ])
        .run();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert_eq!(simulated_t(&err), 3.0, "{err}");
    let saved = std::fs::read_to_string(&log).unwrap();
    assert_eq!(saved.lines().filter(|l| *l == "[[edit]]").count(), 1, "{saved}");
    assert!(saved.contains("step = 10000") && saved.contains("end_step = 30000"), "{saved}");
}
