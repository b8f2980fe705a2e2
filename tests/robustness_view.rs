//! The robustness view (issue 14, item 5) under egui_kittest: a small finished sweep (2 × 2
//! cells, 2 controllers: `common::small_sweep`), flown through the library, is drawn as a map of its cells, and a click on a cell returns the
//! commands that fly it: the ghosts flying removed, the cell's scenario loaded under the chosen
//! controller, the sweep's other controller added as a ghost; an invalid cell loads nothing.
#![cfg(feature = "gui")] // the panels (egui): only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::small_sweep::{finished_sweep, spec};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use quadlab::app::robustness::{is_sweep_dir, open_sweep};
use quadlab::runtime::Command;
use quadlab::sim::control::ControllerKind;
use quadlab::ui::robustness::map::{MAP_LABEL, plot_rect};
use quadlab::ui::robustness::model::CellStatus;
use quadlab::ui::robustness::{RobustState, map_panel_ui};
use std::path::Path;

struct View {
    state: RobustState,
    flying: Vec<u32>,
    out: Vec<Command>,
}

/// Both tests share one sweep (a debug build flies it in seconds, not instantly).
fn sweep_dir() -> &'static Path {
    static DIR: std::sync::OnceLock<tempfile::TempDir> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let tmp = tempfile::tempdir().unwrap();
        finished_sweep(tmp.path());
        tmp
    })
    .path()
}

fn harness() -> Harness<'static, View> {
    let dir = sweep_dir();
    assert!(is_sweep_dir(dir));
    let mut state = RobustState::default();
    state.show(open_sweep(dir).unwrap());
    let mut h = Harness::builder().with_size(egui::vec2(700.0, 520.0)).build_ui_state(
        |ui, v: &mut View| {
            let c = map_panel_ui(ui, &mut v.state, &v.flying);
            v.out.extend(c);
        },
        View { state, flying: vec![7, 9], out: Vec::new() },
    );
    h.run();
    h
}

/// The centre of grid cell (`ix`, `iy`) of a 2 × 2 map (x: the first axis, y: the second,
/// upwards).
fn cell_centre(h: &Harness<'_, View>, ix: usize, iy: usize) -> egui::Pos2 {
    let plot = plot_rect(h.get_by_label(MAP_LABEL).rect());
    let (w, hh) = (plot.width() / 2.0, plot.height() / 2.0);
    egui::pos2(plot.left() + (ix as f32 + 0.5) * w, plot.bottom() - (iy as f32 + 0.5) * hh)
}

fn click(h: &mut Harness<'_, View>, at: egui::Pos2) {
    h.hover_at(at);
    h.run();
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
    }
    h.run();
}

#[test]
fn the_view_maps_a_finished_sweep_with_its_statuses_and_index() {
    let mut h = harness();
    let map = h.state().state.map.clone().unwrap();
    assert_eq!(map.controllers, ["abftsmc", "asmc"]);
    assert_eq!(map.keys, ["faults[0].amplitude", "uncertainty.mass_scale"]);
    let status = |c: usize, cell: u64| map.row(c, cell).unwrap().status;
    assert_eq!((status(0, 0), status(0, 1), status(0, 2)), (CellStatus::Ok, CellStatus::Invalid, CellStatus::Ok));
    assert_eq!(status(1, 2), CellStatus::Lost, "asmc loses control under the 0.95 loss");
    assert!(map.row(1, 2).unwrap().t_fail_s.is_some_and(|t| t > 20.0));
    // The spec's index is shown first; the map and its key are drawn (the axes are painted).
    assert_eq!(map.columns[h.state().state.column], "post_itae_z");
    h.get_by_label(MAP_LABEL);
    h.get_by_label("lost");
    h.get_by_label("invalid");
    // Hovering a cell shows its row.
    h.hover_at(cell_centre(&h, 1, 0));
    h.run();
    h.get_by_label_contains("status: ok");
    h.get_by_label_contains("uncertainty.mass_scale = 1.0");
    assert!(h.state().out.is_empty(), "hovering sends nothing");
}

#[test]
fn a_click_on_a_cell_flies_it_with_the_other_controller_as_a_ghost() {
    let mut h = harness();
    // asmc's map: cell 2 (amplitude 0.95, mass 1.0) is where it loses control.
    h.state_mut().state.controller = 1;
    h.run();
    let at = cell_centre(&h, 1, 0);
    click(&mut h, at);
    let out = std::mem::take(&mut h.state_mut().out);
    assert_eq!(out.len(), 4, "{out:?}");
    assert_eq!((&out[0], &out[1]), (&Command::RemoveGhost(7), &Command::RemoveGhost(9)));
    let Command::Load(s) = &out[2] else { panic!("{:?}", out[2]) };
    let expected = quadlab::sweep::cell(&spec(), 2).scenario.unwrap();
    assert_eq!(s.controller, ControllerKind::Asmc);
    assert_eq!((s.faults.clone(), s.uncertainty, s.duration_s), (expected.faults, expected.uncertainty, 21.0));
    assert!(s.name.ends_with("sweep cell 2"), "{}", s.name);
    let Command::AddGhost(g) = &out[3] else { panic!("{:?}", out[3]) };
    assert_eq!((g.controller, g.gains), (ControllerKind::Abftsmc, None), "the scenario's gains, named plainly");
    // An invalid cell (mass 500) loads nothing and says the rule.
    let at = cell_centre(&h, 1, 1);
    click(&mut h, at);
    assert!(h.state().out.is_empty(), "{:?}", h.state().out);
    let m = h.state().state.message.clone().unwrap();
    assert!(m.contains("invalid") && m.contains("uncertainty.mass_scale"), "{m}");
}

/// The window's background sweep: it flies into its directory while the caller goes on, says
/// its progress, and ends with the directory; a cancelled one leaves a directory that a second
/// start resumes to the same bytes.
#[test]
fn a_background_sweep_reports_progress_and_a_cancelled_one_resumes() {
    use quadlab::app::sweep_job::{Poll, SweepJob};
    let tmp = tempfile::tempdir().unwrap();
    let spec = tmp.path().join("grid.toml");
    std::fs::write(&spec, common::small_sweep::SPEC).unwrap();
    let wait = |job: &mut SweepJob| {
        let start = std::time::Instant::now();
        loop {
            match job.poll() {
                Poll::Ended(r) => return r,
                Poll::Running(p) => assert!(p.done <= p.total && p.total == 4, "{p:?}"),
                Poll::Idle => panic!("the job vanished"),
            }
            assert!(start.elapsed().as_secs() < 300, "the sweep did not end");
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
    };
    let mut job = SweepJob::default();
    let out = tmp.path().join("cancelled");
    job.start(&spec, &out).unwrap();
    job.cancel();
    let e = wait(&mut job).unwrap_err();
    assert!(e.contains("cancelled after") && e.contains("start again to resume"), "{e}");
    assert!(matches!(job.poll(), Poll::Idle));
    job.start(&spec, &out).unwrap();
    assert_eq!(wait(&mut job).unwrap(), out);
    let read = |p: &Path| std::fs::read_to_string(p.join("results.csv")).unwrap();
    assert_eq!(read(&out), read(sweep_dir()), "the resumed sweep has the uninterrupted bytes");
    // A spec that cannot be read is said at once, and nothing runs.
    let e = job.start(&tmp.path().join("none.toml"), &out).unwrap_err();
    assert!(e.contains("none.toml"), "{e}");
    assert!(matches!(job.poll(), Poll::Idle));
}

/// The map's arithmetic: a grid's cell is the mixed-radix number of its position (the last axis
/// fastest, as the sweep counts), and the colour scale is logarithmic over the positive values.
#[test]
fn grid_cells_count_the_last_axis_fastest_and_the_colour_scale_is_logarithmic() {
    use quadlab::ui::robustness::map::{LogScale, ramp};
    use quadlab::ui::robustness::model::grid_cell;
    // A 4 × 3 grid: the third value of the first axis and the second of the last is cell 7.
    assert_eq!(grid_cell(&[4, 3], &[2, 1]), 7);
    assert_eq!(grid_cell(&[5], &[4]), 4);
    let s = LogScale::of([0.01, 1.0, -1.0, 0.0, f64::NAN].into_iter()).unwrap();
    assert_eq!((s.lo, s.hi), (-2.0, 0.0));
    assert_eq!((s.fraction(0.1), s.fraction(0.01), s.fraction(100.0)), (0.5, 0.0, 1.0));
    assert!(LogScale::of([0.0, -2.0].into_iter()).is_none());
    assert_ne!(ramp(0.0), ramp(1.0));
}
