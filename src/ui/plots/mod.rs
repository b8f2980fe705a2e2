//! Live plots (issue 6): the egui_plot views of the view model's histories, one file per tab.
//! One drawing path for one vehicle or several: several are overlaid, each in its colour and
//! named by its label in the legends; one vehicle alone is an overlay of one, drawn in the
//! channel colours with the channels named (see `Look`).

mod arrange;
mod axes;
mod gains;
mod inputs;
mod portrait;
mod spectrum;
mod surfaces;
mod tracking;

use egui::{Color32, TextStyle, Ui};
use egui_plot::{Legend, LineStyle, Plot, PlotUi, VLine};

use crate::sim::control::ControllerKind as K;
use crate::sim::control::gains::ControllerGains;
use crate::view::history::PlotHistory;
use crate::view::spectrum::FullRate;
use crate::view::{LiveView, Trace};
use arrange::{key_row, plot_columns};
use axes::{T_AXIS, axes, axes_log_x, e_unit, u_unit};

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

/// A colour of `crate::colours` as egui takes it.
pub const fn colour(hex: u32) -> Color32 {
    let [r, g, b] = crate::colours::rgb(hex);
    Color32::from_rgb(r, g, b)
}

/// Channel colours z, φ, θ, ψ (`crate::colours::CHANNELS_DARK`).
pub const CHANNEL_COLOURS: [Color32; 4] = {
    let c = crate::colours::CHANNELS_DARK;
    [colour(c[0]), colour(c[1]), colour(c[2]), colour(c[3])]
};

/// Show `plot` without its own background fill, outlined: the panel colour shows through. A
/// filled plot background was another full layer for a CPU rasteriser to blend, every frame.
fn show_plot<'a, R>(ui: &mut Ui, plot: Plot<'a>, build: impl FnOnce(&mut PlotUi<'a>) -> R + 'a) -> R {
    // (A double-click enlarges the plot, `arrange::plot_columns`, rather than resetting its view.)
    let shown = plot.show_background(false).allow_double_click_reset(false).show(ui, build);
    if shown.response.double_clicked() {
        ui.ctx().data_mut(|d| d.insert_temp(arrange::double_clicked_id(), true));
    }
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
    pub kind: K,
    /// Its gains (ε, ζ and the surface of the barrier and portrait plots).
    pub gains: &'a ControllerGains,
    /// t̄ per channel, where reached.
    pub t_bar: [Option<f64>; 4],
    /// The frozen traces of the primary vehicle (issue 17), drawn grey under the others.
    pub frozen: bool,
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
            frozen: false,
        }
    }

    /// The frozen traces `trace` (`LiveView::frozen`): white (`crate::colours::FROZEN_DARK`).
    pub fn frozen(trace: &'a Trace) -> PlotVehicle<'a> {
        PlotVehicle { colour: colour(crate::colours::FROZEN_DARK), frozen: true, ..PlotVehicle::of(trace) }
    }
}

/// The plots' vehicles of a live view: the primary one first, then every ghost in its colour.
pub fn plot_vehicles(view: &LiveView) -> Vec<PlotVehicle<'_>> {
    view.traces().map(PlotVehicle::of).chain(view.frozen().map(PlotVehicle::frozen)).collect()
}

/// Vehicle `i`'s colour in the plots and panels: its dark-theme variant
/// (`crate::colours::VEHICLES_DARK`; the 3D view draws `VEHICLES_LIGHT`).
pub fn vehicle_colour(i: usize) -> Color32 {
    let hex = crate::colours::VEHICLES_DARK;
    colour(hex[i % hex.len()])
}

/// Draw the plot `tab` of `vehicles` (the primary one first) over the last `seconds`: one
/// vehicle in the channel colours, several overlaid in their own colours with legends. Lines
/// shared by all (the desired output, fault onsets) are drawn once; the primary vehicle is
/// drawn last, on top.
/// `legends` off leaves every legend out (issue 16, item 2: a legend covers a quarter of a
/// small plot, where the newest data are; the titles and colours still say what is what).
pub fn plots_ui(ui: &mut Ui, tab: PlotTab, vehicles: &[PlotVehicle<'_>], seconds: Option<f64>, legends: bool) {
    let Some(first) = vehicles.first() else { return };
    // All vehicles fly the same scenario and shared edits: the first one's onsets are all's;
    // controller and gain edits are the first (primary) vehicle's own.
    let onsets = Marks {
        faults: first.history.fault_onsets(seconds),
        edits: first.history.edit_marks(seconds).into_iter().map(|(t, w)| (t, w.to_string())).collect(),
    };
    let look = Look { alone: vehicles.len() == 1, legends, tab };
    // With the in-plot legends off, one key row above the plots says what is what, outside
    // the data (issue 16, item 2).
    if !legends {
        // (The double-click hint only while the pointer is over the plots: not in a video.)
        let hint = ui.ui_contains_pointer();
        key_row(ui, tab, look, vehicles, &onsets, hint);
    }
    let height = (ui.available_height() - 8.0).max(60.0);
    match tab {
        PlotTab::Surfaces => surfaces::surfaces_ui(ui, look, vehicles, seconds, &onsets, height),
        PlotTab::Gains => gains::gains_ui(ui, look, vehicles, seconds, &onsets, height),
        PlotTab::Tracking => tracking::tracking_ui(ui, look, vehicles, seconds, &onsets, height),
        PlotTab::Inputs => inputs::inputs_ui(ui, look, vehicles, seconds, &onsets, height),
        PlotTab::Spectrum => spectrum::spectrum_ui(ui, look, vehicles, height),
        PlotTab::Portrait => portrait::portrait_ui(ui, look, vehicles, seconds, height),
    }
}

/// How the plots draw their vehicles. Several are overlaid: every line in its vehicle's colour,
/// named by its label in a small legend, with a one-line title over each plot. One vehicle
/// alone is drawn as before there were ghosts: each channel in its colour
/// ([`CHANNEL_COLOURS`]), named by the channel, and titles that may wrap.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Look {
    /// One vehicle only.
    alone: bool,
    /// Draw the legends.
    legends: bool,
    /// The tab drawn: its explanation is every title's hover text (issue 17, item 3).
    tab: PlotTab,
}

impl Look {
    /// The colour of vehicle `v`'s line of channel (or rotor) `j`.
    fn colour(self, v: &PlotVehicle<'_>, j: usize) -> Color32 {
        if self.alone { CHANNEL_COLOURS[j] } else { v.colour }
    }

    /// The name of vehicle `v`'s line: `signal` alone, its label overlaid.
    fn name(self, v: &PlotVehicle<'_>, signal: impl FnOnce() -> String) -> String {
        if self.alone { signal() } else { v.label.to_string() }
    }

    /// The text over a plot (issue 16, item 2): its short head (up to the first `:` or `,`:
    /// `δ z`, `power spectrum of u`), which never wraps or truncates in a small plot, with the
    /// whole text as the hover tooltip and as the accessible name.
    fn title(self, ui: &mut Ui, text: String) {
        let head = short_title(&text);
        let hover = format!("{text}\n\n{}", crate::ui::overlays::explain(self.tab));
        let shown = ui.add(egui::Label::new(head).truncate()).on_hover_text(hover);
        shown.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &text));
    }

    /// A plot of one signal per vehicle: overlaid, with a legend naming the vehicles; alone,
    /// without (its one line is named by the title).
    fn plot<'a>(self, id: String, height: f32) -> Plot<'a> {
        let plot = Plot::new(id).height(height);
        if self.alone || !self.legends { plot } else { plot.legend(legend()) }
    }

    /// `plot` with the full-size legend of a one-vehicle plot of several lines, unless the
    /// legends are off.
    fn with_legend<'a>(self, plot: Plot<'a>) -> Plot<'a> {
        if self.legends { plot.legend(Legend::default()) } else { plot }
    }
}

/// The head of a plot title: the text up to its first `: ` or `, ` (all of it without one).
fn short_title(text: &str) -> &str {
    let cut = [": ", ", "].iter().filter_map(|sep| text.find(sep)).min();
    cut.map_or(text, |i| &text[..i])
}

/// Height given to one line of text above a row of plots (points).
const LABEL_H: f32 = 18.0;
/// The barrier's ±ε (`crate::colours::EPSILON`).
const BARRIER: Color32 = colour(crate::colours::EPSILON.dark);
/// ±ζε, where the barrier phase begins.
const ZETA_EPSILON: Color32 = colour(crate::colours::ZETA_EPSILON.dark);
/// t̄, the barrier phase's start.
const T_BAR: Color32 = colour(crate::colours::T_BAR.dark);
/// Fault onsets.
const FAULT: Color32 = colour(crate::colours::FAULT.dark);

/// The legend of an overlaid plot: small text, the columns are narrow.
fn legend() -> Legend {
    Legend::default().text_style(TextStyle::Small)
}

/// The vertical marks of the time plots: fault onsets, and the primary vehicle's controller
/// switches and gain edits.
pub struct Marks {
    /// Fault onsets (s).
    pub faults: Vec<f64>,
    /// Edits (s, what).
    pub edits: Vec<(f64, String)>,
}

/// An edit mark's colour: a light grey, apart from the fault's red and every channel.
const EDIT: Color32 = colour(crate::colours::EDIT.dark);

/// Draw `m`: each fault onset a solid red line named "fault", each edit a dotted grey
/// line named by what changed (the hover shows it).
fn marks(p: &mut PlotUi<'_>, m: &Marks) {
    for t in &m.faults {
        p.vline(VLine::new("fault", *t).color(FAULT).width(1.5));
    }
    for (t, what) in &m.edits {
        p.vline(VLine::new(what.clone(), *t).color(EDIT).width(1.0).style(LineStyle::dotted_dense()));
    }
}

/// Vehicle `v`'s t̄ on channel `j`, overlaid: dashed in its colour, named by its label.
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

#[cfg(test)]
mod tests {
    #[test]
    fn a_title_keeps_its_head() {
        assert_eq!(super::short_title("δ z: barrier ±ε = ±0.05, boundary layer ±ζε"), "δ z");
        assert_eq!(super::short_title("power spectrum of u, log10 vs frequency (Hz)"), "power spectrum of u");
        assert_eq!(super::short_title("Ω1 (rad/s)"), "Ω1 (rad/s)");
    }
}
