//! The maps of a Monte-Carlo campaign (issue 14, item 2): `scatter-<key>` (the index of every
//! run against each drawn key, a colour per controller, a cross where it lost control) and
//! `cdf-<index>` (the empirical CDF of the index per controller over the runs that kept
//! control, log x).

use super::chart::{self, DESC_PX, LABEL_PX, XScale, controller_legend, log_range};
use super::{Fate, Figure, Runs, axis_title, controller_colour, err, file_name};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The width of the legend panel (px).
const SIDE_PX: u32 = 210;

/// `scatter-<key>`: the index against the drawn key.
#[derive(Clone, Debug)]
pub struct Scatter {
    /// The drawn key path.
    pub key: String,
    /// Its place among the drawn keys (the column of [`super::Run::values`]).
    pub at: usize,
    /// The index's column name.
    pub index: String,
    /// Every controller's runs, in the spec's order.
    pub runs: Vec<(String, Runs)>,
}

impl Figure for Scatter {
    fn name(&self) -> String {
        format!("scatter-{}", file_name(&self.key))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let samples = self.runs.first().map_or(0, |(_, r)| r.len());
        let title = format!("{} against {} ({samples} samples, log scale)", self.index, self.key);
        let area = chart::titled(root, &[title])?;
        let (w, _) = area.dim_in_pixel();
        let (plot, side) = area.split_horizontally(w.saturating_sub(SIDE_PX));
        let flown = || self.runs.iter().flat_map(|(_, r)| r.values().filter(|r| r.fate != Fate::Invalid));
        let scale = XScale::of(flown().filter_map(|r| r.values.get(self.at).map(String::as_str)));
        let (lo, hi) = log_range(flown().filter_map(|r| r.index)).unwrap_or((1e-3, 1.0));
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
            .x_desc(axis_title(&self.key))
            .y_desc(&self.index)
            .label_style((super::FONT, LABEL_PX))
            .axis_desc_style((super::FONT, DESC_PX))
            .max_light_lines(0)
            .draw()
            .map_err(err)?;
        for (i, (_, runs)) in self.runs.iter().enumerate() {
            let colour = controller_colour(i);
            let pts: Vec<(f64, f64, bool)> = runs
                .values()
                .filter(|r| r.fate != Fate::Invalid)
                .filter_map(|r| {
                    let y = r.index.filter(|v| *v > 0.0)?;
                    Some((scale.x(r.values.get(self.at)?)?, y, r.fate == Fate::Kept))
                })
                .collect();
            c.draw_series(pts.iter().filter(|p| p.2).map(|p| Circle::new((p.0, p.1), 4, colour.filled())))
                .map_err(err)?;
            c.draw_series(pts.iter().filter(|p| !p.2).map(|p| Cross::new((p.0, p.1), 6, colour.stroke_width(2))))
                .map_err(err)?;
        }
        let names: Vec<&str> = self.runs.iter().map(|(k, _)| k.as_str()).collect();
        controller_legend(&side, &names, "lost (index up to t_fail)")
    }
}

/// `cdf-<index>`: the empirical CDF of the index over the runs that kept control.
#[derive(Clone, Debug)]
pub struct Cdf {
    /// The index's column name.
    pub index: String,
    /// Every controller's runs, in the spec's order.
    pub runs: Vec<(String, Runs)>,
}

impl Figure for Cdf {
    fn name(&self) -> String {
        format!("cdf-{}", file_name(&self.index))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let title = format!("empirical CDF of {} over the runs that kept control", self.index);
        let area = chart::titled(root, &[title])?;
        let (w, _) = area.dim_in_pixel();
        let (plot, side) = area.split_horizontally(w.saturating_sub(SIDE_PX));
        let kept = |r: &Runs| -> Vec<f64> {
            let mut v: Vec<f64> =
                r.values().filter(|r| r.fate == Fate::Kept).filter_map(|r| r.index).filter(|v| *v > 0.0).collect();
            v.sort_by(f64::total_cmp);
            v
        };
        let all = self.runs.iter().flat_map(|(_, r)| kept(r));
        let (lo, hi) = log_range(all).unwrap_or((1e-3, 1.0));
        let mut c = ChartBuilder::on(&plot)
            .margin(12)
            .x_label_area_size(56)
            .y_label_area_size(90)
            .build_cartesian_2d(chart::log_axis(lo, hi), 0.0..1.02)
            .map_err(err)?;
        c.configure_mesh()
            .x_label_formatter(&|v| chart::short(*v))
            .y_label_formatter(&|v| chart::short(*v))
            .x_desc(format!("{} (log scale)", self.index))
            .y_desc("fraction of the runs that kept control")
            .label_style((super::FONT, LABEL_PX))
            .axis_desc_style((super::FONT, DESC_PX))
            .max_light_lines(0)
            .draw()
            .map_err(err)?;
        let mut names = Vec::new();
        for (i, (name, runs)) in self.runs.iter().enumerate() {
            let v = kept(runs);
            let n = v.len() as f64;
            let mut step = vec![(lo / 1.25, 0.0)];
            for (k, &x) in v.iter().enumerate() {
                step.extend([(x, k as f64 / n), (x, (k + 1) as f64 / n)]);
            }
            if let Some(&last) = v.last() {
                step.push((hi.max(last) * 1.25, 1.0));
            }
            c.draw_series(LineSeries::new(step, controller_colour(i).stroke_width(2))).map_err(err)?;
            names.push(format!("{name} ({} of {})", v.len(), runs.len()));
        }
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        controller_legend(&side, &names, "lost runs: not counted")
    }
}
