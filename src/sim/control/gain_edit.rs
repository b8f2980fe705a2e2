//! A gain set as a live edit and a session log keep it: the parameters that differ from spec
//! §9's defaults, not a full copy of every gain (issue 11, item 7: a 31 MiB log of one-key gain
//! edits held 11 kB per edit in memory).
//!
//! The meaning is unchanged: a [`GainEdit`] stands for one complete [`ControllerGains`] (a
//! session log's `gains` table is spec §9's defaults with the table's keys over them), and
//! [`GainEdit::gains`] rebuilds it exactly, bit for bit. Only its storage is sparse: 16 bytes per
//! parameter that differs from its default.

// Every numeric gain of the built-ins, with how to read and write it: their declarations.
use super::builtins::PARAMS;
use super::gains::{BreachPolicy, ControllerGains};
use super::registry::{self, LawId};
use crate::sim::channels::Channel;

/// One parameter that differs from its default.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Change {
    param: u8,
    channel: Channel,
    value: f64,
}

/// One parameter of a registered law ([`registry`]) that differs from its declared default.
#[derive(Clone, Copy, Debug, PartialEq)]
struct LawChange {
    law: LawId,
    param: u8,
    channel: Channel,
    value: f64,
}

/// A complete gain set, stored as the parameters that differ from spec §9's defaults
/// ([`ControllerGains::default`]; a registered law's declared defaults) and the breach policy.
#[derive(Clone, Debug, PartialEq)]
pub struct GainEdit {
    policy: BreachPolicy,
    changes: Box<[Change]>,
    law_changes: Box<[LawChange]>,
}

impl GainEdit {
    /// The edit that sets `gains`.
    pub fn of(gains: &ControllerGains) -> GainEdit {
        let defaults = ControllerGains::default();
        let mut changes = Vec::new();
        for (i, p) in PARAMS.iter().enumerate() {
            for c in Channel::ALL {
                let value = (p.get)(gains, c);
                // Bits, not `==`: -0.0 and 0.0 (or any NaN) must come back as they were.
                if value.to_bits() != (p.get)(&defaults, c).to_bits() {
                    changes.push(Change { param: i as u8, channel: c, value });
                }
            }
        }
        let mut law_changes = Vec::new();
        for (law, spec) in registry::laws() {
            for c in Channel::ALL {
                for (p, value) in gains.laws.params(law, c).into_iter().enumerate() {
                    if value.to_bits() != spec.params[p].default_for(c).to_bits() {
                        law_changes.push(LawChange { law, param: p as u8, channel: c, value });
                    }
                }
            }
        }
        GainEdit {
            policy: gains.breach_policy,
            changes: changes.into_boxed_slice(),
            law_changes: law_changes.into_boxed_slice(),
        }
    }

    /// The gain set this edit sets, exactly as given to [`GainEdit::of`].
    pub fn gains(&self) -> ControllerGains {
        let mut g = ControllerGains { breach_policy: self.policy, ..ControllerGains::default() };
        for change in self.changes.iter() {
            if let Some(p) = PARAMS.get(usize::from(change.param)) {
                (p.set)(&mut g, change.channel, change.value);
            }
        }
        for l in self.law_changes.iter() {
            g.laws.set(l.law, l.channel, usize::from(l.param), l.value);
        }
        g
    }

    /// How many parameters differ from their defaults (what the edit stores).
    pub fn changed(&self) -> usize {
        self.changes.len() + self.law_changes.len()
    }
}

impl From<ControllerGains> for GainEdit {
    fn from(gains: ControllerGains) -> GainEdit {
        GainEdit::of(&gains)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_parameter_round_trips_and_only_changes_are_stored() {
        let d = ControllerGains::default();
        assert_eq!(GainEdit::of(&d).changed(), 0);
        assert_eq!(GainEdit::of(&d).gains(), d);
        for (i, p) in PARAMS.iter().enumerate() {
            for c in Channel::ALL {
                let mut g = d;
                (p.set)(&mut g, c, 1234.5 + i as f64);
                let e = GainEdit::of(&g);
                assert_eq!((e.changed(), e.gains()), (1, g), "parameter {i} on {}", c.name());
            }
        }
        let mut g = d;
        g.breach_policy = BreachPolicy::Rearm;
        g.barrier.phi.dead_zone = -0.0;
        let back = GainEdit::of(&g).gains();
        assert_eq!(back.breach_policy, BreachPolicy::Rearm);
        assert!(back.barrier.phi.dead_zone.is_sign_negative());
    }

    #[test]
    fn registered_law_parameters_round_trip() {
        let d = ControllerGains::default();
        let (id, spec) = registry::find("stsmc").unwrap();
        for p in 0..spec.params.len() {
            for c in Channel::ALL {
                let mut g = d;
                g.laws.set(id, c, p, 77.5);
                let e = GainEdit::of(&g);
                assert_eq!((e.changed(), e.gains()), (1, g), "stsmc parameter {p} on {}", c.name());
            }
        }
        let mut g = d;
        g.laws.set(id, Channel::Z, 0, spec.params[0].default_for(Channel::Z));
        assert_eq!(GainEdit::of(&g).changed(), 0, "a value set to its default is no change");
    }

    #[test]
    fn the_table_holds_every_gain_once() {
        // 27 numbers per channel: a field added to a law's gains and not declared in
        // `builtins::PARAMS` fails this count.
        // The registered laws' table (issue 13) is carried apart, by the registry's declarations.
        let per_channel = [4, 6, 3, 6, 4, 4].iter().sum::<usize>();
        assert_eq!(PARAMS.len(), per_channel);
        assert_eq!(
            size_of::<ControllerGains>(),
            per_channel * 4 * 8 + 8 + size_of::<super::super::law_gains::LawGains>(),
            "ControllerGains changed shape: declare the new gain in builtins::PARAMS"
        );
    }
}
