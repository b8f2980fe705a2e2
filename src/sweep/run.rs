//! Flying a sweep (issue 14, items 3 and 6): the shard's cells from where a resume left off,
//! every controller of each, on `jobs` worker threads that take cells in order; one writer
//! appends each cell's rows as soon as every earlier cell is written (memory holds at most a
//! window of cells, flat in the sweep's size), flushing and syncing in batches. A signal stops
//! the workers at their next cell; the rows written stay, resumable.

use super::cells::{Cell, cell, scenario_for};
use super::outdir::{self, DirError, OutDir};
use super::resolved::{Shard, Stamp, sweep_toml};
use super::rows::{Outcome, Row, header, record, timing_record};
use super::spec::SweepSpec;
use crate::sim::simulator::Sim;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::{Duration, Instant};

/// How a sweep runs.
#[derive(Clone, Debug)]
pub struct Options {
    /// The output directory.
    pub out: PathBuf,
    /// The part of the sweep to fly.
    pub shard: Shard,
    /// Worker threads (at least 1).
    pub jobs: usize,
    /// Finish a sweep this directory already holds.
    pub resume: bool,
}

/// Why a sweep stopped before its end.
#[derive(Debug)]
pub enum SweepError {
    /// Bad input or a directory holding something else (exit 2).
    Refused(String),
    /// A file could not be written (exit 1); the directory is resumable.
    Io(String),
    /// A signal arrived; the directory is resumable.
    Interrupted {
        /// The shard's cells whose rows are written.
        done: u64,
        /// The shard's cells.
        total: u64,
    },
}

impl From<DirError> for SweepError {
    fn from(e: DirError) -> SweepError {
        match e {
            DirError::Refused(m) => SweepError::Refused(m),
            io @ DirError::Io { .. } => SweepError::Io(io.to_string()),
        }
    }
}

/// What a finished (or already finished) shard did.
#[derive(Clone, Debug, PartialEq)]
pub struct Done {
    /// The shard's cells.
    pub cells: u64,
    /// Cells flown by this call (the rest were in the directory already).
    pub flown_cells: u64,
    /// Runs flown by this call.
    pub runs: u64,
    /// RK4 steps of those runs.
    pub steps: u64,
    /// Wall-clock seconds of this call.
    pub wall_s: f64,
}

/// A cell's outcome for every controller, with each run's wall time and steps.
struct CellRows {
    rows: Vec<Row>,
    timing: Vec<(f64, u64)>,
}

/// Every controller of `c`: flown where the cell (and the controller's gain set) is valid.
fn fly_cell(spec: &SweepSpec, c: &Cell) -> CellRows {
    let mut rows = Vec::with_capacity(spec.controllers.len());
    let mut timing = Vec::with_capacity(spec.controllers.len());
    for k in &spec.controllers {
        let start = Instant::now();
        let scenario = c.scenario.clone().and_then(|s| scenario_for(&s, k));
        let outcome = match scenario.and_then(|s| Sim::new(&s, k.kind).map_err(|v| v.to_string())) {
            Ok(mut sim) => Outcome::Flown(Box::new(sim.run(|_| {}))),
            Err(rule) => Outcome::Invalid(rule),
        };
        let steps = match &outcome {
            Outcome::Flown(r) => r.steps,
            Outcome::Invalid(_) => 0,
        };
        timing.push((start.elapsed().as_secs_f64(), steps));
        let values = c.values.iter().zip(&c.applied).map(|(v, &a)| a.then(|| v.clone())).collect();
        rows.push(Row { cell: c.index, controller: k.name.clone(), values, outcome });
    }
    CellRows { rows, timing }
}

/// The header line of `spec`'s `results.csv`.
pub fn header_line(spec: &SweepSpec) -> String {
    record(&header(&spec.keys()))
}

/// Flies `spec`'s shard into `opts.out` (see the module documentation). `progress(done,
/// total)` is called after each written cell; `stop` is looked at before each cell.
pub fn run(
    spec: &SweepSpec,
    opts: &Options,
    stop: &AtomicBool,
    progress: &(dyn Fn(u64, u64) + Sync),
) -> Result<Done, SweepError> {
    let started = Instant::now();
    let head = header_line(spec);
    let columns = header(&spec.keys()).len();
    let rows_per_cell = spec.controllers.len();
    let mut out = outdir::open(
        &opts.out,
        &Stamp::of(spec, Some(opts.shard)),
        &sweep_toml(spec, Some(opts.shard)),
        &head,
        opts.resume,
        rows_per_cell,
    )?;
    let cells: Vec<u64> = opts.shard.cells(spec.cell_count()).collect();
    let total = cells.len() as u64;
    if out.finished {
        if opts.shard == Shard::WHOLE {
            super::report::write_reports(&opts.out)?;
        }
        return Ok(Done { cells: total, flown_cells: 0, runs: 0, steps: 0, wall_s: started.elapsed().as_secs_f64() });
    }
    let todo = &cells[usize::try_from(out.done_cells).unwrap_or(usize::MAX).min(cells.len())..];
    let done_before = out.done_cells;
    let mut synced = Instant::now();
    let flown = fly_in_order(spec, todo, opts.jobs.max(1), stop, |i, c| {
        write_cell(&mut out, &c, columns)?;
        if synced.elapsed() >= SYNC_EVERY {
            sync(&out)?;
            synced = Instant::now();
        }
        progress(done_before + i + 1, total);
        Ok(())
    });
    // Whatever happened, what was written is synced: the directory stays resumable.
    let synced = sync(&out);
    let (flown, steps) = flown?;
    synced?;
    let written = done_before + flown;
    if written < total {
        if stop.load(Ordering::Relaxed) {
            return Err(SweepError::Interrupted { done: written, total });
        }
        return Err(SweepError::Io(format!(
            "the workers stopped after {written} of {total} cells (a thread could not start or panicked); --resume finishes it"
        )));
    }
    out.finish()?;
    if opts.shard == Shard::WHOLE {
        super::report::write_reports(&opts.out)?;
    }
    Ok(Done {
        cells: total,
        flown_cells: flown,
        runs: flown * rows_per_cell as u64,
        steps,
        wall_s: started.elapsed().as_secs_f64(),
    })
}

/// Appends a cell's rows and timings.
fn write_cell(out: &mut OutDir, c: &CellRows, columns: usize) -> Result<(), SweepError> {
    let dir = out.dir.clone();
    let io = |name: &str, e: std::io::Error| SweepError::Io(format!("{}: {e}", dir.join(name).display()));
    let mut text = String::new();
    for r in &c.rows {
        text.push_str(&record(&r.fields(columns)));
    }
    out.results.write_all(text.as_bytes()).map_err(|e| io("results.csv.partial", e))?;
    let mut t = String::new();
    for (r, (wall_s, steps)) in c.rows.iter().zip(&c.timing) {
        t.push_str(&timing_record(r.cell, &r.controller, *wall_s, *steps));
    }
    out.timing.write_all(t.as_bytes()).map_err(|e| io("timing.csv.partial", e))
}

/// `DIR/name`.
fn out_path(out: &OutDir, name: &str) -> PathBuf {
    out.dir.join(name)
}

/// Syncs both partial files' data to the disk.
fn sync(out: &OutDir) -> Result<(), SweepError> {
    for (f, name) in [(&out.results, "results.csv.partial"), (&out.timing, "timing.csv.partial")] {
        f.sync_data().map_err(|e| SweepError::Io(format!("{}: {e}", out_path(out, name).display())))?;
    }
    Ok(())
}

/// How many cells may be flown ahead of the first one not yet written, per worker.
const WINDOW_PER_JOB: u64 = 8;
/// How often the partial files are synced to the disk.
const SYNC_EVERY: Duration = Duration::from_secs(1);
/// How long a waiting thread sleeps before it looks at the stop flag again.
const POLL: Duration = Duration::from_millis(50);

/// What the workers and the writer share.
struct Shared {
    /// Finished cells not yet written, by their place in the list.
    finished: BTreeMap<u64, CellRows>,
    /// The place of the next cell to write.
    next_write: u64,
    /// Workers still running (a panicking one counts itself out too).
    alive: usize,
}

/// Counts a worker out of [`Shared::alive`] when it ends, however it ends.
struct Alive<'a>(&'a Mutex<Shared>, &'a Condvar);

impl Drop for Alive<'_> {
    fn drop(&mut self) {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).alive -= 1;
        self.1.notify_all();
    }
}

/// Flies `cells` on `jobs` threads and hands each cell's rows to `write`, in order. Stops
/// taking cells once `stop` is set or `write` fails; returns the cells written and their steps.
fn fly_in_order(
    spec: &SweepSpec,
    cells: &[u64],
    jobs: usize,
    stop: &AtomicBool,
    mut write: impl FnMut(u64, CellRows) -> Result<(), SweepError>,
) -> Result<(u64, u64), SweepError> {
    let next = AtomicU64::new(0);
    let shared = Mutex::new(Shared { finished: BTreeMap::new(), next_write: 0, alive: jobs });
    let ready = Condvar::new();
    let quit = AtomicBool::new(false);
    let halt = || stop.load(Ordering::Relaxed) || quit.load(Ordering::Relaxed);
    let lock = || shared.lock().unwrap_or_else(|e| e.into_inner());
    let window = jobs as u64 * WINDOW_PER_JOB;
    std::thread::scope(|scope| {
        for w in 0..jobs {
            let (next, shared, ready, halt, lock) = (&next, &shared, &ready, &halt, &lock);
            let worker = move || {
                let _alive = Alive(shared, ready);
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&index) = cells.get(usize::try_from(i).unwrap_or(usize::MAX)) else { break };
                    let mut s = lock();
                    // Wait while this cell is a window ahead of the writer: memory stays flat.
                    while i >= s.next_write + window && !halt() {
                        s = ready.wait_timeout(s, POLL).unwrap_or_else(|e| e.into_inner()).0;
                    }
                    drop(s);
                    if halt() {
                        break;
                    }
                    let rows = fly_cell(spec, &cell(spec, index));
                    lock().finished.insert(i, rows);
                    ready.notify_all();
                }
            };
            if std::thread::Builder::new().name(format!("sweep-{w}")).spawn_scoped(scope, worker).is_err() {
                lock().alive -= 1;
            }
        }
        let result = write_in_order(cells.len() as u64, &shared, &ready, &mut write);
        // Whatever ended the writer, the workers stop at their next cell.
        quit.store(true, Ordering::Relaxed);
        ready.notify_all();
        result
    })
}

/// The writer's side of [`fly_in_order`]: writes finished cells in order until all `n` are
/// written, or every worker has ended (stopped by a signal) with the next cell not flown.
fn write_in_order(
    n: u64,
    shared: &Mutex<Shared>,
    ready: &Condvar,
    write: &mut dyn FnMut(u64, CellRows) -> Result<(), SweepError>,
) -> Result<(u64, u64), SweepError> {
    let (mut written, mut steps) = (0u64, 0u64);
    let mut s = shared.lock().unwrap_or_else(|e| e.into_inner());
    while written < n {
        if let Some(rows) = s.finished.remove(&written) {
            s.next_write = written + 1;
            drop(s);
            ready.notify_all();
            steps += rows.timing.iter().map(|t| t.1).sum::<u64>();
            write(written, rows)?;
            written += 1;
            s = shared.lock().unwrap_or_else(|e| e.into_inner());
        } else if s.alive == 0 {
            break;
        } else {
            s = ready.wait_timeout(s, POLL).unwrap_or_else(|e| e.into_inner()).0;
        }
    }
    Ok((written, steps))
}
