//! Streaming CSV of a run's samples, through the one atomic writer ([`crate::files::AtomicFile`]):
//! a regular file is written under a hidden temporary name and renamed into place only when
//! complete, so a failed or interrupted run never leaves a half-written file under the asked
//! name (nor the temporary one); a device or FIFO (`/dev/stdout` on a pipe) is written in place;
//! `-` is standard output; a directory is refused before the run starts.

use super::format::write_exact;
use crate::files::AtomicFile;
use crate::sim::channels::{Channel, Output};
use crate::sim::state::STATE_NAMES;
use crate::sim::telemetry::Sample;
use std::path::Path;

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
    writer: csv::Writer<AtomicFile>,
    stride: u64,
    index: u64,
    cell: String,
}

/// The I/O error inside (so a broken pipe or a full disk keeps its kind), else the CSV error.
fn csv_err(e: csv::Error) -> std::io::Error {
    if !e.is_io_error() {
        return std::io::Error::other(e);
    }
    match e.into_kind() {
        csv::ErrorKind::Io(io) => io,
        _ => std::io::Error::other("CSV error"),
    }
}

impl CsvSink {
    /// Starts `path` (`-`: standard output) with a row every `every_s` seconds (0: every step)
    /// at step `h_s`. Dropped before [`CsvSink::finish`], it leaves nothing under `path`.
    pub fn create(path: &Path, every_s: f64, h_s: f64) -> std::io::Result<CsvSink> {
        let file = if path == Path::new("-") { AtomicFile::stdout() } else { AtomicFile::create(path)? };
        let mut writer = csv::Writer::from_writer(file);
        // A failure from here on drops the writer, which removes the temporary file.
        writer.write_record(header()).map_err(csv_err)?;
        // Validation keeps every_s / h_s finite; at least one row per step.
        let stride = ((every_s / h_s).round() as u64).max(1);
        Ok(CsvSink { writer, stride, index: 0, cell: String::new() })
    }

    /// The number of rows (besides the header) a run of `steps` control steps writes.
    pub fn rows_for(&self, steps: u64) -> u64 {
        steps.div_ceil(self.stride)
    }

    /// Writes the sample if it falls on the row spacing.
    pub fn push(&mut self, s: &Sample) -> std::io::Result<()> {
        let take = self.index.is_multiple_of(self.stride);
        self.index += 1;
        if !take {
            return Ok(());
        }
        let w = &mut self.writer;
        let buf = &mut self.cell;
        let mut num = |w: &mut csv::Writer<AtomicFile>, v: Option<f64>| {
            buf.clear();
            if let Some(v) = v {
                write_exact(buf, v);
            }
            w.write_field(buf.as_bytes())
        };
        num(w, Some(s.t_s)).map_err(csv_err)?;
        for v in s.state.to_array() {
            num(w, Some(v)).map_err(csv_err)?;
        }
        for o in Output::ALL {
            num(w, Some(s.reference.get(o).value)).map_err(csv_err)?;
        }
        for v in s.u_cmd.to_array().into_iter().chain(s.rotor_speed_radps) {
            num(w, Some(v)).map_err(csv_err)?;
        }
        for c in Channel::ALL {
            num(w, s.channels.get(c).surface).map_err(csv_err)?;
        }
        for c in Channel::ALL {
            num(w, s.channels.get(c).gain).map_err(csv_err)?;
        }
        for c in Channel::ALL {
            w.write_field(s.channels.get(c).phase.map_or("", |p| p.name())).map_err(csv_err)?;
        }
        for v in s.effectiveness {
            num(w, Some(v)).map_err(csv_err)?;
        }
        w.write_record(None::<&[u8]>).map_err(csv_err)
    }

    /// Flushes the file and, for a regular file, renames it into place.
    pub fn finish(self) -> std::io::Result<()> {
        self.writer.into_inner().map_err(|e| e.into_error())?.commit()
    }
}

#[cfg(test)]
mod tests {
    use super::CsvSink;

    #[test]
    fn rows_follow_the_spacing_and_an_abandoned_file_is_removed() {
        let dir = std::env::temp_dir().join(format!("quadlab-rows-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("rows.csv");
        let sink = CsvSink::create(&path, 0.01, 1e-4).unwrap();
        assert_eq!(sink.rows_for(600_000), 6_000);
        assert_eq!(sink.rows_for(101), 2, "rows at steps 0 and 100");
        let names = || std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect::<Vec<_>>();
        let partial = names();
        assert!(
            partial.len() == 1 && partial[0].to_string_lossy().starts_with(".rows.csv."),
            "a hidden temporary beside it: {partial:?}"
        );
        drop(sink);
        assert!(names().is_empty(), "dropped before finish: nothing left");
        let every_step = CsvSink::create(&path, 0.0, 1e-4).unwrap();
        assert_eq!(every_step.rows_for(7), 7);
        every_step.finish().unwrap();
        assert_eq!(names(), ["rows.csv"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
