//! The fleet (issue 12): the primary vehicle and its ghosts (`crate::sim::ghost`) flown in
//! lockstep, and the [`EditCursor`] that hands a session's logged edits out at their steps.
//!
//! Every place that flies several vehicles together goes through [`Fleet`]: the simulation
//! thread, the headless replay of a session log, the recorder, `render` and `replay`. "Live
//! equals replay, bit for bit" therefore rests on one loop: each vehicle takes the same
//! floating-point operations in the same order however it is driven. The order is fixed here:
//! within one lockstep step the primary vehicle steps first, then the ghosts in the order they
//! were added; an edit reaches the primary vehicle first, then each ghost; the edits logged at
//! step k apply between steps k − 1 and k (spec §12.2: nothing changes inside a step), at
//! `t_k = k h` (spec §12.1).

mod cursor;
#[cfg(test)]
mod tests;

pub use cursor::EditCursor;

use super::control::ControllerKind;
use super::ghost::{Ghost, GhostSpec, MAX_VEHICLES};
use super::scenario::{Scenario, Violation, check_edit};
use super::simulator::{Edit, LoggedEdit, RunReport, Sim, Status};
use super::telemetry::Sample;

/// Which vehicle of a fleet took a sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Seat {
    /// The primary vehicle.
    Primary,
    /// A ghost: its place in [`Fleet::ghosts`] and its number ([`Ghost::id`]).
    Ghost {
        /// Its index in [`Fleet::ghosts`].
        index: usize,
        /// Its number.
        id: u32,
    },
}

/// Why a ghost did not join.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum JoinError {
    /// The scene holds [`MAX_VEHICLES`] vehicles already.
    #[error("{MAX_VEHICLES} vehicles fly already, the most one scene holds")]
    Full,
    /// The ghost's scenario (the scenario with its gains) breaks a rule.
    #[error("{0}")]
    Scenario(#[from] Violation),
}

/// The primary vehicle and its ghosts, flying one scenario in lockstep.
///
/// A ghost shares the scenario and the shared edits ([`Edit::is_shared`]) with the primary
/// vehicle; controller and gain edits tune the primary vehicle alone ([`Ghost::apply`]). Each
/// vehicle ends on its own (lost control, or the end of the run): the others fly on.
#[derive(Clone, Debug)]
pub struct Fleet {
    scenario: Scenario,
    controller: ControllerKind,
    primary: Sim,
    ghosts: Vec<Ghost>,
    next_ghost_id: u32,
}

impl Fleet {
    /// `scenario` under `controller` at t = 0, with `ghosts` beside it (numbered 0.., in
    /// their default colours), or the first rule a vehicle's scenario breaks.
    ///
    /// ```
    /// use quadlab::sim::control::ControllerKind;
    /// use quadlab::sim::fleet::{Fleet, Seat};
    /// use quadlab::sim::ghost::GhostSpec;
    /// use quadlab::sim::scenario::builtin_default;
    ///
    /// let mut scenario = builtin_default()?;
    /// (scenario.duration_s, scenario.faults) = (0.2, Vec::new());
    /// let ghosts = [GhostSpec::of(ControllerKind::Pid)];
    /// let mut fleet = Fleet::new(&scenario, ControllerKind::Abftsmc, &ghosts)?;
    /// let (mut primary, mut ghost) = (0, 0);
    /// while fleet.step(|seat, _sample| match seat {
    ///     Seat::Primary => primary += 1,
    ///     Seat::Ghost { .. } => ghost += 1,
    /// }) {}
    /// assert_eq!((primary, ghost), (2000, 2000)); // in lockstep
    /// let reports = fleet.reports(); // the primary vehicle's first, then each ghost's
    /// assert_eq!(reports[1].controller, ControllerKind::Pid);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn new(scenario: &Scenario, controller: ControllerKind, ghosts: &[GhostSpec]) -> Result<Fleet, Violation> {
        let primary = Sim::new(scenario, controller)?;
        let ghosts =
            (0u32..).zip(ghosts).map(|(id, spec)| Ghost::new(id, scenario, *spec)).collect::<Result<Vec<_>, _>>()?;
        let next_ghost_id = ghosts.len() as u32;
        Ok(Fleet { scenario: scenario.clone(), controller, primary, ghosts, next_ghost_id })
    }

    /// The scenario flown, as loaded (edits change the vehicles, not this).
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The controller the primary vehicle started the run with.
    pub fn controller(&self) -> ControllerKind {
        self.controller
    }

    /// The primary vehicle.
    pub fn primary(&self) -> &Sim {
        &self.primary
    }

    /// The ghosts, in the order they were added.
    pub fn ghosts(&self) -> &[Ghost] {
        &self.ghosts
    }

    /// The primary vehicle's report so far.
    pub fn report(&self) -> RunReport {
        self.primary.report()
    }

    /// Every vehicle's report so far: the primary vehicle's first, then the ghosts' in order.
    pub fn reports(&self) -> Vec<RunReport> {
        std::iter::once(self.primary.report()).chain(self.ghosts.iter().map(Ghost::report)).collect()
    }

    /// Where the primary vehicle's run stands.
    pub fn status(&self) -> Status {
        self.primary.status()
    }

    /// The run's clock: the step index k of the vehicles still flying (each ended vehicle
    /// stopped at its own, earlier or equal, index). Edits are logged at this step.
    pub fn clock_k(&self) -> u64 {
        self.ghosts.iter().map(|g| g.sim().step_index()).fold(self.primary.step_index(), u64::max)
    }

    /// The run's clock in seconds, `t_k = k h` (spec §12.1).
    pub fn clock_s(&self) -> f64 {
        self.clock_k() as f64 * self.scenario.h_s
    }

    /// Whether any vehicle still flies.
    pub fn any_running(&self) -> bool {
        self.primary.status() == Status::Running || self.ghosts.iter().any(|g| g.status() == Status::Running)
    }

    /// One step of every vehicle still flying, in lockstep (the primary vehicle first, then
    /// the ghosts in order), each sample handed to `on_sample` with its vehicle; `false` once
    /// none flies. Each vehicle ends on its own (the call that ends a run takes its final
    /// sample's errors): a ghost flies on after the primary vehicle lost control, as its solo
    /// run would.
    #[inline]
    pub fn step(&mut self, mut on_sample: impl FnMut(Seat, &Sample)) -> bool {
        let mut any = false;
        if let Some(s) = self.primary.step() {
            on_sample(Seat::Primary, &s);
            any = true;
        }
        for (index, g) in self.ghosts.iter_mut().enumerate() {
            if let Some(s) = g.step() {
                on_sample(Seat::Ghost { index, id: g.id }, &s);
                any = true;
            }
        }
        any
    }

    /// Whether `edit` keeps the scenario's rules ([`check_edit`] on the scenario as loaded).
    pub fn check(&self, edit: &Edit) -> Result<(), Violation> {
        check_edit(&self.scenario, edit)
    }

    /// Apply `edit` before the next step: to the primary vehicle, then to each ghost (which
    /// takes the shared edits only, [`Ghost::apply`]). Unchecked: the caller checked it
    /// ([`Fleet::check`]) or read it from a checked session log.
    pub fn apply(&mut self, edit: &Edit) {
        self.primary.apply(edit);
        for g in &mut self.ghosts {
            g.apply(edit);
        }
    }

    /// Apply the edits of `cursor` due at the run's clock ([`EditCursor::due`]), in order.
    pub fn apply_due(&mut self, cursor: &mut EditCursor<'_>) {
        for e in cursor.due(self.clock_k()) {
            self.apply(&e.edit);
        }
    }

    /// Fly on from where the fleet stands, with the edits of `log` at their steps, to the end
    /// of every vehicle's run, or until the clock reaches `until_step` (where a live session
    /// stopped; the run's last step is its own stop, so "until N" also takes the final
    /// sample's errors, as a live run that reached its end did).
    pub fn replay(&mut self, log: &[LoggedEdit], until_step: Option<u64>) {
        let until_step = until_step.filter(|&end| end < self.scenario.steps());
        let mut cursor = EditCursor::new(log);
        loop {
            self.apply_due(&mut cursor);
            if until_step.is_some_and(|end| self.clock_k() >= end) || !self.step(|_, _| {}) {
                break;
            }
        }
    }

    /// A ghost of `spec` joining the run where it stands: flown from t = 0 to the run's clock
    /// with the shared edits of `log` (the session's log so far) at their steps, so it is where
    /// a ghost flying from the start would be ([`Ghost::joining`]); once every vehicle's run has
    /// ended, it flies its whole run at once. It takes the first colour no other ghost has.
    /// Returns its index in [`Fleet::ghosts`].
    pub fn add_ghost(&mut self, spec: GhostSpec, log: &[LoggedEdit]) -> Result<usize, JoinError> {
        if self.ghosts.len() + 1 >= MAX_VEHICLES {
            return Err(JoinError::Full);
        }
        let at = if self.any_running() { self.clock_k() } else { u64::MAX };
        let colour = (1..MAX_VEHICLES).find(|c| self.ghosts.iter().all(|g| g.colour != *c)).unwrap_or(1);
        let mut g = Ghost::joining(self.next_ghost_id, &self.scenario, spec, log, at)?;
        g.colour = colour;
        self.next_ghost_id += 1;
        self.ghosts.push(g);
        Ok(self.ghosts.len() - 1)
    }

    /// Stop flying the ghost numbered `id`; returns the index it had, if it flew.
    pub fn remove_ghost(&mut self, id: u32) -> Option<usize> {
        let index = self.ghosts.iter().position(|g| g.id == id)?;
        self.ghosts.remove(index);
        Some(index)
    }

    /// Back to t = 0 with the scenario as loaded. The ghosts fly again from t = 0 too, keeping
    /// their numbers and colours; one the scenario refuses is dropped.
    pub fn restart(&mut self) {
        if let Ok(sim) = Sim::new(&self.scenario, self.controller) {
            self.primary = sim;
        }
        let scenario = &self.scenario;
        self.ghosts = std::mem::take(&mut self.ghosts)
            .into_iter()
            .filter_map(|old| {
                let mut g = Ghost::new(old.id, scenario, old.spec).ok()?;
                g.colour = old.colour;
                Some(g)
            })
            .collect();
    }

    /// Fly `scenario` from t = 0 under its own controller, the ghosts too ([`Fleet::restart`]);
    /// a scenario the primary vehicle refuses leaves the fleet as it was, and says why.
    pub fn load(&mut self, scenario: &Scenario) -> Result<(), Violation> {
        Sim::new(scenario, scenario.controller)?;
        self.scenario = scenario.clone();
        self.controller = scenario.controller;
        self.restart();
        Ok(())
    }
}
