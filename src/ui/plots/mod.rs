//! Live plots (issue 6): the egui_plot views of the view model's histories, one file per tab.
//! One drawing path for one vehicle or several: several are overlaid, each in its colour and
//! named by its label in the legends; one vehicle alone is an overlay of one, drawn in the
//! channel colours with the channels named (see `Look`).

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
    pub kind: K,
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
    let height = (ui.available_height() - 8.0).max(60.0);
    let look = Look { alone: vehicles.len() == 1, legends };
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
        let shown = ui.add(egui::Label::new(head).truncate()).on_hover_text(&text);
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

/// `plot` with its axes named (issue 16, item 2): `x` and `y` are quantities with their units
/// ("t (s)", "u z (N)"); at least four grid steps across each axis whatever its range, so that
/// three tick labels or more show; hovering reads out the point under the cursor, or the
/// nearest line's value.
fn axes<'a>(plot: Plot<'a>, x: &str, y: &str) -> Plot<'a> {
    // Time labels are short ("10", "12.5"): closer than egui_plot's 60 px, so that a narrow plot
    // still has three.
    let x_axis = egui_plot::AxisHints::new_x().label(x).formatter(by_step).label_spacing(18.0..=30.0);
    axes_of(plot.x_grid_spacer(four_steps).custom_x_axes(vec![x_axis]), x, y)
}

/// [`axes`] keeping the plot's own x grid and labels (the spectrum's log-frequency axis).
fn axes_of<'a>(plot: Plot<'a>, x: &str, y: &str) -> Plot<'a> {
    let (xn, yn) = (x.to_string(), y.to_string());
    let y_axis = egui_plot::AxisHints::new_y().label(y).formatter(by_step);
    plot.x_axis_label(x).custom_y_axes(vec![y_axis]).y_grid_spacer(four_steps).label_formatter(move |at| {
        let (name, p) = match at {
            egui_plot::HoverPosition::NearDataPoint { plot_name, position, .. } => (*plot_name, *position),
            egui_plot::HoverPosition::Elsewhere { position } => ("", *position),
        };
        let head = if name.is_empty() { String::new() } else { format!("{name}\n") };
        Some(format!("{head}{xn} = {}\n{yn} = {}", readout(p.x), readout(p.y)))
    })
}

/// A tick label with as many decimals as its step needs (0.05 steps read 0.05, 0.10, not 0.1
/// twice), and no "-0".
fn by_step(mark: egui_plot::GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    let decimals = (-mark.step_size.log10().floor()).clamp(0.0, 8.0) as usize;
    let v = if mark.value.abs() < 0.5 * mark.step_size { 0.0 } else { mark.value };
    format!("{v:.decimals$}")
}

/// A value for the hover read-out: four significant digits.
fn readout(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 8) as usize;
    format!("{v:.digits$}")
}

/// Grid marks for `input`: a 1-2-5 step giving at least four steps across the visible range,
/// with minor marks a fifth of it (egui_plot's own spacer can leave two labels on a short
/// axis, or one after an ε edit rescales it).
fn four_steps(input: egui_plot::GridInput) -> Vec<egui_plot::GridMark> {
    let (lo, hi) = input.bounds;
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) {
        return Vec::new();
    }
    let raw = span / 4.0;
    let decade = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].into_iter().map(|m| m * decade).rfind(|s| *s <= raw).unwrap_or(decade);
    let mut marks = Vec::new();
    for (size, n_max) in [(step, 64.0), (step / 5.0, 320.0)] {
        if span / size > n_max {
            continue;
        }
        let mut k = (lo / size).ceil();
        while k * size <= hi {
            marks.push(egui_plot::GridMark { value: k * size, step_size: size });
            k += 1.0;
        }
    }
    marks
}

/// The unit of channel `c`'s error e: m for z, rad for the attitude channels.
fn e_unit(c: crate::sim::channels::Channel) -> &'static str {
    if c == crate::sim::channels::Channel::Z { "m" } else { "rad" }
}

/// The unit of channel `c`'s virtual input u: N for z, N·m for the attitude channels.
fn u_unit(c: crate::sim::channels::Channel) -> &'static str {
    if c == crate::sim::channels::Channel::Z { "N" } else { "N·m" }
}

/// The time axis's name.
const T_AXIS: &str = "t (s)";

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
