//! How a tab's plots share the plot area (issue 16, item 2): side by side in columns, or the
//! one a double-click enlarged over the whole area (double-click again to go back); and the
//! key row above them, outside the data, that names what the colours and marks are when the
//! in-plot legends are off.

use egui::{Color32, Ui};

use super::{BARRIER, CHANNEL_COLOURS, EDIT, FAULT, Look, Marks, PlotTab, PlotVehicle, T_BAR, ZETA_EPSILON};
use crate::sim::channels::Channel;

/// The egui memory key of the plot a double-click enlarged on the tab laid out as `key`.
fn enlarged_id(key: &str) -> egui::Id {
    egui::Id::unique(("enlarged plot", key))
}

/// The egui memory key [`super::show_plot`] sets when its plot is double-clicked.
pub(super) fn double_clicked_id() -> egui::Id {
    egui::Id::unique("plot double-clicked")
}

/// Whether the plot just drawn was double-clicked (the flag is taken).
fn take_double_click(ui: &Ui) -> bool {
    ui.ctx().data_mut(|d| d.remove_temp::<bool>(double_clicked_id())).unwrap_or(false)
}

/// The plot of `key` enlarged over the whole area, if one is.
pub fn enlarged(ctx: &egui::Context, key: &str) -> Option<usize> {
    ctx.data(|d| d.get_temp::<usize>(enlarged_id(key)))
}

/// Draw `n` plots side by side with `column(ui, j)`, or only the one a double-click enlarged,
/// over the whole width; a double-click on a plot enlarges it, on the enlarged one goes back.
/// `key` names the layout (a tab, alone or overlaid): each remembers its own.
pub(super) fn plot_columns(ui: &mut Ui, key: &str, n: usize, mut column: impl FnMut(&mut Ui, usize)) {
    let big = enlarged(ui.ctx(), key).filter(|j| *j < n);
    let mut clicked = None;
    match big {
        Some(j) => {
            column(ui, j);
            if take_double_click(ui) {
                clicked = Some(j);
            }
        }
        None => ui.columns(n, |cols| {
            for (j, col) in cols.iter_mut().enumerate() {
                column(col, j);
                if take_double_click(col) {
                    clicked = Some(j);
                }
            }
        }),
    }
    if let Some(j) = clicked {
        let id = enlarged_id(key);
        ui.ctx().data_mut(|d| {
            if big.is_some() {
                d.remove_temp::<usize>(id);
            } else {
                d.insert_temp(id, j);
            }
        });
    }
}

/// One entry of the key row.
struct Entry {
    colour: Color32,
    name: String,
    dashed: bool,
}

/// The key row over `tab`'s plots: the vehicles (overlaid) or the channels (alone, where one
/// plot holds all four), then the marks the tab draws: desired, ±ε, ±ζε, t̄, fault onsets
/// and edits where there are any; one line high, or more where it wraps.
pub(super) fn key_row(ui: &mut Ui, tab: PlotTab, look: Look, vehicles: &[PlotVehicle<'_>], marks: &Marks, hint: bool) {
    let entry = |colour, name: &str, dashed| Entry { colour, name: name.to_string(), dashed };
    let mut entries: Vec<Entry> = Vec::new();
    if !look.alone {
        entries.extend(vehicles.iter().map(|v| entry(v.colour, v.label, false)));
    } else if matches!(tab, PlotTab::Gains | PlotTab::Inputs | PlotTab::Spectrum) {
        for (j, c) in Channel::ALL.into_iter().enumerate() {
            let name = match tab {
                PlotTab::Gains => format!("Q̂ {}", c.name()),
                _ => format!("u {} · Ω{}", c.name(), j + 1),
            };
            entries.push(entry(CHANNEL_COLOURS[j], &name, false));
        }
    }
    match tab {
        PlotTab::Surfaces => {
            entries.push(entry(BARRIER, "±ε barrier", false));
            entries.push(entry(ZETA_EPSILON, "±ζε boundary layer", true));
            entries.push(entry(if look.alone { T_BAR } else { Color32::GRAY }, "t-bar", true));
        }
        PlotTab::Gains => entries.push(entry(T_BAR, "t-bar", true)),
        PlotTab::Tracking => {
            let desired = super::colour(crate::colours::DESIRED.dark);
            let (colour, dashed) = if look.alone { (desired, false) } else { (ui.visuals().text_color(), true) };
            entries.push(entry(colour, "desired", dashed));
        }
        PlotTab::Portrait => {
            entries.push(entry(Color32::GRAY, "δ = 0", false));
            entries.push(entry(BARRIER, "δ = ±ε", false));
        }
        PlotTab::Inputs | PlotTab::Spectrum => {}
    }
    if tab != PlotTab::Spectrum && tab != PlotTab::Portrait {
        if !marks.faults.is_empty() {
            entries.push(entry(FAULT, "fault onset", false));
        }
        if !marks.edits.is_empty() {
            entries.push(entry(EDIT, "switch or edit", true));
        }
    }
    // (Wrapped where many ghosts fly: the plots below take what height is left.)
    ui.horizontal_wrapped(|ui| {
        ui.set_min_height(super::LABEL_H);
        for e in &entries {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(18.0, 10.0), egui::Sense::hover());
            let (a, b) = (rect.left_center(), rect.right_center());
            let stroke = egui::Stroke::new(2.5, e.colour);
            if e.dashed {
                ui.painter().extend(egui::Shape::dashed_line(&[a, b], stroke, 4.0, 3.0));
            } else {
                ui.painter().line_segment([a, b], stroke);
            }
            ui.label(&e.name);
            ui.add_space(6.0);
        }
        if hint {
            ui.weak("· double-click a plot to enlarge it").on_hover_text("double-click it again to go back");
        }
    });
}
