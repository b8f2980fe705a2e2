//! The tracking tab: x, y, z, φ, θ, ψ flown against the desired ones.

use egui::{Color32, Ui};
use egui_plot::{Line, LineStyle, PlotPoints};

use super::{LABEL_H, Look, PlotVehicle, marks, plot_columns, show_plot};

/// Each vehicle's x, y, z, φ, θ, ψ against the desired one, drawn once from the first
/// vehicle: all fly the same reference. Overlaid, the desired line is dashed in the text
/// colour under a title; alone, the flown line is light grey, the desired one pink, untitled.
pub(super) fn tracking_ui(
    ui: &mut Ui,
    look: Look,
    vehicles: &[PlotVehicle<'_>],
    seconds: Option<f64>,
    onsets: &super::Marks,
    height: f32,
) {
    let Some(first) = vehicles.first() else { return };
    let names = ["x (m)", "y (m)", "z (m)", "φ (rad)", "θ (rad)", "ψ (rad)"];
    let text = ui.visuals().text_color();
    let height = if look.alone { height } else { height - LABEL_H };
    plot_columns(ui, "tracking", 6, |col, i| {
        let name = &names[i];
        if !look.alone {
            look.title(col, format!("{name}, desired dashed"));
        }
        show_plot(col, super::axes(look.plot(format!("track-{i}"), height), super::T_AXIS, name), |p| {
            for v in vehicles.iter().rev() {
                let points = v.history.series(seconds, |k| k.y[i]);
                let colour = if look.alone { Color32::from_gray(230) } else { v.colour };
                p.line(Line::new(look.name(v, || name.to_string()), PlotPoints::from(points)).color(colour));
            }
            let points = PlotPoints::from(first.history.series(seconds, |k| k.r[i]));
            p.line(if look.alone {
                Line::new(format!("{name} desired"), points).color(super::colour(crate::colours::DESIRED.dark))
            } else {
                Line::new("desired", points).color(text).width(1.0).style(LineStyle::dashed_dense())
            });
            marks(p, onsets);
        });
    });
}
