//! The inputs tab: the virtual inputs u per channel and the rotor speeds Ω per rotor.

use egui::Ui;
use egui_plot::{Line, Plot, PlotPoints, PlotUi};

use super::{LABEL_H, Look, PlotVehicle, T_AXIS, axes, marks, plot_columns, rotors_chosen, show_plot, u_unit};
use crate::sim::channels::Channel;

/// The min/max envelopes of u and Ω. Overlaid: four plots, u per channel or (chosen over
/// them) Ω per rotor, each overlaying the vehicles (eight overlaid plots side by side would be
/// too narrow to read). Alone: two plots, u of the four channels and Ω of the four rotors.
pub(super) fn inputs_ui(
    ui: &mut Ui,
    look: Look,
    vehicles: &[PlotVehicle<'_>],
    seconds: Option<f64>,
    onsets: &super::Marks,
    height: f32,
) {
    if look.alone {
        plot_columns(ui, "inputs-alone", 2, |col, i| {
            let (id, rotors) = [("inputs", false), ("rotors", true)][i];
            let y = if rotors { "Ω (rad/s)" } else { "u (N, N·m)" };
            show_plot(col, axes(look.with_legend(Plot::new(id).height(height)), T_AXIS, y), |p| {
                for j in 0..4 {
                    envelope_line(p, look, vehicles, seconds, j, rotors);
                }
                marks(p, onsets);
            });
        });
        return;
    }
    let rotors = rotors_chosen(
        ui,
        "inputs-view",
        "virtual inputs u per channel (min/max envelopes)",
        "rotor speeds Ω per rotor (rad/s, min/max envelopes)",
    );
    let height = height - 2.0 * LABEL_H - 4.0;
    plot_columns(ui, "inputs", 4, |col, j| {
        let c = Channel::ALL[j];
        let (what, id) = if rotors {
            (format!("Ω{} (rad/s)", j + 1), format!("rotor-{}", j + 1))
        } else {
            (format!("u {} ({})", c.name(), u_unit(c)), format!("input-{}", c.name()))
        };
        look.title(col, what.clone());
        show_plot(col, axes(look.plot(id, height), T_AXIS, &what), |p| {
            envelope_line(p, look, vehicles, seconds, j, rotors);
            marks(p, onsets);
        });
    });
}

/// The envelope of u on channel `j` (or, with `rotors`, of Ω on rotor `j + 1`) of each of
/// `vehicles`, the primary one last.
fn envelope_line(
    p: &mut PlotUi<'_>,
    look: Look,
    vehicles: &[PlotVehicle<'_>],
    seconds: Option<f64>,
    j: usize,
    rotors: bool,
) {
    for v in vehicles.iter().rev() {
        let (points, name) = if rotors {
            (v.history.envelope(seconds, |k| k.omega[j]), format!("Ω{} (rad/s)", j + 1))
        } else {
            (v.history.envelope(seconds, |k| k.u[j]), format!("u {}", Channel::ALL[j].name()))
        };
        p.line(Line::new(look.name(v, || name), PlotPoints::from(points)).color(look.colour(v, j)));
    }
}
