//! The edit cursor: a session's logged edits handed out at their steps, each once, in log order.

use std::borrow::Cow;

use crate::sim::simulator::LoggedEdit;

/// A position in a session's log of edits ([`LoggedEdit`]s, in order of their step, as a live
/// session logs them and a session file keeps them): [`EditCursor::due`] hands out the edits
/// that apply before step k, each once. An edit logged at step k applies after step k − 1 and
/// before step k, between two steps (spec §12.2: nothing changes inside a step), so a replay
/// asks for the edits due at k right before it takes step k.
#[derive(Clone, Debug)]
pub struct EditCursor<'a> {
    log: Cow<'a, [LoggedEdit]>,
    next: usize,
}

impl<'a> EditCursor<'a> {
    /// A cursor at the start of `log` (borrowed, or owned when the cursor outlives it).
    pub fn new(log: impl Into<Cow<'a, [LoggedEdit]>>) -> EditCursor<'a> {
        EditCursor { log: log.into(), next: 0 }
    }

    /// The edits not handed out yet that are due at step `k` (logged at a step ≤ `k`), in log
    /// order; the cursor moves past them. It stops at the first edit logged after `k`: a log
    /// is in step order, and an edit never overtakes one logged before it.
    pub fn due(&mut self, k: u64) -> &[LoggedEdit] {
        let start = self.next;
        let n = self.log[start..].iter().take_while(|e| e.step <= k).count();
        self.next = start + n;
        &self.log[start..self.next]
    }

    /// Every edit not handed out yet, whatever its step; the cursor moves to the end.
    pub fn rest(&mut self) -> &[LoggedEdit] {
        let start = self.next;
        self.next = self.log.len();
        &self.log[start..]
    }

    /// How many edits were handed out so far.
    pub fn handed_out(&self) -> usize {
        self.next
    }

    /// The whole log.
    pub fn log(&self) -> &[LoggedEdit] {
        &self.log
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::simulator::Edit;

    fn at(step: u64) -> LoggedEdit {
        LoggedEdit { step, t_s: step as f64 * 1e-3, edit: Edit::ClearFaults }
    }

    #[test]
    fn edits_come_at_their_step_and_only_once() {
        let log = [at(0), at(2), at(2), at(5)];
        let mut c = EditCursor::new(&log[..]);
        assert_eq!(c.due(0), &log[..1]);
        assert!(c.due(0).is_empty(), "handed out once");
        assert!(c.due(1).is_empty());
        assert_eq!(c.due(2), &log[1..3], "two edits of one step, in log order");
        assert_eq!(c.handed_out(), 3);
        assert!(c.due(4).is_empty());
        // A step skipped over: the late edit comes at the next look.
        assert_eq!(c.due(9), &log[3..]);
        assert!(c.due(u64::MAX).is_empty());
        assert_eq!(c.handed_out(), 4);
    }

    #[test]
    fn the_rest_is_everything_not_handed_out() {
        let log = vec![at(1), at(3), at(7)];
        let mut c = EditCursor::new(log.clone());
        assert_eq!(c.due(1).len(), 1);
        assert_eq!(c.rest(), &log[1..]);
        assert!(c.rest().is_empty());
        assert_eq!(c.log(), &log[..]);
    }
}
