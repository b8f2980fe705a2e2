//! The cost a tuner minimises (issue 15, item 1). For each training case, flown with a
//! candidate's gains: `itae_weight` times the mean over the six outputs of the post-fault ITAE
//! (the whole run's for a case without a fault) divided by the starting gains' value on that
//! case, plus `tv_weight` times the mean over the four channels of TV(u)/s likewise divided,
//! plus `lost_penalty` if the case loses control; the cost is the sum over the cases. A term
//! whose starting value is zero is left out. The starting gains thus cost
//! `cases · (itae_weight + tv_weight)` plus their own penalties. A candidate that breaks a rule
//! of the law is never flown: it costs +∞.

use super::params::FreeParam;
use super::spec::{Case, TuneSpec};
use crate::sim::channels::{Channel, Output};
use crate::sim::control::ControllerKind;
use crate::sim::scenario::{Violation, check_edit};
use crate::sim::simulator::{Edit, RunReport, Sim};
use serde::Deserialize;

/// `[cost]`: the weights of the cost's terms.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Weights {
    /// The weight of the normalised post-fault ITAE.
    pub itae_weight: f64,
    /// The weight of the normalised TV(u)/s: the price of chattering.
    pub tv_weight: f64,
    /// Added per case that loses control.
    pub lost_penalty: f64,
}

impl Default for Weights {
    fn default() -> Self {
        Weights { itae_weight: 1.0, tv_weight: 0.1, lost_penalty: 1000.0 }
    }
}

impl Weights {
    /// Every weight finite and >= 0, and some term weighed.
    pub fn check(&self) -> Result<(), Violation> {
        for (k, v) in
            [("itae_weight", self.itae_weight), ("tv_weight", self.tv_weight), ("lost_penalty", self.lost_penalty)]
        {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Violation::new(format!("cost.{k}"), format!("must be a finite number >= 0 (got {v})")));
            }
        }
        if self.itae_weight == 0.0 && self.tv_weight == 0.0 {
            return Err(Violation::new(
                "cost.itae_weight",
                "itae_weight and tv_weight are both 0: nothing to minimise",
            ));
        }
        Ok(())
    }
}

/// The ITAE per output that the cost counts: post-fault where the case has a fault.
pub fn itae(r: &RunReport) -> [f64; 6] {
    let ix = if r.fault_time_s.is_some() { &r.post_fault_indices } else { &r.indices };
    Output::ALL.map(|o| ix.get(o).itae)
}

/// TV(u)/s per channel.
pub fn tv(r: &RunReport) -> [f64; 4] {
    Channel::ALL.map(|c| *r.chattering.tv_u_per_s.get(c))
}

/// `case` flown by `kind` with the free parameters at `values`; the broken rule if the
/// candidate (or the case with it) breaks one.
pub fn fly(kind: ControllerKind, free: &[FreeParam], values: &[f64], case: &Case) -> Result<RunReport, String> {
    let mut s = case.scenario.clone();
    for (p, &v) in free.iter().zip(values) {
        p.set(&mut s.gains, v);
    }
    check_edit(&case.scenario, &Edit::Gains(s.gains.into())).map_err(|v| format!("{}: {}", v.field, v.rule))?;
    let mut sim = Sim::new(&s, kind).map_err(|v| format!("{}: {}", v.field, v.rule))?;
    Ok(sim.run(|_| {}))
}

/// The starting gains' figures on one case: what the cost divides by.
#[derive(Clone, Debug)]
pub struct Baseline {
    itae: [f64; 6],
    tv: [f64; 4],
}

impl Baseline {
    /// From the starting gains' report.
    pub fn of(r: &RunReport) -> Baseline {
        Baseline { itae: itae(r), tv: tv(r) }
    }
}

/// The mean of `v[i] / base[i]` over the terms whose base is positive (0 when none is).
fn ratio_mean(v: &[f64], base: &[f64]) -> f64 {
    let terms: Vec<f64> = v.iter().zip(base).filter(|(_, b)| **b > 0.0).map(|(x, b)| x / b).collect();
    if terms.is_empty() { 0.0 } else { terms.iter().sum::<f64>() / terms.len() as f64 }
}

/// One case's cost for its report `r` against its baseline.
pub fn case_cost(w: &Weights, base: &Baseline, r: &RunReport) -> f64 {
    let lost = if r.lost_control.is_some() { w.lost_penalty } else { 0.0 };
    w.itae_weight * ratio_mean(&itae(r), &base.itae) + w.tv_weight * ratio_mean(&tv(r), &base.tv) + lost
}

/// The cost of `values` on `cases` (in order, so the sum is the same bit for bit however the
/// candidates are scheduled): +∞ for a candidate that breaks a rule on any case.
pub fn cost(kind: ControllerKind, free: &[FreeParam], values: &[f64], w: &Weights, cases: &[(Case, Baseline)]) -> f64 {
    let mut total = 0.0;
    for (case, base) in cases {
        match fly(kind, free, values, case) {
            Ok(r) => total += case_cost(w, base, &r),
            Err(_) => return f64::INFINITY,
        }
    }
    total
}

/// The training cases with their baselines (the starting gains flown on each, in order) and
/// the starting gains' cost; the rule the start breaks on a case, if any.
pub fn train_baselines(spec: &TuneSpec) -> Result<(Vec<(Case, Baseline)>, f64), String> {
    let start = spec.start();
    let mut out = Vec::with_capacity(spec.train.len());
    let mut start_cost = 0.0;
    for c in &spec.train {
        let r = fly(spec.kind, &spec.free, &start, c)
            .map_err(|rule| format!("training case {}: the starting gains break a rule: {rule}", c.name))?;
        let base = Baseline::of(&r);
        start_cost += case_cost(&spec.weights, &base, &r);
        out.push((c.clone(), base));
    }
    Ok((out, start_cost))
}
