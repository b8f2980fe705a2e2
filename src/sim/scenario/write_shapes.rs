//! The kind-dependent tables written back: a [`Reference`] to `[reference]` with its `kind` and
//! a [`Fault`] to a `[[faults]]` table with its `shape`, each with exactly the keys that kind takes
//! (the inverse of [`super::shapes`], every optional parameter written).

use super::raw::{RawFault, RawReference, RawReferenceKind, RawShape, RawWaypoint};
use crate::sim::faults::{Fault, FaultShape};
use crate::sim::reference::Reference;

/// `[reference]` with its kind and every parameter of that kind.
pub(super) fn raw_reference(r: &Reference) -> RawReference {
    match r {
        Reference::Table2 { smooth } => {
            RawReference { kind: Some(RawReferenceKind::Table2), smooth: Some(*smooth), ..RawReference::default() }
        }
        Reference::Hover { position_m, yaw_rad } => RawReference {
            kind: Some(RawReferenceKind::Hover),
            position_m: Some((*position_m).into()),
            yaw_rad: Some(*yaw_rad),
            ..RawReference::default()
        },
        Reference::Step { from_m, to_m, at_s, yaw_rad } => RawReference {
            kind: Some(RawReferenceKind::Step),
            from_m: Some((*from_m).into()),
            to_m: Some((*to_m).into()),
            at_s: Some(*at_s),
            yaw_rad: Some(*yaw_rad),
            ..RawReference::default()
        },
        Reference::Circle { center_m, radius_m, period_s, yaw_rad } => RawReference {
            kind: Some(RawReferenceKind::Circle),
            center_m: Some((*center_m).into()),
            radius_m: Some(*radius_m),
            period_s: Some(*period_s),
            yaw_rad: Some(*yaw_rad),
            ..RawReference::default()
        },
        Reference::FigureEight { center_m, half_width_m, half_height_m, period_s, yaw_rad } => RawReference {
            kind: Some(RawReferenceKind::FigureEight),
            center_m: Some((*center_m).into()),
            half_width_m: Some(*half_width_m),
            half_height_m: Some(*half_height_m),
            period_s: Some(*period_s),
            yaw_rad: Some(*yaw_rad),
            ..RawReference::default()
        },
        Reference::Helix { center_m, radius_m, period_s, climb_mps, yaw_rad } => RawReference {
            kind: Some(RawReferenceKind::Helix),
            center_m: Some((*center_m).into()),
            radius_m: Some(*radius_m),
            period_s: Some(*period_s),
            climb_mps: Some(*climb_mps),
            yaw_rad: Some(*yaw_rad),
            ..RawReference::default()
        },
        Reference::Waypoints { points } => RawReference {
            kind: Some(RawReferenceKind::Waypoints),
            points: Some(
                points
                    .iter()
                    .map(|p| RawWaypoint {
                        time_s: Some(p.time_s),
                        position_m: Some(p.position_m.into()),
                        yaw_rad: Some(p.yaw_rad),
                    })
                    .collect(),
            ),
            ..RawReference::default()
        },
    }
}

/// One `[[faults]]` table: actuator, start, end when set, shape and the shape's parameters.
pub(super) fn raw_fault(f: &Fault) -> RawFault {
    let base = RawFault {
        rotor: Some(i64::from(f.actuator.number())),
        start_s: Some(f.start_s),
        end_s: f.end_s,
        ..RawFault::default()
    };
    match f.shape {
        FaultShape::Step { effectiveness } => {
            RawFault { shape: Some(RawShape::Step), effectiveness: Some(effectiveness), ..base }
        }
        FaultShape::Sinusoid { amplitude, omega_radps } => RawFault {
            shape: Some(RawShape::Sinusoid),
            amplitude: Some(amplitude),
            omega_radps: Some(omega_radps),
            ..base
        },
        FaultShape::RaisedCosine { amplitude, omega_radps } => RawFault {
            shape: Some(RawShape::RaisedCosine),
            amplitude: Some(amplitude),
            omega_radps: Some(omega_radps),
            ..base
        },
        FaultShape::Ramp { effectiveness, ramp_s } => {
            RawFault { shape: Some(RawShape::Ramp), effectiveness: Some(effectiveness), ramp_s: Some(ramp_s), ..base }
        }
    }
}
