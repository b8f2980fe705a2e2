//! The surfaces tab: δ per channel with the barrier ±ε and the boundary layer ±ζε.

use egui::Ui;
use egui_plot::{HLine, Line, LineStyle, PlotBounds, PlotPoints, VLine};

use super::{
    BARRIER, LABEL_H, Look, PlotVehicle, T_AXIS, T_BAR, ZETA_EPSILON, axes, e_unit, labels, marks, plot_columns,
    show_plot, t_bar,
};
use crate::sim::channels::Channel;

/// Live bounds for a surface plot: the whole window in time; in value, the 99th percentile of
/// |δ| over the latest half of the window (neither the start-up transient nor a single spike
/// flattens the barrier band), at least ±2.5 ε.
fn surface_bounds(points: &[[f64; 2]], eps: f64) -> Option<PlotBounds> {
    let (first, last) = (points.first()?, points.last()?);
    let (t0, t1) = (first[0], last[0].max(first[0] + 1e-3));
    let mut recent: Vec<f64> =
        points[points.len() / 2..].iter().map(|p| p[1].abs()).filter(|v| v.is_finite()).collect();
    recent.sort_by(f64::total_cmp);
    let p99 = recent.get(recent.len().saturating_sub(1) * 99 / 100).copied().unwrap_or(0.0);
    let m = (1.2 * p99).max(2.5 * eps);
    Some(PlotBounds::from_min_max([t0, -m], [t1, m]))
}

/// δ per channel of every vehicle that has a surface (PID has none), with the barrier ±ε
/// and the boundary layer ±ζε of those that have a barrier: once where they share them,
/// else each vehicle's, thin, in its colour. One vehicle alone is drawn with its gains' band
/// whatever its method, its t̄ a grey line.
pub(super) fn surfaces_ui(
    ui: &mut Ui,
    look: Look,
    vehicles: &[PlotVehicle<'_>],
    seconds: Option<f64>,
    onsets: &super::Marks,
    height: f32,
) {
    let no_surface = labels(vehicles, |v| !v.kind.has_surface());
    plot_columns(ui, "surfaces", 4, |col, j| {
        {
            let c = Channel::ALL[j];
            let shown: Vec<(&PlotVehicle<'_>, Vec<[f64; 2]>)> = vehicles
                .iter()
                .filter(|v| look.alone || v.kind.has_surface())
                .map(|v| (v, v.history.envelope(seconds, |k| k.delta[j])))
                .collect();
            // (vehicle, ε, ζε) of each vehicle with a barrier.
            let bands: Vec<(&PlotVehicle<'_>, f64, f64)> = shown
                .iter()
                .filter(|(v, _)| look.alone || v.kind.has_barrier())
                .map(|(v, _)| {
                    let b = v.gains.barrier.get(c);
                    (*v, b.epsilon, b.zeta_ratio * b.epsilon)
                })
                .collect();
            let shared = bands.windows(2).all(|w| (w[0].1, w[0].2) == (w[1].1, w[1].2));
            let eps_max = bands.iter().map(|b| b.1).fold(0.0, f64::max);
            // The union of the live bounds of the vehicles with a barrier (all of them when
            // none has one), each at least ±2.5 of the widest ε: the barrier band is what
            // this tab is about, and ASMC's or ABTSMC-free surfaces (other variables, often
            // a hundred times larger after a fault) would flatten it. They are clipped.
            let any_barrier = !bands.is_empty();
            let bounds = shown
                .iter()
                .filter(|(v, _)| !any_barrier || look.alone || v.kind.has_barrier())
                .filter_map(|(_, points)| surface_bounds(points, eps_max))
                .reduce(|mut a, b| {
                    a.merge(&b);
                    a
                })
                .filter(|b| look.alone || b.height() > 0.0);
            let what = match (bands.first(), shared) {
                (Some((_, eps, _)), _) if look.alone => {
                    format!("δ {}: barrier ±ε = ±{}, boundary layer ±ζε", c.name(), short(*eps))
                }
                (None, _) => format!("δ {}: no barrier in these methods", c.name()),
                (Some((_, eps, _)), true) => {
                    format!("δ {}: barrier ±ε = ±{}, boundary layer ±ζε (dashed)", c.name(), short(*eps))
                }
                (Some(_), false) => format!("δ {}: each one's ±ε and ±ζε (dashed) in its colour", c.name()),
            };
            let what =
                if no_surface.is_empty() || look.alone { what } else { format!("{what} · {no_surface}: no surface") };
            look.title(col, what);
            let plot = look.plot(format!("delta-{}", c.name()), height - LABEL_H);
            let plot = axes(plot, T_AXIS, &format!("δ {} ({})", c.name(), e_unit(c)));
            show_plot(col, plot, |p| {
                if let Some(b) = bounds {
                    // Only the value axis: time stays auto-bounded (setting both left the time
                    // axis without tick labels in egui_plot 0.38).
                    p.set_plot_bounds_y(b.range_y());
                }
                // A t̄ before the window would stretch the auto-bounded time axis back to it.
                let t_from = bounds.map(|b| *b.range_x().start());
                let seen = |t: &f64| t_from.is_none_or(|a| *t >= a);
                if !look.alone {
                    for (v, _) in shown.iter().rev().filter(|(v, _)| v.t_bar[j].is_some_and(|t| seen(&t))) {
                        t_bar(p, v, j);
                    }
                }
                let t_bar_alone = shown.first().and_then(|(v, _)| v.t_bar[j]).filter(|t| look.alone && seen(t));
                for (v, points) in shown.into_iter().rev() {
                    let name = look.name(v, || format!("δ {}", c.name()));
                    p.line(Line::new(name, PlotPoints::from(points)).color(look.colour(v, j)));
                }
                let dashed = LineStyle::dashed_dense();
                match bands.first() {
                    Some(&(_, eps, zeta)) if shared => {
                        // Alone the band's lines keep their names (shown on hover); overlaid
                        // they stay out of the vehicles' legend.
                        let (barrier, layer) =
                            if look.alone { ("±ε barrier", "±ζε boundary layer") } else { ("", "") };
                        for s in [1.0, -1.0] {
                            p.hline(HLine::new(barrier, s * eps).color(BARRIER));
                            p.hline(HLine::new(layer, s * zeta).color(ZETA_EPSILON).style(dashed));
                        }
                    }
                    _ => {
                        for &(v, eps, zeta) in bands.iter().rev() {
                            for s in [1.0, -1.0] {
                                p.hline(HLine::new(v.label, s * eps).color(v.colour).width(1.0));
                                p.hline(HLine::new(v.label, s * zeta).color(v.colour).width(1.0).style(dashed));
                            }
                        }
                    }
                }
                if let Some(t) = t_bar_alone {
                    p.vline(VLine::new("t̄", t).color(T_BAR));
                }
                marks(p, onsets);
            });
        }
    });
}

/// `v` with at most four decimals, trailing zeros dropped (0.1 stays `0.1`; a tuned
/// 0.0697255866… reads `0.0697`), so a tuned ε keeps the title short.
fn short(v: f64) -> String {
    let s = format!("{v:.4}");
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
}
