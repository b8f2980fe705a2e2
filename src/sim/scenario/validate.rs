//! The rules a typed [`Scenario`] must satisfy, whether it came from a file or from command-line
//! overrides (spec §9 last paragraph; issue 2). Every number must be finite and within its range
//! of [`super::bounds`] (issue 11).

use super::bounds::{self, Bound};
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

    /// `v` is a finite number in `bound` (the table of [`super::bounds`]).
    pub(super) fn within(&self, key: &str, v: f64, bound: &Bound) -> Check {
        bound.check(key, v).or_else(|rule| self.fail(key, rule))
    }

    /// Every component of `v` is a finite number in `bound`.
    pub(super) fn within3(&self, key: &str, v: [f64; 3], bound: &Bound) -> Check {
        for (i, x) in v.into_iter().enumerate() {
            if !x.is_finite() {
                return self.fail(key, format!("must hold finite numbers (got {x} at index {i})"));
            }
            bound.check(&format!("{key}[{i}]"), x).or_else(|rule| self.fail(key, rule))?;
        }
        Ok(())
    }
}

/// Checks every rule on `s` and returns the first one broken, with the file's dotted path.
pub fn validate(s: &Scenario) -> Result<(), Violation> {
    let top = At::new("");
    if s.name.trim().is_empty() {
        return top.fail("name", "must not be empty");
    }
    top.within("duration_s", s.duration_s, &bounds::DURATION_S)?;
    top.within("h_s", s.h_s, &bounds::H_S)?;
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
    at.within("gravity_mps2", v.gravity_mps2, &bounds::GRAVITY)?;
    at.within("mass_kg", v.mass_kg, &bounds::MASS)?;
    at.within("ix_kgm2", v.ix_kgm2, &bounds::INERTIA)?;
    at.within("iy_kgm2", v.iy_kgm2, &bounds::INERTIA)?;
    at.within("iz_kgm2", v.iz_kgm2, &bounds::INERTIA)?;
    at.within("rotor_inertia_kgm2", v.rotor_inertia_kgm2, &bounds::ROTOR_INERTIA)?;
    at.within("arm_m", v.arm_m, &bounds::ARM)?;
    at.within("thrust_coeff", v.thrust_coeff, &bounds::THRUST_COEFF)?;
    at.within("drag_coeff", v.drag_coeff, &bounds::DRAG_COEFF)?;
    if let Some(w) = s.omega_max_radps {
        at.within("omega_max_radps", w, &bounds::OMEGA_MAX)?;
    }
    let at = At::new("uncertainty");
    at.within("mass_scale", s.uncertainty.mass_scale, &bounds::SCALE)?;
    at.within("inertia_scale", s.uncertainty.inertia_scale, &bounds::SCALE)?;
    at.within("linear_drag_nspm", s.uncertainty.linear_drag_nspm, &bounds::LINEAR_DRAG)?;
    let at = At::new("disturbance");
    at.within("amplitude_scale", s.disturbance.amplitude_scale, &bounds::AMPLITUDE_SCALE)?;
    at.within("frequency_scale", s.disturbance.frequency_scale, &bounds::FREQUENCY_SCALE)?;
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
    let yaw = |yaw_rad: f64| at.within("yaw_rad", yaw_rad, &bounds::YAW);
    match r {
        Reference::Table2 { .. } => Ok(()),
        Reference::Hover { position_m, yaw_rad } => {
            at.within3("position_m", *position_m, &bounds::POSITION)?;
            yaw(*yaw_rad)
        }
        Reference::Step { from_m, to_m, at_s, yaw_rad } => {
            at.within3("from_m", *from_m, &bounds::POSITION)?;
            at.within3("to_m", *to_m, &bounds::POSITION)?;
            at.within("at_s", *at_s, &bounds::TIME_S)?;
            yaw(*yaw_rad)
        }
        Reference::Circle { center_m, radius_m, period_s, yaw_rad } => {
            at.within3("center_m", *center_m, &bounds::POSITION)?;
            at.within("radius_m", *radius_m, &bounds::EXTENT)?;
            at.within("period_s", *period_s, &bounds::PERIOD)?;
            yaw(*yaw_rad)
        }
        Reference::FigureEight { center_m, half_width_m, half_height_m, period_s, yaw_rad } => {
            at.within3("center_m", *center_m, &bounds::POSITION)?;
            at.within("half_width_m", *half_width_m, &bounds::EXTENT)?;
            at.within("half_height_m", *half_height_m, &bounds::EXTENT)?;
            at.within("period_s", *period_s, &bounds::PERIOD)?;
            yaw(*yaw_rad)
        }
        Reference::Helix { center_m, radius_m, period_s, climb_mps, yaw_rad } => {
            at.within3("center_m", *center_m, &bounds::POSITION)?;
            at.within("radius_m", *radius_m, &bounds::EXTENT)?;
            at.within("period_s", *period_s, &bounds::PERIOD)?;
            at.within("climb_mps", *climb_mps, &bounds::CLIMB)?;
            yaw(*yaw_rad)
        }
        Reference::Waypoints { points } => {
            if points.is_empty() {
                return at.fail("points", "must hold at least one waypoint");
            }
            let mut previous_s = None;
            for (i, p) in points.iter().enumerate() {
                let wp = At::new(format!("reference.points[{i}]"));
                wp.within("time_s", p.time_s, &bounds::TIME_S)?;
                if let Some(prev) = previous_s.filter(|prev| p.time_s <= *prev) {
                    return wp.fail(
                        "time_s",
                        format!("must be greater than the previous waypoint's time_s = {prev} (got {})", p.time_s),
                    );
                }
                previous_s = Some(p.time_s);
                wp.within3("position_m", p.position_m, &bounds::POSITION)?;
                wp.within("yaw_rad", p.yaw_rad, &bounds::YAW)?;
            }
            Ok(())
        }
    }
}

/// A fault's times are in order and its shape's parameters in range (spec §3.3, §4.1). With
/// `duration_s` (a scenario's fault) its times also lie in the run; without (a fault injected
/// into a live session, which may end after T) only `0 <= start_s < end_s` holds.
pub(super) fn validate_fault(at: &At, f: &Fault, duration_s: Option<f64>) -> Check {
    at.within("start_s", f.start_s, &bounds::TIME_S)?;
    match duration_s {
        Some(duration_s) if !(0.0..duration_s).contains(&f.start_s) => {
            return at
                .fail("start_s", format!("must satisfy 0 <= start_s < duration_s = {duration_s} (got {})", f.start_s));
        }
        Some(_) => {}
        None => {}
    }
    if let Some(end_s) = f.end_s {
        at.within("end_s", end_s, &bounds::TIME_S)?;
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
        FaultShape::Step { effectiveness } => at.within("effectiveness", effectiveness, &bounds::EFFECTIVENESS),
        FaultShape::Sinusoid { amplitude, omega_radps } | FaultShape::RaisedCosine { amplitude, omega_radps } => {
            at.within("amplitude", amplitude, &bounds::EFFECTIVENESS)?;
            at.within("omega_radps", omega_radps, &bounds::FAULT_OMEGA)
        }
        FaultShape::Ramp { effectiveness, ramp_s } => {
            at.within("effectiveness", effectiveness, &bounds::EFFECTIVENESS)?;
            at.within("ramp_s", ramp_s, &bounds::RAMP_S)
        }
    }
}
