//! Desired trajectories with the derivatives the controllers need (spec §4.2, [R-17]).
//!
//! Each reference gives, for the six outputs x, y, z, φ, θ, ψ, the value and its first two time
//! derivatives. φ_d and θ_d are used only in `attitude` mode; in `position` mode the outer loop
//! makes them (spec §5.3). References other than Table 2 ask for a level attitude (φ_d = θ_d = 0).

use super::channels::Outputs;
use super::trig::SinCos;
use std::f64::consts::TAU;

/// A scalar reference and its derivatives.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct RefPoint {
    /// r (m or rad).
    pub value: f64,
    /// ṙ (per second).
    pub rate: f64,
    /// r̈ (per second²).
    pub accel: f64,
}

impl RefPoint {
    /// A constant reference.
    pub const fn constant(value: f64) -> RefPoint {
        RefPoint { value, rate: 0.0, accel: 0.0 }
    }
}

/// One waypoint of a [`Reference::Waypoints`] path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Waypoint {
    /// Time at which the vehicle should be here (s); strictly increasing along the path.
    pub time_s: f64,
    /// Position `[x, y, z]` (m).
    pub position_m: [f64; 3],
    /// Yaw (rad).
    pub yaw_rad: f64,
}

/// A desired trajectory.
#[derive(Clone, Debug, PartialEq)]
pub enum Reference {
    /// Paper Table 2: `x_d = |cos 0.2t|, y_d = |sin 0.4t|, z_d = 3, φ_d = |cos 0.2t|,
    /// θ_d = |sin 0.4t|, ψ_d = |cos 0.3t|`; `smooth` drops the absolute values (ablation).
    Table2 {
        /// Drop the absolute values ([R-17] ablation).
        smooth: bool,
    },
    /// Hold a point with a fixed yaw.
    Hover {
        /// Position (m).
        position_m: [f64; 3],
        /// Yaw (rad).
        yaw_rad: f64,
    },
    /// Hold `from`, then jump the set point to `to` at `at_s` (derivatives zero: a true step).
    Step {
        /// Set point before the step (m).
        from_m: [f64; 3],
        /// Set point after the step (m).
        to_m: [f64; 3],
        /// Step time (s).
        at_s: f64,
        /// Yaw (rad).
        yaw_rad: f64,
    },
    /// Horizontal circle `c + R (cos ωt, sin ωt, 0)`, ω = 2π / period.
    Circle {
        /// Centre (m).
        center_m: [f64; 3],
        /// Radius (m), positive.
        radius_m: f64,
        /// Time per lap (s), positive.
        period_s: f64,
        /// Yaw (rad).
        yaw_rad: f64,
    },
    /// Lemniscate of Gerono `c + (A sin ωt, B sin 2ωt, 0)`: starts at its centre.
    FigureEight {
        /// Centre (m).
        center_m: [f64; 3],
        /// Half extent along x, A (m), positive.
        half_width_m: f64,
        /// Half extent along y, B (m), positive.
        half_height_m: f64,
        /// Time per figure (s), positive.
        period_s: f64,
        /// Yaw (rad).
        yaw_rad: f64,
    },
    /// A circle that climbs: `c + (R cos ωt, R sin ωt, v_z t)`.
    Helix {
        /// Centre of the first turn (m).
        center_m: [f64; 3],
        /// Radius (m), positive.
        radius_m: f64,
        /// Time per turn (s), positive.
        period_s: f64,
        /// Climb rate v_z (m/s).
        climb_mps: f64,
        /// Yaw (rad).
        yaw_rad: f64,
    },
    /// Through waypoints with a minimum-jerk (quintic) time law on each segment: zero velocity
    /// and acceleration at every waypoint; holds the first before it and the last after it.
    Waypoints {
        /// At least one waypoint, times strictly increasing.
        points: Vec<Waypoint>,
    },
}

/// `|f|` with derivatives from `f, f', f''`: `s_f = sign(f)`, +1 at f = 0 (spec §4.2).
fn abs_of(f: f64, df: f64, ddf: f64) -> RefPoint {
    let s = if f < 0.0 { -1.0 } else { 1.0 };
    RefPoint { value: s * f, rate: s * df, accel: s * ddf }
}

/// `cos(w t)` (or its absolute value) from `sc` = (sin wt, cos wt).
fn cos_ref(w: f64, sc: &SinCos, smooth: bool) -> RefPoint {
    let (f, df, ddf) = (sc.cos, -w * sc.sin, -w * w * sc.cos);
    if smooth { RefPoint { value: f, rate: df, accel: ddf } } else { abs_of(f, df, ddf) }
}

/// `sin(w t)` (or its absolute value) from `sc` = (sin wt, cos wt).
fn sin_ref(w: f64, sc: &SinCos, smooth: bool) -> RefPoint {
    let (f, df, ddf) = (sc.sin, w * sc.cos, -w * w * sc.sin);
    if smooth { RefPoint { value: f, rate: df, accel: ddf } } else { abs_of(f, df, ddf) }
}

/// Minimum-jerk blend `s(τ) = 10τ³ − 15τ⁴ + 6τ⁵` and its derivatives in τ, τ ∈ [0, 1].
fn min_jerk(tau: f64) -> (f64, f64, f64) {
    let t2 = tau * tau;
    let t3 = t2 * tau;
    (t3 * (10.0 - 15.0 * tau + 6.0 * t2), 30.0 * t2 * (1.0 - 2.0 * tau + t2), 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2))
}

fn level(x: RefPoint, y: RefPoint, z: RefPoint, yaw: f64) -> Outputs<RefPoint> {
    Outputs { x, y, z, phi: RefPoint::default(), theta: RefPoint::default(), psi: RefPoint::constant(yaw) }
}

fn circle_axes(c: [f64; 3], r: f64, period_s: f64, t: f64) -> (RefPoint, RefPoint) {
    let w = TAU / period_s;
    let (s, co) = (w * t).sin_cos();
    (
        RefPoint { value: c[0] + r * co, rate: -r * w * s, accel: -r * w * w * co },
        RefPoint { value: c[1] + r * s, rate: r * w * co, accel: -r * w * w * s },
    )
}

impl Reference {
    /// The reference of all six outputs at time `t_s`.
    pub fn at(&self, t_s: f64) -> Outputs<RefPoint> {
        let t = t_s;
        match self {
            Reference::Table2 { smooth } => {
                let s = *smooth;
                // Table 2's frequencies 0.2, 0.4, 0.3 rad/s are 2, 4, 3 times 0.1: one libm call
                // and the double-angle and addition formulas give all three (a few ulp).
                let w1 = SinCos::of(0.1 * t);
                let w2 = w1.doubled();
                let (w4, w3) = (w2.doubled(), w2.plus(&w1));
                let (x, y) = (cos_ref(0.2, &w2, s), sin_ref(0.4, &w4, s));
                Outputs { x, y, z: RefPoint::constant(3.0), phi: x, theta: y, psi: cos_ref(0.3, &w3, s) }
            }
            Reference::Hover { position_m: p, yaw_rad } => {
                level(RefPoint::constant(p[0]), RefPoint::constant(p[1]), RefPoint::constant(p[2]), *yaw_rad)
            }
            Reference::Step { from_m, to_m, at_s, yaw_rad } => {
                let p = if t < *at_s { from_m } else { to_m };
                level(RefPoint::constant(p[0]), RefPoint::constant(p[1]), RefPoint::constant(p[2]), *yaw_rad)
            }
            Reference::Circle { center_m, radius_m, period_s, yaw_rad } => {
                let (x, y) = circle_axes(*center_m, *radius_m, *period_s, t);
                level(x, y, RefPoint::constant(center_m[2]), *yaw_rad)
            }
            Reference::Helix { center_m, radius_m, period_s, climb_mps, yaw_rad } => {
                let (x, y) = circle_axes(*center_m, *radius_m, *period_s, t);
                let z = RefPoint { value: center_m[2] + climb_mps * t, rate: *climb_mps, accel: 0.0 };
                level(x, y, z, *yaw_rad)
            }
            Reference::FigureEight { center_m, half_width_m: a, half_height_m: b, period_s, yaw_rad } => {
                let w = TAU / period_s;
                let (s1, c1) = (w * t).sin_cos();
                let (s2, c2) = (2.0 * w * t).sin_cos();
                let x = RefPoint { value: center_m[0] + a * s1, rate: a * w * c1, accel: -a * w * w * s1 };
                let y = RefPoint { value: center_m[1] + b * s2, rate: 2.0 * b * w * c2, accel: -4.0 * b * w * w * s2 };
                level(x, y, RefPoint::constant(center_m[2]), *yaw_rad)
            }
            Reference::Waypoints { points } => waypoints_at(points, t),
        }
    }
}

fn waypoints_at(points: &[Waypoint], t: f64) -> Outputs<RefPoint> {
    let hold = |w: &Waypoint| {
        let p = w.position_m;
        level(RefPoint::constant(p[0]), RefPoint::constant(p[1]), RefPoint::constant(p[2]), w.yaw_rad)
    };
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return level(RefPoint::default(), RefPoint::default(), RefPoint::default(), 0.0);
    };
    if t <= first.time_s {
        return hold(first);
    }
    if t >= last.time_s {
        return hold(last);
    }
    let i = points.partition_point(|w| w.time_s <= t).saturating_sub(1);
    let (a, b) = (&points[i], &points[(i + 1).min(points.len() - 1)]);
    let span = b.time_s - a.time_s;
    let (s, ds, dds) = min_jerk((t - a.time_s) / span);
    let blend = |p0: f64, p1: f64| {
        let d = p1 - p0;
        RefPoint { value: p0 + d * s, rate: d * ds / span, accel: d * dds / (span * span) }
    };
    let mut out = level(
        blend(a.position_m[0], b.position_m[0]),
        blend(a.position_m[1], b.position_m[1]),
        blend(a.position_m[2], b.position_m[2]),
        0.0,
    );
    out.psi = blend(a.yaw_rad, b.yaw_rad);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central differences of value and rate must match rate and accel where the path is smooth.
    fn check_derivatives(r: &Reference, times: &[f64]) {
        let dt = 1e-6;
        for &t in times {
            let (a, m, b) = (r.at(t - dt), r.at(t), r.at(t + dt));
            for o in crate::sim::channels::Output::ALL {
                let (a, m, b) = (a.get(o), m.get(o), b.get(o));
                let rate = (b.value - a.value) / (2.0 * dt);
                let accel = (b.rate - a.rate) / (2.0 * dt);
                assert!((rate - m.rate).abs() < 1e-5 * (1.0 + m.rate.abs()), "{r:?} {o:?} rate at {t}");
                assert!((accel - m.accel).abs() < 1e-4 * (1.0 + m.accel.abs()), "{r:?} {o:?} accel at {t}");
            }
        }
    }

    #[test]
    fn table2_literal_values_and_derivatives() {
        let r = Reference::Table2 { smooth: false };
        let s = r.at(0.0);
        assert_eq!(s.x.value, 1.0);
        assert_eq!(s.psi.value, 1.0);
        assert_eq!(s.z, RefPoint::constant(3.0));
        // Past the kink of |cos 0.3t| at t = π/0.6 the value stays positive.
        let t = std::f64::consts::PI / 0.6 + 0.5;
        assert!(r.at(t).psi.value > 0.0);
        assert!((r.at(t).psi.value - (0.3 * t).cos().abs()).abs() < 1e-14);
        for k in 0..600 {
            let t = f64::from(k) * 0.1;
            let v = r.at(t);
            assert!((v.x.value - (0.2 * t).cos().abs()).abs() < 1e-14, "x_d at {t}");
            assert!((v.y.value - (0.4 * t).sin().abs()).abs() < 1e-14, "y_d at {t}");
            assert!((v.psi.value - (0.3 * t).cos().abs()).abs() < 1e-14, "ψ_d at {t}");
        }
        check_derivatives(&r, &[0.3, 2.0, 7.0, 13.0, 31.0]);
        check_derivatives(&Reference::Table2 { smooth: true }, &[0.3, 7.0, 13.0]);
        assert!(Reference::Table2 { smooth: true }.at(t).psi.value < 0.0);
    }

    #[test]
    fn user_paths_have_consistent_derivatives() {
        let paths = [
            Reference::Circle { center_m: [0.0, 0.0, 2.0], radius_m: 2.0, period_s: 10.0, yaw_rad: 0.0 },
            Reference::FigureEight {
                center_m: [0.0, 0.0, 2.0],
                half_width_m: 3.0,
                half_height_m: 1.5,
                period_s: 16.0,
                yaw_rad: 0.0,
            },
            Reference::Helix { center_m: [0.0, 0.0, 1.0], radius_m: 1.5, period_s: 12.0, climb_mps: 0.1, yaw_rad: 0.3 },
            Reference::Waypoints {
                points: vec![
                    Waypoint { time_s: 1.0, position_m: [0.0, 0.0, 1.0], yaw_rad: 0.0 },
                    Waypoint { time_s: 5.0, position_m: [2.0, 1.0, 2.0], yaw_rad: 0.5 },
                    Waypoint { time_s: 9.0, position_m: [2.0, -1.0, 1.5], yaw_rad: 0.0 },
                ],
            },
        ];
        for p in &paths {
            check_derivatives(p, &[0.5, 2.2, 4.0, 6.3, 8.7, 11.0]);
        }
    }

    #[test]
    fn waypoints_pass_through_and_hold() {
        let r = Reference::Waypoints {
            points: vec![
                Waypoint { time_s: 2.0, position_m: [0.0, 0.0, 1.0], yaw_rad: 0.0 },
                Waypoint { time_s: 6.0, position_m: [4.0, 0.0, 1.0], yaw_rad: 1.0 },
            ],
        };
        assert_eq!(r.at(0.0).x.value, 0.0);
        assert!((r.at(4.0).x.value - 2.0).abs() < 1e-12);
        assert_eq!(r.at(6.0).x.value, 4.0);
        assert_eq!(r.at(60.0).psi.value, 1.0);
        assert_eq!(r.at(60.0).x.rate, 0.0);
    }

    #[test]
    fn step_jumps_at_its_time() {
        let r = Reference::Step { from_m: [0.0, 0.0, 1.0], to_m: [1.0, 0.0, 2.0], at_s: 5.0, yaw_rad: 0.0 };
        assert_eq!(r.at(4.9999).x.value, 0.0);
        assert_eq!(r.at(5.0).x.value, 1.0);
        assert_eq!(r.at(5.0).z.value, 2.0);
    }
}
