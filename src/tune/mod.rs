//! Automatic tuning (issue 15): a spec ([`spec`]) frees some of a law's gains ([`params`]),
//! names training and validation cases (scenario files or a sweep's cells) and a cost
//! ([`cost`]); a kept optimiser, CMA-ES from the `cmaes` crate ([`optimise`]), searches the
//! free gains in a normalised box, each candidate checked by the law's rules before it flies;
//! [`report`] writes the tuned gains as a `[controllers]` table and `tune.md`.

pub mod cost;
pub mod optimise;
pub mod params;
pub mod plot;
pub mod report;
pub mod spec;
pub mod window;

pub use spec::{TuneSpec, load_spec, parse_spec};
