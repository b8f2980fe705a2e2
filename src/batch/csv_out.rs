//! Streaming CSV of a run's samples, through the one atomic writer ([`crate::files::AtomicFile`]):
//! a regular file is written under a hidden temporary name and renamed into place only when
//! complete, so a failed or interrupted run never leaves a half-written file under the asked
//! name (nor the temporary one); a device or FIFO (`/dev/stdout` on a pipe) is written in place;
//! `-` is standard output; a directory is refused before the run starts.

use super::format::write_exact;
use crate::files::AtomicFile;
use crate::sim::channels::{Channel, Output};
use crate::sim::telemetry::Sample;
use std::path::Path;

/// Default spacing of CSV rows (s): every 10 ms, as spec §6 suggests for time series.
pub const DEFAULT_EVERY_S: f64 = 0.01;

/// The state columns with their units (spec §2's order).
const STATE_COLUMNS: [&str; 12] = [
    "x_m",
    "y_m",
    "z_m",
    "phi_rad",
    "theta_rad",
    "psi_rad",
    "vx_mps",
    "vy_mps",
    "vz_mps",
    "phi_dot_radps",
    "theta_dot_radps",
    "psi_dot_radps",
];

/// The unit suffix of output `o` (its reference column).
fn output_unit(o: Output) -> &'static str {
    match o {
        Output::X | Output::Y | Output::Z => "m",
        _ => "rad",
    }
}

/// The unit suffix of `u` on channel `c`: thrust (N) or torque (N m).
fn input_unit(c: Channel) -> &'static str {
    if c == Channel::Z { "n" } else { "nm" }
}

/// The unit suffix of the adaptive gain on `c`: that of the virtual acceleration it adds to.
fn gain_unit(c: Channel) -> &'static str {
    if c == Channel::Z { "mps2" } else { "radps2" }
}

/// The column names, in order, each with its unit (issue 16, item 8). Each row is the sample
/// at the start of its interval (`--every`), and for the inputs `u`, the rotor speeds Ω and
/// the sliding variables, the minimum and maximum over the interval's steps (`_min`, `_max`),
/// so that chattering survives decimation; `tv_u_*` is the total variation of `u` over the
/// interval (the step into its first sample included), so the column sums to the run's TV(u).
/// The sliding variable's unit depends on the law (δ: m or rad, σ and s: m/s or rad/s):
/// `delta_*` name it without one, and the sidecar JSON says so.
pub fn header() -> Vec<String> {
    let mut h = vec!["t_s".to_string()];
    h.extend(STATE_COLUMNS.iter().map(|s| s.to_string()));
    h.extend(Output::ALL.iter().map(|&o| format!("ref_{}_{}", o.name(), output_unit(o))));
    let u = |c: Channel| format!("u_{}_{}", c.name(), input_unit(c));
    let omega = |j: usize| format!("omega_{j}_radps");
    let delta = |c: Channel| format!("delta_{}", c.name());
    h.extend(Channel::ALL.map(u));
    h.extend((1..=4).map(omega));
    h.extend(Channel::ALL.map(delta));
    h.extend(Channel::ALL.iter().map(|&c| format!("q_hat_{}_{}", c.name(), gain_unit(c))));
    h.extend(Channel::ALL.iter().map(|c| format!("phase_{}", c.name())));
    h.extend((1..=4).map(|j| format!("l_{j}")));
    let names: Vec<String> =
        Channel::ALL.map(u).into_iter().chain((1..=4).map(omega)).chain(Channel::ALL.map(delta)).collect();
    for n in &names {
        h.push(format!("{n}_min"));
        h.push(format!("{n}_max"));
    }
    h.extend(Channel::ALL.iter().map(|&c| format!("tv_u_{}_{}", c.name(), input_unit(c))));
    h
}

/// The enveloped signals of a sample: `u` (4), Ω (4), the sliding variables (4, `None` where
/// the law has none).
fn enveloped(s: &Sample) -> [Option<f64>; 12] {
    let mut out = [None; 12];
    for (i, v) in s.u_cmd.to_array().into_iter().chain(s.rotor_speed_radps).enumerate() {
        out[i] = Some(v);
    }
    for (i, c) in Channel::ALL.iter().enumerate() {
        out[8 + i] = s.channels.get(*c).surface;
    }
    out
}

/// One row in the making: the sample at its interval's start and the envelope so far.
struct Row {
    sample: Sample,
    min: [Option<f64>; 12],
    max: [Option<f64>; 12],
    tv_u: [f64; 4],
}

impl Row {
    fn add(&mut self, s: &Sample) {
        for (i, v) in enveloped(s).into_iter().enumerate() {
            let Some(v) = v else { continue };
            self.min[i] = Some(self.min[i].map_or(v, |m| m.min(v)));
            self.max[i] = Some(self.max[i].map_or(v, |m| m.max(v)));
        }
    }
}

/// A CSV being written: one row every `stride` samples, each written when its interval ends.
pub struct CsvSink {
    writer: csv::Writer<AtomicFile>,
    stride: u64,
    index: u64,
    cell: String,
    row: Option<Row>,
    u_prev: Option<[f64; 4]>,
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
        Ok(CsvSink { writer, stride, index: 0, cell: String::new(), row: None, u_prev: None })
    }

    /// The number of rows (besides the header) a run of `steps` control steps writes.
    pub fn rows_for(&self, steps: u64) -> u64 {
        steps.div_ceil(self.stride)
    }

    /// Takes the sample: the start of a new row on the row spacing (the row before it is then
    /// written), else part of the envelope of the row in the making.
    pub fn push(&mut self, s: &Sample) -> std::io::Result<()> {
        let start = self.index.is_multiple_of(self.stride);
        self.index += 1;
        if start {
            if let Some(row) = self.row.take() {
                self.write_row(&row)?;
            }
            self.row = Some(Row { sample: *s, min: [None; 12], max: [None; 12], tv_u: [0.0; 4] });
        }
        let u = s.u_cmd.to_array();
        let prev = self.u_prev.replace(u);
        if let Some(row) = &mut self.row {
            row.add(s);
            if let Some(p) = prev {
                for (tv, (a, b)) in row.tv_u.iter_mut().zip(u.iter().zip(p)) {
                    *tv += (a - b).abs();
                }
            }
        }
        Ok(())
    }

    fn write_row(&mut self, row: &Row) -> std::io::Result<()> {
        let s = &row.sample;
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
        for (lo, hi) in row.min.iter().zip(&row.max) {
            num(w, *lo).map_err(csv_err)?;
            num(w, *hi).map_err(csv_err)?;
        }
        for tv in row.tv_u {
            num(w, Some(tv)).map_err(csv_err)?;
        }
        w.write_record(None::<&[u8]>).map_err(csv_err)
    }

    /// Writes the last row, flushes the file and, for a regular file, renames it into place.
    pub fn finish(mut self) -> std::io::Result<()> {
        if let Some(row) = self.row.take() {
            self.write_row(&row)?;
        }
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
