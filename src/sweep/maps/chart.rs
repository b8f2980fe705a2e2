//! What every map shares: the colour scales, numbers on axes, a title of one or two lines, a
//! colour bar and legend entries.

use super::{FONT, err};
use plotters::coord::Shift;
use plotters::coord::combinators::{BindKeyPoints, IntoLogRange, LogCoord, WithKeyPoints};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The size of the titles, the tick labels and the axis titles (px).
pub(crate) const TITLE_PX: u32 = 20;
/// Tick labels (px).
pub(crate) const LABEL_PX: u32 = 14;
/// Axis titles (px).
pub(crate) const DESC_PX: u32 = 16;

/// Viridis (van der Walt & Smith, matplotlib 2.0's default map), sampled at nine stops:
/// perceptually uniform, readable in grey and under colour-vision deficiencies.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
];

/// Viridis at `s` in [0, 1] (clamped).
pub(crate) fn viridis(s: f64) -> RGBColor {
    let s = if s.is_finite() { s.clamp(0.0, 1.0) } else { 0.0 };
    let x = s * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    mix(RGBColor(a.0, a.1, a.2), RGBColor(b.0, b.1, b.2), x - i as f64)
}

/// `a` moved a fraction `s` towards `b`.
pub(crate) fn mix(a: RGBColor, b: RGBColor, s: f64) -> RGBColor {
    let c = |x: u8, y: u8| (f64::from(x) + (f64::from(y) - f64::from(x)) * s.clamp(0.0, 1.0)).round() as u8;
    RGBColor(c(a.0, b.0), c(a.1, b.1), c(a.2, b.2))
}

/// A number as an axis or a legend prints it: at most 4 significant digits, no trailing zeros.
pub(crate) fn short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let t = format!("{v:.2e}");
        let (m, e) = t.split_once('e').unwrap_or((&t, "0"));
        let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
        return format!("{m}e{e}");
    }
    let digits = (3 - a.log10().floor() as i32).max(0) as usize;
    let t = format!("{v:.digits$}");
    if t.contains('.') { t.trim_end_matches('0').trim_end_matches('.').to_string() } else { t }
}

/// A value of `results.csv` as a tick label: a number shortened, anything else as written.
pub(crate) fn value_label(v: &str) -> String {
    v.parse::<f64>().map_or_else(|_| v.to_string(), short)
}

/// Draws `lines` (one or two) as the figure's title and returns the area below it.
pub(crate) fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    lines: &[String],
) -> Result<DrawingArea<DB, Shift>, String> {
    root.fill(&WHITE).map_err(err)?;
    let mut area = root.clone();
    for (i, line) in lines.iter().enumerate() {
        let px = if i == 0 { TITLE_PX } else { LABEL_PX };
        area = area.titled(line, (FONT, px)).map_err(err)?;
    }
    Ok(area)
}

/// Tick values over `[lo, hi]`: on a linear scale a 1-2-5 step; on a log scale over more than
/// five decades the powers of ten (about eight of them), else the 1-2-5 numbers of each decade
/// inside, else 1-2-3-5, else 1..9, whichever first gives four; at least the ends.
pub(crate) fn ticks(lo: f64, hi: f64, log: bool) -> Vec<f64> {
    let inside = |v: &f64| *v >= lo * (1.0 - 1e-9) && *v <= hi * (1.0 + 1e-9);
    let per_decade = |mantissas: &[f64]| -> Vec<f64> {
        let (d0, d1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        let at = |m: f64, d: i32| if d < 0 { m / 10f64.powi(-d) } else { m * 10f64.powi(d) };
        (d0..=d1).flat_map(|d| mantissas.iter().map(move |&m| at(m, d))).filter(inside).collect()
    };
    let decades = if log { hi.log10().ceil() - lo.log10().floor() } else { 0.0 };
    let t = if log && decades > 5.0 {
        // Many decades: the powers of ten only, every k-th of them, about eight in all.
        let every = (decades / 8.0).ceil().max(1.0) as usize;
        per_decade(&[1.0]).into_iter().step_by(every).collect()
    } else if log {
        let sets: [&[f64]; 2] = [&[1.0, 2.0, 5.0], &[1.0, 2.0, 3.0, 5.0]];
        let enough = sets.iter().map(|m| per_decade(m)).find(|t| t.len() >= 4);
        enough.unwrap_or_else(|| per_decade(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]))
    } else {
        let raw = (hi - lo) / 5.0;
        let mag = 10f64.powf(raw.log10().floor());
        let step = [1.0, 2.0, 5.0, 10.0].iter().map(|m| m * mag).find(|s| *s >= raw).unwrap_or(raw);
        let first = (lo / step).ceil() as i64;
        (first..).map(|k| k as f64 * step).take_while(|v| *v <= hi + 1e-9 * step).collect()
    };
    if t.len() >= 2 { t } else { vec![lo, hi] }
}

/// A vertical colour bar in `area` (pixels): `title` above it, then a bar from `lo` (bottom)
/// to `hi` (top) coloured by `colour`, ticked on its right; `log` places the values by their
/// logarithm.
pub(crate) fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    (lo, hi): (f64, f64),
    log: bool,
    colour: impl Fn(f64) -> RGBColor,
) -> Result<(), String> {
    let (_, h) = area.dim_in_pixel();
    let (x0, x1, top, bottom) = (12, 40, 30, h as i32 - 12);
    let text = |anchor| (FONT, LABEL_PX).into_font().color(&BLACK).pos(anchor);
    area.draw(&Text::new(title.to_string(), (x0, 8), text(Pos::new(HPos::Left, VPos::Top)))).map_err(err)?;
    let at = |v: f64| if log { (v.ln() - lo.ln()) / (hi.ln() - lo.ln()) } else { (v - lo) / (hi - lo) };
    let y_of = |f: f64| bottom - ((bottom - top) as f64 * f).round() as i32;
    let values = spaced(lo, hi, 96, log);
    for w in values.windows(2) {
        let (ya, yb) = (y_of(at(w[0])), y_of(at(w[1])));
        area.draw(&Rectangle::new([(x0, yb), (x1, ya)], colour(w[0]).filled())).map_err(err)?;
    }
    area.draw(&Rectangle::new([(x0, top), (x1, bottom)], BLACK.stroke_width(1))).map_err(err)?;
    for t in ticks(lo, hi, log) {
        let y = y_of(at(t));
        area.draw(&PathElement::new(vec![(x1, y), (x1 + 5, y)], BLACK.stroke_width(1))).map_err(err)?;
        area.draw(&Text::new(short(t), (x1 + 8, y), text(Pos::new(HPos::Left, VPos::Center)))).map_err(err)?;
    }
    Ok(())
}

/// `n` values from `lo` to `hi`, evenly spaced (`log`: evenly in the logarithm).
pub(crate) fn spaced(lo: f64, hi: f64, n: usize, log: bool) -> Vec<f64> {
    (0..=n)
        .map(|i| {
            let s = i as f64 / n as f64;
            if log { (lo.ln() + (hi.ln() - lo.ln()) * s).exp() } else { lo + (hi - lo) * s }
        })
        .collect()
}

/// The positive range of `values`, widened to a decade where it is a single value; `None`
/// where no value is positive.
pub(crate) fn log_range(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if hi <= 0.0 {
        return None;
    }
    if hi / lo < 1.0 + 1e-9 { Some((lo / 3.0, hi * 3.0)) } else { Some((lo, hi)) }
}

/// A legend mark: drawn into `area` in the square from its first corner to its second (px).
pub(crate) trait Mark<DB: DrawingBackend>:
    Fn(&DrawingArea<DB, Shift>, (i32, i32), (i32, i32)) -> Result<(), String>
{
}

impl<DB: DrawingBackend, F: Fn(&DrawingArea<DB, Shift>, (i32, i32), (i32, i32)) -> Result<(), String>> Mark<DB> for F {}

/// One legend entry at pixel `(x, y)` of `area`: `mark` drawn in a 16 px square, then `text`.
pub(crate) fn legend_entry<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    text: &str,
    mark: impl Mark<DB>,
) -> Result<(), String> {
    mark(area, (x, y), (x + 16, y + 16))?;
    let style = (FONT, LABEL_PX).into_font().color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center));
    area.draw(&Text::new(text.to_string(), (x + 24, y + 8), style)).map_err(err)
}

/// A filled square mark of `colour` with a thin black outline.
pub(crate) fn square<DB: DrawingBackend>(colour: RGBColor) -> impl Mark<DB> {
    move |area, a, b| {
        area.draw(&Rectangle::new([a, b], colour.filled())).map_err(err)?;
        area.draw(&Rectangle::new([a, b], BLACK.stroke_width(1))).map_err(err)
    }
}

/// Where a column's values go on a horizontal axis: the numbers themselves, or (where any value
/// is not a number: a fault's shape) one place per distinct value, in order of appearance.
pub(crate) struct XScale {
    /// The distinct values where they are categories.
    categories: Option<Vec<String>>,
    /// The axis range, padded.
    pub range: (f64, f64),
}

impl XScale {
    /// The scale of `values`; an empty value (a key the cell's scenario does not take, such
    /// as a shape parameter of another shape) has no place.
    pub(crate) fn of<'a>(values: impl IntoIterator<Item = &'a str>) -> XScale {
        let values: Vec<&str> = values.into_iter().filter(|v| !v.is_empty()).collect();
        let numbers: Option<Vec<f64>> = values.iter().map(|v| v.parse::<f64>().ok()).collect();
        match numbers {
            Some(n) if !n.is_empty() => {
                let (lo, hi) = n.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
                let pad = if hi > lo { 0.04 * (hi - lo) } else { lo.abs().max(1.0) * 0.1 };
                XScale { categories: None, range: (lo - pad, hi + pad) }
            }
            _ => {
                let mut c: Vec<String> = Vec::new();
                for v in values {
                    if !c.iter().any(|x| x == v) {
                        c.push(v.to_string());
                    }
                }
                let n = c.len().max(1) as f64;
                XScale { categories: Some(c), range: (-0.5, n - 0.5) }
            }
        }
    }

    /// Where `v` goes.
    pub(crate) fn x(&self, v: &str) -> Option<f64> {
        match &self.categories {
            None => v.parse().ok(),
            Some(c) => c.iter().position(|x| x == v && !v.is_empty()).map(|i| i as f64),
        }
    }

    /// The tick label at `x`.
    pub(crate) fn label(&self, x: f64) -> String {
        match &self.categories {
            None => short(x),
            Some(c) => {
                let i = x.round();
                if (x - i).abs() > 1e-6 || i < 0.0 {
                    String::new()
                } else {
                    c.get(i as usize).cloned().unwrap_or_default()
                }
            }
        }
    }

    /// How many ticks to ask for.
    pub(crate) fn ticks(&self) -> usize {
        self.categories.as_ref().map_or(10, |c| c.len() + 1)
    }
}

/// The legend of a plot of every controller (its colour, a dot where it kept control), then a
/// cross for the lost runs; in the side panel `side`.
pub(crate) fn controller_legend<DB: DrawingBackend>(
    side: &DrawingArea<DB, Shift>,
    names: &[&str],
    lost: &str,
) -> Result<(), String> {
    for (i, name) in names.iter().enumerate() {
        let c = super::controller_colour(i);
        let mark = move |a: &DrawingArea<DB, Shift>, p: (i32, i32), q: (i32, i32)| {
            let mid = (p.1 + q.1) / 2;
            a.draw(&PathElement::new(vec![(p.0 - 4, mid), (q.0 + 4, mid)], c.stroke_width(2))).map_err(err)?;
            a.draw(&Circle::new(((p.0 + q.0) / 2, mid), 4, c.filled())).map_err(err)
        };
        legend_entry(side, (14, 20 + 26 * i as i32), name, mark)?;
    }
    let cross = |a: &DrawingArea<DB, Shift>, p: (i32, i32), q: (i32, i32)| {
        a.draw(&Cross::new(((p.0 + q.0) / 2, (p.1 + q.1) / 2), 6, BLACK.stroke_width(2))).map_err(err)
    };
    legend_entry(side, (14, 20 + 26 * names.len() as i32 + 10), lost, cross)
}

/// A log axis over `[lo, hi]` widened by 30 % each way, ticked at [`ticks`] (plotters' own log
/// ticks leave a range within one decade with one label or none).
pub(crate) fn log_axis(lo: f64, hi: f64) -> WithKeyPoints<LogCoord<f64>> {
    let (lo, hi) = (lo / 1.3, hi * 1.3);
    (lo..hi).log_scale().with_key_points(ticks(lo, hi, true))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_ticks_fall_inside_the_range() {
        let shown: Vec<String> = [0.0, 5e-4, 1.25e6, 0.1 + 0.2, 21.563000000000002, 12.5].map(short).to_vec();
        assert_eq!(shown, ["0", "5e-4", "1.25e6", "0.3", "21.56", "12.5"]);
        assert_eq!(ticks(0.0, 25.0, false), [0.0, 5.0, 10.0, 15.0, 20.0, 25.0]);
        assert_eq!(ticks(0.6, 2.5, true), [0.6, 0.7, 0.8, 0.9, 1.0, 2.0]);
        assert_eq!(ticks(0.9, 60.0, true), [1.0, 2.0, 5.0, 10.0, 20.0, 50.0]);
        assert_eq!(ticks(0.27, 4.8, true), [0.3, 0.5, 1.0, 2.0, 3.0]);
        assert_eq!(ticks(0.55, 0.95, true), [0.6, 0.7, 0.8, 0.9]);
        assert_eq!(ticks(3e-4, 0.2, true).first(), Some(&5e-4));
        // Ten decades: every other power of ten, not a crowd of 1-2-5 labels.
        let wide = ticks(5e-8, 100.0, true);
        assert_eq!(wide.len(), 5, "{wide:?}");
        assert!((wide[0] - 1e-7).abs() < 1e-20 && (wide[4] - 10.0).abs() < 1e-9, "{wide:?}");
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
    }
}
