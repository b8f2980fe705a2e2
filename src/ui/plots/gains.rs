//! The gains tab: the adaptive gain per channel, with t̄.

use egui::Ui;
use egui_plot::{Line, Plot, PlotPoints, PlotUi, VLine};

use super::{
    CHANNEL_COLOURS, LABEL_H, Look, PlotVehicle, T_AXIS, adapts, axes, labels, marks, plot_columns, show_plot, t_bar,
};
use crate::sim::channels::Channel;

/// The adaptive gain per channel of every vehicle that adapts one, with its t̄; the
/// fixed-gain methods are named over the plots. One vehicle alone has its four channels in
/// one plot, named in its legend.
pub(super) fn gains_ui(
    ui: &mut Ui,
    look: Look,
    vehicles: &[PlotVehicle<'_>],
    seconds: Option<f64>,
    onsets: &super::Marks,
    height: f32,
) {
    if look.alone {
        let plot = axes(look.with_legend(Plot::new("gains").height(height)), T_AXIS, "Q̂ (m/s², rad/s²)");
        show_plot(ui, plot, |p| {
            gain_lines(p, look, vehicles, &Channel::ALL, seconds);
            marks(p, onsets);
        });
        return;
    }
    let fixed = labels(vehicles, |v| !adapts(v.kind));
    let adapting: Vec<PlotVehicle<'_>> = vehicles.iter().filter(|v| adapts(v.kind)).copied().collect();
    plot_columns(ui, "gains", 4, |col, j| {
        let c = Channel::ALL[j];
        let mut what = format!("adaptive gain {}", c.name());
        if !fixed.is_empty() {
            what.push_str(&format!(" · fixed gains: {fixed}"));
        }
        look.title(col, what);
        let unit = if c == Channel::Z { "m/s²" } else { "rad/s²" };
        let plot = axes(
            look.plot(format!("gain-{}", c.name()), height - LABEL_H),
            T_AXIS,
            &format!("Q̂ {} ({unit})", c.name()),
        );
        show_plot(col, plot, |p| {
            gain_lines(p, look, &adapting, &[c], seconds);
            marks(p, onsets);
        });
    });
}

/// The gain of each of `vehicles` (the primary one last, on top) on each of `channels`, each
/// line followed by its t̄.
fn gain_lines(
    p: &mut PlotUi<'_>,
    look: Look,
    vehicles: &[PlotVehicle<'_>],
    channels: &[Channel],
    seconds: Option<f64>,
) {
    for v in vehicles.iter().rev() {
        for &c in channels {
            let j = c as usize;
            let points = v.history.series(seconds, |k| k.gain[j]);
            let name = look.name(v, || format!("gain {}", c.name()));
            p.line(Line::new(name, PlotPoints::from(points)).color(look.colour(v, j)));
            match v.t_bar[j] {
                Some(t) if look.alone => {
                    p.vline(VLine::new(format!("t-bar {}", c.name()), t).color(CHANNEL_COLOURS[j]));
                }
                _ => t_bar(p, v, j),
            }
        }
    }
}
