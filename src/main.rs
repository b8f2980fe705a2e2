//! The `quadlab` command line: parses arguments and calls into the library; no logic here.

use anyhow::Context;
use clap::{Args, Parser, Subcommand, ValueEnum};
use quadlab::batch::csv_out::DEFAULT_EVERY_S;
use quadlab::batch::format::exact;
use quadlab::batch::json::{CompareJson, RunJson};
use quadlab::batch::table::{Style, comparison};
use quadlab::batch::{LoadError, Overrides, compare, load_scenario, simulate, simulate_to_csv};
use quadlab::sim::control::ControllerKind;
use quadlab::sim::faults::FaultSite;
use quadlab::sim::scenario::{Mode, Scenario, builtin_default};
use std::path::PathBuf;
use std::process::ExitCode;

/// Exit status for a scenario that fails validation (issue 2, item 8).
const EXIT_INVALID: u8 = 2;
/// A CSV with more rows than this gets a warning with its estimated size.
const LARGE_CSV_ROWS: u64 = 10_000_000;
/// A typical CSV row (45 numbers) in bytes, for that estimate.
const APPROX_CSV_ROW_BYTES: u64 = 750;

#[derive(Parser)]
#[command(name = "quadlab", version, about = "Fault-tolerant quadrotor control laboratory: ABFTSMC and its baselines")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Validate a scenario file and print what it sets up.
    Check {
        /// The scenario file (TOML).
        scenario: PathBuf,
    },
    /// Fly one controller on a scenario and print its indices.
    Simulate {
        /// The scenario file (TOML); paper scenario 1 when left out.
        scenario: Option<PathBuf>,
        /// The controller: abftsmc, abftsmc-sign, abtsmc, asmc, ftsmc or pid (default: the scenario's).
        #[arg(long, value_parser = parse_controller)]
        controller: Option<ControllerKind>,
        /// Stream the time series to this CSV file.
        #[arg(long)]
        csv: Option<PathBuf>,
        /// CSV row spacing in seconds (0: every step).
        #[arg(long, default_value_t = DEFAULT_EVERY_S, requires = "csv", value_parser = parse_every, allow_negative_numbers = true)]
        every: f64,
        /// Print one JSON object instead of tables.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        overrides: OverrideArgs,
    },
    /// Fly several controllers on the same scenario in parallel and print the comparison.
    Compare {
        /// The scenario file (TOML); paper scenario 1 when left out.
        scenario: Option<PathBuf>,
        /// Comma-separated controllers among asmc, ftsmc, abtsmc, abftsmc-sign, abftsmc, pid (default: all six, in this order).
        #[arg(long, value_delimiter = ',', value_parser = parse_controller)]
        controllers: Option<Vec<ControllerKind>>,
        /// Print one JSON object instead of tables.
        #[arg(long, conflicts_with = "markdown")]
        json: bool,
        /// Print Markdown tables.
        #[arg(long)]
        markdown: bool,
        #[command(flatten)]
        overrides: OverrideArgs,
    },
}

#[derive(Args)]
struct OverrideArgs {
    /// Override the step h (s).
    #[arg(long = "h", allow_negative_numbers = true)]
    h: Option<f64>,
    /// Override the duration T (s).
    #[arg(long, allow_negative_numbers = true)]
    duration: Option<f64>,
    /// Override the reference mode.
    #[arg(long, value_enum)]
    mode: Option<ModeArg>,
    /// Override the fault site.
    #[arg(long, value_enum)]
    site: Option<SiteArg>,
}

#[derive(Clone, Copy, ValueEnum)]
enum ModeArg {
    Position,
    Attitude,
}

#[derive(Clone, Copy, ValueEnum)]
enum SiteArg {
    Rotor,
    Channel,
}

fn parse_every(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(format!("`{s}` is not a finite number of seconds >= 0")),
    }
}

fn parse_controller(s: &str) -> Result<ControllerKind, String> {
    ControllerKind::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = ControllerKind::ALL.iter().map(|k| k.name()).collect();
        format!("unknown controller `{s}`; choose one of {}", names.join(", "))
    })
}

impl OverrideArgs {
    fn overrides(&self) -> Overrides {
        Overrides {
            h_s: self.h,
            duration_s: self.duration,
            mode: self.mode.map(|m| match m {
                ModeArg::Position => Mode::Position,
                ModeArg::Attitude => Mode::Attitude,
            }),
            site: self.site.map(|s| match s {
                SiteArg::Rotor => FaultSite::Rotor,
                SiteArg::Channel => FaultSite::Channel,
            }),
        }
    }
}

/// A failure and the exit status it maps to.
enum Failure {
    Invalid(LoadError),
    Other(anyhow::Error),
}

impl From<LoadError> for Failure {
    fn from(e: LoadError) -> Self {
        match e {
            // Its message already names the cause; `{:#}` would print the cause a second time.
            LoadError::Io { .. } => Failure::Other(anyhow::anyhow!("{e}")),
            _ => Failure::Invalid(e),
        }
    }
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Failure::Other(e)
    }
}

fn scenario_of(path: Option<&PathBuf>, o: &OverrideArgs) -> Result<Scenario, Failure> {
    let mut s = match path {
        Some(p) => load_scenario(p)?,
        None => builtin_default().map_err(LoadError::from)?,
    };
    o.overrides().apply(&mut s)?;
    Ok(s)
}

fn print_json<T: serde::Serialize>(v: &T) -> Result<(), Failure> {
    println!("{}", serde_json::to_string_pretty(v).context("serialising the result")?);
    Ok(())
}

fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Check { scenario } => {
            let s = load_scenario(&scenario)?;
            println!(
                "{}: ok: `{}`, {} mode, {} site, {} fault(s), T = {} s, h = {} s ({} steps), controller {}",
                scenario.display(),
                s.name,
                s.mode.name(),
                s.site.name(),
                s.faults.len(),
                exact(s.duration_s),
                exact(s.h_s),
                s.steps(),
                s.controller
            );
        }
        Command::Simulate { scenario, controller, csv, every, json, overrides } => {
            let s = scenario_of(scenario.as_ref(), &overrides)?;
            let kind = controller.unwrap_or(s.controller);
            let outcome = match &csv {
                Some(path) => simulate_to_csv(&s, kind, path, every, |rows| {
                    if rows > LARGE_CSV_ROWS {
                        eprintln!(
                            "warning: {} will have {rows} rows (about {} GB); --every sets the spacing",
                            path.display(),
                            rows * APPROX_CSV_ROW_BYTES / 1_000_000_000
                        );
                    }
                })
                .map_err(|e| anyhow::anyhow!("{e}"))?,
                None => simulate(&s, kind, None).context("running the simulation")?,
            };
            if json {
                print_json(&RunJson::of(&outcome))?;
            } else {
                print!("{}", comparison(Style::Plain, &s, std::slice::from_ref(&outcome)));
                println!(
                    "\n{} steps in {:.3} s ({:.2} million steps/s)",
                    outcome.report.steps,
                    outcome.wall_s,
                    outcome.report.steps as f64 / outcome.wall_s.max(1e-9) / 1e6
                );
            }
            if let Some(l) = outcome.report.lost_control {
                eprintln!("{}: lost control at t = {:.4} s: {}", kind, l.t_fail_s, l.reason);
            }
        }
        Command::Compare { scenario, controllers, json, markdown, overrides } => {
            let s = scenario_of(scenario.as_ref(), &overrides)?;
            let kinds = controllers.unwrap_or_else(|| ControllerKind::ALL.to_vec());
            let outcomes = compare(&s, &kinds).map_err(|v| anyhow::anyhow!("{v}"))?;
            if json {
                print_json(&CompareJson {
                    scenario: s.name.clone(),
                    runs: outcomes.iter().map(RunJson::of).collect(),
                })?;
            } else {
                let style = if markdown { Style::Markdown } else { Style::Plain };
                print!("{}", comparison(style, &s, &outcomes));
            }
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Invalid(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(EXIT_INVALID)
        }
        Err(Failure::Other(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
