//! The four-channel controllers (spec §5, §7, §8) behind one interface.
//!
//! Every method computes a virtual acceleration `v_i` per channel and the common cancellation
//! `u_i = (−F_i + r̈_i + v_i) / G_i` of spec §5.1 turns it into the virtual input.

pub mod api;
pub mod barrier;
pub mod builtins;
pub mod gain_edit;
pub mod gains;
pub mod law_gains;
pub mod laws;
pub mod listing;
pub mod model;
pub mod registry;
pub mod stsmc;
pub mod surface;
mod switch;

use crate::sim::channels::{Channel, Channels};
use gains::ControllerGains;
use laws::{AbftsmcLaw, AbtsmcLaw, AsmcLaw, ChannelSignals, FtsmcLaw, PidLaw, Switching};
pub use registry::LawId;
pub use switch::LastSample;

/// The selectable controllers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ControllerKind {
    /// ABFTSMC with tanh switching: the proposed method (spec §7).
    Abftsmc,
    /// ABFTSMC with sign switching (spec §8.4 ablation).
    AbftsmcSign,
    /// Barrier-adaptive nonsingular terminal SMC, reconstruction of \[3\] (spec §8.3).
    Abtsmc,
    /// Adaptive SMC with integral surface, reconstruction of \[1\] (spec §8.1).
    Asmc,
    /// Continuous fast terminal SMC with fixed gains, reconstruction of \[2\] (spec §8.2).
    Ftsmc,
    /// Plain PID on the same channels (quadlab's reference).
    Pid,
    /// A law of the registry ([`registry`]): `stsmc` or one a program registered.
    Registered(LawId),
}

impl ControllerKind {
    /// All controllers in the order of the comparison tables.
    pub const ALL: [ControllerKind; 6] = [
        ControllerKind::Asmc,
        ControllerKind::Ftsmc,
        ControllerKind::Abtsmc,
        ControllerKind::AbftsmcSign,
        ControllerKind::Abftsmc,
        ControllerKind::Pid,
    ];

    /// Super-twisting SMC (spec §13.1), the registry's built-in law.
    pub const STSMC: ControllerKind = ControllerKind::Registered(LawId(0));

    /// Every controller: [`Self::ALL`], then the registered laws in order of registration.
    pub fn all() -> Vec<ControllerKind> {
        let registered = registry::laws().into_iter().map(|(id, _)| ControllerKind::Registered(id));
        Self::ALL.into_iter().chain(registered).collect()
    }

    /// The names of [`Self::all`].
    pub fn names() -> Vec<&'static str> {
        Self::all().into_iter().map(ControllerKind::name).collect()
    }

    /// The controller of `name`, or an error that lists every registered name.
    pub fn lookup(name: &str) -> Result<ControllerKind, String> {
        Self::from_name(name)
            .ok_or_else(|| format!("unknown controller `{name}`; expected one of {}", Self::names().join(", ")))
    }

    /// The declaration of a registered law; `None` for the six built-ins of [`Self::ALL`].
    pub fn spec(self) -> Option<&'static api::LawSpec> {
        match self {
            ControllerKind::Registered(id) => registry::spec(id),
            _ => None,
        }
    }

    /// One sentence on the method (a registered law's own description).
    pub fn description(self) -> &'static str {
        match self {
            ControllerKind::Abftsmc => "ABFTSMC with tanh switching: the proposed method (spec §7)",
            ControllerKind::AbftsmcSign => "ABFTSMC with sign switching (spec §8.4 ablation)",
            ControllerKind::Abtsmc => "barrier-adaptive nonsingular terminal SMC, reconstruction of [3] (spec §8.3)",
            ControllerKind::Asmc => "adaptive SMC with integral surface, reconstruction of [1] (spec §8.1)",
            ControllerKind::Ftsmc => "continuous fast terminal SMC with fixed gains, reconstruction of [2] (spec §8.2)",
            ControllerKind::Pid => "plain PID on the same channels (quadlab's reference)",
            ControllerKind::Registered(id) => registry::spec(id).map_or("", |s| s.description),
        }
    }

    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::Abftsmc => "abftsmc",
            ControllerKind::AbftsmcSign => "abftsmc-sign",
            ControllerKind::Abtsmc => "abtsmc",
            ControllerKind::Asmc => "asmc",
            ControllerKind::Ftsmc => "ftsmc",
            ControllerKind::Pid => "pid",
            ControllerKind::Registered(id) => registry::spec(id).map_or("unregistered", |s| s.name),
        }
    }

    /// The controller of a name, or `None`.
    pub fn from_name(name: &str) -> Option<ControllerKind> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .or_else(|| registry::find(name).map(|(id, _)| ControllerKind::Registered(id)))
    }

    /// Whether this method switches on a sliding variable (all but PID; a registered law says).
    pub fn has_surface(self) -> bool {
        match self {
            ControllerKind::Pid => false,
            ControllerKind::Registered(id) => registry::spec(id).is_some_and(|s| s.has_surface),
            _ => true,
        }
    }

    /// Whether this method has an adaptive barrier (and so t̄ and breaches).
    pub fn has_barrier(self) -> bool {
        matches!(self, ControllerKind::Abftsmc | ControllerKind::AbftsmcSign | ControllerKind::Abtsmc)
    }
}

impl std::fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A registered law on one channel, behind the [`api::ChannelLawApi`] trait.
#[derive(Debug)]
pub struct RegisteredLaw {
    id: LawId,
    law: Box<dyn api::ChannelLawApi>,
}

impl RegisteredLaw {
    /// The law's registry id.
    pub fn id(&self) -> LawId {
        self.id
    }

    /// The law.
    pub fn law(&self) -> &dyn api::ChannelLawApi {
        self.law.as_ref()
    }
}

impl Clone for RegisteredLaw {
    fn clone(&self) -> Self {
        RegisteredLaw { id: self.id, law: self.law.clone_box() }
    }
}

impl PartialEq for RegisteredLaw {
    /// The same law in the same state.
    fn eq(&self, other: &Self) -> bool {
        self.id == other.id && self.law.state() == other.law.state()
    }
}

/// One channel's law: the built-ins by value (static dispatch), a registered law boxed.
#[derive(Clone, Debug, PartialEq)]
pub enum ChannelLaw {
    /// ABFTSMC (tanh or sign).
    Abftsmc(AbftsmcLaw),
    /// FTSMC.
    Ftsmc(FtsmcLaw),
    /// ASMC.
    Asmc(AsmcLaw),
    /// ABTSMC.
    Abtsmc(AbtsmcLaw),
    /// PID.
    Pid(PidLaw),
    /// A registered law ([`registry`]).
    Registered(RegisteredLaw),
}

impl ChannelLaw {
    /// The law of `kind` on channel `c`, at its initial state.
    pub fn new(kind: ControllerKind, c: Channel, g: &ControllerGains) -> Self {
        let (s, b, p) = (g.surface.get(c), g.barrier.get(c), g.breach_policy);
        match kind {
            ControllerKind::Abftsmc => ChannelLaw::Abftsmc(AbftsmcLaw::new(s, b, p, Switching::Tanh)),
            ControllerKind::AbftsmcSign => ChannelLaw::Abftsmc(AbftsmcLaw::new(s, b, p, Switching::Sign)),
            ControllerKind::Ftsmc => ChannelLaw::Ftsmc(FtsmcLaw::new(s, g.ftsmc.get(c))),
            ControllerKind::Asmc => ChannelLaw::Asmc(AsmcLaw::new(g.asmc.get(c))),
            ControllerKind::Abtsmc => ChannelLaw::Abtsmc(AbtsmcLaw::new(g.abtsmc.get(c), b, p)),
            ControllerKind::Pid => ChannelLaw::Pid(PidLaw::new(g.pid.get(c))),
            ControllerKind::Registered(id) => {
                let params = g.laws.params(id, c);
                let law = registry::spec(id).map_or_else(unregistered, |s| (s.build)(c, &params));
                ChannelLaw::Registered(RegisteredLaw { id, law })
            }
        }
    }

    /// The virtual acceleration and signals for error `e`, rate `e_dot` at `t_s`.
    #[inline]
    pub fn control(&mut self, t_s: f64, e: f64, e_dot: f64) -> ChannelSignals {
        match self {
            ChannelLaw::Abftsmc(l) => l.control(t_s, e, e_dot),
            ChannelLaw::Ftsmc(l) => l.control(e, e_dot),
            ChannelLaw::Asmc(l) => l.control(e, e_dot),
            ChannelLaw::Abtsmc(l) => l.control(t_s, e, e_dot),
            ChannelLaw::Pid(l) => l.control(e, e_dot),
            ChannelLaw::Registered(l) => l.law.control(t_s, e, e_dot),
        }
    }

    /// Forward-Euler update of the internal states after the step.
    #[inline]
    pub fn advance(&mut self, h_s: f64) {
        match self {
            ChannelLaw::Abftsmc(l) => l.advance(h_s),
            ChannelLaw::Ftsmc(_) => {}
            ChannelLaw::Asmc(l) => l.advance(h_s),
            ChannelLaw::Abtsmc(l) => l.advance(h_s),
            ChannelLaw::Pid(l) => l.advance(h_s),
            ChannelLaw::Registered(l) => l.law.advance(h_s),
        }
    }

    /// New gains `g` for this law on channel `c`, keeping its internal states (adaptive gain,
    /// phase, integrators): a gain edit does not restart the controller.
    pub fn retune(&mut self, c: Channel, g: &ControllerGains) {
        let (s, b, p) = (g.surface.get(c), g.barrier.get(c), g.breach_policy);
        match self {
            ChannelLaw::Abftsmc(l) => l.retune(s, b, p),
            ChannelLaw::Ftsmc(l) => *l = FtsmcLaw::new(s, g.ftsmc.get(c)),
            ChannelLaw::Asmc(l) => l.retune(g.asmc.get(c)),
            ChannelLaw::Abtsmc(l) => l.retune(g.abtsmc.get(c), b, p),
            ChannelLaw::Pid(l) => l.retune(g.pid.get(c)),
            ChannelLaw::Registered(l) => l.law.retune(&g.laws.params(l.id, c)),
        }
    }

    /// The adaptive gain of the last sample and the largest so far, for laws that adapt one
    /// (Q̂ of the barrier methods, K̂ of ASMC).
    pub fn adaptive_gain(&self) -> Option<(f64, f64)> {
        match self {
            ChannelLaw::Asmc(l) => Some((l.k_hat_used(), l.k_hat_used())),
            ChannelLaw::Registered(l) => l.law.adaptive_gain(),
            _ => self.barrier().map(|b| (b.q_hat(), b.max_q_hat())),
        }
    }

    /// The adaptive barrier of this law, if it has one.
    pub fn barrier(&self) -> Option<&barrier::AdaptiveBarrier> {
        match self {
            ChannelLaw::Abftsmc(l) => Some(&l.barrier),
            ChannelLaw::Abtsmc(l) => Some(&l.barrier),
            _ => None,
        }
    }
}

/// The law of an id the registry does not hold (never built: a [`LawId`] comes from the
/// registry): commands nothing.
fn unregistered() -> Box<dyn api::ChannelLawApi> {
    #[derive(Clone, Debug)]
    struct Nothing;
    impl api::ChannelLawApi for Nothing {
        fn control(&mut self, _: f64, _: f64, _: f64) -> ChannelSignals {
            ChannelSignals::default()
        }
        fn advance(&mut self, _: f64) {}
        fn reset(&mut self) {}
        fn retune(&mut self, _: &[f64]) {}
        fn state(&self) -> Vec<f64> {
            Vec::new()
        }
        fn clone_box(&self) -> Box<dyn api::ChannelLawApi> {
            Box::new(self.clone())
        }
    }
    Box::new(Nothing)
}

/// A four-channel controller: one law per channel.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    kind: ControllerKind,
    laws: Channels<ChannelLaw>,
    last_sample: Option<Channels<LastSample>>,
}

impl Controller {
    /// The controller `kind` with `gains`, at its initial state.
    pub fn new(kind: ControllerKind, gains: &ControllerGains) -> Self {
        Controller { kind, laws: Channels::from_fn(|c| ChannelLaw::new(kind, c, gains)), last_sample: None }
    }

    /// Which controller this is.
    pub fn kind(&self) -> ControllerKind {
        self.kind
    }

    /// The per-channel laws.
    pub fn laws(&self) -> &Channels<ChannelLaw> {
        &self.laws
    }

    /// The errors and virtual accelerations of the last control sample, per channel; `None`
    /// before the first.
    pub fn last_sample(&self) -> Option<&Channels<LastSample>> {
        self.last_sample.as_ref()
    }

    /// Per-channel signals for the errors `e`, `e_dot` at `t_s`; remembers `e`, `ė` and `v` for
    /// a later [`Self::switch`] (plain stores).
    #[inline]
    pub fn control(&mut self, t_s: f64, e: &Channels<f64>, e_dot: &Channels<f64>) -> Channels<ChannelSignals> {
        let out = Channels {
            z: self.laws.z.control(t_s, e.z, e_dot.z),
            phi: self.laws.phi.control(t_s, e.phi, e_dot.phi),
            theta: self.laws.theta.control(t_s, e.theta, e_dot.theta),
            psi: self.laws.psi.control(t_s, e.psi, e_dot.psi),
        };
        self.last_sample = Some(Channels {
            z: LastSample { e: e.z, e_dot: e_dot.z, v: out.z.v },
            phi: LastSample { e: e.phi, e_dot: e_dot.phi, v: out.phi.v },
            theta: LastSample { e: e.theta, e_dot: e_dot.theta, v: out.theta.v },
            psi: LastSample { e: e.psi, e_dot: e_dot.psi, v: out.psi.v },
        });
        out
    }

    /// New gains for every channel, keeping the internal states (see [`ChannelLaw::retune`]).
    pub fn retune(&mut self, gains: &ControllerGains) {
        for c in Channel::ALL {
            self.laws.get_mut(c).retune(c, gains);
        }
    }

    /// Forward-Euler updates of every channel's internal state.
    #[inline]
    pub fn advance(&mut self, h_s: f64) {
        self.laws.z.advance(h_s);
        self.laws.phi.advance(h_s);
        self.laws.theta.advance(h_s);
        self.laws.psi.advance(h_s);
    }
}
