//! A session's `[[edit]]` tables to typed [`LoggedEdit`]s, with the rules a log must keep: one
//! edit key per table, steps that never decrease and stay within the scenario's N, and values
//! that obey the scenario's own rules ([`check_edit`]: gains, disturbance, uncertainty and
//! reference on a copy of the scenario that carries them; a fault by the `[[faults]]` rules).
//! Violations name the key as the file spells it: `edit[2].gains.surface.phi.beta`.

use super::check_edit::check_edit;
use super::convert::{to_controller, to_disturbance, to_gains, to_mode, to_site, to_uncertainty};
use super::error::Violation;
use super::model::Scenario;
use super::session_raw::RawEdit;
use super::shapes::{to_fault, to_reference};
use super::validate::At;
use crate::sim::channels::Rotor;
use crate::sim::simulator::{Edit, LoggedEdit};

/// `v` with its field's leading table `from` (a whole path segment) replaced by `to`.
pub(super) fn rebase(v: Violation, from: &str, to: &str) -> Violation {
    match v.field.strip_prefix(from) {
        Some(rest) if rest.is_empty() || rest.starts_with(['.', '[']) => Violation::new(format!("{to}{rest}"), v.rule),
        _ => v,
    }
}

/// The edits of a log read one at a time, in file order, each checked against the scenario as
/// it comes (a long log is converted as it is read, never held raw in full).
pub(super) struct EditReader<'s> {
    scenario: &'s Scenario,
    n_steps: u64,
    previous_step: Option<u64>,
    /// The typed edits so far.
    pub(super) edits: Vec<LoggedEdit>,
}

impl<'s> EditReader<'s> {
    /// No edits yet, for a log of `scenario`.
    pub(super) fn new(scenario: &'s Scenario) -> EditReader<'s> {
        EditReader { scenario, n_steps: scenario.steps(), previous_step: None, edits: Vec::new() }
    }

    /// The next `[[edit]]` table (`edit[i]`, i = the number read so far).
    pub(super) fn push(&mut self, e: RawEdit) -> Result<(), Violation> {
        let i = self.edits.len();
        if let Some(v) = too_many_edits(i + 1, false) {
            return Err(v);
        }
        let path = format!("edit[{i}]");
        let at = At::new(path.as_str());
        if e.step > self.n_steps {
            at.fail(
                "step",
                format!(
                    "must not exceed the scenario's N = round(duration_s / h_s) = {} (got {})",
                    self.n_steps, e.step
                ),
            )?;
        }
        if let Some(prev) = self.previous_step.filter(|prev| e.step < *prev) {
            at.fail("step", format!("must not be less than the previous edit's step = {prev} (got {})", e.step))?;
        }
        self.previous_step = Some(e.step);
        at.within("t_s", e.t_s, &super::bounds::TIME_S)?;
        let edit = to_edit(&path, &e, self.scenario)?;
        self.edits.push(LoggedEdit { step: e.step, t_s: e.t_s, edit });
        Ok(())
    }
}

/// The rule broken by a log of `count` edits (`exact`: all of them, else at least), if that is
/// more than [`MAX_EDITS`](super::MAX_EDITS), named at the first edit past the limit.
pub(super) fn too_many_edits(count: usize, exact: bool) -> Option<Violation> {
    let max = super::MAX_EDITS;
    let has = if exact { format!("{count}") } else { format!("at least {count}") };
    (count > max).then(|| {
        Violation::new(
            format!("edit[{max}]"),
            format!(
                "is one edit too many: a session log holds at most {max} edits (this one has {has}); split the \
                 session or drop edits"
            ),
        )
    })
}

/// The typed ghosts of `raw` (`ghost[i]`), their gains checked by the scenario's rules.
pub(super) fn to_ghosts(
    raw: &[super::session_raw::RawGhost],
    scenario: &Scenario,
) -> Result<Vec<crate::sim::ghost::GhostSpec>, Violation> {
    if raw.len() + 1 > crate::sim::ghost::MAX_VEHICLES {
        return Err(Violation::new(
            "ghost",
            format!("{} ghosts; at most {} fly beside the vehicle", raw.len(), crate::sim::ghost::MAX_VEHICLES - 1),
        ));
    }
    raw.iter()
        .enumerate()
        .map(|(i, g)| {
            let path = format!("ghost[{i}]");
            let controller = to_controller(Some(&g.controller))
                .map_err(|v| rebase(v, "controller", &format!("{path}.controller")))?;
            let gains = match &g.gains {
                Some(raw) => {
                    let gains = to_gains(raw).map_err(|v| rebase(v, "controllers", &format!("{path}.gains")))?;
                    check_edit(scenario, &Edit::Gains(gains.into()))
                        .map_err(|v| rebase(v, "controllers", &format!("{path}.gains")))?;
                    Some(gains)
                }
                None => None,
            };
            Ok(crate::sim::ghost::GhostSpec { controller, gains })
        })
        .collect()
}

/// `end_step` lies within the scenario's N and at or after the last edit.
pub(super) fn check_end_step(end_step: u64, edits: &[LoggedEdit], scenario: &Scenario) -> Result<(), Violation> {
    let at = At::new("");
    let n_steps = scenario.steps();
    if end_step > n_steps {
        at.fail(
            "end_step",
            format!("must not exceed the scenario's N = round(duration_s / h_s) = {n_steps} (got {end_step})"),
        )?;
    }
    match edits.last() {
        Some(last) if end_step < last.step => {
            at.fail("end_step", format!("must not be less than the last edit's step = {} (got {end_step})", last.step))
        }
        _ => Ok(()),
    }
}

/// The one edit of the `[[edit]]` table at `path`.
fn to_edit(path: &str, e: &RawEdit, scenario: &Scenario) -> Result<Edit, Violation> {
    let keys = e.present();
    if keys.len() > 1 {
        return Err(Violation::new(
            path,
            format!(
                "holds {} edits (`{}`); an [[edit]] holds exactly one of {}",
                keys.len(),
                keys.join("`, `"),
                RawEdit::KEYS.join(", ")
            ),
        ));
    }
    let at = At::new(path);
    let key = |k: &str| format!("{path}.{k}");
    // The edit checked by the scenario's rules ([`check_edit`]), named at its key in the log.
    let check = |edit: Edit, table: &str, edit_key: &str| {
        check_edit(scenario, &edit).map(|()| edit).map_err(|v| rebase(v, table, &key(edit_key)))
    };
    if let Some(name) = &e.controller {
        return to_controller(Some(name))
            .map(Edit::Controller)
            .map_err(|v| rebase(v, "controller", &key("controller")));
    }
    if let Some(raw) = &e.gains {
        let gains = to_gains(raw).map_err(|v| rebase(v, "controllers", &key("gains")))?;
        return check(Edit::Gains(gains.into()), "controllers", "gains");
    }
    if let Some(raw) = &e.inject_fault {
        let fault = to_fault(0, raw, None).map_err(|v| rebase(v, "faults[0]", &key("inject_fault")))?;
        // Not bounded by the run: a fault injected live may end, or even start, after T.
        return check(Edit::InjectFault(fault), "inject_fault", "inject_fault");
    }
    if let Some(clear) = e.clear_faults {
        if !clear {
            at.fail("clear_faults", "must be true (`clear_faults = true` removes every fault; got false)")?;
        }
        return Ok(Edit::ClearFaults);
    }
    if let Some(n) = e.clear_fault {
        let rotor = u8::try_from(n).ok().and_then(Rotor::new);
        return match rotor {
            Some(r) => Ok(Edit::ClearFault(r)),
            None => Err(Violation::new(key("clear_fault"), format!("must be an actuator number 1..4 (got {n})"))),
        };
    }
    if let Some(raw) = &e.disturbance {
        return check(Edit::Disturbance(to_disturbance(raw)), "disturbance", "disturbance");
    }
    if let Some(raw) = &e.uncertainty {
        return check(Edit::Uncertainty(to_uncertainty(raw)), "uncertainty", "uncertainty");
    }
    if let Some(raw) = &e.reference {
        let reference = to_reference(Some(&**raw)).map_err(|v| rebase(v, "reference", &key("reference")))?;
        return check(Edit::Reference(reference), "reference", "reference");
    }
    if let Some(m) = e.mode {
        return Ok(Edit::Mode(to_mode(m)));
    }
    if let Some(s) = e.site {
        return Ok(Edit::Site(to_site(s)));
    }
    Err(Violation::new(path, format!("holds no edit; an [[edit]] holds exactly one of {}", RawEdit::KEYS.join(", "))))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rebase_replaces_whole_leading_segments_only() {
        let v = |field: &str| Violation::new(field, "rule");
        assert_eq!(
            rebase(v("controllers.surface.phi.beta"), "controllers", "edit[2].gains").field,
            "edit[2].gains.surface.phi.beta"
        );
        assert_eq!(
            rebase(v("faults[0].end_s"), "faults[0]", "edit[1].inject_fault").field,
            "edit[1].inject_fault.end_s"
        );
        assert_eq!(rebase(v("controller"), "controller", "edit[0].controller").field, "edit[0].controller");
        // `controllers.…` does not start with the segment `controller`.
        assert_eq!(rebase(v("controllers.pid.z.kp"), "controller", "x").field, "controllers.pid.z.kp");
    }
}
