//! The window's layout at presentation sizes (issue 16, item 1) under egui_kittest: the whole
//! UI (after two seconds of flight, the panels full) at 1280x720 and 1920x1080 pixels, at UI
//! scales 1, 1.5 and 2, pushes no widget off the window's right edge and lets nothing of the
//! side panel run past its own edge; presentation mode folds the side panel away and gives
//! the plots the larger share.
#![cfg(feature = "gui")] // the panels (egui): only with the `gui` feature
#![allow(clippy::unwrap_used)]

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable, by};
use quadlab::runtime::Speed;
use quadlab::sim::scenario::{Scenario, builtin_default};
use quadlab::sim::simulator::Sim;
use quadlab::ui::layout::SIDE_PANEL_WIDTH;
use quadlab::ui::{AppView, UiOutput, UiState, app_ui};
use quadlab::view::{LiveView, RunState};

struct App {
    ui: UiState,
    scenario: Scenario,
    view: LiveView,
    run: RunState,
    out: Option<UiOutput>,
}

/// Paper scenario 1 flown for 2 s, its view fed as the window feeds it.
fn flown(present: bool) -> App {
    let scenario = builtin_default().unwrap();
    let mut sim = Sim::new(&scenario, scenario.controller).unwrap();
    let mut view = LiveView::new(&scenario, scenario.controller);
    let mut last = None;
    for _ in 0..20_000 {
        let s = sim.step().unwrap();
        view.observe(&s);
        last = Some(s);
    }
    let run = RunState {
        sample: last,
        time_s: 2.0,
        report: sim.report(),
        status: sim.status(),
        paused: false,
        speed: Speed::Factor(1.0),
        real_time_factor: 1.0,
        dropped_batches: 0,
        ghosts: Vec::new(),
    };
    let mut ui = UiState::for_scenario(&scenario);
    ui.present = present;
    App { ui, scenario, view, run, out: None }
}

fn harness(px: (f32, f32), scale: f32, present: bool) -> Harness<'static, App> {
    // The window's egui draws at pixels_per_point = scale (the zoom factor on a 1x display).
    Harness::builder().with_size(egui::vec2(px.0 / scale, px.1 / scale)).with_pixels_per_point(scale).build_ui_state(
        |ui, a: &mut App| {
            let vehicles = quadlab::ui::plots::plot_vehicles(&a.view);
            let view = AppView {
                run: &a.run,
                vehicles: &vehicles,
                scenario: &a.scenario,
                fps: 60.0,
                panels_prefilled: false,
                lesson: None,
                lesson_names: &[],
            };
            a.out = Some(app_ui(ui, &mut a.ui, &view));
        },
        flown(present),
    )
}

#[test]
fn no_widget_leaves_the_window_or_the_side_panel_at_presentation_sizes() {
    for px in [(1280.0, 720.0), (1920.0, 1080.0)] {
        for scale in [1.0, 1.5, 2.0] {
            let mut h = harness(px, scale, false);
            h.run();
            let width = px.0 / scale;
            // The side panel's right edge: where the area left for the 3D view begins.
            let edge = h.state().out.as_ref().unwrap().scene_rect.unwrap().min.x;
            let mut bad = Vec::new();
            for node in h.query_all(by()) {
                // In points, from the node's pixel box (a node without one is not drawn).
                let Some(b) = node.accesskit_node().bounding_box() else { continue };
                let p = |v: f64| v as f32 / scale;
                let r = egui::Rect::from_min_max(egui::pos2(p(b.x0), p(b.y0)), egui::pos2(p(b.x1), p(b.y1)));
                let name = format!("{:?} {:?}", node.accesskit_node().role(), node.accesskit_node().label());
                let role = node.accesskit_node().role();
                if r.width() <= 0.0 || r.max.y <= 0.0 || role == egui::accesskit::Role::Splitter {
                    continue;
                }
                if r.max.x > width + 0.5 {
                    bad.push(format!("{name} ends at x = {} beyond the window's {width}", r.max.x));
                }
                // A widget that starts in the side panel ends in it (not clipped at its edge).
                if r.min.x < edge - 1.0 && r.max.x > edge + 0.5 && r.max.y < px.1 / scale {
                    bad.push(format!("{name} runs past the side panel's edge at {edge} ({r:?})"));
                }
            }
            assert!(bad.is_empty(), "{px:?} at scale {scale}:\n{}", bad.join("\n"));
        }
    }
}

#[test]
fn presentation_mode_folds_the_side_panel_and_gives_the_plots_the_larger_share() {
    let mut h = harness((1280.0, 720.0), 1.5, true);
    h.run();
    let scene = h.state().out.as_ref().unwrap().scene_rect.unwrap();
    assert!(scene.min.x < 20.0, "the 3D view starts at the left edge (the harness' margin aside): {scene:?}");
    assert!(h.query_by_label("gains").is_none(), "the side panel's sections are folded away");
    h.get_by_label_contains("presentation mode: p to leave");
    let mut normal = harness((1280.0, 720.0), 1.5, false);
    normal.run();
    let normal_scene = normal.state().out.as_ref().unwrap().scene_rect.unwrap();
    assert!(normal_scene.min.x >= SIDE_PANEL_WIDTH - 1.0, "{normal_scene:?}");
    let height = 720.0 / 1.5;
    let share = quadlab::ui::layout::PRESENT_PLOT_SHARE;
    assert!(scene.max.y <= (1.0 - share) * height + 10.0, "the plots take {share} of the height: {scene:?}");
}
