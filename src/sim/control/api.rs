//! The public control-law API (issue 13): what a law of one channel must do, and its parameters
//! declared as data. A law written against this module alone (as [`super::stsmc`] is) can be
//! registered ([`super::registry::register`]) and then flies everywhere a built-in does: in the
//! window, as a ghost, in `compare`, in scenario files (`[controllers.<law>.<channel>]`) and in
//! session logs.
//!
//! Every law computes a virtual acceleration `v` (spec §5.1): the closed loop of its channel is
//! `ë = v + D`, and quadlab's common cancellation turns `v` into the channel's virtual input.

pub use super::barrier::Phase;
pub use super::laws::ChannelSignals;
pub use super::switch::LastSample;
pub use crate::sim::channels::Channel;
pub use crate::sim::scenario::bounds::End;
use crate::sim::scenario::bounds::{Bound, number};

/// One channel's control law, with its state (spec §12.2 order: [`Self::control`] at `t_k`,
/// then [`Self::advance`] after the plant's step).
pub trait ChannelLawApi: std::fmt::Debug + Send + Sync {
    /// The virtual acceleration and signals for error `e` and rate `e_dot` at `t_s`
    /// (units of the channel: m, m/s for z; rad, rad/s for φ, θ, ψ).
    fn control(&mut self, t_s: f64, e: f64, e_dot: f64) -> ChannelSignals;

    /// The update of the internal state after the step of `h_s` seconds.
    fn advance(&mut self, h_s: f64);

    /// Back to the initial state (the parameters kept).
    fn reset(&mut self);

    /// New parameter values (in the order of the law's [`LawSpec::params`]), keeping the
    /// internal state: a gain edit does not restart the law.
    fn retune(&mut self, params: &[f64]);

    /// A bumpless hand-over in a live switch: this freshly built law takes over from a law whose
    /// last sample was `last`, and should command `last.v` at it where it can. The default does
    /// nothing (the law starts from its initial state).
    fn hand_over(&mut self, last: &LastSample) {
        let _ = last;
    }

    /// The internal state as numbers (for inspection and to compare two laws).
    fn state(&self) -> Vec<f64>;

    /// The adaptive gain of the last sample and the largest so far, for a law that adapts one.
    fn adaptive_gain(&self) -> Option<(f64, f64)> {
        None
    }

    /// A boxed copy of this law, state included.
    fn clone_box(&self) -> Box<dyn ChannelLawApi>;
}

/// How a parameter compares with another of the same law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Relation {
    /// `p > factor · other`.
    Above {
        /// The other parameter's name.
        other: &'static str,
        /// Its factor.
        factor: f64,
    },
    /// `p < factor · other`.
    Below {
        /// The other parameter's name.
        other: &'static str,
        /// Its factor.
        factor: f64,
    },
}

/// One declared parameter of a law: everything the file reader, the validator, the window and
/// `quadlab controllers` need to know about it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpec {
    /// Its key in files (`[controllers.<law>.<channel>] <name> = …`).
    pub name: &'static str,
    /// Its unit, empty for a pure number.
    pub unit: &'static str,
    /// The default on each channel, in [`Channel::ALL`] order (z, φ, θ, ψ).
    pub default: [f64; 4],
    /// The lower end of its range (open for a strict inequality).
    pub min: End,
    /// The upper end of its range.
    pub max: End,
    /// A relation to another parameter of the law, if any.
    pub relation: Option<Relation>,
    /// One sentence on what it does.
    pub description: &'static str,
}

/// `factor · other` as a rule reads it: `beta`, `epsilon/2`, `1.5 k1`.
fn scaled(other: &str, factor: f64) -> String {
    let inverse = 1.0 / factor;
    if factor == 1.0 {
        other.to_string()
    } else if inverse.fract() == 0.0 && inverse > 1.0 {
        format!("{other}/{inverse}")
    } else {
        format!("{} {other}", number(factor))
    }
}

/// The box a tuner searches for one parameter on one channel ([`ParamSpec::search`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Search {
    /// The lowest value searched (inside the rule's range).
    pub min: f64,
    /// The highest value searched (inside the rule's range).
    pub max: f64,
    /// Whether to search on a log scale (a positive parameter over decades).
    pub log: bool,
}

impl ParamSpec {
    /// The default on channel `c`.
    pub fn default_for(&self, c: Channel) -> f64 {
        self.default[c as usize]
    }

    /// The range as a [`Bound`] whose reason is `why`.
    fn bound(&self, why: &'static str) -> Bound {
        Bound { keys: self.name, min: self.min, max: self.max, unit: self.unit, why }
    }

    /// The range as text: `0 < k1 <= 1e6`.
    pub fn range(&self) -> String {
        self.bound("").inequality(self.name)
    }

    /// The relation as text (`alpha > beta`, `dead_zone < epsilon/2`), if any.
    pub fn relation_text(&self) -> Option<String> {
        let (other, factor, op) = match self.relation? {
            Relation::Above { other, factor } => (other, factor, ">"),
            Relation::Below { other, factor } => (other, factor, "<"),
        };
        Some(format!("{} {op} {}", self.name, scaled(other, factor)))
    }

    /// The rule as text: `0 < k1 <= 1e6`, and the relation if any (`and alpha > beta`).
    pub fn rule(&self) -> String {
        match self.relation_text() {
            None => self.range(),
            Some(r) => format!("{} and {r}", self.range()),
        }
    }

    /// `Ok` when `v` is a finite number in the range; else the rule broken, ending with `why`
    /// (the reason for the range), as the scenario validator words its rules.
    pub fn check_range(&self, v: f64, why: &'static str) -> Result<(), String> {
        self.bound(why).check(self.name, v)
    }

    /// `Ok` when `v` keeps the relation to the other parameter (`value_of` gives the law's other
    /// parameters), or there is none; else the rule broken.
    pub fn check_relation(&self, v: f64, value_of: impl Fn(&str) -> Option<f64>) -> Result<(), String> {
        let (other, factor, above) = match self.relation {
            None => return Ok(()),
            Some(Relation::Above { other, factor }) => (other, factor, true),
            Some(Relation::Below { other, factor }) => (other, factor, false),
        };
        let Some(o) = value_of(other) else {
            return Err(format!("relates to `{other}`, which the law does not declare"));
        };
        let limit = factor * o;
        if (above && v > limit) || (!above && v < limit) {
            return Ok(());
        }
        let op = if above { ">" } else { "<" };
        Err(format!(
            "must satisfy {} {op} {} = {} ({other} = {}, got {} = {})",
            self.name,
            scaled(other, factor),
            number(limit),
            number(o),
            self.name,
            number(v)
        ))
    }

    /// `Ok` when `v` keeps this parameter's range (its reason: the description) and relation.
    pub fn check(&self, v: f64, value_of: impl Fn(&str) -> Option<f64>) -> Result<(), String> {
        self.check_range(v, self.description)?;
        self.check_relation(v, value_of)
    }

    /// The box a tuner searches on channel `c`, from the declaration: a decade either side of
    /// a positive default on a log scale, else from the range's lower end to 1 (or to 10 times
    /// its lower end) on a linear one; always inside the range (an open end is stepped in by
    /// one part in 10⁹). The relation is not in the box: a tuner checks each candidate by
    /// [`LawSpec::check`] before it flies.
    pub fn search(&self, c: Channel) -> Search {
        let inside = |e: End, lower: bool| match e {
            End::Closed(v) => v,
            End::Open(v) => {
                let step = 1e-9 * v.abs().max(1.0);
                if lower { v + step } else { v - step }
            }
        };
        let (lo, hi) = (inside(self.min, true), inside(self.max, false));
        let d = self.default_for(c);
        let (min, max, log) = if d > 0.0 && lo >= 0.0 {
            ((d / 10.0).max(lo), (d * 10.0).min(hi), true)
        } else {
            let top = if lo > 0.0 { 10.0 * lo } else { lo + 1.0 };
            (lo, top.min(hi), false)
        };
        Search { min, max, log: log && min > 0.0 }
    }
}

/// A law as the registry holds it: its name, what it is, its parameters and how to build it.
#[derive(Clone, Debug)]
pub struct LawSpec {
    /// The name in files and on the command line (lower case, no spaces).
    pub name: &'static str,
    /// One sentence on the law.
    pub description: &'static str,
    /// Whether it switches on a sliding variable (reported in [`ChannelSignals::surface`]).
    pub has_surface: bool,
    /// Its parameters, in the order [`Self::build`] and [`ChannelLawApi::retune`] receive them.
    pub params: Vec<ParamSpec>,
    /// The law on a channel with the given parameter values, at its initial state.
    pub build: fn(Channel, &[f64]) -> Box<dyn ChannelLawApi>,
}

impl LawSpec {
    /// The index of the parameter `name`.
    pub fn param_index(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p.name == name)
    }

    /// The defaults on channel `c`, in declaration order.
    pub fn defaults(&self, c: Channel) -> Vec<f64> {
        self.params.iter().map(|p| p.default_for(c)).collect()
    }

    /// `Ok` when `values` (declaration order) keep every rule; else the first parameter whose
    /// rule is broken, and the rule. Every range is checked before any relation, so a value
    /// out of its own range is named rather than the parameter that relates to it.
    pub fn check(&self, values: &[f64]) -> Result<(), (&'static str, String)> {
        check_all(self.params.iter().map(|p| (p, p.description)), values)
    }
}

/// The rules of `params` (each with the reason for its range) on `values` in the same order:
/// every range first, then every relation; the first broken, with its parameter's name.
pub(crate) fn check_all<'a>(
    params: impl Iterator<Item = (&'a ParamSpec, &'static str)> + Clone,
    values: &[f64],
) -> Result<(), (&'static str, String)> {
    let names: Vec<&str> = params.clone().map(|(p, _)| p.name).collect();
    let value_of = |n: &str| names.iter().position(|&m| m == n).and_then(|i| values.get(i).copied());
    for ((p, why), v) in params.clone().zip(values) {
        p.check_range(*v, why).map_err(|rule| (p.name, rule))?;
    }
    for ((p, _), v) in params.zip(values) {
        p.check_relation(*v, value_of).map_err(|rule| (p.name, rule))?;
    }
    Ok(())
}
