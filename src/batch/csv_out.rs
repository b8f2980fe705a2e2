//! Streaming CSV of a run's samples. A regular file is written as `FILE.partial` and renamed
//! into place only when complete, so a failed run never leaves a half-written file under the
//! asked name (and the partial file is removed). Anything else that can be written (a pipe,
//! `/dev/stdout`) is written directly; a directory is refused before the run starts.

use super::format::write_exact;
use crate::sim::channels::{Channel, Output};
use crate::sim::state::STATE_NAMES;
use crate::sim::telemetry::Sample;
use std::fs::File;
use std::io::BufWriter;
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
    /// `Some((partial, target))` when writing a regular file through a temporary one.
    rename: Option<(PathBuf, PathBuf)>,
    stride: u64,
    index: u64,
    cell: String,
}

fn csv_err(e: csv::Error) -> std::io::Error {
    std::io::Error::other(e)
}

impl CsvSink {
    /// Starts `path` with a row every `every_s` seconds (0: every step) at step `h_s`.
    pub fn create(path: &Path, every_s: f64, h_s: f64) -> std::io::Result<CsvSink> {
        let (file, rename) = match std::fs::metadata(path) {
            Ok(m) if m.is_dir() => {
                return Err(std::io::Error::new(std::io::ErrorKind::IsADirectory, "is a directory"));
            }
            // A device, a pipe or a socket: write straight to it, never rename over it.
            Ok(m) if !m.is_file() => (std::fs::OpenOptions::new().write(true).open(path)?, None),
            _ => {
                let mut tmp = path.as_os_str().to_owned();
                tmp.push(".partial");
                let tmp = PathBuf::from(tmp);
                (File::create(&tmp)?, Some((tmp, path.to_path_buf())))
            }
        };
        let mut writer = csv::Writer::from_writer(BufWriter::new(file));
        let mut sink = CsvSink { writer: None, rename, stride: 1, index: 0, cell: String::new() };
        // From here on a failure drops `sink`, which removes the partial file.
        writer.write_record(header()).map_err(csv_err)?;
        // Validation keeps every_s / h_s finite; at least one row per step.
        sink.stride = ((every_s / h_s).round() as u64).max(1);
        sink.writer = Some(writer);
        Ok(sink)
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
        let Some(w) = self.writer.as_mut() else { return Ok(()) };
        let buf = &mut self.cell;
        let mut num = |w: &mut csv::Writer<BufWriter<File>>, v: Option<f64>| {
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
    pub fn finish(mut self) -> std::io::Result<()> {
        if let Some(w) = self.writer.as_mut() {
            w.flush()?;
        }
        if let Some((tmp, target)) = &self.rename {
            if let Some(w) = self.writer.as_ref() {
                w.get_ref().get_ref().sync_all()?;
            }
            std::fs::rename(tmp, target)?;
            self.rename = None; // in place: nothing for Drop to remove
        }
        Ok(())
    }
}

impl Drop for CsvSink {
    /// A sink dropped before [`CsvSink::finish`] completed removes its partial file.
    fn drop(&mut self) {
        drop(self.writer.take());
        if let Some((tmp, _)) = &self.rename {
            // Best effort: the error that brought us here is the one reported to the user.
            let _ = std::fs::remove_file(tmp);
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::CsvSink;

    #[test]
    fn rows_follow_the_spacing_and_an_abandoned_file_is_removed() {
        let path = std::env::temp_dir().join(format!("quadlab-rows-{}.csv", std::process::id()));
        let sink = CsvSink::create(&path, 0.01, 1e-4).unwrap();
        assert_eq!(sink.rows_for(600_000), 6_000);
        assert_eq!(sink.rows_for(101), 2, "rows at steps 0 and 100");
        let partial = std::path::PathBuf::from(format!("{}.partial", path.display()));
        assert!(partial.exists());
        drop(sink);
        assert!(!partial.exists() && !path.exists(), "dropped before finish: nothing left");
        let every_step = CsvSink::create(&path, 0.0, 1e-4).unwrap();
        assert_eq!(every_step.rows_for(7), 7);
    }
}
