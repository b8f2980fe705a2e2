//! The tune panel under egui_kittest (issue 15, item 4): start is offered only with a gain
//! ticked and asks for exactly the ticked gains of the law flying; a running search shows its
//! progress and a cancel; a result flies as a ghost with the tuned gains, and applies as one
//! checked gains edit that the gains panel follows; a result for another law is not applied.
#![cfg(feature = "gui")] // the panels (egui): only with the `gui` feature
#![allow(clippy::unwrap_used)]

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use quadlab::runtime::Command;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::scenario::{Scenario, builtin_default};
use quadlab::sim::simulator::Edit;
use quadlab::tune::optimise::Generation;
use quadlab::ui::UiState;
use quadlab::ui::tune::{DEFAULT_BUDGET, TuneProgress, TuneRequest, TuneResult, tune_ui};

const EPSILON: &str = "controllers.barrier.all.epsilon";

struct Panel {
    ui: UiState,
    scenario: Scenario,
    kind: ControllerKind,
    requests: Vec<TuneRequest>,
    out: Vec<Command>,
}

fn harness(kind: ControllerKind) -> Harness<'static, Panel> {
    let scenario = builtin_default().unwrap();
    let panel = Panel { ui: UiState::new(scenario.gains), scenario, kind, requests: Vec::new(), out: Vec::new() };
    Harness::builder().with_size(egui::vec2(320.0, 900.0)).build_ui_state(
        |ui, p: &mut Panel| {
            let (r, c) = tune_ui(ui, &mut p.ui, &p.scenario, p.kind);
            p.requests.extend(r);
            p.out.extend(c);
        },
        panel,
    )
}

/// A result for `kind` whose every ε is doubled.
fn result(h: &Harness<'_, Panel>, kind: ControllerKind) -> TuneResult {
    let mut gains = h.state().scenario.gains;
    for c in quadlab::sim::channels::Channel::ALL {
        gains.barrier.get_mut(c).epsilon *= 2.0;
    }
    TuneResult {
        kind,
        gains,
        values: vec![(EPSILON.replace("all", "z"), 0.1, 0.2)],
        start_cost: 1.1,
        tuned_cost: 0.9,
        evals: 24,
        generations: vec![
            Generation { evals: 12, best: 1.0, median: 1.5 },
            Generation { evals: 24, best: 0.9, median: 1.2 },
        ],
        interrupted: false,
    }
}

#[test]
fn start_asks_for_the_ticked_gains_of_the_law_flying_and_nothing_before_one_is_ticked() {
    let mut h = harness(ControllerKind::Abftsmc);
    h.run();
    h.get_by_label("start tuning").click();
    h.run();
    assert!(h.state().requests.is_empty(), "start with nothing ticked: {:?}", h.state().requests);
    h.get_by_label("ε (barrier)").click();
    h.run();
    h.get_by_label("start tuning").click();
    h.run();
    let p = h.state();
    let start = TuneRequest::Start {
        kind: ControllerKind::Abftsmc,
        gains: Box::new(p.scenario.gains),
        entries: vec![EPSILON.into()],
        budget: DEFAULT_BUDGET,
    };
    assert_eq!(p.requests, [start]);
    assert!(p.out.is_empty());
}

#[test]
fn a_running_search_shows_its_candidates_and_cancels() {
    let mut h = harness(ControllerKind::Abftsmc);
    h.state_mut().ui.tune.job = Some(TuneProgress {
        budget: 40,
        start_cost: Some(1.1),
        generations: vec![Generation { evals: 12, best: 1.0, median: 1.5 }],
        cancelling: false,
    });
    h.run();
    h.get_by_label_contains("12 / 40 candidates");
    h.get_by_label("cancel").click();
    h.run();
    assert_eq!(h.state().requests, [TuneRequest::Cancel]);
}

#[test]
fn a_result_flies_as_a_ghost_and_applies_as_one_checked_gains_edit() {
    let mut h = harness(ControllerKind::Abftsmc);
    let r = result(&h, ControllerKind::Abftsmc);
    h.state_mut().ui.tune.result = Some(r.clone());
    h.run();
    h.get_by_label_contains("start cost 1.1000, tuned 0.9000 (-18.2 %)");
    h.get_by_label("fly as ghost").click();
    h.run();
    let Some(Command::AddGhost(g)) = h.state().out.first() else { panic!("{:?}", h.state().out) };
    assert_eq!((g.controller, g.gains), (ControllerKind::Abftsmc, Some(r.gains)));
    h.get_by_label("apply").click();
    h.run();
    let p = h.state();
    assert_eq!(p.out.len(), 2, "{:?}", p.out);
    let Command::Edit(Edit::Gains(e)) = &p.out[1] else { panic!("{:?}", p.out[1]) };
    assert_eq!(e.gains(), r.gains);
    assert_eq!(p.ui.gains, r.gains, "the gains panel follows the applied gains");
}

#[test]
fn a_result_for_another_law_flies_as_a_ghost_but_is_not_applied() {
    let mut h = harness(ControllerKind::Abftsmc);
    h.state_mut().ui.tune.result = Some(result(&h, ControllerKind::AbftsmcSign));
    h.run();
    h.get_by_label_contains("switch to it to apply");
    h.get_by_label("apply").click();
    h.run();
    assert!(h.state().out.is_empty(), "{:?}", h.state().out);
    let mut a =
        quadlab::ui::tune::apply_tuned(&mut h.state_mut().ui, &builtin_default().unwrap(), ControllerKind::Abftsmc);
    assert!(a.take().is_none());
    assert!(h.state().ui.tune.message.as_deref().unwrap_or("").contains("not applied"));
}
