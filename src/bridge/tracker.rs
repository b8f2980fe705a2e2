//! [`SceneTracker`]: follows a run sample by sample (trail, blade angles, thrust band, framing)
//! and assembles its [`Scene`] on demand.

use std::collections::VecDeque;

use glam::Vec3;

use super::{
    BridgeOptions, FAR_DRIFT_M, ROTOR_LAYOUT, ROTOR_RADIUS_ARMS, SPIN_SENSE, THRUST_RANGE_S, to_vec3, world_from_body,
};
use crate::render::{Grid, RotorView, Scene, TrailPoint, VehicleView};
use crate::sim::channels::Channel;
use crate::sim::faults::FaultSite;
use crate::sim::reference::Reference;
use crate::sim::scenario::{Mode, Scenario};
use crate::sim::telemetry::Sample;
use crate::sim::vehicle::Vehicle;

/// Width of one block of the thrust band's history (s).
const THRUST_BLOCK_S: f64 = 0.001;

/// Grid spacings (m) to choose from: at most [`MAX_GRID_LINES`] lines per side.
const GRID_SPACINGS_M: [f32; 9] = [1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0];
/// See [`GRID_SPACINGS_M`].
const MAX_GRID_LINES: f32 = 40.0;

/// Follows a run sample by sample and builds its scene on demand.
#[derive(Clone, Debug)]
pub struct SceneTracker {
    options: BridgeOptions,
    vehicle: Vehicle,
    site: FaultSite,
    mode: Mode,
    reference: Reference,
    title: String,
    trail: VecDeque<(f64, Vec3)>,
    blade_angle_rad: [f64; 4],
    last: Option<Sample>,
    path_lo_m: Vec3,
    path_hi_m: Vec3,
    /// (block start time, least and greatest thrust per rotor) over the last [`THRUST_RANGE_S`].
    thrust_blocks: VecDeque<(f64, [f32; 4], [f32; 4])>,
}

fn bounds(points: impl Iterator<Item = Vec3>) -> Option<(Vec3, Vec3)> {
    points.filter(|p| p.is_finite()).fold(None, |acc, p| match acc {
        None => Some((p, p)),
        Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
    })
}

/// The box the desired path spans over `[0, duration_s]` (and the origin, where the run starts),
/// sampled every 0.1 s. In attitude mode x and y are not tracked: only the commanded altitude
/// frames the view.
fn path_box(reference: &Reference, mode: Mode, duration_s: f64) -> (Vec3, Vec3) {
    let steps = (duration_s / 0.1).ceil().clamp(1.0, 100_000.0) as usize;
    let attitude = mode == Mode::Attitude;
    let path = (0..=steps).map(|k| {
        let r = reference.at(k as f64 * duration_s / steps as f64);
        if attitude {
            Vec3::new(0.0, 0.0, r.z.value as f32)
        } else {
            Vec3::new(r.x.value as f32, r.y.value as f32, r.z.value as f32)
        }
    });
    bounds(path.chain([Vec3::ZERO])).unwrap_or((Vec3::ZERO, Vec3::ZERO))
}

impl SceneTracker {
    /// A tracker for a run of `scenario` under the controller named `controller`.
    pub fn new(scenario: &Scenario, controller: &str, options: BridgeOptions) -> SceneTracker {
        let (lo, hi) = path_box(&scenario.reference, scenario.mode, scenario.duration_s);
        SceneTracker {
            options,
            vehicle: scenario.vehicle,
            site: scenario.site,
            mode: scenario.mode,
            reference: scenario.reference.clone(),
            title: format!("{}  |  {}", scenario.name, controller.to_uppercase()),
            trail: VecDeque::new(),
            blade_angle_rad: [0.0; 4],
            last: None,
            path_lo_m: lo,
            path_hi_m: hi,
            thrust_blocks: VecDeque::new(),
        }
    }

    /// Follow a live change of the flight: mode, fault site and reference (the path box is
    /// recomputed over `duration_s`; the trail is kept).
    pub fn set_flight(&mut self, mode: Mode, site: FaultSite, reference: &Reference, duration_s: f64) {
        (self.path_lo_m, self.path_hi_m) = path_box(reference, mode, duration_s);
        self.mode = mode;
        self.site = site;
        self.reference = reference.clone();
    }

    /// Name the controller now flying (after a live switch) in the caption.
    pub fn set_controller(&mut self, scenario_name: &str, controller: &str) {
        self.title = format!("{scenario_name}  |  {}", controller.to_uppercase());
    }

    /// Take in the next sample: integrates the blade angles and extends the trail. Cheap enough
    /// to call at every step of a 10 kHz run.
    pub fn observe(&mut self, s: &Sample) {
        if let Some(last) = &self.last {
            let dt = s.t_s - last.t_s;
            for j in 0..4 {
                let a = self.blade_angle_rad[j] + f64::from(SPIN_SENSE[j]) * last.rotor_speed_radps[j] * dt;
                self.blade_angle_rad[j] = a.rem_euclid(std::f64::consts::TAU);
            }
        }
        let due = self.trail.back().is_none_or(|(t, _)| s.t_s - t >= self.options.trail_every_s - 1e-12);
        if due && s.state.is_finite() {
            self.trail.push_back((s.t_s, to_vec3(&s.state.position_m)));
            while self.trail.front().is_some_and(|(t, _)| s.t_s - t > self.options.trail_s) {
                self.trail.pop_front();
            }
        }
        let thrust = self.thrusts_n(s);
        match self.thrust_blocks.back_mut() {
            Some((t0, lo, hi)) if s.t_s - *t0 < THRUST_BLOCK_S - 1e-12 => {
                for j in 0..4 {
                    lo[j] = lo[j].min(thrust[j]);
                    hi[j] = hi[j].max(thrust[j]);
                }
            }
            _ => self.thrust_blocks.push_back((s.t_s, thrust, thrust)),
        }
        while self.thrust_blocks.front().is_some_and(|(t0, _, _)| s.t_s - t0 > THRUST_RANGE_S) {
            self.thrust_blocks.pop_front();
        }
        self.last = Some(*s);
    }

    /// Rotor `j`'s effectiveness `l` at sample `s`: at the channel site the rotors are healthy
    /// (the fault acts before the mixer), so 1.
    fn rotor_effectiveness(&self, s: &Sample, j: usize) -> f64 {
        match self.site {
            FaultSite::Rotor => s.effectiveness[j],
            FaultSite::Channel => 1.0,
        }
    }

    /// Each rotor's thrust at sample `s` (N): `l b Ω²` (see [`Self::rotor_effectiveness`]).
    fn thrusts_n(&self, s: &Sample) -> [f32; 4] {
        let b = self.vehicle.thrust_coeff;
        std::array::from_fn(|j| {
            let l = self.rotor_effectiveness(s, j);
            let omega = s.rotor_speed_radps[j];
            (l * b * omega * omega) as f32
        })
    }

    /// The least and greatest thrust of each rotor over the last [`THRUST_RANGE_S`] (N).
    fn thrust_ranges_n(&self) -> [[f32; 2]; 4] {
        std::array::from_fn(|j| {
            self.thrust_blocks
                .iter()
                .fold([f32::INFINITY, f32::NEG_INFINITY], |[lo, hi], (_, l, h)| [lo.min(l[j]), hi.max(h[j])])
        })
    }

    /// The last sample taken in.
    pub fn last(&self) -> Option<&Sample> {
        self.last.as_ref()
    }

    /// The box (m) holding the desired path of the whole run, the trail, the vehicle (with its
    /// rotors and thrust arrows) and the ground below them: what the top, side and free views
    /// frame. A vehicle that has drifted far (more than [`FAR_DRIFT_M`] across, as in attitude
    /// mode, where x and y are free) gets a 20 m box of its own instead.
    pub fn framing(&self) -> (Vec3, Vec3) {
        let arm = self.vehicle.arm_m as f32;
        let pad = Vec3::new(arm * 1.6, arm * 1.6, 0.0);
        let lift = Vec3::new(0.0, 0.0, 2.2 * arm);
        let pose = self.last.map(|s| to_vec3(&s.state.position_m)).filter(|p| p.is_finite());
        let trail = self.trail.iter().map(|(_, p)| *p);
        let ends = pose.into_iter().flat_map(|p| [p - pad, p + pad + lift]);
        let Some((lo, hi)) = bounds(trail.chain([self.path_lo_m, self.path_hi_m]).chain(ends)) else {
            return (Vec3::splat(-1.0), Vec3::splat(1.0));
        };
        let ground = |lo: Vec3| lo.with_z(lo.z.min(0.0));
        match pose {
            Some(p) if (hi - lo).max_element() > FAR_DRIFT_M => {
                (ground(p - Vec3::new(10.0, 10.0, 2.0)), p + Vec3::new(10.0, 10.0, 2.0))
            }
            _ => (ground(lo), hi),
        }
    }

    /// The vehicle's position (m) and heading ψ (rad) at the last sample.
    pub fn pose(&self) -> (Vec3, f32) {
        self.last.map_or((Vec3::ZERO, 0.0), |s| (to_vec3(&s.state.position_m), s.state.euler_rad.z as f32))
    }

    fn rotors(&self, s: &Sample) -> [RotorView; 4] {
        let thrust = self.thrusts_n(s);
        let ranges = self.thrust_ranges_n();
        std::array::from_fn(|j| {
            let l = self.rotor_effectiveness(s, j);
            let [x, y] = ROTOR_LAYOUT[j];
            let arm = self.vehicle.arm_m;
            let [lo, hi] = ranges[j];
            RotorView {
                hub_body_m: Vec3::new((x * arm) as f32, (y * arm) as f32, 0.0),
                spin_sense: SPIN_SENSE[j],
                blade_angle_rad: self.blade_angle_rad[j] as f32,
                speed_radps: s.rotor_speed_radps[j] as f32,
                effectiveness: l as f32,
                thrust_n: thrust[j],
                thrust_range_n: if lo <= hi { [lo.min(thrust[j]), hi.max(thrust[j])] } else { [thrust[j]; 2] },
            }
        })
    }

    fn caption(&self, s: &Sample) -> Vec<String> {
        let mut lines = vec![self.title.clone(), format!("t = {:.2} s", s.t_s)];
        let faults: Vec<String> = (0..4)
            .filter(|&j| s.effectiveness[j] < 0.9995)
            .map(|j| match self.site {
                FaultSite::Rotor => format!("rotor {}: effectiveness {:.2}", j + 1, s.effectiveness[j]),
                FaultSite::Channel => {
                    format!("channel {}: effectiveness {:.2}", Channel::ALL[j].name(), s.effectiveness[j])
                }
            })
            .collect();
        if faults.is_empty() {
            lines.push("no fault".into());
        } else {
            lines.extend(faults);
        }
        if self.mode == Mode::Attitude {
            lines.push("attitude mode: x, y not tracked".into());
        }
        lines
    }

    /// The scene at the last sample taken in; `None` before the first.
    pub fn scene(&self) -> Option<Scene> {
        let s = self.last?;
        let t = s.t_s;
        let position = to_vec3(&s.state.position_m);
        let hover_thrust_n = (self.vehicle.mass_kg * self.vehicle.gravity_mps2 / 4.0) as f32;
        let vehicle = VehicleView {
            position_m: position,
            world_from_body: world_from_body(&s.state.euler_rad),
            arm_m: self.vehicle.arm_m as f32,
            rotor_radius_m: (ROTOR_RADIUS_ARMS * self.vehicle.arm_m) as f32,
            hover_thrust_n,
            rotors: self.rotors(&s),
        };
        let trail = self.trail.iter().map(|(ts, p)| TrailPoint { position_m: *p, age_s: (t - ts) as f32 }).collect();
        let o = &self.options;
        let at = |ts: f64| {
            let r = self.reference.at(ts.max(0.0));
            Vec3::new(r.x.value as f32, r.y.value as f32, r.z.value as f32)
        };
        let (desired_behind_m, desired_ahead_m, target_m) = match self.mode {
            Mode::Position => {
                let n_behind = (o.desired_behind_s.min(t) / o.desired_every_s).floor() as usize;
                let n_ahead = (o.desired_ahead_s / o.desired_every_s).ceil() as usize;
                let mut behind: Vec<Vec3> =
                    (0..=n_behind).rev().map(|k| at(t - k as f64 * o.desired_every_s)).collect();
                behind.push(at(t));
                let ahead = (0..=n_ahead).map(|k| at(t + k as f64 * o.desired_every_s)).collect();
                (behind, ahead, Some(at(t)))
            }
            // Only z (and the attitude) is tracked: mark the commanded altitude below or above
            // the vehicle instead of a path it is not asked to follow.
            Mode::Attitude => (Vec::new(), Vec::new(), Some(Vec3::new(position.x, position.y, at(t).z))),
        };
        let (lo, hi) = self.framing();
        let center = 0.5 * (lo + hi);
        let half = (0.5 * (hi.x - lo.x).max(hi.y - lo.y) + 1.0).max(2.0).ceil();
        let spacing =
            GRID_SPACINGS_M.into_iter().find(|s| 2.0 * half / s <= MAX_GRID_LINES).unwrap_or(GRID_SPACINGS_M[8]);
        let snap = |v: f32| (v / spacing).round() * spacing;
        let grid = Grid {
            center_m: Vec3::new(snap(center.x), snap(center.y), 0.0),
            half_extent_m: half,
            spacing_m: spacing,
            // Scale numbers along the near edges of what the views frame, not the grid's edge.
            labels_at_m: glam::Vec2::new((lo.x / spacing).floor() * spacing, (lo.y / spacing).floor() * spacing),
        };
        Some(Scene {
            vehicle: position.is_finite().then_some(vehicle),
            trail,
            trail_fade_s: o.trail_s as f32,
            desired_behind_m,
            desired_ahead_m,
            target_m,
            grid,
            caption: self.caption(&s),
            // At the channel site the rotors are healthy: their colour key would mislead.
            show_rotor_key: self.site == FaultSite::Rotor,
            thrust_range_ms: (THRUST_RANGE_S * 1000.0) as f32,
            ..Scene::default()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_thrust_range_shows_sign_chattering_and_not_tanh() {
        use crate::sim::control::ControllerKind;
        use crate::sim::simulator::Sim;
        let s = crate::sim::scenario::builtin_default().unwrap_or_else(|e| panic!("{e}"));
        let swing = |kind: ControllerKind| {
            let mut sim = Sim::new(&s, kind).unwrap_or_else(|e| panic!("{e}"));
            let mut tracker = SceneTracker::new(&s, kind.name(), BridgeOptions::default());
            // 10 s of flight: past the start-up transient, before the fault at 20 s.
            for _ in 0..100_000 {
                let Some(x) = sim.step() else { break };
                tracker.observe(&x);
            }
            let scene = tracker.scene().unwrap_or_else(|| panic!("no scene"));
            let v = scene.vehicle.unwrap_or_else(|| panic!("no vehicle"));
            v.rotors.iter().map(|r| (r.thrust_range_n[1] - r.thrust_range_n[0]) / v.hover_thrust_n).fold(0.0, f32::max)
        };
        let (tanh, sign) = (swing(ControllerKind::Abftsmc), swing(ControllerKind::AbftsmcSign));
        assert!(tanh < 0.01, "tanh swings by {tanh} of hover thrust");
        assert!(sign > 1.0, "sign swings by only {sign} of hover thrust");
        assert!(tanh < crate::render::draw_list::THRUST_BAND_MIN && sign > crate::render::draw_list::THRUST_BAND_MIN);
    }
}
