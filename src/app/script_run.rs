//! Running a `--script` (parsed by [`super::script`]): each frame, the actions whose time the
//! run in flight has reached, applied to the window's session as a user's would be.
//!
//! The simulation is held at the next action's step ([`Command::HoldAt`]), so that however
//! fast it flies (speed max) an action runs at its own time and a screenshot shows exactly
//! that time: the window waits one frame at the hold (that frame's telemetry then holds every
//! sample up to it), runs what is due, one screenshot per frame, and moves the hold on
//! (issue 16, item 5). The last action releases it.

use crate::runtime::Command;
use crate::sim::simulator::Edit;
use crate::ui::tune::TuneRequest;

use super::AppOptions;
use super::script::Action;
use super::session::Session;

/// Where a script stands: the next action, and the run it waits for after a reset or load.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct ScriptRunner {
    next: usize,
    wait_run: Option<u64>,
    /// After a ghost was sent: hold until this many ghosts fly, or until this frame (a ghost
    /// the runtime refused never comes), so the commands after it see it (a saved log holds it).
    wait_ghosts: Option<(usize, u64)>,
    /// The step the simulation is held at (the next action's), as last sent.
    hold: Option<u64>,
    /// The hold was reached in an earlier frame: this frame's view has every sample up to it.
    settled: bool,
    /// The time step (s) of the run the next action belongs to (a load may change it).
    h_s: Option<f64>,
}

/// The most frames a script waits for a ghost it sent to fly.
const GHOST_WAIT_FRAMES: u64 = 30;

/// The first step at or after `t_s` on a grid of `h_s`.
fn step_at(t_s: f64, h_s: f64) -> u64 {
    (t_s / h_s - 1e-9).ceil().max(0.0) as u64
}

impl Session {
    /// Apply the script's actions that are due at the simulation's time now.
    pub(super) fn run_script(&mut self, options: &AppOptions) {
        let Some(script) = &options.script else { return };
        let h_s = *self.script.h_s.get_or_insert(self.scenario.h_s);
        self.hold_next(&script.steps, h_s);
        // After a scripted reset or load, wait for the new run: its clock starts at 0.
        if self.script.wait_run.is_some_and(|r| self.run < r) {
            return;
        }
        if let Some((n, until)) = self.script.wait_ghosts {
            if self.snapshot.ghosts.len() < n && self.frames < until {
                return;
            }
            self.script.wait_ghosts = None;
        }
        let t = self.snapshot.time_s;
        match script.steps.get(self.script.next) {
            Some((at, _)) if *at <= t + 1e-12 => {
                if !self.script.settled {
                    // Reached: one frame more, so the view holds every sample up to it.
                    self.script.settled = true;
                    return;
                }
            }
            _ => return,
        }
        while let Some((at, action)) = script.steps.get(self.script.next).cloned() {
            if at > t + 1e-12 {
                break;
            }
            // A tune's result is waited for: the script holds until the search has ended.
            if matches!(action, Action::TuneGhost | Action::TuneApply) && self.ui.tune.job.is_some() {
                break;
            }
            self.script.next += 1;
            // A jump is a new run too: its clock comes back at the target.
            let action = match action {
                Action::Seek(t) => Action::Sim(Command::Seek(step_at(t, self.scenario.h_s))),
                a => a,
            };
            if let Action::Sim(c @ (Command::Reset | Command::Load(_) | Command::Seek(_))) = action {
                if let Command::Load(s) = &c {
                    self.script.h_s = Some(s.h_s);
                }
                self.script.wait_run = Some(self.run + 1);
                self.dispatch(c);
                // The new run is held at its first action's time from its first step.
                self.script.settled = false;
                self.hold_next(&script.steps, self.script.h_s.unwrap_or(h_s));
                return;
            }
            let sends_ghost = matches!(action, Action::AddGhost(_) | Action::TuneGhost);
            let shot = matches!(action, Action::Screenshot(_));
            self.apply(action);
            if sends_ghost {
                self.script.wait_ghosts = Some((self.snapshot.ghosts.len() + 1, self.frames + GHOST_WAIT_FRAMES));
                break;
            }
            if shot {
                // One screenshot per frame: the next one (even at the same time) in the next.
                break;
            }
        }
        // This frame shows what was read at its start; the simulation may go on meanwhile.
        self.hold_next(&script.steps, h_s);
    }

    /// Hold the simulation at the next action's step (release it after the last one); sent
    /// only when it changes.
    fn hold_next(&mut self, steps: &[(f64, Action)], h_s: f64) {
        let want = steps.get(self.script.next).map(|(at, _)| step_at(*at, h_s));
        if want != self.script.hold {
            let c = want.map_or(Command::Release, Command::HoldAt);
            if self.sim.send(c) {
                self.script.hold = want;
                self.script.settled = false;
            }
        }
    }

    pub(super) fn apply(&mut self, action: Action) {
        match action {
            Action::Sim(c) => self.dispatch(c),
            Action::Seek(t) => self.dispatch(Command::Seek(step_at(t, self.scenario.h_s))),
            Action::Freeze(true) => self.view.freeze(),
            Action::Freeze(false) => self.view.unfreeze(),
            Action::SetEpsilon(_) | Action::SetZeta(_) => {
                let mut g = self.ui.gains;
                for c in crate::sim::channels::Channel::ALL {
                    let b = g.barrier.get_mut(c);
                    match action {
                        Action::SetEpsilon(e) => b.epsilon = e,
                        Action::SetZeta(z) => b.zeta_ratio = z,
                        _ => {}
                    }
                }
                match crate::ui::gains::check_gains(&self.scenario, &g) {
                    Ok(()) => {
                        self.ui.gains = g;
                        self.dispatch(Command::Edit(Edit::Gains(g.into())));
                    }
                    Err(e) => self.ui.status = Some(format!("script: barrier gains refused: {e}")),
                }
            }
            Action::Camera(p) => self.ui.camera_preset = p,
            Action::Screenshot(path) => self.pending_screenshot = Some(path),
            Action::Plot(tab) => self.ui.plot_tab = tab,
            Action::SaveLog(path) => {
                self.ui.requests.save_log = true;
                self.ui.requests.log_path = path;
            }
            Action::RecordLog(path) => {
                self.ui.requests.toggle_log_recording = true;
                self.ui.requests.log_path = path;
            }
            Action::RenderVideo(path) => {
                self.ui.requests.render_video = true;
                self.ui.requests.video_path = path;
            }
            Action::AddGhost(k) => {
                self.dispatch(Command::AddGhost(Box::new(crate::sim::ghost::GhostSpec::of(k))));
            }
            Action::Tune { entries, budget } => {
                let t = &mut self.ui.tune;
                t.ticked = entries.clone();
                let budget = budget.unwrap_or(t.budget);
                t.budget = budget;
                let kind = self.snapshot.report.controller;
                self.tune_requested(TuneRequest::Start { kind, gains: Box::new(self.ui.gains), entries, budget });
                // Shown as running from this frame on (the script's waits see it).
                self.follow_tune();
            }
            Action::TuneCancel => self.tune_requested(TuneRequest::Cancel),
            Action::TuneGhost => {
                if let Some(c) = crate::ui::tune::fly_ghost(&mut self.ui.tune) {
                    self.dispatch(c);
                }
            }
            Action::TuneApply => {
                let kind = self.snapshot.report.controller;
                if let Some(c) = crate::ui::tune::apply_tuned(&mut self.ui, &self.scenario, kind) {
                    self.dispatch(c);
                }
            }
            Action::RemoveGhost(k) => {
                if let Some(g) = self.snapshot.ghosts.iter().find(|g| g.spec.controller == k) {
                    self.dispatch(Command::RemoveGhost(g.id));
                }
            }
        }
    }
}
