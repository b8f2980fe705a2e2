//! Live plots: a bounded, decimated history (min/max envelopes per 2 ms bucket, so chattering
//! stays visible however far one zooms out) and the egui_plot views of it. The full-rate
//! samples are not kept here: the indices come from the simulation's own accumulators.

use egui::{Color32, Ui};
use egui_plot::{HLine, Legend, Line, Plot, PlotPoints, VLine};

use crate::sim::channels::Channel;
use crate::sim::control::gains::ControllerGains;
use crate::view::history::{MAX_POINTS, PlotHistory};
use crate::view::spectrum::FullRate;
use crate::view::{LiveView, Trace};

/// Live bounds for a surface plot: the whole window in time; in value, the 99th percentile of
/// |δ| over the latest half of the window (neither the start-up transient nor a single spike
/// flattens the barrier band), at least ±2.5 ε.
fn surface_bounds(points: &[[f64; 2]], eps: f64) -> Option<egui_plot::PlotBounds> {
    let (first, last) = (points.first()?, points.last()?);
    let (t0, t1) = (first[0], last[0].max(first[0] + 1e-3));
    let mut recent: Vec<f64> =
        points[points.len() / 2..].iter().map(|p| p[1].abs()).filter(|v| v.is_finite()).collect();
    recent.sort_by(f64::total_cmp);
    let p99 = recent.get(recent.len().saturating_sub(1) * 99 / 100).copied().unwrap_or(0.0);
    let m = (1.2 * p99).max(2.5 * eps);
    Some(egui_plot::PlotBounds::from_min_max([t0, -m], [t1, m]))
}

/// Which plot the plot panel shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PlotTab {
    /// δ with the barrier ±ε and the boundary layer ±ζε.
    #[default]
    Surfaces,
    /// The adaptive gain per channel.
    Gains,
    /// Actual against desired outputs.
    Tracking,
    /// Virtual inputs and rotor speeds.
    Inputs,
    /// The spectra of u and Ω over the latest 1.6 s at the control rate.
    Spectrum,
    /// (e, ė) per channel with the surface δ = 0 and its ε band.
    Portrait,
}

impl PlotTab {
    /// Every tab with its script name, in the order the panel shows them.
    pub const ALL: [(PlotTab, &'static str); 6] = [
        (PlotTab::Surfaces, "surfaces"),
        (PlotTab::Gains, "gains"),
        (PlotTab::Tracking, "tracking"),
        (PlotTab::Inputs, "inputs"),
        (PlotTab::Spectrum, "spectrum"),
        (PlotTab::Portrait, "portrait"),
    ];

    /// The tab of a script name.
    pub fn from_name(name: &str) -> Option<PlotTab> {
        PlotTab::ALL.iter().find(|(_, n)| *n == name).map(|(t, _)| *t)
    }

    /// The tab's script name.
    pub fn name(self) -> &'static str {
        PlotTab::ALL.iter().find(|(t, _)| *t == self).map_or("surfaces", |(_, n)| *n)
    }
}

/// Channel colours (Okabe-Ito): z, φ, θ, ψ.
pub const CHANNEL_COLOURS: [Color32; 4] = [
    Color32::from_rgb(0x00, 0x72, 0xB2),
    Color32::from_rgb(0xD5, 0x5E, 0x00),
    Color32::from_rgb(0x00, 0x9E, 0x73),
    Color32::from_rgb(0xCC, 0x79, 0xA7),
];

/// Show `plot` without its own background fill, outlined: the panel colour shows through. A
/// filled plot background was another full layer for a CPU rasteriser to blend, every frame.
fn show_plot<'a, R>(ui: &mut Ui, plot: Plot<'a>, build: impl FnOnce(&mut egui_plot::PlotUi<'a>) -> R + 'a) -> R {
    let shown = plot.show_background(false).show(ui, build);
    let stroke = ui.visuals().widgets.noninteractive.bg_stroke;
    ui.painter().rect_stroke(shown.response.rect, 2, stroke, egui::StrokeKind::Inside);
    shown.inner
}

/// What the plots show of one vehicle. With ghosts (issue 6) the plots overlay one of these
/// per vehicle, the primary vehicle first.
#[derive(Clone, Copy)]
pub struct PlotVehicle<'a> {
    /// Its name in legends, e.g. "ABFTSMC" or "ABFTSMC-SIGN".
    pub label: &'a str,
    /// Its colour (see [`vehicle_colour`]).
    pub colour: Color32,
    /// Its decimated history.
    pub history: &'a PlotHistory,
    /// Its latest samples at the full rate, for the spectrum.
    pub spectrum: &'a FullRate,
    /// Its controller.
    pub kind: crate::sim::control::ControllerKind,
    /// Its gains (ε, ζ and the surface of the barrier and portrait plots).
    pub gains: &'a ControllerGains,
    /// t̄ per channel, where reached.
    pub t_bar: [Option<f64>; 4],
}

impl<'a> PlotVehicle<'a> {
    /// What the plots show of `trace` (the view model's, of the primary vehicle or a ghost).
    pub fn of(trace: &'a Trace) -> PlotVehicle<'a> {
        PlotVehicle {
            label: &trace.label,
            colour: vehicle_colour(trace.colour),
            history: &trace.history,
            spectrum: &trace.full_rate,
            kind: trace.kind,
            gains: &trace.gains,
            t_bar: trace.t_bar,
        }
    }
}

/// The plots' vehicles of a live view: the primary one first, then every ghost in its colour.
pub fn plot_vehicles(view: &LiveView) -> Vec<PlotVehicle<'_>> {
    view.traces().map(PlotVehicle::of).collect()
}

/// Vehicle `i`'s colour in the plots and panels: the 3D view's hue
/// (`crate::render::palette::VEHICLE_HEX`), lightened 35 % towards white so that the darker
/// ones read on the dark theme.
pub fn vehicle_colour(i: usize) -> Color32 {
    let hex = crate::render::palette::VEHICLE_HEX;
    let [_, r, g, b] = hex[i % hex.len()].to_be_bytes();
    let light = |c: u8| (f32::from(c) + 0.35 * (255.0 - f32::from(c))).round() as u8;
    Color32::from_rgb(light(r), light(g), light(b))
}

/// Draw the plot `tab` of `vehicles` (the primary one first) over the last `seconds`: one
/// vehicle in the channel colours, several overlaid in their own colours with legends.
pub fn plots_ui(ui: &mut Ui, tab: PlotTab, vehicles: &[PlotVehicle<'_>], seconds: Option<f64>) {
    match vehicles {
        [] => {}
        [one] => single_ui(ui, tab, one, seconds),
        _ => overlay::overlay_ui(ui, tab, vehicles, seconds),
    }
}

/// The plots of one vehicle alone, each channel in its own colour.
fn single_ui(ui: &mut Ui, tab: PlotTab, first: &PlotVehicle<'_>, seconds: Option<f64>) {
    let (history, spectrum, gains, t_bar, kind) = (first.history, first.spectrum, first.gains, first.t_bar, first.kind);
    let onsets = history.fault_onsets(seconds);
    let height = (ui.available_height() - 8.0).max(60.0);
    let marks = |plot_ui: &mut egui_plot::PlotUi<'_>| {
        for t in &onsets {
            plot_ui.vline(VLine::new("fault", *t).color(Color32::from_rgb(0xA3, 0x3A, 0x00)).width(1.5));
        }
    };
    match tab {
        PlotTab::Spectrum => spectrum_ui(ui, spectrum, height),
        PlotTab::Portrait => portrait_ui(ui, history, seconds, gains, kind, height),
        PlotTab::Surfaces => {
            ui.columns(4, |cols| {
                for (j, c) in Channel::ALL.into_iter().enumerate() {
                    let b = gains.barrier.get(c);
                    let eps = b.epsilon;
                    let zeta = b.zeta_ratio * b.epsilon;
                    let points = history.envelope(seconds, |k| k.delta[j]);
                    let bounds = surface_bounds(&points, eps);
                    cols[j].label(format!("δ {}: barrier ±ε = ±{eps}, boundary layer ±ζε", c.name()));
                    show_plot(&mut cols[j], Plot::new(format!("delta-{}", c.name())).height(height - 18.0), |p| {
                        if let Some(b) = bounds {
                            p.set_plot_bounds(b);
                        }
                        p.line(
                            Line::new(format!("δ {}", c.name()), PlotPoints::from(points)).color(CHANNEL_COLOURS[j]),
                        );
                        for s in [1.0, -1.0] {
                            p.hline(HLine::new("±ε barrier", s * eps).color(Color32::from_rgb(0xA3, 0x3A, 0x00)));
                            p.hline(
                                HLine::new("±ζε boundary layer", s * zeta)
                                    .color(Color32::GRAY)
                                    .style(egui_plot::LineStyle::dashed_dense()),
                            );
                        }
                        if let Some(t) = t_bar[j] {
                            p.vline(VLine::new("t̄", t).color(Color32::DARK_GRAY));
                        }
                        marks(p);
                    });
                }
            });
        }
        PlotTab::Gains => {
            show_plot(ui, Plot::new("gains").height(height).legend(Legend::default()), |p| {
                for (j, c) in Channel::ALL.into_iter().enumerate() {
                    let points = history.series(seconds, |k| k.gain[j]);
                    p.line(Line::new(format!("gain {}", c.name()), PlotPoints::from(points)).color(CHANNEL_COLOURS[j]));
                    if let Some(t) = t_bar[j] {
                        p.vline(VLine::new(format!("t̄ {}", c.name()), t).color(CHANNEL_COLOURS[j]));
                    }
                }
                marks(p);
            });
        }
        PlotTab::Tracking => {
            let names = ["x (m)", "y (m)", "z (m)", "φ (rad)", "θ (rad)", "ψ (rad)"];
            ui.columns(6, |cols| {
                for (i, name) in names.iter().enumerate() {
                    show_plot(&mut cols[i], Plot::new(format!("track-{i}")).height(height), |p| {
                        p.line(
                            Line::new(name.to_string(), PlotPoints::from(history.series(seconds, |k| k.y[i])))
                                .color(Color32::from_gray(230)),
                        );
                        p.line(
                            Line::new(format!("{name} desired"), PlotPoints::from(history.series(seconds, |k| k.r[i])))
                                .color(Color32::from_rgb(0xCC, 0x79, 0xA7)),
                        );
                        marks(p);
                    });
                }
            });
        }
        PlotTab::Inputs => {
            ui.columns(2, |cols| {
                show_plot(&mut cols[0], Plot::new("inputs").height(height).legend(Legend::default()), |p| {
                    for (j, c) in Channel::ALL.into_iter().enumerate() {
                        p.line(
                            Line::new(
                                format!("u {}", c.name()),
                                PlotPoints::from(history.envelope(seconds, |k| k.u[j])),
                            )
                            .color(CHANNEL_COLOURS[j]),
                        );
                    }
                    marks(p);
                });
                show_plot(&mut cols[1], Plot::new("rotors").height(height).legend(Legend::default()), |p| {
                    for j in 0..4 {
                        p.line(
                            Line::new(
                                format!("Ω{} (rad/s)", j + 1),
                                PlotPoints::from(history.envelope(seconds, |k| k.omega[j])),
                            )
                            .color(CHANNEL_COLOURS[j]),
                        );
                    }
                    marks(p);
                });
            });
        }
    }
}

/// The plots of several vehicles overlaid (issue 6's ghosts): in every plot one line per
/// vehicle in its colour, named by its label in the plot's legend (clicking an entry hides all
/// of that vehicle's lines there). Lines shared by all (the desired output, fault onsets) are
/// drawn once; the primary vehicle is drawn last, on top.
mod overlay {
    use egui::{Color32, TextStyle, Ui};
    use egui_plot::{GridMark, HLine, Legend, Line, LineStyle, Plot, PlotPoints, PlotUi, VLine};

    use super::{MAX_POINTS, PlotTab, PlotVehicle, show_plot, surface_bounds, surface_curve};
    use crate::sim::channels::Channel;
    use crate::sim::control::ControllerKind as K;
    use crate::view::spectrum::SEGMENT;

    /// Height given to one line of text above a row of plots (points).
    const LABEL_H: f32 = 18.0;
    /// The barrier's and the fault marks' colour (as with one vehicle).
    const BARRIER: Color32 = Color32::from_rgb(0xA3, 0x3A, 0x00);

    /// Draw the plot `tab` of `vehicles` (the primary one first) over the last `seconds`.
    pub(super) fn overlay_ui(ui: &mut Ui, tab: PlotTab, vehicles: &[PlotVehicle<'_>], seconds: Option<f64>) {
        let Some(first) = vehicles.first() else { return };
        // All vehicles fly the same scenario and shared edits: the first one's onsets are all's.
        let onsets = first.history.fault_onsets(seconds);
        let height = (ui.available_height() - 8.0).max(60.0);
        match tab {
            PlotTab::Surfaces => surfaces_ui(ui, vehicles, seconds, &onsets, height),
            PlotTab::Gains => gains_ui(ui, vehicles, seconds, &onsets, height),
            PlotTab::Tracking => tracking_ui(ui, vehicles, seconds, &onsets, height),
            PlotTab::Inputs => inputs_ui(ui, vehicles, seconds, &onsets, height),
            PlotTab::Spectrum => spectrum_ui(ui, vehicles, height),
            PlotTab::Portrait => portrait_ui(ui, vehicles, seconds, height),
        }
    }

    /// The legend of an overlaid plot: small text, the columns are narrow.
    fn legend() -> Legend {
        Legend::default().text_style(TextStyle::Small)
    }

    /// One line of text over a plot, cut short (not wrapped) where the column is too narrow.
    fn title(ui: &mut Ui, text: String) {
        ui.add(egui::Label::new(text).truncate());
    }

    /// The fault onsets at `onsets` (s).
    fn marks(p: &mut PlotUi<'_>, onsets: &[f64]) {
        for t in onsets {
            p.vline(VLine::new("fault", *t).color(BARRIER).width(1.5));
        }
    }

    /// Vehicle `v`'s t̄ on channel `j`, dashed in its colour, named by its label.
    fn t_bar(p: &mut PlotUi<'_>, v: &PlotVehicle<'_>, j: usize) {
        if let Some(t) = v.t_bar[j] {
            p.vline(VLine::new(v.label, t).color(v.colour).style(LineStyle::dashed_loose()));
        }
    }

    /// Whether `kind` adapts a gain the plots can show (Q̂ of the barrier methods, K̂ of ASMC).
    fn adapts(kind: K) -> bool {
        kind.has_barrier() || kind == K::Asmc
    }

    /// The labels of the vehicles for which `left_out` holds, comma separated.
    fn labels(vehicles: &[PlotVehicle<'_>], left_out: impl Fn(&PlotVehicle<'_>) -> bool) -> String {
        vehicles.iter().filter(|v| left_out(v)).map(|v| v.label).collect::<Vec<_>>().join(", ")
    }

    /// δ per channel of every vehicle that has a surface (PID has none), with the barrier ±ε
    /// and the boundary layer ±ζε of those that have a barrier: once where they share them,
    /// else each vehicle's, thin, in its colour.
    fn surfaces_ui(ui: &mut Ui, vehicles: &[PlotVehicle<'_>], seconds: Option<f64>, onsets: &[f64], height: f32) {
        let no_surface = labels(vehicles, |v| !v.kind.has_surface());
        ui.columns(4, |cols| {
            for (j, c) in Channel::ALL.into_iter().enumerate() {
                let shown: Vec<(&PlotVehicle<'_>, Vec<[f64; 2]>)> = vehicles
                    .iter()
                    .filter(|v| v.kind.has_surface())
                    .map(|v| (v, v.history.envelope(seconds, |k| k.delta[j])))
                    .collect();
                // (vehicle, ε, ζε) of each vehicle with a barrier.
                let bands: Vec<(&PlotVehicle<'_>, f64, f64)> = shown
                    .iter()
                    .filter(|(v, _)| v.kind.has_barrier())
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
                    .filter(|(v, _)| !any_barrier || v.kind.has_barrier())
                    .filter_map(|(_, points)| surface_bounds(points, eps_max))
                    .reduce(|mut a, b| {
                        a.merge(&b);
                        a
                    })
                    .filter(|b| b.height() > 0.0);
                let mut what = match (bands.first(), shared) {
                    (None, _) => format!("δ {}: no barrier in these methods", c.name()),
                    (Some((_, eps, _)), true) => {
                        format!("δ {}: barrier ±ε = ±{eps}, boundary layer ±ζε (dashed)", c.name())
                    }
                    (Some(_), false) => format!("δ {}: each one's ±ε and ±ζε (dashed) in its colour", c.name()),
                };
                if !no_surface.is_empty() {
                    what.push_str(&format!(" · {no_surface}: no surface"));
                }
                title(&mut cols[j], what);
                let plot = Plot::new(format!("delta-{}", c.name())).height(height - LABEL_H).legend(legend());
                show_plot(&mut cols[j], plot, |p| {
                    if let Some(b) = bounds {
                        p.set_plot_bounds(b);
                    }
                    for (v, _) in shown.iter().rev() {
                        t_bar(p, v, j);
                    }
                    for (v, points) in shown.into_iter().rev() {
                        p.line(Line::new(v.label, PlotPoints::from(points)).color(v.colour));
                    }
                    let dashed = LineStyle::dashed_dense();
                    match bands.first() {
                        Some(&(_, eps, zeta)) if shared => {
                            for s in [1.0, -1.0] {
                                p.hline(HLine::new("", s * eps).color(BARRIER));
                                p.hline(HLine::new("", s * zeta).color(Color32::GRAY).style(dashed));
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
                    marks(p, onsets);
                });
            }
        });
    }

    /// The adaptive gain per channel of every vehicle that adapts one, with its t̄; the
    /// fixed-gain methods are named over the plots.
    fn gains_ui(ui: &mut Ui, vehicles: &[PlotVehicle<'_>], seconds: Option<f64>, onsets: &[f64], height: f32) {
        let fixed = labels(vehicles, |v| !adapts(v.kind));
        ui.columns(4, |cols| {
            for (j, c) in Channel::ALL.into_iter().enumerate() {
                let mut what = format!("adaptive gain {}", c.name());
                if !fixed.is_empty() {
                    what.push_str(&format!(" · fixed gains: {fixed}"));
                }
                title(&mut cols[j], what);
                let plot = Plot::new(format!("gain-{}", c.name())).height(height - LABEL_H).legend(legend());
                show_plot(&mut cols[j], plot, |p| {
                    for v in vehicles.iter().rev().filter(|v| adapts(v.kind)) {
                        let points = v.history.series(seconds, |k| k.gain[j]);
                        p.line(Line::new(v.label, PlotPoints::from(points)).color(v.colour));
                        t_bar(p, v, j);
                    }
                    marks(p, onsets);
                });
            }
        });
    }

    /// Each vehicle's x, y, z, φ, θ, ψ against the desired one, drawn once (dashed) from the
    /// first vehicle: all fly the same reference.
    fn tracking_ui(ui: &mut Ui, vehicles: &[PlotVehicle<'_>], seconds: Option<f64>, onsets: &[f64], height: f32) {
        let Some(first) = vehicles.first() else { return };
        let names = ["x (m)", "y (m)", "z (m)", "φ (rad)", "θ (rad)", "ψ (rad)"];
        let desired = ui.visuals().text_color();
        ui.columns(6, |cols| {
            for (i, name) in names.iter().enumerate() {
                title(&mut cols[i], format!("{name}, desired dashed"));
                let plot = Plot::new(format!("track-{i}")).height(height - LABEL_H).legend(legend());
                show_plot(&mut cols[i], plot, |p| {
                    for v in vehicles.iter().rev() {
                        let points = v.history.series(seconds, |k| k.y[i]);
                        p.line(Line::new(v.label, PlotPoints::from(points)).color(v.colour));
                    }
                    let points = first.history.series(seconds, |k| k.r[i]);
                    p.line(
                        Line::new("desired", PlotPoints::from(points))
                            .color(desired)
                            .width(1.0)
                            .style(LineStyle::dashed_dense()),
                    );
                    marks(p, onsets);
                });
            }
        });
    }

    /// A "u | Ω" choice over a row of plots, remembered in egui's memory under `id`, with the
    /// description of what is shown; whether Ω is chosen.
    fn rotors_chosen(ui: &mut Ui, id: &str, of_u: &str, of_omega: &str) -> bool {
        let id = ui.make_persistent_id(id);
        let mut rotors = ui.data(|d| d.get_temp::<bool>(id)).unwrap_or(false);
        ui.horizontal(|ui| {
            ui.selectable_value(&mut rotors, false, "u");
            ui.selectable_value(&mut rotors, true, "Ω");
            ui.add(egui::Label::new(if rotors { of_omega } else { of_u }).truncate());
        });
        ui.data_mut(|d| d.insert_temp(id, rotors));
        rotors
    }

    /// Four plots: u per channel, or (chosen over them) Ω per rotor, each overlaying the
    /// vehicles' envelopes. Eight overlaid plots side by side would be too narrow to read.
    fn inputs_ui(ui: &mut Ui, vehicles: &[PlotVehicle<'_>], seconds: Option<f64>, onsets: &[f64], height: f32) {
        let rotors = rotors_chosen(
            ui,
            "inputs-view",
            "virtual inputs u per channel (min/max envelopes)",
            "rotor speeds Ω per rotor (rad/s, min/max envelopes)",
        );
        let height = height - 2.0 * LABEL_H - 4.0;
        ui.columns(4, |cols| {
            for (j, c) in Channel::ALL.into_iter().enumerate() {
                let (what, id) = if rotors {
                    (format!("Ω{} (rad/s)", j + 1), format!("rotor-{}", j + 1))
                } else {
                    (format!("u {}", c.name()), format!("input-{}", c.name()))
                };
                title(&mut cols[j], what);
                show_plot(&mut cols[j], Plot::new(id).height(height).legend(legend()), |p| {
                    for v in vehicles.iter().rev() {
                        let points = if rotors {
                            v.history.envelope(seconds, |k| k.omega[j])
                        } else {
                            v.history.envelope(seconds, |k| k.u[j])
                        };
                        p.line(Line::new(v.label, PlotPoints::from(points)).color(v.colour));
                    }
                    marks(p, onsets);
                });
            }
        });
    }

    /// Log-log power spectra, four plots: u per channel, or (chosen over them) Ω per rotor,
    /// each overlaying the vehicles. Sign switching shows as the high-frequency energy that a
    /// tanh vehicle lacks. The spectra are each vehicle's cached ones ([`crate::view::spectrum::FullRate`]).
    fn spectrum_ui(ui: &mut Ui, vehicles: &[PlotVehicle<'_>], height: f32) {
        let ready: Vec<_> =
            vehicles.iter().filter(|v| v.spectrum.len() >= SEGMENT).map(|v| (v, v.spectrum.spectra())).collect();
        if ready.is_empty() {
            ui.label("the spectrum needs 0.4 s of flight at the control rate");
            return;
        }
        let waiting = labels(vehicles, |v| v.spectrum.len() < SEGMENT);
        let waiting = if waiting.is_empty() { waiting } else { format!(" · not yet: {waiting}") };
        let rotors = rotors_chosen(
            ui,
            "spectrum-view",
            &format!("power spectrum of u per channel, log10 vs frequency (Hz), latest 1.6 s{waiting}"),
            &format!("power spectrum of the rotor speeds Ω, log10 vs frequency (Hz), latest 1.6 s{waiting}"),
        );
        let height = height - 2.0 * LABEL_H - 4.0;
        ui.columns(4, |cols| {
            for (j, c) in Channel::ALL.into_iter().enumerate() {
                let (what, id) = if rotors {
                    (format!("Ω{}", j + 1), format!("spectrum-omega-{}", j + 1))
                } else {
                    (format!("u {}", c.name()), format!("spectrum-u-{}", c.name()))
                };
                title(&mut cols[j], what);
                let plot = Plot::new(id).height(height).legend(legend()).x_axis_formatter(log_axis);
                show_plot(&mut cols[j], plot, |p| {
                    for (v, (u, omega)) in ready.iter().rev() {
                        let s = if rotors { &omega[j] } else { &u[j] };
                        p.line(Line::new(v.label, PlotPoints::from(log_peaks(s, MAX_POINTS))).color(v.colour));
                    }
                });
            }
        });
    }

    /// The frequency of a log10 axis mark, in Hz.
    fn log_axis(v: GridMark, _: &std::ops::RangeInclusive<f64>) -> String {
        let f = 10f64.powf(v.value);
        if f >= 10.0 { format!("{f:.0}") } else { format!("{f:.1}") }
    }

    /// The spectrum `s` (f, power) on log10 axes in at most about `max` points: the
    /// log-frequency range cut into `max` equal bins, each kept as its highest point, so a
    /// chattering peak stays however densely the top decades are thinned.
    pub(super) fn log_peaks(s: &[[f64; 2]], max: usize) -> Vec<[f64; 2]> {
        let log: Vec<[f64; 2]> =
            s.iter().filter(|p| p[0] > 0.0 && p[1] > 0.0).map(|p| [p[0].log10(), p[1].log10()]).collect();
        let max = max.max(1);
        if log.len() <= max {
            return log;
        }
        let (x0, x1) = (log[0][0], log[log.len() - 1][0]);
        let width = (x1 - x0) / max as f64;
        let mut out: Vec<[f64; 2]> = Vec::with_capacity(max + 1);
        let mut bin = None;
        for p in log {
            let b = ((p[0] - x0) / width).floor() as i64;
            match out.last_mut() {
                Some(q) if bin == Some(b) => {
                    if p[1] > q[1] {
                        *q = p;
                    }
                }
                _ => {
                    out.push(p);
                    bin = Some(b);
                }
            }
        }
        out
    }

    /// Each vehicle's (e, ė) path per channel, with δ = 0 (grey) and, for a barrier method,
    /// δ = ±ε (brown) of the first vehicle that slides on the fast terminal surface (ABFTSMC,
    /// its sign variant, FTSMC).
    fn portrait_ui(ui: &mut Ui, vehicles: &[PlotVehicle<'_>], seconds: Option<f64>, height: f32) {
        let surface_of = vehicles.iter().find(|v| matches!(v.kind, K::Abftsmc | K::AbftsmcSign | K::Ftsmc));
        ui.columns(4, |cols| {
            for (j, c) in Channel::ALL.into_iter().enumerate() {
                let paths: Vec<_> = vehicles.iter().map(|v| (v, v.history.portrait(seconds, j))).collect();
                let e_max =
                    paths.iter().flat_map(|(_, path)| path.iter()).map(|p| p[0].abs()).fold(0.0, f64::max).max(1e-3);
                let what = match surface_of {
                    Some(v) if v.kind.has_barrier() => {
                        format!("ė against e, {} with δ = 0 and ±ε of {}", c.name(), v.label)
                    }
                    Some(v) => format!("ė against e, {} with δ = 0 of {}", c.name(), v.label),
                    None => format!("ė against e, {} (δ curves: ABFTSMC and FTSMC only)", c.name()),
                };
                title(&mut cols[j], what);
                let plot = Plot::new(format!("portrait-{}", c.name())).height(height - LABEL_H).legend(legend());
                show_plot(&mut cols[j], plot, |p| {
                    for (v, path) in paths.into_iter().rev() {
                        p.line(Line::new(v.label, PlotPoints::from(path)).color(v.colour));
                    }
                    let Some(v) = surface_of else { return };
                    let (s, eps) = (v.gains.surface.get(c), v.gains.barrier.get(c).epsilon);
                    // The ε band is the barrier's: FTSMC has none.
                    let levels: &[f64] = if v.kind.has_barrier() { &[0.0, eps, -eps] } else { &[0.0] };
                    for &level in levels {
                        let colour = if level == 0.0 { Color32::GRAY } else { BARRIER };
                        let curve = surface_curve(s, level, e_max);
                        p.line(Line::new("", PlotPoints::from(curve)).color(colour).width(1.0));
                    }
                });
            }
        });
    }
}

/// Log-log power spectra of u (per channel) and of Ω (per rotor).
fn spectrum_ui(ui: &mut Ui, full: &FullRate, height: f32) {
    if full.len() < crate::view::spectrum::SEGMENT {
        ui.label("the spectrum needs 0.4 s of flight at the control rate");
        return;
    }
    let (u, omega) = full.spectra();
    // log10 on both axes: chattering is the energy at the high end.
    let log = |s: &[[f64; 2]]| -> Vec<[f64; 2]> {
        s.iter().filter(|p| p[1] > 0.0).map(|p| [p[0].log10(), p[1].log10()]).collect()
    };
    let axis = |v: egui_plot::GridMark, _: &std::ops::RangeInclusive<f64>| {
        let f = 10f64.powf(v.value);
        if f >= 10.0 { format!("{f:.0}") } else { format!("{f:.1}") }
    };
    ui.columns(2, |cols| {
        let left = Plot::new("spectrum-u").height(height - 18.0).legend(Legend::default()).x_axis_formatter(axis);
        cols[0].label("power spectrum of u, log10 vs frequency (Hz), latest 1.6 s");
        show_plot(&mut cols[0], left, |p| {
            for (j, c) in Channel::ALL.into_iter().enumerate() {
                p.line(Line::new(format!("u {}", c.name()), PlotPoints::from(log(&u[j]))).color(CHANNEL_COLOURS[j]));
            }
        });
        let right = Plot::new("spectrum-omega").height(height - 18.0).legend(Legend::default()).x_axis_formatter(axis);
        cols[1].label("power spectrum of the rotor speeds Ω, log10 vs frequency (Hz)");
        show_plot(&mut cols[1], right, |p| {
            for (j, s) in omega.iter().enumerate() {
                p.line(Line::new(format!("Ω{}", j + 1), PlotPoints::from(log(s))).color(CHANNEL_COLOURS[j]));
            }
        });
    });
}

/// (e, ė) per channel over the window, with the fast terminal surface δ = 0 and δ = ±ε
/// (ABFTSMC's and FTSMC's surface, spec §7.1; the other methods slide on other surfaces).
fn portrait_ui(
    ui: &mut Ui,
    history: &PlotHistory,
    seconds: Option<f64>,
    gains: &ControllerGains,
    kind: crate::sim::control::ControllerKind,
    height: f32,
) {
    use crate::sim::control::ControllerKind as K;
    let fast_terminal = matches!(kind, K::Abftsmc | K::AbftsmcSign | K::Ftsmc);
    ui.columns(4, |cols| {
        for (j, c) in Channel::ALL.into_iter().enumerate() {
            let path = history.portrait(seconds, j);
            let what = if fast_terminal { "with δ = 0 and ±ε" } else { "(δ curves: ABFTSMC and FTSMC only)" };
            cols[j].label(format!("ė against e, {} {what}", c.name()));
            let (s, eps) = (gains.surface.get(c), gains.barrier.get(c).epsilon);
            let e_max = path.iter().map(|p| p[0].abs()).fold(0.0, f64::max).max(1e-3);
            show_plot(&mut cols[j], Plot::new(format!("portrait-{}", c.name())).height(height - 18.0), |p| {
                p.line(Line::new(format!("(e, ė) {}", c.name()), PlotPoints::from(path)).color(CHANNEL_COLOURS[j]));
                if fast_terminal {
                    // The ε band is the barrier's: FTSMC has none.
                    let levels: &[(f64, &str)] = if kind.has_barrier() {
                        &[(0.0, "δ = 0"), (eps, "δ = +ε"), (-eps, "δ = −ε")]
                    } else {
                        &[(0.0, "δ = 0")]
                    };
                    for &(level, name) in levels {
                        let curve = surface_curve(s, level, e_max);
                        let colour = if level == 0.0 { Color32::GRAY } else { Color32::from_rgb(0xA3, 0x3A, 0x00) };
                        p.line(Line::new(name, PlotPoints::from(curve)).color(colour).width(1.0));
                    }
                }
            });
        }
    });
}

/// The curve δ(e, ė) = `level` of the fast terminal surface δ = e + b1 sig^α(e) + b2 sig^β(ė),
/// solved for ė = sig^(1/β)((level − e − b1 sig^α(e)) / b2), over e in [−e_max, e_max].
fn surface_curve(s: &crate::sim::control::gains::SurfaceGains, level: f64, e_max: f64) -> Vec<[f64; 2]> {
    let sig = |x: f64, p: f64| x.signum() * x.abs().powf(p);
    (0..=200)
        .map(|i| {
            let e = -e_max + 2.0 * e_max * i as f64 / 200.0;
            [e, sig((level - e - s.b1 * sig(e, s.alpha)) / s.b2, 1.0 / s.beta)]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_thinned_spectrum_keeps_its_peak_within_the_point_budget() {
        // 2048 bins from 2.44 Hz to 5 kHz, a peak at bin 1500.
        let s: Vec<[f64; 2]> =
            (1..=2048).map(|k| [k as f64 * 2.44, if k == 1500 { 1e3 } else { 1e-3 / k as f64 }]).collect();
        let thin = overlay::log_peaks(&s, MAX_POINTS);
        assert!(thin.len() <= MAX_POINTS + 1, "{} points", thin.len());
        assert!(thin.iter().any(|p| p == &[(1500.0 * 2.44f64).log10(), 3.0]), "the peak went");
        assert!(thin.windows(2).all(|w| w[0][0] < w[1][0]));
        // Short spectra are only put on log axes.
        assert_eq!(overlay::log_peaks(&s[..10], MAX_POINTS).len(), 10);
    }
}
