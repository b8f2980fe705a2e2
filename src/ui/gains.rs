//! The gains panel: the gains of the flying law on one channel at a time, generated from the
//! law's declarations (the built-ins' in [`builtins`], a registered law's
//! [`crate::sim::control::api::ParamSpec`]s), checked by the scenario loader's own rules before
//! anything is sent.

use egui::Ui;

use crate::runtime::Command;
use crate::sim::channels::Channel;
use crate::sim::control::api::ParamSpec;
use crate::sim::control::gains::ControllerGains;
use crate::sim::control::registry::{self, LawId};
use crate::sim::control::{ControllerKind, builtins};
use crate::sim::scenario::{Scenario, check_edit};
use crate::sim::simulator::Edit;

use super::state::UiState;

/// Check `gains` with the rules of the scenario file (spec §9 ranges, β in (1, 2), …), as the
/// runtime will ([`check_edit`]); the message is the key and the rule.
pub fn check_gains(scenario: &Scenario, gains: &ControllerGains) -> Result<(), String> {
    check_edit(scenario, &Edit::Gains((*gains).into())).map_err(|v| format!("{}: {}", v.field, v.rule))
}

fn value(ui: &mut Ui, label: &str, v: &mut f64, speed: f64, hint: &str) -> bool {
    ui.horizontal(|ui| {
        let name = ui.label(label).on_hover_text(hint);
        ui.add(egui::DragValue::new(v).speed(speed).max_decimals(4)).labelled_by(name.id).changed()
    })
    .inner
}

/// One field of a declared parameter: labelled with its symbol and unit, the description and
/// the rule as its tooltip, dragged in steps of 1 % of its value. Whether it changed.
fn declared_value(ui: &mut Ui, symbol: &str, spec: &ParamSpec, v: &mut f64) -> bool {
    let label = if spec.unit.is_empty() { symbol.to_string() } else { format!("{symbol} ({})", spec.unit) };
    let hint = format!("{}; rule: {}", spec.description, spec.rule());
    let speed = (0.01 * v.abs()).max(1e-3);
    value(ui, &label, v, speed, &hint)
}

/// The panel of a built-in, generated from its declarations ([`builtins`]): one field per gain
/// of the tables it flies with.
fn builtin_ui(ui: &mut Ui, g: &mut ControllerGains, k: ControllerKind, c: Channel, to: &[Channel]) -> bool {
    let mut changed = false;
    for p in builtins::of_controller(k) {
        let mut v = (p.get)(g, c);
        if declared_value(ui, p.symbol, &p.spec, &mut v) {
            for &t in to {
                (p.set)(g, t, v);
            }
            changed = true;
        }
    }
    changed
}

/// The panel of a registered law, generated from its declarations: one field per parameter,
/// labelled with its name and unit, the description and the rule as its tooltip.
fn declared_ui(ui: &mut Ui, g: &mut ControllerGains, id: LawId, c: Channel, to: &[Channel]) -> bool {
    let Some(spec) = registry::spec(id) else { return false };
    let mut changed = false;
    for (p, decl) in spec.params.iter().enumerate() {
        let mut v = g.laws.get(id, c, p);
        if declared_value(ui, decl.name, decl, &mut v) {
            for &t in to {
                g.laws.set(id, t, p, v);
            }
            changed = true;
        }
    }
    changed
}

/// Edit the gains of `state.gains_channel`, or of all four channels at once on the "all" tab
/// (issue 17: ε for the whole vehicle in one edit, not four); a valid change is sent at once
/// as one command, an invalid one is shown in red and not sent. The fields are generated from
/// the law's declarations (issue 13).
pub fn gains_ui(ui: &mut Ui, state: &mut UiState, scenario: &Scenario, controller: ControllerKind) -> Option<Command> {
    ui.horizontal(|ui| {
        for c in Channel::ALL {
            if ui.selectable_label(!state.gains_all && state.gains_channel == c, c.name()).clicked() {
                (state.gains_channel, state.gains_all) = (c, false);
            }
        }
        ui.selectable_value(&mut state.gains_all, true, "all").on_hover_text(
            "an edit here sets the gain on all four channels at once (the fields show the last channel chosen)",
        );
    });
    let c = state.gains_channel;
    let to: &[Channel] = if state.gains_all { &Channel::ALL } else { std::slice::from_ref(&c) };
    let g = &mut state.gains;
    let changed = match controller {
        ControllerKind::Registered(id) => declared_ui(ui, g, id, c, to),
        k => builtin_ui(ui, g, k, c, to),
    };
    if let Some(e) = &state.gains_error {
        ui.colored_label(egui::Color32::from_rgb(0xD5, 0x5E, 0x00), format!("not sent: {e}"));
    }
    if !changed {
        return None;
    }
    match check_gains(scenario, &state.gains) {
        Ok(()) => {
            state.gains_error = None;
            Some(Command::Edit(Edit::Gains(state.gains.into())))
        }
        Err(e) => {
            state.gains_error = Some(e);
            None
        }
    }
}
