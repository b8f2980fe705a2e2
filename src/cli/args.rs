//! The command line's definitions (clap): the window's options, one struct per subcommand, the
//! flags they share; the value parsers they name are in [`super::values`].

use crate::batch::Overrides;
use crate::batch::csv_out::DEFAULT_EVERY_S;
use crate::batch::gain_sets::{GainSetArg, parse_gain_set_arg};
#[cfg(feature = "gui")]
use crate::cli::support::{camera_parser, layout_parser};
use crate::cli::support::{controller_parser, controllers_parser};
use crate::sim::control::ControllerKind;
use crate::sim::faults::FaultSite;
#[cfg(feature = "gui")]
use crate::sim::ghost::GhostSpec;
use crate::sim::scenario::Mode;
use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

pub use super::case_args::{MergeArgs, SweepArgs, SweepCommand, TuneArgs};
pub use super::values::ControllerList;
#[cfg(feature = "gui")]
use super::values::{parse_duration, parse_plot_tab};
use super::values::{parse_every, parse_size};
#[cfg(feature = "gui")]
use crate::headless::record::Layout;
#[cfg(feature = "gui")]
use crate::render::CameraPreset;

/// The whole command line: a subcommand, or the window's options.
#[derive(Parser)]
#[command(
    name = "quadlab",
    version,
    about = "Fault-tolerant quadrotor control laboratory: ABFTSMC and its baselines",
    long_about = "Fault-tolerant quadrotor control laboratory: ABFTSMC and its baselines.\n\n\
                  With no command, opens the window on SCENARIO (paper scenario 1 when left out).",
    args_conflicts_with_subcommands = true
)]
#[cfg_attr(not(feature = "gui"), command(long_about = crate::cli::no_gui::LONG_ABOUT, after_help = crate::cli::no_gui::AFTER_HELP))]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    #[command(flatten)]
    pub window: WindowArgs,
}

/// The window's options (no subcommand).
#[derive(Args)]
pub struct WindowArgs {
    /// The scenario file (TOML) to fly in the window; paper scenario 1 when left out.
    #[cfg_attr(not(feature = "gui"), arg(hide = true))]
    pub scenario: Option<PathBuf>,
    /// Draw this many frames, then exit (a test hook).
    #[arg(long)]
    #[cfg_attr(not(feature = "gui"), arg(hide = true))]
    pub frames: Option<u64>,
    /// Write the last frame to this PNG (with --frames: the frame before exiting).
    #[arg(long)]
    #[cfg_attr(not(feature = "gui"), arg(hide = true))]
    pub screenshot: Option<PathBuf>,
    /// Apply the timed commands of this TOML file (see the README).
    #[arg(long)]
    #[cfg_attr(not(feature = "gui"), arg(hide = true))]
    pub script: Option<PathBuf>,
    /// Frame-rate cap (frames per second; Xvfb has no vsync).
    #[arg(long, default_value_t = 60.0)]
    #[cfg_attr(not(feature = "gui"), arg(hide = true))]
    pub fps: f64,
    /// Window size, WIDTHxHEIGHT in logical pixels [default: the size it had when it last
    /// closed, else 1280x720].
    #[arg(long, value_parser = parse_size)]
    #[cfg_attr(not(feature = "gui"), arg(hide = true))]
    pub size: Option<(u32, u32)>,
    /// Open the robustness view on this finished sweep directory (`quadlab sweep ... --out
    /// DIR`): its map, whose cells fly in the window when clicked.
    #[arg(long, value_name = "DIR")]
    #[cfg_attr(not(feature = "gui"), arg(hide = true))]
    pub sweep: Option<PathBuf>,
    /// Scale every text and widget, and the 3D view's caption, by this factor (0.5 to 3; the
    /// window's text-size control and Ctrl+plus, Ctrl+minus and Ctrl+0 change it live; without
    /// the flag, the scale the window had when it last closed, else 1).
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    #[cfg_attr(not(feature = "gui"), arg(hide = true))]
    pub ui_scale: Option<f32>,
    /// Start in presentation mode (key `p` toggles it): the side panel folded away, the 3D
    /// view and one large plot tab.
    #[arg(long)]
    #[cfg_attr(not(feature = "gui"), arg(hide = true))]
    pub present: bool,
    /// Open paused at t = 0 (space or "resume" starts the flight): a teacher sets the scene
    /// before the vehicle moves.
    #[arg(long)]
    #[cfg_attr(not(feature = "gui"), arg(hide = true))]
    pub paused: bool,
}

/// The subcommands; each variant's doc comment is its line in `--help`.
#[derive(Subcommand)]
pub enum Command {
    /// Validate a scenario file and print what it sets up.
    Check(CheckArgs),
    /// List every controller (built-in and registered) with its parameters: name, unit,
    /// default per channel, rule and description.
    Controllers,
    /// Fly one controller on a scenario and print its indices.
    Simulate(SimulateArgs),
    /// Fly several controllers on the same scenario in parallel and print the comparison.
    Compare(CompareArgs),
    #[cfg(feature = "gui")]
    /// Fly a scenario to a time and write that frame of the 3D view as a PNG (no window needed).
    Render(RenderArgs),
    /// Re-run a session log (or a scenario) headlessly and print its indices, as `simulate` does.
    Replay(ReplayArgs),
    /// Fly every controller over a grid or a Monte-Carlo campaign of scenarios (a sweep spec);
    /// `sweep merge` joins the shards of one sweep.
    Sweep(SweepArgs),
    /// Tune a law's free gains with CMA-ES against a cost on training cases, checked on
    /// validation cases it never sees (a tune spec); writes the gains and a report.
    Tune(TuneArgs),
    #[cfg(feature = "gui")]
    /// Render a scenario or a session log as a video: .mp4 (H.264, needs ffmpeg), .gif, or a
    /// folder of numbered PNGs.
    Record(RecordArgs),
    #[cfg(feature = "gui")]
    /// Open the window on a lesson: a built-in one (chattering, barrier, fault-tolerance) or a
    /// lesson file; its steps set up the run and show a caption (→ / ← move between them).
    Lesson(LessonArgs),
    #[cfg(feature = "gui")]
    /// Fly both paper scenarios under every controller in the physical and the paper-literal
    /// profile; write tables like the paper's Tables 3 and 4, figures like its Figures 2-7,
    /// and REPRODUCTION.md.
    Reproduce(ReproduceArgs),
}

/// `lesson`'s arguments: the lesson, `--auto`, and the window's own options.
#[cfg(feature = "gui")]
#[derive(Args)]
pub struct LessonArgs {
    /// A built-in lesson (chattering, barrier, fault-tolerance) or a lesson file (TOML; see
    /// scenarios/lessons/).
    pub lesson: String,
    /// Move on to the next step after each step's `seconds` of flight (for a recording or an
    /// unattended screen).
    #[arg(long)]
    pub auto: bool,
    #[command(flatten)]
    pub window: WindowArgs,
}

/// `check`'s arguments.
#[derive(Args)]
pub struct CheckArgs {
    /// The scenario file (TOML).
    pub scenario: PathBuf,
}

/// `simulate`'s arguments.
#[derive(Args)]
pub struct SimulateArgs {
    /// The scenario file (TOML); paper scenario 1 when left out.
    pub scenario: Option<PathBuf>,
    /// The controller (default: the scenario's).
    #[arg(long, value_parser = controller_parser())]
    pub controller: Option<ControllerKind>,
    /// Stream the time series to this CSV file.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// CSV row spacing in seconds (0: every step).
    #[arg(long, default_value_t = DEFAULT_EVERY_S, requires = "csv", value_parser = parse_every, allow_negative_numbers = true)]
    pub every: f64,
    /// Print one JSON object instead of tables.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub overrides: OverrideArgs,
}

/// `compare`'s arguments.
#[derive(Args)]
pub struct CompareArgs {
    /// The scenario file (TOML); paper scenario 1 when left out.
    pub scenario: Option<PathBuf>,
    /// Comma-separated controllers, each at most once (default: all six, in the order listed).
    #[arg(long, value_parser = controllers_parser())]
    pub controllers: Option<ControllerList>,
    /// Fly each controller again on a named gain set, as a row CONTROLLER@LABEL: FILE holds a
    /// scenario's [controllers] tables (any subset of keys), layered over the scenario's gains.
    /// Repeatable; a label holds letters, digits, '-', '_' and '.'.
    #[arg(long = "gains", value_name = "LABEL=FILE", value_parser = parse_gain_set_arg)]
    pub gains: Vec<GainSetArg>,
    /// Print one JSON object instead of tables.
    #[arg(long, conflicts_with = "markdown")]
    pub json: bool,
    /// Print Markdown tables.
    #[arg(long)]
    pub markdown: bool,
    #[command(flatten)]
    pub overrides: OverrideArgs,
}

#[cfg(feature = "gui")]
/// `render`'s arguments.
#[derive(Args)]
pub struct RenderArgs {
    /// The scenario file (TOML); paper scenario 1 when left out.
    pub scenario: Option<PathBuf>,
    /// Simulation time of the frame (s).
    #[arg(long, allow_negative_numbers = true)]
    pub time: f64,
    /// The PNG file to write.
    #[arg(long)]
    pub out: PathBuf,
    /// Frame size, WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "1280x720", value_parser = parse_size)]
    pub size: (u32, u32),
    /// The camera: chase (behind the vehicle), top, side or free (a three-quarter view).
    #[arg(long, default_value = "chase", value_parser = camera_parser())]
    pub camera: CameraPreset,
    #[command(flatten)]
    pub vehicles: VehicleArgs,
    /// Turn anti-aliasing off (as the golden tests do).
    #[arg(long)]
    pub no_msaa: bool,
    /// Draw the body axes x, y, z.
    #[arg(long)]
    pub body_axes: bool,
    #[command(flatten)]
    pub overrides: OverrideArgs,
}

/// `replay`'s arguments.
#[derive(Args)]
pub struct ReplayArgs {
    /// The session log saved by the window (TOML), or a scenario file.
    pub log: PathBuf,
    /// Print JSON, exactly as `simulate --json` does.
    #[arg(long)]
    pub json: bool,
    /// Fly on to the scenario's end instead of stopping where the live session stopped.
    #[arg(long)]
    pub to_end: bool,
}

#[cfg(feature = "gui")]
/// `record`'s arguments.
#[derive(Args)]
pub struct RecordArgs {
    /// The scenario file or session log (or --lesson instead).
    #[arg(required_unless_present = "lesson", conflicts_with = "lesson")]
    pub input: Option<PathBuf>,
    /// Record a lesson instead, played as `quadlab lesson NAME --auto` plays it: a built-in
    /// one (chattering, barrier, fault-tolerance) or a lesson file.
    #[arg(long, value_name = "NAME")]
    pub lesson: Option<String>,
    /// The output: FILE.mp4, FILE.gif, or a FOLDER (PNG sequence).
    #[arg(long)]
    pub out: PathBuf,
    /// Frames per second of the video.
    #[arg(long, default_value_t = 30.0)]
    pub fps: f64,
    /// Frame size, WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "1280x720", value_parser = parse_size)]
    pub size: (u32, u32),
    /// First frame's simulation time (s).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub from: f64,
    /// Last simulation time covered (s); default: the end of the run or log.
    #[arg(long, allow_negative_numbers = true)]
    pub to: Option<f64>,
    /// Simulated seconds per second of video (2 = twice as fast).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub speed: f64,
    /// full (the window's layout with panels and plots), 3d (the scene alone) or present (the
    /// 3D view over the plots, no widgets).
    #[arg(long, default_value = "full", value_parser = layout_parser())]
    pub layout: Layout,
    /// The plot tab of the full and present layouts: surfaces, gains, tracking, inputs,
    /// spectrum or portrait.
    #[arg(long, value_parser = parse_plot_tab)]
    pub plot: Option<crate::ui::plots::PlotTab>,
    /// Scale the panels' text and widgets and the 3D view's caption (0.5 to 3).
    #[arg(long, value_name = "X", default_value_t = 1.0, allow_negative_numbers = true)]
    pub ui_scale: f32,
    /// Open the video with a title card: TEXT large and centred for 2 s (`\n` in TEXT breaks
    /// the line).
    #[arg(long, value_name = "TEXT")]
    pub title: Option<String>,
    /// The camera (see `render --help`).
    #[arg(long, default_value = "chase", value_parser = camera_parser())]
    pub camera: CameraPreset,
    #[command(flatten)]
    pub vehicles: VehicleArgs,
}

#[cfg(feature = "gui")]
/// `reproduce`'s arguments.
#[derive(Args)]
pub struct ReproduceArgs {
    /// The folder to write into (made if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Run length (s); default the paper's 60 s.
    #[arg(long, value_parser = parse_duration)]
    pub duration: Option<f64>,
    /// Figure size, WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "1200x800", value_parser = parse_size)]
    pub figure_size: (u32, u32),
}

/// The scenario overrides `simulate`, `compare` and `render` share.
#[derive(Args)]
pub struct OverrideArgs {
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

impl OverrideArgs {
    /// The overrides as the library takes them.
    pub fn overrides(&self) -> Overrides {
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

#[cfg(feature = "gui")]
/// Which vehicles `render` and `record` fly: one controller, or several (ghosts).
#[derive(clap::Args, Debug)]
pub struct VehicleArgs {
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

#[cfg(feature = "gui")]
impl VehicleArgs {
    /// The vehicle's controller and the ghosts: `--controllers` when given, else
    /// `--controller` (or `controller`) with `ghosts`.
    pub fn resolve(self, controller: ControllerKind, ghosts: Vec<GhostSpec>) -> (ControllerKind, Vec<GhostSpec>) {
        self.controllers.and_then(|c| c.split()).unwrap_or((self.controller.unwrap_or(controller), ghosts))
    }
}
