//! What a reset keeps (issue 17, item 2): the ghosts fly again from t = 0, or go, as the run
//! panel's "keep ghosts" box says; and a ghost that would fly exactly what the vehicle flies
//! after the reset (the scenario's law with its gains: a teacher who switched the vehicle and
//! added the file's law as a ghost) goes too, so that one name never shows twice.

use crate::sim::ghost::GhostSpec;
use crate::sim::scenario::Scenario;

/// The ghosts (id, label), of those flying (id, label, spec), that a reset of a run of
/// `scenario` removes: all of them unless `keep`, else those that would duplicate the vehicle.
pub fn ghosts_dropped_at_reset<'a>(
    ghosts: impl IntoIterator<Item = (u32, &'a str, &'a GhostSpec)>,
    scenario: &Scenario,
    keep: bool,
) -> Vec<(u32, String)> {
    ghosts
        .into_iter()
        .filter(|(_, _, g)| {
            !keep || (g.controller == scenario.controller && g.gains.is_none_or(|own| own == scenario.gains))
        })
        .map(|(id, label, _)| (id, label.to_string()))
        .collect()
}

impl super::session::Session {
    /// Before a reset: remove the ghosts it does not keep ([`ghosts_dropped_at_reset`]), and
    /// say which when the box said to keep them.
    pub(super) fn drop_ghosts_at_reset(&mut self) {
        let ghosts = self.snapshot.ghosts.iter().map(|g| (g.id, g.label.as_str(), &g.spec));
        let keep = self.ui.reset_keeps_ghosts;
        let dropped = ghosts_dropped_at_reset(ghosts, &self.scenario, keep);
        for (id, _) in &dropped {
            self.try_send(crate::runtime::Command::RemoveGhost(*id));
        }
        if keep && !dropped.is_empty() {
            let names: Vec<&str> = dropped.iter().map(|(_, l)| l.as_str()).collect();
            self.ui.status = Some(format!("reset: removed {} (it would fly what the vehicle flies)", names.join(", ")));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::control::ControllerKind;

    #[test]
    fn a_reset_keeps_the_ghosts_but_never_one_that_flies_what_the_vehicle_will() {
        let s = crate::sim::scenario::builtin_default().unwrap_or_else(|e| panic!("{e}"));
        let mut tuned = s.gains;
        tuned.barrier.get_mut(crate::sim::channels::Channel::Phi).epsilon *= 2.0;
        let specs = [
            GhostSpec::of(ControllerKind::AbftsmcSign),
            GhostSpec::of(s.controller),
            GhostSpec { controller: s.controller, gains: Some(tuned) },
            GhostSpec { controller: s.controller, gains: Some(s.gains) },
        ];
        let ghosts = || specs.iter().enumerate().map(|(i, g)| (i as u32 + 1, "g", g));
        let dropped: Vec<u32> = ghosts_dropped_at_reset(ghosts(), &s, true).into_iter().map(|(id, _)| id).collect();
        assert_eq!(dropped, [2, 4], "the scenario's law with its gains duplicates the vehicle");
        assert_eq!(ghosts_dropped_at_reset(ghosts(), &s, false).len(), 4);
        assert!(ghosts_dropped_at_reset([], &s, false).is_empty());
    }
}
