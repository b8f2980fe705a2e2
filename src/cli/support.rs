//! The command line's conventions (issue 11), kept out of the definitions (`cli/args.rs`):
//! value parsers whose names `--help` lists, clap's tip for a mistyped subcommand, and the logger.

#[cfg(feature = "gui")]
use crate::headless::record::Layout;
#[cfg(feature = "gui")]
use crate::render::CameraPreset;
use crate::sim::control::ControllerKind;

use crate::cli::values::{ControllerList, parse_controller, parse_controllers};
#[cfg(feature = "gui")]
use crate::cli::values::{parse_camera, parse_layout};

/// A value parser for a flag that takes one of a fixed list of names (a controller, a camera, a
/// layout; or a comma list of controllers): `parse` reads the value and words its errors, the
/// names are what `--help` lists as the possible values (issue 11).
#[derive(Clone)]
pub struct Listed<T> {
    names: Vec<&'static str>,
    parse: fn(&str) -> Result<T, String>,
}

impl<T: Clone + Send + Sync + 'static> clap::builder::TypedValueParser for Listed<T> {
    type Value = T;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<T, clap::Error> {
        self.parse.parse_ref(cmd, arg, value)
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = clap::builder::PossibleValue> + '_>> {
        Some(Box::new(self.names.iter().map(|n| clap::builder::PossibleValue::new(*n))))
    }
}

/// The controllers' names, for `--controller` and `--controllers`.
fn controller_names() -> Vec<&'static str> {
    ControllerKind::names()
}

pub fn controller_parser() -> Listed<ControllerKind> {
    Listed { names: controller_names(), parse: parse_controller }
}

pub fn controllers_parser() -> Listed<ControllerList> {
    Listed { names: controller_names(), parse: parse_controllers }
}

#[cfg(feature = "gui")]
pub fn camera_parser() -> Listed<CameraPreset> {
    Listed { names: CameraPreset::ALL.iter().map(|p| p.name()).collect(), parse: parse_camera }
}

#[cfg(feature = "gui")]
pub fn layout_parser() -> Listed<Layout> {
    Listed { names: Layout::ALL.map(Layout::name).to_vec(), parse: parse_layout }
}

/// A word where a subcommand or the window's SCENARIO goes that is no file but close to a
/// subcommand's name (`quadlab comapre`): clap's own "unrecognized subcommand" error with its
/// tip, as clap gives for a mistyped subcommand elsewhere (the same similarity, Jaro > 0.7).
/// `cmd` is the whole command line's definition.
pub fn mistyped_subcommand(mut cmd: clap::Command, word: &std::ffi::OsStr) -> Option<clap::Error> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    let word = word.to_str()?;
    // A path (`scenarios/x.toml`, `record.toml`) is a missing file, never a typo.
    if word.starts_with('-') || word.contains(['.', '/', '\\']) || std::path::Path::new(word).exists() {
        return None;
    }
    let names: Vec<String> = cmd.get_subcommands().map(|c| c.get_name().to_string()).collect();
    if names.iter().any(|n| n == word) {
        return None;
    }
    let (_, best) = names
        .into_iter()
        .map(|n| (strsim::jaro(word, &n), n))
        .filter(|(score, _)| *score > 0.7)
        .max_by(|a, b| a.0.total_cmp(&b.0))?;
    let usage = cmd.render_usage();
    let mut e = clap::Error::new(ErrorKind::InvalidSubcommand).with_cmd(&cmd);
    e.insert(ContextKind::InvalidSubcommand, ContextValue::String(word.to_string()));
    e.insert(ContextKind::SuggestedSubcommand, ContextValue::Strings(vec![best]));
    e.insert(ContextKind::Usage, ContextValue::StyledStr(usage));
    Some(e)
}

/// Diagnostics go through `log` (issue 11): quadlab's own warnings and errors print as
/// `warning: ...` and `error: ...`; the dependencies' records (wgpu, naga, egui, winit) as
/// `[LEVEL target] ...`. The default is [`DEFAULT_LOG_FILTER`]; `RUST_LOG` (env_logger's syntax, e.g. `RUST_LOG=debug` or `RUST_LOG=wgpu_core=info`)
/// replaces it.
pub fn init_logging() {
    let env = env_logger::Env::default().default_filter_or(DEFAULT_LOG_FILTER);
    env_logger::Builder::from_env(env)
        .format(|buf, record| {
            use std::io::Write as _;
            let ours = record.target() == "quadlab" || record.target().starts_with("quadlab::");
            match record.level() {
                log::Level::Error if ours => writeln!(buf, "error: {}", record.args()),
                log::Level::Warn if ours => writeln!(buf, "warning: {}", record.args()),
                level => writeln!(buf, "[{level} {}] {}", record.target(), record.args()),
            }
        })
        .init();
}

/// The log filter without `RUST_LOG`: quadlab's warnings, the dependencies' errors, except
/// wgpu-hal's: probing the backends it then does not use, it logs errors on every machine
/// without a GPU (EGL's "DRI2: failed to load driver" on each window and GL run). A GPU error
/// that matters reaches quadlab through wgpu's error callbacks and is reported as an error.
const DEFAULT_LOG_FILTER: &str = "error,wgpu_hal=off,quadlab=warn";
