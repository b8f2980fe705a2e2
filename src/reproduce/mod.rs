//! `quadlab reproduce` (issue 6): both paper scenarios, in the physical profile and the
//! paper-literal one, under every controller; tables shaped like the paper's Tables 3 and 4
//! with our numbers beside the paper's, chattering, t̄ and breaches, figures like its Figures
//! 2-7, and `REPRODUCTION.md` that puts them together with the claims checked.
//!
//! The runs ([`runs`]), the tables ([`tables`]), the analysis and the paper's numbers need no
//! GPU and are here in every build; the figures and `reproduce()` itself, which writes them,
//! come with the `gui` feature.

pub mod analysis;
#[cfg(feature = "gui")]
pub mod figures;
pub mod paper;
pub mod runs;
pub mod tables;

#[cfg(feature = "gui")]
use std::fmt::Write;
#[cfg(feature = "gui")]
use std::path::{Path, PathBuf};
#[cfg(feature = "gui")]
use std::sync::atomic::{AtomicBool, Ordering};

#[cfg(feature = "gui")]
use crate::batch::format::sig4;
#[cfg(feature = "gui")]
use crate::files::StagingDir;
#[cfg(feature = "gui")]
use crate::headless::figure::render_figure;
#[cfg(feature = "gui")]
use crate::headless::png_file::write_png;
#[cfg(feature = "gui")]
use crate::render::{Gpu, GpuError};
#[cfg(feature = "gui")]
use crate::sim::scenario::Violation;

#[cfg(feature = "gui")]
use runs::{Profile, Run};

/// The folder beside REPRODUCTION.md that holds its figures, tables and CSVs.
pub const DATA_DIR: &str = "reproduction";

#[cfg(feature = "gui")]
/// What to reproduce and where.
#[derive(Clone, Debug, PartialEq)]
pub struct ReproduceRequest {
    /// The folder to write into (made if missing): its files of the same names are replaced,
    /// the others kept, and only once every file is written (see [`reproduce`]).
    pub out_dir: PathBuf,
    /// Run length (s); `None`: the paper's 60 s.
    pub duration_s: Option<f64>,
    /// Figure size (px).
    pub figure_size: (u32, u32),
}

#[cfg(feature = "gui")]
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
    /// The cancel flag was set (a signal): the folder was left as it was.
    #[error("interrupted: {} left as it was", .0.display())]
    Interrupted(PathBuf),
}

#[cfg(feature = "gui")]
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

#[cfg(feature = "gui")]
/// Write `bytes` as `rel` inside the staging folder `root`, remembering `rel`.
fn write(root: &Path, rel: &str, bytes: &[u8], written: &mut Vec<String>) -> Result<(), ReproduceError> {
    let path = root.join(rel);
    crate::files::write_atomic(&path, bytes).map_err(|e| ReproduceError::Io(format!("{}: {e}", path.display())))?;
    written.push(rel.to_string());
    Ok(())
}

#[cfg(feature = "gui")]
/// Fly everything, write the tables, figures and `REPRODUCTION.md` into `req.out_dir`.
///
/// Folder-atomic: everything is written into a hidden staging folder inside `req.out_dir` and
/// moved into place only when all is written, so after an error, a full disk or `cancel` (set by
/// a signal; looked at between runs and between files) the folder is exactly as it was (a
/// folder this call made is removed again).
pub fn reproduce(req: &ReproduceRequest, cancel: &AtomicBool) -> Result<ReproduceSummary, ReproduceError> {
    let start = std::time::Instant::now();
    let out = &req.out_dir;
    // The folders this call makes, innermost first: removed again if it fails.
    let made: Vec<PathBuf> =
        out.ancestors().take_while(|a| !a.as_os_str().is_empty() && !a.exists()).map(Path::to_path_buf).collect();
    std::fs::create_dir_all(out).map_err(|e| ReproduceError::Io(format!("{}: {e}", out.display())))?;
    let result = write_report(req, cancel);
    if result.is_err() {
        for d in &made {
            let _ = std::fs::remove_dir(d);
        }
    }
    let (runs, written) = result?;
    Ok(ReproduceSummary {
        files: written.iter().map(|rel| out.join(rel)).collect(),
        runs,
        wall_s: start.elapsed().as_secs_f64(),
    })
}

#[cfg(feature = "gui")]
/// Write the whole report into a staging folder inside `req.out_dir`, then merge it in: the
/// number of runs and the files written (relative to `req.out_dir`).
fn write_report(req: &ReproduceRequest, cancel: &AtomicBool) -> Result<(usize, Vec<String>), ReproduceError> {
    let out = &req.out_dir;
    let io = |e: std::io::Error| ReproduceError::Io(format!("{}: {e}", out.display()));
    let stop = || if cancel.load(Ordering::Relaxed) { Err(ReproduceError::Interrupted(out.clone())) } else { Ok(()) };
    let staging = StagingDir::new_in(out, "reproduce").map_err(io)?;
    let root = staging.path();
    std::fs::create_dir(root.join(DATA_DIR)).map_err(io)?;
    let runs = runs::fly_all(req.duration_s, cancel)?.ok_or_else(|| ReproduceError::Interrupted(out.clone()))?;
    let mut written = Vec::new();
    let data = |name: &str| format!("{DATA_DIR}/{name}");
    write(root, &data("indices.csv"), tables::indices_csv(&runs).as_bytes(), &mut written)?;
    write(root, &data("chattering.csv"), tables::chattering_csv(&runs).as_bytes(), &mut written)?;
    // The scenarios flown, in full (every gain): each flies its runs again under `simulate`.
    std::fs::create_dir(root.join(DATA_DIR).join("scenarios")).map_err(io)?;
    for (n, p, s) in runs::scenarios(req.duration_s)? {
        let rel = data(&format!("scenarios/paper-scenario-{n}-{}.toml", p.slug()));
        write(root, &rel, crate::sim::scenario::scenario_to_toml(&s).as_bytes(), &mut written)?;
    }
    let mut all_tables = String::from("# Tables\n");
    for n in [1u8, 2] {
        for p in Profile::ALL {
            let _ = writeln!(all_tables, "\n## Paper scenario {n}, {}", p.describe());
            tables::index_tables(&mut all_tables, &runs, n, p);
            tables::chattering_table(&mut all_tables, &runs, n, p);
        }
    }
    write(root, &data("tables.md"), all_tables.as_bytes(), &mut written)?;
    let gpu = Gpu::headless()?;
    let (w, h) = req.figure_size;
    for n in [1u8, 2] {
        for p in Profile::ALL {
            for (number, fig) in figures::figures(&runs, n, p) {
                stop()?;
                let image = render_figure(&gpu, &fig, w, h)?;
                let rel = data(&figures::file_name(number, p));
                write_png(&root.join(&rel), &image).map_err(|e| ReproduceError::Io(e.to_string()))?;
                written.push(rel);
            }
        }
    }
    let doc = document(&runs, req.duration_s);
    write(root, "REPRODUCTION.md", doc.as_bytes(), &mut written)?;
    stop()?;
    staging.merge_into(out).map_err(io)?;
    Ok((runs.len(), written))
}

#[cfg(feature = "gui")]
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
         (the ablation) and PID, and super-twisting SMC (`stsmc`, spec §13.1) in the chattering \
         tables only. `{DATA_DIR}/indices.csv` (whole-run and post-fault indices) and \
         `{DATA_DIR}/chattering.csv` hold every number unrounded; `{DATA_DIR}/scenarios/` holds \
         the four scenarios flown, in full with every gain (`quadlab simulate FILE --controller \
         NAME` flies a run again). Regenerate with `quadlab reproduce --out docs`.\n",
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

#[cfg(feature = "gui")]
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
