//! The reproduction's figures, like the paper's Figures 2-7: per scenario the sliding surfaces,
//! the positions and the attitudes of the paper's four methods.

use crate::headless::figure::{Figure, Panel, Series};
use crate::sim::control::ControllerKind;

use super::runs::{Profile, Run};
use super::tables::{PAPER_METHODS, group};

/// Okabe-Ito colours per method; the proposed method in black, the reference dashed grey.
fn colour(k: ControllerKind) -> [u8; 3] {
    match k {
        ControllerKind::Asmc => [0xE6, 0x9F, 0x00],
        ControllerKind::Ftsmc => [0x56, 0xB4, 0xE9],
        ControllerKind::Abtsmc => [0x00, 0x9E, 0x73],
        ControllerKind::AbftsmcSign => [0xCC, 0x79, 0xA7],
        ControllerKind::Pid => [0x00, 0x72, 0xB2],
        ControllerKind::Abftsmc => [0x00, 0x00, 0x00],
        // (Not vermilion: that is close to the fault onset's red.)
        ControllerKind::Registered(_) => [0x64, 0x4D, 0xCD],
    }
}

const REFERENCE: [u8; 3] = [0x80, 0x80, 0x80];

/// The paper's figure numbers of scenario `n`: surfaces, positions, attitudes.
pub fn numbers(n: u8) -> [u8; 3] {
    if n == 1 { [2, 3, 4] } else { [5, 6, 7] }
}

/// The file name of figure `number` in `profile`.
pub fn file_name(number: u8, profile: Profile) -> String {
    format!("fig{number}-{}.png", profile.slug())
}

fn label(k: ControllerKind) -> String {
    if k == ControllerKind::Abftsmc { "ABFTSMC (proposed)".into() } else { k.name().to_uppercase() }
}

fn fault(n: u8) -> &'static str {
    if n == 1 { "40 % sinusoidal fault on actuators 2 and 3" } else { "50 % step fault on actuators 1 and 2" }
}

/// The three figures of scenario `n` in `profile`, with their paper numbers.
pub fn figures(runs: &[Run], n: u8, profile: Profile) -> Vec<(u8, Figure)> {
    let g: Vec<&Run> = group(runs, n, profile).into_iter().filter(|r| PAPER_METHODS.contains(&r.method)).collect();
    let lost: Vec<String> = g
        .iter()
        .filter_map(|r| {
            r.report.lost_control.map(|l| format!("{} lost control at {:.2} s", label(r.method), l.t_fail_s))
        })
        .collect();
    let note = if lost.is_empty() { String::new() } else { format!(" ({})", lost.join("; ")) };
    let caption = |what: &str| format!("{what} under the {}, {}{note}.", fault(n), profile.describe());
    let [f_surface, f_position, f_attitude] = numbers(n);
    // The fault's onset, marked in every panel (the methods fly the same scenario).
    let marks: Vec<f64> = g.iter().find_map(|r| r.report.fault_time_s).into_iter().collect();

    let surface_names = ["z", "φ", "θ", "ψ"];
    let surfaces = (0..4)
        .map(|j| {
            let eps = g.first().map_or(0.05, |r| r.epsilon[j]);
            let series: Vec<Series> = g
                .iter()
                .map(|r| {
                    let t = &r.trace;
                    // Each bucket's minimum and maximum: chattering shows as a band.
                    let points = t
                        .t_s
                        .iter()
                        .enumerate()
                        .flat_map(|(i, &ts)| [[ts, t.surface_lo[j][i]], [ts, t.surface_hi[j][i]]])
                        .collect();
                    Series { name: label(r.method), colour: colour(r.method), points, dashed: false }
                })
                .collect();
            // The range follows the barrier methods (their band is what the figure is about);
            // the other methods' surfaces are clipped where they run far outside it.
            let barrier: Vec<Series> =
                series.iter().zip(&g).filter(|(_, r)| r.method.has_barrier()).map(|(s, _)| s.clone()).collect();
            let bound = surface_bound(if barrier.is_empty() { &series } else { &barrier }, eps);
            Panel {
                title: format!(
                    "sliding variable, {} channel (±ε drawn; range of the barrier methods, others clipped)",
                    surface_names[j]
                ),
                series,
                band: Some(eps),
                y_range: Some((-bound, bound)),
                y_label: format!("δ, σ or s on {}", surface_names[j]),
                marks: marks.clone(),
            }
        })
        .collect();
    let tracking = |outputs: [(usize, &str); 3]| -> Vec<Panel> {
        outputs
            .iter()
            .map(|&(i, name)| {
                let mut series: Vec<Series> = g
                    .iter()
                    .map(|r| Series {
                        name: label(r.method),
                        colour: colour(r.method),
                        points: r.trace.t_s.iter().zip(&r.trace.y[i]).map(|(&t, &v)| [t, v]).collect(),
                        dashed: false,
                    })
                    .collect();
                // The reference from the run that flew longest (one that lost control stops early).
                // In position mode each method's own outer loop makes φ_d and θ_d: there is no
                // common reference to draw for those two.
                let own_reference = profile == Profile::Physical && (i == 3 || i == 4);
                if let Some(r) = g.iter().max_by_key(|r| r.trace.t_s.len()).filter(|_| !own_reference) {
                    series.push(Series {
                        name: "desired".into(),
                        colour: REFERENCE,
                        points: r.trace.t_s.iter().zip(&r.trace.r[i]).map(|(&t, &v)| [t, v]).collect(),
                        dashed: true,
                    });
                }
                Panel {
                    title: name.into(),
                    series,
                    band: None,
                    y_range: None,
                    y_label: name.into(),
                    marks: marks.clone(),
                }
            })
            .collect()
    };
    vec![
        (
            f_surface,
            Figure {
                title: format!("Figure {f_surface}: sliding surfaces, paper scenario {n}"),
                caption: caption("Sliding variables (δ, σ or s) of each method"),
                columns: 2,
                panels: surfaces,
            },
        ),
        (
            f_position,
            Figure {
                title: format!("Figure {f_position}: position, paper scenario {n}"),
                caption: caption("x, y, z (m) against the desired path"),
                columns: 3,
                panels: tracking([(0, "x (m)"), (1, "y (m)"), (2, "z (m)")]),
            },
        ),
        (
            f_attitude,
            Figure {
                title: format!("Figure {f_attitude}: attitude, paper scenario {n}"),
                caption: caption("φ, θ, ψ (rad) against the desired attitude"),
                columns: 3,
                panels: tracking([(3, "φ (rad)"), (4, "θ (rad)"), (5, "ψ (rad)")]),
            },
        ),
    ]
}

/// The value range of a surface panel: the 99th percentile of |value| after the first second
/// (the start-up transient), at least 2.5 ε, so the band stays visible.
fn surface_bound(series: &[Series], eps: f64) -> f64 {
    let mut v: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter().filter(|p| p[0] >= 1.0).map(|p| p[1].abs()))
        .filter(|v| v.is_finite())
        .collect();
    v.sort_by(f64::total_cmp);
    let p99 = v.get(v.len().saturating_sub(1) * 99 / 100).copied().unwrap_or(0.0);
    (1.2 * p99).max(2.5 * eps)
}
