//! What the robustness view shows of a finished sweep (issue 14, item 5): its rows as plain
//! data, one list per controller in cell order, and where each cell's scenario comes from. The
//! app fills it in from the sweep directory (`app/robustness.rs`): this room reads no files and
//! knows nothing of the sweep room (tests/layering.rs).

use std::path::PathBuf;
use std::sync::Arc;

use crate::sim::scenario::Scenario;

/// Where a cell's scenario comes from: the app builds it from the sweep's resolved spec
/// (`sweep::cell(&spec, i).scenario` with the controller's gain set layered over it).
pub trait CellSource: Send + Sync + std::fmt::Debug {
    /// The scenario the controller numbered `controller` (in the sweep's order) flies in cell
    /// `cell`, under that controller: or the rule it breaks.
    fn scenario(&self, cell: u64, controller: usize) -> Result<Scenario, String>;
}

/// A row's `status` in `results.csv`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CellStatus {
    /// Flown to the end in control.
    Ok,
    /// Flown, and control was lost at `t_fail_s`.
    Lost,
    /// Not flown: the cell (or the controller's gain set on it) breaks a scenario rule.
    Invalid,
}

/// One controller's row of one cell.
#[derive(Clone, Debug, PartialEq)]
pub struct MapRow {
    /// The cell's index in the whole sweep.
    pub cell: u64,
    /// The cell's values as `results.csv` writes them, one per key of [`SweepMap::keys`].
    pub values: Vec<String>,
    /// What became of the run.
    pub status: CellStatus,
    /// When control was lost (s), if it was.
    pub t_fail_s: Option<f64>,
    /// Why control was lost, or the rule an invalid cell breaks.
    pub reason: String,
    /// The numeric columns, in the order of [`SweepMap::columns`] (`None`: empty or not a
    /// number, as for an invalid row).
    pub numbers: Vec<Option<f64>>,
}

/// How the sweep's cells are laid out.
#[derive(Clone, Debug, PartialEq)]
pub enum MapDesign {
    /// A grid: each axis's values as text, in the spec's order (cell i is a mixed-radix number
    /// over them, the last axis fastest).
    Grid(Vec<Vec<String>>),
    /// A Monte-Carlo campaign: the cells are draws, with no layout.
    MonteCarlo,
}

/// A finished sweep, ready to draw.
#[derive(Clone, Debug)]
pub struct SweepMap {
    /// The sweep directory (shown, never read here).
    pub dir: PathBuf,
    /// The swept key paths.
    pub keys: Vec<String>,
    /// The cells' layout.
    pub design: MapDesign,
    /// The controllers' names in the spec (`abftsmc`, `abftsmc@tuned`), in its order.
    pub controllers: Vec<String>,
    /// The numeric columns of `results.csv` an index may be chosen from.
    pub columns: Vec<String>,
    /// The spec's index (the one shown first).
    pub index: String,
    /// Each controller's rows, in cell order.
    pub rows: Vec<Vec<MapRow>>,
    /// Each cell's scenario.
    pub source: Arc<dyn CellSource>,
}

impl PartialEq for SweepMap {
    fn eq(&self, other: &SweepMap) -> bool {
        Arc::ptr_eq(&self.source, &other.source)
            && (&self.dir, &self.keys, &self.design, &self.controllers, &self.columns, &self.rows)
                == (&other.dir, &other.keys, &other.design, &other.controllers, &other.columns, &other.rows)
    }
}

impl SweepMap {
    /// Controller `controller`'s row of cell `cell`, if the sweep has it.
    pub fn row(&self, controller: usize, cell: u64) -> Option<&MapRow> {
        let rows = self.rows.get(controller)?;
        rows.binary_search_by_key(&cell, |r| r.cell).ok().map(|i| &rows[i])
    }

    /// The position of the numeric column `name` in [`SweepMap::columns`].
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// How many cells the grid has along each axis (empty for Monte-Carlo).
    pub fn axis_lengths(&self) -> Vec<usize> {
        match &self.design {
            MapDesign::Grid(axes) => axes.iter().map(Vec::len).collect(),
            MapDesign::MonteCarlo => Vec::new(),
        }
    }
}

/// The cell at grid position `at` (one index per axis) of a grid with `lengths` cells per axis:
/// the mixed-radix number, the last axis fastest (as `sweep::cells::values` counts).
pub fn grid_cell(lengths: &[usize], at: &[usize]) -> u64 {
    lengths.iter().zip(at).fold(0, |acc, (&n, &i)| acc * n as u64 + i as u64)
}
