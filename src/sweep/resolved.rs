//! `DIR/sweep.toml` (issue 14, item 2): the resolved spec (the base scenario written out in
//! full, every axis as its list of values, the gain sets), its SHA-256 and the quadlab version,
//! and which shard the directory holds. A resume and a merge compare the hash and version, so
//! parts of different sweeps never mix.

use super::spec::{Design, Distribution, SweepSpec};
use sha2::{Digest, Sha256};
use toml::{Table, Value};

/// quadlab's version, as `sweep.toml` records it.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// A part of a sweep: shard `k` of `n` (cells `i` with `i % n == k`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// This shard, `0 <= k < n`.
    pub k: u64,
    /// How many shards.
    pub n: u64,
}

impl Shard {
    /// The whole sweep.
    pub const WHOLE: Shard = Shard { k: 0, n: 1 };

    /// `K/N` parsed; refused unless `0 <= K < N`.
    pub fn parse(text: &str) -> Result<Shard, String> {
        let bad = || format!("`{text}` is not a shard: K/N with 0 <= K < N (e.g. 0/4)");
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (k, n) = (k.trim().parse::<u64>().map_err(|_| bad())?, n.trim().parse::<u64>().map_err(|_| bad())?);
        if n == 0 || k >= n {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }

    /// Whether cell `i` is this shard's.
    pub fn holds(self, i: u64) -> bool {
        i % self.n == self.k
    }

    /// This shard's cells of a sweep of `count`, in order.
    pub fn cells(self, count: u64) -> impl Iterator<Item = u64> {
        (self.k..count).step_by(usize::try_from(self.n).unwrap_or(usize::MAX))
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

/// The resolved spec as a table: what a run depends on, and nothing it does not.
pub fn spec_table(spec: &SweepSpec) -> Table {
    let mut t = Table::new();
    t.insert("base".into(), Value::Table(spec.base_table.clone()));
    t.insert("index".into(), Value::String(spec.index.clone()));
    t.insert(
        "controllers".into(),
        Value::Array(spec.controllers.iter().map(|c| Value::String(c.name.clone())).collect()),
    );
    let gains: Table =
        spec.controllers.iter().filter_map(|c| c.gains.clone()).map(|(l, g)| (l, Value::Table(g))).collect();
    if !gains.is_empty() {
        t.insert("gains".into(), Value::Table(gains));
    }
    match &spec.design {
        Design::Grid(axes) => {
            let axes = axes.iter().map(|a| {
                let mut at = Table::new();
                at.insert("key".into(), Value::String(a.key.as_str().into()));
                at.insert("values".into(), Value::Array(a.values.clone()));
                Value::Table(at)
            });
            t.insert("axis".into(), Value::Array(axes.collect()));
        }
        Design::MonteCarlo { samples, seed, draws } => {
            let mut mc = Table::new();
            // Written as text: TOML integers are signed 64-bit, a seed is any u64.
            mc.insert("samples".into(), Value::String(samples.to_string()));
            mc.insert("seed".into(), Value::String(seed.to_string()));
            t.insert("monte_carlo".into(), Value::Table(mc));
            let draws = draws.iter().map(|d| {
                let mut dt = Table::new();
                dt.insert("key".into(), Value::String(d.key.as_str().into()));
                let pair = |a: f64, b: f64| Value::Array(vec![Value::Float(a), Value::Float(b)]);
                let (name, v) = match &d.distribution {
                    Distribution::Uniform(a, b) => ("uniform", pair(*a, *b)),
                    Distribution::Normal(a, b) => ("normal", pair(*a, *b)),
                    Distribution::LogUniform(a, b) => ("log_uniform", pair(*a, *b)),
                    Distribution::Choice(c) => ("choice", Value::Array(c.clone())),
                };
                dt.insert(name.into(), v);
                Value::Table(dt)
            });
            t.insert("random".into(), Value::Array(draws.collect()));
        }
    }
    t
}

/// `sha256:<hex>` of the resolved spec's TOML text.
pub fn spec_hash(spec: &SweepSpec) -> String {
    let text = toml::to_string(&spec_table(spec)).unwrap_or_default();
    let digest = Sha256::digest(text.as_bytes());
    let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
    format!("sha256:{hex}")
}

/// What `sweep.toml` says about the directory it is in.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Stamp {
    /// The resolved spec's hash.
    pub hash: String,
    /// The quadlab version that wrote it.
    pub version: String,
    /// The shard the directory holds (`None`: merged from parts).
    pub shard: Option<Shard>,
    /// Cells in the whole sweep.
    pub cells: u64,
}

/// The text of `sweep.toml` for shard `shard` of `spec`: the stamp, then the resolved spec.
pub fn sweep_toml(spec: &SweepSpec, shard: Option<Shard>) -> String {
    stamp_text(&Stamp::of(spec, shard), &spec_table(spec))
}

impl Stamp {
    /// The stamp of shard `shard` of `spec` (`None`: merged), as this quadlab writes it.
    pub fn of(spec: &SweepSpec, shard: Option<Shard>) -> Stamp {
        Stamp { hash: spec_hash(spec), version: VERSION.to_string(), shard, cells: spec.cell_count() }
    }
}

/// The text of `sweep.toml` with `stamp` and the resolved spec table `spec`.
pub fn stamp_text(stamp: &Stamp, spec: &Table) -> String {
    let mut sweep = Table::new();
    sweep.insert("quadlab_version".into(), Value::String(stamp.version.clone()));
    sweep.insert("spec_hash".into(), Value::String(stamp.hash.clone()));
    sweep.insert("shard".into(), Value::String(stamp.shard.map_or_else(|| "merged".to_string(), |s| s.to_string())));
    sweep.insert("cells".into(), Value::String(stamp.cells.to_string()));
    let mut doc = Table::new();
    doc.insert("sweep".into(), Value::Table(sweep));
    doc.insert("spec".into(), Value::Table(spec.clone()));
    let body = toml::to_string(&doc).unwrap_or_default();
    format!("# Written by quadlab sweep: the resolved spec of this directory's results (issue 14).\n{body}")
}

/// The stamp of a `sweep.toml`'s text, or what is wrong with it.
pub fn read_stamp(text: &str) -> Result<Stamp, String> {
    let doc: Table = toml::from_str(text).map_err(|e| format!("does not parse: {}", e.message()))?;
    let sweep = doc.get("sweep").and_then(Value::as_table).ok_or("has no [sweep] table")?;
    let s = |k: &str| sweep.get(k).and_then(Value::as_str).ok_or(format!("has no sweep.{k}"));
    let shard = match s("shard")? {
        "merged" => None,
        other => Some(Shard::parse(other)?),
    };
    let cells = s("cells")?.parse().map_err(|_| "sweep.cells is not a count".to_string())?;
    Ok(Stamp { hash: s("spec_hash")?.to_string(), version: s("quadlab_version")?.to_string(), shard, cells })
}

/// The resolved spec table of a `sweep.toml`'s text (for the window's robustness view and
/// `merge`, which rebuild the spec from it).
pub fn read_spec_table(text: &str) -> Result<Table, String> {
    let doc: Table = toml::from_str(text).map_err(|e| format!("does not parse: {}", e.message()))?;
    doc.get("spec").and_then(Value::as_table).cloned().ok_or_else(|| "has no [spec] table".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_split_the_cells_and_refuse_bad_counts() {
        let s = Shard::parse("1/3").unwrap();
        assert_eq!(s.cells(8).collect::<Vec<_>>(), vec![1, 4, 7]);
        assert!(s.holds(4) && !s.holds(5));
        for bad in ["3/3", "0/0", "4/3", "x/2", "1", "-1/2"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
        assert_eq!(Shard::WHOLE.cells(3).collect::<Vec<_>>(), vec![0, 1, 2]);
    }
}
