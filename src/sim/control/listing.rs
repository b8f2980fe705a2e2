//! What `quadlab controllers` prints: every controller with its parameters (name, unit, default
//! per channel, rule, description). A registered law's rows come from its declarations
//! ([`super::api::ParamSpec`]); a built-in's from its gain tables, the range table of
//! [`crate::sim::scenario::bounds`] and the relations the validator adds.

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

/// The gain tables a built-in flies with.
fn tables(k: ControllerKind) -> &'static [&'static str] {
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
            ParamRow {
                key: format!("{}.{}", p.table, p.key),
                unit: b.map_or("-", |b| if b.unit.is_empty() { "-" } else { b.unit }).to_string(),
                default: Channel::ALL.map(|c| (p.get)(&d, c)),
                rule,
                description: b.map_or("", |b| b.why).to_string(),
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
