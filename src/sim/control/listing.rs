//! What `quadlab controllers` prints: every controller with its parameters (name, unit, default
//! per channel, rule, description), and what `quadlab check` prints: the gains a controller
//! will fly. Both read the declarations: a registered law's ([`super::api::ParamSpec`]) and the
//! built-ins' ([`super::builtins`]).

use super::ControllerKind;
use super::api::ParamSpec;
use super::builtins;
use super::gains::ControllerGains;
use crate::sim::channels::Channel;
use crate::sim::scenario::bounds::number;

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

impl ParamRow {
    fn of(key: String, p: &ParamSpec) -> ParamRow {
        ParamRow {
            key,
            unit: if p.unit.is_empty() { "-".to_string() } else { p.unit.to_string() },
            default: p.default,
            rule: p.rule(),
            description: p.description.to_string(),
        }
    }
}

/// The parameters of `k`, in file order.
pub fn params(k: ControllerKind) -> Vec<ParamRow> {
    if let Some(spec) = k.spec() {
        return spec.params.iter().map(|p| ParamRow::of(p.name.to_string(), p)).collect();
    }
    builtins::of_controller(k).map(|p| ParamRow::of(format!("{}.{}", p.table, p.spec.name), &p.spec)).collect()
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
    builtins::of_controller(k)
        .map(|p| (format!("{}.{}", p.table, p.spec.name), Channel::ALL.map(|c| (p.get)(gains, c))))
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
            for r in params(k) {
                assert!(!r.description.is_empty() && !r.rule.is_empty(), "{}: {r:?}", k.name());
            }
        }
        // PID's rows read as PID, not as the reason for their range.
        let pid = params(ControllerKind::Pid);
        assert!(pid[0].description.starts_with("proportional gain"), "{:?}", pid[0]);
        assert_eq!(pid[0].unit, "1/s²");
    }
}
