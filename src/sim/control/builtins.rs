//! The six built-in laws' parameters, declared once as data (issue 13, item 2): each gain of
//! [`ControllerGains`] with its table and key in files, the symbol the window labels it with,
//! its unit, its default per channel (read from spec §9's typed defaults in [`super::gains`]),
//! its rule (range and relation, as a [`ParamSpec`]), what it does, and why its range is what
//! it is. From this table come the scenario files' schema and validation of
//! `[controllers.<table>.<ch>]`, the session logs' gain edits ([`super::gain_edit`]), the
//! window's gains panel, `quadlab controllers` and `check`, the README's table of ranges and
//! the box a tuner searches ([`ParamSpec::search`]).
//!
//! The built-ins fly from the typed gain structs (static dispatch, spec §7–§9); `get` and `set`
//! are the one bridge between a declaration and its field.

use super::ControllerKind;
use super::api::{End, ParamSpec, Relation};
use super::gains::{AbtsmcGains, AsmcGains, BarrierGains, ControllerGains, FtsmcGains, PidGains, SurfaceGains};
use crate::sim::channels::Channel;
use End::{Closed, Open};

/// One declared gain of a built-in table.
#[derive(Clone, Copy, Debug)]
pub struct BuiltinParam {
    /// The table in files: `[controllers.<table>.<ch>]`.
    pub table: &'static str,
    /// Its declaration: key, unit, default per channel, rule, description.
    pub spec: ParamSpec,
    /// The symbol the window labels it with (`ε`, `ζ`, `Q_max`).
    pub symbol: &'static str,
    /// Why its range is what it is (the reason a refusal gives).
    pub why: &'static str,
    /// Its value on a channel.
    pub get: fn(&ControllerGains, Channel) -> f64,
    /// Sets its value on a channel.
    pub set: fn(&mut ControllerGains, Channel, f64),
}

/// A built-in gain table: its key in files and what it holds.
#[derive(Clone, Copy, Debug)]
pub struct Table {
    /// `[controllers.<name>]`.
    pub name: &'static str,
    /// One sentence on it.
    pub description: &'static str,
}

/// The built-in tables, in file order.
pub const TABLES: &[Table] = &[
    Table { name: "surface", description: "the fast terminal surface of ABFTSMC, ABFTSMC-sign and FTSMC (spec §7.1)" },
    Table {
        name: "barrier", description: "the adaptive barrier gain of ABFTSMC, ABFTSMC-sign and ABTSMC (spec §7.3)"
    },
    Table { name: "ftsmc", description: "FTSMC's fixed reaching law (spec §8.2)" },
    Table { name: "asmc", description: "ASMC's integral surface and adaptive gain (spec §8.1)" },
    Table { name: "abtsmc", description: "ABTSMC's surfaces (spec §8.3)" },
    Table { name: "pid", description: "the PID reference law (quadlab's)" },
];

/// A declaration of `table.key` of typed gains `$ty` (whose `default_for` gives the defaults).
macro_rules! param {
    ($table:ident . $key:ident : $ty:ty, $symbol:literal, $unit:literal, $min:expr, $max:expr, $rel:expr,
     $desc:literal, $why:expr) => {
        BuiltinParam {
            table: stringify!($table),
            spec: ParamSpec {
                name: stringify!($key),
                unit: $unit,
                default: [
                    <$ty>::default_for(Channel::Z).$key,
                    <$ty>::default_for(Channel::Phi).$key,
                    <$ty>::default_for(Channel::Theta).$key,
                    <$ty>::default_for(Channel::Psi).$key,
                ],
                min: $min,
                max: $max,
                relation: $rel,
                description: $desc,
            },
            symbol: $symbol,
            why: $why,
            get: |g, c| g.$table.get(c).$key,
            set: |g, c, v| g.$table.get_mut(c).$key = v,
        }
    };
}

/// Why the built-ins' exponents of (0, 1) stop at 0.01.
const EXPONENT_WHY: &str = "a finite-time exponent in (0, 1) (spec §8.2, §8.3); ABTSMC's surface raises to 1/γ_t, which overflows for a vanishing γ_t";
/// Why the surface and adaptation rates are in [1e-6, 1e4].
const RATE_WHY: &str = "surface and adaptation gains (spec §8.1, §8.3, > 0); the paper's are at most 36";
/// Why the adaptive gains' caps are in [1e-6, 1e6].
const CAP_WHY: &str = "the adaptive gain's cap (virtual acceleration units): 1e6, about 10⁵ g, saturates any rotor";
/// Why a dead zone is in [0, 1e3].
const DEAD_ZONE_WHY: &str = "an adaptation dead zone on the surface (barrier: also below ε/2, paper eq. 37)";
/// Why PID's gains are in [0, 1e6].
const PID_WHY: &str = "a triple pole at 100 rad/s (k_i = 1e6 1/s³), far faster than the attitude's default 6 rad/s";

/// Every built-in gain, table by table in [`TABLES`] order, each table in file order. The
/// index of a gain here is what a session-log edit stores ([`super::gain_edit`]).
pub const PARAMS: &[BuiltinParam] = &[
    param!(surface.b1: SurfaceGains, "b1", "", Closed(1e-6), Closed(1e4), None,
        "weight of sig^α(e) in the surface δ = e + b1 sig^α(e) + b2 sig^β(ė) (spec §7.1)",
        "weights of the surface's terms (spec §7.1, b > 0); the paper's are 5 and 9"),
    param!(surface.b2: SurfaceGains, "b2", "", Closed(1e-6), Closed(1e4), None,
        "weight of sig^β(ė) in the surface δ (spec §7.1); the equivalent control divides by β b2",
        "weights of the surface's terms (spec §7.1, b > 0); the paper's are 5 and 9"),
    param!(surface.alpha: SurfaceGains, "α", "", Open(1.0), Closed(10.0),
        Some(Relation::Above { other: "beta", factor: 1.0 }),
        "exponent of the error term of δ (spec §7.1), α > β",
        "α > β > 1 (spec §7.1); sig^α of a 1e6 m error stays finite to α = 50, and the paper's is 2"),
    param!(surface.beta: SurfaceGains, "β", "", Open(1.0), Open(2.0), None,
        "exponent of the rate term of δ (spec §7.1), 1 < β < 2 keeps the equivalent control finite",
        "spec [R-13]: β >= 2 makes the equivalent control singular"),
    param!(barrier.rho: BarrierGains, "ρ", "1/s", Closed(1e-6), Closed(1e4), None,
        "rate of the reaching-phase gain Q̇_a = ρ |δ| (spec §7.3)",
        "the reaching-phase adaptation rate (spec §7.3, ρ > 0); the paper's is 5"),
    param!(barrier.mu: BarrierGains, "μ", "m/s²", Closed(0.0), Closed(1e4), None,
        "constant floor of the switching gain (Q̂ + μ) (spec §7.2, §7.3)",
        "the switching floor (spec §7.3, μ >= 0); the paper's is 5"),
    param!(barrier.epsilon: BarrierGains, "ε", "", Closed(1e-6), Closed(1e3), None,
        "half-width ε of the barrier on the sliding variable: phase B holds |δ| < ε (spec §7.3)",
        "the barrier's half-width on δ: below 1e-6 no step holds δ inside it (and ε/2 of a subnormal ε is 0); above 1e3 the barrier phase never ends"),
    param!(barrier.zeta_ratio: BarrierGains, "ζ", "", Closed(1e-6), Closed(100.0), None,
        "the tanh boundary layer ζ_bl = ζ_r ε as a multiple of ε (spec §7.2, [R-15])",
        "the boundary layer as a multiple of ε (spec [R-15])"),
    param!(barrier.q_max: BarrierGains, "Q_max", "m/s²", Closed(1e-6), Closed(1e6), None,
        "cap of the adaptive gain Q̂ (spec §7.3)", CAP_WHY),
    param!(barrier.dead_zone: BarrierGains, "ζ_dz", "", Closed(0.0), Closed(1e3),
        Some(Relation::Below { other: "epsilon", factor: 0.5 }),
        "no reaching-phase adaptation while |δ| is below it (paper eq. 37; 0 = off)", DEAD_ZONE_WHY),
    param!(ftsmc.k1: FtsmcGains, "k1", "1/s²", Closed(0.0), Closed(1e4), None,
        "linear reaching gain: v = v_eq − k1 δ − k2 sig^ρ_f(δ) (spec §8.2)",
        "fixed reaching gains (spec §8.2, >= 0); the paper's are 2 and 10"),
    param!(ftsmc.k2: FtsmcGains, "k2", "", Closed(0.0), Closed(1e4), None,
        "power reaching gain of sig^ρ_f(δ) (spec §8.2)",
        "fixed reaching gains (spec §8.2, >= 0); the paper's are 2 and 10"),
    param!(ftsmc.rho_f: FtsmcGains, "ρ_f", "", Closed(0.01), Open(1.0), None,
        "exponent of the power reaching term, in (0, 1): finite-time reaching (spec §8.2)", EXPONENT_WHY),
    param!(asmc.lambda1: AsmcGains, "λ1", "1/s", Closed(1e-6), Closed(1e4), None,
        "weight of the error e in the surface s = ė + λ1 e + λ0 ∫e (spec §8.1)", RATE_WHY),
    param!(asmc.lambda0: AsmcGains, "λ0", "1/s²", Closed(1e-6), Closed(1e4), None,
        "integral weight of the surface s (spec §8.1); sliding gives ë + λ1 ė + λ0 e = 0", RATE_WHY),
    param!(asmc.eta: AsmcGains, "η", "m/s²", Closed(0.0), Closed(1e4), None,
        "constant floor of the switching gain (K̂ + η) sign(s) (spec §8.1)",
        "ASMC's switching floor (spec §8.1, >= 0); the paper's is 5"),
    param!(asmc.gamma: AsmcGains, "γ", "1/s²", Closed(1e-6), Closed(1e4), None,
        "adaptation rate K̂̇ = γ |s| (spec §8.1)", RATE_WHY),
    param!(asmc.k_max: AsmcGains, "K_max", "m/s²", Closed(1e-6), Closed(1e6), None,
        "cap of the adaptive gain K̂ (spec §8.1)", CAP_WHY),
    param!(asmc.dead_zone: AsmcGains, "s_dz", "m/s", Closed(0.0), Closed(1e3), None,
        "no adaptation while |s| is below it (spec §8.1; 0 = off)", DEAD_ZONE_WHY),
    param!(abtsmc.lambda: AbtsmcGains, "λ", "1/s", Closed(1e-6), Closed(1e4), None,
        "slope of the linear surface s = ė + λ e (spec §8.3)", RATE_WHY),
    param!(abtsmc.k1: AbtsmcGains, "k1", "1/s", Closed(1e-6), Closed(1e4), None,
        "linear gain of the terminal integral İ = k1 s + k2 sig^γt(s) (spec §8.3)", RATE_WHY),
    param!(abtsmc.k2: AbtsmcGains, "k2", "", Closed(1e-6), Closed(1e4), None,
        "power gain of the terminal integral (spec §8.3)", RATE_WHY),
    param!(abtsmc.gamma_t: AbtsmcGains, "γ_t", "", Closed(0.01), Open(1.0), None,
        "exponent of the terminal integral, in (0, 1): finite-time on σ = 0 (spec §8.3)", EXPONENT_WHY),
    param!(pid.kp: PidGains, "k_p", "1/s²", Closed(0.0), Closed(1e6), None,
        "proportional gain: v = −k_p e − k_d ė − k_i ∫e", PID_WHY),
    param!(pid.ki: PidGains, "k_i", "1/s³", Closed(0.0), Closed(1e6), None,
        "integral gain (its term is held to the anti-windup limit)", PID_WHY),
    param!(pid.kd: PidGains, "k_d", "1/s", Closed(0.0), Closed(1e6), None, "derivative gain", PID_WHY),
    param!(pid.integral_limit: PidGains, "|k_i ∫e| max", "m/s²", Closed(1e-6), Closed(1e6), None,
        "anti-windup: |k_i ∫e| is held below this",
        "the anti-windup limit in virtual acceleration units"),
];

/// The gains of `table`, in file order (none for a name that is not a built-in table).
pub fn of_table(table: &str) -> impl Iterator<Item = &'static BuiltinParam> + Clone + '_ {
    PARAMS.iter().filter(move |p| p.table == table)
}

/// The gain `table.key`, if declared.
pub fn find(table: &str, key: &str) -> Option<&'static BuiltinParam> {
    of_table(table).find(|p| p.spec.name == key)
}

/// Whether `name` is a built-in table.
pub fn is_table(name: &str) -> bool {
    TABLES.iter().any(|t| t.name == name)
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

/// The gains `k` flies with, in [`tables`] order (none for a registered law).
pub fn of_controller(k: ControllerKind) -> impl Iterator<Item = &'static BuiltinParam> {
    tables(k).iter().flat_map(|t| of_table(t))
}

/// The rules of `table` on channel `c` of `g`: every range, then every relation; the first
/// broken, with the key and the rule.
pub fn check_table(table: &str, g: &ControllerGains, c: Channel) -> Result<(), (&'static str, String)> {
    let params = of_table(table);
    let values: Vec<f64> = params.clone().map(|p| (p.get)(g, c)).collect();
    super::api::check_all(params.map(|p| (&p.spec, p.why)), &values)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_table_is_declared_in_order_and_every_gain_once() {
        let order: Vec<&str> = PARAMS.iter().map(|p| p.table).collect();
        let mut tables = order.clone();
        tables.dedup();
        assert_eq!(tables, TABLES.iter().map(|t| t.name).collect::<Vec<_>>(), "tables in TABLES order");
        for p in PARAMS {
            assert_eq!(of_table(p.table).filter(|q| q.spec.name == p.spec.name).count(), 1, "{}", p.spec.name);
        }
    }

    #[test]
    fn the_defaults_keep_their_own_rules_and_get_set_reach_the_field() {
        let d = ControllerGains::default();
        for t in TABLES {
            for c in Channel::ALL {
                assert_eq!(check_table(t.name, &d, c), Ok(()), "{} on {}", t.name, c.name());
            }
        }
        for (i, p) in PARAMS.iter().enumerate() {
            for c in Channel::ALL {
                assert_eq!((p.get)(&d, c).to_bits(), p.spec.default_for(c).to_bits(), "{}.{}", p.table, p.spec.name);
                let mut g = d;
                (p.set)(&mut g, c, 100.0 + i as f64);
                assert_eq!((p.get)(&g, c), 100.0 + i as f64);
                let others = PARAMS.iter().filter(|q| !std::ptr::eq(*q, p));
                assert!(others.clone().all(|q| (q.get)(&g, c).to_bits() == (q.get)(&d, c).to_bits()));
            }
        }
    }

    #[test]
    fn a_relation_is_checked_after_the_ranges() {
        let mut g = ControllerGains::default();
        g.surface.phi.beta = 3.0;
        let (key, rule) = check_table("surface", &g, Channel::Phi).unwrap_err();
        assert_eq!(key, "beta", "{rule}");
        g.surface.phi.beta = 1.6;
        g.surface.phi.alpha = 1.5;
        let (key, rule) = check_table("surface", &g, Channel::Phi).unwrap_err();
        assert_eq!((key, rule.as_str()), ("alpha", "must satisfy alpha > beta = 1.6 (beta = 1.6, got alpha = 1.5)"));
        assert_eq!(
            find("barrier", "dead_zone").map(|p| p.spec.rule()).as_deref(),
            Some("0 <= dead_zone <= 1000 and dead_zone < epsilon/2")
        );
    }

    #[test]
    fn a_tuner_searches_inside_the_rule() {
        for p in PARAMS {
            for c in Channel::ALL {
                let s = p.spec.search(c);
                assert!(s.min < s.max, "{}.{}: {s:?}", p.table, p.spec.name);
                assert!(
                    p.spec.check_range(s.min, "").is_ok() && p.spec.check_range(s.max, "").is_ok(),
                    "{}.{}: {s:?}",
                    p.table,
                    p.spec.name
                );
            }
        }
        let eps = find("barrier", "epsilon").map(|p| p.spec.search(Channel::Z));
        assert_eq!(eps, Some(super::super::api::Search { min: 0.005, max: 0.5, log: true }));
    }
}
