//! Jump to t (issue 17, item 2; [`Command::Seek`]): the run flies again from t = 0 at speed
//! max, its logged edits before the target step applied at their steps, exactly as a replay
//! flies a session log (`Fleet::replay`); at the target it goes on as it went before the jump
//! (paused or flying, at its pace, under a script's hold). The samples go to the views as in
//! any flight, so the plots and trails fill in on the way.

use std::collections::VecDeque;
use std::sync::PoisonError;

use super::{LoggedEdit, Speed, Worker};

/// A jump under way.
pub(super) struct Seek {
    /// The pace, pause and hold to go back to at the target.
    speed: Speed,
    paused: bool,
    hold: Option<u64>,
    /// The edits still to apply, in step order.
    edits: VecDeque<LoggedEdit>,
}

impl Worker {
    /// Start a jump to step `k`.
    pub(super) fn seek(&mut self, k: u64) {
        let edits: VecDeque<LoggedEdit> = {
            let log = self.log.lock().unwrap_or_else(PoisonError::into_inner);
            log.iter().filter(|e| e.step < k).cloned().collect()
        };
        // A jump during a jump keeps what the first one started from.
        let (speed, paused, hold) =
            self.seek.take().map_or((self.speed, self.paused, self.hold), |s| (s.speed, s.paused, s.hold));
        self.fleet.restart();
        self.restarted();
        self.seek = Some(Seek { speed, paused, hold, edits });
        self.speed = Speed::Max;
        self.hold = Some(k);
        self.paused = false;
        // Edits at step 0 come before the first step.
        self.replay_due();
    }

    /// Apply (and log again) the jump's edits due at the run's clock.
    pub(super) fn replay_due(&mut self) {
        let k = self.fleet.clock_k();
        while let Some(e) = self
            .seek
            .as_mut()
            .and_then(|s| s.edits.front().is_some_and(|e| e.step <= k).then(|| s.edits.pop_front()))
            .flatten()
        {
            self.log_and_apply(e.edit);
        }
    }

    /// The target reached (or every vehicle ended before it): on as before the jump.
    pub(super) fn seek_done(&mut self) {
        if let Some(s) = self.seek.take() {
            (self.speed, self.paused, self.hold) = (s.speed, s.paused, s.hold);
            self.repace();
        }
    }
}
