//! The sweep spec as written: serde structs with `deny_unknown_fields` ([`super::spec`] checks
//! what they mean).

use serde::Deserialize;
use std::collections::BTreeMap;
use toml::{Table, Value};

/// The most points one `linspace` or `logspace` makes.
const MAX_POINTS: u32 = 1_000_000;

/// The whole spec file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSpec {
    pub(super) base: String,
    pub(super) controllers: Vec<String>,
    pub(super) duration_s: Option<f64>,
    pub(super) index: Option<String>,
    #[serde(default)]
    pub(super) gains: BTreeMap<String, Table>,
    #[serde(default)]
    pub(super) axis: Vec<RawAxis>,
    pub(super) monte_carlo: Option<RawMonteCarlo>,
    #[serde(default)]
    pub(super) random: Vec<RawRandom>,
}

/// `[[axis]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawAxis {
    pub(super) key: String,
    pub(super) values: Option<Vec<Value>>,
    pub(super) linspace: Option<RawRange>,
    pub(super) logspace: Option<RawRange>,
}

/// `{ from, to, n }` of a `linspace` or `logspace`.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRange {
    pub(super) from: f64,
    pub(super) to: f64,
    pub(super) n: u32,
}

impl RawRange {
    /// The `n` points from `from` to `to`, both included (one point: `from`), evenly spaced, or
    /// evenly spaced in the logarithm when `log` (then both ends must be positive).
    pub(super) fn points(self, log: bool) -> Result<Vec<Value>, String> {
        let RawRange { from, to, n } = self;
        if !(from.is_finite() && to.is_finite()) {
            return Err("from and to must be finite numbers".into());
        }
        if n == 0 || n > MAX_POINTS {
            return Err(format!("must satisfy 1 <= n <= {MAX_POINTS} (got {n})"));
        }
        if log && !(from > 0.0 && to > 0.0) {
            return Err(format!("a logspace needs from > 0 and to > 0 (got {from}, {to})"));
        }
        let (a, b) = if log { (from.ln(), to.ln()) } else { (from, to) };
        let at = |i: u32| {
            // The ends exactly as written; between them a + (b − a) i/(n − 1).
            let x = if i == 0 {
                return from;
            } else if i == n - 1 {
                return to;
            } else {
                a + (b - a) * f64::from(i) / f64::from(n - 1)
            };
            if log { x.exp() } else { x }
        };
        Ok((0..n).map(|i| Value::Float(at(i))).collect())
    }
}

/// `[monte_carlo]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawMonteCarlo {
    pub(super) samples: u64,
    pub(super) seed: u64,
}

/// `[[random]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRandom {
    pub(super) key: String,
    pub(super) uniform: Option<[f64; 2]>,
    pub(super) normal: Option<[f64; 2]>,
    pub(super) log_uniform: Option<[f64; 2]>,
    pub(super) choice: Option<Vec<Value>>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_keep_their_ends_exactly() {
        let r = RawRange { from: 0.0, to: 1.0, n: 21 }.points(false).unwrap();
        assert_eq!(
            (r.len(), r[0].as_float(), r[20].as_float(), r[10].as_float()),
            (21, Some(0.0), Some(1.0), Some(0.5))
        );
        let l = RawRange { from: 0.01, to: 1.0, n: 3 }.points(true).unwrap();
        let l: Vec<f64> = l.iter().map(|v| v.as_float().unwrap()).collect();
        assert!(l[0] == 0.01 && (l[1] - 0.1).abs() < 1e-15 && l[2] == 1.0, "{l:?}");
        assert_eq!(RawRange { from: 2.0, to: 5.0, n: 1 }.points(false).unwrap(), vec![Value::Float(2.0)]);
        assert!(RawRange { from: 0.0, to: 1.0, n: 0 }.points(false).is_err());
        assert!(RawRange { from: 0.0, to: 1.0, n: 3 }.points(true).is_err());
    }
}
