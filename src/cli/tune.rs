//! `quadlab tune SPEC.toml --out tuned.toml [--budget EVALS] [--jobs J] [--seed S]` (issue 15):
//! the spec checked before anything flies (exit 2, nothing written), a progress line per
//! generation with the best cost so far, then `tuned.toml`, `tune.md` and the cost plot beside
//! it, each written atomically. SIGINT, SIGTERM or SIGHUP stop the search at the end of its
//! generation: the best gains so far are written to `--out` and the exit status is 128 + N.

use super::args::TuneArgs;
use super::commands::signals;
use super::failure::{Failure, outln};
use crate::files::write_atomic;
use crate::tune::cost::train_baselines;
use crate::tune::load_spec;
use crate::tune::optimise::{Options, optimise};
use crate::tune::report::{cost_plot, fly_set, markdown, set_costs, tuned_toml};
use std::path::{Path, PathBuf};

/// The candidates flown when `--budget` is not given.
pub const DEFAULT_BUDGET: u64 = 120;

/// `quadlab tune`.
pub fn tune(a: TuneArgs) -> Result<(), Failure> {
    if a.budget == 0 {
        return Err(Failure::InvalidFlag("--budget must be at least 1 candidate (got 0)".into()));
    }
    let budget = usize::try_from(a.budget).unwrap_or(usize::MAX);
    let spec = load_spec(&a.spec)?;
    if spec.validate.is_empty() {
        eprintln!(
            "warning: {}: no [[validate]] cases: nothing checks that the tuned gains generalise",
            a.spec.display()
        );
    }
    let jobs = a.jobs.map_or_else(|| std::thread::available_parallelism().map_or(1, usize::from), |j| j as usize);
    let stop = signals()?.flag();
    let (train, start_cost) = train_baselines(&spec).map_err(Failure::InvalidFlag)?;
    let opts = Options { budget, jobs, seed: a.seed };
    let mut progress = |g: &crate::tune::optimise::Generation, best: f64| {
        eprintln!(
            "tune: {}/{budget} candidates, generation best {:.6}, median {:.6}; best so far {best:.6} (start {start_cost:.6})",
            g.evals, g.best, g.median
        );
    };
    let started = std::time::Instant::now();
    let o = optimise(&spec, &train, start_cost, opts, stop, &mut progress)
        .map_err(|m| Failure::Other(anyhow::anyhow!(m)))?;
    let search_s = started.elapsed().as_secs_f64();
    let rate = if search_s > 0.0 { o.evals as f64 / search_s } else { 0.0 };
    let toml = tuned_toml(&spec, &o.tuned);
    if o.interrupted {
        write(&a.out, toml.as_bytes())?;
        return Err(Failure::Interrupted(format!(
            "stopped after {} candidates; the best so far (cost {:.6}, start {start_cost:.6}) is written to {}",
            o.evals,
            o.tuned_cost,
            a.out.display()
        )));
    }
    let sets =
        [fly_set(&spec, "training", &spec.train, &o.tuned), fly_set(&spec, "validation", &spec.validate, &o.tuned)];
    let md = markdown(&spec, &o, &sets, a.seed);
    let (svg, png) =
        cost_plot(&o).map_err(|m| Failure::Other(anyhow::anyhow!("the cost plot cannot be drawn: {m}")))?;
    let dir = folder(&a.out);
    write(&a.out, toml.as_bytes())?;
    write(&dir.join("tune.md"), md.as_bytes())?;
    write(&dir.join("tune-cost.svg"), svg.as_bytes())?;
    write(&dir.join("tune-cost.png"), &png)?;
    let (_, tuned_train) = set_costs(&spec, &sets[0]);
    let (start_val, tuned_val) = set_costs(&spec, &sets[1]);
    outln!(
        "{}: {} candidates; training cost {start_cost:.6} → {tuned_train:.6}; validation cost {start_val:.6} → {tuned_val:.6} ({} cases); {rate:.2} candidates/s on {jobs} threads; report {}",
        a.out.display(),
        o.evals,
        spec.validate.len(),
        dir.join("tune.md").display()
    );
    Ok(())
}

/// The folder of `out` (`.` for a bare file name).
fn folder(out: &Path) -> PathBuf {
    match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Writes `bytes` to `path` atomically.
fn write(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    write_atomic(path, bytes).map_err(|e| Failure::Other(anyhow::anyhow!("{}: cannot write: {e}", path.display())))
}
