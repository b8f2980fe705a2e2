//! The scenario file as written: serde structs with `deny_unknown_fields` everywhere and every
//! key optional except `name` (DESIGN §4.6). [`super::convert`] turns them into the typed model.

use crate::sim::channels::Channel;
use crate::sim::control::gains::{AbtsmcGains, AsmcGains, BarrierGains, FtsmcGains, PidGains, SurfaceGains};
use crate::sim::outer_loop::{CommandFilterGains, OuterLoopGains};
use crate::sim::vehicle::{Uncertainty, Vehicle};
use serde::Deserialize;

/// A partial set of parameters that overrides the matching fields of a typed value.
pub(crate) trait Apply<T> {
    /// Writes every parameter present here into `target`.
    fn apply(&self, target: &mut T);
}

/// A table of optional numbers, each overriding the typed field of the same name.
macro_rules! overrides {
    ($(#[$doc:meta])* $raw:ident => $typed:ty { $($field:ident),* $(,)? } $(extra { $($x:ident: $xt:ty),* $(,)? })?) => {
        $(#[$doc])*
        #[derive(Debug, Default, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub(crate) struct $raw {
            $(pub(crate) $field: Option<f64>,)*
            $($(pub(crate) $x: Option<$xt>,)*)?
        }

        impl Apply<$typed> for $raw {
            fn apply(&self, target: &mut $typed) {
                $(if let Some(v) = self.$field {
                    target.$field = v;
                })*
            }
        }
    };
}

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawScenario {
    pub(crate) name: String,
    pub(crate) description: Option<String>,
    pub(crate) duration_s: Option<f64>,
    pub(crate) h_s: Option<f64>,
    pub(crate) mode: Option<RawMode>,
    pub(crate) site: Option<RawSite>,
    pub(crate) controller: Option<String>,
    #[serde(default)]
    pub(crate) vehicle: RawVehicle,
    #[serde(default)]
    pub(crate) uncertainty: RawUncertainty,
    #[serde(default)]
    pub(crate) disturbance: RawDisturbance,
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
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawMode {
    Position,
    Attitude,
}

/// `site = "rotor" | "channel"`.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawSite {
    Rotor,
    Channel,
}

/// `[vehicle] preset = "paper" | "canonical"` (spec §2.1).
#[derive(Clone, Copy, Debug, Deserialize)]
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

/// `[reference] kind = ...` (spec §4.2 and quadlab's own paths).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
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
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawReference {
    pub(crate) kind: Option<RawReferenceKind>,
    pub(crate) smooth: Option<bool>,
    pub(crate) position_m: Option<[f64; 3]>,
    pub(crate) yaw_rad: Option<f64>,
    pub(crate) from_m: Option<[f64; 3]>,
    pub(crate) to_m: Option<[f64; 3]>,
    pub(crate) at_s: Option<f64>,
    pub(crate) center_m: Option<[f64; 3]>,
    pub(crate) radius_m: Option<f64>,
    pub(crate) period_s: Option<f64>,
    pub(crate) half_width_m: Option<f64>,
    pub(crate) half_height_m: Option<f64>,
    pub(crate) climb_mps: Option<f64>,
    pub(crate) points: Option<Vec<RawWaypoint>>,
}

/// One `[[reference.points]]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawWaypoint {
    pub(crate) time_s: Option<f64>,
    pub(crate) position_m: Option<[f64; 3]>,
    pub(crate) yaw_rad: Option<f64>,
}

/// `shape = "step" | "sinusoid" | "raised_cosine" | "ramp"` (spec §4.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawShape {
    Step,
    Sinusoid,
    RaisedCosine,
    Ramp,
}

/// One `[[faults]]`: the union of every shape's keys; the converter refuses keys of other shapes.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawFault {
    pub(crate) rotor: Option<i64>,
    pub(crate) start_s: Option<f64>,
    pub(crate) end_s: Option<f64>,
    pub(crate) shape: Option<RawShape>,
    pub(crate) effectiveness: Option<f64>,
    pub(crate) amplitude: Option<f64>,
    pub(crate) omega_radps: Option<f64>,
    pub(crate) ramp_s: Option<f64>,
}

/// `[controllers.<law>]`: `all` applies to every channel, then each channel's own table.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PerChannel<T> {
    pub(crate) all: Option<T>,
    pub(crate) z: Option<T>,
    pub(crate) phi: Option<T>,
    pub(crate) theta: Option<T>,
    pub(crate) psi: Option<T>,
}

// Written out: the derive would ask for `T: Default`, which no field needs.
impl<T> Default for PerChannel<T> {
    fn default() -> Self {
        PerChannel { all: None, z: None, phi: None, theta: None, psi: None }
    }
}

impl<T> PerChannel<T> {
    /// The tables that apply to channel `c`, in the order they are applied: `all`, then `c`'s.
    pub(crate) fn layers(&self, c: Channel) -> [Option<&T>; 2] {
        let own = match c {
            Channel::Z => &self.z,
            Channel::Phi => &self.phi,
            Channel::Theta => &self.theta,
            Channel::Psi => &self.psi,
        };
        [self.all.as_ref(), own.as_ref()]
    }
}

/// `[controllers.barrier] policy = "hold" | "cap" | "rearm"` (spec §7.4).
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawPolicy {
    Hold,
    Cap,
    Rearm,
}

/// `[controllers.barrier]`: the breach policy beside the per-channel tables.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawBarrierSection {
    pub(crate) policy: Option<RawPolicy>,
    pub(crate) all: Option<RawBarrier>,
    pub(crate) z: Option<RawBarrier>,
    pub(crate) phi: Option<RawBarrier>,
    pub(crate) theta: Option<RawBarrier>,
    pub(crate) psi: Option<RawBarrier>,
}

impl RawBarrierSection {
    /// The per-channel tables without the policy.
    pub(crate) fn channels(&self) -> PerChannel<&RawBarrier> {
        PerChannel {
            all: self.all.as_ref(),
            z: self.z.as_ref(),
            phi: self.phi.as_ref(),
            theta: self.theta.as_ref(),
            psi: self.psi.as_ref(),
        }
    }
}

/// `[controllers]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawControllers {
    #[serde(default)]
    pub(crate) surface: PerChannel<RawSurface>,
    #[serde(default)]
    pub(crate) barrier: RawBarrierSection,
    #[serde(default)]
    pub(crate) ftsmc: PerChannel<RawFtsmc>,
    #[serde(default)]
    pub(crate) asmc: PerChannel<RawAsmc>,
    #[serde(default)]
    pub(crate) abtsmc: PerChannel<RawAbtsmc>,
    #[serde(default)]
    pub(crate) pid: PerChannel<RawPid>,
}

overrides! {
    /// `[controllers.surface.<ch>]` (spec §7.1).
    RawSurface => SurfaceGains { b1, b2, alpha, beta }
}
overrides! {
    /// `[controllers.barrier.<ch>]` (spec §7.3).
    RawBarrier => BarrierGains { rho, mu, epsilon, zeta_ratio, q_max, dead_zone }
}
overrides! {
    /// `[controllers.ftsmc.<ch>]` (spec §8.2).
    RawFtsmc => FtsmcGains { k1, k2, rho_f }
}
overrides! {
    /// `[controllers.asmc.<ch>]` (spec §8.1).
    RawAsmc => AsmcGains { lambda1, lambda0, eta, gamma, k_max, dead_zone }
}
overrides! {
    /// `[controllers.abtsmc.<ch>]` (spec §8.3).
    RawAbtsmc => AbtsmcGains { lambda, k1, k2, gamma_t }
}
overrides! {
    /// `[controllers.pid.<ch>]`.
    RawPid => PidGains { kp, ki, kd, integral_limit }
}
overrides! {
    /// `[outer_loop]` (spec §5.3); `law` is applied by the converter.
    RawOuterLoop => OuterLoopGains { kp, kd, ki, a_max_mps2, ang_max_rad } extra { law: RawOuterLaw }
}

/// `[outer_loop] law = "pid" | "same_method"` (spec §5.3).
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum RawOuterLaw {
    Pid,
    SameMethod,
}
overrides! {
    /// `[command_filter]` (spec §5.3).
    RawCommandFilter => CommandFilterGains { omega_radps, damping }
}

impl<T, R: Apply<T>> Apply<T> for &R {
    fn apply(&self, target: &mut T) {
        (**self).apply(target);
    }
}
