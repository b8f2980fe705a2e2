//! The panels under egui_kittest: each edit emits the command it should, and an invalid value is
//! shown as invalid and never sent (issue 4, item 8).
#![cfg(feature = "gui")] // the panels (egui): only with the `gui` feature
#![allow(clippy::unwrap_used)]

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use quadlab::runtime::Command;
use quadlab::sim::channels::Channel;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::scenario::{Scenario, builtin_default};
use quadlab::sim::simulator::Edit;
use quadlab::ui::UiState;
use quadlab::ui::gains::gains_ui;
use quadlab::ui::run::controller_ui;

struct Panel {
    ui: UiState,
    scenario: Scenario,
    kind: ControllerKind,
    out: Vec<Command>,
}

fn panel() -> Panel {
    let scenario = builtin_default().unwrap();
    Panel { ui: UiState::new(scenario.gains), scenario, kind: ControllerKind::Abftsmc, out: Vec::new() }
}

fn gains_harness() -> Harness<'static, Panel> {
    Harness::new_ui_state(
        |ui, p: &mut Panel| {
            if let Some(c) = gains_ui(ui, &mut p.ui, &p.scenario, p.kind) {
                p.out.push(c);
            }
        },
        panel(),
    )
}

#[test]
fn editing_epsilon_emits_one_gains_command_with_the_new_value() {
    let mut h = gains_harness();
    h.run();
    assert!(h.state().out.is_empty(), "nothing sent before an edit");
    h.get_by_label("ε").set_value_accesskit(0.08);
    h.run();
    let p = h.state();
    assert_eq!(p.out.len(), 1, "{:?}", p.out);
    let Command::Edit(Edit::Gains(edit)) = &p.out[0] else { panic!("{:?}", p.out[0]) };
    let g = edit.gains();
    // The panel shows φ by default; only φ's ε changed.
    assert_eq!(g.barrier.get(Channel::Phi).epsilon, 0.08);
    for c in [Channel::Z, Channel::Theta, Channel::Psi] {
        assert_eq!(g.barrier.get(c).epsilon, p.scenario.gains.barrier.get(c).epsilon);
    }
    assert_eq!(p.ui.gains_error, None);
}

#[test]
fn on_the_all_tab_one_edit_sets_epsilon_on_every_channel() {
    let mut h = gains_harness();
    h.run();
    h.get_by_label("all").click();
    h.run();
    h.get_by_label("ε").set_value_accesskit(0.08);
    h.run();
    let p = h.state();
    assert_eq!(p.out.len(), 1, "one command for four channels: {:?}", p.out);
    let Command::Edit(Edit::Gains(edit)) = &p.out[0] else { panic!("{:?}", p.out[0]) };
    for c in Channel::ALL {
        assert_eq!(edit.gains().barrier.get(c).epsilon, 0.08, "{}", c.name());
    }
    // The other gains stay each channel's own.
    for c in Channel::ALL {
        assert_eq!(edit.gains().surface.get(c).b1, p.scenario.gains.surface.get(c).b1);
    }
    // Back on one channel, an edit is that channel's only.
    h.get_by_label("z").click();
    h.run();
    assert!(!h.state().ui.gains_all);
}

#[test]
fn an_invalid_beta_is_refused_shown_and_never_sent() {
    let mut h = gains_harness();
    h.run();
    h.get_by_label("β").set_value_accesskit(2.5);
    h.run();
    h.run();
    assert!(h.state().out.is_empty(), "an invalid β was sent: {:?}", h.state().out);
    let err = h.state().ui.gains_error.clone().unwrap_or_default();
    assert!(err.contains("controllers.surface.phi.beta") && err.contains("1 < beta < 2"), "{err}");
    h.get_by_label_contains("not sent");
}

#[test]
fn switching_the_controller_emits_exactly_one_command() {
    let mut h = Harness::new_ui_state(
        |ui, p: &mut Panel| {
            if let Some(c) = controller_ui(ui, p.kind) {
                p.kind = match &c {
                    Command::Edit(Edit::Controller(k)) => *k,
                    _ => p.kind,
                };
                p.out.push(c);
            }
        },
        panel(),
    );
    h.run();
    h.get_by_label("sign").click();
    h.run();
    h.run();
    let p = h.state();
    assert_eq!(p.out, vec![Command::Edit(Edit::Controller(ControllerKind::AbftsmcSign))]);
}

#[test]
fn unticking_the_disturbances_emits_one_command_with_them_off() {
    let mut h = Harness::new_ui_state(
        |ui, p: &mut Panel| {
            if let Some(c) = quadlab::ui::run::disturbance_ui(ui, &mut p.ui) {
                p.out.push(c);
            }
        },
        Panel { ui: UiState::for_scenario(&builtin_default().unwrap()), ..panel() },
    );
    h.run();
    h.get_by_label("Table 2 disturbances").click();
    h.run();
    let p = h.state();
    assert_eq!(p.out.len(), 1, "{:?}", p.out);
    let Command::Edit(Edit::Disturbance(d)) = &p.out[0] else { panic!("{:?}", p.out[0]) };
    assert!(!d.enabled);
    assert_eq!((d.amplitude_scale, d.frequency_scale), (1.0, 1.0));
}

fn flight_harness() -> Harness<'static, Panel> {
    Harness::new_ui_state(
        |ui, p: &mut Panel| {
            p.out.extend(quadlab::ui::flight::flight_ui(ui, &mut p.ui, &p.scenario));
            if let Some(c) = quadlab::ui::flight::uncertainty_ui(ui, &mut p.ui, &p.scenario) {
                p.out.push(c);
            }
        },
        Panel { ui: UiState::for_scenario(&builtin_default().unwrap()), ..panel() },
    )
}

#[test]
fn switching_to_attitude_mode_and_the_channel_site_emits_one_command_each() {
    use quadlab::sim::faults::FaultSite;
    use quadlab::sim::scenario::Mode;
    let mut h = flight_harness();
    h.run();
    // Clicking the mode already flown sends nothing.
    h.get_by_label("position").click();
    h.run();
    assert!(h.state().out.is_empty(), "{:?}", h.state().out);
    h.get_by_label("attitude").click();
    h.run();
    h.get_by_label("channel").click();
    h.run();
    h.run();
    let p = h.state();
    assert_eq!(p.out, vec![Command::Edit(Edit::Mode(Mode::Attitude)), Command::Edit(Edit::Site(FaultSite::Channel))]);
    assert_eq!((p.ui.flight.mode, p.ui.flight.site), (Mode::Attitude, FaultSite::Channel));
}

#[test]
fn a_mass_scale_edit_emits_one_uncertainty_command() {
    let mut h = flight_harness();
    h.run();
    h.get_by_role_and_label(egui::accesskit::Role::Slider, "mass ×").set_value_accesskit(1.5);
    h.run();
    h.run();
    let p = h.state();
    assert_eq!(p.out.len(), 1, "{:?}", p.out);
    let Command::Edit(Edit::Uncertainty(u)) = &p.out[0] else { panic!("{:?}", p.out[0]) };
    assert_eq!(u.mass_scale, 1.5);
    assert_eq!(u.inertia_scale, p.scenario.uncertainty.inertia_scale);
}

#[test]
fn choosing_a_reference_preset_emits_that_trajectory() {
    use quadlab::ui::flight::ReferenceChoice;
    let mut h = flight_harness();
    h.run();
    h.get_by_label("reference").click();
    h.run();
    h.get_by_label(ReferenceChoice::Circle.label()).click();
    h.run();
    h.run();
    let p = h.state();
    assert_eq!(p.out, vec![Command::Edit(Edit::Reference(ReferenceChoice::Circle.reference(&p.scenario)))]);
}

fn load_harness(path: &str) -> Harness<'static, Panel> {
    let mut p = panel();
    p.ui.load_path = path.to_string();
    Harness::new_ui_state(
        |ui, p: &mut Panel| {
            // The panel asks; the window carries the request out after the pass, as here.
            if let Some(r) = quadlab::ui::flight::load_ui(ui, &mut p.ui)
                && let Some(c) = quadlab::app::load::carry_out(&mut p.ui, &r)
            {
                p.out.push(c);
            }
        },
        p,
    )
}

#[test]
fn loading_a_bad_scenario_file_names_the_file_and_the_key_and_sends_nothing() {
    let dir = std::env::temp_dir().join(format!("quadlab-ui-load-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "name = \"bad\"\nduration_s = -1\n").unwrap();
    let mut h = load_harness(bad.to_str().unwrap());
    h.run();
    h.get_by_label("load").click();
    h.run();
    h.run();
    let err = h.state().ui.load_error.clone().unwrap_or_default();
    assert!(err.contains("bad.toml") && err.contains("duration_s"), "{err}");
    assert!(h.state().out.is_empty(), "{:?}", h.state().out);
    h.get_by_label_contains("duration_s");

    let good = dir.join("good.toml");
    std::fs::write(&good, "name = \"good\"\nduration_s = 5\ncontroller = \"pid\"\n").unwrap();
    let mut h = load_harness(good.to_str().unwrap());
    h.run();
    h.get_by_label("load").click();
    h.run();
    let p = h.state();
    assert_eq!(p.out.len(), 1, "{:?}", p.out);
    let Command::Load(s) = &p.out[0] else { panic!("{:?}", p.out[0]) };
    assert_eq!((s.name.as_str(), s.duration_s, s.controller), ("good", 5.0, ControllerKind::Pid));
    assert_eq!(p.ui.load_error, None);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_menu_offers_stsmc_and_its_panel_is_generated_from_its_declarations() {
    let mut h = Harness::new_ui_state(
        |ui, p: &mut Panel| {
            if let Some(c) = controller_ui(ui, p.kind) {
                p.out.push(c);
            }
        },
        panel(),
    );
    h.run();
    h.get_by_label("controller").click();
    h.run();
    h.get_by_label("stsmc").click();
    h.run();
    assert_eq!(h.state().out, vec![Command::Edit(Edit::Controller(ControllerKind::STSMC))]);

    let mut h = Harness::new_ui_state(
        |ui, p: &mut Panel| {
            if let Some(c) = gains_ui(ui, &mut p.ui, &p.scenario, p.kind) {
                p.out.push(c);
            }
        },
        Panel { kind: ControllerKind::STSMC, ..panel() },
    );
    h.run();
    // Labelled with name and unit; φ is the channel shown by default.
    h.get_by_label("k1 ((m or rad)^1/2 / s^3/2)").set_value_accesskit(30.0);
    h.run();
    let ControllerKind::Registered(id) = ControllerKind::STSMC else { panic!("registered") };
    {
        let p = h.state();
        assert_eq!(p.out.len(), 1, "{:?}", p.out);
        let Command::Edit(Edit::Gains(edit)) = &p.out[0] else { panic!("{:?}", p.out[0]) };
        assert_eq!(edit.gains().laws.get(id, Channel::Phi, 1), 30.0);
        assert_eq!(edit.gains().laws.get(id, Channel::Z, 1), p.scenario.gains.laws.get(id, Channel::Z, 1));
    }
    // A value that breaks the declared rule is shown with the rule and not sent.
    h.get_by_label("w_max (m/s² or rad/s²)").set_value_accesskit(-1.0);
    h.run();
    h.run();
    assert_eq!(h.state().out.len(), 1, "the invalid w_max was sent: {:?}", h.state().out);
    let err = h.state().ui.gains_error.clone().unwrap_or_default();
    assert!(err.contains("controllers.stsmc.phi.w_max") && err.contains("0 < w_max"), "{err}");
    h.get_by_label_contains("not sent");
}
