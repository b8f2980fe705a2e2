//! The scenario file as written: serde structs with `deny_unknown_fields` everywhere and every
//! key optional except `name` (DESIGN §4.6). [`super::convert`] turns them into the typed model;
//! [`super::write`] builds them from it, and serializing one leaves out the keys that are `None`.
//! The controllers' tables are in [`super::raw_gains`].

use super::raw_gains::{RawCommandFilter, RawControllers, RawOuterLoop};
use crate::sim::vehicle::{Uncertainty, Vehicle};
use serde::de::{self, IgnoredAny, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};

/// A partial set of parameters that overrides the matching fields of a typed value.
pub(crate) trait Apply<T> {
    /// Writes every parameter present here into `target`.
    fn apply(&self, target: &mut T);
}

/// A table of optional numbers, each overriding the typed field of the same name, beside extra
/// keys that the converter applies (serialized first). `from_typed` is the inverse: every number
/// present, the extras absent.
macro_rules! overrides {
    ($(#[$doc:meta])* $raw:ident => $typed:ty { $($field:ident),* $(,)? } $(extra { $($x:ident: $xt:ty),* $(,)? })?) => {
        $(#[$doc])*
        #[derive(Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        pub(crate) struct $raw {
            $($(#[serde(skip_serializing_if = "Option::is_none")]
            pub(crate) $x: Option<$xt>,)*)?
            $(#[serde(skip_serializing_if = "Option::is_none")]
            pub(crate) $field: Option<f64>,)*
        }

        impl Apply<$typed> for $raw {
            fn apply(&self, target: &mut $typed) {
                $(if let Some(v) = self.$field {
                    target.$field = v;
                })*
            }
        }

        impl $raw {
            /// Every parameter of `typed`, written out; the extra keys left out.
            pub(crate) fn from_typed(typed: &$typed) -> Self {
                $raw { $($($x: None,)*)? $($field: Some(typed.$field),)* }
            }
        }
    };
}
pub(crate) use overrides;

/// The whole file.
#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawScenario {
    pub(crate) name: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) description: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) duration_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) h_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) mode: Option<RawMode>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) site: Option<RawSite>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) controller: Option<String>,
    #[serde(default)]
    pub(crate) vehicle: RawVehicle,
    #[serde(default)]
    pub(crate) uncertainty: RawUncertainty,
    #[serde(default)]
    pub(crate) disturbance: RawDisturbance,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) reference: Option<RawReference>,
    #[serde(default)]
    pub(crate) faults: Vec<RawFault>,
    #[serde(default)]
    pub(crate) controllers: RawControllers,
    #[serde(default)]
    pub(crate) outer_loop: RawOuterLoop,
    #[serde(default)]
    pub(crate) command_filter: RawCommandFilter,
}

/// `mode = "position" | "attitude"`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawMode {
    Position,
    Attitude,
}

/// `site = "rotor" | "channel"`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawSite {
    Rotor,
    Channel,
}

/// `[vehicle] preset = "paper" | "canonical"` (spec §2.1).
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawPreset {
    Paper,
    Canonical,
}

overrides! {
    /// `[vehicle]`: a preset, per-parameter overrides and the optional rotor speed limit.
    RawVehicle => Vehicle {
        gravity_mps2, mass_kg, ix_kgm2, iy_kgm2, iz_kgm2, rotor_inertia_kgm2, arm_m, thrust_coeff, drag_coeff,
    } extra { preset: RawPreset, omega_max_radps: f64 }
}

overrides! {
    /// `[uncertainty]` (spec §2.2).
    RawUncertainty => Uncertainty { mass_scale, inertia_scale, linear_drag_nspm }
}

overrides! {
    /// `[disturbance]` (spec §4.3); `enabled` is applied by the converter.
    RawDisturbance => crate::sim::disturbance::Disturbance { amplitude_scale, frequency_scale }
    extra { enabled: bool }
}

/// An `[x, y, z]` array of exactly three numbers (m). serde's `[f64; 3]` reads the first three
/// elements of a longer array and drops the rest without a word (`[0, 1, 1, 1]` flew as
/// `[0, 1, 1]`; issue 11): this type counts them and refuses any other length.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(transparent)]
pub(crate) struct Xyz(pub(crate) [f64; 3]);

impl From<[f64; 3]> for Xyz {
    fn from(v: [f64; 3]) -> Xyz {
        Xyz(v)
    }
}

impl From<Xyz> for [f64; 3] {
    fn from(v: Xyz) -> [f64; 3] {
        v.0
    }
}

impl<'de> Deserialize<'de> for Xyz {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Xyz, D::Error> {
        struct Three;
        const EXPECTED: &str = "an array of exactly 3 numbers [x, y, z]";
        impl<'de> Visitor<'de> for Three {
            type Value = Xyz;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(EXPECTED)
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Xyz, A::Error> {
                let mut v = [0.0; 3];
                for (i, x) in v.iter_mut().enumerate() {
                    *x = seq.next_element()?.ok_or_else(|| de::Error::invalid_length(i, &EXPECTED))?;
                }
                let mut extra = 0;
                while seq.next_element::<IgnoredAny>()?.is_some() {
                    extra += 1;
                }
                if extra > 0 {
                    return Err(de::Error::invalid_length(3 + extra, &EXPECTED));
                }
                Ok(Xyz(v))
            }
        }
        d.deserialize_seq(Three)
    }
}

/// `[reference] kind = ...` (spec §4.2 and quadlab's own paths).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawReferenceKind {
    Table2,
    Hover,
    Step,
    Circle,
    FigureEight,
    Helix,
    Waypoints,
}

/// `[reference]`: the union of every kind's keys; the converter refuses keys of other kinds.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawReference {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) kind: Option<RawReferenceKind>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) smooth: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) position_m: Option<Xyz>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) yaw_rad: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) from_m: Option<Xyz>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) to_m: Option<Xyz>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) at_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) center_m: Option<Xyz>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) radius_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) period_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) half_width_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) half_height_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) climb_mps: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) points: Option<Vec<RawWaypoint>>,
}

/// One `[[reference.points]]`.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawWaypoint {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) time_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) position_m: Option<Xyz>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) yaw_rad: Option<f64>,
}

/// `shape = "step" | "sinusoid" | "raised_cosine" | "ramp"` (spec §4.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawShape {
    Step,
    Sinusoid,
    RaisedCosine,
    Ramp,
}

/// One `[[faults]]`: the union of every shape's keys; the converter refuses keys of other shapes.
#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawFault {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) rotor: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) start_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) end_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) shape: Option<RawShape>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) effectiveness: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) amplitude: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) omega_radps: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) ramp_s: Option<f64>,
}

impl<T, R: Apply<T>> Apply<T> for &R {
    fn apply(&self, target: &mut T) {
        (**self).apply(target);
    }
}
