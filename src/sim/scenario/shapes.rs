//! The kind-dependent tables: `[reference]` by `kind` (spec §4.2) and `[[faults]]` by `shape`
//! (spec §4.1). Each key belongs to some kinds; a key of another kind is refused, naming the kinds
//! that take it, and a kind's missing parameter is reported by name.

use super::error::Violation;
use super::raw::{RawFault, RawReference, RawReferenceKind, RawShape};
use crate::sim::channels::Rotor;
use crate::sim::faults::{Fault, FaultShape};
use crate::sim::reference::{Reference, Waypoint};

/// Fault start when a `[[faults]]` table gives none (s, spec §4.1 and §9: t_f = 20 s).
pub(crate) const DEFAULT_FAULT_TIME_S: f64 = 20.0;
/// ω_f when a sinusoid or raised-cosine fault gives none (rad/s, spec §4.1 and §9).
pub(crate) const DEFAULT_FAULT_OMEGA_RADPS: f64 = 1.0;

impl RawReferenceKind {
    /// The name used in files.
    fn name(self) -> &'static str {
        match self {
            RawReferenceKind::Table2 => "table2",
            RawReferenceKind::Hover => "hover",
            RawReferenceKind::Step => "step",
            RawReferenceKind::Circle => "circle",
            RawReferenceKind::FigureEight => "figure_eight",
            RawReferenceKind::Helix => "helix",
            RawReferenceKind::Waypoints => "waypoints",
        }
    }
}

impl RawShape {
    /// The name used in files.
    fn name(self) -> &'static str {
        match self {
            RawShape::Step => "step",
            RawShape::Sinusoid => "sinusoid",
            RawShape::RaisedCosine => "raised_cosine",
            RawShape::Ramp => "ramp",
        }
    }
}

/// A kind-dependent table being converted: its dotted path and its kind.
struct KindTable {
    path: String,
    what: &'static str,
    kind: &'static str,
}

impl KindTable {
    /// Refuses the first key present (`(name, present, kinds that take it)`) that this kind does
    /// not take.
    fn only(&self, keys: &[(&str, bool, &[&str])]) -> Result<(), Violation> {
        match keys.iter().find(|(_, present, takes)| *present && !takes.contains(&self.kind)) {
            None => Ok(()),
            Some((key, _, takes)) => Err(Violation::new(
                format!("{}.{key}", self.path),
                format!("is not a parameter of {} `{}`; only {} take it", self.what, self.kind, takes.join(", ")),
            )),
        }
    }

    /// The value of a parameter this kind needs, or a violation naming it.
    fn need<T, U: From<T>>(&self, key: &str, value: Option<T>) -> Result<U, Violation> {
        value.map(U::from).ok_or_else(|| {
            Violation::new(format!("{}.{key}", self.path), format!("{} `{}` needs `{key}`", self.what, self.kind))
        })
    }
}

/// The reference of `[reference]`; Table 2 when the table or its `kind` is absent.
pub(crate) fn to_reference(raw: Option<&RawReference>) -> Result<Reference, Violation> {
    let Some(r) = raw else { return Ok(Reference::Table2 { smooth: false }) };
    let kind = r.kind.unwrap_or(RawReferenceKind::Table2);
    let t = KindTable { path: "reference".into(), what: "reference kind", kind: kind.name() };
    const CENTERED: &[&str] = &["circle", "figure_eight", "helix"];
    t.only(&[
        ("smooth", r.smooth.is_some(), &["table2"]),
        ("position_m", r.position_m.is_some(), &["hover"]),
        ("yaw_rad", r.yaw_rad.is_some(), &["hover", "step", "circle", "figure_eight", "helix"]),
        ("from_m", r.from_m.is_some(), &["step"]),
        ("to_m", r.to_m.is_some(), &["step"]),
        ("at_s", r.at_s.is_some(), &["step"]),
        ("center_m", r.center_m.is_some(), CENTERED),
        ("radius_m", r.radius_m.is_some(), &["circle", "helix"]),
        ("period_s", r.period_s.is_some(), CENTERED),
        ("half_width_m", r.half_width_m.is_some(), &["figure_eight"]),
        ("half_height_m", r.half_height_m.is_some(), &["figure_eight"]),
        ("climb_mps", r.climb_mps.is_some(), &["helix"]),
        ("points", r.points.is_some(), &["waypoints"]),
    ])?;
    let yaw_rad = r.yaw_rad.unwrap_or(0.0);
    Ok(match kind {
        RawReferenceKind::Table2 => Reference::Table2 { smooth: r.smooth.unwrap_or(false) },
        RawReferenceKind::Hover => Reference::Hover { position_m: t.need("position_m", r.position_m)?, yaw_rad },
        RawReferenceKind::Step => Reference::Step {
            from_m: t.need("from_m", r.from_m)?,
            to_m: t.need("to_m", r.to_m)?,
            at_s: t.need("at_s", r.at_s)?,
            yaw_rad,
        },
        RawReferenceKind::Circle => Reference::Circle {
            center_m: t.need("center_m", r.center_m)?,
            radius_m: t.need("radius_m", r.radius_m)?,
            period_s: t.need("period_s", r.period_s)?,
            yaw_rad,
        },
        RawReferenceKind::FigureEight => Reference::FigureEight {
            center_m: t.need("center_m", r.center_m)?,
            half_width_m: t.need("half_width_m", r.half_width_m)?,
            half_height_m: t.need("half_height_m", r.half_height_m)?,
            period_s: t.need("period_s", r.period_s)?,
            yaw_rad,
        },
        RawReferenceKind::Helix => Reference::Helix {
            center_m: t.need("center_m", r.center_m)?,
            radius_m: t.need("radius_m", r.radius_m)?,
            period_s: t.need("period_s", r.period_s)?,
            climb_mps: t.need("climb_mps", r.climb_mps)?,
            yaw_rad,
        },
        // An empty or absent list is refused by `validate` ("at least one waypoint").
        RawReferenceKind::Waypoints => Reference::Waypoints {
            points: r.points.iter().flatten().enumerate().map(|(i, p)| to_waypoint(i, p)).collect::<Result<_, _>>()?,
        },
    })
}

/// One `[[reference.points]]`: `time_s` and `position_m` needed, `yaw_rad` 0 by default.
fn to_waypoint(i: usize, p: &super::raw::RawWaypoint) -> Result<Waypoint, Violation> {
    let t =
        KindTable { path: format!("reference.points[{i}]"), what: "a waypoint of reference kind", kind: "waypoints" };
    Ok(Waypoint {
        time_s: t.need("time_s", p.time_s)?,
        position_m: t.need("position_m", p.position_m)?,
        yaw_rad: p.yaw_rad.unwrap_or(0.0),
    })
}

/// The `i`-th `[[faults]]` table (0-based, as in the field path `faults[i]`) of a run of
/// `duration_s` (`None`: a fault injected into a live session, whose times need not lie in it).
///
/// `start_s` defaults to 20 s; where that default cannot be the start (a run of at most 20 s, or
/// an `end_s` at or before it), the key is reported as required rather than the default quoted
/// as if the file had written it.
pub(crate) fn to_fault(i: usize, f: &RawFault, duration_s: Option<f64>) -> Result<Fault, Violation> {
    let path = format!("faults[{i}]");
    let rotor =
        f.rotor.ok_or_else(|| Violation::new(format!("{path}.rotor"), "a fault needs `rotor` (actuator 1..4)"))?;
    let actuator = u8::try_from(rotor).ok().and_then(Rotor::new).ok_or_else(|| {
        Violation::new(format!("{path}.rotor"), format!("must be an actuator number 1..4 (got {rotor})"))
    })?;
    let shape = f.shape.ok_or_else(|| {
        Violation::new(format!("{path}.shape"), "a fault needs `shape`: one of step, sinusoid, raised_cosine, ramp")
    })?;
    let t = KindTable { path, what: "fault shape", kind: shape.name() };
    const PERIODIC: &[&str] = &["sinusoid", "raised_cosine"];
    t.only(&[
        ("effectiveness", f.effectiveness.is_some(), &["step", "ramp"]),
        ("amplitude", f.amplitude.is_some(), PERIODIC),
        ("omega_radps", f.omega_radps.is_some(), PERIODIC),
        ("ramp_s", f.ramp_s.is_some(), &["ramp"]),
    ])?;
    let omega_radps = f.omega_radps.unwrap_or(DEFAULT_FAULT_OMEGA_RADPS);
    let shape = match shape {
        RawShape::Step => FaultShape::Step { effectiveness: t.need("effectiveness", f.effectiveness)? },
        RawShape::Sinusoid => FaultShape::Sinusoid { amplitude: t.need("amplitude", f.amplitude)?, omega_radps },
        RawShape::RaisedCosine => {
            FaultShape::RaisedCosine { amplitude: t.need("amplitude", f.amplitude)?, omega_radps }
        }
        RawShape::Ramp => FaultShape::Ramp {
            effectiveness: t.need("effectiveness", f.effectiveness)?,
            ramp_s: t.need("ramp_s", f.ramp_s)?,
        },
    };
    let start_s = match f.start_s {
        Some(start_s) => start_s,
        None => {
            let before = |what: &str, at: f64| {
                Violation::new(
                    format!("{}.start_s", t.path),
                    format!(
                        "is required here: without it a fault starts at the default {DEFAULT_FAULT_TIME_S} s \
                         (spec §4.1), which is not before {what} = {at}"
                    ),
                )
            };
            if let Some(d) = duration_s.filter(|d| DEFAULT_FAULT_TIME_S >= *d) {
                return Err(before("duration_s", d));
            }
            if let Some(end_s) = f.end_s.filter(|e| *e <= DEFAULT_FAULT_TIME_S) {
                return Err(before("end_s", end_s));
            }
            DEFAULT_FAULT_TIME_S
        }
    };
    Ok(Fault { actuator, start_s, end_s: f.end_s, shape })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fault_defaults_are_the_paper_time_and_frequency() {
        let raw =
            RawFault { rotor: Some(2), shape: Some(RawShape::Sinusoid), amplitude: Some(0.4), ..Default::default() };
        let f = to_fault(0, &raw, Some(60.0)).map_err(|v| v.to_string());
        assert_eq!(
            f.map(|f| (f.start_s, f.shape)),
            Ok((20.0, FaultShape::Sinusoid { amplitude: 0.4, omega_radps: 1.0 }))
        );
    }

    #[test]
    fn foreign_and_missing_keys_are_named() {
        let raw = RawFault { rotor: Some(1), shape: Some(RawShape::Step), amplitude: Some(0.4), ..Default::default() };
        let v = to_fault(3, &raw, None).err();
        assert_eq!(v.as_ref().map(|v| v.field.as_str()), Some("faults[3].amplitude"));
        assert!(v.is_some_and(|v| v.rule.contains("sinusoid, raised_cosine")));
        let raw = RawReference { kind: Some(RawReferenceKind::Circle), radius_m: Some(1.0), ..Default::default() };
        let v = to_reference(Some(&raw)).err();
        assert_eq!(v.map(|v| v.field), Some("reference.center_m".to_string()));
    }
}
