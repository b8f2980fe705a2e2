//! The tune panel's requests carried out after the egui pass (issue 15, item 4): a start builds
//! the window's spec (`tune::window::window_spec`, the scenario flying with the panel's gains)
//! and hands it to the background search ([`super::tune_job`]); each frame its progress is shown
//! in the panel, and its end leaves the result there to fly as a ghost or apply.

use crate::tune::window::window_spec;
use crate::ui::tune::TuneRequest;

use super::tune_job::{Poll, window_jobs};

/// The side panel's section holding the panel (opened when a tune starts).
const SECTION: &str = "tune";

impl super::session::Session {
    /// Carry out the panel's request.
    pub(super) fn tune_requested(&mut self, request: TuneRequest) {
        let t = &mut self.ui.tune;
        match request {
            TuneRequest::Start { kind, gains, entries, budget } => {
                let started = window_spec(&self.scenario, &gains, kind, &entries)
                    .and_then(|spec| self.tune_job.start(spec, *gains, budget, window_jobs()));
                t.message = Some(match started {
                    Ok(()) => {
                        t.result = None;
                        self.ui.sections.insert(SECTION.into(), true);
                        format!("tuning {} of {}'s gains ({budget} candidates)", entries.len(), kind.name())
                    }
                    Err(e) => format!("not started: {e}"),
                });
            }
            TuneRequest::Cancel => self.tune_job.cancel(),
        }
    }

    /// Follow the background search: its progress in the panel; when it ends, its result.
    pub(super) fn follow_tune(&mut self) {
        let t = &mut self.ui.tune;
        match self.tune_job.poll() {
            Poll::Idle => t.job = None,
            Poll::Running(p) => t.job = Some(p),
            Poll::Ended(Ok(r)) => {
                t.job = None;
                t.message = Some(format!(
                    "tuned: cost {:.4}, from {:.4} at the start, in {} candidates{}",
                    r.tuned_cost,
                    r.start_cost,
                    r.evals,
                    if r.interrupted { " (cancelled: the best so far)" } else { "" }
                ));
                t.result = Some(*r);
            }
            Poll::Ended(Err(e)) => {
                t.job = None;
                t.message = Some(format!("the tune stopped: {e}"));
            }
        }
    }
}
