//! The reproduction's tables: shaped like the paper's Tables 3 and 4 (one table per index, a
//! row per method, our number beside the paper's), chattering, t̄ and breaches, as Markdown and
//! as CSV, and the claims checked against our numbers.

use std::fmt::Write;

use crate::batch::format::sig4;
use crate::sim::channels::{Channel, Output};
use crate::sim::control::ControllerKind;
use crate::sim::metrics::ErrorIndices;

use super::paper::{self, PaperRow};
use super::runs::{Profile, Run};

/// The paper's four methods, in its table order.
pub const PAPER_METHODS: [ControllerKind; 4] =
    [ControllerKind::Asmc, ControllerKind::Ftsmc, ControllerKind::Abtsmc, ControllerKind::Abftsmc];

/// The three indices, with their names and how to read them from ours and the paper's.
type Index = (&'static str, fn(&ErrorIndices) -> f64, fn(&PaperRow) -> [f64; 6]);

const INDICES: [Index; 3] =
    [("ISE", |i| i.ise, |r| r.ise), ("IAE", |i| i.iae, |r| r.iae), ("ITAE", |i| i.itae, |r| r.itae)];

const OUTPUT_HEADS: [&str; 6] = ["x", "y", "z", "φ", "θ", "ψ"];

/// The runs of one scenario and profile of the six built-ins, in `ControllerKind::ALL` order
/// (a registered law, `stsmc`, is never in the paper's tables: see [`registered`]).
pub fn group(runs: &[Run], n: u8, profile: Profile) -> Vec<&Run> {
    let mut g: Vec<&Run> = runs
        .iter()
        .filter(|r| r.scenario == n && r.profile == profile && ControllerKind::ALL.contains(&r.method))
        .collect();
    g.sort_by_key(|r| ControllerKind::ALL.iter().position(|k| *k == r.method));
    g
}

/// The runs of one scenario and profile of the registered laws (the chattering table's extra
/// rows).
pub fn registered(runs: &[Run], n: u8, profile: Profile) -> Vec<&Run> {
    runs.iter().filter(|r| r.scenario == n && r.profile == profile && r.method.spec().is_some()).collect()
}

/// One of our numbers in a table: four significant digits, but never fewer digits than its
/// integer part has (70834.2 reads 70834, not 70830), up to 1e9; beyond, exponent notation.
pub fn ours(v: f64) -> String {
    if v.is_finite() && (1e3..1e9).contains(&v.abs()) { format!("{v:.0}") } else { sig4(v) }
}

/// Whether output `o`'s column is meaningful in `profile`: in the paper-literal profile
/// (attitude mode) x and y are not controlled and drift (spec §10.3).
fn controlled(profile: Profile, o: Output) -> bool {
    !(profile == Profile::PaperLiteral && matches!(o, Output::X | Output::Y))
}

fn method_cell(r: &Run) -> String {
    let name =
        if r.method == ControllerKind::Abftsmc { "abftsmc (proposed)".to_string() } else { r.method.to_string() };
    match r.report.lost_control {
        Some(l) => format!("{name}, lost at {:.2} s", l.t_fail_s),
        None => name,
    }
}

/// The three index tables of one scenario and profile, ours (paper).
pub fn index_tables(out: &mut String, runs: &[Run], n: u8, profile: Profile) {
    let g = group(runs, n, profile);
    let _ = writeln!(
        out,
        "\nThe paper's numbers are in brackets, verbatim; ours have four significant digits (every \
         digit of their integer part), unrounded in indices.csv. The lowest of each column among \
         the methods that kept control is in bold. A method marked `lost at t` has indices over \
         [0, t] only: do not compare its row with the others.{}",
        if profile == Profile::PaperLiteral {
            " In this profile x and y are not controlled (attitude mode): their cells read n/a."
        } else {
            ""
        }
    );
    if let Some(r) = g.iter().find(|r| r.report.lost_control.is_none())
        && (r.report.flown_s - 60.0).abs() > 1e-6
    {
        let _ = writeln!(out, "\n**These runs are {} s long; the paper's are 60 s.**", r.report.flown_s);
    }
    for (name, index, theirs) in INDICES {
        let _ = writeln!(out, "\n{name}, ours (paper's Table {}):\n", n + 2);
        let _ = writeln!(out, "| method | {} |", OUTPUT_HEADS.join(" | "));
        let _ = writeln!(out, "| --- |{}", " ---: |".repeat(6));
        // The lowest of each column among the methods that kept control.
        let best = Output::ALL.map(|o| {
            g.iter()
                .filter(|r| r.report.lost_control.is_none())
                .map(|r| index(r.report.indices.get(o)))
                .fold(f64::INFINITY, f64::min)
        });
        for r in &g {
            let p = paper::row(n, r.method);
            let cells: Vec<String> = Output::ALL
                .iter()
                .enumerate()
                .map(|(i, o)| {
                    let x = index(r.report.indices.get(*o));
                    let v = if !controlled(profile, *o) {
                        "n/a (uncontrolled)".to_string()
                    } else if x == best[i] && r.report.lost_control.is_none() {
                        format!("**{}**", ours(x))
                    } else {
                        ours(x)
                    };
                    match p {
                        Some(p) => format!("{v} ({})", theirs(p)[i]),
                        None => v,
                    }
                })
                .collect();
            let _ = writeln!(out, "| {} | {} |", method_cell(r), cells.join(" | "));
        }
    }
}

/// Chattering (TV of u per second), t̄ and breaches of one scenario and profile.
pub fn chattering_table(out: &mut String, runs: &[Run], n: u8, profile: Profile) {
    let _ = writeln!(
        out,
        "\nChattering TV(u)/s per channel, t̄ (s) per channel (paper: z 0.865, φ 2.1, θ 1.4, ψ 1.38), barrier breaches:\n"
    );
    let _ = writeln!(out, "| method | TV u_z | TV u_φ | TV u_θ | TV u_ψ | t̄ z | t̄ φ | t̄ θ | t̄ ψ | breaches |");
    let _ = writeln!(out, "| --- |{}", " ---: |".repeat(9));
    for r in group(runs, n, profile).into_iter().chain(registered(runs, n, profile)) {
        let tv = Channel::ALL.map(|c| ours(*r.report.chattering.tv_u_per_s.get(c)));
        let tb = Channel::ALL.map(|c| r.report.t_bar_s.get(c).map_or("–".into(), |t| format!("{t:.3}")));
        let breaches: u64 = Channel::ALL.iter().map(|c| *r.report.breaches.get(*c)).sum();
        let b = if r.method.has_barrier() { breaches.to_string() } else { "–".into() };
        let name =
            if r.method.spec().is_some() { format!("{} (not in the paper)", method_cell(r)) } else { method_cell(r) };
        let _ = writeln!(out, "| {name} | {} | {} | {b} |", tv.join(" | "), tb.join(" | "));
    }
}

/// `indices.csv`: one row per scenario, profile, method, index, window (`whole`, the paper's,
/// with its number beside ours; `post_fault`, over [t_f, T]) and output.
pub fn indices_csv(runs: &[Run]) -> String {
    let mut out = String::from("scenario,profile,method,lost_at_s,index,window,output,ours,paper\n");
    // The paper's methods and quadlab's two references; a registered law is not in these tables.
    for r in runs.iter().filter(|r| ControllerKind::ALL.contains(&r.method)) {
        let lost = r.report.lost_control.map_or(String::new(), |l| format!("{}", l.t_fail_s));
        for (window, indices) in [("whole", &r.report.indices), ("post_fault", &r.report.post_fault_indices)] {
            for (name, ours, theirs) in INDICES {
                for (i, o) in Output::ALL.iter().enumerate() {
                    let p = match paper::row(r.scenario, r.method) {
                        Some(p) if window == "whole" => format!("{}", theirs(p)[i]),
                        _ => String::new(),
                    };
                    let _ = writeln!(
                        out,
                        "{},{},{},{lost},{name},{window},{},{},{p}",
                        r.scenario,
                        r.profile.slug(),
                        r.method,
                        o.name(),
                        ours(indices.get(*o))
                    );
                }
            }
        }
    }
    out
}

/// `chattering.csv`: one row per scenario, profile, method and channel.
pub fn chattering_csv(runs: &[Run]) -> String {
    let mut out = String::from("scenario,profile,method,channel,tv_u_per_s,hf_rms_u,t_bar_s,breaches\n");
    for r in runs {
        for c in Channel::ALL {
            let t_bar = r.report.t_bar_s.get(c).map_or(String::new(), |t| format!("{t}"));
            let _ = writeln!(
                out,
                "{},{},{},{},{},{},{t_bar},{}",
                r.scenario,
                r.profile.slug(),
                r.method,
                c.name(),
                r.report.chattering.tv_u_per_s.get(c),
                r.report.chattering.hf_rms_u.get(c),
                r.report.breaches.get(c)
            );
        }
    }
    out
}

/// In how many of the 18 cells of a table (3 indices × 6 outputs) the proposed method is the
/// lowest of the paper's four methods, and how many cells could be compared (a method that lost
/// control is left out of the comparison).
pub fn proposed_lowest(runs: &[Run], n: u8, profile: Profile) -> (usize, usize) {
    let g = group(runs, n, profile);
    // A run that lost control has indices over [0, t_fail] only: it is not compared (nor is a
    // table whose comparators all lost control).
    let flew: Vec<&&Run> =
        g.iter().filter(|r| PAPER_METHODS.contains(&r.method) && r.report.lost_control.is_none()).collect();
    let Some(proposed) = flew.iter().find(|r| r.method == ControllerKind::Abftsmc) else { return (0, 0) };
    let others: Vec<&&&Run> = flew.iter().filter(|r| r.method != ControllerKind::Abftsmc).collect();
    if others.is_empty() {
        return (0, 0);
    }
    let mut lowest = 0;
    let mut cells = 0;
    for (_, ours, _) in INDICES {
        for o in Output::ALL {
            cells += 1;
            let mine = ours(proposed.report.indices.get(o));
            // A tie counts as lowest (the analysis credits every method in a tie).
            if others.iter().all(|r| mine <= ours(r.report.indices.get(o))) {
                lowest += 1;
            }
        }
    }
    (lowest, cells)
}

/// TV(u)/s of ABFTSMC-sign over ABFTSMC (tanh), per channel.
pub fn tanh_gain(runs: &[Run], n: u8, profile: Profile) -> Option<[f64; 4]> {
    let g = group(runs, n, profile);
    let tv = |k: ControllerKind| g.iter().find(|r| r.method == k).map(|r| r.report.chattering.tv_u_per_s);
    let (sign, tanh) = (tv(ControllerKind::AbftsmcSign)?, tv(ControllerKind::Abftsmc)?);
    Some(Channel::ALL.map(|c| sign.get(c) / tanh.get(c).max(1e-300)))
}

#[cfg(test)]
mod tests {
    #[test]
    fn our_numbers_keep_every_digit_of_their_integer_part() {
        assert_eq!(super::ours(70834.2), "70834");
        assert_eq!(super::ours(11045.0), "11045");
        assert_eq!(super::ours(2.01836), "2.018");
        assert_eq!(super::ours(3.786e-5), super::sig4(3.786e-5));
        assert_eq!(super::ours(6.0e9), super::sig4(6.0e9), "beyond 1e9: exponent notation");
    }
}
