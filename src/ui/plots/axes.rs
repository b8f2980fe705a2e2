//! The plots' axes (issue 16, item 2): each names its quantity and unit, has at least three
//! tick labels whatever its range, and reads out the point under the cursor.

use egui_plot::Plot;

/// `plot` with its axes named (issue 16, item 2): `x` and `y` are quantities with their units
/// ("t (s)", "u z (N)"); at least four grid steps across each axis whatever its range, so that
/// three tick labels or more show; hovering reads out the point under the cursor, or the
/// nearest line's value.
pub(super) fn axes<'a>(plot: Plot<'a>, x: &str, y: &str) -> Plot<'a> {
    // Time labels are short ("10", "12.5"): closer than egui_plot's 60 px, so that a narrow plot
    // still has three.
    let x_axis = egui_plot::AxisHints::new_x().label(x).formatter(by_step).label_spacing(12.0..=20.0);
    value_axis(plot.x_grid_spacer(four_steps).custom_x_axes(vec![x_axis]), x, y, |v| v)
}

/// [`axes`] over a log10 x axis (the spectrum's frequency): egui_plot's decade grid, each
/// decade labelled by `format` where a narrow plot has room for it (24 px), and the read-out in
/// the axis's own unit (10^x).
pub(super) fn axes_log_x<'a>(
    plot: Plot<'a>,
    x: &str,
    y: &str,
    format: fn(egui_plot::GridMark, &std::ops::RangeInclusive<f64>) -> String,
) -> Plot<'a> {
    let x_axis = egui_plot::AxisHints::new_x().label(x).formatter(format).label_spacing(24.0..=40.0);
    value_axis(plot.custom_x_axes(vec![x_axis]), x, y, |v| 10f64.powf(v))
}

/// The value axis (y) of [`axes`] and [`axes_log_x`] and the hover read-out, its x shown as
/// `x_value` of the plot's coordinate.
fn value_axis<'a>(plot: Plot<'a>, x: &str, y: &str, x_value: fn(f64) -> f64) -> Plot<'a> {
    let (xn, yn) = (x.to_string(), y.to_string());
    let y_axis = egui_plot::AxisHints::new_y().label(y).formatter(by_step);
    plot.custom_y_axes(vec![y_axis]).y_grid_spacer(four_steps).label_formatter(move |at| {
        let (name, p) = match at {
            egui_plot::HoverPosition::NearDataPoint { plot_name, position, .. } => (*plot_name, *position),
            egui_plot::HoverPosition::Elsewhere { position } => ("", *position),
        };
        let head = if name.is_empty() { String::new() } else { format!("{name}\n") };
        Some(format!("{head}{xn} = {}\n{yn} = {}", readout(x_value(p.x)), readout(p.y)))
    })
}

/// A tick label with as many decimals as its step needs (0.05 steps read 0.05, 0.10, not 0.1
/// twice), and no "-0".
fn by_step(mark: egui_plot::GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    let decimals = (-mark.step_size.log10().floor()).clamp(0.0, 8.0) as usize;
    let v = if mark.value.abs() < 0.5 * mark.step_size { 0.0 } else { mark.value };
    format!("{v:.decimals$}")
}

/// A value for the hover read-out: four significant digits.
fn readout(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 8) as usize;
    format!("{v:.digits$}")
}

/// Grid marks for `input`: a 1-2-5 step giving at least four steps across the visible range,
/// with minor marks a fifth of it (egui_plot's own spacer can leave two labels on a short
/// axis, or one after an ε edit rescales it).
fn four_steps(input: egui_plot::GridInput) -> Vec<egui_plot::GridMark> {
    let (lo, hi) = input.bounds;
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) {
        return Vec::new();
    }
    // At least four steps, but never closer than a tick label needs (17 px): egui_plot hides
    // labels closer than their own size, so a short plot takes fewer, larger steps.
    // (`base_step_size` is the value of egui_plot's 8 px minimum grid spacing.)
    let legible = input.base_step_size * LABEL_PX / 8.0;
    let step = nice(span / 4.0, false).max(nice(legible, true));
    let mut marks = Vec::new();
    for (size, n_max) in [(step, 64.0), (step / 5.0, 320.0)] {
        if span / size > n_max {
            continue;
        }
        let mut k = (lo / size).ceil();
        while k * size <= hi {
            marks.push(egui_plot::GridMark { value: k * size, step_size: size });
            k += 1.0;
        }
    }
    marks
}

/// The least room (px) between two tick labels.
const LABEL_PX: f64 = 17.0;

/// The 1-2-5 step nearest `x`: the largest at or below it, or with `up` the smallest at or
/// above it.
fn nice(x: f64, up: bool) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 0.0;
    }
    let decade = 10f64.powf(x.log10().floor());
    let steps = [1.0, 2.0, 5.0, 10.0].map(|m| m * decade);
    let found = if up {
        steps.into_iter().find(|s| *s >= x * (1.0 - 1e-12))
    } else {
        steps.into_iter().rfind(|s| *s <= x * (1.0 + 1e-12))
    };
    found.unwrap_or(decade)
}

/// The unit of channel `c`'s error e: m for z, rad for the attitude channels.
pub(super) fn e_unit(c: crate::sim::channels::Channel) -> &'static str {
    if c == crate::sim::channels::Channel::Z { "m" } else { "rad" }
}

/// The unit of channel `c`'s virtual input u: N for z, N·m for the attitude channels.
pub(super) fn u_unit(c: crate::sim::channels::Channel) -> &'static str {
    if c == crate::sim::channels::Channel::Z { "N" } else { "N·m" }
}

/// The time axis's name.
pub(super) const T_AXIS: &str = "t (s)";

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(lo: f64, hi: f64) -> Vec<String> {
        let input = egui_plot::GridInput { bounds: (lo, hi), base_step_size: (hi - lo) / 100.0 };
        let marks = four_steps(input);
        let major = marks.iter().map(|m| m.step_size).fold(0.0, f64::max);
        marks.into_iter().filter(|m| m.step_size == major).map(|m| by_step(m, &(lo..=hi))).collect()
    }

    #[test]
    fn every_range_gets_at_least_three_distinct_tick_labels() {
        // Short and long, centred and not, the 0.05 band after an ε edit, a 1e-4 δ, 60 s.
        for (lo, hi) in
            [(-0.125, 0.125), (-1e-4, 1e-4), (0.0, 0.852), (4.0, 24.0), (-48.0, 0.5), (2.97, 3.0), (0.0, 60.0)]
        {
            let l = labels(lo, hi);
            assert!(l.len() >= 3, "{lo}..{hi}: {l:?}");
            let mut unique = l.clone();
            unique.dedup();
            assert_eq!(unique.len(), l.len(), "{lo}..{hi}: repeated labels {l:?}");
            assert!(
                !l.iter()
                    .any(|s| s == "-0" || s.starts_with("-0.0") && s.trim_start_matches(['-', '0', '.']).is_empty())
            );
        }
        assert_eq!(labels(-0.125, 0.125), ["-0.10", "-0.05", "0.00", "0.05", "0.10"]);
        assert!(four_steps(egui_plot::GridInput { bounds: (1.0, 1.0), base_step_size: 0.0 }).is_empty());
        // A short plot (0.25 over 60 px: 8 px is 0.033) takes steps a label fits between.
        let short = four_steps(egui_plot::GridInput { bounds: (-0.125, 0.125), base_step_size: 0.25 * 8.0 / 60.0 });
        let major = short.iter().map(|m| m.step_size).fold(0.0, f64::max);
        assert_eq!(major, 0.1, "{short:?}");
        assert_eq!((nice(0.35, false), nice(0.35, true), nice(0.2, true)), (0.2, 0.5, 0.2));
    }

    #[test]
    fn the_read_out_keeps_four_significant_digits() {
        assert_eq!(readout(-0.049149), "-0.04915");
        assert_eq!(readout(37.2691), "37.27");
        assert_eq!(readout(12345.6), "12346");
        assert_eq!(readout(0.0), "0");
    }
}
