//! The controllers' tables of a scenario file as written (`[controllers]`, `[outer_loop]`,
//! `[command_filter]`): serde structs with `deny_unknown_fields`, every key optional.

use super::raw::{Apply, overrides};
use crate::sim::channels::{Channel, Channels};
use crate::sim::control::gains::{AbtsmcGains, AsmcGains, BarrierGains, FtsmcGains, PidGains, SurfaceGains};
use crate::sim::control::registry;
use crate::sim::outer_loop::{CommandFilterGains, OuterLoopGains};
use serde::de::{self, DeserializeSeed, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use std::collections::BTreeMap;

/// `[controllers.<law>]`: `all` applies to every channel, then each channel's own table. Each
/// table is boxed: a session log's one-key gain edit holds one small table, not six laws times
/// five channels of empty ones (issue 11, item 7).
#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PerChannel<T> {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) all: Option<Box<T>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) z: Option<Box<T>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) phi: Option<Box<T>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) theta: Option<Box<T>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) psi: Option<Box<T>>,
}

// Written out: the derive would ask for `T: Default`, which no field needs.
impl<T> Default for PerChannel<T> {
    fn default() -> Self {
        PerChannel { all: None, z: None, phi: None, theta: None, psi: None }
    }
}

/// The tables that apply to channel `c` of `all` and the four channel tables, in the order they
/// are applied: `all`, then `c`'s.
fn layers_of<'a, T>(all: &'a Option<Box<T>>, channels: [&'a Option<Box<T>>; 4], c: Channel) -> [Option<&'a T>; 2] {
    let [z, phi, theta, psi] = channels;
    let own = match c {
        Channel::Z => z,
        Channel::Phi => phi,
        Channel::Theta => theta,
        Channel::Psi => psi,
    };
    [all.as_deref(), own.as_deref()]
}

impl<T> PerChannel<T> {
    /// The tables that apply to channel `c`, in the order they are applied: `all`, then `c`'s.
    pub(crate) fn layers(&self, c: Channel) -> [Option<&T>; 2] {
        layers_of(&self.all, [&self.z, &self.phi, &self.theta, &self.psi], c)
    }

    /// Each channel's own table made from its typed gains by `f`; no `all` table.
    pub(crate) fn from_channels<G>(gains: &Channels<G>, f: impl Fn(&G) -> T) -> Self {
        let table = |g| Some(Box::new(f(g)));
        PerChannel {
            all: None,
            z: table(&gains.z),
            phi: table(&gains.phi),
            theta: table(&gains.theta),
            psi: table(&gains.psi),
        }
    }
}

/// `[controllers.barrier] policy = "hold" | "cap" | "rearm"` (spec §7.4).
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawPolicy {
    Hold,
    Cap,
    Rearm,
}

/// `[controllers.barrier]`: the breach policy beside the per-channel tables.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawBarrierSection {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) policy: Option<RawPolicy>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) all: Option<Box<RawBarrier>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) z: Option<Box<RawBarrier>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) phi: Option<Box<RawBarrier>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) theta: Option<Box<RawBarrier>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) psi: Option<Box<RawBarrier>>,
}

impl RawBarrierSection {
    /// The tables that apply to channel `c`, as [`PerChannel::layers`].
    pub(crate) fn layers(&self, c: Channel) -> [Option<&RawBarrier>; 2] {
        layers_of(&self.all, [&self.z, &self.phi, &self.theta, &self.psi], c)
    }
}

/// A registered law's table `[controllers.<law>.<ch>]`: its declared parameters by name (the
/// converter refuses a name the law does not declare).
pub(crate) type RawParams = BTreeMap<String, f64>;

/// `[controllers]`. Besides the built-ins' tables, one table per registered law
/// ([`crate::sim::control::registry`]), keyed by its name; any other key is refused.
#[derive(Debug, Default, Serialize)]
pub(crate) struct RawControllers {
    pub(crate) surface: PerChannel<RawSurface>,
    pub(crate) barrier: RawBarrierSection,
    pub(crate) ftsmc: PerChannel<RawFtsmc>,
    pub(crate) asmc: PerChannel<RawAsmc>,
    pub(crate) abtsmc: PerChannel<RawAbtsmc>,
    pub(crate) pid: PerChannel<RawPid>,
    #[serde(flatten)]
    pub(crate) laws: BTreeMap<String, PerChannel<RawParams>>,
}

/// The built-in keys of `[controllers]`.
const BUILT_IN_TABLES: [&str; 6] = ["surface", "barrier", "ftsmc", "asmc", "abtsmc", "pid"];

/// A key of `[controllers]`: a built-in table or a registered law's name; anything else is an
/// unknown field, reported at the key.
struct ControllersKey;

impl<'de> DeserializeSeed<'de> for ControllersKey {
    type Value = String;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<String, D::Error> {
        let key = String::deserialize(d)?;
        if BUILT_IN_TABLES.contains(&key.as_str()) || registry::find(&key).is_some() {
            return Ok(key);
        }
        let expected: Vec<String> = BUILT_IN_TABLES
            .iter()
            .map(|k| k.to_string())
            .chain(registry::laws().into_iter().map(|(_, l)| l.name.to_string()))
            .map(|k| format!("`{k}`"))
            .collect();
        Err(de::Error::custom(format!("unknown field `{key}`, expected one of {}", expected.join(", "))))
    }
}

impl<'de> Deserialize<'de> for RawControllers {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = RawControllers;

            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("the table [controllers]")
            }

            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<RawControllers, A::Error> {
                let mut raw = RawControllers::default();
                while let Some(key) = map.next_key_seed(ControllersKey)? {
                    match key.as_str() {
                        "surface" => raw.surface = map.next_value()?,
                        "barrier" => raw.barrier = map.next_value()?,
                        "ftsmc" => raw.ftsmc = map.next_value()?,
                        "asmc" => raw.asmc = map.next_value()?,
                        "abtsmc" => raw.abtsmc = map.next_value()?,
                        "pid" => raw.pid = map.next_value()?,
                        _ => {
                            let table = map.next_value()?;
                            raw.laws.insert(key, table);
                        }
                    }
                }
                Ok(raw)
            }
        }
        d.deserialize_map(V)
    }
}

overrides! {
    /// `[controllers.surface.<ch>]` (spec §7.1).
    RawSurface => SurfaceGains { b1, b2, alpha, beta }
}
overrides! {
    /// `[controllers.barrier.<ch>]` (spec §7.3).
    RawBarrier => BarrierGains { rho, mu, epsilon, zeta_ratio, q_max, dead_zone }
}
overrides! {
    /// `[controllers.ftsmc.<ch>]` (spec §8.2).
    RawFtsmc => FtsmcGains { k1, k2, rho_f }
}
overrides! {
    /// `[controllers.asmc.<ch>]` (spec §8.1).
    RawAsmc => AsmcGains { lambda1, lambda0, eta, gamma, k_max, dead_zone }
}
overrides! {
    /// `[controllers.abtsmc.<ch>]` (spec §8.3).
    RawAbtsmc => AbtsmcGains { lambda, k1, k2, gamma_t }
}
overrides! {
    /// `[controllers.pid.<ch>]`.
    RawPid => PidGains { kp, ki, kd, integral_limit }
}
overrides! {
    /// `[outer_loop]` (spec §5.3); `law` is applied by the converter.
    RawOuterLoop => OuterLoopGains { kp, kd, ki, a_max_mps2, ang_max_rad } extra { law: RawOuterLaw }
}

/// `[outer_loop] law = "pid" | "same_method"` (spec §5.3).
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawOuterLaw {
    Pid,
    SameMethod,
}
overrides! {
    /// `[command_filter]` (spec §5.3).
    RawCommandFilter => CommandFilterGains { omega_radps, damping }
}
