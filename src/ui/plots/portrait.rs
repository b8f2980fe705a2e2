//! The portrait tab: (e, ė) per channel with the fast terminal surface δ = 0 and its ε band.

use egui::{Color32, Ui};
use egui_plot::{Line, PlotPoints};

use super::{BARRIER, LABEL_H, Look, PlotVehicle, plot_columns, show_plot};
use crate::sim::channels::Channel;
use crate::sim::control::ControllerKind as K;
use crate::sim::control::gains::SurfaceGains;

/// Each vehicle's (e, ė) path per channel over the window, with δ = 0 (grey) and, for a
/// barrier method, δ = ±ε (brown) of the first vehicle that slides on the fast terminal
/// surface (ABFTSMC, its sign variant, FTSMC: spec §7.1; the other methods slide on other
/// surfaces).
pub(super) fn portrait_ui(ui: &mut Ui, look: Look, vehicles: &[PlotVehicle<'_>], seconds: Option<f64>, height: f32) {
    let surface_of = vehicles.iter().find(|v| matches!(v.kind, K::Abftsmc | K::AbftsmcSign | K::Ftsmc));
    plot_columns(ui, "portrait", 4, |col, j| {
        {
            let c = Channel::ALL[j];
            let paths: Vec<_> = vehicles.iter().map(|v| (v, v.history.portrait(seconds, j))).collect();
            let e_max =
                paths.iter().flat_map(|(_, path)| path.iter()).map(|p| p[0].abs()).fold(0.0, f64::max).max(1e-3);
            let what = match surface_of {
                Some(_) if look.alone => format!("ė against e, {} with δ = 0 and ±ε", c.name()),
                None if look.alone => format!("ė against e, {} (δ curves: ABFTSMC and FTSMC only)", c.name()),
                Some(v) if v.kind.has_barrier() => {
                    format!("ė against e, {} with δ = 0 and ±ε of {}", c.name(), v.label)
                }
                Some(v) => format!("ė against e, {} with δ = 0 of {}", c.name(), v.label),
                None => format!("ė against e, {} (δ curves: ABFTSMC and FTSMC only)", c.name()),
            };
            look.title(col, what);
            let (unit, x) = (super::e_unit(c), c.name());
            let plot = look.plot(format!("portrait-{}", c.name()), height - LABEL_H);
            let plot = super::axes(plot, &format!("e {x} ({unit})"), &format!("ė {x} ({unit}/s)"));
            show_plot(col, plot, |p| {
                for (v, path) in paths.into_iter().rev() {
                    let name = look.name(v, || format!("(e, ė) {}", c.name()));
                    p.line(Line::new(name, PlotPoints::from(path)).color(look.colour(v, j)));
                }
                let Some(v) = surface_of else { return };
                let (s, eps) = (v.gains.surface.get(c), v.gains.barrier.get(c).epsilon);
                // The ε band is the barrier's: FTSMC has none. Alone the curves are named (on
                // hover); overlaid they stay out of the vehicles' legend.
                let levels: &[(f64, &str)] = if v.kind.has_barrier() {
                    &[(0.0, "δ = 0"), (eps, "δ = +ε"), (-eps, "δ = −ε")]
                } else {
                    &[(0.0, "δ = 0")]
                };
                for &(level, name) in levels {
                    let colour = if level == 0.0 { Color32::GRAY } else { BARRIER };
                    let curve = surface_curve(s, level, e_max);
                    let name = if look.alone { name } else { "" };
                    p.line(Line::new(name, PlotPoints::from(curve)).color(colour).width(1.0));
                }
            });
        }
    });
}

/// The curve δ(e, ė) = `level` of the fast terminal surface δ = e + b1 sig^α(e) + b2 sig^β(ė),
/// solved for ė = sig^(1/β)((level − e − b1 sig^α(e)) / b2), over e in [−e_max, e_max].
fn surface_curve(s: &SurfaceGains, level: f64, e_max: f64) -> Vec<[f64; 2]> {
    let sig = |x: f64, p: f64| x.signum() * x.abs().powf(p);
    (0..=200)
        .map(|i| {
            let e = -e_max + 2.0 * e_max * i as f64 / 200.0;
            [e, sig((level - e - s.b1 * sig(e, s.alpha)) / s.b2, 1.0 / s.beta)]
        })
        .collect()
}
