//! A tune flown from the window (issue 15, item 4): the start's baseline and then the CMA-ES
//! search of `tune::optimise` on a named background thread, with a stop flag for cancel and its
//! progress (each generation's costs) read each frame while the vehicle keeps flying. It leaves
//! a core to the simulation thread; the seed is fixed, and the search gives the same gains
//! whatever the number of threads, so a tune in the window matches `quadlab tune` on the same
//! case. A cancelled search ends with the best so far; closing the window stops it (the slot
//! is [`super::job::JobSlot`], as the sweep's).

use std::sync::atomic::AtomicBool;
use std::sync::{Mutex, PoisonError};

use super::job::{JobSlot, Polled};
use crate::sim::control::gains::ControllerGains;
use crate::tune::TuneSpec;
use crate::tune::cost::train_baselines;
use crate::tune::optimise::{Generation, Options, optimise};
use crate::tune::window::with_values;
use crate::ui::tune::{TuneProgress, TuneResult};

/// The window's search seed (as `quadlab tune`'s default).
pub const SEED: u64 = 1;

/// The window's background search, if one runs.
#[derive(Default)]
pub struct TuneJob {
    slot: JobSlot<Box<TuneResult>, TuneProgress>,
}

/// Where the background search stands this frame.
#[derive(Debug)]
pub enum Poll {
    /// None runs.
    Idle,
    /// It runs.
    Running(TuneProgress),
    /// It ended: its result, or why it could not run.
    Ended(Result<Box<TuneResult>, String>),
}

/// The threads a window search flies on: all cores but one (at least one).
pub fn window_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, |n| usize::from(n).saturating_sub(1).max(1))
}

/// Runs the search of `spec` from `gains` (what the baseline and the result start from).
fn search(
    spec: &TuneSpec,
    gains: &ControllerGains,
    opts: Options,
    stop: &AtomicBool,
    shared: &Mutex<TuneProgress>,
) -> Result<Box<TuneResult>, String> {
    let lock = || shared.lock().unwrap_or_else(PoisonError::into_inner);
    let (train, start_cost) = train_baselines(spec)?;
    lock().start_cost = Some(start_cost);
    let mut progress = |g: &Generation, _best: f64| lock().generations.push(*g);
    let o = optimise(spec, &train, start_cost, opts, stop, &mut progress)?;
    let start = spec.start();
    let values = spec.free.iter().zip(start.iter().zip(&o.tuned)).map(|(p, (&a, &b))| (p.key.clone(), a, b)).collect();
    Ok(Box::new(TuneResult {
        kind: spec.kind,
        gains: with_values(spec, gains, &o.tuned),
        values,
        start_cost: o.start_cost,
        tuned_cost: o.tuned_cost,
        evals: o.evals,
        generations: o.generations,
        interrupted: o.interrupted,
    }))
}

/// A slot's answer as the tune panel takes it.
fn polled(p: Polled<Box<TuneResult>, TuneProgress>) -> Poll {
    match p {
        Polled::Idle => Poll::Idle,
        Polled::Running(progress, cancelling) => Poll::Running(TuneProgress { cancelling, ..progress }),
        Polled::Ended(r) => Poll::Ended(r),
    }
}

impl TuneJob {
    /// Tune `spec` (its one case flown from `gains`) with at most `budget` candidates on `jobs`
    /// threads.
    pub fn start(&mut self, spec: TuneSpec, gains: ControllerGains, budget: usize, jobs: usize) -> Result<(), String> {
        let opts = Options { budget, jobs: jobs.max(1), seed: SEED };
        let progress = TuneProgress { budget, ..TuneProgress::default() };
        self.slot.start("quadlab-tune", "tune", progress, move |stop, p| search(&spec, &gains, opts, stop, p))
    }

    /// Ask the search to stop at the end of its generation.
    pub fn cancel(&self) {
        self.slot.cancel();
    }

    /// Where it stands; an ended search is collected (its thread joined) and said once.
    pub fn poll(&mut self) -> Poll {
        polled(self.slot.poll())
    }

    /// Waits for the search to end (tests).
    pub fn wait(&mut self) -> Poll {
        polled(self.slot.wait())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::control::ControllerKind;
    use crate::sim::scenario::builtin_default;
    use crate::tune::window::window_spec;

    /// The built-in scenario cut to 2 s, its first fault at 1 s, ε freed.
    fn small() -> (TuneSpec, ControllerGains) {
        let mut s = builtin_default().unwrap();
        s.duration_s = 2.0;
        s.faults.truncate(1);
        s.faults[0].start_s = 1.0;
        s.faults[0].end_s = None;
        let g = s.gains;
        (window_spec(&s, &g, ControllerKind::Abftsmc, &["controllers.barrier.all.epsilon".into()]).unwrap(), g)
    }

    fn run(jobs: usize, budget: usize) -> TuneResult {
        let (spec, g) = small();
        let mut job = TuneJob::default();
        job.start(spec, g, budget, jobs).unwrap();
        match job.wait() {
            Poll::Ended(r) => *r.unwrap(),
            other => panic!("not ended: {other:?}"),
        }
    }

    #[test]
    fn a_window_tune_is_the_same_on_one_thread_or_two_and_never_worse_than_its_start() {
        let (a, b) = (run(1, 12), run(2, 12));
        assert_eq!(a, b);
        assert!(a.tuned_cost <= a.start_cost);
        assert!(a.evals <= 12 && !a.generations.is_empty());
        assert_eq!(a.values.len(), 4);
        // The result's gains are the start's with the tuned values, and only those changed.
        let (spec, g) = small();
        let tuned: Vec<f64> = a.values.iter().map(|v| v.2).collect();
        assert_eq!(a.gains, with_values(&spec, &g, &tuned));
        assert_eq!(a.gains.surface, g.surface);
        assert_eq!(a.gains.barrier.z.rho, g.barrier.z.rho);
    }

    #[test]
    fn a_cancelled_tune_ends_early_with_the_best_so_far() {
        let (spec, g) = small();
        let mut job = TuneJob::default();
        job.start(spec, g, 2000, 1).unwrap();
        assert!(job.start(small().0, g, 10, 1).is_err(), "a second start while one runs is refused");
        // Wait for a first generation, then cancel.
        loop {
            match job.poll() {
                Poll::Running(p) if !p.generations.is_empty() => break,
                Poll::Running(_) => std::thread::sleep(std::time::Duration::from_millis(5)),
                other => panic!("ended before its first generation: {other:?}"),
            }
        }
        job.cancel();
        let Poll::Ended(Ok(r)) = job.wait() else { panic!("no result") };
        assert!(r.interrupted && r.evals < 2000);
        assert!(r.tuned_cost <= r.start_cost);
        assert!(matches!(job.poll(), Poll::Idle));
    }
}
