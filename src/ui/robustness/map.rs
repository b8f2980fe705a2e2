//! The robustness map (issue 14, item 5), drawn with egui's painter: for a 2-axis grid a grid
//! of cells coloured by the chosen index on a log scale, lost and invalid cells in colours of
//! their own, the axes titled with their key paths; for 1 axis a strip; for a Monte-Carlo
//! campaign (or a grid of 3 axes or more) a scatter of the index against the first key.
//! Hovering a cell shows its row; a click returns the cell.

use egui::epaint::TextShape;
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Ui, pos2, vec2};

use super::model::{CellStatus, MapDesign, MapRow, SweepMap, grid_cell};

/// A lost cell's colour (Okabe-Ito vermilion, darkened).
pub const LOST: Color32 = Color32::from_rgb(0xB0, 0x2E, 0x0C);
/// An invalid cell's colour.
pub const INVALID: Color32 = Color32::from_gray(0x5A);
/// The map's accessible name (what a test finds it by).
pub const MAP_LABEL: &str = "robustness map";

/// Room left of and under the cells for the axes' labels and titles (points).
const MARGIN_LEFT: f32 = 64.0;
const MARGIN_BOTTOM: f32 = 38.0;
const MARGIN_TOP: f32 = 6.0;
const FONT: f32 = 11.0;

/// Where the cells (or points) lie in the map widget's `rect`: inside the axes' margins.
pub fn plot_rect(rect: Rect) -> Rect {
    Rect::from_min_max(rect.min + vec2(MARGIN_LEFT, MARGIN_TOP), rect.max - vec2(4.0, MARGIN_BOTTOM))
}

/// The colour scale of one map: log10 of the index, from the smallest to the largest positive
/// value shown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LogScale {
    /// log10 of the smallest value.
    pub lo: f64,
    /// log10 of the largest value.
    pub hi: f64,
}

impl LogScale {
    /// The scale over the positive finite `values` (`None` if there is none).
    pub fn of(values: impl Iterator<Item = f64>) -> Option<LogScale> {
        let logs = values.filter(|v| v.is_finite() && *v > 0.0).map(f64::log10);
        logs.fold(None, |s: Option<LogScale>, l| {
            Some(s.map_or(LogScale { lo: l, hi: l }, |s| LogScale { lo: s.lo.min(l), hi: s.hi.max(l) }))
        })
    }

    /// Where `v` falls on the scale, 0 to 1 (the middle when the scale is one value).
    pub fn fraction(&self, v: f64) -> f32 {
        if !(v.is_finite() && v > 0.0) {
            return 0.0;
        }
        if self.hi <= self.lo {
            return 0.5;
        }
        ((v.log10() - self.lo) / (self.hi - self.lo)).clamp(0.0, 1.0) as f32
    }
}

/// The colour ramp (viridis, five stops, linear between them): low is dark blue, high yellow.
pub fn ramp(t: f32) -> Color32 {
    const STOPS: [[f32; 3]; 5] =
        [[68.0, 1.0, 84.0], [59.0, 82.0, 139.0], [33.0, 145.0, 140.0], [94.0, 201.0, 98.0], [253.0, 231.0, 37.0]];
    let x = t.clamp(0.0, 1.0) * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f32;
    let c = |k: usize| (STOPS[i][k] + (STOPS[i + 1][k] - STOPS[i][k]) * f).round() as u8;
    Color32::from_rgb(c(0), c(1), c(2))
}

/// The index of `row` in column `column`, if it has one.
fn index_of(row: &MapRow, column: usize) -> Option<f64> {
    row.numbers.get(column).copied().flatten()
}

/// A cell's fill: its status's colour, or the index on `scale`.
fn fill(row: &MapRow, column: usize, scale: Option<LogScale>) -> Color32 {
    match (row.status, index_of(row, column), scale) {
        (CellStatus::Lost, ..) => LOST,
        (CellStatus::Invalid, ..) => INVALID,
        (CellStatus::Ok, Some(v), Some(s)) => ramp(s.fraction(v)),
        (CellStatus::Ok, ..) => Color32::from_gray(0x30),
    }
}

/// Where each drawn cell (or point) is, with its row.
struct Placed<'a> {
    shape: Rect,
    row: &'a MapRow,
}

/// Text at `pos`, anchored at `align`, optionally turned a quarter to read upwards.
fn text(ui: &Ui, pos: Pos2, align: Align2, s: &str, upright: bool) {
    let colour = ui.visuals().text_color();
    if upright {
        let galley = ui.painter().layout_no_wrap(s.to_string(), FontId::proportional(FONT), colour);
        let at = pos - vec2(galley.size().y / 2.0, -galley.size().x / 2.0);
        ui.painter().add(TextShape::new(at, galley, colour).with_angle(-std::f32::consts::FRAC_PI_2));
    } else {
        ui.painter().text(pos, align, s, FontId::proportional(FONT), colour);
    }
}

/// Every `step`-th of `n` labels, so that labels `room` points apart do not crowd `length`.
fn label_step(n: usize, length: f32, room: f32) -> usize {
    ((n as f32 * room / length.max(1.0)).ceil() as usize).max(1)
}

/// The grid's cells over the first two axes (one axis: a strip), axes labelled.
fn place_grid<'a>(ui: &Ui, plot: Rect, map: &'a SweepMap, rows: &'a [MapRow], axes: &[Vec<String>]) -> Vec<Placed<'a>> {
    let lengths = map.axis_lengths();
    let (nx, ny) = (axes[0].len().max(1), axes.get(1).map_or(1, |a| a.len().max(1)));
    let (w, h) = (plot.width() / nx as f32, plot.height() / ny as f32);
    let mut out = Vec::new();
    for ix in 0..nx {
        for iy in 0..ny {
            let at: Vec<usize> = if axes.len() == 1 { vec![ix] } else { vec![ix, iy] };
            let cell = grid_cell(&lengths, &at);
            if let Ok(i) = rows.binary_search_by_key(&cell, |r| r.cell) {
                let min = pos2(plot.left() + ix as f32 * w, plot.bottom() - (iy + 1) as f32 * h);
                out.push(Placed { shape: Rect::from_min_size(min, vec2(w, h)), row: &rows[i] });
            }
        }
    }
    let step = label_step(nx, plot.width(), 44.0);
    for (ix, v) in axes[0].iter().enumerate().step_by(step) {
        text(ui, pos2(plot.left() + (ix as f32 + 0.5) * w, plot.bottom() + 3.0), Align2::CENTER_TOP, v, false);
    }
    text(ui, pos2(plot.center().x, plot.bottom() + 18.0), Align2::CENTER_TOP, &map.keys[0], false);
    if let Some(ys) = axes.get(1) {
        let step = label_step(ny, plot.height(), 14.0);
        for (iy, v) in ys.iter().enumerate().step_by(step) {
            let y = plot.bottom() - (iy as f32 + 0.5) * h;
            text(ui, pos2(plot.left() - 4.0, y), Align2::RIGHT_CENTER, v, false);
        }
        text(ui, pos2(plot.left() - MARGIN_LEFT + 2.0, plot.center().y), Align2::LEFT_CENTER, &map.keys[1], true);
    }
    out
}

/// A number on an axis: 3 significant digits.
fn short(v: f64) -> String {
    if v != 0.0 && (v.abs() >= 1e4 || v.abs() < 1e-2) { format!("{v:.2e}") } else { format!("{v:.3}") }
}

/// The points of a scatter of the index (log scale) against the first key; rows with no
/// positive index (invalid ones) lie on a line under the axis.
fn place_scatter<'a>(ui: &Ui, plot: Rect, map: &SweepMap, rows: &'a [MapRow], column: usize) -> Vec<Placed<'a>> {
    let x_of = |r: &MapRow| r.values.first().and_then(|v| v.parse::<f64>().ok()).unwrap_or(r.cell as f64);
    let (x_lo, x_hi) = rows.iter().map(x_of).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
    let y_scale = LogScale::of(rows.iter().filter_map(|r| index_of(r, column)));
    let x_frac = |x: f64| if x_hi > x_lo { ((x - x_lo) / (x_hi - x_lo)) as f32 } else { 0.5 };
    let out = rows
        .iter()
        .map(|r| {
            let px = plot.left() + 4.0 + x_frac(x_of(r)) * (plot.width() - 8.0);
            let py = match (index_of(r, column).filter(|v| *v > 0.0), y_scale) {
                (Some(v), Some(s)) => plot.bottom() - 4.0 - s.fraction(v) * (plot.height() - 8.0),
                _ => plot.bottom() + 6.0,
            };
            Placed { shape: Rect::from_center_size(pos2(px, py), vec2(7.0, 7.0)), row: r }
        })
        .collect();
    if x_lo.is_finite() {
        text(ui, pos2(plot.left(), plot.bottom() + 12.0), Align2::LEFT_TOP, &short(x_lo), false);
        text(ui, pos2(plot.right(), plot.bottom() + 12.0), Align2::RIGHT_TOP, &short(x_hi), false);
    }
    text(ui, pos2(plot.center().x, plot.bottom() + 22.0), Align2::CENTER_TOP, &map.keys[0], false);
    if let Some(s) = y_scale {
        text(ui, pos2(plot.left() - 4.0, plot.top()), Align2::RIGHT_TOP, &short(10f64.powf(s.hi)), false);
        text(ui, pos2(plot.left() - 4.0, plot.bottom()), Align2::RIGHT_BOTTOM, &short(10f64.powf(s.lo)), false);
    }
    text(ui, pos2(plot.left() - MARGIN_LEFT + 2.0, plot.center().y), Align2::LEFT_CENTER, &map.columns[column], true);
    out
}

/// What the hover shows of a cell.
fn hover_text(map: &SweepMap, row: &MapRow, column: usize) -> String {
    let mut s = format!("cell {}", row.cell);
    for (k, v) in map.keys.iter().zip(&row.values) {
        s += &format!("\n{k} = {v}");
    }
    let status = match row.status {
        CellStatus::Ok => "ok".to_string(),
        CellStatus::Lost => format!("lost at t_fail = {} s", row.t_fail_s.map_or("?".into(), |t| format!("{t:.3}"))),
        CellStatus::Invalid => "invalid (not flown)".to_string(),
    };
    s += &format!("\nstatus: {status}");
    if !row.reason.is_empty() {
        s += &format!("\n{}", row.reason);
    }
    let index = index_of(row, column).map_or("-".into(), |v| format!("{v:.4e}"));
    s + &format!("\n{} = {index}", map.columns[column])
}

/// The colour key: the ramp from the smallest to the largest index shown, then lost, invalid.
fn key_ui(ui: &mut Ui, scale: Option<LogScale>, index: &str) {
    ui.horizontal(|ui| {
        if let Some(s) = scale {
            ui.label(short(10f64.powf(s.lo)));
            let (rect, _) = ui.allocate_exact_size(vec2(120.0, 12.0), Sense::hover());
            for i in 0..40 {
                let w = rect.width() / 40.0;
                let r = Rect::from_min_size(pos2(rect.left() + i as f32 * w, rect.top()), vec2(w + 0.5, rect.height()));
                ui.painter().rect_filled(r, 0, ramp(i as f32 / 39.0));
            }
            ui.label(format!("{} ({index}, log)", short(10f64.powf(s.hi))));
        }
        for (colour, name) in [(LOST, "lost"), (INVALID, "invalid")] {
            let (rect, _) = ui.allocate_exact_size(vec2(12.0, 12.0), Sense::hover());
            ui.painter().rect_filled(rect, 2, colour);
            ui.label(name);
        }
    });
}

/// The map of controller `controller`'s rows, coloured by numeric column `column`; returns the
/// cell clicked, if one was.
pub fn map_ui(ui: &mut Ui, map: &SweepMap, controller: usize, column: usize) -> Option<u64> {
    let rows: &[MapRow] = map.rows.get(controller).map_or(&[], Vec::as_slice);
    let column = column.min(map.columns.len().saturating_sub(1));
    let scale = LogScale::of(rows.iter().filter(|r| r.status == CellStatus::Ok).filter_map(|r| index_of(r, column)));
    let grid = match &map.design {
        MapDesign::Grid(axes) if !axes.is_empty() && axes.len() <= 2 => Some(axes),
        _ => None,
    };
    let height = match grid {
        Some(axes) if axes.len() == 1 => 48.0,
        _ => 240.0,
    };
    let width = ui.available_width().clamp(200.0, 480.0);
    let (rect, response) = ui.allocate_exact_size(vec2(width, height + MARGIN_TOP + MARGIN_BOTTOM), Sense::click());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, MAP_LABEL));
    let plot = plot_rect(rect);
    ui.painter().rect_stroke(plot, 0, Stroke::new(1.0, ui.visuals().weak_text_color()), egui::StrokeKind::Outside);
    let placed = match grid {
        Some(axes) => place_grid(ui, plot, map, rows, axes),
        None => place_scatter(ui, plot, map, rows, column),
    };
    let painter = ui.painter();
    for p in &placed {
        let colour = fill(p.row, column, scale);
        if grid.is_some() {
            painter.rect_filled(p.shape.shrink(0.5), 0, colour);
            if p.row.status == CellStatus::Invalid {
                let s = Stroke::new(1.0, Color32::from_gray(0x9A));
                painter.line_segment([p.shape.left_top(), p.shape.right_bottom()], s);
                painter.line_segment([p.shape.left_bottom(), p.shape.right_top()], s);
            }
        } else {
            painter.circle_filled(p.shape.center(), 3.5, colour);
        }
    }
    let at = |pos: Pos2| placed.iter().rev().find(|p| p.shape.expand(1.0).contains(pos)).map(|p| p.row);
    let clicked = if response.clicked() { response.interact_pointer_pos().and_then(at).map(|r| r.cell) } else { None };
    if let Some(row) = response.hover_pos().and_then(at) {
        if let Some(p) = placed.iter().find(|p| p.row.cell == row.cell) {
            ui.painter().rect_stroke(p.shape, 0, Stroke::new(2.0, Color32::WHITE), egui::StrokeKind::Inside);
        }
        response.on_hover_text_at_pointer(hover_text(map, row, column));
    }
    key_ui(ui, scale, &map.columns[column]);
    clicked
}
