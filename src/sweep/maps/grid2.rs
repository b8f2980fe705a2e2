//! The maps of a grid over two axes (issue 14, item 2): per controller, `survival-<k>` (kept
//! control / lost, shaded by t_fail / invalid) and `<index>-<k>` (the spec's index on a log
//! colour scale; lost and invalid cells marked), both with the survival boundary: the edges
//! between a cell that kept control and one that lost it. One cell is one square, whatever the
//! spacing of the values. A grid of more axes is mapped over its first two, the others at their
//! first value (the title says so).

use super::chart::{self, DESC_PX, LABEL_PX, colour_bar, legend_entry, log_range, mix, short, square};
use super::okabe_ito::{BLACK as INK, BLUISH_GREEN, VERMILLION};
use super::{Fate, Figure, GridAxis, Run, Runs, axis_title, err, file_name};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// An invalid cell's fill (light grey, hatched in darker grey).
const INVALID: RGBColor = RGBColor(215, 215, 215);
/// The hatching of an invalid cell.
const HATCH: RGBColor = RGBColor(120, 120, 120);
/// At most this many tick labels on an axis (every k-th value beyond).
const MAX_TICKS: usize = 11;
/// Cells are labelled with their t_fail when the grid has at most this many along each axis.
const MAX_LABELLED: usize = 12;

/// The two mapped axes of a grid and where the others stand.
#[derive(Clone, Debug)]
pub struct Grid {
    /// The first axis (horizontal).
    pub x: GridAxis,
    /// The second axis (vertical).
    pub y: GridAxis,
    /// Every axis's length, in the spec's order.
    lengths: Vec<usize>,
    /// The other axes' keys and first values.
    fixed: Vec<(String, String)>,
}

impl Grid {
    /// The grid of `axes` (at least two).
    pub fn new(axes: &[GridAxis]) -> Grid {
        let first = |a: &GridAxis| (a.key.clone(), a.values.first().cloned().unwrap_or_default());
        Grid {
            x: axes[0].clone(),
            y: axes[1].clone(),
            lengths: axes.iter().map(|a| a.values.len()).collect(),
            fixed: axes[2..].iter().map(first).collect(),
        }
    }

    /// The cell at value `i` of the first axis and `j` of the second, the others at their
    /// first value (the last axis varies fastest: spec `Design::Grid`).
    pub fn cell(&self, i: usize, j: usize) -> u64 {
        self.lengths.iter().enumerate().fold(0u64, |c, (k, &n)| {
            let at = match k {
                0 => i,
                1 => j,
                _ => 0,
            };
            c * n as u64 + at as u64
        })
    }

    /// The title's second line where other axes are held fixed.
    fn note(&self) -> Option<String> {
        (!self.fixed.is_empty()).then(|| {
            let at: Vec<String> = self.fixed.iter().map(|(k, v)| format!("{k} = {}", chart::value_label(v))).collect();
            format!("other axes at their first value: {}", at.join(", "))
        })
    }
}

/// One controller's runs over a grid.
#[derive(Clone, Debug)]
pub struct Map {
    /// The grid.
    pub grid: Grid,
    /// The controller's name in the spec.
    pub controller: String,
    /// The controller as the file names spell it ([`super::file_names`]).
    pub file: String,
    /// Its runs by cell.
    pub runs: Runs,
    /// The runs' duration (s), the top of the t_fail shading.
    pub duration_s: f64,
}

impl Map {
    /// The run at `(i, j)`.
    fn at(&self, i: usize, j: usize) -> Option<&Run> {
        self.runs.get(&self.grid.cell(i, j))
    }

    /// The grid's size.
    fn n(&self) -> (usize, usize) {
        (self.grid.x.values.len(), self.grid.y.values.len())
    }

    /// The title lines.
    fn title(&self, what: &str) -> Vec<String> {
        std::iter::once(format!("{}: {what}", self.controller)).chain(self.grid.note()).collect()
    }

    /// The cell chart: the cells drawn by `fill`, the axes, the survival boundary; returns the
    /// legend's area.
    /// A lost cell is labelled with its t_fail, or crossed out (`cross_lost`).
    fn draw_cells<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        fill: impl Fn(Option<&Run>) -> RGBColor,
        cross_lost: bool,
    ) -> Result<DrawingArea<DB, Shift>, String> {
        let (nx, ny) = self.n();
        let (w, _) = area.dim_in_pixel();
        let (plot, side) = area.split_horizontally(w.saturating_sub(250));
        let mut c = ChartBuilder::on(&plot)
            .margin(12)
            .x_label_area_size(56)
            .y_label_area_size(80)
            .build_cartesian_2d(-0.5..nx as f64 - 0.5, -0.5..ny as f64 - 0.5)
            .map_err(err)?;
        let label = |axis: &GridAxis, v: f64| {
            let n = axis.values.len();
            let step = n.div_ceil(MAX_TICKS).max(1);
            let i = v.round();
            if (v - i).abs() > 1e-6 || i < 0.0 || i as usize >= n || !(i as usize).is_multiple_of(step) {
                return String::new();
            }
            chart::value_label(&axis.values[i as usize])
        };
        c.configure_mesh()
            .disable_mesh()
            .x_labels(nx + 1)
            .y_labels(ny + 1)
            .x_label_formatter(&|v| label(&self.grid.x, *v))
            .y_label_formatter(&|v| label(&self.grid.y, *v))
            .x_desc(axis_title(&self.grid.x.key))
            .y_desc(axis_title(&self.grid.y.key))
            .label_style((super::FONT, LABEL_PX))
            .axis_desc_style((super::FONT, DESC_PX))
            .draw()
            .map_err(err)?;
        let cells = (0..nx).flat_map(|i| (0..ny).map(move |j| (i, j)));
        let rect = |i: usize, j: usize| [(i as f64 - 0.5, j as f64 - 0.5), (i as f64 + 0.5, j as f64 + 0.5)];
        c.draw_series(cells.clone().map(|(i, j)| Rectangle::new(rect(i, j), fill(self.at(i, j)).filled())))
            .map_err(err)?;
        for (i, j) in cells.clone() {
            let [(x0, y0), (x1, y1)] = rect(i, j);
            match self.at(i, j).map(|r| r.fate) {
                Some(Fate::Invalid) | None => {
                    let hatch = (0..4).flat_map(|k| {
                        let s = k as f64 / 4.0;
                        let lower = PathElement::new(vec![(x0 + s, y0), (x1, y1 - s)], HATCH.stroke_width(1));
                        let upper = PathElement::new(vec![(x0, y0 + s), (x1 - s, y1)], HATCH.stroke_width(1));
                        [lower, upper]
                    });
                    c.draw_series(hatch).map_err(err)?;
                }
                Some(Fate::Lost(_)) if cross_lost => {
                    let (dx, dy) = (0.3, 0.3);
                    let (cx, cy) = (i as f64, j as f64);
                    let cross =
                        [vec![(cx - dx, cy - dy), (cx + dx, cy + dy)], vec![(cx - dx, cy + dy), (cx + dx, cy - dy)]];
                    c.draw_series(cross.map(|p| PathElement::new(p, VERMILLION.stroke_width(3)))).map_err(err)?;
                }
                Some(Fate::Lost(t)) if nx <= MAX_LABELLED && ny <= MAX_LABELLED => {
                    let ink = if t / self.duration_s > 0.5 { INK } else { WHITE };
                    let style =
                        (super::FONT, LABEL_PX).into_font().color(&ink).pos(Pos::new(HPos::Center, VPos::Center));
                    c.draw_series([Text::new(format!("{} s", short(t)), (i as f64, j as f64), style)]).map_err(err)?;
                }
                _ => {}
            }
        }
        c.draw_series(cells.flat_map(|(i, j)| self.boundary(i, j))).map_err(err)?;
        Ok(side)
    }

    /// The survival boundary's edges on the right of and above cell `(i, j)`.
    fn boundary(&self, i: usize, j: usize) -> Vec<PathElement<(f64, f64)>> {
        let kept = |r: Option<&Run>| r.map(|r| r.fate);
        let differ = |a: Option<Fate>, b: Option<Fate>| {
            matches!((a, b), (Some(Fate::Kept), Some(Fate::Lost(_))) | (Some(Fate::Lost(_)), Some(Fate::Kept)))
        };
        let (nx, ny) = self.n();
        let (x, y) = (i as f64, j as f64);
        let here = kept(self.at(i, j));
        let mut out = Vec::new();
        if i + 1 < nx && differ(here, kept(self.at(i + 1, j))) {
            out.push(PathElement::new(vec![(x + 0.5, y - 0.5), (x + 0.5, y + 0.5)], INK.stroke_width(4)));
        }
        if j + 1 < ny && differ(here, kept(self.at(i, j + 1))) {
            out.push(PathElement::new(vec![(x - 0.5, y + 0.5), (x + 0.5, y + 0.5)], INK.stroke_width(4)));
        }
        out
    }
}

/// A lost run's colour: vermillion, darker the earlier it failed.
fn lost_colour(t_fail_s: f64, duration_s: f64) -> RGBColor {
    let s = if duration_s > 0.0 && t_fail_s.is_finite() { t_fail_s / duration_s } else { 0.5 };
    mix(mix(VERMILLION, INK, 0.55), mix(VERMILLION, WHITE, 0.45), s)
}

/// The legend entries every map has after its own: invalid and the boundary, from `y` px down.
fn common_legend<DB: DrawingBackend>(side: &DrawingArea<DB, Shift>, y: i32) -> Result<(), String> {
    let hatched = |a: &DrawingArea<DB, Shift>, p: (i32, i32), q: (i32, i32)| {
        square(INVALID)(a, p, q)?;
        a.draw(&PathElement::new(vec![(p.0, q.1), (q.0, p.1)], HATCH.stroke_width(1))).map_err(err)
    };
    legend_entry(side, (10, y), "invalid (not flown)", hatched)?;
    let line = |a: &DrawingArea<DB, Shift>, p: (i32, i32), q: (i32, i32)| {
        a.draw(&PathElement::new(vec![(p.0, (p.1 + q.1) / 2), (q.0, (p.1 + q.1) / 2)], INK.stroke_width(4)))
            .map_err(err)
    };
    legend_entry(side, (10, y + 26), "survival boundary", line)
}

/// The colour bar's area: below the legend.
fn bar_area<DB: DrawingBackend>(side: &DrawingArea<DB, Shift>) -> DrawingArea<DB, Shift> {
    side.margin(140, 40, 0, 0)
}

/// `survival-<controller>`: kept control, lost (shaded by t_fail), invalid.
#[derive(Clone, Debug)]
pub struct SurvivalMap(pub Map);

impl Figure for SurvivalMap {
    fn name(&self) -> String {
        format!("survival-{}", self.0.file)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let m = &self.0;
        let area = chart::titled(root, &m.title("survival (kept control, or lost at t_fail)"))?;
        let d = m.duration_s;
        let side = m.draw_cells(
            &area,
            |r| match r.map(|r| r.fate) {
                Some(Fate::Kept) => BLUISH_GREEN,
                Some(Fate::Lost(t)) => lost_colour(t, d),
                _ => INVALID,
            },
            false,
        )?;
        legend_entry(&side, (10, 20), "kept control", square(BLUISH_GREEN))?;
        legend_entry(&side, (10, 46), "lost control at t_fail", square(lost_colour(0.5 * d, d)))?;
        common_legend(&side, 72)?;
        colour_bar(&bar_area(&side), "t_fail (s) of a lost cell", (0.0, d.max(1e-9)), false, |t| lost_colour(t, d))
    }
}

/// `<index>-<controller>`: the index of the runs that kept control, log colour scale.
#[derive(Clone, Debug)]
pub struct IndexMap {
    /// The controller's runs.
    pub map: Map,
    /// The index's column name.
    pub index: String,
}

impl Figure for IndexMap {
    fn name(&self) -> String {
        format!("{}-{}", file_name(&self.index), self.map.file)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let m = &self.map;
        let area = chart::titled(root, &m.title(&format!("{} where it kept control (log colour scale)", self.index)))?;
        let kept = m.runs.values().filter(|r| r.fate == Fate::Kept).filter_map(|r| r.index);
        let range = log_range(kept);
        let colour = |v: f64| match range {
            Some((lo, hi)) => chart::viridis((v.ln() - lo.ln()) / (hi.ln() - lo.ln())),
            None => chart::viridis(0.0),
        };
        let side = m.draw_cells(
            &area,
            |r| match r.map(|r| (r.fate, r.index)) {
                Some((Fate::Kept, Some(v))) if v > 0.0 => colour(v),
                Some((Fate::Kept, _)) => chart::viridis(0.0),
                Some((Fate::Lost(_), _)) => WHITE,
                _ => INVALID,
            },
            true,
        )?;
        let cross = |a: &DrawingArea<DB, Shift>, p: (i32, i32), q: (i32, i32)| {
            square(WHITE)(a, p, q)?;
            a.draw(&PathElement::new(vec![p, q], VERMILLION.stroke_width(3))).map_err(err)?;
            a.draw(&PathElement::new(vec![(p.0, q.1), (q.0, p.1)], VERMILLION.stroke_width(3))).map_err(err)
        };
        legend_entry(&side, (10, 20), "lost control", cross)?;
        common_legend(&side, 46)?;
        match range {
            Some((lo, hi)) => {
                colour_bar(&bar_area(&side), &format!("{} (log scale)", self.index), (lo, hi), true, colour)
            }
            None => Ok(()),
        }
    }
}
