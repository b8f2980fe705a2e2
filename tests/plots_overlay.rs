//! The plots with ghosts (issue 6): every tab overlays one line per vehicle, named by the
//! vehicle's label in a legend; with one vehicle the plots look as they did before ghosts.
#![cfg(feature = "gui")] // the plots (egui): only with the `gui` feature
#![allow(clippy::unwrap_used)]

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use quadlab::sim::channels::Channel;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::control::gains::ControllerGains;
use quadlab::sim::scenario::builtin_default;
use quadlab::sim::simulator::Sim;
use quadlab::ui::plots::{PlotTab, PlotVehicle, plots_ui, vehicle_colour};
use quadlab::view::history::PlotHistory;
use quadlab::view::spectrum::{FullRate, SEGMENT};

/// One vehicle's flight, as the window keeps it.
struct Flown {
    label: String,
    kind: ControllerKind,
    gains: ControllerGains,
    history: PlotHistory,
    full: FullRate,
}

/// What the harness draws: the vehicles and the tab.
struct Plots {
    vehicles: Vec<Flown>,
    tab: PlotTab,
    legends: bool,
}

/// Fly `kind` on the default scenario for 0.5 s (enough for a spectrum segment).
fn fly(kind: ControllerKind) -> Flown {
    let s = builtin_default().unwrap();
    let mut sim = Sim::new(&s, kind).unwrap();
    let (mut history, mut full) = (PlotHistory::default(), FullRate::default());
    for _ in 0..5000 {
        let Some(x) = sim.step() else { break };
        history.push(&x);
        full.push(&x, s.h_s);
    }
    assert!(full.len() >= SEGMENT, "{} samples", full.len());
    Flown { label: kind.name().to_uppercase(), kind, gains: s.gains, history, full }
}

fn harness(kinds: &[ControllerKind]) -> Harness<'static, Plots> {
    let vehicles = kinds.iter().map(|k| fly(*k)).collect();
    // (Frames 1/60 s apart, as a window draws them: two clicks within one step_dt of 0.25 s
    // would not read as a double-click.)
    Harness::builder().with_size(egui::vec2(1300.0, 210.0)).with_step_dt(1.0 / 60.0).build_ui_state(
        |ui, p: &mut Plots| {
            let shown: Vec<PlotVehicle<'_>> = p
                .vehicles
                .iter()
                .enumerate()
                .map(|(i, v)| PlotVehicle {
                    label: &v.label,
                    colour: vehicle_colour(i),
                    history: &v.history,
                    spectrum: &v.full,
                    kind: v.kind,
                    gains: &v.gains,
                    t_bar: [Some(0.1), None, Some(0.2), None],
                    frozen: false,
                })
                .collect();
            plots_ui(ui, p.tab, &shown, None, p.legends);
        },
        Plots { vehicles, tab: PlotTab::Surfaces, legends: true },
    )
}

/// How many legend entries (checkboxes) are named `label`.
fn legend_entries(h: &Harness<'_, Plots>, label: &str) -> usize {
    h.query_all_by_role_and_label(Role::CheckBox, label).count()
}

/// Show `tab` and, for the tabs with a u / Ω choice, each of the two.
fn each_view(h: &mut Harness<'_, Plots>, tab: PlotTab, mut check: impl FnMut(&Harness<'_, Plots>, &str)) {
    h.state_mut().tab = tab;
    h.run();
    check(h, "u");
    if matches!(tab, PlotTab::Inputs | PlotTab::Spectrum) {
        h.get_by_label("Ω").click();
        h.run();
        h.run();
        check(h, "Ω");
        h.get_by_label("u").click();
        h.run();
    }
}

#[test]
fn with_two_vehicles_every_tab_names_both_in_its_legends() {
    let mut h = harness(&[ControllerKind::Abftsmc, ControllerKind::AbftsmcSign]);
    for (tab, name) in PlotTab::ALL {
        each_view(&mut h, tab, |h, view| {
            for label in ["ABFTSMC", "ABFTSMC-SIGN"] {
                let n = legend_entries(h, label);
                // One legend per column: 6 on the tracking tab, 4 elsewhere.
                let columns = if tab == PlotTab::Tracking { 6 } else { 4 };
                assert_eq!(n, columns, "{name} ({view}): {label} in {n} legends");
            }
        });
    }
}

#[test]
fn with_the_legends_off_no_plot_has_one_and_the_lines_are_still_drawn() {
    let mut h = harness(&[ControllerKind::Abftsmc, ControllerKind::AbftsmcSign]);
    h.state_mut().legends = false;
    for (tab, name) in PlotTab::ALL {
        each_view(&mut h, tab, |h, view| {
            for label in ["ABFTSMC", "ABFTSMC-SIGN", "u z", "fault"] {
                assert_eq!(legend_entries(h, label), 0, "{name} ({view}): a legend entry {label}");
            }
        });
    }
    // The plots are still there, titled.
    h.state_mut().tab = PlotTab::Surfaces;
    h.run();
    h.get_by_label_contains("δ z");
}

#[test]
fn six_vehicles_all_show_and_the_fixed_gain_methods_are_noted_on_the_gains_tab() {
    let mut h = harness(&ControllerKind::ALL);
    for (tab, name) in PlotTab::ALL {
        each_view(&mut h, tab, |h, view| {
            for k in ControllerKind::ALL {
                let label = k.name().to_uppercase();
                let n = legend_entries(h, &label);
                let expected = match (tab, k) {
                    // No adaptive gain to overlay; no surface for PID.
                    (PlotTab::Gains, ControllerKind::Ftsmc | ControllerKind::Pid) => 0,
                    (PlotTab::Surfaces, ControllerKind::Pid) => 0,
                    (PlotTab::Tracking, _) => 6,
                    _ => 4,
                };
                assert_eq!(n, expected, "{name} ({view}): {label} in {n} legends");
            }
        });
    }
    h.state_mut().tab = PlotTab::Gains;
    h.run();
    assert_eq!(h.get_all_by_label_contains("fixed gains: FTSMC, PID").count(), 4);
    h.state_mut().tab = PlotTab::Surfaces;
    h.run();
    assert_eq!(h.get_all_by_label_contains("PID: no surface").count(), 4);
}

#[test]
fn with_one_vehicle_the_plots_keep_their_channel_legends_and_no_vehicle_legend() {
    let mut h = harness(&[ControllerKind::Abftsmc]);
    for (tab, _) in PlotTab::ALL {
        h.state_mut().tab = tab;
        h.run();
        assert_eq!(legend_entries(&h, "ABFTSMC"), 0, "{tab:?}");
    }
    h.state_mut().tab = PlotTab::Gains;
    h.run();
    for c in Channel::ALL {
        assert_eq!(legend_entries(&h, &format!("gain {}", c.name())), 1, "gain {}", c.name());
    }
    h.state_mut().tab = PlotTab::Inputs;
    h.run();
    for (a, b) in [("u z", "Ω1 (rad/s)"), ("u psi", "Ω4 (rad/s)")] {
        assert_eq!((legend_entries(&h, a), legend_entries(&h, b)), (1, 1), "{a}, {b}");
    }
    h.state_mut().tab = PlotTab::Spectrum;
    h.run();
    assert_eq!((legend_entries(&h, "u z"), legend_entries(&h, "Ω1")), (1, 1));
    h.state_mut().tab = PlotTab::Surfaces;
    h.run();
    // The title shows its head (a short line, never wrapped or cut), the whole text on hover.
    let title = h.get_by_label_contains("δ z: barrier ±ε = ±");
    assert!(title.rect().height() < 25.0, "one line: {:?}", title.rect());
}

#[test]
fn differing_barriers_are_drawn_per_vehicle_and_shared_ones_once() {
    let mut h = harness(&[ControllerKind::Abftsmc, ControllerKind::AbftsmcSign]);
    h.run();
    assert_eq!(h.get_all_by_label_contains("barrier ±ε = ±").count(), 4);
    h.state_mut().vehicles[1].gains.barrier.get_mut(Channel::Phi).epsilon *= 2.0;
    h.run();
    // φ's column now names each vehicle's band; the other channels still share theirs.
    h.get_by_label_contains("δ phi: each one's ±ε");
    assert_eq!(h.get_all_by_label_contains("barrier ±ε = ±").count(), 3);
    assert_eq!(legend_entries(&h, "ABFTSMC-SIGN"), 4);
}

/// A double-click at `at`: two presses and releases in one frame apart.
fn double_click(h: &mut Harness<'_, Plots>, at: egui::Pos2) {
    // Half a second after any earlier click: a third click in a row is not a double-click.
    for _ in 0..30 {
        h.step();
    }
    h.hover_at(at);
    h.run();
    for _ in 0..2 {
        for pressed in [true, false] {
            h.event(egui::Event::PointerButton {
                pos: at,
                button: egui::PointerButton::Primary,
                pressed,
                modifiers: egui::Modifiers::NONE,
            });
        }
        h.step();
    }
    // Away, so that the hover read-out (a label naming the plot) is gone.
    h.hover_at(egui::pos2(2.0, 2.0));
    h.run();
}

#[test]
fn with_the_legends_off_one_key_row_above_the_plots_names_each_vehicle_and_mark_once() {
    let mut h = harness(&[ControllerKind::Abftsmc, ControllerKind::AbftsmcSign]);
    h.state_mut().legends = false;
    h.run();
    let plots_top = h.get_by_label_contains("δ z").rect().top();
    for name in ["ABFTSMC", "ABFTSMC-SIGN", "±ε barrier", "±ζε boundary layer"] {
        let found: Vec<_> = h.query_all_by_label(name).collect();
        assert_eq!(found.len(), 1, "{name}: {} labels", found.len());
        // Outside the data: above every plot's title.
        assert!(found[0].rect().bottom() <= plots_top + 1.0, "{name} is not above the plots");
    }
    // Alone, the channels of a shared plot are named in the row.
    let mut one = harness(&[ControllerKind::Abftsmc]);
    one.state_mut().legends = false;
    one.state_mut().tab = PlotTab::Gains;
    one.run();
    for c in Channel::ALL {
        assert_eq!(one.query_all_by_label(&format!("Q̂ {}", c.name())).count(), 1, "{}", c.name());
    }
}

#[test]
fn a_double_click_enlarges_a_plot_over_the_whole_area_and_another_brings_the_row_back() {
    let mut h = harness(&[ControllerKind::Abftsmc]);
    h.state_mut().legends = false;
    h.run();
    assert!(h.query_by_label_contains("δ z").is_some() && h.query_by_label_contains("δ psi").is_some());
    let title = h.get_by_label_contains("δ phi").rect();
    // Inside δ φ's plot, below its title.
    let at = egui::pos2(title.left() + 120.0, title.bottom() + 60.0);
    double_click(&mut h, at);
    assert!(h.query_by_label_contains("δ z").is_none(), "δ z still shown beside the enlarged plot");
    let big = h.get_by_label_contains("δ phi").rect();
    assert!(big.left() < title.left() - 100.0, "not enlarged: {big:?} (was {title:?})");
    double_click(&mut h, at);
    assert!(h.query_by_label_contains("δ z").is_some() && h.query_by_label_contains("δ psi").is_some());
}

#[test]
fn a_frozen_run_is_drawn_white_under_the_live_vehicle() {
    let s = builtin_default().unwrap();
    let mut view = quadlab::view::LiveView::new(&s, ControllerKind::Abftsmc);
    let mut sim = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
    for _ in 0..2000 {
        let x = sim.step().unwrap();
        view.observe(&x);
    }
    view.freeze();
    let vehicles = quadlab::ui::plots::plot_vehicles(&view);
    assert_eq!(vehicles.len(), 2);
    // After the live vehicle (drawn last, on top), white.
    assert!(!vehicles[0].frozen && vehicles[1].frozen, "{:?}", vehicles.iter().map(|v| v.frozen).collect::<Vec<_>>());
    assert_eq!(vehicles[1].colour, egui::Color32::WHITE);
    assert!(vehicles[1].label.contains("frozen at 0.2 s"), "{}", vehicles[1].label);
}
