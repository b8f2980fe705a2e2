//! Command-line overrides of a scenario's values (`--h`, `--duration`, `--mode`, `--site`),
//! checked again by the scenario rules after they are applied. Reading the file is
//! [`crate::files::read`]'s job; this stays with the batch commands that take the flags (the
//! binary's `cli` parses them, but integration tests and benches apply them through the library).

use crate::files::LoadError;
use crate::sim::faults::FaultSite;
use crate::sim::scenario::{Mode, Scenario, validate};

/// Values given on the command line that replace the file's (`--h`, `--duration`, `--mode`,
/// `--site`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Overrides {
    /// `--h`: step h (s).
    pub h_s: Option<f64>,
    /// `--duration`: run length T (s).
    pub duration_s: Option<f64>,
    /// `--mode`.
    pub mode: Option<Mode>,
    /// `--site`.
    pub site: Option<FaultSite>,
}

impl Overrides {
    /// Applies the overrides to `s` and validates the result again (e.g. a fault time beyond a
    /// shortened `--duration` is refused). On error `s` is unchanged.
    pub fn apply(&self, s: &mut Scenario) -> Result<(), LoadError> {
        let mut out = s.clone();
        let mut flags = Vec::new();
        if let Some(h) = self.h_s {
            out.h_s = h;
            flags.push("--h");
        }
        if let Some(d) = self.duration_s {
            out.duration_s = d;
            flags.push("--duration");
        }
        if let Some(m) = self.mode {
            out.mode = m;
            flags.push("--mode");
        }
        if let Some(site) = self.site {
            out.site = site;
            flags.push("--site");
        }
        validate(&out).map_err(|violation| {
            let flag = match violation.field.as_str() {
                "h_s" if self.h_s.is_some() => "--h".to_string(),
                "duration_s" if self.duration_s.is_some() => "--duration".to_string(),
                _ => format!("after {}", flags.join(", ")),
            };
            LoadError::Override { flag, violation }
        })?;
        *s = out;
        Ok(())
    }
}
