//! The cost per generation of a search (issue 15, item 3): best and median on a linear axis
//! (a generation's candidates that break a rule cost +∞ and are left out), drawn with
//! `plotters` as the sweep maps are (SVG and PNG, the embedded font).

use super::optimise::Generation;
use crate::sweep::maps::{FONT, Figure, err, okabe_ito};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The figure `tune-cost`.
pub struct CostPlot<'a> {
    /// The generations.
    pub generations: &'a [Generation],
    /// The starting gains' cost (a dashed line).
    pub start_cost: f64,
}

impl Figure for CostPlot<'_> {
    fn name(&self) -> String {
        "tune-cost".into()
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(err)?;
        let area =
            root.titled("training cost per generation (best, median; dashed: the start)", (FONT, 22)).map_err(err)?;
        let finite = |v: f64| v.is_finite().then_some(v);
        let pts = |f: fn(&Generation) -> f64| -> Vec<(f64, f64)> {
            self.generations.iter().filter_map(|g| finite(f(g)).map(|v| (g.evals as f64, v))).collect()
        };
        let (best, median) = (pts(|g| g.best), pts(|g| g.median));
        let ys = best.iter().chain(&median).map(|p| p.1).chain(finite(self.start_cost));
        let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
        let (lo, hi) = if lo.is_finite() && hi > lo { (lo, hi) } else { (lo.min(0.0), lo.max(0.0) + 1.0) };
        let pad = 0.05 * (hi - lo);
        let x_max = self.generations.last().map_or(1.0, |g| g.evals as f64).max(1.0);
        let mut c = ChartBuilder::on(&area)
            .margin(16)
            .margin_right(36)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..x_max, (lo - pad)..(hi + pad))
            .map_err(err)?;
        c.configure_mesh()
            .x_desc("candidates flown")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_desc("cost")
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 18))
            .max_light_lines(0)
            .draw()
            .map_err(err)?;
        if self.start_cost.is_finite() {
            let dash =
                DashedLineSeries::new([(0.0, self.start_cost), (x_max, self.start_cost)], 8, 6, BLACK.stroke_width(1));
            c.draw_series(dash)
                .map_err(err)?
                .label("start")
                .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK));
        }
        for (name, line, colour) in [("best", &best, okabe_ito::BLUE), ("median", &median, okabe_ito::ORANGE)] {
            c.draw_series(LineSeries::new(line.iter().copied(), colour.stroke_width(2)))
                .map_err(err)?
                .label(name)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2)));
            c.draw_series(line.iter().map(|&p| Circle::new(p, 3, colour.filled()))).map_err(err)?;
        }
        c.configure_series_labels()
            .background_style(WHITE)
            .border_style(BLACK)
            .label_font((FONT, 16))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(err)
    }
}
