//! The tune panel (issue 15, item 4): tick the flying law's gains to free (each on all four
//! channels, the rows from its declarations, [`crate::tune::window::choices`]), set a budget,
//! start a CMA-ES search on the scenario flying (the app runs it in the background,
//! `app/tune_job.rs`), watch its cost per generation, then fly the tuned gains as a ghost beside
//! the vehicle or apply them (an edit like the gains panel's: checked, then logged). Nothing
//! here starts a thread: start and cancel are requests.

use egui::Ui;
use egui_plot::{GridMark, HLine, Legend, Line, Plot, PlotPoints, Points};

use crate::runtime::Command;
use crate::sim::control::ControllerKind;
use crate::sim::control::gains::ControllerGains;
use crate::sim::ghost::GhostSpec;
use crate::sim::scenario::Scenario;
use crate::sim::simulator::Edit;
use crate::tune::optimise::Generation;
use crate::tune::window::{choices, train_span_s};

use super::state::UiState;

/// The budget the panel starts with (candidates flown).
pub const DEFAULT_BUDGET: usize = 40;
/// The most the panel lets one search fly.
pub const MAX_BUDGET: usize = 2000;

/// What the panel asks of the app.
#[derive(Clone, Debug, PartialEq)]
pub enum TuneRequest {
    /// Tune `entries` (`controllers.<table>.all.<key>`) of `kind` from `gains` on the scenario
    /// flying, flying at most `budget` candidates.
    Start {
        /// The law tuned.
        kind: ControllerKind,
        /// The gains it starts from (the panel's).
        gains: Box<ControllerGains>,
        /// The rows ticked.
        entries: Vec<String>,
        /// At most this many candidates.
        budget: usize,
    },
    /// Stop at the end of the generation flying (the best so far is kept).
    Cancel,
}

/// Where a search stands (the app fills it in each frame).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct TuneProgress {
    /// Candidates it may fly.
    pub budget: usize,
    /// The starting gains' cost, once flown.
    pub start_cost: Option<f64>,
    /// Each generation's costs so far.
    pub generations: Vec<Generation>,
    /// A cancel was asked for.
    pub cancelling: bool,
}

/// A finished (or cancelled) search.
#[derive(Clone, Debug, PartialEq)]
pub struct TuneResult {
    /// The law tuned.
    pub kind: ControllerKind,
    /// Its whole gains, the free ones tuned.
    pub gains: ControllerGains,
    /// Each free parameter: key, start, tuned.
    pub values: Vec<(String, f64, f64)>,
    /// The starting gains' cost and the tuned gains' (on the training case).
    pub start_cost: f64,
    /// The tuned gains' cost.
    pub tuned_cost: f64,
    /// Candidates flown.
    pub evals: usize,
    /// Each generation's costs.
    pub generations: Vec<Generation>,
    /// A cancel ended it early.
    pub interrupted: bool,
}

/// What the panel keeps between frames.
#[derive(Clone, Debug, PartialEq)]
pub struct TuneState {
    /// The rows ticked (entries of the flying law).
    pub ticked: Vec<String>,
    /// The budget typed in.
    pub budget: usize,
    /// The search, while one runs.
    pub job: Option<TuneProgress>,
    /// The last search's result.
    pub result: Option<TuneResult>,
    /// How the last start, end, ghost or apply went.
    pub message: Option<String>,
}

impl Default for TuneState {
    fn default() -> Self {
        TuneState { ticked: Vec::new(), budget: DEFAULT_BUDGET, job: None, result: None, message: None }
    }
}

const WARN: egui::Color32 = egui::Color32::from_rgb(0xD5, 0x5E, 0x00);

/// The side panel's section; returns the request and the commands (ghost, apply) it made.
pub fn tune_ui(
    ui: &mut Ui,
    state: &mut UiState,
    scenario: &Scenario,
    kind: ControllerKind,
) -> (Option<TuneRequest>, Vec<Command>) {
    let rows = choices(kind);
    let t = &mut state.tune;
    // Rows of another law (the controller was switched) are not this law's to tune.
    t.ticked.retain(|e| rows.iter().any(|r| &r.entry == e));
    let mut request = None;
    let running = t.job.is_some();
    ui.label(format!(
        "tune {}'s gains on this scenario (its first {} s), each ticked gain on all four channels:",
        kind.name(),
        train_span_s(scenario)
    ));
    ui.add_enabled_ui(!running, |ui| {
        egui::Grid::new("tune-rows").num_columns(2).show(ui, |ui| {
            for (i, r) in rows.iter().enumerate() {
                let mut on = t.ticked.contains(&r.entry);
                if ui.checkbox(&mut on, &r.label).on_hover_text(r.description).changed() {
                    if on {
                        t.ticked.push(r.entry.clone());
                    } else {
                        t.ticked.retain(|e| e != &r.entry);
                    }
                }
                if i % 2 == 1 {
                    ui.end_row();
                }
            }
        });
        ui.horizontal(|ui| {
            ui.label("budget");
            ui.add(egui::DragValue::new(&mut t.budget).range(2..=MAX_BUDGET).suffix(" candidates"));
        });
    });
    ui.weak("no validation cases here: the tuned gains may fit this one flight only (quadlab tune checks them)");
    match &t.job {
        Some(p) => {
            let flown = p.generations.last().map_or(0, |g| g.evals);
            let fraction = flown as f32 / p.budget.max(1) as f32;
            let text = match p.start_cost {
                None => "flying the starting gains".to_string(),
                Some(_) => format!("{flown} / {} candidates", p.budget),
            };
            ui.add(egui::ProgressBar::new(fraction).text(text));
            if ui.add_enabled(!p.cancelling, egui::Button::new("cancel")).clicked() {
                request = Some(TuneRequest::Cancel);
            }
            if let Some(start) = p.start_cost {
                cost_plot(ui, &p.generations, start);
            }
        }
        None => {
            let start = ui
                .add_enabled(!t.ticked.is_empty(), egui::Button::new("start tuning"))
                .on_hover_text("CMA-ES on a background thread; the vehicle keeps flying");
            if start.clicked() {
                let entries = rows.iter().filter(|r| t.ticked.contains(&r.entry)).map(|r| r.entry.clone()).collect();
                request = Some(TuneRequest::Start { kind, gains: Box::new(state.gains), entries, budget: t.budget });
            }
        }
    }
    let commands = result_ui(ui, state, scenario, kind);
    if let Some(m) = &state.tune.message {
        ui.label(m);
    }
    (request, commands)
}

/// The last result: its costs, values and plot, and the ghost and apply buttons.
fn result_ui(ui: &mut Ui, state: &mut UiState, scenario: &Scenario, kind: ControllerKind) -> Vec<Command> {
    let mut out = Vec::new();
    let Some(r) = &state.tune.result else { return out };
    if state.tune.job.is_none() {
        cost_plot(ui, &r.generations, r.start_cost);
    }
    let change = if r.start_cost > 0.0 { 100.0 * (r.tuned_cost / r.start_cost - 1.0) } else { 0.0 };
    let cut = if r.interrupted { ", cancelled" } else { "" };
    ui.label(format!(
        "start cost {:.4}, tuned {:.4} ({change:+.1} %) after {} candidates{cut}",
        r.start_cost, r.tuned_cost, r.evals
    ));
    egui::Grid::new("tune-values").striped(true).show(ui, |ui| {
        ui.label("gain");
        ui.label("start");
        ui.label("tuned");
        ui.end_row();
        for (key, a, b) in &r.values {
            ui.label(key.strip_prefix("controllers.").unwrap_or(key));
            ui.monospace(format!("{a:.4}"));
            ui.monospace(format!("{b:.4}"));
            ui.end_row();
        }
    });
    let law = r.kind;
    ui.horizontal(|ui| {
        if ui.button("fly as ghost").on_hover_text("beside the vehicle, from t = 0, with the tuned gains").clicked() {
            out.extend(fly_ghost(&mut state.tune));
        }
        let apply = ui
            .add_enabled(law == kind, egui::Button::new("apply"))
            .on_hover_text("send the tuned gains to the vehicle now (logged, as a gains edit)");
        if apply.clicked() {
            out.extend(apply_tuned(state, scenario, kind));
        }
    });
    if law != kind {
        ui.colored_label(WARN, format!("tuned for {}; switch to it to apply", law.name()));
    }
    out
}

/// The command that flies the last result as a ghost (none without a result); said in the panel.
pub fn fly_ghost(t: &mut TuneState) -> Option<Command> {
    let r = t.result.as_ref()?;
    t.message = Some(format!("flying the tuned {} as a ghost", r.kind.name()));
    Some(Command::AddGhost(Box::new(GhostSpec { controller: r.kind, gains: Some(r.gains) })))
}

/// The edit that applies the last result to the vehicle flying `kind`, checked by the scenario
/// rules as the gains panel's edits are; the panel's gains follow. None (and why, in the panel)
/// without a result, for another law, or where the gains break a rule.
pub fn apply_tuned(state: &mut UiState, scenario: &Scenario, kind: ControllerKind) -> Option<Command> {
    let t = &mut state.tune;
    let r = t.result.as_ref()?;
    if r.kind != kind {
        t.message = Some(format!("not applied: tuned for {}, flying {}", r.kind.name(), kind.name()));
        return None;
    }
    let gains = r.gains;
    match super::gains::check_gains(scenario, &gains) {
        Ok(()) => {
            t.message = Some("tuned gains applied".into());
            state.gains = gains;
            state.gains_error = None;
            Some(Command::Edit(Edit::Gains(gains.into())))
        }
        Err(e) => {
            t.message = Some(format!("not applied: {e}"));
            None
        }
    }
}

/// The cost per generation against candidates flown, on a log scale: the best so far (the start
/// included), each generation's median, and the start as a line.
fn cost_plot(ui: &mut Ui, generations: &[Generation], start: f64) {
    let log = |c: f64| c.log10();
    let mut best = start;
    let mut best_line = vec![[0.0, log(start)]];
    let mut median = Vec::new();
    for g in generations {
        best = best.min(g.best);
        best_line.push([g.evals as f64, log(best)]);
        if g.median.is_finite() && g.median > 0.0 {
            median.push([g.evals as f64, log(g.median)]);
        }
    }
    let axis = |m: GridMark, _: &std::ops::RangeInclusive<f64>| format!("{:.3}", 10f64.powf(m.value));
    Plot::new("tune-cost")
        .height(150.0)
        .legend(Legend::default())
        .y_axis_formatter(axis)
        .x_axis_label("candidates flown")
        .show(ui, |p| {
            p.line(Line::new("best so far", PlotPoints::from(best_line)).width(2.0));
            p.line(Line::new("generation median", PlotPoints::from(median.clone())));
            p.points(Points::new("generation median", PlotPoints::from(median)).radius(2.5));
            p.hline(HLine::new("start", log(start)));
        });
}
