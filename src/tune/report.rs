//! What a search leaves (issue 15, item 3): `tuned.toml`, the free parameters' tuned values as
//! a scenario's `[controllers.<table>.<channel>]` tables (what `compare --gains`, scenario files,
//! the window's load and session logs read), and `tune.md` beside it: the cost's definition,
//! the starting and tuned gains, the cost per generation (`tune-cost.png`, `.svg`) and
//! before/after tables of every index, TV(u)/s and lost control on the training and the
//! validation cases.

use super::cost::{Baseline, case_cost, fly};
use super::optimise::Outcome;
use super::plot::CostPlot;
use super::spec::{Case, TuneSpec};
use crate::sim::channels::{Channel, Output};
use crate::sim::simulator::RunReport;
use crate::sweep::maps::render;
use std::fmt::Write as _;

/// A flight's outcome: its report, or the rule the gains break on that case.
pub type Flight = Result<RunReport, String>;

/// A set of cases flown with the starting and with the tuned gains.
pub struct Flown {
    /// The set's name (`training`, `validation`).
    pub name: &'static str,
    /// Each case's name and its two flights.
    pub cases: Vec<(String, Flight, Flight)>,
}

/// Flies `cases` with the start and `tuned` (on the calling thread, in order).
pub fn fly_set(spec: &TuneSpec, name: &'static str, cases: &[Case], tuned: &[f64]) -> Flown {
    let start = spec.start();
    let cases = cases
        .iter()
        .map(|c| (c.name.clone(), fly(spec.kind, &spec.free, &start, c), fly(spec.kind, &spec.free, tuned, c)))
        .collect();
    Flown { name, cases }
}

/// The cost of `set`'s flights (start, tuned): each case against its start's baseline; an
/// invalid flight costs +∞.
pub fn set_costs(spec: &TuneSpec, set: &Flown) -> (f64, f64) {
    let (mut a, mut b) = (0.0, 0.0);
    for (_, s, t) in &set.cases {
        let Ok(s) = s else { return (f64::INFINITY, f64::INFINITY) };
        let base = Baseline::of(s);
        a += case_cost(&spec.weights, &base, s);
        b += t.as_ref().map_or(f64::INFINITY, |t| case_cost(&spec.weights, &base, t));
    }
    (a, b)
}

/// `tuned.toml`: one `[controllers.<table>.<channel>]` table per free parameter's table and
/// channel, the values in Rust's shortest round-trip form (read back bit for bit).
pub fn tuned_toml(spec: &TuneSpec, values: &[f64]) -> String {
    let mut out = format!("# quadlab tune: {} gains (issue 15); layer over a scenario's gains\n", spec.kind.name());
    let mut heads: Vec<(String, Channel)> = Vec::new();
    for p in &spec.free {
        if !heads.iter().any(|(t, c)| t == p.table() && *c == p.channel) {
            heads.push((p.table().to_string(), p.channel));
        }
    }
    for (table, c) in heads {
        let _ = writeln!(out, "\n[controllers.{table}.{}]", c.name());
        for (p, v) in spec.free.iter().zip(values).filter(|(p, _)| p.table() == table && p.channel == c) {
            let _ = writeln!(out, "{} = {v:?}", p.spec.name);
        }
    }
    out
}

/// `a → b` of two figures, or the reason a flight has none.
fn pair(a: &Flight, b: &Flight, f: &dyn Fn(&RunReport) -> String) -> String {
    let one = |x: &Flight| x.as_ref().map_or_else(|_| "invalid".to_string(), f);
    format!("{} → {}", one(a), one(b))
}

/// A table's column: its title and the figure it shows of a report.
type Col = (String, Box<dyn Fn(&RunReport) -> String>);

/// A markdown table of `set`: one row per case, one column per figure.
fn table(out: &mut String, set: &Flown, title: &str, columns: &[Col]) {
    let _ = writeln!(out, "\n#### {} cases: {title} (start → tuned)\n", set.name);
    let _ = writeln!(out, "| case | {} |", columns.iter().map(|c| c.0.as_str()).collect::<Vec<_>>().join(" | "));
    let _ = writeln!(out, "|---|{}", "---|".repeat(columns.len()));
    for (name, s, t) in &set.cases {
        let cells: Vec<String> = columns.iter().map(|(_, f)| pair(s, t, f.as_ref())).collect();
        let _ = writeln!(out, "| {name} | {} |", cells.join(" | "));
    }
    for (name, s, t) in &set.cases {
        for (which, f) in [("start", s), ("tuned", t)] {
            if let Err(rule) = f {
                let _ = writeln!(out, "\n{name}, {which}: invalid: {rule}");
            }
        }
    }
}

/// A figure in short form.
fn g(v: f64) -> String {
    format!("{v:.4}")
}

/// Every index table of `set`: lost control, IAE, ISE, ITAE (whole run and post-fault) per
/// output, TV(u)/s per channel.
fn tables(out: &mut String, set: &Flown) {
    let lost: Vec<Col> = vec![
        (
            "lost".into(),
            Box::new(|r: &RunReport| {
                r.lost_control.as_ref().map_or("no".into(), |l| format!("at {:.2} s", l.t_fail_s))
            }),
        ),
        ("max rotor speed (rad/s)".into(), Box::new(|r: &RunReport| format!("{:.1}", r.max_rotor_speed_radps))),
    ];
    table(out, set, "lost control", &lost);
    for post in [false, true] {
        for (index, pick) in [("IAE", 0), ("ISE", 1), ("ITAE", 2)] {
            let cols: Vec<Col> = Output::ALL
                .iter()
                .map(|&o| {
                    let f = move |r: &RunReport| {
                        let ix = if post { r.post_fault_indices.get(o) } else { r.indices.get(o) };
                        g([ix.iae, ix.ise, ix.itae][pick])
                    };
                    (o.name().to_string(), Box::new(f) as Box<dyn Fn(&RunReport) -> String>)
                })
                .collect();
            table(out, set, &format!("{}{index}", if post { "post-fault " } else { "" }), &cols);
        }
    }
    let tv: Vec<Col> = Channel::ALL
        .iter()
        .map(|&c| {
            (format!("TV(u_{})/s", c.name()), Box::new(move |r: &RunReport| g(*r.chattering.tv_u_per_s.get(c))) as _)
        })
        .collect();
    table(out, set, "chattering", &tv);
}

/// `tune.md`.
pub fn markdown(spec: &TuneSpec, o: &Outcome, sets: &[Flown], seed: u64) -> String {
    let w = &spec.weights;
    let mut out = format!("# quadlab tune: {}\n\n", spec.kind.name());
    let _ = writeln!(
        out,
        "CMA-ES (the `cmaes` crate), seed {seed}: {} candidates in {} generations{}.\n",
        o.evals,
        o.generations.len(),
        if o.interrupted { ", stopped by a signal (the best so far)" } else { "" }
    );
    let _ = writeln!(
        out,
        "## Cost\n\nPer training case: {} × mean over the outputs x, y, z, φ, θ, ψ of the post-fault ITAE \
         (the whole run's without a fault) ÷ the starting gains' value on that case, + {} × mean over the \
         channels of TV(u)/s ÷ the start's, + {} if the case loses control; a term whose start is 0 is left \
         out. The cost is the sum over the {} training cases; a candidate that breaks a rule of the law is \
         not flown and costs +∞. The validation cases ({}) are never seen by the optimiser.\n",
        w.itae_weight,
        w.tv_weight,
        w.lost_penalty,
        spec.train.len(),
        spec.validate.len()
    );
    let _ = writeln!(out, "## Gains\n\n| parameter | box searched | start | tuned |\n|---|---|---|---|");
    for ((p, s), t) in spec.free.iter().zip(spec.start()).zip(&o.tuned) {
        let b = p.search;
        let scale = if b.log { "log" } else { "linear" };
        let _ = writeln!(out, "| {} | [{}, {}] {scale} | {s} | {t} |", p.key, b.min, b.max);
    }
    let _ = writeln!(out, "\n## Cost per generation\n\n![cost per generation](tune-cost.png) ([SVG](tune-cost.svg))\n");
    let _ = writeln!(out, "| candidates | best | median |\n|---|---|---|");
    for step in &o.generations {
        let _ = writeln!(out, "| {} | {} | {} |", step.evals, g(step.best), g(step.median));
    }
    let _ =
        writeln!(out, "\n## Before and after\n\n| set | cases | cost at the start | cost tuned |\n|---|---|---|---|");
    for set in sets {
        let (a, b) = set_costs(spec, set);
        let _ = writeln!(out, "| {} | {} | {} | {} |", set.name, set.cases.len(), g(a), g(b));
    }
    if spec.validate.is_empty() {
        let _ = writeln!(out, "\nNo validation cases: nothing checks that the tuned gains generalise.");
    }
    for set in sets {
        let _ = writeln!(out, "\n### {} cases", set.name);
        tables(&mut out, set);
    }
    out
}

/// The cost plot as (SVG text, PNG bytes).
pub fn cost_plot(o: &Outcome) -> Result<(String, Vec<u8>), String> {
    render(&CostPlot { generations: &o.generations, start_cost: o.start_cost })
}
