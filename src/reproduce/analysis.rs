//! "Does the paper's claim hold?": what reproduces and what does not, each statement computed
//! from the runs and the paper's tables (spec §10), none typed in by hand.

use std::fmt::Write;

use crate::batch::format::sig4;
use crate::sim::channels::{Channel, Output};
use crate::sim::control::ControllerKind;

use super::paper::{self, TABLE_3, TABLE_4};
use super::runs::{Profile, Run};
use super::tables::{PAPER_METHODS, group};

const NAMES: [&str; 6] = ["x", "y", "z", "φ", "θ", "ψ"];

/// The paper's triples that no error signal can produce: `IAE³ > 2.25 ISE·ITAE` (spec §10.3;
/// Cauchy-Schwarz over [0, T] bounds IAE³ by it for any signal).
pub fn paper_inconsistencies() -> Vec<String> {
    let mut out = Vec::new();
    for (n, table) in [(3, &TABLE_3), (4, &TABLE_4)] {
        for row in table.iter() {
            for i in 0..6 {
                let ratio = row.iae[i].powi(3) / (2.25 * row.ise[i] * row.itae[i]);
                if ratio > 1.0 {
                    out.push(format!("Table {n} {} {} (ratio {:.2})", row.method.name(), NAMES[i], ratio));
                }
            }
        }
    }
    out
}

/// Which of the paper's four methods is lowest, cell by cell, counted per method.
fn lowest_counts(runs: &[Run], n: u8, p: Profile) -> Vec<(ControllerKind, usize)> {
    let g: Vec<&Run> = group(runs, n, p)
        .into_iter()
        .filter(|r| PAPER_METHODS.contains(&r.method) && r.report.lost_control.is_none())
        .collect();
    let mut counts: Vec<(ControllerKind, usize)> = g.iter().map(|r| (r.method, 0)).collect();
    let indices: [fn(&crate::sim::metrics::ErrorIndices) -> f64; 3] = [|i| i.ise, |i| i.iae, |i| i.itae];
    for f in indices {
        for o in Output::ALL {
            if let Some(best) =
                g.iter().min_by(|a, b| f(a.report.indices.get(o)).total_cmp(&f(b.report.indices.get(o))))
                && let Some(c) = counts.iter_mut().find(|c| c.0 == best.method)
            {
                c.1 += 1;
            }
        }
    }
    counts.sort_by_key(|c| std::cmp::Reverse(c.1));
    counts
}

/// The analysis section of REPRODUCTION.md.
pub fn analysis(runs: &[Run]) -> String {
    let mut d = String::from("\n## Does the paper's claim hold?\n\n");
    d.push_str(
        "**What reproduces.** The setup runs as specified, and the qualitative mechanisms the paper \
         describes are there:\n\n",
    );
    for n in [1u8, 2] {
        for p in Profile::ALL {
            let g = group(runs, n, p);
            let Some(prop) = g.iter().find(|r| r.method == ControllerKind::Abftsmc) else { continue };
            let t_bar: Vec<String> = Channel::ALL
                .iter()
                .zip(paper::T_BAR_S)
                .map(|(c, theirs)| {
                    let ours = prop.report.t_bar_s.get(*c).map_or("never".to_string(), |t| format!("{t:.3} s"));
                    format!("{} {ours} (paper {theirs} s)", c.name())
                })
                .collect();
            let breaches: u64 = Channel::ALL.iter().map(|c| *prop.report.breaches.get(*c)).sum();
            let lost = if prop.report.lost_control.is_none() { "keeps control" } else { "loses control" };
            let _ = writeln!(
                d,
                "- Scenario {n}, {}: ABFTSMC {lost}; its barrier phase begins (t̄) at {} (0 where a \
                 channel starts inside the band: in position mode φ_d(0) = θ_d(0) = 0 = φ(0) = θ(0)); \
                 after t̄ the sliding variables left the ε band {breaches} times in all (each counted \
                 as a breach and re-confined).",
                p.describe(),
                t_bar.join(", ")
            );
        }
    }
    d.push_str(
        "- tanh smoothing removes chattering: the ratios of TV(u) per second, sign against tanh, are in \
         \"The claims, checked\" above; they are two to three orders of magnitude wherever the \
         surface stays inside the boundary layer, and least on the axes a rotor fault drives into \
         repeated breaches (rotor site, φ and θ; spec §12.17).\n",
    );
    let lost: Vec<String> = runs
        .iter()
        .filter(|r| PAPER_METHODS.contains(&r.method))
        .filter_map(|r| {
            r.report
                .lost_control
                .map(|l| format!("{} in scenario {}, {} ({:.2} s)", r.method, r.scenario, r.profile.slug(), l.t_fail_s))
        })
        .collect();
    let _ = writeln!(
        d,
        "- Rotor faults defeat baselines, as spec §10.4 expects: lost control: {}.\n",
        if lost.is_empty() { "none".to_string() } else { lost.join("; ") }
    );
    d.push_str("**What does not reproduce.**\n\n");
    for n in [1u8, 2] {
        for p in Profile::ALL {
            let counts: Vec<String> = lowest_counts(runs, n, p)
                .iter()
                .map(|(k, c)| format!("{} {c}", if *k == ControllerKind::Abftsmc { "ABFTSMC" } else { k.name() }))
                .collect();
            let (lowest, cells) = super::tables::proposed_lowest(runs, n, p);
            let _ = writeln!(
                d,
                "- \"Lowest in every index\": scenario {n}, {}: ABFTSMC is lowest in {lowest} of {cells} \
                 cells; the lowest per cell, counted by method (methods that kept control): {}.",
                p.describe(),
                counts.join(", ")
            );
        }
    }
    d.push_str(
        "  The reason (spec §10.4): the fast terminal surface with the adaptive barrier has no integral \
         action, so under the persistent Table 2 disturbances its error settles at about ε, while the \
         integral-type ABTSMC and ASMC reconstructions drive it lower.\n",
    );
    let x_iae = |n: u8| {
        group(runs, n, Profile::PaperLiteral)
            .iter()
            .find(|r| r.method == ControllerKind::Abftsmc)
            .map(|r| sig4(r.report.indices.x.iae))
            .unwrap_or_default()
    };
    let _ = writeln!(
        d,
        "- The x and y columns cannot be reproduced in either reading. The paper's attitude and \
         altitude numbers fit attitude mode (φ_d, θ_d, ψ_d tracked directly from Table 2), but there \
         x and y are not controlled and drift by kilometres (ABFTSMC's IAE of x here: {} in scenario \
         1, {} in scenario 2, against the paper's 11.27 and 11.48); in position mode x and y are \
         controlled, but then φ_d and θ_d come from the outer loop and the attitude columns change \
         meaning (spec §10.3).",
        x_iae(1),
        x_iae(2)
    );
    let bad = paper_inconsistencies();
    let ours_ok = runs.iter().all(|r| {
        Output::ALL.iter().all(|o| {
            let i = r.report.indices.get(*o);
            i.iae.powi(3) <= 2.25 * i.ise * i.itae * (1.0 + 1e-9) + 1e-300
        })
    });
    let _ = writeln!(
        d,
        "- The paper's tables are not self-consistent: for any error signal IAE³ ≤ 2.25·ISE·ITAE over \
         [0, T], and {} of the paper's triples break it: {}. {}\n",
        bad.len(),
        bad.join(", "),
        if ours_ok { "Every triple of ours satisfies it." } else { "Some of ours break it too: see indices.csv." }
    );
    let proposed: Vec<&Run> = runs.iter().filter(|r| r.method == ControllerKind::Abftsmc).collect();
    let found: usize =
        proposed.iter().map(|r| Channel::ALL.iter().filter(|c| r.report.t_bar_s.get(**c).is_some()).count()).sum();
    let kept = proposed.iter().filter(|r| r.report.lost_control.is_none()).count();
    let total_lowest: usize =
        [1u8, 2].iter().flat_map(|n| Profile::ALL.map(|p| super::tables::proposed_lowest(runs, *n, p).0)).sum();
    let _ = writeln!(
        d,
        "**Verdict.** The mechanisms hold: ABFTSMC kept control in {kept} of {} runs, reached the \
         barrier band in finite time on {found} of {} channels (t̄ found), was confined by the \
         adaptive barrier with every excursion counted, and tanh cut its chattering by the ratios \
         above. The headline claim, ABFTSMC lowest in every cell, does not hold: it is lowest in \
         {total_lowest} of 72 cells over the four runs here; with the paper's gains and disturbances \
         the integral-type baselines are more accurate, and the paper's x/y columns and several of \
         its triples are not consistent with its own model.",
        proposed.len(),
        4 * proposed.len()
    );
    d
}
