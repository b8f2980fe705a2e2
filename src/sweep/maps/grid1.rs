//! The maps of a grid over one axis (issue 14, item 2): `<index>` (every controller's index
//! over the axis, log scale, a cross where it lost control) and `survival` (how long each
//! controller kept control: the run's duration where it kept it to the end, t_fail where not).

use super::chart::{self, DESC_PX, LABEL_PX, XScale, controller_legend, log_range};
use super::{Fate, Figure, GridAxis, Runs, axis_title, controller_colour, err, file_name};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The width of the legend panel (px).
const SIDE_PX: u32 = 210;

/// The points of one controller over the axis: `(x, y, kept)` in the axis's order, where
/// `y(run)` gives one.
fn points(
    axis: &GridAxis,
    scale: &XScale,
    runs: &Runs,
    y: impl Fn(&super::Run) -> Option<f64>,
) -> Vec<(f64, f64, bool)> {
    let mut out: Vec<(f64, f64, bool)> = runs
        .values()
        .filter(|r| r.fate != Fate::Invalid)
        .filter_map(|r| Some((scale.x(r.values.first()?)?, y(r)?, r.fate == Fate::Kept)))
        .collect();
    let order = |x: f64| axis.values.iter().position(|v| scale.x(v) == Some(x));
    out.sort_by_key(|p| order(p.0));
    out
}

/// Draws one controller's points: a line through the runs that kept control (broken where one
/// did not), dots on them, crosses on the lost.
fn draw_points<DB: DrawingBackend, CT: CoordTranslate<From = (f64, f64)>>(
    c: &mut ChartContext<'_, DB, CT>,
    pts: &[(f64, f64, bool)],
    colour: RGBColor,
) -> Result<(), String> {
    for run in pts.split(|p| !p.2) {
        c.draw_series(LineSeries::new(run.iter().map(|p| (p.0, p.1)), colour.stroke_width(2))).map_err(err)?;
    }
    c.draw_series(pts.iter().filter(|p| p.2).map(|p| Circle::new((p.0, p.1), 4, colour.filled()))).map_err(err)?;
    c.draw_series(pts.iter().filter(|p| !p.2).map(|p| Cross::new((p.0, p.1), 6, colour.stroke_width(2))))
        .map_err(err)?;
    Ok(())
}

/// `<index>`: the index of every controller over the axis.
#[derive(Clone, Debug)]
pub struct IndexLines {
    /// The axis.
    pub axis: GridAxis,
    /// The index's column name.
    pub index: String,
    /// Every controller's runs, in the spec's order.
    pub runs: Vec<(String, Runs)>,
}

impl Figure for IndexLines {
    fn name(&self) -> String {
        file_name(&self.index)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let title = format!("{} over {} (log scale)", self.index, self.axis.key);
        let area = chart::titled(root, &[title])?;
        let (w, _) = area.dim_in_pixel();
        let (plot, side) = area.split_horizontally(w.saturating_sub(SIDE_PX));
        let scale = XScale::of(self.axis.values.iter().map(String::as_str));
        let all =
            self.runs.iter().flat_map(|(_, r)| r.values().filter(|r| r.fate != Fate::Invalid).filter_map(|r| r.index));
        let (lo, hi) = log_range(all).unwrap_or((1e-3, 1.0));
        let mut c = ChartBuilder::on(&plot)
            .margin(12)
            .x_label_area_size(56)
            .y_label_area_size(90)
            .build_cartesian_2d(scale.range.0..scale.range.1, chart::log_axis(lo, hi))
            .map_err(err)?;
        c.configure_mesh()
            .x_labels(scale.ticks())
            .x_label_formatter(&|v| scale.label(*v))
            .y_label_formatter(&|v| chart::short(*v))
            .x_desc(axis_title(&self.axis.key))
            .y_desc(&self.index)
            .label_style((super::FONT, LABEL_PX))
            .axis_desc_style((super::FONT, DESC_PX))
            .max_light_lines(0)
            .draw()
            .map_err(err)?;
        for (i, (_, runs)) in self.runs.iter().enumerate() {
            let pts = points(&self.axis, &scale, runs, |r| r.index.filter(|v| *v > 0.0));
            draw_points(&mut c, &pts, controller_colour(i))?;
        }
        let names: Vec<&str> = self.runs.iter().map(|(k, _)| k.as_str()).collect();
        controller_legend(&side, &names, "lost (index up to t_fail)")
    }
}

/// `survival`: how long each controller kept control over the axis.
#[derive(Clone, Debug)]
pub struct Survival {
    /// The axis.
    pub axis: GridAxis,
    /// The runs' duration (s).
    pub duration_s: f64,
    /// Every controller's runs, in the spec's order.
    pub runs: Vec<(String, Runs)>,
}

impl Figure for Survival {
    fn name(&self) -> String {
        "survival".into()
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let d = if self.duration_s.is_finite() && self.duration_s > 0.0 { self.duration_s } else { 1.0 };
        let title = format!("time in control over {} (kept to the end: {} s)", self.axis.key, chart::short(d));
        let area = chart::titled(root, &[title])?;
        let (w, _) = area.dim_in_pixel();
        let (plot, side) = area.split_horizontally(w.saturating_sub(SIDE_PX));
        let scale = XScale::of(self.axis.values.iter().map(String::as_str));
        let mut c = ChartBuilder::on(&plot)
            .margin(12)
            .x_label_area_size(56)
            .y_label_area_size(90)
            .build_cartesian_2d(scale.range.0..scale.range.1, 0.0..d * 1.05)
            .map_err(err)?;
        c.configure_mesh()
            .x_labels(scale.ticks())
            .x_label_formatter(&|v| scale.label(*v))
            .y_label_formatter(&|v| chart::short(*v))
            .x_desc(axis_title(&self.axis.key))
            .y_desc("time in control (s): t_fail, or the duration")
            .label_style((super::FONT, LABEL_PX))
            .axis_desc_style((super::FONT, DESC_PX))
            .max_light_lines(0)
            .draw()
            .map_err(err)?;
        for (i, (_, runs)) in self.runs.iter().enumerate() {
            let pts = points(&self.axis, &scale, runs, |r| match r.fate {
                Fate::Lost(t) => Some(t),
                _ => Some(d),
            });
            draw_points(&mut c, &pts, controller_colour(i))?;
        }
        let names: Vec<&str> = self.runs.iter().map(|(k, _)| k.as_str()).collect();
        controller_legend(&side, &names, "lost control at t_fail")
    }
}
