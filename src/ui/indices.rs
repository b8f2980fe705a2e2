//! The indices section of the side panel: the running IAE, ISE and ITAE per output and
//! TV(u) per second per input, of the vehicle alone or of every vehicle side by side.

use egui::Ui;

use super::state::UiState;
use crate::sim::channels::{Channel, Output};
use crate::view::RunState;

/// The section's contents.
pub fn indices_ui(ui: &mut Ui, state: &mut UiState, snap: &RunState) {
    if !snap.ghosts.is_empty() {
        return indices_side_by_side(ui, state, snap);
    }
    egui::Grid::new("indices").striped(true).show(ui, |ui| {
        ui.label("output");
        ui.label("IAE");
        ui.label("ISE");
        ui.label("ITAE");
        ui.end_row();
        for o in Output::ALL {
            let i = snap.report.indices.get(o);
            ui.label(o.name());
            ui.label(format!("{:.4}", i.iae));
            ui.label(format!("{:.4}", i.ise));
            ui.label(format!("{:.4}", i.itae));
            ui.end_row();
        }
    });
    ui.label("chattering, TV(u) per second:");
    for c in Channel::ALL {
        ui.label(format!("  u_{}: {:.4e}", c.name(), snap.report.chattering.tv_u_per_s.get(c)));
    }
}

/// With ghosts: one column per vehicle (#1 this vehicle, #2... the ghosts, headed in their
/// colours), the chosen index (IAE, ISE or ITAE) per output and TV(u) per second per channel;
/// the lowest of each row in bold among the vehicles still in control (a vehicle lost early has
/// small indices because they stop at its loss: its column is marked and never bold).
fn indices_side_by_side(ui: &mut Ui, state: &mut UiState, snap: &RunState) {
    const NAMES: [&str; 3] = ["IAE", "ISE", "ITAE"];
    ui.horizontal(|ui| {
        for (i, n) in NAMES.into_iter().enumerate() {
            ui.selectable_value(&mut state.compare_index, i, n);
        }
    });
    let which = state.compare_index.min(2);
    let reports: Vec<&crate::sim::simulator::RunReport> =
        std::iter::once(&snap.report).chain(snap.ghosts.iter().map(|g| &g.report)).collect();
    let colours: Vec<usize> = std::iter::once(0).chain(snap.ghosts.iter().map(|g| g.colour)).collect();
    let lost: Vec<bool> = reports.iter().map(|r| r.lost_control.is_some()).collect();
    let row = |ui: &mut Ui, name: String, values: Vec<f64>, fmt: &dyn Fn(f64) -> String| {
        ui.label(name);
        let best = values
            .iter()
            .zip(&lost)
            .filter(|(v, lost)| v.is_finite() && !**lost)
            .map(|(v, _)| *v)
            .fold(f64::INFINITY, f64::min);
        for (v, lost) in values.into_iter().zip(&lost) {
            let text = egui::RichText::new(fmt(v)).monospace();
            ui.label(if v == best && !lost { text.strong() } else { text });
        }
        ui.end_row();
    };
    let header = |ui: &mut Ui, first: &str| {
        ui.label(first);
        for (i, (c, lost)) in colours.iter().zip(&lost).enumerate() {
            let head = if *lost { format!("#{} lost", i + 1) } else { format!("#{}", i + 1) };
            ui.colored_label(super::plots::vehicle_colour(*c), egui::RichText::new(head).strong());
        }
        ui.end_row();
    };
    egui::Grid::new("indices-compare").striped(true).show(ui, |ui| {
        header(ui, NAMES[which]);
        for o in Output::ALL {
            let values = reports
                .iter()
                .map(|r| {
                    let i = r.indices.get(o);
                    [i.iae, i.ise, i.itae][which]
                })
                .collect();
            row(ui, o.name().to_string(), values, &|v| format!("{v:.4}"));
        }
    });
    ui.label("TV(u) per second (chattering):");
    egui::Grid::new("indices-tv").striped(true).show(ui, |ui| {
        header(ui, "TV/s");
        for c in Channel::ALL {
            row(
                ui,
                format!("u_{}", c.name()),
                reports.iter().map(|r| *r.chattering.tv_u_per_s.get(c)).collect(),
                &|v| format!("{v:.2e}"),
            );
        }
    });
    ui.label("lowest of each row in bold; a lost vehicle's indices stop at its loss");
}
