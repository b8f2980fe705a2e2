//! One check for a live edit: the scenario's own rules on a changed copy of the scenario.

use super::error::Violation;
use super::model::Scenario;
use super::validate::{At, validate, validate_fault};
use crate::sim::simulator::Edit;

/// Whether `edit` keeps the rules of `scenario`'s file: the scenario with the edit's value in
/// place of its own (gains, disturbance, uncertainty, reference) must pass [`validate`]; an
/// injected fault must keep the `[[faults]]` rules, without the bound of the run (a fault
/// injected live may end, or even start, after T). A controller switch, clearing faults, the
/// mode and the fault site are always valid (their values are typed).
///
/// `scenario` is the one flown as loaded (itself valid), so the rule broken is the edit's. The
/// violation names the key as a scenario file spells it: `controllers.…` for gains,
/// `disturbance.…`, `uncertainty.…`, `reference.…`, `inject_fault.…` for a fault. The session
/// log reader, the panels, scripts and the runtime all check edits here.
pub fn check_edit(scenario: &Scenario, edit: &Edit) -> Result<(), Violation> {
    let changed = |change: &dyn Fn(&mut Scenario)| {
        let mut copy = scenario.clone();
        change(&mut copy);
        validate(&copy)
    };
    match edit {
        Edit::Gains(g) => {
            let gains = g.gains();
            changed(&|s| s.gains = gains)
        }
        Edit::Disturbance(d) => changed(&|s| s.disturbance = *d),
        Edit::Uncertainty(u) => changed(&|s| s.uncertainty = *u),
        Edit::Reference(r) => changed(&|s| s.reference = r.clone()),
        Edit::InjectFault(f) => validate_fault(&At::new("inject_fault"), f, None),
        Edit::Controller(_) | Edit::ClearFaults | Edit::ClearFault(_) | Edit::Mode(_) | Edit::Site(_) => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::channels::{Channel, Rotor};
    use crate::sim::faults::{Fault, FaultShape};

    #[test]
    fn an_edit_is_checked_by_the_rule_its_value_would_break_in_the_file() {
        let s = super::super::builtin_default().unwrap_or_else(|e| panic!("{e}"));
        let mut gains = s.gains;
        gains.surface.get_mut(Channel::Phi).beta = 3.0;
        let v = check_edit(&s, &Edit::Gains(gains.into())).err().unwrap_or_else(|| panic!("gains accepted"));
        assert_eq!(v.field, "controllers.surface.phi.beta", "{v}");
        let mut d = s.disturbance;
        d.amplitude_scale = -1.0;
        let v = check_edit(&s, &Edit::Disturbance(d)).err().unwrap_or_else(|| panic!("disturbance accepted"));
        assert_eq!(v.field, "disturbance.amplitude_scale", "{v}");
        let rotor = Rotor::new(1).unwrap_or_else(|| panic!("rotor 1"));
        let fault =
            Fault { actuator: rotor, start_s: 2.0, end_s: Some(1.0), shape: FaultShape::Step { effectiveness: 0.5 } };
        let v = check_edit(&s, &Edit::InjectFault(fault)).err().unwrap_or_else(|| panic!("fault accepted"));
        assert_eq!(v.field, "inject_fault.end_s", "{v}");
        // After T is fine live.
        let late = Fault { start_s: s.duration_s + 5.0, end_s: None, ..fault };
        assert_eq!(check_edit(&s, &Edit::InjectFault(late)), Ok(()));
        assert_eq!(check_edit(&s, &Edit::ClearFaults), Ok(()));
        assert_eq!(check_edit(&s, &Edit::Gains(s.gains.into())), Ok(()));
    }
}
