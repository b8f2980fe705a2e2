//! `bl-smc`: the textbook boundary-layer sliding mode controller (Slotine & Li, *Applied
//! Nonlinear Control*, 1991, §7.1–7.2), written against quadlab's public law API
//! (`quadlab::sim::control::api`) alone. Copy this file to start a law of your own.
//!
//! quadlab hands a law one channel (z, φ, θ or ψ) at a time. On every channel the closed loop is
//! `ë = v + D` (spec §5.1): the law chooses the virtual acceleration `v` from the tracking error
//! `e` and its rate `ė`; quadlab's common cancellation turns `v` into the channel's input, and
//! `D` is whatever that cancellation misses (faults, disturbances, model error). The law:
//!
//! ```text
//! s = ė + λ e                      the sliding variable: on s = 0 the error decays as ė = −λ e
//! v = −λ ė − k sat(s / Φ)          sat(x) = clamp(x, −1, 1)
//! ```
//!
//! so that `ṡ = ë + λ ė = −k sat(s/Φ) + D`. Outside the boundary layer (`|s| > Φ`) this is
//! `ṡ = −k sign(s) + D`: while `k > |D|`, `s` reaches the layer in finite time and never
//! leaves it. Inside, `sat` is linear, `ṡ = −(k/Φ) s + D`, so the input is continuous (no
//! chattering) at the price of a residual `|s| <= Φ |D| / k`, i.e. `|e| <= Φ |D| / (λ k)`
//! once settled.

use quadlab::sim::control::api::{Channel, ChannelLawApi, ChannelSignals, End, LawSpec, ParamSpec};

/// The name in scenario files (`controller = "bl-smc"`, `[controllers.bl-smc.z]`) and on the
/// command line (`--controller bl-smc`).
pub const NAME: &str = "bl-smc";

/// The declaration quadlab reads everything from: the TOML keys and their rules, the window's
/// gains panel (label, unit, the description as a tooltip), `quadlab controllers`, `quadlab
/// check`. Defaults are per channel in the order z, φ, θ, ψ.
///
/// Why these defaults (they keep control in paper scenarios 1 and 2, both modes, both fault
/// sites; `tests/custom_law.rs` and CI fly scenario 1):
///
/// - `k` must exceed the largest `|D|` the law meets, or `s` can be pushed out of the layer.
///   quadlab's README ("STSMC defaults") measured `D = ë − v` in both paper scenarios, both
///   modes and both sites (10 ms means, from 1 s after the fault): the largest `|D|` was 13.5
///   m/s² on z and 189, 220, 62 rad/s² on φ, θ, ψ. `k` = 20, 300, 300, 100 covers each with a
///   margin of 1.4 to 1.6.
/// - `phi` trades the residual error against stiffness: inside the layer the law is linear
///   with gain `k/Φ` on `s`, and the error settles at `|s| <= Φ |D| / k`. `Φ` = 0.1 m/s on z
///   and 0.2 rad/s on the attitude give `k/Φ` = 200 /s (z), 1500 /s (φ, θ), 500 /s (ψ): 13
///   times or more below the `2/h` = 20 000 /s at which the 10 kHz control step would make the layer
///   itself oscillate, and a settled `|e_z| <= Φ |D| / (λ k)` = 3.4 cm at the largest `|D|`.
///   Flown over both paper scenarios, both modes and both sites (60 s, beside `abftsmc` at
///   its defaults), these keep control everywhere, with a post-fault IAE below ABFTSMC's on
///   every channel (z 1.5 to 3.9 times, φ and θ 2 to 80 times lower) and a TV(u)/s 5 to 28
///   times below it on z and 50 to 1500 times on φ, θ at the rotor site (equal to 3 times
///   above it on the channels the channel-site fault leaves alone, where neither chatters).
///   Φ = 1 and 2 kept control too, with 3 to 10 times the error; Φ = 0.05 and 0.1 halve the
///   error again for up to 1.3 times the input's variation, at `k/Φ` up to 3000 /s.
/// - `lambda` = 2 /s on z and 6 /s on the attitude: the decay on the surface, the time scales of
///   quadlab's `stsmc` and `pid` (`c` of `stsmc` has the same role and the same defaults).
pub fn spec() -> LawSpec {
    LawSpec {
        name: NAME,
        description: "boundary-layer SMC (Slotine & Li 1991, §7.2): v = −λ ė − k sat(s/Φ) on s = ė + λ e; \
                      continuous input, |s| <= Φ |D| / k once in the layer",
        has_surface: true,
        params: vec![
            ParamSpec {
                name: "lambda",
                unit: "1/s",
                default: [2.0, 6.0, 6.0, 6.0],
                min: End::Open(0.0),
                max: End::Closed(1e4),
                relation: None,
                description: "slope of the surface s = ė + λ e: on it the error decays as ė = −λ e",
            },
            ParamSpec {
                name: "k",
                unit: "m/s² or rad/s²",
                default: [20.0, 300.0, 300.0, 100.0],
                min: End::Open(0.0),
                max: End::Closed(1e6),
                relation: None,
                description: "switching gain: must exceed the largest |D| of the channel for s to reach and keep the layer",
            },
            ParamSpec {
                name: "phi",
                unit: "m/s or rad/s",
                default: [0.1, 0.2, 0.2, 0.2],
                min: End::Open(0.0),
                max: End::Closed(1e4),
                relation: None,
                description: "boundary-layer width of s: inside |s| < Φ the switching is linear, k s / Φ",
            },
        ],
        build,
    }
}

/// `LawSpec::build`: the law on one channel with its parameters in declaration order
/// (`lambda`, `k`, `phi`). quadlab checked them against the rules above before calling it.
fn build(_channel: Channel, params: &[f64]) -> Box<dyn ChannelLawApi> {
    let mut law = BlSmc { lambda: 0.0, k: 0.0, phi: 1.0 };
    law.retune(params);
    Box::new(law)
}

/// The law on one channel. It keeps no state between steps (no integrator, no adaptive gain),
/// so `advance`, `reset` and the hand-over at a live switch have nothing to do.
#[derive(Clone, Debug, PartialEq)]
pub struct BlSmc {
    /// λ (1/s).
    lambda: f64,
    /// k (m/s² or rad/s²).
    k: f64,
    /// Φ (m/s or rad/s).
    phi: f64,
}

impl ChannelLawApi for BlSmc {
    /// Called once per control step with the channel's error `e` and rate `e_dot`.
    fn control(&mut self, _t_s: f64, e: f64, e_dot: f64) -> ChannelSignals {
        let s = e_dot + self.lambda * e;
        // `clamp` gives NaN for a NaN `s`; quadlab then reports the lost control itself.
        let sat = (s / self.phi).clamp(-1.0, 1.0);
        ChannelSignals {
            v: -self.lambda * e_dot - self.k * sat,
            // Reported so that the surfaces plot, `compare` and the session log show it.
            surface: Some(s),
            // The other signals (adaptive gain, barrier phase, integrator) this law has not.
            ..ChannelSignals::default()
        }
    }

    /// After the plant's step: a law with an integrator or an adaptive gain updates it here.
    fn advance(&mut self, _h_s: f64) {}

    /// Back to the initial state: nothing to clear.
    fn reset(&mut self) {}

    /// A gain edit (the window's gains panel, a session log): the new values, same order.
    fn retune(&mut self, params: &[f64]) {
        if let [lambda, k, phi] = *params {
            (self.lambda, self.k, self.phi) = (lambda, k, phi);
        }
    }

    /// The internal state, for inspection: none.
    fn state(&self) -> Vec<f64> {
        Vec::new()
    }

    fn clone_box(&self) -> Box<dyn ChannelLawApi> {
        Box::new(self.clone())
    }
}
