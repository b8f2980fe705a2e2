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

impl ParamSpec {
    /// The default on channel `c`.
    pub fn default_for(&self, c: Channel) -> f64 {
        self.default[c as usize]
    }

    /// The range as a [`Bound`] (its `why` is the description).
    fn bound(&self) -> Bound {
        Bound { keys: self.name, min: self.min, max: self.max, unit: self.unit, why: self.description }
    }

    /// The rule as text: `0 < k1 <= 1e6`, and the relation if any (`and k2 > 1 k1`).
    pub fn rule(&self) -> String {
        let range = self.bound().inequality(self.name);
        match self.relation {
            None => range,
            Some(Relation::Above { other, factor }) => {
                format!("{range} and {} > {} {other}", self.name, number(factor))
            }
            Some(Relation::Below { other, factor }) => {
                format!("{range} and {} < {} {other}", self.name, number(factor))
            }
        }
    }

    /// `Ok` when `v` keeps this parameter's rule, where `value_of` gives the law's other
    /// parameters; else the rule broken, as the scenario validator words its rules.
    pub fn check(&self, v: f64, value_of: impl Fn(&str) -> Option<f64>) -> Result<(), String> {
        self.bound().check(self.name, v)?;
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
            Ok(())
        } else {
            let op = if above { ">" } else { "<" };
            Err(format!(
                "must satisfy {} {op} {} {other} = {} ({other} = {}, got {})",
                self.name,
                number(factor),
                number(limit),
                number(o),
                number(v)
            ))
        }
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
    /// rule is broken, and the rule.
    pub fn check(&self, values: &[f64]) -> Result<(), (&'static str, String)> {
        let value_of = |n: &str| self.param_index(n).and_then(|i| values.get(i).copied());
        for (p, v) in self.params.iter().zip(values) {
            p.check(*v, value_of).map_err(|rule| (p.name, rule))?;
        }
        Ok(())
    }
}
