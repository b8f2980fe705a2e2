//! The rules a typed [`Scenario`] must satisfy, whether it came from a file or from command-line
//! overrides (spec §9 last paragraph; issue 2). Every number must be finite.

use super::error::Violation;
use super::model::{MAX_FAULTS, MAX_STEPS, Scenario};
use super::validate_gains::validate_gains;
use crate::sim::faults::{Fault, FaultShape};
use crate::sim::reference::Reference;

/// The result of one check.
pub(super) type Check = Result<(), Violation>;

/// Checks on the keys of one table, named by the table's dotted path (empty for the top level).
pub(super) struct At {
    table: String,
}

impl At {
    /// The table at dotted path `table`.
    pub(super) fn new(table: impl Into<String>) -> At {
        At { table: table.into() }
    }

    /// A violation of `rule` by `key` of this table.
    pub(super) fn fail(&self, key: &str, rule: impl Into<String>) -> Check {
        let field = if self.table.is_empty() { key.to_string() } else { format!("{}.{key}", self.table) };
        Err(Violation::new(field, rule))
    }

    /// `v` is a finite number.
    pub(super) fn finite(&self, key: &str, v: f64) -> Check {
        if v.is_finite() { Ok(()) } else { self.fail(key, format!("must be a finite number (got {v})")) }
    }

    /// Every component of `v` is finite.
    pub(super) fn finite3(&self, key: &str, v: [f64; 3]) -> Check {
        match v.iter().find(|x| !x.is_finite()) {
            None => Ok(()),
            Some(x) => self.fail(key, format!("must hold finite numbers (got {x})")),
        }
    }

    /// `v > 0`.
    pub(super) fn positive(&self, key: &str, v: f64) -> Check {
        self.finite(key, v)?;
        if v > 0.0 { Ok(()) } else { self.fail(key, format!("must be > 0 (got {v})")) }
    }

    /// `v ≥ 0`.
    pub(super) fn non_negative(&self, key: &str, v: f64) -> Check {
        self.finite(key, v)?;
        if v >= 0.0 { Ok(()) } else { self.fail(key, format!("must be >= 0 (got {v})")) }
    }

    /// `0 ≤ v ≤ 1`.
    pub(super) fn unit_interval(&self, key: &str, v: f64) -> Check {
        self.finite(key, v)?;
        if (0.0..=1.0).contains(&v) { Ok(()) } else { self.fail(key, format!("must be in [0, 1] (got {v})")) }
    }

    /// `lo < v < hi`.
    pub(super) fn open(&self, key: &str, lo: f64, v: f64, hi: f64) -> Check {
        self.finite(key, v)?;
        if lo < v && v < hi { Ok(()) } else { self.fail(key, format!("must satisfy {lo} < {key} < {hi} (got {v})")) }
    }
}

/// Checks every rule on `s` and returns the first one broken, with the file's dotted path.
pub fn validate(s: &Scenario) -> Result<(), Violation> {
    let top = At::new("");
    if s.name.trim().is_empty() {
        return top.fail("name", "must not be empty");
    }
    top.positive("duration_s", s.duration_s)?;
    top.positive("h_s", s.h_s)?;
    if s.h_s > s.duration_s {
        return top.fail("h_s", format!("must not exceed duration_s = {} (got {})", s.duration_s, s.h_s));
    }
    let ratio = s.duration_s / s.h_s;
    let steps = ratio.round();
    // T must be a whole number of steps (spec §12.1: N = round(T/h)); otherwise the run would
    // silently end before or after the asked duration. 1e-6 of a step allows the round-off of a
    // decimal h (T/h is exact to about 1e-8 steps even at the 1e8-step limit).
    if (ratio - steps).abs() > 1e-6 {
        return top.fail(
            "h_s",
            format!("must divide duration_s = {} into whole steps (duration_s / h_s = {ratio})", s.duration_s),
        );
    }
    if steps > MAX_STEPS as f64 {
        return top
            .fail("h_s", format!("gives round(duration_s / h_s) = {steps:e} steps; at most {MAX_STEPS} are allowed"));
    }
    let v = &s.vehicle;
    let at = At::new("vehicle");
    at.positive("gravity_mps2", v.gravity_mps2)?;
    at.positive("mass_kg", v.mass_kg)?;
    at.positive("ix_kgm2", v.ix_kgm2)?;
    at.positive("iy_kgm2", v.iy_kgm2)?;
    at.positive("iz_kgm2", v.iz_kgm2)?;
    at.positive("rotor_inertia_kgm2", v.rotor_inertia_kgm2)?;
    at.positive("arm_m", v.arm_m)?;
    at.positive("thrust_coeff", v.thrust_coeff)?;
    at.positive("drag_coeff", v.drag_coeff)?;
    if let Some(w) = s.omega_max_radps {
        at.positive("omega_max_radps", w)?;
    }
    let at = At::new("uncertainty");
    at.positive("mass_scale", s.uncertainty.mass_scale)?;
    at.positive("inertia_scale", s.uncertainty.inertia_scale)?;
    at.non_negative("linear_drag_nspm", s.uncertainty.linear_drag_nspm)?;
    let at = At::new("disturbance");
    at.non_negative("amplitude_scale", s.disturbance.amplitude_scale)?;
    at.non_negative("frequency_scale", s.disturbance.frequency_scale)?;
    validate_reference(&s.reference)?;
    if s.faults.len() > MAX_FAULTS {
        return top.fail("faults", format!("at most {MAX_FAULTS} faults are allowed (got {})", s.faults.len()));
    }
    for (i, f) in s.faults.iter().enumerate() {
        validate_fault(&At::new(format!("faults[{i}]")), f, Some(s.duration_s))?;
    }
    validate_gains(s)
}

/// The rules of each reference kind (spec §4.2 and `Reference`'s docs).
fn validate_reference(r: &Reference) -> Check {
    let at = At::new("reference");
    match r {
        Reference::Table2 { .. } => Ok(()),
        Reference::Hover { position_m, yaw_rad } => {
            at.finite3("position_m", *position_m)?;
            at.finite("yaw_rad", *yaw_rad)
        }
        Reference::Step { from_m, to_m, at_s, yaw_rad } => {
            at.finite3("from_m", *from_m)?;
            at.finite3("to_m", *to_m)?;
            at.non_negative("at_s", *at_s)?;
            at.finite("yaw_rad", *yaw_rad)
        }
        Reference::Circle { center_m, radius_m, period_s, yaw_rad } => {
            at.finite3("center_m", *center_m)?;
            at.positive("radius_m", *radius_m)?;
            at.positive("period_s", *period_s)?;
            at.finite("yaw_rad", *yaw_rad)
        }
        Reference::FigureEight { center_m, half_width_m, half_height_m, period_s, yaw_rad } => {
            at.finite3("center_m", *center_m)?;
            at.positive("half_width_m", *half_width_m)?;
            at.positive("half_height_m", *half_height_m)?;
            at.positive("period_s", *period_s)?;
            at.finite("yaw_rad", *yaw_rad)
        }
        Reference::Helix { center_m, radius_m, period_s, climb_mps, yaw_rad } => {
            at.finite3("center_m", *center_m)?;
            at.positive("radius_m", *radius_m)?;
            at.positive("period_s", *period_s)?;
            at.finite("climb_mps", *climb_mps)?;
            at.finite("yaw_rad", *yaw_rad)
        }
        Reference::Waypoints { points } => {
            if points.is_empty() {
                return at.fail("points", "must hold at least one waypoint");
            }
            let mut previous_s = None;
            for (i, p) in points.iter().enumerate() {
                let wp = At::new(format!("reference.points[{i}]"));
                wp.non_negative("time_s", p.time_s)?;
                if let Some(prev) = previous_s.filter(|prev| p.time_s <= *prev) {
                    return wp.fail(
                        "time_s",
                        format!("must be greater than the previous waypoint's time_s = {prev} (got {})", p.time_s),
                    );
                }
                previous_s = Some(p.time_s);
                wp.finite3("position_m", p.position_m)?;
                wp.finite("yaw_rad", p.yaw_rad)?;
            }
            Ok(())
        }
    }
}

/// A fault's times are in order and its shape's parameters in range (spec §3.3, §4.1). With
/// `duration_s` (a scenario's fault) its times also lie in the run; without (a fault injected
/// into a live session, which may end after T) only `0 <= start_s < end_s` holds.
pub(super) fn validate_fault(at: &At, f: &Fault, duration_s: Option<f64>) -> Check {
    at.finite("start_s", f.start_s)?;
    match duration_s {
        Some(duration_s) if !(0.0..duration_s).contains(&f.start_s) => {
            return at
                .fail("start_s", format!("must satisfy 0 <= start_s < duration_s = {duration_s} (got {})", f.start_s));
        }
        Some(_) => {}
        None => at.non_negative("start_s", f.start_s)?,
    }
    if let Some(end_s) = f.end_s {
        at.finite("end_s", end_s)?;
        match duration_s {
            Some(duration_s) if end_s <= f.start_s || end_s > duration_s => {
                return at.fail(
                    "end_s",
                    format!("must satisfy start_s = {} < end_s <= duration_s = {duration_s} (got {end_s})", f.start_s),
                );
            }
            None if end_s <= f.start_s => {
                return at.fail("end_s", format!("must satisfy start_s = {} < end_s (got {end_s})", f.start_s));
            }
            _ => {}
        }
    }
    match f.shape {
        FaultShape::Step { effectiveness } => at.unit_interval("effectiveness", effectiveness),
        FaultShape::Sinusoid { amplitude, omega_radps } | FaultShape::RaisedCosine { amplitude, omega_radps } => {
            at.unit_interval("amplitude", amplitude)?;
            at.positive("omega_radps", omega_radps)
        }
        FaultShape::Ramp { effectiveness, ramp_s } => {
            at.unit_interval("effectiveness", effectiveness)?;
            at.positive("ramp_s", ramp_s)
        }
    }
}
