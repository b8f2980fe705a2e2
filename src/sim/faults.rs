//! Actuator loss-of-effectiveness faults (spec §3.3, §4.1, [R-8], [R-11], [R-12]).
//!
//! Effectiveness `l_j ∈ [0, 1]`, 1 healthy, 0 total failure. Several faults on the same actuator
//! multiply (independent losses compound). "Actuator j" is rotor j at the `rotor` site and the
//! j-th virtual input (u_z, u_φ, u_θ, u_ψ) at the `channel` site.

use super::channels::Rotor;

/// Where a fault acts (spec §3.3, [R-12]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaultSite {
    /// Thrust and drag torque of rotor j scaled by l_j (physical, default).
    Rotor,
    /// The j-th virtual input scaled before the mixer (paper eq. 1 literally).
    Channel,
}

impl FaultSite {
    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            FaultSite::Rotor => "rotor",
            FaultSite::Channel => "channel",
        }
    }
}

/// The time law of one fault's effectiveness after its start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FaultShape {
    /// `l = effectiveness` from the start on (scenario 2: 0.5).
    Step {
        /// Remaining effectiveness, in [0, 1].
        effectiveness: f64,
    },
    /// Intermittent `l = 1 − a |sin(ω (t − t_f))|` (scenario 1: a = 0.4, ω = 1 rad/s, [R-11]).
    Sinusoid {
        /// Peak loss a, in [0, 1].
        amplitude: f64,
        /// ω (rad/s), positive.
        omega_radps: f64,
    },
    /// Smooth `l = 1 − (a/2)(1 − cos(ω (t − t_f)))` (same range as `Sinusoid`, spec §4.1).
    RaisedCosine {
        /// Peak loss a, in [0, 1].
        amplitude: f64,
        /// ω (rad/s), positive.
        omega_radps: f64,
    },
    /// `l` falls linearly from 1 to `effectiveness` over `ramp_s`, then stays.
    Ramp {
        /// Final effectiveness, in [0, 1].
        effectiveness: f64,
        /// Time to reach it (s), positive.
        ramp_s: f64,
    },
}

/// One fault: an actuator, a start time, an optional end time and a shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fault {
    /// The faulty actuator (rotor j, or channel j at the channel site).
    pub actuator: Rotor,
    /// Start time t_f (s); the fault is active when `t ≥ t_f` (spec §12.1).
    pub start_s: f64,
    /// End time (s): healthy again when `t ≥ end_s`; `None` for a permanent fault.
    pub end_s: Option<f64>,
    /// The time law.
    pub shape: FaultShape,
}

impl Fault {
    /// This fault's effectiveness factor at time `t_s` (1 when inactive).
    pub fn effectiveness(&self, t_s: f64) -> f64 {
        if t_s < self.start_s || self.end_s.is_some_and(|end| t_s >= end) {
            return 1.0;
        }
        let tau = t_s - self.start_s;
        let l = match self.shape {
            FaultShape::Step { effectiveness } => effectiveness,
            FaultShape::Sinusoid { amplitude, omega_radps } => 1.0 - amplitude * (omega_radps * tau).sin().abs(),
            FaultShape::RaisedCosine { amplitude, omega_radps } => {
                1.0 - 0.5 * amplitude * (1.0 - (omega_radps * tau).cos())
            }
            FaultShape::Ramp { effectiveness, ramp_s } => 1.0 - (1.0 - effectiveness) * (tau / ramp_s).min(1.0),
        };
        l.clamp(0.0, 1.0)
    }
}

/// Effectiveness of all four actuators at time `t_s`: the product of the faults on each.
pub fn effectiveness(faults: &[Fault], t_s: f64) -> [f64; 4] {
    let mut l = [1.0; 4];
    for f in faults {
        l[f.actuator.index()] *= f.effectiveness(t_s);
    }
    l
}

/// The earliest fault start (s), the start of the post-fault index window; `None` if no fault.
pub fn first_fault_time_s(faults: &[Fault]) -> Option<f64> {
    faults.iter().map(|f| f.start_s).reduce(f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rotor(n: u8) -> Rotor {
        Rotor::new(n).unwrap_or_else(|| panic!("bad rotor {n}"))
    }

    #[test]
    fn scenario_1_sinusoid_values() {
        let f = Fault {
            actuator: rotor(2),
            start_s: 20.0,
            end_s: None,
            shape: FaultShape::Sinusoid { amplitude: 0.4, omega_radps: 1.0 },
        };
        assert_eq!(f.effectiveness(19.999), 1.0);
        assert_eq!(f.effectiveness(20.0), 1.0);
        let t = 20.0 + std::f64::consts::FRAC_PI_2;
        assert!((f.effectiveness(t) - 0.6).abs() < 1e-12);
        assert!((f.effectiveness(20.0 + std::f64::consts::PI) - 1.0).abs() < 1e-12);
        assert!((f.effectiveness(21.0) - (1.0 - 0.4 * 1f64.sin())).abs() < 1e-15);
    }

    #[test]
    fn raised_cosine_has_the_same_range() {
        let f = Fault {
            actuator: rotor(3),
            start_s: 1.0,
            end_s: None,
            shape: FaultShape::RaisedCosine { amplitude: 0.4, omega_radps: 1.0 },
        };
        assert_eq!(f.effectiveness(1.0), 1.0);
        assert!((f.effectiveness(1.0 + std::f64::consts::PI) - 0.6).abs() < 1e-12);
    }

    #[test]
    fn step_ramp_and_end_time() {
        let step = Fault {
            actuator: rotor(1),
            start_s: 20.0,
            end_s: Some(30.0),
            shape: FaultShape::Step { effectiveness: 0.5 },
        };
        assert_eq!(step.effectiveness(20.0), 0.5);
        assert_eq!(step.effectiveness(29.9), 0.5);
        assert_eq!(step.effectiveness(30.0), 1.0);
        let ramp = Fault {
            actuator: rotor(4),
            start_s: 10.0,
            end_s: None,
            shape: FaultShape::Ramp { effectiveness: 0.2, ramp_s: 4.0 },
        };
        assert_eq!(ramp.effectiveness(10.0), 1.0);
        assert!((ramp.effectiveness(12.0) - 0.6).abs() < 1e-12);
        assert!((ramp.effectiveness(14.0) - 0.2).abs() < 1e-12);
        assert!((ramp.effectiveness(100.0) - 0.2).abs() < 1e-12);
    }

    #[test]
    fn faults_on_one_actuator_multiply_and_others_stay_healthy() {
        let a = Fault { actuator: rotor(2), start_s: 0.0, end_s: None, shape: FaultShape::Step { effectiveness: 0.5 } };
        let b = Fault { actuator: rotor(2), start_s: 0.0, end_s: None, shape: FaultShape::Step { effectiveness: 0.5 } };
        assert_eq!(effectiveness(&[a, b], 1.0), [1.0, 0.25, 1.0, 1.0]);
        assert_eq!(first_fault_time_s(&[a, b]), Some(0.0));
        assert_eq!(first_fault_time_s(&[]), None);
    }
}
