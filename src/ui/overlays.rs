//! The window's floating parts: the lost-control and end-of-run banners and the help window
//! (`?`), which explains the keys, the colours, the sleeves and each plot tab (issue 17,
//! items 2 and 3); and the one-sentence explanations the plot tabs and titles show on hover,
//! written once here.

use egui::Ui;

use super::plots::PlotTab;
use crate::runtime::Command;
use crate::sim::simulator::Status;

/// What `tab` shows and what to look for: its tab button's and its titles' tooltip, and its
/// line in the help window.
pub fn explain(tab: PlotTab) -> &'static str {
    match tab {
        PlotTab::Surfaces => {
            "The sliding variable δ per channel: the controller drives it to 0. Inside the \
             yellow ±ε barrier the adaptive gain shrinks; a trace that leaves the band is a \
             breach, and one that buzzes across it is chattering."
        }
        PlotTab::Gains => {
            "The adaptive gain per channel. It grows while δ is outside ±ζε and shrinks in the \
             barrier phase after t-bar; a gain that keeps climbing means the fault is winning."
        }
        PlotTab::Tracking => {
            "Each output against its desired value (magenta). The gap after the fault onset is \
             what fault tolerance is about."
        }
        PlotTab::Inputs => {
            "The virtual inputs u and the rotor speeds Ω, with their minimum and maximum over \
             each plotted interval: a thick band is an input switching faster than the plot \
             can show (chattering)."
        }
        PlotTab::Spectrum => {
            "The power spectrum of u and Ω over the latest 1.6 s. Sign switching puts energy \
             up to kilohertz; tanh smoothing removes it, and super-twisting keeps it low."
        }
        PlotTab::Portrait => {
            "The error rate against the error: the flight slides along the surface δ = 0 to \
             the origin, inside δ = ±ε once the barrier phase starts."
        }
    }
}

/// The 3D view's key, explained: its hover text over the view and the help window's.
pub const KEY_3D: &str = "Rotor discs take the colour of their effectiveness: white is healthy, \
     yellow to dark rust is lost thrust. The arrows are each rotor's thrust; a grey sleeve round \
     an arrow is the thrust's swing over the last 40 ms, the view's sign of chattering. Black is \
     the flown trail, magenta the desired path; a ghost flies in its own colour with its name.";

/// The banner across the top of the 3D view: control lost (red) or the run's end (grey), each
/// with a reset button; what they send goes to `out`.
pub fn banners(ui: &mut Ui, status: &Status, t_s: f64, side_panel_w: f32, out: &mut Vec<Command>) {
    let (fill, text) = match status {
        Status::Lost(l) => (
            egui::Color32::from_rgb(0xA3, 0x3A, 0x00),
            format!("LOST CONTROL at t = {:.3} s: {}", l.t_fail_s, l.reason),
        ),
        Status::Finished => {
            (egui::Color32::from_rgb(0x3A, 0x3F, 0x47), format!("END OF RUN at t = {t_s:.2} s: the scenario is flown"))
        }
        Status::Running => return,
    };
    egui::Area::new(egui::Id::unique("run-banner"))
        .anchor(egui::Align2::CENTER_TOP, egui::vec2(side_panel_w / 2.0, 12.0))
        .show(ui.ctx(), |ui| {
            egui::Frame::popup(ui.style()).fill(fill).show(ui, |ui| {
                ui.colored_label(egui::Color32::WHITE, text);
                if ui.button("reset (r)").clicked() {
                    out.push(Command::Reset);
                }
            });
        });
}

/// The help window: keys, colours, sleeves and the plot tabs.
pub fn help_window(ctx: &egui::Context, open: &mut bool) {
    egui::Window::new("help").open(open).default_width(520.0).show(ctx, |ui| {
        egui::ScrollArea::vertical().max_height(ctx.content_rect().height() * 0.7).show(ui, |ui| {
            // (Wrapped at the window's width: a scroll area would let the lines run on.)
            ui.set_max_width(500.0);
            ui.heading("keys");
            egui::Grid::new("help-keys").show(ui, |ui| {
                for (k, what) in [
                    ("space", "pause / resume"),
                    (".", "one step"),
                    ("r", "reset"),
                    ("f", "inject the scenario's fault now"),
                    ("F12", "screenshot to a PNG"),
                    ("s", "save the session log"),
                    ("l", "record the session log continuously"),
                    ("v", "render the session so far as a video"),
                    ("?", "this help"),
                    ("p", "presentation mode: the 3D view and one large plot"),
                    ("Ctrl + / Ctrl - / Ctrl 0", "text size up / down / 100 %"),
                    ("drag / right-drag / wheel", "orbit / pan / zoom the 3D view"),
                    ("double-click a plot", "enlarge it over the plot area, and back"),
                ] {
                    ui.strong(k);
                    ui.label(what);
                    ui.end_row();
                }
            });
            ui.separator();
            ui.heading("the 3D view");
            ui.label(KEY_3D);
            ui.separator();
            ui.heading("colours");
            for line in [
                "Vehicles: blue (the one followed), then violet, teal, indigo, purple, navy for ghosts.",
                "Rotors: white healthy, golden yellow, orange, vermilion, dark rust as they lose thrust.",
                "Desired path and reference: magenta. Fault onsets: red lines.",
                "Barrier ±ε: yellow; boundary layer ±ζε: pale, dashed; t-bar: grey, dashed.",
                "Controller switches and gain edits: dotted light grey lines, named on hover.",
            ] {
                ui.label(line);
            }
            ui.separator();
            ui.heading("the plot tabs");
            for (tab, name) in PlotTab::ALL {
                ui.horizontal_wrapped(|ui| {
                    ui.strong(name);
                    ui.label(explain(tab));
                });
            }
        });
    });
}
