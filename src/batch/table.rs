//! Tables shaped like the paper's Tables 3 and 4 (index × method rows, x y z φ θ ψ columns),
//! then chattering, t̄ and breaches; as aligned plain text or as Markdown.

use super::format::{exact, sig4};
use super::run::RunOutcome;
use crate::sim::channels::{Channel, Output, Outputs};
use crate::sim::metrics::ErrorIndices;
use crate::sim::scenario::{Mode, Scenario};

/// Plain text (aligned columns) or Markdown (pipes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Aligned columns for a terminal.
    Plain,
    /// GitHub-flavoured Markdown tables.
    Markdown,
}

fn render(style: Style, head: &[String], rows: &[Vec<String>]) -> String {
    let mut out = String::new();
    match style {
        Style::Markdown => {
            out.push_str(&format!("| {} |\n", head.join(" | ")));
            out.push_str(&format!("|{}\n", head.iter().map(|_| " --- |").collect::<String>()));
            for r in rows {
                out.push_str(&format!("| {} |\n", r.join(" | ")));
            }
        }
        Style::Plain => {
            let mut w: Vec<usize> = head.iter().map(|h| h.chars().count()).collect();
            for r in rows {
                for (i, c) in r.iter().enumerate() {
                    w[i] = w[i].max(c.chars().count());
                }
            }
            let line = |cells: &[String]| {
                let parts: Vec<String> =
                    cells.iter().enumerate().map(|(i, c)| format!("{c:<width$}", width = w[i])).collect();
                format!("{}\n", parts.join("  ").trim_end())
            };
            out.push_str(&line(head));
            out.push_str(&line(&w.iter().map(|&n| "-".repeat(n)).collect::<Vec<_>>()));
            for r in rows {
                out.push_str(&line(r));
            }
        }
    }
    out
}

fn method_label(o: &RunOutcome) -> String {
    match o.report.lost_control {
        Some(l) => format!("{} (lost at {:.2} s)", o.name(), l.t_fail_s),
        None => o.name(),
    }
}

fn index_rows(runs: &[RunOutcome], pick: impl Fn(&RunOutcome) -> Outputs<ErrorIndices>) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    type Pick = fn(&ErrorIndices) -> f64;
    let kinds: [(&str, Pick); 3] = [("ISE", |i| i.ise), ("IAE", |i| i.iae), ("ITAE", |i| i.itae)];
    for (name, f) in kinds {
        for o in runs {
            let ix = pick(o);
            let mut r = vec![name.to_string(), method_label(o)];
            r.extend(Output::ALL.iter().map(|&out| sig4(f(ix.get(out)))));
            rows.push(r);
        }
    }
    rows
}

fn heading(style: Style, text: &str) -> String {
    match style {
        Style::Markdown => format!("\n### {text}\n\n"),
        Style::Plain => format!("\n{text}\n\n"),
    }
}

/// The full comparison of `runs` on scenario `s`: indices over the run and after the fault,
/// chattering, t̄ and breaches.
pub fn comparison(style: Style, s: &Scenario, runs: &[RunOutcome]) -> String {
    let scenario =
        format!("{} ({} mode, {} site, h = {} s, T = {} s)", s.name, s.mode.name(), s.site.name(), s.h_s, s.duration_s);
    let mut out = String::new();
    let idx_head: Vec<String> =
        ["index", "method", "x", "y", "z", "phi", "theta", "psi"].iter().map(|s| s.to_string()).collect();
    out.push_str(&heading(style, &format!("Performance indices, {scenario} (whole run)")));
    out.push_str(&render(style, &idx_head, &index_rows(runs, |o| o.report.indices)));
    let lost = runs.iter().any(|o| o.report.lost_control.is_some());
    if lost {
        out.push_str(
            "\nA run marked \"lost at t\" is integrated only up to t (spec §12.7): its indices cover a \
             shorter time and are not comparable with those of complete runs.\n",
        );
    }
    if s.mode == Mode::Attitude {
        out.push_str(
            "\nIn attitude mode x and y are not controlled (spec §1, [R-16]): their indices measure \
             the drift from the reference.\n",
        );
    }
    if let Some(tf) = runs.first().and_then(|o| o.report.fault_time_s) {
        out.push_str(&heading(style, &format!("Performance indices after the fault (t >= {} s)", exact(tf))));
        out.push_str(&render(style, &idx_head, &index_rows(runs, |o| o.report.post_fault_indices)));
    }

    out.push_str(&heading(
        style,
        "Chattering per second of flight (TV = total variation of each input, of the rotor speeds and of \
         each sliding variable s; HF-RMS = RMS of the input above 10 Hz)",
    ));
    let mut head = vec!["method".to_string()];
    head.extend(Channel::ALL.iter().map(|c| format!("TV(u_{})/s", c.name())));
    head.push("TV(Omega)/s".to_string());
    head.extend(Channel::ALL.iter().map(|c| format!("HF-RMS(u_{})", c.name())));
    head.extend(Channel::ALL.iter().map(|c| format!("TV(s_{})/s", c.name())));
    let rows: Vec<Vec<String>> = runs
        .iter()
        .map(|o| {
            let c = &o.report.chattering;
            let mut r = vec![method_label(o)];
            let per_s = 1.0 / o.report.flown_s.max(f64::MIN_POSITIVE);
            r.extend(c.tv_u_per_s.to_array().iter().map(|&v| sig4(v)));
            r.push(sig4(c.tv_omega * per_s));
            r.extend(c.hf_rms_u.to_array().iter().map(|&v| sig4(v)));
            let surface = o.report.controller.has_surface();
            r.extend(c.tv_surface.to_array().iter().map(|&v| if surface { sig4(v * per_s) } else { "-".to_string() }));
            r
        })
        .collect();
    out.push_str(&render(style, &head, &rows));

    out.push_str(
        "\nThe sliding variable s is the one each method switches on (δ for ABFTSMC and FTSMC, σ for \
         ABTSMC, s for ASMC): compare TV(s) within a method family, not across.\n",
    );

    out.push_str(&heading(style, "Barrier: t-bar (s) and breaches per channel; status"));
    let mut head = vec!["method".to_string()];
    head.extend(Channel::ALL.iter().map(|c| format!("t_bar {}", c.name())));
    head.extend(Channel::ALL.iter().map(|c| format!("breaches {}", c.name())));
    head.extend(["max Omega (rad/s)".to_string(), "status".to_string()]);
    let rows: Vec<Vec<String>> = runs
        .iter()
        .map(|o| {
            let r = &o.report;
            let mut row = vec![o.name()];
            row.extend(r.t_bar_s.to_array().iter().map(|t| t.map_or("-".to_string(), |v| format!("{v:.4}"))));
            if r.controller.has_barrier() {
                row.extend(r.breaches.to_array().iter().map(|b| b.to_string()));
            } else {
                row.extend(std::iter::repeat_n("-".to_string(), 4));
            }
            row.push(sig4(r.max_rotor_speed_radps));
            row.push(match r.lost_control {
                Some(l) => format!("lost control at {:.4} s: {}", l.t_fail_s, l.reason),
                None => "ok".to_string(),
            });
            row
        })
        .collect();
    out.push_str(&render(style, &head, &rows));
    if s.mode == Mode::Position {
        out.push_str(
            "\nIn position mode t-bar is 0 on phi and theta by construction: the command filter starts at \
             the initial attitude (spec §12.15); compare t-bar with the paper in attitude mode.\n",
        );
    }
    out
}
