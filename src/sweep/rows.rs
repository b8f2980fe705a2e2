//! `results.csv` and `timing.csv` (issue 14, item 2): one row per cell and controller, the
//! numbers in Rust's shortest round-trip form, so that the same sweep writes the same bytes
//! however it was sharded, resumed or merged. Wall-clock times are in `timing.csv` alone.

use super::cells::value_text;
use crate::sim::channels::{Channel, Output};
use crate::sim::simulator::RunReport;
use toml::Value;

/// What became of one controller in one cell.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// Flown: its report (lost control or not).
    Flown(Box<RunReport>),
    /// Not flown: the cell's scenario (or the controller's gain set on it) breaks a rule.
    Invalid(String),
}

/// One row of `results.csv`.
#[derive(Clone, Debug)]
pub struct Row {
    /// The cell's index.
    pub cell: u64,
    /// The controller's name in the spec (`abftsmc`, `abftsmc@tuned`).
    pub controller: String,
    /// The cell's values, in the order of the spec's keys (`None`: not in the scenario flown,
    /// written as an empty field).
    pub values: Vec<Option<Value>>,
    /// The outcome.
    pub outcome: Outcome,
}

/// The header of `results.csv` for a sweep over `keys`.
pub fn header(keys: &[&str]) -> Vec<String> {
    let mut h: Vec<String> = vec!["cell".into(), "controller".into()];
    h.extend(keys.iter().map(|k| k.to_string()));
    h.extend(["status", "t_fail_s", "reason"].map(String::from));
    for prefix in ["", "post_"] {
        for index in ["iae", "ise", "itae"] {
            h.extend(Output::ALL.iter().map(|o| format!("{prefix}{index}_{}", o.name())));
        }
    }
    h.extend(Channel::ALL.iter().map(|c| format!("tv_u_{}_per_s", c.name())));
    h.extend(Channel::ALL.iter().map(|c| format!("hf_rms_u_{}", c.name())));
    h.extend(Channel::ALL.iter().map(|c| format!("t_bar_{}_s", c.name())));
    h.extend(Channel::ALL.iter().map(|c| format!("breaches_{}", c.name())));
    h.push("max_rotor_speed_radps".into());
    h
}

/// The numeric columns of every sweep's `results.csv` (what a spec's `index` may name).
pub fn numeric_columns() -> Vec<String> {
    header(&[]).into_iter().skip(5).collect()
}

/// The fields of a flown row after the cell's values: status, t_fail, reason and the indices.
fn report_fields(r: &RunReport) -> Vec<String> {
    let n = |v: f64| format!("{v:?}");
    let (status, t_fail, reason) = match &r.lost_control {
        None => ("ok", String::new(), String::new()),
        Some(l) => ("lost", n(l.t_fail_s), l.reason.to_string()),
    };
    let mut f = vec![status.to_string(), t_fail, reason];
    for ix in [&r.indices, &r.post_fault_indices] {
        f.extend(Output::ALL.iter().map(|&o| n(ix.get(o).iae)));
        f.extend(Output::ALL.iter().map(|&o| n(ix.get(o).ise)));
        f.extend(Output::ALL.iter().map(|&o| n(ix.get(o).itae)));
    }
    f.extend(Channel::ALL.iter().map(|&c| n(*r.chattering.tv_u_per_s.get(c))));
    f.extend(Channel::ALL.iter().map(|&c| n(*r.chattering.hf_rms_u.get(c))));
    f.extend(Channel::ALL.iter().map(|&c| r.t_bar_s.get(c).map_or_else(String::new, n)));
    f.extend(Channel::ALL.iter().map(|&c| r.breaches.get(c).to_string()));
    f.push(n(r.max_rotor_speed_radps));
    f
}

impl Row {
    /// The row's fields, in [`header`]'s order.
    pub fn fields(&self, columns: usize) -> Vec<String> {
        let mut f = vec![self.cell.to_string(), self.controller.clone()];
        f.extend(self.values.iter().map(|v| v.as_ref().map_or_else(String::new, value_text)));
        match &self.outcome {
            Outcome::Flown(r) => f.extend(report_fields(r)),
            Outcome::Invalid(rule) => f.extend(["invalid".to_string(), String::new(), rule.clone()]),
        }
        f.resize(columns, String::new());
        f
    }
}

/// `fields` as one CSV record (quoted where needed), newline included.
pub fn record(fields: &[String]) -> String {
    let mut w = csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(Vec::new());
    // Writing to a Vec cannot fail; a field the csv crate refused would leave the record empty,
    // which the reader then refuses.
    let _ = w.write_record(fields);
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

/// The header of `timing.csv`.
pub const TIMING_HEADER: &str = "cell,controller,wall_s,steps\n";

/// One row of `timing.csv`.
pub fn timing_record(cell: u64, controller: &str, wall_s: f64, steps: u64) -> String {
    record(&[cell.to_string(), controller.to_string(), format!("{wall_s:.6}"), steps.to_string()])
}

/// The cell index of a `results.csv` or `timing.csv` line (its first field), if it has one.
pub fn cell_of(line: &str) -> Option<u64> {
    line.split(',').next()?.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_names_every_column_of_the_issue() {
        let h = header(&["faults[0].effectiveness"]);
        for c in [
            "cell",
            "controller",
            "faults[0].effectiveness",
            "status",
            "t_fail_s",
            "reason",
            "iae_x",
            "post_itae_psi",
            "tv_u_z_per_s",
            "hf_rms_u_psi",
            "t_bar_phi_s",
            "breaches_theta",
            "max_rotor_speed_radps",
        ] {
            assert!(h.iter().any(|x| x == c), "{c}");
        }
        assert_eq!(h.len(), 3 + 3 + 36 + 16 + 1);
        let row = Row {
            cell: 3,
            controller: "pid".into(),
            values: vec![Some(Value::Float(0.5))],
            outcome: Outcome::Invalid("faults[0].effectiveness: must, \"x\"".into()),
        };
        let line = record(&row.fields(h.len()));
        assert!(line.starts_with("3,pid,0.5,invalid,,\"faults[0].effectiveness: must, \"\"x\"\"\""), "{line}");
        assert_eq!(cell_of(&line), Some(3));
    }
}
