//! The free parameters of a tune spec (issue 15, item 1): key paths
//! `controllers.<table>.<ch|all>.<key>` of the scenario schema, or selectors
//! `<law>.<ch|all>.*` (every parameter of the law's tables on those channels), expanded
//! against the law's declarations ([`builtins`] for the built-ins, [`registry`] for a
//! registered law). `all` stands for the four channels, each its own free parameter. The box
//! searched is the declaration's [`ParamSpec::search`] unless `[bounds]` narrows it; a bound
//! outside the declared range is refused with the rule.

use crate::sim::channels::Channel;
use crate::sim::control::api::{ParamSpec, Search};
use crate::sim::control::gains::ControllerGains;
use crate::sim::control::{ControllerKind, LawId, builtins, registry};
use crate::sweep::keys::nearest;

/// Where a free parameter's value lives in [`ControllerGains`].
#[derive(Clone, Copy, Debug)]
enum Slot {
    /// A built-in gain.
    Builtin(&'static builtins::BuiltinParam),
    /// Parameter `index` of a registered law.
    Law(LawId, usize),
}

/// One free parameter: a gain of one table on one channel, and the box searched.
#[derive(Clone, Debug)]
pub struct FreeParam {
    /// Its key path: `controllers.barrier.z.epsilon`.
    pub key: String,
    /// The channel.
    pub channel: Channel,
    /// Its declaration.
    pub spec: &'static ParamSpec,
    /// The box searched.
    pub search: Search,
    slot: Slot,
}

impl FreeParam {
    /// Its value in `g`.
    pub fn get(&self, g: &ControllerGains) -> f64 {
        match self.slot {
            Slot::Builtin(p) => (p.get)(g, self.channel),
            Slot::Law(id, i) => g.laws.get(id, self.channel, i),
        }
    }

    /// Sets its value in `g`.
    pub fn set(&self, g: &mut ControllerGains, v: f64) {
        match self.slot {
            Slot::Builtin(p) => (p.set)(g, self.channel, v),
            Slot::Law(id, i) => g.laws.set(id, self.channel, i, v),
        }
    }

    /// The table in files (`barrier`, or a registered law's name).
    pub fn table(&self) -> &str {
        self.key.split('.').nth(1).unwrap_or_default()
    }

    /// `v` in the unit box: 0 at the box's minimum, 1 at its maximum (in the logarithm where
    /// the box is log-scaled).
    pub fn to_unit(&self, v: f64) -> f64 {
        let Search { min, max, log } = self.search;
        if log { (v.ln() - min.ln()) / (max.ln() - min.ln()) } else { (v - min) / (max - min) }
    }

    /// The value at `u` of the unit box, `u` held to [0, 1] (a point outside is the edge).
    pub fn from_unit(&self, u: f64) -> f64 {
        let Search { min, max, log } = self.search;
        let u = if u.is_nan() { 0.5 } else { u.clamp(0.0, 1.0) };
        if u == 0.0 || u == 1.0 {
            return if u == 0.0 { min } else { max };
        }
        let v = if log { (min.ln() + u * (max.ln() - min.ln())).exp() } else { min + u * (max - min) };
        v.clamp(min, max)
    }
}

/// The declared parameters of `kind`'s tables: (table, declaration, slot), in file order.
fn declared(kind: ControllerKind) -> Vec<(&'static str, &'static ParamSpec, Slot)> {
    match kind {
        ControllerKind::Registered(id) => registry::spec(id)
            .map(|s| s.params.iter().enumerate().map(|(i, p)| (s.name, p, Slot::Law(id, i))).collect())
            .unwrap_or_default(),
        k => builtins::of_controller(k).map(|p| (p.table, &p.spec, Slot::Builtin(p))).collect(),
    }
}

/// The declared parameters of `kind`'s tables, in file order: (table, declaration, a
/// built-in's symbol, `None` for a registered law's parameter).
pub fn declared_params(kind: ControllerKind) -> Vec<(&'static str, &'static ParamSpec, Option<&'static str>)> {
    declared(kind)
        .into_iter()
        .map(|(table, p, slot)| match slot {
            Slot::Builtin(b) => (table, p, Some(b.symbol)),
            Slot::Law(..) => (table, p, None),
        })
        .collect()
}

/// The channels of `ch`: one by name, or all four for `all`.
fn channels(ch: &str) -> Option<Vec<Channel>> {
    if ch == "all" {
        return Some(Channel::ALL.to_vec());
    }
    Channel::ALL.iter().find(|c| c.name() == ch).map(|&c| vec![c])
}

/// Every key path `kind` may free (`controllers.<table>.<ch>.<key>`, channels by name).
pub fn valid_keys(kind: ControllerKind) -> Vec<String> {
    let mut out = Vec::new();
    for (table, p, _) in declared(kind) {
        for c in Channel::ALL {
            out.push(format!("controllers.{table}.{}.{}", c.name(), p.name));
        }
        out.push(format!("controllers.{table}.all.{}", p.name));
    }
    out
}

/// The free parameters one entry of `free` names, each with its declared search box.
pub fn expand(kind: ControllerKind, entry: &str) -> Result<Vec<FreeParam>, String> {
    let parts: Vec<&str> = entry.split('.').collect();
    let decl = declared(kind);
    let make = |table: &str, ch: &str, key: &str| -> Option<Vec<FreeParam>> {
        let chans = channels(ch)?;
        let hits: Vec<_> = decl.iter().filter(|(t, p, _)| *t == table && (key == "*" || p.name == key)).collect();
        if hits.is_empty() {
            return None;
        }
        Some(
            hits.iter()
                .flat_map(|&&(t, p, slot)| {
                    chans.iter().map(move |&c| FreeParam {
                        key: format!("controllers.{t}.{}.{}", c.name(), p.name),
                        channel: c,
                        spec: p,
                        search: p.search(c),
                        slot,
                    })
                })
                .collect(),
        )
    };
    let found = match parts.as_slice() {
        ["controllers", table, ch, key] => make(table, ch, key),
        [law, ch, "*"] if *law == kind.name() => {
            let tables: Vec<&str> = decl.iter().map(|(t, _, _)| *t).collect();
            let mut all = Vec::new();
            let mut seen: Vec<&str> = Vec::new();
            for t in tables {
                if !seen.contains(&t) {
                    seen.push(t);
                    all.extend(make(t, ch, "*").unwrap_or_default());
                }
            }
            (!all.is_empty()).then_some(all)
        }
        _ => None,
    };
    found.ok_or_else(|| {
        let valid = valid_keys(kind);
        let hint = nearest(entry, &valid).map_or_else(String::new, |n| format!("; the nearest is `{n}`"));
        format!(
            "`{entry}` is no parameter of {}: expected controllers.<table>.<z|phi|theta|psi|all>.<key> \
             or {}.<channel|all>.*{hint}",
            kind.name(),
            kind.name()
        )
    })
}

/// A `[bounds]` entry `{min, max, log}` for `p`: inside the declared range (else the rule),
/// `min < max`, and a log box only over positive values.
pub fn bounded(p: &FreeParam, min: f64, max: f64, log: bool) -> Result<Search, String> {
    for v in [min, max] {
        p.spec.check_range(v, p.spec.description)?;
    }
    if min >= max {
        return Err(format!("needs min < max (got min = {min}, max = {max})"));
    }
    if log && min <= 0.0 {
        return Err(format!("a log box needs min > 0 (got {min})"));
    }
    Ok(Search { min, max, log })
}
