//! Flying a cell of the map (issue 14, item 5): the cell's scenario loaded into the live run
//! under the chosen controller, the sweep's other controllers beside it as ghosts (at most
//! `MAX_VEHICLES` fly), the ghosts flying before removed: the user flies the failing case in 3D.

use super::model::{CellStatus, SweepMap};
use crate::runtime::Command;
use crate::sim::ghost::{GhostSpec, MAX_VEHICLES};

/// What a click on cell `cell` sends, with `controller` (its number in the sweep's order) as
/// the vehicle while the ghosts `flying` (their ids) fly: remove them, load the cell's scenario,
/// add the other controllers as ghosts. An invalid cell (or one whose scenario cannot be built)
/// sends nothing: the rule it breaks comes back instead.
pub fn fly_cell(map: &SweepMap, cell: u64, controller: usize, flying: &[u32]) -> Result<Vec<Command>, String> {
    if let Some(row) = map.row(controller, cell).filter(|r| r.status == CellStatus::Invalid) {
        return Err(format!("cell {cell} is invalid, nothing loaded: {}", row.reason));
    }
    let mut scenario = map.source.scenario(cell, controller).map_err(|e| format!("cell {cell}: {e}"))?;
    scenario.name = format!("{}: sweep cell {cell}", scenario.name);
    let mut out: Vec<Command> = flying.iter().map(|&id| Command::RemoveGhost(id)).collect();
    let others = (0..map.controllers.len()).filter(|&j| j != controller);
    // A gain set that breaks a rule in this cell was not flown there either: left out.
    let ghosts: Vec<Command> = others
        .take(MAX_VEHICLES - 1)
        .filter_map(|j| map.source.scenario(cell, j).ok())
        .map(|s| {
            // The loaded scenario's gains unless the controller flies a gain set of its own.
            let gains = (s.gains != scenario.gains).then_some(s.gains);
            Command::AddGhost(Box::new(GhostSpec { controller: s.controller, gains }))
        })
        .collect();
    out.push(Command::Load(Box::new(scenario)));
    out.extend(ghosts);
    Ok(out)
}
