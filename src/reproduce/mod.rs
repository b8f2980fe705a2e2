//! `quadlab reproduce` (issue 6): both paper scenarios, in the physical profile and the
//! paper-literal one, under every controller; tables shaped like the paper's Tables 3 and 4
//! with our numbers beside the paper's, chattering, t̄ and breaches, figures like its Figures
//! 2-7, and `REPRODUCTION.md` that puts them together with the claims checked.

pub mod analysis;
pub mod figures;
pub mod paper;
pub mod runs;
pub mod tables;

use std::fmt::Write;
use std::path::{Path, PathBuf};

use crate::batch::format::sig4;
use crate::headless::figure::render_figure;
use crate::headless::png_file::write_png;
use crate::render::{Gpu, GpuError};
use crate::sim::scenario::Violation;

use runs::{Profile, Run};

/// The folder beside REPRODUCTION.md that holds its figures, tables and CSVs.
pub const DATA_DIR: &str = "reproduction";

/// What to reproduce and where.
#[derive(Clone, Debug, PartialEq)]
pub struct ReproduceRequest {
    /// The folder to write into (made if missing; files in it are replaced).
    pub out_dir: PathBuf,
    /// Run length (s); `None`: the paper's 60 s.
    pub duration_s: Option<f64>,
    /// Figure size (px).
    pub figure_size: (u32, u32),
}

/// Why the reproduction stopped.
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    /// A scenario could not be built (a duration that breaks a rule).
    #[error("{0}")]
    Scenario(#[from] Violation),
    /// The GPU failed (figures).
    #[error("{0}")]
    Gpu(#[from] GpuError),
    /// A file could not be written.
    #[error("{0}")]
    Io(String),
}

/// What was written.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReproduceSummary {
    /// Every file written, in order.
    pub files: Vec<PathBuf>,
    /// Runs flown.
    pub runs: usize,
    /// Wall time (s).
    pub wall_s: f64,
}

fn write(dir: &Path, name: &str, bytes: &[u8], summary: &mut ReproduceSummary) -> Result<(), ReproduceError> {
    let path = dir.join(name);
    crate::files::write_atomic(&path, bytes).map_err(|e| ReproduceError::Io(format!("{}: {e}", path.display())))?;
    summary.files.push(path);
    Ok(())
}

/// Fly everything, write the tables, figures and `REPRODUCTION.md` into `req.out_dir`.
pub fn reproduce(req: &ReproduceRequest) -> Result<ReproduceSummary, ReproduceError> {
    let start = std::time::Instant::now();
    let data = req.out_dir.join(DATA_DIR);
    let dir = &data;
    std::fs::create_dir_all(dir).map_err(|e| ReproduceError::Io(format!("{}: {e}", dir.display())))?;
    let runs = runs::fly_all(req.duration_s)?;
    let mut summary = ReproduceSummary { runs: runs.len(), ..ReproduceSummary::default() };
    write(dir, "indices.csv", tables::indices_csv(&runs).as_bytes(), &mut summary)?;
    write(dir, "chattering.csv", tables::chattering_csv(&runs).as_bytes(), &mut summary)?;
    let mut all_tables = String::from("# Tables\n");
    for n in [1u8, 2] {
        for p in Profile::ALL {
            let _ = writeln!(all_tables, "\n## Paper scenario {n}, {}", p.describe());
            tables::index_tables(&mut all_tables, &runs, n, p);
            tables::chattering_table(&mut all_tables, &runs, n, p);
        }
    }
    write(dir, "tables.md", all_tables.as_bytes(), &mut summary)?;
    let gpu = Gpu::headless()?;
    let (w, h) = req.figure_size;
    for n in [1u8, 2] {
        for p in Profile::ALL {
            for (number, fig) in figures::figures(&runs, n, p) {
                let image = render_figure(&gpu, &fig, w, h)?;
                let path = dir.join(figures::file_name(number, p));
                write_png(&path, &image).map_err(|e| ReproduceError::Io(e.to_string()))?;
                summary.files.push(path);
            }
        }
    }
    let doc = document(&runs, req.duration_s);
    write(&req.out_dir, "REPRODUCTION.md", doc.as_bytes(), &mut summary)?;
    summary.wall_s = start.elapsed().as_secs_f64();
    Ok(summary)
}

/// The report: how it was made, the claims checked, the tables and the figures.
fn document(runs: &[Run], duration_s: Option<f64>) -> String {
    let mut d = String::from("# Reproducing Najafi et al. (2022)\n\n");
    let horizon = match duration_s {
        None => "60 s, as the paper".to_string(),
        Some(t) => format!("{t} s (a short horizon: faults that would start after it start at a third of it)"),
    };
    let _ = writeln!(
        d,
        "Written by `quadlab reproduce` ({} runs, T = {horizon}, h = 1e-4 s, spec §9 gains). Both \
         paper scenarios are flown in two readings of the paper's setup: the **physical profile** \
         (position mode, faults on the rotors) and the **paper-literal profile** (attitude mode, \
         faults on the virtual input channels, which is what the paper's numbers fit, spec §10.3). \
         Every cell is `ours (paper)`; the paper compares four methods, quadlab adds ABFTSMC-sign \
         (the ablation) and PID. `{DATA_DIR}/indices.csv` and `{DATA_DIR}/chattering.csv` hold every \
         number unrounded. Regenerate with `quadlab reproduce --out docs`.\n",
        runs.len()
    );
    d.push_str(&claims(runs));
    d.push_str(&analysis::analysis(runs));
    for n in [1u8, 2] {
        for p in Profile::ALL {
            let _ = writeln!(d, "\n## Paper scenario {n}, {}", p.describe());
            tables::index_tables(&mut d, runs, n, p);
            tables::chattering_table(&mut d, runs, n, p);
            let _ = writeln!(d);
            for number in figures::numbers(n) {
                let f = figures::file_name(number, p);
                let _ = writeln!(d, "![Figure {number}, {}]({DATA_DIR}/{f})\n", p.describe());
            }
        }
    }
    d
}

/// The paper's claims against our numbers, one line each, computed.
fn claims(runs: &[Run]) -> String {
    let mut c = String::from("\n## The claims, checked\n\n");
    for n in [1u8, 2] {
        for p in Profile::ALL {
            let (lowest, cells) = tables::proposed_lowest(runs, n, p);
            let lost: Vec<String> = tables::group(runs, n, p)
                .iter()
                .filter_map(|r| r.report.lost_control.map(|l| format!("{} at {:.2} s", r.method, l.t_fail_s)))
                .collect();
            let lost = if lost.is_empty() {
                "nobody lost control".into()
            } else {
                format!("lost control: {}", lost.join(", "))
            };
            let _ = write!(
                c,
                "- Scenario {n}, {}: the proposed ABFTSMC has the lowest index in {lowest} of {cells} cells \
                 among the paper's four methods (the paper: in all 18); {lost}.",
                p.describe()
            );
            if let Some(g) = tables::tanh_gain(runs, n, p) {
                let _ = write!(
                    c,
                    " tanh against sign: TV(u) per second {}×, {}×, {}×, {}× lower on z, φ, θ, ψ.",
                    sig4(g[0]),
                    sig4(g[1]),
                    sig4(g[2]),
                    sig4(g[3])
                );
            }
            let _ = writeln!(c);
        }
    }
    c
}
