//! The `quadlab` command line: parses arguments and calls into the library; no logic here.

use anyhow::Context;
use clap::{Args, Parser, Subcommand, ValueEnum};
use cli_support::{camera_parser, controller_parser, controllers_parser, layout_parser};
use quadlab::batch::csv_out::DEFAULT_EVERY_S;
use quadlab::batch::format::exact;
use quadlab::batch::json::{CompareJson, RunJson};
use quadlab::batch::table::{Style, comparison};
use quadlab::batch::{
    LoadError, Overrides, RunOutcome, compare, load_scenario, load_session, replay_session, simulate, simulate_to_csv,
};
use quadlab::headless::png_file::write_png;
use quadlab::headless::record::{Layout, RecordError, RecordRequest, RecordStats, record};
use quadlab::headless::{FrameRequest, RenderError, render_scenario};
use quadlab::render::{CameraPreset, GpuError};
use quadlab::sim::control::ControllerKind;
use quadlab::sim::faults::FaultSite;
use quadlab::sim::scenario::{Mode, Scenario, builtin_default};
use std::path::PathBuf;
use std::process::ExitCode;

mod cli_support;

/// Exit status for a scenario that fails validation (issue 2, item 8).
const EXIT_INVALID: u8 = 2;
/// Exit status when standard output closed early (128 + SIGPIPE, as a shell reports it).
const EXIT_BROKEN_PIPE: u8 = 141;
/// A CSV with more rows than this gets a warning with its estimated size.
const LARGE_CSV_ROWS: u64 = 10_000_000;
/// A typical CSV row (45 numbers) in bytes, for that estimate.
const APPROX_CSV_ROW_BYTES: u64 = 750;

#[derive(Parser)]
#[command(
    name = "quadlab",
    version,
    about = "Fault-tolerant quadrotor control laboratory: ABFTSMC and its baselines",
    long_about = "Fault-tolerant quadrotor control laboratory: ABFTSMC and its baselines.\n\n\
                  With no command, opens the window on SCENARIO (paper scenario 1 when left out).",
    args_conflicts_with_subcommands = true
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    window: WindowArgs,
}

/// The window's options (no subcommand).
#[derive(Args)]
struct WindowArgs {
    /// The scenario file (TOML) to fly in the window; paper scenario 1 when left out.
    scenario: Option<PathBuf>,
    /// Draw this many frames, then exit (a test hook).
    #[arg(long)]
    frames: Option<u64>,
    /// Write the last frame to this PNG (with --frames: the frame before exiting).
    #[arg(long)]
    screenshot: Option<PathBuf>,
    /// Apply the timed commands of this TOML file (see the README).
    #[arg(long)]
    script: Option<PathBuf>,
    /// Frame-rate cap (frames per second; Xvfb has no vsync).
    #[arg(long, default_value_t = 60.0)]
    fps: f64,
    /// Window size, WIDTHxHEIGHT in logical pixels [default: the size it had when it last
    /// closed, else 1280x720].
    #[arg(long, value_parser = parse_size)]
    size: Option<(u32, u32)>,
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
        /// The controller (default: the scenario's).
        #[arg(long, value_parser = controller_parser())]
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
        /// Comma-separated controllers, each at most once (default: all six, in the order listed).
        #[arg(long, value_parser = controllers_parser())]
        controllers: Option<ControllerList>,
        /// Print one JSON object instead of tables.
        #[arg(long, conflicts_with = "markdown")]
        json: bool,
        /// Print Markdown tables.
        #[arg(long)]
        markdown: bool,
        #[command(flatten)]
        overrides: OverrideArgs,
    },
    /// Fly a scenario to a time and write that frame of the 3D view as a PNG (no window needed).
    Render {
        /// The scenario file (TOML); paper scenario 1 when left out.
        scenario: Option<PathBuf>,
        /// Simulation time of the frame (s).
        #[arg(long, allow_negative_numbers = true)]
        time: f64,
        /// The PNG file to write.
        #[arg(long)]
        out: PathBuf,
        /// Frame size, WIDTHxHEIGHT in pixels.
        #[arg(long, default_value = "1280x720", value_parser = parse_size)]
        size: (u32, u32),
        /// The camera: chase (behind the vehicle), top, side or free (a three-quarter view).
        #[arg(long, default_value = "chase", value_parser = camera_parser())]
        camera: CameraPreset,
        #[command(flatten)]
        vehicles: VehicleArgs,
        /// Turn anti-aliasing off (as the golden tests do).
        #[arg(long)]
        no_msaa: bool,
        /// Draw the body axes x, y, z.
        #[arg(long)]
        body_axes: bool,
        #[command(flatten)]
        overrides: OverrideArgs,
    },
    /// Re-run a session log (or a scenario) headlessly and print its indices, as `simulate` does.
    Replay {
        /// The session log saved by the window (TOML), or a scenario file.
        log: PathBuf,
        /// Print JSON, exactly as `simulate --json` does.
        #[arg(long)]
        json: bool,
        /// Fly on to the scenario's end instead of stopping where the live session stopped.
        #[arg(long)]
        to_end: bool,
    },
    /// Render a scenario or a session log as a video: .mp4 (H.264, needs ffmpeg), .gif, or a
    /// folder of numbered PNGs.
    Record {
        /// The scenario file or session log.
        input: PathBuf,
        /// The output: FILE.mp4, FILE.gif, or a FOLDER (PNG sequence).
        #[arg(long)]
        out: PathBuf,
        /// Frames per second of the video.
        #[arg(long, default_value_t = 30.0)]
        fps: f64,
        /// Frame size, WIDTHxHEIGHT in pixels.
        #[arg(long, default_value = "1280x720", value_parser = parse_size)]
        size: (u32, u32),
        /// First frame's simulation time (s).
        #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
        from: f64,
        /// Last simulation time covered (s); default: the end of the run or log.
        #[arg(long, allow_negative_numbers = true)]
        to: Option<f64>,
        /// Simulated seconds per second of video (2 = twice as fast).
        #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
        speed: f64,
        /// full (the window's layout with panels and plots) or 3d (the scene alone).
        #[arg(long, default_value = "full", value_parser = layout_parser())]
        layout: Layout,
        /// The camera (see `render --help`).
        #[arg(long, default_value = "chase", value_parser = camera_parser())]
        camera: CameraPreset,
        #[command(flatten)]
        vehicles: VehicleArgs,
    },
    /// Fly both paper scenarios under every controller in the physical and the paper-literal
    /// profile; write tables like the paper's Tables 3 and 4, figures like its Figures 2-7,
    /// and REPRODUCTION.md.
    Reproduce {
        /// The folder to write into (made if missing).
        #[arg(long)]
        out: PathBuf,
        /// Run length (s); default the paper's 60 s.
        #[arg(long, value_parser = parse_duration)]
        duration: Option<f64>,
        /// Figure size, WIDTHxHEIGHT in pixels.
        #[arg(long, default_value = "1200x800", value_parser = parse_size)]
        figure_size: (u32, u32),
    },
}

fn parse_duration(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(format!("`{s}` is not a run length in seconds > 0")),
    }
}

fn parse_layout(s: &str) -> Result<Layout, String> {
    Layout::from_name(s).ok_or_else(|| format!("unknown layout `{s}`; choose full or 3d"))
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`{s}` is not a size WIDTHxHEIGHT in pixels, e.g. 1280x720");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h) = (w.trim().parse::<u32>().map_err(|_| bad())?, h.trim().parse::<u32>().map_err(|_| bad())?);
    if w == 0 || h == 0 {
        return Err(format!("`{s}`: width and height must be at least 1 pixel"));
    }
    Ok((w, h))
}

fn parse_camera(s: &str) -> Result<CameraPreset, String> {
    CameraPreset::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = CameraPreset::ALL.iter().map(|p| p.name()).collect();
        format!("unknown camera `{s}`; choose one of {}", names.join(", "))
    })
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

/// Which vehicles `render` and `record` fly: one controller, or several (ghosts).
#[derive(clap::Args, Debug)]
struct VehicleArgs {
    /// The controller (default: the scenario's, or the one a session log started with).
    #[arg(long, value_parser = controller_parser(), conflicts_with = "controllers")]
    controller: Option<ControllerKind>,
    /// Fly two to six controllers at once, a,b,...: the first is the vehicle followed, the
    /// others ghosts beside it in their own colours, on the same scenario, faults and
    /// disturbance (with a session log: its fault, disturbance, uncertainty, reference, mode
    /// and site edits; its controller and gain edits stay the first vehicle's). Without it a
    /// log's own ghosts fly.
    #[arg(long, value_parser = controllers_parser())]
    controllers: Option<ControllerList>,
}

impl VehicleArgs {
    /// The vehicle's controller and the ghosts: `--controllers` when given, else
    /// `--controller` (or `controller`) with `ghosts`.
    fn resolve(
        self,
        controller: ControllerKind,
        ghosts: Vec<quadlab::sim::ghost::GhostSpec>,
    ) -> (ControllerKind, Vec<quadlab::sim::ghost::GhostSpec>) {
        self.controllers.and_then(|c| c.split()).unwrap_or((self.controller.unwrap_or(controller), ghosts))
    }
}

/// `--controllers a,b,...`: the primary vehicle's controller, then the ghosts'.
#[derive(Clone, Debug, PartialEq)]
struct ControllerList(Vec<ControllerKind>);

impl ControllerList {
    /// The primary controller and the ghosts' specs (scenario gains).
    fn split(&self) -> Option<(ControllerKind, Vec<quadlab::sim::ghost::GhostSpec>)> {
        let (first, rest) = self.0.split_first()?;
        Some((*first, rest.iter().map(|k| quadlab::sim::ghost::GhostSpec::of(*k)).collect()))
    }
}

fn parse_controllers(s: &str) -> Result<ControllerList, String> {
    quadlab::sim::ghost::parse_controller_list(s).map(ControllerList)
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
    /// SIGINT, SIGTERM or SIGHUP: the work was stopped and nothing half-done was left (exit
    /// 128 + N, as a shell reports a process ended by signal N: 130, 143, 129).
    Interrupted(String),
    /// A flag outside its range, found after parsing (exit 2 like a rule broken in a file).
    InvalidFlag(String),
    /// Standard output closed early (`quadlab simulate --json | head`): stop quietly with
    /// status 141, as a shell reports a writer ended by SIGPIPE (Rust ignores the signal, so
    /// `println!` would panic instead).
    BrokenPipe,
    Other(anyhow::Error),
}

impl Failure {
    fn of_stdout(e: std::io::Error) -> Failure {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            Failure::BrokenPipe
        } else {
            Failure::Other(anyhow::anyhow!("writing to standard output: {e}"))
        }
    }
}

/// `print!` that returns a [`Failure`] instead of panicking when standard output is closed.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        write!(std::io::stdout().lock(), $($arg)*).map_err(Failure::of_stdout)?
    }};
}

/// `println!` that returns a [`Failure`] instead of panicking when standard output is closed.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*).map_err(Failure::of_stdout)?
    }};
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
    outln!("{}", serde_json::to_string_pretty(v).context("serialising the result")?);
    Ok(())
}

fn run(cli: Cli) -> Result<(), Failure> {
    let Some(command) = cli.command else {
        let w = cli.window;
        let scenario = match &w.scenario {
            Some(p) => load_scenario(p)?,
            None => builtin_default().map_err(LoadError::from)?,
        };
        let script = match &w.script {
            Some(p) => Some(quadlab::app::parse_script(p).map_err(|e| Failure::InvalidFlag(e.to_string()))?),
            None => None,
        };
        if !(w.fps.is_finite() && w.fps >= 1.0) {
            return Err(Failure::InvalidFlag(format!("--fps {}: must be at least 1 frame per second", w.fps)));
        }
        let options = quadlab::app::AppOptions {
            scenario,
            frames: w.frames,
            screenshot: w.screenshot,
            script,
            max_fps: w.fps,
            size: w.size,
            scenario_path: w.scenario.clone(),
        };
        quadlab::app::run(options).map_err(|e| match e {
            quadlab::app::AppError::Interrupted => Failure::Interrupted(e.to_string()),
            quadlab::app::AppError::Gpu(g @ GpuError::Size { .. }) => Failure::InvalidFlag(format!("--size: {g}")),
            _ => Failure::Other(anyhow::anyhow!("{e}")),
        })?;
        return Ok(());
    };
    match command {
        Command::Check { scenario } => {
            let s = load_scenario(&scenario)?;
            outln!(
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
                Some(path) => {
                    let signals = signals()?;
                    let warn = |rows| {
                        if rows > LARGE_CSV_ROWS {
                            log::warn!(
                                "{} will have {rows} rows (about {} GB); --every sets the spacing",
                                path.display(),
                                rows * APPROX_CSV_ROW_BYTES / 1_000_000_000
                            );
                        }
                    };
                    simulate_to_csv(&s, kind, path, every, warn, signals.flag()).map_err(|e| {
                        if e.broken_pipe() {
                            Failure::BrokenPipe
                        } else if e.interrupted() {
                            Failure::Interrupted(format!("{}: interrupted: nothing written", path.display()))
                        } else {
                            Failure::Other(anyhow::anyhow!("{e}"))
                        }
                    })?
                }
                None => simulate(&s, kind, None).context("running the simulation")?,
            };
            // With `--csv -` standard output holds the CSV alone: the indices go to stderr.
            print_outcome(&s, &outcome, json, csv.as_deref() == Some(std::path::Path::new("-")))?;
        }
        Command::Compare { scenario, controllers, json, markdown, overrides } => {
            let s = scenario_of(scenario.as_ref(), &overrides)?;
            let kinds = controllers.map_or_else(|| ControllerKind::ALL.to_vec(), |c| c.0);
            let outcomes = compare(&s, &kinds).map_err(|v| anyhow::anyhow!("{v}"))?;
            if json {
                print_json(&CompareJson {
                    scenario: s.name.clone(),
                    runs: outcomes.iter().map(RunJson::of).collect(),
                })?;
            } else {
                let style = if markdown { Style::Markdown } else { Style::Plain };
                out!("{}", comparison(style, &s, &outcomes));
            }
        }
        Command::Render { scenario, time, out, size, camera, vehicles, no_msaa, body_axes, overrides } => {
            check_frame_size("--size", size)?;
            let s = scenario_of(scenario.as_ref(), &overrides)?;
            let (controller, ghosts) = vehicles.resolve(s.controller, Vec::new());
            let req = FrameRequest {
                time_s: time,
                width: size.0,
                height: size.1,
                camera,
                controller,
                msaa: !no_msaa,
                body_axes,
                ghosts,
            };
            let signals = signals()?;
            let frame = render_scenario(&s, &req).map_err(|e| match e {
                RenderError::Time { .. } => Failure::InvalidFlag(e.to_string()),
                _ => Failure::Other(anyhow::anyhow!("{e}")),
            })?;
            // A signal during the rendering: stop before writing anything.
            if signals.received().is_some() {
                return Err(Failure::Interrupted(format!("{}: interrupted: nothing written", out.display())));
            }
            write_png(&out, &frame.image).map_err(|e| anyhow::anyhow!("{e}"))?;
            if let Some(l) = frame.lost {
                log::warn!(
                    "{} lost control at t = {:.4} s ({}); the frame shows t = {:.4} s",
                    req.controller,
                    l.t_fail_s,
                    l.reason,
                    frame.shown_time_s
                );
            }
            outln!(
                "{}: {}x{} frame at t = {:.4} s, {} camera, {}, drawn on {}",
                out.display(),
                size.0,
                size.1,
                frame.shown_time_s,
                camera.name(),
                req.controller,
                frame.adapter
            );
        }
        Command::Reproduce { out, duration, figure_size } => {
            check_frame_size("--figure-size", figure_size)?;
            let req = quadlab::reproduce::ReproduceRequest { out_dir: out, duration_s: duration, figure_size };
            let summary = quadlab::reproduce::reproduce(&req, signals()?.flag()).map_err(|e| match e {
                quadlab::reproduce::ReproduceError::Scenario(v) => Failure::InvalidFlag(format!("--duration: {v}")),
                quadlab::reproduce::ReproduceError::Interrupted(_) => Failure::Interrupted(e.to_string()),
                other => Failure::Other(anyhow::anyhow!("{other}")),
            })?;
            for f in &summary.files {
                outln!("{}", f.display());
            }
            outln!("{} runs and {} files in {:.1} s", summary.runs, summary.files.len(), summary.wall_s);
        }
        Command::Replay { log, json, to_end } => {
            let session = load_session(&log)?;
            let outcomes = replay_session(&session, to_end).map_err(|v| anyhow::anyhow!("{v}"))?;
            match outcomes.as_slice() {
                [one] => print_outcome(&session.scenario, one, json, false)?,
                // With ghosts: the comparison, as `compare` prints it, the vehicle first.
                all => {
                    if json {
                        print_json(&CompareJson {
                            scenario: session.scenario.name.clone(),
                            runs: all.iter().map(RunJson::of).collect(),
                        })?;
                    } else {
                        out!("{}", comparison(Style::Plain, &session.scenario, all));
                    }
                }
            }
        }
        Command::Record { input, out, fps, size, from, to, speed, layout, camera, vehicles } => {
            check_frame_size("--size", size)?;
            let mut session = load_session(&input)?;
            // --controllers replaces the log's vehicles; without it the log's ghosts fly.
            let (controller, ghosts) = vehicles.resolve(session.controller, session.ghosts.clone());
            session.controller = controller;
            let req = RecordRequest { fps, size, from_s: from, to_s: to, speed, layout, camera, ghosts };
            let stats = record_with_progress(&session, &req, &out)?;
            print_record_stats(&out, &req, &stats)?;
        }
    }
    Ok(())
}

/// Refuse a frame size (`flag`) the GPU cannot draw and read back, before any work (exit 2,
/// naming the limit and the adapter).
fn check_frame_size(flag: &str, (width, height): (u32, u32)) -> Result<(), Failure> {
    match quadlab::render::gpu::check_headless_size(width, height) {
        Err(e @ GpuError::Size { .. }) => Err(Failure::InvalidFlag(format!("{flag}: {e}"))),
        // No adapter at all: the command itself says so, with what to install.
        _ => Ok(()),
    }
}

/// The indices of one run, as `simulate` prints them (a table, or JSON).
/// `to_stderr`: standard output holds something else (`simulate --csv -`).
fn print_outcome(s: &Scenario, outcome: &RunOutcome, json: bool, to_stderr: bool) -> Result<(), Failure> {
    let text = if json {
        format!("{}\n", serde_json::to_string_pretty(&RunJson::of(outcome)).context("serialising the result")?)
    } else {
        format!(
            "{}\n{} steps in {:.3} s ({:.2} million steps/s)\n",
            comparison(Style::Plain, s, std::slice::from_ref(outcome)),
            outcome.report.steps,
            outcome.wall_s,
            outcome.report.steps as f64 / outcome.wall_s.max(1e-9) / 1e6
        )
    };
    if to_stderr {
        eprint!("{text}");
    } else {
        out!("{text}");
    }
    if let Some(l) = outcome.report.lost_control {
        eprintln!("{}: lost control at t = {:.4} s: {}", outcome.report.controller, l.t_fail_s, l.reason);
    }
    Ok(())
}

/// The SIGINT, SIGTERM and SIGHUP handlers ([`quadlab::signals`]), for a command that stops
/// cleanly when one arrives.
fn signals() -> Result<&'static quadlab::signals::Signals, Failure> {
    Ok(quadlab::signals::install().context("installing the signal handlers")?)
}

/// `record` with a progress bar on a terminal (hidden otherwise) and SIGINT, SIGTERM and SIGHUP
/// handled: an interrupted recording leaves nothing under the output name, and no ffmpeg.
fn record_with_progress(
    session: &quadlab::sim::scenario::SessionFile,
    req: &RecordRequest,
    out: &std::path::Path,
) -> Result<RecordStats, Failure> {
    let cancel = signals()?.flag();
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames  {elapsed} elapsed, ETA {eta}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let result = record(
        session,
        req,
        out,
        &mut |done, all| {
            bar.set_length(all as u64);
            bar.set_position(done as u64);
        },
        cancel,
    );
    bar.finish_and_clear();
    result.map_err(|e| match e {
        RecordError::Usage(_) => Failure::InvalidFlag(e.to_string()),
        RecordError::Interrupted => Failure::Interrupted(format!("{}: {e}", out.display())),
        _ => Failure::Other(anyhow::anyhow!("{e}")),
    })
}

fn print_record_stats(out: &std::path::Path, req: &RecordRequest, st: &RecordStats) -> Result<(), Failure> {
    let video_s = st.frames as f64 / req.fps;
    outln!(
        "{}: {} frames, {}x{} at {} frames/s ({video_s:.2} s of video), {} layout, drawn on {}",
        out.display(),
        st.frames,
        req.size.0,
        req.size.1,
        req.fps,
        req.layout.name(),
        st.adapter
    );
    let c = &st.compose;
    outln!(
        "wall {:.2} s ({:.2}x real time): simulation {:.2} s, UI {:.2} s, rendering {:.2} s, readback {:.2} s, \
         waiting for the encoder {:.2} s (encoder thread busy {:.2} s)",
        st.wall_s,
        video_s / st.wall_s.max(1e-9),
        st.simulation_s,
        c.ui_s,
        c.render_s,
        c.readback_s,
        st.queue_wait_s,
        st.encode_s
    );
    Ok(())
}

/// Mesa's Vulkan device-select layer looks for a Wayland session and prints "XDG_RUNTIME_DIR is
/// invalid" on a headless machine. It only orders the GPUs, which `render::gpu` does itself, so it
/// is switched off where there is no session.
#[allow(unsafe_code)]
fn quiet_headless_vulkan() {
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() && std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: the first thing `main` does, before any thread exists.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}

fn main() -> ExitCode {
    quiet_headless_vulkan();
    cli_support::init_logging();
    let mistyped =
        |word: &std::ffi::OsStr| cli_support::mistyped_subcommand(<Cli as clap::CommandFactory>::command(), word);
    if let Some(e) = std::env::args_os().nth(1).and_then(|w| mistyped(&w)) {
        e.exit();
    }
    let cli = Cli::parse();
    if let Some(e) = cli.window.scenario.as_ref().and_then(|p| mistyped(p.as_os_str())) {
        e.exit();
    }
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Invalid(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(EXIT_INVALID)
        }
        Err(Failure::Interrupted(e)) => {
            let name = quadlab::signals::received().map_or_else(|| "interrupted".into(), |s| s.name());
            eprintln!("{name}: {e}");
            ExitCode::from(quadlab::signals::exit_status())
        }
        Err(Failure::InvalidFlag(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(EXIT_INVALID)
        }
        Err(Failure::BrokenPipe) => ExitCode::from(EXIT_BROKEN_PIPE),
        Err(Failure::Other(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
