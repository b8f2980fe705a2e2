//! The controllers' tables of a scenario file as written (`[controllers]`, `[outer_loop]`,
//! `[command_filter]`), every key optional. A law's table (`[controllers.<law>.<ch>]`) is read
//! as names and numbers, which the converter checks against the law's declarations (issue 13):
//! no law's keys are written out here.

use super::raw::{Apply, overrides};
use crate::sim::channels::Channel;
use crate::sim::control::{builtins, registry};
use crate::sim::outer_loop::{CommandFilterGains, OuterLoopGains};
use serde::de::{self, DeserializeSeed, MapAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize};

/// `[controllers.<law>]`: `all` applies to every channel, then each channel's own table. Each
/// table is boxed: a session log's one-key gain edit holds one small table, not six laws times
/// five channels of empty ones (issue 11, item 7).
#[derive(Clone, Debug, Deserialize, Serialize)]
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

    /// Each channel's own table made by `f` (none where it gives `None`); no `all` table.
    pub(crate) fn from_fn(f: impl Fn(Channel) -> Option<T>) -> Self {
        let table = |c| f(c).map(Box::new);
        PerChannel {
            all: None,
            z: table(Channel::Z),
            phi: table(Channel::Phi),
            theta: table(Channel::Theta),
            psi: table(Channel::Psi),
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

/// `[controllers.barrier]` as written: the breach policy beside the per-channel tables, read
/// and written by hand (serde's `flatten` would lose the file positions of errors).
#[derive(Debug, Default)]
struct RawBarrierSection {
    policy: Option<RawPolicy>,
    tables: PerChannel<RawParams>,
}

/// The keys of `[controllers.barrier]`.
const BARRIER_KEYS: &[&str] = &["policy", "all", "z", "phi", "theta", "psi"];

/// A key of `[controllers.barrier]`, refused at the key when it is none of [`BARRIER_KEYS`].
struct BarrierKey;

impl<'de> DeserializeSeed<'de> for BarrierKey {
    type Value = String;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<String, D::Error> {
        let key = String::deserialize(d)?;
        if BARRIER_KEYS.contains(&key.as_str()) { Ok(key) } else { Err(de::Error::unknown_field(&key, BARRIER_KEYS)) }
    }
}

impl Serialize for RawBarrierSection {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(None)?;
        if let Some(p) = &self.policy {
            map.serialize_entry("policy", p)?;
        }
        let t = &self.tables;
        for (key, table) in [("all", &t.all), ("z", &t.z), ("phi", &t.phi), ("theta", &t.theta), ("psi", &t.psi)] {
            if let Some(table) = table {
                map.serialize_entry(key, table)?;
            }
        }
        map.end()
    }
}

impl<'de> Deserialize<'de> for RawBarrierSection {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = RawBarrierSection;

            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("the table [controllers.barrier]")
            }

            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<RawBarrierSection, A::Error> {
                let mut raw = RawBarrierSection::default();
                while let Some(key) = map.next_key_seed(BarrierKey)? {
                    let t = &mut raw.tables;
                    match key.as_str() {
                        "policy" => raw.policy = Some(map.next_value()?),
                        "all" => t.all = Some(map.next_value()?),
                        "z" => t.z = Some(map.next_value()?),
                        "phi" => t.phi = Some(map.next_value()?),
                        "theta" => t.theta = Some(map.next_value()?),
                        // "psi": BarrierKey lets no other key through.
                        _ => t.psi = Some(map.next_value()?),
                    }
                }
                Ok(raw)
            }
        }
        d.deserialize_map(V)
    }
}

/// One table of one law's parameters as written (`[controllers.<law>.<ch>]`): name and value in
/// the order of the file. The names are checked against the law's declarations by the converter
/// ([`super::convert`]), which refuses one the law does not declare, at its key.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct RawParams(pub(crate) Vec<(String, f64)>);

impl Serialize for RawParams {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

impl<'de> Deserialize<'de> for RawParams {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = RawParams;

            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a table of parameters, each a number")
            }

            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<RawParams, A::Error> {
                let mut out = Vec::new();
                while let Some((k, v)) = map.next_entry::<String, f64>()? {
                    out.push((k, v));
                }
                Ok(RawParams(out))
            }
        }
        d.deserialize_map(V)
    }
}

/// `[controllers]`: one table per law, keyed by a built-in table's name
/// ([`crate::sim::control::builtins::TABLES`]) or a registered law's
/// ([`crate::sim::control::registry`]), in the order written; the barrier's breach policy. Any
/// other key is refused at the key.
#[derive(Debug, Default)]
pub(crate) struct RawControllers {
    /// `[controllers.barrier] policy`.
    pub(crate) policy: Option<RawPolicy>,
    /// Each law's tables, by the name of its table.
    pub(crate) tables: Vec<(String, PerChannel<RawParams>)>,
}

impl Serialize for RawControllers {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(None)?;
        let mut policy = self.policy;
        for (name, tables) in &self.tables {
            if name == "barrier" {
                let section = RawBarrierSection { policy: policy.take(), tables: tables.clone() };
                map.serialize_entry(name, &section)?;
            } else {
                map.serialize_entry(name, tables)?;
            }
        }
        if policy.is_some() {
            map.serialize_entry("barrier", &RawBarrierSection { policy, ..RawBarrierSection::default() })?;
        }
        map.end()
    }
}

/// A key of `[controllers]`: a built-in table or a registered law's name; anything else is an
/// unknown field, reported at the key.
struct ControllersKey;

impl<'de> DeserializeSeed<'de> for ControllersKey {
    type Value = String;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<String, D::Error> {
        let key = String::deserialize(d)?;
        if builtins::is_table(&key) || registry::find(&key).is_some() {
            return Ok(key);
        }
        let expected: Vec<String> = builtins::TABLES
            .iter()
            .map(|t| t.name.to_string())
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
                    let tables = if key == "barrier" {
                        let section: RawBarrierSection = map.next_value()?;
                        raw.policy = section.policy;
                        section.tables
                    } else {
                        map.next_value()?
                    };
                    raw.tables.push((key, tables));
                }
                Ok(raw)
            }
        }
        d.deserialize_map(V)
    }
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
