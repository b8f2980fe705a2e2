//! The gains panel: the sliding-surface and barrier gains of one channel at a time, the
//! baselines' gains, and a registered law's declared parameters, checked by the scenario
//! loader's own rules before anything is sent.

use egui::Ui;

use crate::runtime::Command;
use crate::sim::channels::Channel;
use crate::sim::control::ControllerKind;
use crate::sim::control::gains::ControllerGains;
use crate::sim::control::registry::{self, LawId};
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

/// The panel of a registered law, generated from its declarations: one field per parameter,
/// labelled with its name and unit, the description and the rule as its tooltip.
fn declared_ui(ui: &mut Ui, g: &mut ControllerGains, id: LawId, c: Channel) -> bool {
    let Some(spec) = registry::spec(id) else { return false };
    let mut changed = false;
    for (p, decl) in spec.params.iter().enumerate() {
        let mut v = g.laws.get(id, c, p);
        let label = if decl.unit.is_empty() { decl.name.to_string() } else { format!("{} ({})", decl.name, decl.unit) };
        let hint = format!("{}; rule: {}", decl.description, decl.rule());
        let speed = (0.01 * v.abs()).max(1e-3);
        if value(ui, &label, &mut v, speed, &hint) {
            g.laws.set(id, c, p, v);
            changed = true;
        }
    }
    changed
}

/// Edit the gains of `state.gains_channel`; a valid change is sent at once as one command, an
/// invalid one is shown in red and not sent.
pub fn gains_ui(ui: &mut Ui, state: &mut UiState, scenario: &Scenario, controller: ControllerKind) -> Option<Command> {
    ui.horizontal(|ui| {
        for c in Channel::ALL {
            ui.selectable_value(&mut state.gains_channel, c, c.name());
        }
    });
    let c = state.gains_channel;
    let g = &mut state.gains;
    let mut changed = false;
    match controller {
        ControllerKind::Abftsmc | ControllerKind::AbftsmcSign | ControllerKind::Ftsmc => {
            let s = g.surface.get_mut(c);
            changed |= value(ui, "b1", &mut s.b1, 0.05, "surface gain on e");
            changed |= value(ui, "b2", &mut s.b2, 0.05, "surface gain on sig^α(e)");
            changed |= value(ui, "α", &mut s.alpha, 0.01, "exponent α > 1");
            changed |= value(ui, "β", &mut s.beta, 0.01, "exponent 1 < β < 2");
        }
        _ => {}
    }
    match controller {
        ControllerKind::Abftsmc | ControllerKind::AbftsmcSign | ControllerKind::Abtsmc => {
            let b = g.barrier.get_mut(c);
            changed |= value(ui, "ρ", &mut b.rho, 0.05, "reaching adaptation rate");
            changed |= value(ui, "μ", &mut b.mu, 0.05, "switching floor");
            changed |= value(ui, "ε", &mut b.epsilon, 0.001, "barrier half-width: |δ| < ε after t̄");
            changed |= value(ui, "ζ", &mut b.zeta_ratio, 0.01, "boundary layer ζε of tanh, as a fraction of ε");
            changed |= value(ui, "Q_max", &mut b.q_max, 1.0, "cap of the adaptive gain");
        }
        _ => {}
    }
    match controller {
        ControllerKind::Ftsmc => {
            let f = g.ftsmc.get_mut(c);
            changed |= value(ui, "k1", &mut f.k1, 0.05, "linear reaching gain");
            changed |= value(ui, "k2", &mut f.k2, 0.05, "power reaching gain");
            changed |= value(ui, "ρ_f", &mut f.rho_f, 0.01, "reaching exponent");
        }
        ControllerKind::Asmc => {
            let a = g.asmc.get_mut(c);
            changed |= value(ui, "λ1", &mut a.lambda1, 0.05, "surface gain on e");
            changed |= value(ui, "λ0", &mut a.lambda0, 0.05, "surface gain on ∫e");
            changed |= value(ui, "γ", &mut a.gamma, 0.05, "adaptation rate");
            changed |= value(ui, "η", &mut a.eta, 0.05, "switching floor");
            changed |= value(ui, "K_max", &mut a.k_max, 1.0, "cap of the adaptive gain");
        }
        ControllerKind::Abtsmc => {
            let a = g.abtsmc.get_mut(c);
            changed |= value(ui, "λ", &mut a.lambda, 0.05, "linear surface gain");
            changed |= value(ui, "k1", &mut a.k1, 0.05, "terminal surface gain");
            changed |= value(ui, "k2", &mut a.k2, 0.05, "terminal surface gain");
            changed |= value(ui, "γ_t", &mut a.gamma_t, 0.01, "terminal exponent");
        }
        ControllerKind::Pid => {
            let p = g.pid.get_mut(c);
            changed |= value(ui, "k_p", &mut p.kp, 0.1, "proportional");
            changed |= value(ui, "k_d", &mut p.kd, 0.1, "derivative");
            changed |= value(ui, "k_i", &mut p.ki, 0.1, "integral");
        }
        ControllerKind::Registered(id) => changed |= declared_ui(ui, g, id, c),
        _ => {}
    }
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
