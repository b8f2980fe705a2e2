//! Random valid scenarios never produce a non-finite number in the run report or its JSON, and
//! never panic (issue 11): every number drawn inside its range of `sim::scenario::bounds`, often
//! at an end of it, with random faults, disturbance, uncertainty, reference, mode, site and
//! controller.
//!
//! CI runs 24 short cases. For 10⁴ cases:
//! `PROPTEST_CASES=10000 cargo test --release --test proptest_scenarios`.
#![allow(clippy::unwrap_used)]

use proptest::prelude::*;
use quadlab::batch::RunOutcome;
use quadlab::batch::json::RunJson;
use quadlab::sim::channels::{Channel, Rotor};
use quadlab::sim::control::gains::BreachPolicy;
use quadlab::sim::control::{ControllerKind, builtins};
use quadlab::sim::faults::{Fault, FaultShape, FaultSite};
use quadlab::sim::reference::{Reference, Waypoint};
use quadlab::sim::scenario::bounds::{self, Bound, End};
use quadlab::sim::scenario::{Mode, Scenario, builtin_default, validate};
use quadlab::sim::simulator::Sim;
use serde_json::Value;

#[path = "common/json_nulls.rs"]
mod json_nulls;
use json_nulls::misplaced_null;

/// Steps per case at most: the cases stay short so that 10⁴ of them run in minutes.
const MAX_CASE_STEPS: u64 = 3000;

/// The random numbers a case is built from, taken in order, and how often a number keeps its
/// typical value in this case (so that some cases fly long, near-nominal runs and others are
/// wild from the first step).
struct Dice(std::vec::IntoIter<(u8, f64)>, f64);

impl Dice {
    fn new(numbers: Vec<(u8, f64)>) -> Dice {
        let mut d = Dice(numbers.into_iter(), 0.0);
        d.1 = [0.98, 0.9, 0.6, 0.2][d.below(4)];
        d
    }

    fn next(&mut self) -> (u8, f64) {
        self.0.next().unwrap_or((0, 0.5))
    }

    /// `u` in [0, 1).
    fn unit(&mut self) -> f64 {
        self.next().1
    }

    fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n - 1)
    }

    fn coin(&mut self) -> bool {
        self.unit() < 0.5
    }

    /// A value inside `b`: `typical` (as often as the case says), else an end of the range or
    /// log-uniform over the range (or its positive part, either sign when it spans 0).
    fn within(&mut self, b: &Bound, typical: f64) -> f64 {
        let keep = self.unit() < self.1;
        let (kind, u) = self.next();
        let (lo, hi) = (inside(b.min, true), inside(b.max, false));
        let v = match kind {
            _ if keep => typical,
            0 => {
                if u < 0.5 {
                    lo
                } else {
                    hi
                }
            }
            _ => {
                let (a, z) = if lo > 0.0 { (lo, hi) } else { (hi.abs().max(1.0) * 1e-9, hi.max(lo.abs())) };
                let v = (a.ln() + u * (z.ln() - a.ln())).exp();
                if lo > 0.0 {
                    v
                } else if lo < 0.0 && self.coin() {
                    -v
                } else {
                    v
                }
            }
        };
        v.clamp(lo, hi)
    }

    fn within3(&mut self, b: &Bound, typical: f64) -> [f64; 3] {
        [self.within(b, typical), self.within(b, typical), self.within(b, typical)]
    }
}

/// The nearest value inside the range at end `e` (the lower end when `lower`).
fn inside(e: End, lower: bool) -> f64 {
    match (e, lower) {
        (End::Closed(v), _) => v,
        (End::Open(v), true) => v.next_up(),
        (End::Open(v), false) => v.next_down(),
    }
}

/// A random valid scenario: every number inside its bound, relations kept.
fn scenario(d: &mut Dice) -> Scenario {
    let mut s = builtin_default().unwrap();
    let h = [1e-4, 1e-3, 5e-3, 1e-2, 0.1, 1e-6][d.below(6)];
    let steps = 1 + d.below(MAX_CASE_STEPS as usize) as u64;
    s.h_s = h;
    s.duration_s = steps as f64 * h;
    let v = &mut s.vehicle;
    v.gravity_mps2 = d.within(&bounds::GRAVITY, v.gravity_mps2);
    v.mass_kg = d.within(&bounds::MASS, v.mass_kg);
    v.ix_kgm2 = d.within(&bounds::INERTIA, v.ix_kgm2);
    v.iy_kgm2 = d.within(&bounds::INERTIA, v.iy_kgm2);
    v.iz_kgm2 = d.within(&bounds::INERTIA, v.iz_kgm2);
    v.rotor_inertia_kgm2 = d.within(&bounds::ROTOR_INERTIA, v.rotor_inertia_kgm2);
    v.arm_m = d.within(&bounds::ARM, v.arm_m);
    v.thrust_coeff = d.within(&bounds::THRUST_COEFF, v.thrust_coeff);
    v.drag_coeff = d.within(&bounds::DRAG_COEFF, v.drag_coeff);
    s.omega_max_radps = d.coin().then(|| d.within(&bounds::OMEGA_MAX, 1000.0));
    s.uncertainty.mass_scale = d.within(&bounds::SCALE, 1.1);
    s.uncertainty.inertia_scale = d.within(&bounds::SCALE, 1.1);
    s.uncertainty.linear_drag_nspm = d.within(&bounds::LINEAR_DRAG, 0.0);
    s.disturbance.enabled = d.coin();
    s.disturbance.amplitude_scale = d.within(&bounds::AMPLITUDE_SCALE, 1.0);
    s.disturbance.frequency_scale = d.within(&bounds::FREQUENCY_SCALE, 1.0);
    s.reference = reference(d, s.duration_s);
    s.faults = (0..d.below(5)).map(|_| fault(d, s.duration_s)).collect();
    s.mode = if d.coin() { Mode::Position } else { Mode::Attitude };
    s.site = if d.coin() { FaultSite::Rotor } else { FaultSite::Channel };
    s.controller = ControllerKind::ALL[d.below(ControllerKind::ALL.len())];
    gains(d, &mut s);
    s
}

fn reference(d: &mut Dice, duration_s: f64) -> Reference {
    let yaw_rad = d.within(&bounds::YAW, 0.0);
    let p = |d: &mut Dice| d.within3(&bounds::POSITION, 1.0);
    match d.below(7) {
        0 => Reference::Table2 { smooth: d.coin() },
        1 => Reference::Hover { position_m: p(d), yaw_rad },
        2 => Reference::Step { from_m: p(d), to_m: p(d), at_s: d.within(&bounds::TIME_S, duration_s / 2.0), yaw_rad },
        3 => Reference::Circle {
            center_m: p(d),
            radius_m: d.within(&bounds::EXTENT, 1.0),
            period_s: d.within(&bounds::PERIOD, 10.0),
            yaw_rad,
        },
        4 => Reference::FigureEight {
            center_m: p(d),
            half_width_m: d.within(&bounds::EXTENT, 1.0),
            half_height_m: d.within(&bounds::EXTENT, 0.5),
            period_s: d.within(&bounds::PERIOD, 10.0),
            yaw_rad,
        },
        5 => Reference::Helix {
            center_m: p(d),
            radius_m: d.within(&bounds::EXTENT, 1.0),
            period_s: d.within(&bounds::PERIOD, 10.0),
            climb_mps: d.within(&bounds::CLIMB, 0.1),
            yaw_rad,
        },
        _ => {
            let mut time_s = 0.0;
            let points = (0..1 + d.below(4))
                .map(|i| {
                    if i > 0 {
                        time_s += d.within(&bounds::TIME_S, 1.0).max(1e-3);
                    }
                    Waypoint { time_s: time_s.min(1e6), position_m: p(d), yaw_rad: d.within(&bounds::YAW, 0.0) }
                })
                .collect::<Vec<_>>();
            // Strictly increasing times (a clamped tail may repeat 1e6): keep the first of each.
            let mut points = points;
            points.dedup_by(|b, a| b.time_s <= a.time_s);
            Reference::Waypoints { points }
        }
    }
}

fn fault(d: &mut Dice, duration_s: f64) -> Fault {
    let start_s = d.unit() * duration_s;
    let end_s = if d.coin() { Some(start_s + (duration_s - start_s) * (0.01 + 0.99 * d.unit())) } else { None };
    let end_s = end_s.filter(|e| *e > start_s && *e <= duration_s);
    let l = d.within(&bounds::EFFECTIVENESS, 0.5);
    let shape = match d.below(4) {
        0 => FaultShape::Step { effectiveness: l },
        1 => FaultShape::Sinusoid { amplitude: l, omega_radps: d.within(&bounds::FAULT_OMEGA, 1.0) },
        2 => FaultShape::RaisedCosine { amplitude: l, omega_radps: d.within(&bounds::FAULT_OMEGA, 1.0) },
        _ => FaultShape::Ramp { effectiveness: l, ramp_s: d.within(&bounds::RAMP_S, 5.0) },
    };
    Fault { actuator: Rotor::new(1 + d.below(4) as u8).unwrap(), start_s, end_s, shape }
}

fn gains(d: &mut Dice, s: &mut Scenario) {
    let g = &mut s.gains;
    g.breach_policy = [BreachPolicy::Hold, BreachPolicy::Cap, BreachPolicy::Rearm][d.below(3)];
    // Every declared gain inside its range (issue 13: the declarations hold the ranges), then
    // the two relations kept: alpha > beta, dead_zone < epsilon/2.
    for c in Channel::ALL {
        for p in builtins::PARAMS {
            let range = Bound { keys: p.spec.name, min: p.spec.min, max: p.spec.max, unit: "", why: "" };
            let typical = if p.spec.name == "dead_zone" { 0.0 } else { (p.get)(g, c) };
            let v = d.within(&range, typical);
            (p.set)(g, c, v);
        }
        let sf = g.surface.get_mut(c);
        sf.alpha = sf.alpha.max(sf.beta.next_up());
        let b = g.barrier.get_mut(c);
        b.dead_zone = b.dead_zone.min((b.epsilon / 2.0).next_down());
    }
    let o = &mut s.outer_loop;
    o.kp = d.within(&bounds::OUTER_GAIN, o.kp);
    o.kd = d.within(&bounds::OUTER_GAIN, o.kd);
    o.ki = d.within(&bounds::OUTER_KI, o.ki);
    o.a_max_mps2 = d.within(&bounds::A_MAX, o.a_max_mps2);
    o.ang_max_rad = d.within(&bounds::ANG_MAX, o.ang_max_rad);
    let f = &mut s.command_filter;
    f.omega_radps = d.within(&bounds::FILTER_OMEGA, f.omega_radps);
    f.damping = d.within(&bounds::FILTER_DAMPING, f.damping);
}

/// The number of cases: `PROPTEST_CASES` when set, else 24 (CI).
fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(24);
    ProptestConfig { cases, failure_persistence: None, ..ProptestConfig::default() }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn random_valid_scenarios_report_only_finite_numbers(dice in proptest::collection::vec((0u8..3, 0.0f64..1.0), 800)) {
        let mut d = Dice::new(dice);
        let s = scenario(&mut d);
        prop_assert_eq!(validate(&s), Ok(()), "the generator made an invalid scenario: {:?}", s);
        let report = Sim::new(&s, s.controller).unwrap().run(|_| {});
        prop_assert!(report.steps <= s.steps());
        let json = serde_json::to_value(RunJson::of(&RunOutcome { report, wall_s: 0.0, label: None })).unwrap();
        prop_assert_eq!(misplaced_null(&json, ""), None, "{} in {:#}\nfrom {:?}", "a null", json, s);
        // Where a figure is optional, a present one is finite (JSON would print it as null).
        let optional = [report.lost_control.map(|l| l.t_fail_s), report.fault_time_s]
            .into_iter()
            .chain(report.t_bar_s.to_array())
            .chain(report.max_gain.to_array())
            .chain(report.final_gain.to_array());
        for v in optional.flatten() {
            prop_assert!(v.is_finite(), "{} in {:?}\nfrom {:?}", v, report, s);
        }
    }
}

#[test]
fn a_null_where_a_number_is_promised_is_caught() {
    let json: Value = serde_json::json!({"t_fail": null, "indices": {"x": {"ise": null}}, "t_bar": {"z": null}});
    assert_eq!(misplaced_null(&json, ""), Some("indices.x.ise".to_string()));
}
