//! The spectrum tab: log-log power spectra of u per channel and of Ω per rotor, from each
//! vehicle's full-rate samples ([`crate::view::spectrum::FullRate`], cached there).

use egui::Ui;
use egui_plot::{GridMark, Line, Plot, PlotPoints, PlotUi};

use super::{LABEL_H, Look, PlotVehicle, labels, plot_columns, rotors_chosen, show_plot};
use crate::sim::channels::Channel;
use crate::view::history::MAX_POINTS;
use crate::view::spectrum::{SEGMENT, Spectra};

/// Log-log power spectra. Sign switching shows as the high-frequency energy that a tanh
/// vehicle lacks. Overlaid: four plots, u per channel or (chosen over them) Ω per rotor, each
/// overlaying the vehicles, thinned to their peaks. Alone: two plots, u of the four channels
/// and Ω of the four rotors, every bin drawn.
pub(super) fn spectrum_ui(ui: &mut Ui, look: Look, vehicles: &[PlotVehicle<'_>], height: f32) {
    let ready: Vec<(&PlotVehicle<'_>, Spectra)> =
        vehicles.iter().filter(|v| v.spectrum.len() >= SEGMENT).map(|v| (v, v.spectrum.spectra())).collect();
    if ready.is_empty() {
        ui.label("the spectrum needs 0.4 s of flight at the control rate");
        return;
    }
    if look.alone {
        let what = [
            "power spectrum of u, log10 vs frequency (Hz), latest 1.6 s",
            "power spectrum of the rotor speeds Ω, log10 vs frequency (Hz)",
        ];
        plot_columns(ui, "spectrum-alone", 2, |col, i| {
            let (id, rotors) = [("spectrum-u", false), ("spectrum-omega", true)][i];
            let plot = look.with_legend(Plot::new(id).height(height - LABEL_H));
            let plot = super::axes_log_x(plot, "frequency (Hz)", "log10 power", log_axis);
            look.title(col, what[i].to_string());
            show_plot(col, plot, |p| {
                for j in 0..4 {
                    spectrum_line(p, look, &ready, j, rotors);
                }
            });
        });
        return;
    }
    let waiting = labels(vehicles, |v| v.spectrum.len() < SEGMENT);
    let waiting = if waiting.is_empty() { waiting } else { format!(" · not yet: {waiting}") };
    let rotors = rotors_chosen(
        ui,
        "spectrum-view",
        &format!("power spectrum of u per channel, log10 vs frequency (Hz), latest 1.6 s{waiting}"),
        &format!("power spectrum of the rotor speeds Ω, log10 vs frequency (Hz), latest 1.6 s{waiting}"),
    );
    let height = height - 2.0 * LABEL_H - 4.0;
    plot_columns(ui, "spectrum", 4, |col, j| {
        let c = Channel::ALL[j];
        let (what, id) = if rotors {
            (format!("Ω{}", j + 1), format!("spectrum-omega-{}", j + 1))
        } else {
            (format!("u {}", c.name()), format!("spectrum-u-{}", c.name()))
        };
        look.title(col, what);
        let plot = super::axes_log_x(look.plot(id, height), "frequency (Hz)", "log10 power", log_axis);
        show_plot(col, plot, |p| {
            spectrum_line(p, look, &ready, j, rotors);
        });
    });
}

/// The spectrum of u on channel `j` (or, with `rotors`, of Ω on rotor `j + 1`) of each vehicle
/// in `ready`, the primary one last: alone every bin, overlaid thinned to its peaks.
fn spectrum_line(p: &mut PlotUi<'_>, look: Look, ready: &[(&PlotVehicle<'_>, Spectra)], j: usize, rotors: bool) {
    for (v, (u, omega)) in ready.iter().rev() {
        let (s, name) =
            if rotors { (&omega[j], format!("Ω{}", j + 1)) } else { (&u[j], format!("u {}", Channel::ALL[j].name())) };
        let points = if look.alone { log_all(s) } else { log_peaks(s, MAX_POINTS) };
        p.line(Line::new(look.name(v, || name), PlotPoints::from(points)).color(look.colour(v, j)));
    }
}

/// The frequency of a log10 axis mark, in Hz.
fn log_axis(v: GridMark, _: &std::ops::RangeInclusive<f64>) -> String {
    let f = 10f64.powf(v.value);
    if f >= 10.0 { format!("{f:.0}") } else { format!("{f:.1}") }
}

/// The spectrum `s` (f, power) on log10 axes, every point of positive power.
fn log_all(s: &[[f64; 2]]) -> Vec<[f64; 2]> {
    s.iter().filter(|p| p[1] > 0.0).map(|p| [p[0].log10(), p[1].log10()]).collect()
}

/// The spectrum `s` (f, power) on log10 axes in at most about `max` points: the
/// log-frequency range cut into `max` equal bins, each kept as its highest point, so a
/// chattering peak stays however densely the top decades are thinned.
fn log_peaks(s: &[[f64; 2]], max: usize) -> Vec<[f64; 2]> {
    let log: Vec<[f64; 2]> =
        s.iter().filter(|p| p[0] > 0.0 && p[1] > 0.0).map(|p| [p[0].log10(), p[1].log10()]).collect();
    let max = max.max(1);
    if log.len() <= max {
        return log;
    }
    let (x0, x1) = (log[0][0], log[log.len() - 1][0]);
    let width = (x1 - x0) / max as f64;
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(max + 1);
    let mut bin = None;
    for p in log {
        let b = ((p[0] - x0) / width).floor() as i64;
        match out.last_mut() {
            Some(q) if bin == Some(b) => {
                if p[1] > q[1] {
                    *q = p;
                }
            }
            _ => {
                out.push(p);
                bin = Some(b);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_thinned_spectrum_keeps_its_peak_within_the_point_budget() {
        // 2048 bins from 2.44 Hz to 5 kHz, a peak at bin 1500.
        let s: Vec<[f64; 2]> =
            (1..=2048).map(|k| [k as f64 * 2.44, if k == 1500 { 1e3 } else { 1e-3 / k as f64 }]).collect();
        let thin = log_peaks(&s, MAX_POINTS);
        assert!(thin.len() <= MAX_POINTS + 1, "{} points", thin.len());
        assert!(thin.iter().any(|p| p == &[(1500.0 * 2.44f64).log10(), 3.0]), "the peak went");
        assert!(thin.windows(2).all(|w| w[0][0] < w[1][0]));
        // Short spectra are only put on log axes.
        assert_eq!(log_peaks(&s[..10], MAX_POINTS).len(), 10);
    }
}
