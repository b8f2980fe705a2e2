//! Streaming CSV of a run's samples, written to a temporary file and renamed into place only
//! when complete, so a failed write never leaves a half-written file under the asked name.

use crate::sim::channels::{Channel, Output};
use crate::sim::state::STATE_NAMES;
use crate::sim::telemetry::Sample;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Default spacing of CSV rows (s): every 10 ms, as spec §6 suggests for time series.
pub const DEFAULT_EVERY_S: f64 = 0.01;

/// The column names, in order.
pub fn header() -> Vec<String> {
    let mut h = vec!["t_s".to_string()];
    h.extend(STATE_NAMES.iter().map(|s| s.to_string()));
    h.extend(Output::ALL.iter().map(|o| format!("ref_{}", o.name())));
    h.extend(Channel::ALL.iter().map(|c| format!("u_{}", c.name())));
    h.extend((1..=4).map(|j| format!("omega_{j}_radps")));
    h.extend(Channel::ALL.iter().map(|c| format!("delta_{}", c.name())));
    h.extend(Channel::ALL.iter().map(|c| format!("q_hat_{}", c.name())));
    h.extend(Channel::ALL.iter().map(|c| format!("phase_{}", c.name())));
    h.extend((1..=4).map(|j| format!("l_{j}")));
    h
}

/// A CSV being written: one row every `stride` samples.
pub struct CsvSink {
    writer: Option<csv::Writer<BufWriter<File>>>,
    tmp: PathBuf,
    target: PathBuf,
    stride: u64,
    index: u64,
    row: Vec<String>,
}

fn csv_err(e: csv::Error) -> std::io::Error {
    std::io::Error::other(e)
}

impl CsvSink {
    /// Starts `path` (via `path.partial`) with a row every `every_s` seconds (0: every step) at
    /// step `h_s`.
    pub fn create(path: &Path, every_s: f64, h_s: f64) -> std::io::Result<CsvSink> {
        let mut tmp = path.as_os_str().to_owned();
        tmp.push(".partial");
        let tmp = PathBuf::from(tmp);
        let file = File::create(&tmp)?;
        let mut writer = csv::Writer::from_writer(BufWriter::new(file));
        writer.write_record(header()).map_err(csv_err)?;
        // Validation keeps every_s / h_s finite; at least one row per step.
        let stride = ((every_s / h_s).round() as u64).max(1);
        Ok(CsvSink { writer: Some(writer), tmp, target: path.to_path_buf(), stride, index: 0, row: Vec::new() })
    }

    /// Writes the sample if it falls on the row spacing.
    pub fn push(&mut self, s: &Sample) -> std::io::Result<()> {
        let take = self.index.is_multiple_of(self.stride);
        self.index += 1;
        if !take {
            return Ok(());
        }
        let Some(w) = self.writer.as_mut() else { return Ok(()) };
        let row = &mut self.row;
        row.clear();
        let num = |v: f64| format!("{v}");
        let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x}"));
        row.push(num(s.t_s));
        row.extend(s.state.to_array().into_iter().map(num));
        row.extend(Output::ALL.iter().map(|&o| num(s.reference.get(o).value)));
        row.extend(s.u_cmd.to_array().into_iter().map(num));
        row.extend(s.rotor_speed_radps.into_iter().map(num));
        row.extend(Channel::ALL.iter().map(|&c| opt(s.channels.get(c).surface)));
        row.extend(Channel::ALL.iter().map(|&c| opt(s.channels.get(c).gain)));
        row.extend(
            Channel::ALL.iter().map(|&c| s.channels.get(c).phase.map_or(String::new(), |p| p.name().to_string())),
        );
        row.extend(s.effectiveness.into_iter().map(num));
        w.write_record(row.iter()).map_err(csv_err)
    }

    /// Flushes and renames the file into place.
    pub fn finish(mut self) -> std::io::Result<()> {
        if let Some(w) = self.writer.take() {
            let mut inner = w.into_inner().map_err(|e| std::io::Error::other(e.to_string()))?;
            inner.flush()?;
            inner.get_ref().sync_all()?;
        }
        std::fs::rename(&self.tmp, &self.target)
    }
}

impl Drop for CsvSink {
    /// A sink dropped before [`CsvSink::finish`] removes its partial file.
    fn drop(&mut self) {
        if self.writer.take().is_some() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}
