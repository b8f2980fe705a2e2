//! The registry of laws written against [`super::api`] (issue 13): the built-in `stsmc` and any a
//! program registers at startup. A registered law is named by a [`LawId`] (its place here), so
//! [`super::ControllerKind::Registered`] stays `Copy` and the six paper laws keep their
//! static-dispatch path.

use super::ControllerKind;
use super::api::LawSpec;
use super::law_gains::{MAX_LAWS, MAX_PARAMS};
use crate::sim::channels::Channel;
use std::sync::{LazyLock, RwLock};

/// A registered law's place in the registry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LawId(pub(crate) u8);

impl LawId {
    /// Its index (0 for `stsmc`, then in order of registration).
    pub fn index(self) -> usize {
        usize::from(self.0)
    }
}

static LAWS: LazyLock<RwLock<Vec<&'static LawSpec>>> =
    LazyLock::new(|| RwLock::new(vec![Box::leak(Box::new(super::stsmc::spec()))]));

/// Why a law was not registered.
#[derive(Clone, Debug, PartialEq)]
pub enum RegisterError {
    /// A default breaks the law's own rule.
    BadDefault {
        /// The law.
        law: &'static str,
        /// The parameter.
        param: &'static str,
        /// The channel.
        channel: Channel,
        /// The rule broken.
        rule: String,
    },
    /// The name is taken (by a built-in or a registered law) or is not a plain lower-case name.
    BadName(String),
    /// Too many laws or parameters.
    Full(String),
}

impl std::fmt::Display for RegisterError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RegisterError::BadDefault { law, param, channel, rule } => {
                write!(f, "law `{law}` refused: the default {param} on {} {rule}", channel.name())
            }
            RegisterError::BadName(m) | RegisterError::Full(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for RegisterError {}

/// Adds `spec` to the registry and returns the controller that flies it. Refused when a default
/// breaks the law's own rules (naming the law and the rule), when the name is taken or not a
/// plain name (`[a-z0-9-]`), or when more than [`MAX_LAWS`] laws or [`MAX_PARAMS`] parameters
/// are asked for.
///
/// ```
/// use quadlab::sim::control::api::{Channel, ChannelLawApi, ChannelSignals, End, LawSpec, ParamSpec};
/// use quadlab::sim::control::{ControllerKind, registry};
///
/// /// `v = −k e − 2 √k ė`: a critically damped PD, written against the API alone.
/// #[derive(Clone, Debug)]
/// struct Pd(f64);
///
/// impl ChannelLawApi for Pd {
///     fn control(&mut self, _t_s: f64, e: f64, e_dot: f64) -> ChannelSignals {
///         ChannelSignals { v: -self.0 * e - 2.0 * self.0.sqrt() * e_dot, ..ChannelSignals::default() }
///     }
///     fn advance(&mut self, _h_s: f64) {}
///     fn reset(&mut self) {}
///     fn retune(&mut self, p: &[f64]) {
///         self.0 = p[0];
///     }
///     fn state(&self) -> Vec<f64> {
///         Vec::new()
///     }
///     fn clone_box(&self) -> Box<dyn ChannelLawApi> {
///         Box::new(self.clone())
///     }
/// }
///
/// let spec = LawSpec {
///     name: "doc-pd",
///     description: "critically damped PD",
///     has_surface: false,
///     params: vec![ParamSpec {
///         name: "k",
///         unit: "1/s²",
///         default: [4.0, 36.0, 36.0, 36.0],
///         min: End::Open(0.0),
///         max: End::Closed(1e6),
///         relation: None,
///         description: "stiffness of the error dynamics ë = −k e − 2√k ė",
///     }],
///     build: |_c: Channel, p: &[f64]| Box::new(Pd(p[0])),
/// };
/// let kind = registry::register(spec).unwrap();
/// assert_eq!(ControllerKind::from_name("doc-pd"), Some(kind));
/// ```
pub fn register(spec: LawSpec) -> Result<ControllerKind, RegisterError> {
    validate_spec(&spec)?;
    let mut laws = LAWS.write().unwrap_or_else(|e| e.into_inner());
    if laws.iter().any(|l| l.name == spec.name) {
        return Err(RegisterError::BadName(format!("law `{}` refused: the name is registered already", spec.name)));
    }
    if laws.len() >= MAX_LAWS {
        return Err(RegisterError::Full(format!("law `{}` refused: at most {MAX_LAWS} laws register", spec.name)));
    }
    let id = LawId(laws.len() as u8);
    laws.push(Box::leak(Box::new(spec)));
    Ok(ControllerKind::Registered(id))
}

/// The checks of [`register`] that need no registry.
pub fn validate_spec(spec: &LawSpec) -> Result<(), RegisterError> {
    let plain =
        |n: &str| !n.is_empty() && n.chars().all(|ch| ch.is_ascii_lowercase() || ch.is_ascii_digit() || ch == '-');
    if !plain(spec.name) || ControllerKind::ALL.iter().any(|k| k.name() == spec.name) || is_table_key(spec.name) {
        return Err(RegisterError::BadName(format!(
            "law `{}` refused: the name must be new and of a-z, 0-9 and -",
            spec.name
        )));
    }
    if spec.params.len() > MAX_PARAMS {
        return Err(RegisterError::Full(format!("law `{}` refused: at most {MAX_PARAMS} parameters", spec.name)));
    }
    let key =
        |n: &str| !n.is_empty() && n.chars().all(|ch| ch.is_ascii_lowercase() || ch.is_ascii_digit() || ch == '_');
    for (i, p) in spec.params.iter().enumerate() {
        if !key(p.name) || spec.params[..i].iter().any(|q| q.name == p.name) {
            return Err(RegisterError::BadName(format!(
                "law `{}` refused: parameter `{}` must be new and of a-z, 0-9 and _",
                spec.name, p.name
            )));
        }
    }
    for c in Channel::ALL {
        spec.check(&spec.defaults(c)).map_err(|(param, rule)| RegisterError::BadDefault {
            law: spec.name,
            param,
            channel: c,
            rule,
        })?;
    }
    Ok(())
}

/// The tables of `[controllers]` that are not laws.
fn is_table_key(name: &str) -> bool {
    matches!(name, "surface" | "barrier" | "all")
}

/// The law registered as `id`.
pub fn spec(id: LawId) -> Option<&'static LawSpec> {
    LAWS.read().unwrap_or_else(|e| e.into_inner()).get(id.index()).copied()
}

/// The law registered as `name`.
pub fn find(name: &str) -> Option<(LawId, &'static LawSpec)> {
    let laws = LAWS.read().unwrap_or_else(|e| e.into_inner());
    laws.iter().position(|l| l.name == name).map(|i| (LawId(i as u8), laws[i]))
}

/// Every registered law, in order of registration (`stsmc` first).
pub fn laws() -> Vec<(LawId, &'static LawSpec)> {
    let laws = LAWS.read().unwrap_or_else(|e| e.into_inner());
    laws.iter().enumerate().map(|(i, l)| (LawId(i as u8), *l)).collect()
}
