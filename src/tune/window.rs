//! Tuning from the window (issue 15, item 4): the gains the panel offers to free (one row per
//! declared parameter of the flying law, freed on all four channels), and the spec a panel's
//! choice makes: one training case, the scenario flying with the panel's gains, cut to
//! [`train_span_s`]; no validation cases (the panel says so), the default cost.

use super::cost::Weights;
use super::params::{FreeParam, expand};
use super::spec::{Case, TuneSpec};
use crate::sim::control::ControllerKind;
use crate::sim::control::gains::ControllerGains;
use crate::sim::scenario::Scenario;
use crate::sim::simulator::Sim;

/// The window trains on this much of the scenario (s) at least, where it lasts that long.
pub const TRAIN_S: f64 = 30.0;
/// And on this much (s) after its last fault's onset or end: a tune under faults sees them.
pub const AFTER_FAULT_S: f64 = 10.0;

/// The span a window tune flies of `scenario` (s): [`TRAIN_S`], or longer to keep every fault
/// and [`AFTER_FAULT_S`] after it, never more than the scenario's duration. Each candidate flies
/// it whole, so it is kept short.
pub fn train_span_s(scenario: &Scenario) -> f64 {
    let last = scenario.faults.iter().map(|f| f.end_s.unwrap_or(f.start_s)).fold(0.0, f64::max);
    TRAIN_S.max(last + AFTER_FAULT_S).min(scenario.duration_s)
}

/// One row the panel offers: a declared parameter of the flying law.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Choice {
    /// What `free` names it by: `controllers.<table>.all.<key>`.
    pub entry: String,
    /// Its label: the symbol and the table (`ε (barrier)`).
    pub label: String,
    /// Its one-sentence description.
    pub description: &'static str,
}

/// The rows for `kind`, in the declarations' order ([`super::params::declared_params`]).
pub fn choices(kind: ControllerKind) -> Vec<Choice> {
    super::params::declared_params(kind)
        .into_iter()
        .map(|(table, p, symbol)| Choice {
            entry: format!("controllers.{table}.all.{}", p.name),
            // A built-in's symbol with its table (`ε (barrier)`); a registered law's name alone.
            label: symbol.map_or_else(|| p.name.to_string(), |s| format!("{s} ({table})")),
            description: p.description,
        })
        .collect()
}

/// The spec of a window tune: `kind`'s `entries` (as in a spec's `free`) freed, trained on
/// `scenario` flown from `gains` for [`train_span_s`]; why not, if an entry is no parameter of
/// the law or the gains break a rule.
pub fn window_spec(
    scenario: &Scenario,
    gains: &ControllerGains,
    kind: ControllerKind,
    entries: &[String],
) -> Result<TuneSpec, String> {
    if entries.is_empty() {
        return Err("tick at least one gain to tune".into());
    }
    let mut free: Vec<FreeParam> = Vec::new();
    for e in entries {
        for p in expand(kind, e)? {
            if !free.iter().any(|q| q.key == p.key) {
                free.push(p);
            }
        }
    }
    let mut s = scenario.clone();
    s.gains = *gains;
    s.controller = kind;
    s.duration_s = train_span_s(scenario);
    Sim::new(&s, kind).map_err(|v| format!("the gains flying break a rule: {}: {}", v.field, v.rule))?;
    let name = format!("{} (first {} s)", scenario.name, s.duration_s);
    Ok(TuneSpec {
        kind,
        free,
        train: vec![Case { name, scenario: s }],
        validate: Vec::new(),
        weights: Weights::default(),
    })
}

/// `gains` with the free parameters of `spec` set to `values`.
pub fn with_values(spec: &TuneSpec, gains: &ControllerGains, values: &[f64]) -> ControllerGains {
    let mut g = *gains;
    for (p, &v) in spec.free.iter().zip(values) {
        p.set(&mut g, v);
    }
    g
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::scenario::builtin_default;

    #[test]
    fn the_span_keeps_every_fault_and_ten_seconds_after_it_within_the_duration() {
        let mut s = builtin_default().unwrap();
        s.duration_s = 100.0;
        s.faults.truncate(1);
        s.faults[0].start_s = 40.0;
        s.faults[0].end_s = None;
        assert_eq!(train_span_s(&s), 50.0);
        s.faults[0].end_s = Some(45.0);
        assert_eq!(train_span_s(&s), 55.0);
        s.duration_s = 52.0;
        assert_eq!(train_span_s(&s), 52.0);
        s.faults.clear();
        assert_eq!(train_span_s(&s), TRAIN_S);
        s.duration_s = 4.0;
        assert_eq!(train_span_s(&s), 4.0);
    }

    #[test]
    fn every_offered_row_expands_to_four_free_parameters() {
        for k in [ControllerKind::Abftsmc, ControllerKind::from_name("stsmc").unwrap()] {
            let rows = choices(k);
            assert!(!rows.is_empty(), "{k:?} offers nothing");
            for r in rows {
                assert_eq!(expand(k, &r.entry).map(|v| v.len()), Ok(4), "{}", r.entry);
            }
        }
        // A built-in's row is its symbol and table; a registered law's, its parameter's name.
        assert!(choices(ControllerKind::Abftsmc).iter().any(|r| r.label == "ε (barrier)"));
        let st = ControllerKind::from_name("stsmc").unwrap();
        assert!(choices(st).iter().all(|r| !r.label.contains('(')), "{:?}", choices(st));
    }

    #[test]
    fn a_window_spec_trains_on_the_scenario_cut_to_30_s_with_the_panel_gains() {
        let mut s = builtin_default().unwrap();
        s.duration_s = 60.0;
        s.faults.truncate(1);
        s.faults[0].start_s = 5.0;
        s.faults[0].end_s = None;
        let mut g = s.gains;
        g.barrier.z.epsilon *= 1.5;
        let spec = window_spec(&s, &g, ControllerKind::Abftsmc, &["controllers.barrier.all.epsilon".into()]).unwrap();
        assert_eq!(spec.free.len(), 4);
        assert!(spec.validate.is_empty());
        assert_eq!(spec.train[0].scenario.duration_s, TRAIN_S);
        assert_eq!(spec.start()[0], g.barrier.z.epsilon);
        let back = with_values(&spec, &g, &spec.start());
        assert_eq!(back, g);
        assert!(window_spec(&s, &g, ControllerKind::Abftsmc, &[]).is_err());
        assert!(window_spec(&s, &g, ControllerKind::Abftsmc, &["controllers.nope.all.x".into()]).is_err());
    }
}
