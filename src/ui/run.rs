//! The run, controller and faults panels.

use egui::Ui;

use crate::runtime::{Command, Speed};
use crate::sim::control::ControllerKind;
use crate::sim::faults::{Fault, FaultShape, FaultSite};
use crate::sim::simulator::{Edit, Status};
use crate::view::RunState;

use super::state::UiState;

/// What the run panel edits beside the commands it sends.
pub struct RunControls<'a> {
    /// A reset keeps the ghosts.
    pub keep_ghosts: &'a mut bool,
    /// The "jump to" field (s).
    pub seek_s: &'a mut f64,
    /// The run's step and duration (s).
    pub h_s: f64,
    /// The run's duration (s).
    pub duration_s: f64,
}

/// Pause/resume, step, reset, jump to a time, speed, time and real-time factor.
pub fn run_ui(ui: &mut Ui, snap: &RunState, c: RunControls<'_>) -> Vec<Command> {
    let keep_ghosts = c.keep_ghosts;
    let mut out = Vec::new();
    ui.horizontal(|ui| {
        let label = if snap.paused { "resume" } else { "pause" };
        if ui.button(label).on_hover_text("space").clicked() {
            out.push(if snap.paused { Command::Resume } else { Command::Pause });
        }
        if ui.button("step").on_hover_text(".").clicked() {
            out.push(Command::Step);
        }
        if ui.button("reset").on_hover_text("r").clicked() {
            out.push(Command::Reset);
        }
        ui.checkbox(keep_ghosts, "keep ghosts").on_hover_text(
            "on: a reset flies the ghosts again from t = 0 (but one that would fly what the vehicle flies goes); \
             off: a reset removes them",
        );
    });
    let mut max = snap.speed == Speed::Max;
    let mut factor = match snap.speed {
        Speed::Factor(f) => f,
        Speed::Max => 1.0,
    };
    ui.horizontal(|ui| {
        let name = ui.label("speed");
        let slider = egui::Slider::new(&mut factor, Speed::RANGE.0..=Speed::RANGE.1).logarithmic(true).suffix("×");
        if ui.add_enabled(!max, slider).labelled_by(name.id).changed() {
            out.push(Command::SetSpeed(Speed::Factor(factor)));
        }
        if ui.checkbox(&mut max, "max").changed() {
            out.push(Command::SetSpeed(if max { Speed::Max } else { Speed::Factor(factor) }));
        }
    });
    ui.label(format!("t = {:.3} s   real-time factor {:.2}", snap.time_s, snap.real_time_factor));
    // Jump to t (issue 17, item 2): the run flies again to it with its edits, as a replay does.
    ui.horizontal(|ui| {
        let name = ui.label("jump to");
        let field = egui::DragValue::new(c.seek_s).range(0.0..=c.duration_s).speed(0.1).suffix(" s");
        ui.add(field).labelled_by(name.id);
        if ui
            .button("jump")
            .on_hover_text("fly the run again to this time with the edits made before it (later edits are forgotten)")
            .clicked()
        {
            out.push(Command::Seek((*c.seek_s / c.h_s).round() as u64));
        }
    });
    if snap.dropped_batches > 0 {
        ui.colored_label(
            egui::Color32::from_rgb(0xD5, 0x5E, 0x00),
            format!("{} telemetry batches dropped", snap.dropped_batches),
        );
    }
    out
}

/// The controller choice and, for ABFTSMC, the switching function; one command per change.
pub fn controller_ui(ui: &mut Ui, current: ControllerKind) -> Option<Command> {
    let mut chosen = current;
    egui::ComboBox::from_label("controller").selected_text(current.name()).show_ui(ui, |ui| {
        for k in ControllerKind::all() {
            ui.selectable_value(&mut chosen, k, k.name());
        }
    });
    if matches!(chosen, ControllerKind::Abftsmc | ControllerKind::AbftsmcSign) {
        ui.horizontal(|ui| {
            ui.label("switching");
            ui.radio_value(&mut chosen, ControllerKind::Abftsmc, "tanh");
            ui.radio_value(&mut chosen, ControllerKind::AbftsmcSign, "sign");
        });
    }
    (chosen != current).then_some(Command::Edit(Edit::Controller(chosen)))
}

/// The ghosts (issue 6): each flying one with its colour, name, live TV(u_z) per second and a
/// remove button; then a controller to add (with the scenario's gains, or a copy of the gains
/// being edited: one controller with two gain sets) and whether to draw them side by side.
pub fn ghosts_ui(ui: &mut Ui, state: &mut UiState, snap: &RunState, primary: ControllerKind) -> Vec<Command> {
    use crate::sim::ghost::{GhostSpec, MAX_VEHICLES};
    let mut out = Vec::new();
    let swatch = |ui: &mut Ui, i: usize| {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
        ui.painter().rect_filled(rect, 2, super::plots::vehicle_colour(i));
    };
    if !snap.ghosts.is_empty() {
        ui.horizontal(|ui| {
            swatch(ui, 0);
            ui.label(format!("#1 {} (this vehicle)", primary.name().to_uppercase()));
        });
    }
    for (i, g) in snap.ghosts.iter().enumerate() {
        ui.horizontal(|ui| {
            swatch(ui, g.colour);
            let status = match g.status {
                Status::Lost(l) => format!(", lost at {:.2} s", l.t_fail_s),
                _ => String::new(),
            };
            ui.label(format!("#{} {}{status}", i + 2, g.label));
            if ui.small_button("remove").clicked() {
                out.push(Command::RemoveGhost(g.id));
            }
        });
    }
    let room = snap.ghosts.len() + 1 < MAX_VEHICLES;
    ui.horizontal(|ui| {
        let picked = egui::ComboBox::from_id_salt("ghost-controller")
            .selected_text(state.ghost.controller.name())
            .show_ui(ui, |ui| {
                for k in ControllerKind::all() {
                    ui.selectable_value(&mut state.ghost.controller, k, k.name());
                }
            });
        // Named for screen readers and tests (the button beside it says what it is for).
        picked.response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::ComboBox, true, "ghost controller"));
        let add = ui.add_enabled(room, egui::Button::new("add ghost")).on_hover_text(if room {
            "fly this controller beside the vehicle, on the same scenario, faults and disturbance"
        } else {
            "six vehicles fly at most"
        });
        if add.clicked() {
            if state.ghost.with_edited_gains && state.gains_error.is_some() {
                // The worker would refuse gains that break a rule: say so here instead.
                state.status =
                    Some("ghost not added: the gains being edited break a rule (see the gains panel)".into());
            } else {
                let gains = state.ghost.with_edited_gains.then_some(state.gains);
                out.push(Command::AddGhost(Box::new(GhostSpec { controller: state.ghost.controller, gains })));
                state.status = Some(format!("ghost {} added", state.ghost.controller.name()));
            }
        }
    });
    ui.checkbox(&mut state.ghost.with_edited_gains, "with the gains being edited (a copy)");
    if !snap.ghosts.is_empty() {
        ui.checkbox(&mut state.spread_ghosts, "draw the ghosts side by side");
    }
    out
}

fn shape_name(s: &FaultShape) -> &'static str {
    match s {
        FaultShape::Step { .. } => "step",
        FaultShape::Sinusoid { .. } => "sinusoid",
        FaultShape::RaisedCosine { .. } => "raised cosine",
        FaultShape::Ramp { .. } => "ramp",
    }
}

/// Compose and inject faults, clear them, and see each actuator's live effectiveness.
pub fn faults_ui(ui: &mut Ui, state: &mut UiState, snap: &RunState, site: FaultSite) -> Vec<Command> {
    let mut out = Vec::new();
    let l = snap.sample.map_or([1.0; 4], |s| s.effectiveness);
    // Wrapped: four actuators do not fit one row of the side panel at every UI scale.
    ui.horizontal_wrapped(|ui| {
        for (j, lj) in l.iter().enumerate() {
            let c = crate::render::palette::effectiveness(*lj as f32);
            let to_u8 = |v: f32| (v.clamp(0.0, 1.0).powf(1.0 / 2.2) * 255.0) as u8;
            let colour = egui::Color32::from_rgb(to_u8(c[0]), to_u8(c[1]), to_u8(c[2]));
            let what = if site == FaultSite::Rotor { "rotor" } else { "ch." };
            ui.colored_label(colour, format!("{what} {} {:.2}", j + 1, lj));
        }
    });
    let d = &mut state.fault;
    ui.horizontal(|ui| {
        ui.label("actuator");
        for n in 1..=4u8 {
            if let Some(r) = crate::sim::channels::Rotor::new(n) {
                ui.radio_value(&mut d.actuator, r, n.to_string());
            }
        }
    });
    egui::ComboBox::from_label("shape").selected_text(shape_name(&d.shape)).show_ui(ui, |ui| {
        let (mag, freq) = match d.shape {
            FaultShape::Step { effectiveness } => (1.0 - effectiveness, 1.0),
            FaultShape::Sinusoid { amplitude, omega_radps } | FaultShape::RaisedCosine { amplitude, omega_radps } => {
                (amplitude, omega_radps)
            }
            FaultShape::Ramp { effectiveness, ramp_s } => (1.0 - effectiveness, 1.0 / ramp_s.max(1e-3)),
        };
        for shape in [
            FaultShape::Step { effectiveness: 1.0 - mag },
            FaultShape::Sinusoid { amplitude: mag, omega_radps: freq },
            FaultShape::RaisedCosine { amplitude: mag, omega_radps: freq },
            FaultShape::Ramp { effectiveness: 1.0 - mag, ramp_s: 1.0 / freq.max(1e-3) },
        ] {
            let name = shape_name(&shape);
            if ui.selectable_label(shape_name(&d.shape) == name, name).clicked() {
                d.shape = shape;
            }
        }
    });
    match &mut d.shape {
        FaultShape::Step { effectiveness } => {
            ui.add(egui::Slider::new(effectiveness, 0.0..=1.0).text("effectiveness"));
        }
        FaultShape::Sinusoid { amplitude, omega_radps } | FaultShape::RaisedCosine { amplitude, omega_radps } => {
            ui.add(egui::Slider::new(amplitude, 0.0..=1.0).text("peak loss"));
            ui.add(egui::Slider::new(omega_radps, 0.05..=50.0).logarithmic(true).text("ω (rad/s)"));
        }
        FaultShape::Ramp { effectiveness, ramp_s } => {
            ui.add(egui::Slider::new(effectiveness, 0.0..=1.0).text("final effectiveness"));
            ui.add(egui::Slider::new(ramp_s, 0.01..=60.0).logarithmic(true).text("ramp (s)"));
        }
    }
    let t_now = snap.time_s;
    ui.horizontal(|ui| {
        let mut at = d.start_s.is_some();
        ui.checkbox(&mut at, "start at");
        if at {
            let mut t = d.start_s.unwrap_or(t_now);
            ui.add(egui::DragValue::new(&mut t).range(0.0..=1e6).suffix(" s").speed(0.1));
            d.start_s = Some(t);
        } else {
            d.start_s = None;
            ui.label("(now)");
        }
    });
    let running = snap.status == Status::Running;
    ui.horizontal(|ui| {
        if ui.add_enabled(running, egui::Button::new("inject")).on_hover_text("f: the scenario's fault, now").clicked()
        {
            let fault =
                Fault { actuator: d.actuator, start_s: d.start_s.unwrap_or(t_now), end_s: None, shape: d.shape };
            out.push(Command::Edit(Edit::InjectFault(fault)));
        }
        if ui.button("clear all").clicked() {
            out.push(Command::Edit(Edit::ClearFaults));
        }
    });
    ui.horizontal(|ui| {
        ui.label("clear");
        for n in 1..=4u8 {
            if let Some(r) = crate::sim::channels::Rotor::new(n)
                && ui.small_button(n.to_string()).on_hover_text(format!("remove the faults of actuator {n}")).clicked()
            {
                out.push(Command::Edit(Edit::ClearFault(r)));
            }
        }
    });
    out
}

/// Disturbances (Table 2) on or off, and their amplitude and frequency scales; one command per
/// change, from the next step.
pub fn disturbance_ui(ui: &mut Ui, state: &mut UiState) -> Option<Command> {
    let d = &mut state.disturbance;
    let mut changed = ui.checkbox(&mut d.enabled, "Table 2 disturbances").changed();
    changed |= ui.add(egui::Slider::new(&mut d.amplitude_scale, 0.0..=5.0).text("amplitude ×")).changed();
    changed |= ui.add(egui::Slider::new(&mut d.frequency_scale, 0.0..=5.0).text("frequency ×")).changed();
    changed.then_some(Command::Edit(Edit::Disturbance(*d)))
}
