//! A sweep's output directory (issue 14, items 2 and 3): `sweep.toml` first, then the rows
//! appended to `results.csv.partial` and `timing.csv.partial` (flushed and synced in batches),
//! renamed to `results.csv` and `timing.csv` only when every cell of the shard is in. A
//! directory holding another sweep is refused; `--resume` keeps the finished cells of the same
//! sweep (the same spec hash, version and shard) and drops a torn last line and the rows of a
//! cell cut short, so the finished directory has the bytes of an uninterrupted run.

use super::resolved::{Shard, Stamp, read_stamp};
use super::rows::{TIMING_HEADER, cell_of};
use crate::files::write_atomic;
use std::fs::{File, OpenOptions};
use std::io::{self, Read, Seek, Write};
use std::path::{Path, PathBuf};

/// `DIR/sweep.toml`.
pub const SWEEP_TOML: &str = "sweep.toml";
/// `DIR/results.csv`.
pub const RESULTS: &str = "results.csv";
/// `DIR/timing.csv`.
pub const TIMING: &str = "timing.csv";
/// The suffix of a file still being written.
const PARTIAL: &str = ".partial";

/// Why a directory cannot take a sweep.
#[derive(Debug)]
pub enum DirError {
    /// Bad input: the directory holds something else (exit 2).
    Refused(String),
    /// A file could not be read or written (exit 1).
    Io {
        /// The file.
        path: PathBuf,
        /// What failed.
        error: io::Error,
    },
}

impl std::fmt::Display for DirError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DirError::Refused(m) => f.write_str(m),
            DirError::Io { path, error } => write!(f, "{}: {error}", path.display()),
        }
    }
}

/// `Io` at `path`.
pub fn io_at(path: &Path) -> impl Fn(io::Error) -> DirError + '_ {
    move |error| DirError::Io { path: path.to_path_buf(), error }
}

/// An output directory ready for rows.
#[derive(Debug)]
pub struct OutDir {
    /// The directory.
    pub dir: PathBuf,
    /// The results being appended to.
    pub results: File,
    /// The timings being appended to.
    pub timing: File,
    /// The shard's cells whose rows are already in (a prefix of the shard's cells).
    pub done_cells: u64,
    /// Whether the shard was finished already (nothing to run).
    pub finished: bool,
}

/// Opens `dir` for the sweep stamped `stamp`, whose `sweep.toml` text is `toml`: a new or
/// empty directory gets `sweep.toml` and empty partial files with their headers; one holding a
/// sweep is refused unless `resume` and the sweep is the same. `rows_per_cell` rows make a cell.
pub fn open(
    dir: &Path,
    stamp: &Stamp,
    toml: &str,
    header: &str,
    resume: bool,
    rows_per_cell: usize,
) -> Result<OutDir, DirError> {
    let name = dir.display();
    std::fs::create_dir_all(dir).map_err(io_at(dir))?;
    let stamp_path = dir.join(SWEEP_TOML);
    let results_path = dir.join(RESULTS);
    match std::fs::read_to_string(&stamp_path) {
        Ok(text) => {
            if !resume {
                return Err(DirError::Refused(format!(
                    "{name} holds a sweep already ({SWEEP_TOML}); pass --resume to finish it, or choose another --out"
                )));
            }
            let old = read_stamp(&text).map_err(|e| DirError::Refused(format!("{}: {e}", stamp_path.display())))?;
            if old != *stamp {
                return Err(DirError::Refused(format!(
                    "{name} holds another sweep: {} {} shard {} of quadlab {}, not {} {} shard {} of quadlab {}",
                    old.hash,
                    old.cells,
                    shard_text(old.shard),
                    old.version,
                    stamp.hash,
                    stamp.cells,
                    shard_text(stamp.shard),
                    stamp.version
                )));
            }
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            let mut entries = std::fs::read_dir(dir).map_err(io_at(dir))?;
            if entries.next().is_some() {
                return Err(DirError::Refused(format!(
                    "{name} is not empty and holds no sweep ({SWEEP_TOML}): choose another --out"
                )));
            }
            write_atomic(&stamp_path, toml.as_bytes()).map_err(io_at(&stamp_path))?;
        }
        Err(e) => return Err(DirError::Io { path: stamp_path, error: e }),
    }
    if results_path.exists() {
        let (results, timing) = (partial(dir, RESULTS, header, true)?, partial(dir, TIMING, TIMING_HEADER, true)?);
        return Ok(OutDir { dir: dir.to_path_buf(), results, timing, done_cells: 0, finished: true });
    }
    // Keep the cells whose rows are whole in both files (a torn line, a cell cut short, or
    // timing rows not yet written for the last cell are dropped): the run flies them again.
    let (rp, tp) = (dir.join(format!("{RESULTS}{PARTIAL}")), dir.join(format!("{TIMING}{PARTIAL}")));
    let (mut results, mut timing) =
        (partial(dir, RESULTS, header, false)?, partial(dir, TIMING, TIMING_HEADER, false)?);
    let (r, t) = (whole_lines(&mut results, &rp, header)?, whole_lines(&mut timing, &tp, TIMING_HEADER)?);
    let kept = whole_cells(&r, rows_per_cell).min(whole_cells(&t, rows_per_cell));
    truncate_to(&mut results, &rp, header, &r[..kept * rows_per_cell])?;
    truncate_to(&mut timing, &tp, TIMING_HEADER, &t[..kept * rows_per_cell])?;
    Ok(OutDir { dir: dir.to_path_buf(), results, timing, done_cells: kept as u64, finished: false })
}

/// A shard as `sweep.toml` names it.
fn shard_text(s: Option<Shard>) -> String {
    s.map_or_else(|| "merged".to_string(), |s| s.to_string())
}

/// `DIR/NAME.partial` opened for appending (created with `header` when new or empty); for a
/// finished directory (`done`) the final file is opened read-only instead.
fn partial(dir: &Path, name: &str, header: &str, done: bool) -> Result<File, DirError> {
    if done {
        let path = dir.join(name);
        return File::open(&path).map_err(io_at(&path));
    }
    let path = dir.join(format!("{name}{PARTIAL}"));
    let mut f = OpenOptions::new().create(true).read(true).append(true).open(&path).map_err(io_at(&path))?;
    if f.metadata().map_err(io_at(&path))?.len() == 0 {
        f.write_all(header.as_bytes()).map_err(io_at(&path))?;
    }
    Ok(f)
}

/// The whole lines of `f` after its header (which must be `header`), as text.
fn whole_lines(f: &mut File, path: &Path, header: &str) -> Result<Vec<String>, DirError> {
    let mut text = String::new();
    f.rewind().map_err(io_at(path))?;
    f.read_to_string(&mut text).map_err(io_at(path))?;
    let body = text.strip_prefix(header).ok_or_else(|| {
        DirError::Refused(format!("{}: its header is not this sweep's: start again in another --out", path.display()))
    })?;
    // The text after the last newline is a torn line: dropped.
    let whole = body.rfind('\n').map_or("", |i| &body[..=i]);
    Ok(whole.lines().map(|l| format!("{l}\n")).collect())
}

/// How many whole cells (`rows_per_cell` lines of one cell each) `lines` begins with.
fn whole_cells(lines: &[String], rows_per_cell: usize) -> usize {
    lines
        .chunks(rows_per_cell)
        .take_while(|group| {
            let first = group.first().and_then(|l| cell_of(l));
            group.len() == rows_per_cell && first.is_some() && group.iter().all(|l| cell_of(l) == first)
        })
        .count()
}

/// Cuts `f` to `header` followed by `lines` (a prefix of its own lines).
fn truncate_to(f: &mut File, path: &Path, header: &str, lines: &[String]) -> Result<(), DirError> {
    let len = header.len() + lines.iter().map(String::len).sum::<usize>();
    f.set_len(len as u64).map_err(io_at(path))?;
    f.sync_data().map_err(io_at(path))
}

impl OutDir {
    /// Syncs both partial files and renames them to their final names.
    pub fn finish(self) -> Result<(), DirError> {
        for (file, name) in [(&self.results, RESULTS), (&self.timing, TIMING)] {
            let from = self.dir.join(format!("{name}{PARTIAL}"));
            file.sync_all().map_err(io_at(&from))?;
            let to = self.dir.join(name);
            std::fs::rename(&from, &to).map_err(io_at(&to))?;
        }
        File::open(&self.dir).and_then(|d| d.sync_all()).map_err(io_at(&self.dir))
    }
}
