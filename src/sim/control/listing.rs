//! What `quadlab controllers` prints: every controller with its parameters (name, unit, default
//! per channel, rule, description). A registered law's rows come from its declarations
//! ([`super::api::ParamSpec`]); a built-in's from its gain tables, the range table of
//! [`crate::sim::scenario::bounds`], the relations the validator adds and a table of what each
//! parameter does (until the built-ins are declared laws too).

use super::ControllerKind;
use super::gain_edit::PARAMS;
use super::gains::ControllerGains;
use crate::sim::channels::Channel;
use crate::sim::scenario::bounds::{BOUNDS, Bound, number};

/// One parameter as listed.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamRow {
    /// Its key in files, with the table for a built-in (`surface.b1`): `[controllers.<table>.<ch>]`.
    pub key: String,
    /// Its unit, `-` for a pure number.
    pub unit: String,
    /// The default on z, φ, θ, ψ.
    pub default: [f64; 4],
    /// The rule it must satisfy.
    pub rule: String,
    /// What it does.
    pub description: String,
}

/// The gain tables (`[controllers.<table>]`) a built-in flies with; a registered law reads its
/// own table, named as the law.
pub fn tables(k: ControllerKind) -> &'static [&'static str] {
    match k {
        ControllerKind::Abftsmc | ControllerKind::AbftsmcSign => &["surface", "barrier"],
        ControllerKind::Ftsmc => &["surface", "ftsmc"],
        ControllerKind::Asmc => &["asmc"],
        ControllerKind::Abtsmc => &["abtsmc", "barrier"],
        ControllerKind::Pid => &["pid"],
        ControllerKind::Registered(_) => &[],
    }
}

/// The row of [`BOUNDS`] that holds `controllers.<table>.<ch>.<key>`. A row's keys read
/// `controllers.asmc.<ch>.lambda1, lambda0; controllers.abtsmc.<ch>.k1`: a key without a table
/// belongs to the last table named.
fn bound_of(table: &str, key: &str) -> Option<&'static Bound> {
    let wanted = format!("controllers.{table}.<ch>.");
    BOUNDS.iter().find(|b| {
        let mut prefix = "";
        b.keys.split([';', ',']).map(str::trim).filter(|k| !k.is_empty()).any(|item| {
            let k = match item.rfind(".<ch>.") {
                Some(i) => {
                    prefix = &item[..i + 6];
                    &item[i + 6..]
                }
                None => item,
            };
            prefix == wanted && k == key
        })
    })
}

/// The relations the validator adds to a built-in's ranges (spec §7.1, §7.3).
fn relation(table: &str, key: &str) -> Option<&'static str> {
    match (table, key) {
        ("surface", "alpha") => Some("alpha > beta"),
        ("barrier", "dead_zone") => Some("dead_zone < epsilon/2"),
        _ => None,
    }
}

/// What a built-in's parameter does and its unit (spec §7, §8, quadlab's PID), for the
/// listing; `None` for a key this table does not know (the range table's reason is used then).
/// The units are those of the altitude channel (m); the attitude channels read rad for m.
fn describe(table: &str, key: &str) -> Option<(&'static str, &'static str)> {
    Some(match (table, key) {
        ("surface", "b1") => ("", "weight of sig^α(e) in the surface δ = e + b1 sig^α(e) + b2 sig^β(ė) (spec §7.1)"),
        ("surface", "b2") => {
            ("", "weight of sig^β(ė) in the surface δ (spec §7.1); the equivalent control divides by β b2")
        }
        ("surface", "alpha") => ("", "exponent of the error term of δ (spec §7.1), α > β"),
        ("surface", "beta") => {
            ("", "exponent of the rate term of δ (spec §7.1), 1 < β < 2 keeps the equivalent control finite")
        }
        ("barrier", "rho") => ("1/s", "rate of the reaching-phase gain Q̇_a = ρ |δ| (spec §7.3)"),
        ("barrier", "mu") => ("m/s²", "constant floor of the switching gain (Q̂ + μ) (spec §7.2, §7.3)"),
        ("barrier", "epsilon") => {
            ("", "half-width ε of the barrier on the sliding variable: phase B holds |δ| < ε (spec §7.3)")
        }
        ("barrier", "zeta_ratio") => {
            ("", "the tanh boundary layer ζ_bl = ζ_r ε as a multiple of ε (spec §7.2, [R-15])")
        }
        ("barrier", "q_max") => ("m/s²", "cap of the adaptive gain Q̂ (spec §7.3)"),
        ("barrier", "dead_zone") => ("", "no reaching-phase adaptation while |δ| is below it (paper eq. 37; 0 = off)"),
        ("ftsmc", "k1") => ("1/s²", "linear reaching gain: v = v_eq − k1 δ − k2 sig^ρ_f(δ) (spec §8.2)"),
        ("ftsmc", "k2") => ("", "power reaching gain of sig^ρ_f(δ) (spec §8.2)"),
        ("ftsmc", "rho_f") => ("", "exponent of the power reaching term, in (0, 1): finite-time reaching (spec §8.2)"),
        ("asmc", "lambda1") => ("1/s", "weight of the error e in the surface s = ė + λ1 e + λ0 ∫e (spec §8.1)"),
        ("asmc", "lambda0") => {
            ("1/s²", "integral weight of the surface s (spec §8.1); sliding gives ë + λ1 ė + λ0 e = 0")
        }
        ("asmc", "eta") => ("m/s²", "constant floor of the switching gain (K̂ + η) sign(s) (spec §8.1)"),
        ("asmc", "gamma") => ("1/s²", "adaptation rate K̂̇ = γ |s| (spec §8.1)"),
        ("asmc", "k_max") => ("m/s²", "cap of the adaptive gain K̂ (spec §8.1)"),
        ("asmc", "dead_zone") => ("m/s", "no adaptation while |s| is below it (spec §8.1; 0 = off)"),
        ("abtsmc", "lambda") => ("1/s", "slope of the linear surface s = ė + λ e (spec §8.3)"),
        ("abtsmc", "k1") => ("1/s", "linear gain of the terminal integral İ = k1 s + k2 sig^γt(s) (spec §8.3)"),
        ("abtsmc", "k2") => ("", "power gain of the terminal integral (spec §8.3)"),
        ("abtsmc", "gamma_t") => ("", "exponent of the terminal integral, in (0, 1): finite-time on σ = 0 (spec §8.3)"),
        ("pid", "kp") => ("1/s²", "proportional gain: v = −k_p e − k_d ė − k_i ∫e"),
        ("pid", "ki") => ("1/s³", "integral gain (its term is held to the anti-windup limit)"),
        ("pid", "kd") => ("1/s", "derivative gain"),
        ("pid", "integral_limit") => ("m/s²", "anti-windup: |k_i ∫e| is held below this"),
        _ => return None,
    })
}

/// The parameters of `k`, in file order.
pub fn params(k: ControllerKind) -> Vec<ParamRow> {
    if let Some(spec) = k.spec() {
        return spec
            .params
            .iter()
            .map(|p| ParamRow {
                key: p.name.to_string(),
                unit: if p.unit.is_empty() { "-".to_string() } else { p.unit.to_string() },
                default: p.default,
                rule: p.rule(),
                description: p.description.to_string(),
            })
            .collect();
    }
    let d = ControllerGains::default();
    tables(k)
        .iter()
        .flat_map(|t| PARAMS.iter().filter(move |p| p.table == *t))
        .map(|p| {
            let b = bound_of(p.table, p.key);
            let range = b.map_or_else(String::new, |b| b.inequality(p.key));
            let rule = match relation(p.table, p.key) {
                Some(r) => format!("{range} and {r}"),
                None => range,
            };
            let why = b.map_or("", |b| b.why);
            let (unit, description) = describe(p.table, p.key).unwrap_or(("", why));
            let unit = if unit.is_empty() { b.map_or("", |b| b.unit) } else { unit };
            ParamRow {
                key: format!("{}.{}", p.table, p.key),
                unit: if unit.is_empty() { "-" } else { unit }.to_string(),
                default: Channel::ALL.map(|c| (p.get)(&d, c)),
                rule,
                description: description.to_string(),
            }
        })
        .collect()
}

/// The gains `k` flies with from `gains`: each of its parameters ([`params`]' keys) and its
/// value on z, φ, θ, ψ.
pub fn flown(k: ControllerKind, gains: &ControllerGains) -> Vec<(String, [f64; 4])> {
    if let ControllerKind::Registered(id) = k {
        let Some(spec) = k.spec() else { return Vec::new() };
        return spec
            .params
            .iter()
            .enumerate()
            .map(|(p, decl)| (decl.name.to_string(), Channel::ALL.map(|c| gains.laws.get(id, c, p))))
            .collect();
    }
    tables(k)
        .iter()
        .flat_map(|t| PARAMS.iter().filter(move |p| p.table == *t))
        .map(|p| (format!("{}.{}", p.table, p.key), Channel::ALL.map(|c| (p.get)(gains, c))))
        .collect()
}

/// [`flown`] as text: a header line, then one line per parameter (at most 5 decimals), and the
/// breach policy of a barrier method.
pub fn flown_text(k: ControllerKind, gains: &ControllerGains) -> String {
    let rows = flown(k, gains);
    let width = rows.iter().map(|r| r.0.chars().count()).max().unwrap_or(0).max(9);
    let mut out = format!("  {:<width$}  {:>9} {:>9} {:>9} {:>9}\n", "parameter", "z", "phi", "theta", "psi");
    for (key, v) in rows {
        let [z, phi, theta, psi] = v.map(format_default);
        out.push_str(&format!("  {key:<width$}  {z:>9} {phi:>9} {theta:>9} {psi:>9}\n"));
    }
    if k.has_barrier() {
        out.push_str(&format!("  {:<width$}  {}\n", "barrier.policy", gains.breach_policy.name()));
    }
    out
}

/// The listing of every controller ([`ControllerKind::all`]): a heading per controller, then one
/// line per parameter.
pub fn listing() -> String {
    let mut out = String::new();
    for k in ControllerKind::all() {
        let origin = if k.spec().is_some() { "registered" } else { "built-in" };
        out.push_str(&format!("{} ({origin}): {}\n", k.name(), k.description()));
        let rows = params(k);
        let width = rows.iter().map(|r| r.key.chars().count()).max().unwrap_or(0).max(9);
        let unit_width = rows.iter().map(|r| r.unit.chars().count()).max().unwrap_or(0).max(4);
        out.push_str(&format!(
            "  {:<width$}  {:<unit_width$}  {:>9} {:>9} {:>9} {:>9}  rule; description\n",
            "parameter", "unit", "z", "phi", "theta", "psi"
        ));
        for r in rows {
            let [z, phi, theta, psi] = r.default.map(format_default);
            out.push_str(&format!(
                "  {:<width$}  {:<unit_width$}  {z:>9} {phi:>9} {theta:>9} {psi:>9}  {}; {}\n",
                r.key, r.unit, r.rule, r.description
            ));
        }
        out.push('\n');
    }
    out.push_str("Set them in a scenario file as [controllers.<table>.<channel>] <parameter> = value (channel z, phi, theta, psi or all).\n");
    out.push_str("Units are the altitude channel's (m, m/s, m/s²); on phi, theta and psi read rad for m.\n");
    out
}

/// A default as the listing prints it: at most 5 decimals, or in `1e6` form when large or tiny.
fn format_default(v: f64) -> String {
    if v.abs() >= 1e5 || (v != 0.0 && v.abs() < 1e-3) {
        number(v)
    } else {
        format!("{v:.5}").trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_built_in_parameter_says_what_it_does() {
        for k in ControllerKind::ALL {
            for t in tables(k) {
                for p in PARAMS.iter().filter(|p| p.table == *t) {
                    let d = describe(p.table, p.key);
                    assert!(d.is_some_and(|(_, text)| !text.is_empty()), "{}.{} has no description", p.table, p.key);
                }
            }
        }
        // PID's rows read as PID, not as the reason for their range.
        let pid = params(ControllerKind::Pid);
        assert!(pid[0].description.starts_with("proportional gain"), "{:?}", pid[0]);
        assert_eq!(pid[0].unit, "1/s²");
    }
}
