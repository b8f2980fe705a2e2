//! The maps of a finished sweep (issue 14, item 2), as SVG (vector, for papers) and PNG, drawn
//! with `plotters` without a GPU or a system font (the text is DejaVu Sans, embedded). From
//! `sweep.toml` and `results.csv` alone ([`Finished`]), so a merged sweep draws the same bytes
//! as an unsharded one (item 3):
//!
//! - two axes ([`grid2`]): per controller a survival map (kept control / lost, shaded by
//!   t_fail / invalid) and a map of the spec's index on a log colour scale, both with the
//!   survival boundary; a grid of more axes is mapped over its first two, the others at their
//!   first value;
//! - one axis ([`grid1`]): the index of every controller over the axis, and how long each kept
//!   control;
//! - Monte-Carlo ([`monte_carlo`]): the index against each drawn key, and its empirical CDF.

mod chart;
pub mod grid1;
pub mod grid2;
pub mod monte_carlo;

use super::cells::value_text;
use super::outdir::{DirError, io_at};
use super::report::Finished;
use crate::files::write_atomic;
use plotters::coord::Shift;
use plotters::prelude::{BitMapBackend, DrawingArea, DrawingBackend, IntoDrawingArea, RGBColor, SVGBackend};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use toml::Value;

/// `DIR/maps/`.
pub const MAPS: &str = "maps";

/// The maps' font: the embedded DejaVu Sans.
const FONT_TTF: &[u8] = crate::fonts::DEJAVU_SANS;

/// The family the maps name, which [`register_font`] binds to [`FONT_TTF`].
pub(crate) const FONT: &str = "sans-serif";

/// The Okabe-Ito palette (Okabe & Ito 2008, "Color Universal Design"): distinguishable under
/// every common colour-vision deficiency.
pub mod okabe_ito {
    use plotters::prelude::RGBColor;
    /// Orange.
    pub const ORANGE: RGBColor = RGBColor(230, 159, 0);
    /// Sky blue.
    pub const SKY_BLUE: RGBColor = RGBColor(86, 180, 233);
    /// Bluish green.
    pub const BLUISH_GREEN: RGBColor = RGBColor(0, 158, 115);
    /// Yellow.
    pub const YELLOW: RGBColor = RGBColor(240, 228, 66);
    /// Blue.
    pub const BLUE: RGBColor = RGBColor(0, 114, 178);
    /// Vermillion.
    pub const VERMILLION: RGBColor = RGBColor(213, 94, 0);
    /// Reddish purple.
    pub const REDDISH_PURPLE: RGBColor = RGBColor(204, 121, 167);
    /// Black.
    pub const BLACK: RGBColor = RGBColor(0, 0, 0);
}

/// The colour of the `i`-th controller of the spec (yellow last: it is faint on white).
pub(crate) fn controller_colour(i: usize) -> RGBColor {
    use okabe_ito::*;
    const ORDER: [RGBColor; 8] = [BLUE, VERMILLION, BLUISH_GREEN, REDDISH_PURPLE, ORANGE, SKY_BLUE, BLACK, YELLOW];
    ORDER[i % ORDER.len()]
}

/// A name as the maps' file names spell it: lower case, `@` and anything but `[a-z0-9_-]` as
/// `_` (`abftsmc@tuned` -> `abftsmc_tuned`, `faults[0].start_s` -> `faults_0__start_s`).
pub fn file_name(name: &str) -> String {
    name.to_ascii_lowercase()
        .chars()
        .map(|c| if c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_' || c == '-' { c } else { '_' })
        .collect()
}

/// The controllers' names in file names ([`file_name`]), each unique: one that would repeat an
/// earlier one (`law@A` after `law@a`) gets its place in the spec appended (`law_a-1`).
pub fn file_names(controllers: &[String]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for (i, k) in controllers.iter().enumerate() {
        let name = file_name(k);
        out.push(if out.contains(&name) { format!("{name}-{i}") } else { name });
    }
    out
}

/// A key path as an axis title: the path and its unit (`faults[0].start_s (s)`, `-` for a pure
/// number).
pub fn axis_title(key: &str) -> String {
    let unit = super::keys::unit_of(key);
    format!("{key} ({})", if unit.is_empty() { "-" } else { unit })
}

/// What became of one controller in one cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fate {
    /// Flew to the end.
    Kept,
    /// Lost control at this time (s).
    Lost(f64),
    /// The cell's scenario breaks a rule: not flown.
    Invalid,
}

/// One row of `results.csv`, as the maps read it.
#[derive(Clone, Debug)]
pub struct Run {
    /// The cell's values, in the order of the swept keys (as `results.csv` writes them).
    pub values: Vec<String>,
    /// What became of it.
    pub fate: Fate,
    /// The spec's index, where the row has one.
    pub index: Option<f64>,
}

/// The runs of one controller by cell.
pub type Runs = BTreeMap<u64, Run>;

/// Field `c` of row `r`, empty where it has none.
fn field(r: &[String], c: Option<usize>) -> &str {
    c.and_then(|c| r.get(c)).map_or("", String::as_str)
}

/// Every controller's runs, in the spec's order.
pub(crate) fn runs_by_controller(f: &Finished) -> Vec<(String, Runs)> {
    let t = &f.results;
    let col = |n: &str| t.column(n);
    let (cell, status, t_fail, index) = (col("cell"), col("status"), col("t_fail_s"), col(&f.index));
    let keys: Vec<Option<usize>> = f.keys.iter().map(|k| col(k)).collect();
    f.controllers
        .iter()
        .map(|k| {
            let runs = t.of(k).filter_map(|r| {
                let fate = match field(r, status) {
                    "ok" => Fate::Kept,
                    "lost" => Fate::Lost(field(r, t_fail).parse().unwrap_or(f64::NAN)),
                    _ => Fate::Invalid,
                };
                let values = keys.iter().map(|&c| field(r, c).to_string()).collect();
                let run = Run { values, fate, index: field(r, index).parse().ok() };
                Some((field(r, cell).parse().ok()?, run))
            });
            (k.clone(), runs.collect())
        })
        .collect()
}

/// A grid axis of the resolved spec: its key path and values (as `results.csv` writes them).
#[derive(Clone, Debug)]
pub struct GridAxis {
    /// The key path.
    pub key: String,
    /// The values, in order.
    pub values: Vec<String>,
}

impl GridAxis {
    /// The values as numbers, if every one is a number.
    pub fn numbers(&self) -> Option<Vec<f64>> {
        self.values.iter().map(|v| v.parse().ok()).collect()
    }
}

/// The grid axes of the resolved spec `[spec]` (none for a Monte-Carlo campaign).
fn grid_axes(spec: &toml::Table) -> Vec<GridAxis> {
    let Some(Value::Array(axes)) = spec.get("axis") else { return Vec::new() };
    axes.iter()
        .filter_map(Value::as_table)
        .map(|a| GridAxis {
            key: a.get("key").and_then(Value::as_str).unwrap_or_default().to_string(),
            values: a
                .get("values")
                .and_then(Value::as_array)
                .map_or_else(Vec::new, |v| v.iter().map(value_text).collect()),
        })
        .collect()
}

/// The run's duration (s) from the resolved base scenario.
fn duration_s(spec: &toml::Table) -> f64 {
    let base = spec.get("base").and_then(Value::as_table);
    base.and_then(|b| b.get("duration_s"))
        .and_then(|d| d.as_float().or_else(|| d.as_integer().map(|i| i as f64)))
        .unwrap_or(f64::NAN)
}

/// One figure, drawn the same way on the SVG and the PNG backend.
pub(crate) trait Figure {
    /// Its file name without the extension.
    fn name(&self) -> String;
    /// Its size in pixels.
    fn size(&self) -> (u32, u32) {
        (960, 640)
    }
    /// Draws it.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;
}

/// A drawing error as text.
pub(crate) fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Binds [`FONT`] to the embedded DejaVu Sans, once per process.
fn register_font() -> Result<(), String> {
    static ONCE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok =
        ONCE.get_or_init(|| plotters::style::register_font(FONT, plotters::style::FontStyle::Normal, FONT_TTF).is_ok());
    if *ok { Ok(()) } else { Err("the embedded font cannot be read".into()) }
}

/// `fig` as SVG text and PNG bytes.
pub(crate) fn render(fig: &impl Figure) -> Result<(String, Vec<u8>), String> {
    register_font()?;
    let (w, h) = fig.size();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        fig.draw(&root)?;
        root.present().map_err(err)?;
    }
    let mut rgb = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        fig.draw(&root)?;
        root.present().map_err(err)?;
    }
    let mut png = Vec::new();
    image::ImageEncoder::write_image(
        image::codecs::png::PngEncoder::new(&mut png),
        &rgb,
        w,
        h,
        image::ExtendedColorType::Rgb8,
    )
    .map_err(err)?;
    Ok((svg, png))
}

/// Writes `fig` as `DIR/maps/<name>.svg` and `.png` (atomically) into `maps`.
fn emit(maps: &Path, fig: &impl Figure, written: &mut Vec<PathBuf>) -> Result<(), DirError> {
    let name = fig.name();
    let (svg, png) =
        render(fig).map_err(|e| DirError::Refused(format!("{}: {name} cannot be drawn: {e}", maps.display())))?;
    for (ext, bytes) in [("svg", svg.as_bytes()), ("png", png.as_slice())] {
        let path = maps.join(format!("{name}.{ext}"));
        write_atomic(&path, bytes).map_err(io_at(&path))?;
        written.push(path);
    }
    Ok(())
}

/// Writes `DIR/maps/*.svg` and `*.png` (atomically) from the directory's results; returns the
/// files written.
pub fn write_maps(dir: &Path, f: &Finished) -> Result<Vec<PathBuf>, DirError> {
    let maps = dir.join(MAPS);
    std::fs::create_dir_all(&maps).map_err(io_at(&maps))?;
    let mut written = Vec::new();
    let runs = runs_by_controller(f);
    let axes = grid_axes(&f.spec);
    let duration_s = duration_s(&f.spec);
    let index = f.index.clone();
    match axes.as_slice() {
        [] => {
            for (at, key) in f.keys.iter().enumerate() {
                let fig = monte_carlo::Scatter { key: key.clone(), at, index: index.clone(), runs: runs.clone() };
                emit(&maps, &fig, &mut written)?;
            }
            emit(&maps, &monte_carlo::Cdf { index, runs }, &mut written)?;
        }
        [axis] => {
            let fig = grid1::IndexLines { axis: axis.clone(), index, runs: runs.clone() };
            emit(&maps, &fig, &mut written)?;
            emit(&maps, &grid1::Survival { axis: axis.clone(), duration_s, runs }, &mut written)?;
        }
        _ => {
            let grid = grid2::Grid::new(&axes);
            let files = file_names(&f.controllers);
            for ((controller, runs), file) in runs.into_iter().zip(files) {
                let map = grid2::Map { grid: grid.clone(), controller, file, runs, duration_s };
                emit(&maps, &grid2::SurvivalMap(map.clone()), &mut written)?;
                emit(&maps, &grid2::IndexMap { map, index: index.clone() }, &mut written)?;
            }
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_names_keep_only_lower_case_letters_digits_and_dashes() {
        assert_eq!(file_name("abftsmc@tuned"), "abftsmc_tuned");
        assert_eq!(file_name("faults[0].start_s"), "faults_0__start_s");
        assert_eq!(file_name("post_itae_z"), "post_itae_z");
        assert_eq!(axis_title("uncertainty.mass_scale"), "uncertainty.mass_scale (-)");
        assert_eq!(axis_title("faults[0].start_s"), "faults[0].start_s (s)");
        let names = ["pid", "law@A", "law@a"].map(String::from);
        assert_eq!(file_names(&names), ["pid", "law_a", "law_a-2"]);
    }
}
