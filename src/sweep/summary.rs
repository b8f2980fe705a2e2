//! `DIR/summary.md` (issue 14, item 2): survival per controller, quantiles of the post-fault
//! ITAE per output, the worst cells, and which controller wins where. Computed from the text of
//! `results.csv` alone (and the spec's controllers and index), so a merged sweep and an
//! unsharded one write the same bytes.

use crate::sim::channels::Output;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// The rows of a `results.csv`, as text fields by column name.
pub struct Table {
    /// The column names.
    pub header: Vec<String>,
    /// The rows' fields.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// `results.csv`'s text parsed.
    pub fn parse(text: &str) -> Result<Table, String> {
        let mut r = csv::ReaderBuilder::new().has_headers(true).from_reader(text.as_bytes());
        let header = r.headers().map_err(|e| e.to_string())?.iter().map(String::from).collect();
        let rows = r
            .records()
            .map(|rec| rec.map(|x| x.iter().map(String::from).collect()).map_err(|e| e.to_string()))
            .collect::<Result<_, _>>()?;
        Ok(Table { header, rows })
    }

    /// The index of column `name`.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    /// The rows of `controller`.
    pub fn of<'a>(&'a self, controller: &'a str) -> impl Iterator<Item = &'a Vec<String>> + 'a {
        let c = self.column("controller").unwrap_or(1);
        self.rows.iter().filter(move |r| r[c] == controller)
    }
}

/// A number as the summary prints it: 4 significant digits.
fn sig4(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (3 - v.abs().log10().floor() as i32).max(0) as usize;
    if v.abs() >= 1e6 || v.abs() < 1e-3 { format!("{v:.3e}") } else { format!("{v:.digits$}") }
}

/// The nearest-rank quantile `q` of sorted `v`.
fn quantile(v: &[f64], q: f64) -> f64 {
    let i = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1;
    v[i]
}

/// The summary of `results` for `controllers` (in the spec's order), ranked by `index`; `keys`
/// are the swept key paths and `hash` the spec's.
pub fn summary(results: &Table, controllers: &[String], keys: &[String], index: &str, hash: &str) -> String {
    let col = |n: &str| results.column(n);
    let (status, t_fail, reason, cell) = (col("status"), col("t_fail_s"), col("reason"), col("cell"));
    let num = |r: &Vec<String>, c: Option<usize>| c.and_then(|c| r[c].parse::<f64>().ok());
    let is = |r: &Vec<String>, s: &str| status.is_some_and(|c| r[c] == s);
    let cells: std::collections::BTreeSet<&str> =
        results.rows.iter().filter_map(|r| cell.map(|c| r[c].as_str())).collect();
    let mut out = String::new();
    let _ = writeln!(out, "# Sweep summary\n");
    let _ = writeln!(
        out,
        "{} cells over {}, {} controllers; spec {hash}.\n",
        cells.len(),
        keys.join(", "),
        controllers.len()
    );
    let _ = writeln!(
        out,
        "## Survival\n\nKept control: runs that flew to the end; lost: runs stopped by a lost-control check (spec §5.2); invalid: cells whose scenario breaks a rule (not flown).\n"
    );
    let _ = writeln!(out, "| controller | kept control | lost | invalid | survival |\n| --- | --- | --- | --- | --- |");
    for k in controllers {
        let (ok, lost, invalid) = results.of(k).fold((0, 0, 0), |(o, l, i), r| {
            (o + usize::from(is(r, "ok")), l + usize::from(is(r, "lost")), i + usize::from(is(r, "invalid")))
        });
        let rate =
            if ok + lost == 0 { "-".to_string() } else { format!("{:.1} %", 100.0 * ok as f64 / (ok + lost) as f64) };
        let _ = writeln!(out, "| {k} | {ok} | {lost} | {invalid} | {rate} |");
    }
    let _ = writeln!(
        out,
        "\n## Post-fault ITAE\n\nQuantiles (nearest rank) over the cells where the controller kept control; ∫ t |e| dt over [t_f, T] (spec §6).\n"
    );
    let _ = writeln!(
        out,
        "| controller | output | min | p10 | median | p90 | max |\n| --- | --- | --- | --- | --- | --- | --- |"
    );
    for k in controllers {
        for o in Output::ALL {
            let c = col(&format!("post_itae_{}", o.name()));
            let mut v: Vec<f64> = results.of(k).filter(|r| is(r, "ok")).filter_map(|r| num(r, c)).collect();
            if v.is_empty() {
                continue;
            }
            v.sort_by(f64::total_cmp);
            let q = [0.0, 0.1, 0.5, 0.9, 1.0].map(|q| sig4(if q == 0.0 { v[0] } else { quantile(&v, q) }));
            let _ = writeln!(out, "| {k} | {} | {} | {} | {} | {} | {} |", o.name(), q[0], q[1], q[2], q[3], q[4]);
        }
    }
    let ic = col(index);
    let _ = writeln!(
        out,
        "\n## Worst cells\n\nPer controller: the lost runs, earliest failure first, then the highest `{index}` among those that kept control (at most 5).\n"
    );
    let _ = writeln!(out, "| controller | cell | {} | status | t_fail (s) | {index} | reason |", keys.join(" | "));
    let _ = writeln!(out, "| --- | --- |{} --- | --- | --- | --- |", " --- |".repeat(keys.len()));
    for k in controllers {
        let mut lost: Vec<&Vec<String>> = results.of(k).filter(|r| is(r, "lost")).collect();
        lost.sort_by(|a, b| num(a, t_fail).unwrap_or(f64::MAX).total_cmp(&num(b, t_fail).unwrap_or(f64::MAX)));
        let mut kept: Vec<&Vec<String>> = results.of(k).filter(|r| is(r, "ok")).collect();
        kept.sort_by(|a, b| num(b, ic).unwrap_or(0.0).total_cmp(&num(a, ic).unwrap_or(0.0)));
        for r in lost.into_iter().chain(kept).take(5) {
            let values: Vec<&str> = keys.iter().map(|key| col(key).map_or("", |c| r[c].as_str())).collect();
            let field = |c: Option<usize>| c.map_or("", |c| r[c].as_str());
            let shown = num(r, ic).map_or_else(String::new, sig4);
            let _ = writeln!(
                out,
                "| {k} | {} | {} | {} | {} | {shown} | {} |",
                field(cell),
                values.join(" | "),
                field(status),
                field(t_fail),
                field(reason)
            );
        }
    }
    let _ = writeln!(
        out,
        "\n## Who wins where\n\nIn each cell, the controller with the lowest `{index}` among those that kept control wins; a cell where none kept control has no winner.\n"
    );
    let mut wins: BTreeMap<&str, usize> = BTreeMap::new();
    let mut by_cell: BTreeMap<u64, Vec<&Vec<String>>> = BTreeMap::new();
    for r in &results.rows {
        if let Some(c) = cell.and_then(|c| r[c].parse::<u64>().ok()) {
            by_cell.entry(c).or_default().push(r);
        }
    }
    let kc = col("controller").unwrap_or(1);
    let mut no_winner = 0;
    for rows in by_cell.values() {
        let best = rows
            .iter()
            .filter(|r| is(r, "ok"))
            .filter_map(|r| num(r, ic).map(|v| (v, r[kc].as_str())))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        match best {
            Some((_, k)) => *wins.entry(k).or_default() += 1,
            None => no_winner += 1,
        }
    }
    let _ = writeln!(out, "| controller | cells won |\n| --- | --- |");
    for k in controllers {
        let _ = writeln!(out, "| {k} | {} |", wins.get(k.as_str()).copied().unwrap_or(0));
    }
    let _ = writeln!(out, "| (none kept control) | {no_winner} |");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_are_nearest_rank_and_numbers_have_four_digits() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0];
        assert_eq!((quantile(&v, 0.1), quantile(&v, 0.5), quantile(&v, 0.9), quantile(&v, 1.0)), (1.0, 5.0, 9.0, 10.0));
        assert_eq!(
            (sig4(123.456), sig4(0.012345), sig4(2.0e7)),
            ("123.5".to_string(), "0.01235".to_string(), "2.000e7".to_string())
        );
    }
}
