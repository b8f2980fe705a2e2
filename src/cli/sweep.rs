//! `quadlab sweep SPEC --out DIR [--shard K/N] [--jobs J] [--resume]` and `quadlab sweep merge
//! PART_DIR... --out DIR` (issue 14): the spec checked before anything runs, a progress bar
//! with ETA on a terminal, SIGINT, SIGTERM and SIGHUP leaving a resumable directory. Exit 2
//! for bad input (the spec, a flag, a directory holding something else, parts that do not
//! belong together), 1 for I/O, 128 + N after signal N.

use super::args::{MergeArgs, SweepArgs, SweepCommand};
use super::commands::signals;
use super::failure::{Failure, outln};
use crate::sweep::load_spec;
use crate::sweep::merge::merge;
use crate::sweep::outdir::DirError;
use crate::sweep::resolved::Shard;
use crate::sweep::run::{Options, SweepError, run};
use std::io::IsTerminal;

/// `quadlab sweep`.
pub fn sweep(a: SweepArgs) -> Result<(), Failure> {
    if let Some(SweepCommand::Merge(m)) = a.merge {
        return merge_parts(m);
    }
    let (Some(spec_path), Some(out)) = (a.spec, a.out) else {
        return Err(Failure::InvalidFlag(
            "sweep needs SPEC and --out DIR (or `sweep merge PART_DIR... --out DIR`)".into(),
        ));
    };
    let spec = load_spec(&spec_path)?;
    let shard = a.shard.unwrap_or(Shard::WHOLE);
    let jobs = a.jobs.map_or_else(|| std::thread::available_parallelism().map_or(1, usize::from), |j| j as usize);
    let stop = signals()?.flag();
    let bar = progress_bar();
    let opts = Options { out: out.clone(), shard, jobs, resume: a.resume };
    let result = run(&spec, &opts, stop, &|done, total| {
        bar.set_length(total);
        bar.set_position(done);
    });
    bar.finish_and_clear();
    match result {
        Ok(d) => {
            let rate = if d.wall_s > 0.0 { d.flown_cells as f64 / d.wall_s } else { 0.0 };
            let steps = if d.wall_s > 0.0 { d.steps as f64 / d.wall_s } else { 0.0 };
            outln!(
                "{}: {} cells of shard {shard} ({} flown now, {} runs) in {:.1} s: {rate:.2} cells/s, {:.3e} steps/s on {jobs} threads",
                out.display(),
                d.cells,
                d.flown_cells,
                d.runs,
                d.wall_s,
                steps
            );
            Ok(())
        }
        Err(SweepError::Refused(m)) => Err(Failure::InvalidFlag(m)),
        Err(SweepError::Io(m)) => Err(Failure::Other(anyhow::anyhow!("{m} (the directory is resumable: --resume)"))),
        Err(SweepError::Interrupted { done, total }) => Err(Failure::Interrupted(format!(
            "{}: stopped after {done} of {total} cells; `quadlab sweep {} --out {} --shard {shard} --resume` finishes it",
            out.display(),
            spec_path.display(),
            out.display()
        ))),
    }
}

/// `quadlab sweep merge`.
fn merge_parts(m: MergeArgs) -> Result<(), Failure> {
    let MergeArgs { parts, out } = m;
    match merge(&parts, &out) {
        Ok(done) => {
            outln!("{}: {} cells merged from {} parts", out.display(), done.cells, done.parts);
            Ok(())
        }
        Err(DirError::Refused(m)) => Err(Failure::InvalidFlag(m)),
        Err(e @ DirError::Io { .. }) => Err(Failure::Other(anyhow::anyhow!("{e}"))),
    }
}

/// A progress bar on a terminal (none otherwise: a log or a pipe gets only the final line).
fn progress_bar() -> indicatif::ProgressBar {
    if !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} cells  {per_sec}  {elapsed} elapsed, ETA {eta}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}
