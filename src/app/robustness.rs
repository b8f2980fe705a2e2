//! The robustness view's files (issue 14, item 5): a finished sweep directory read into the
//! plain [`SweepMap`] the view draws (`sweep::report::read_finished`, the spec rebuilt with
//! `sweep::from_resolved` so that a clicked cell's scenario is `sweep::cell(&spec, i)`), and the
//! view's requests carried out after the egui pass: open a sweep (also a folder dropped on the
//! window), start or cancel one in the background ([`super::sweep_job`]).

use std::path::Path;
use std::sync::Arc;

use crate::sim::scenario::Scenario;
use crate::sweep::cells::{scenario_for, value_text};
use crate::sweep::outdir::SWEEP_TOML;
use crate::sweep::report::read_finished;
use crate::sweep::rows::numeric_columns;
use crate::sweep::spec::Design;
use crate::sweep::{SweepSpec, cell, from_resolved};
use crate::ui::robustness::RobustRequest;
use crate::ui::robustness::model::{CellSource, CellStatus, MapDesign, MapRow, SweepMap};

use super::sweep_job::Poll;

/// A sweep's cells, from its resolved spec.
#[derive(Debug)]
struct SpecSource(SweepSpec);

impl CellSource for SpecSource {
    fn scenario(&self, index: u64, controller: usize) -> Result<Scenario, String> {
        let spec = &self.0;
        let c = spec.controllers.get(controller).ok_or_else(|| format!("no controller number {controller}"))?;
        if index >= spec.cell_count() {
            return Err(format!("the sweep has {} cells", spec.cell_count()));
        }
        let mut s = scenario_for(&cell(spec, index).scenario?, c)?;
        s.controller = c.kind;
        Ok(s)
    }
}

/// Whether `path` is a sweep directory (a folder holding `sweep.toml`).
pub fn is_sweep_dir(path: &Path) -> bool {
    path.is_dir() && path.join(SWEEP_TOML).is_file()
}

/// The finished sweep in `dir`, ready to draw; or why it cannot be shown (naming the file).
pub fn open_sweep(dir: &Path) -> Result<SweepMap, String> {
    let f = read_finished(dir).map_err(|e| e.to_string())?;
    let source = dir.join(SWEEP_TOML).display().to_string();
    let spec = from_resolved(&source, &f.spec).map_err(|e| e.to_string())?;
    let col = |name: &str| f.results.column(name);
    let (Some(cell_col), Some(status_col)) = (col("cell"), col("status")) else {
        return Err(format!("{}: no cell or status column", dir.join("results.csv").display()));
    };
    let key_cols: Vec<Option<usize>> = f.keys.iter().map(|k| col(k)).collect();
    let columns: Vec<String> = numeric_columns().into_iter().filter(|c| col(c).is_some()).collect();
    let number_cols: Vec<Option<usize>> = columns.iter().map(|c| col(c)).collect();
    let (t_fail, reason) = (col("t_fail_s"), col("reason"));
    let field = |r: &[String], c: Option<usize>| c.and_then(|c| r.get(c)).cloned().unwrap_or_default();
    let rows = f
        .controllers
        .iter()
        .map(|name| {
            let mut rows: Vec<MapRow> = f
                .results
                .of(name)
                .filter_map(|r| {
                    let status = match r.get(status_col).map(String::as_str) {
                        Some("ok") => CellStatus::Ok,
                        Some("lost") => CellStatus::Lost,
                        _ => CellStatus::Invalid,
                    };
                    Some(MapRow {
                        cell: r.get(cell_col)?.parse().ok()?,
                        values: key_cols.iter().map(|&c| field(r, c)).collect(),
                        status,
                        t_fail_s: field(r, t_fail).parse().ok(),
                        reason: field(r, reason),
                        numbers: number_cols.iter().map(|&c| field(r, c).parse().ok()).collect(),
                    })
                })
                .collect();
            rows.sort_by_key(|r| r.cell);
            rows
        })
        .collect();
    let design = match &spec.design {
        Design::Grid(axes) => MapDesign::Grid(axes.iter().map(|a| a.values.iter().map(value_text).collect()).collect()),
        Design::MonteCarlo { .. } => MapDesign::MonteCarlo,
    };
    Ok(SweepMap {
        dir: dir.to_path_buf(),
        keys: f.keys,
        design,
        controllers: f.controllers,
        columns,
        index: f.index,
        rows,
        source: Arc::new(SpecSource(spec)),
    })
}

/// The side panel's section holding the view (opened when a sweep is shown).
const SECTION: &str = "robustness";

impl super::session::Session {
    /// Show the sweep in `dir`, or say why not under the open field.
    pub(super) fn open_sweep(&mut self, dir: &Path) {
        self.ui.sections.insert(SECTION.into(), true);
        match open_sweep(dir) {
            Ok(map) => {
                self.ui.status = Some(format!("sweep {} opened", dir.display()));
                self.ui.robust.show(map);
            }
            Err(e) => {
                self.ui.robust.path = dir.display().to_string();
                self.ui.robust.open_error = Some(e);
            }
        }
    }

    /// Carry out the view's request, after the egui pass.
    pub(super) fn robust_requested(&mut self, request: RobustRequest) {
        let r = &mut self.ui.robust;
        match request {
            RobustRequest::Open(dir) => self.open_sweep(&dir),
            RobustRequest::Start { spec, out } => match self.sweep_job.start(&spec, &out) {
                Ok(()) => r.job_message = Some(format!("flying {} into {}", spec.display(), out.display())),
                Err(e) => r.job_message = Some(e),
            },
            RobustRequest::Cancel => self.sweep_job.cancel(),
        }
    }

    /// Follow the background sweep: its progress in the panel; when it ends, its result shown.
    pub(super) fn follow_sweep(&mut self) {
        match self.sweep_job.poll() {
            Poll::Idle => self.ui.robust.job = None,
            Poll::Running(p) => self.ui.robust.job = Some(p),
            Poll::Ended(Ok(dir)) => {
                self.ui.robust.job = None;
                self.ui.robust.job_message = Some(format!("sweep {} finished", dir.display()));
                self.open_sweep(&dir);
            }
            Poll::Ended(Err(e)) => {
                self.ui.robust.job = None;
                self.ui.robust.job_message = Some(e);
            }
        }
    }
}
