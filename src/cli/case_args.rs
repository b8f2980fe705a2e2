//! The arguments of the commands that fly many cases from a spec: `sweep` (and `sweep merge`)
//! and `tune`. Apart from [`super::args`] because they share nothing with the single-flight
//! commands' flags (overrides, vehicles, pictures).

use crate::sweep::resolved::Shard;
use clap::{Args, Subcommand};
use std::path::PathBuf;

/// `sweep`'s arguments: a spec to fly, or `merge` and the parts to join.
#[derive(Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct SweepArgs {
    #[command(subcommand)]
    pub merge: Option<SweepCommand>,
    /// The sweep spec (TOML; README, "Sweeps").
    #[arg(required = true)]
    pub spec: Option<PathBuf>,
    /// The output directory (created; one holding another sweep is refused).
    #[arg(long, required = true)]
    pub out: Option<PathBuf>,
    /// Fly only shard K of N (cells i with i mod N = K, 0 <= K < N), for a cluster's job array.
    #[arg(long, value_parser = parse_shard)]
    pub shard: Option<Shard>,
    /// Worker threads [default: the machine's cores].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub jobs: Option<u32>,
    /// Finish the sweep this directory holds (its finished cells are kept).
    #[arg(long)]
    pub resume: bool,
}

/// `sweep`'s subcommand.
#[derive(Subcommand)]
pub enum SweepCommand {
    /// Join the finished shards of one sweep into the directory an unsharded run would write.
    Merge(MergeArgs),
}

/// `sweep merge`'s arguments.
#[derive(Args)]
pub struct MergeArgs {
    /// The shards' output directories (every K of N once).
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
    /// The merged directory.
    #[arg(long)]
    pub out: PathBuf,
}

/// `--shard K/N`.
fn parse_shard(s: &str) -> Result<Shard, String> {
    Shard::parse(s)
}

/// `tune`'s arguments.
#[derive(Args)]
pub struct TuneArgs {
    /// The tune spec (TOML; README, "Tuning").
    pub spec: PathBuf,
    /// The tuned gains (a `[controllers]` table); `tune.md` and `tune-cost.png`/`.svg` go beside it.
    #[arg(long)]
    pub out: PathBuf,
    /// At most this many candidates flown (each flies every training case).
    #[arg(long, default_value_t = crate::cli::tune::DEFAULT_BUDGET)]
    pub budget: u64,
    /// Threads flying a generation's candidates [default: the machine's cores]; the result does
    /// not depend on it.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub jobs: Option<u32>,
    /// The search's seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}
