//! Super-twisting sliding mode control, `stsmc` (spec §13.1; Levant 1993, 1998): a second-order
//! sliding mode whose discontinuity sits under an integral, so the input is continuous and the
//! sliding is still reached in finite time.
//!
//! Written against [`super::api`] alone (issue 13: the proof that the public API is enough) and
//! registered as the built-in law `stsmc`:
//!
//! ```text
//! s = ė + c e
//! v = − c ė − k1 sig^{1/2}(s) + w
//! w_{k+1} = clamp(w_k − h k2 sign(s_k), ±w_max),   w(0) = 0
//! ```

use super::api::{Channel, ChannelLawApi, ChannelSignals, End, LastSample, LawSpec, ParamSpec};
use crate::sim::math::sign;

/// The bound L of |Ḋ| per channel (z, φ, θ, ψ) the defaults are designed for (m/s³, rad/s³);
/// see the README ("STSMC defaults") and `tests/stsmc.rs`, which measures |Ḋ|.
pub const DEFAULT_L: [f64; 4] = [10.0, 200.0, 200.0, 25.0];

/// `k1 = 1.5 √L` (Levant 1998), per channel.
fn k1_of(l: [f64; 4]) -> [f64; 4] {
    l.map(|l| 1.5 * l.sqrt())
}

/// `k2 = 1.1 L` (Levant 1998), per channel.
fn k2_of(l: [f64; 4]) -> [f64; 4] {
    l.map(|l| 1.1 * l)
}

/// The declaration of `stsmc`: its parameters c, k1, k2, w_max.
pub fn spec() -> LawSpec {
    LawSpec {
        name: "stsmc",
        description: "super-twisting SMC (spec §13.1): continuous input, finite-time second-order sliding on s = ė + c e",
        has_surface: true,
        params: vec![
            ParamSpec {
                name: "c",
                unit: "1/s",
                default: [2.0, 6.0, 6.0, 6.0],
                min: End::Open(0.0),
                max: End::Closed(1e4),
                relation: None,
                description: "slope of the surface s = ė + c e: on it the error decays as ė = −c e",
            },
            ParamSpec {
                name: "k1",
                unit: "(m or rad)^1/2 / s^3/2",
                default: k1_of(DEFAULT_L),
                min: End::Open(0.0),
                max: End::Closed(1e6),
                relation: None,
                description: "gain of the continuous term −k1 sig^(1/2)(s); the rule is k1 = 1.5 √L",
            },
            ParamSpec {
                name: "k2",
                unit: "m/s³ or rad/s³",
                default: k2_of(DEFAULT_L),
                min: End::Open(0.0),
                max: End::Closed(1e8),
                relation: None,
                description: "rate of the twisting integral ẇ = −k2 sign(s); must exceed the bound L of |Ḋ| (rule k2 = 1.1 L)",
            },
            ParamSpec {
                name: "w_max",
                unit: "m/s² or rad/s²",
                default: [20.0, 500.0, 500.0, 200.0],
                min: End::Open(0.0),
                max: End::Closed(1e6),
                relation: None,
                description: "anti-windup clamp |w| <= w_max of the integral, which must exceed the largest |D| to cancel it",
            },
        ],
        build,
    }
}

fn build(_: Channel, params: &[f64]) -> Box<dyn ChannelLawApi> {
    let mut law = Stsmc { c: 0.0, k1: 0.0, k2: 0.0, w_max: 0.0, w: 0.0, s: 0.0 };
    law.retune(params);
    Box::new(law)
}

/// STSMC on one channel.
#[derive(Clone, Debug, PartialEq)]
pub struct Stsmc {
    c: f64,
    k1: f64,
    k2: f64,
    w_max: f64,
    w: f64,
    s: f64,
}

/// `sig^{1/2}(x) = √|x| sign(x)`, 0 at 0 (spec §5.2: never a root of a negative number).
fn sig_half(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x.abs().sqrt().copysign(x) }
}

impl ChannelLawApi for Stsmc {
    fn control(&mut self, _t_s: f64, e: f64, e_dot: f64) -> ChannelSignals {
        let s = e_dot + self.c * e;
        self.s = s;
        ChannelSignals {
            v: -self.c * e_dot - self.k1 * sig_half(s) + self.w,
            surface: Some(s),
            integrator: Some(self.w),
            ..ChannelSignals::default()
        }
    }

    fn advance(&mut self, h_s: f64) {
        self.w = (self.w - h_s * self.k2 * sign(self.s)).clamp(-self.w_max, self.w_max);
    }

    fn reset(&mut self) {
        self.w = 0.0;
        self.s = 0.0;
    }

    fn retune(&mut self, params: &[f64]) {
        if let [c, k1, k2, w_max] = *params {
            (self.c, self.k1, self.k2, self.w_max) = (c, k1, k2, w_max);
            self.w = self.w.clamp(-w_max, w_max);
        }
    }

    /// Spec §13.1: `w = v_last + c ė + k1 sig^{1/2}(s)`, clamped, so the first `v` is the last.
    fn hand_over(&mut self, last: &LastSample) {
        let s = last.e_dot + self.c * last.e;
        let w = last.v + self.c * last.e_dot + self.k1 * sig_half(s);
        if w.is_finite() {
            self.w = w.clamp(-self.w_max, self.w_max);
        }
    }

    fn state(&self) -> Vec<f64> {
        vec![self.w, self.s]
    }

    fn clone_box(&self) -> Box<dyn ChannelLawApi> {
        Box::new(self.clone())
    }
}
