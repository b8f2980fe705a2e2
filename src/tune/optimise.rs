//! The search (issue 15, item 2): CMA-ES from the maintained `cmaes` crate, over the free
//! parameters mapped to the unit box (in the logarithm where the box is log-scaled,
//! [`FreeParam::to_unit`]); a point outside the box flies its nearest edge and pays the squared
//! distance to it, which steers the search back. A generation's candidates are flown in
//! parallel on a pool of `jobs` threads; each candidate's cost depends on its point alone and
//! the crate ranks the generation in its sampling order, with its parallel covariance update
//! off, so a seed gives the same tuned gains bit for bit whatever the number of threads.
//!
//! The best candidate is kept here, not taken from the crate: the crate ranks by the objective,
//! which adds the distance outside the box, while the gains written are the clamped values,
//! whose cost is what they fly. So the best (and every figure reported) is the flown cost, and
//! the tuned cost equals what the tuned gains cost when flown again.

use super::cost::{Baseline, cost};
use super::spec::{Case, TuneSpec};
use cmaes::{CMAESOptions, DVector};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

/// The initial step of the search in the unit box.
pub const INITIAL_STEP: f64 = 0.2;

/// How a search runs.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// At most this many candidates flown (each flies every training case); whole generations
    /// only, so a budget under 2 still flies one generation of 2.
    pub budget: usize,
    /// Threads flying a generation's candidates (at least 1).
    pub jobs: usize,
    /// The search's seed.
    pub seed: u64,
}

/// One generation's costs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Generation {
    /// Candidates flown so far, this generation's included.
    pub evals: usize,
    /// Its best cost.
    pub best: f64,
    /// Its median cost.
    pub median: f64,
}

/// What a search found.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The free parameters' tuned values: the best candidate, or the start where none beat it.
    pub tuned: Vec<f64>,
    /// The tuned values' cost on the training cases.
    pub tuned_cost: f64,
    /// The starting values' cost on the training cases.
    pub start_cost: f64,
    /// The cost per generation.
    pub generations: Vec<Generation>,
    /// Candidates flown.
    pub evals: usize,
    /// Whether `stop` ended the search early.
    pub interrupted: bool,
}

/// The middle value of `v` (finite or not), the mean of the two middle ones for an even count.
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    match n {
        0 => f64::NAN,
        _ if n % 2 == 1 => v[n / 2],
        _ => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

/// Searches `spec`'s free parameters from its start, whose cost on `train` (each case with its
/// baseline) is `start_cost`. `stop` is looked at between generations; `progress` is told of
/// each generation and the best cost so far.
pub fn optimise(
    spec: &TuneSpec,
    train: &[(Case, Baseline)],
    start_cost: f64,
    opts: Options,
    stop: &AtomicBool,
    progress: &mut dyn FnMut(&Generation, f64),
) -> Result<Outcome, String> {
    let start = spec.start();
    let x0: Vec<f64> = spec.free.iter().zip(&start).map(|(p, &v)| p.to_unit(v).clamp(0.0, 1.0)).collect();
    let values =
        |x: &DVector<f64>| -> Vec<f64> { spec.free.iter().zip(x.iter()).map(|(p, &u)| p.from_unit(u)).collect() };
    // Every candidate flown this generation: (flown cost, the values flown).
    let seen: Mutex<Vec<(f64, Vec<f64>)>> = Mutex::new(Vec::new());
    let objective = |x: &DVector<f64>| -> f64 {
        let outside: f64 = x.iter().map(|&u| (u - u.clamp(0.0, 1.0)).powi(2)).sum();
        let v = values(x);
        let c = cost(spec.kind, &spec.free, &v, &spec.weights, train);
        seen.lock().unwrap_or_else(|e| e.into_inner()).push((c, v));
        c + outside
    };
    // The crate's default population, fewer where the budget is smaller (at least 2).
    let dim = spec.free.len() as f64;
    let population = (4 + (3.0 * dim.ln()).floor() as usize).min(opts.budget).max(2);
    let mut search = CMAESOptions::new(x0, INITIAL_STEP)
        .population_size(population)
        .max_function_evals(opts.budget)
        .parallel_update(false)
        .seed(opts.seed)
        .build(objective)
        .map_err(|e| format!("the optimiser refused its options: {e:?}"))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.jobs.max(1))
        .build()
        .map_err(|e| format!("cannot start {} threads: {e}", opts.jobs))?;
    let mut generations = Vec::new();
    // The best candidate flown so far (the start is not a candidate: it wins only if none beats it).
    let mut best: Option<(f64, Vec<f64>)> = None;
    let mut interrupted = false;
    loop {
        if stop.load(Ordering::Relaxed) {
            interrupted = true;
            break;
        }
        let done = pool.install(|| search.next_parallel());
        let flown = std::mem::take(&mut *seen.lock().unwrap_or_else(|e| e.into_inner()));
        if !flown.is_empty() {
            let costs: Vec<f64> = flown.iter().map(|(c, _)| *c).collect();
            let g = Generation {
                evals: search.function_evals(),
                best: costs.iter().copied().fold(f64::INFINITY, f64::min),
                median: median(costs),
            };
            for candidate in flown {
                if best.as_ref().is_none_or(|b| better(&candidate, b)) {
                    best = Some(candidate);
                }
            }
            progress(&g, best.as_ref().map_or(start_cost, |b| b.0.min(start_cost)));
            generations.push(g);
        }
        if done.is_some() || search.function_evals() + population > opts.budget {
            break;
        }
    }
    let evals = search.function_evals();
    let (tuned_cost, tuned) = match best {
        Some((c, v)) if c < start_cost => (c, v),
        _ => (start_cost, start),
    };
    Ok(Outcome { tuned, tuned_cost, start_cost, generations, evals, interrupted })
}

/// Whether candidate `a` beats the best so far `b`: a lower flown cost, and on a tie the
/// lower values in order, so the winner does not depend on which thread finished first.
fn better(a: &(f64, Vec<f64>), b: &(f64, Vec<f64>)) -> bool {
    match a.0.total_cmp(&b.0) {
        std::cmp::Ordering::Less => true,
        std::cmp::Ordering::Greater => false,
        std::cmp::Ordering::Equal => {
            a.1.iter().zip(&b.1).map(|(x, y)| x.total_cmp(y)).find(|o| o.is_ne()) == Some(std::cmp::Ordering::Less)
        }
    }
}
