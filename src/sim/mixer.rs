//! The rotor map `u = M w` (paper eq. 4, spec §3.2 ), its exact inverse and clamping.

use super::channels::Channels;
use super::vehicle::Vehicle;

/// Squared rotor speeds `w_j = Ω_j²` (rad²/s²), rotors 1..4 at indices 0..3.
pub type RotorSquares = [f64; 4];

/// The mixer of one vehicle: maps squared rotor speeds to virtual inputs and back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mixer {
    b: f64,
    b_arm: f64,
    p: f64,
    inv_4b: f64,
    inv_2b_arm: f64,
    inv_4p: f64,
    omega_max_sq: f64,
}

impl Mixer {
    /// The mixer of `vehicle`, clamping rotor speeds to `omega_max_radps` (∞ when `None`).
    pub fn new(vehicle: &Vehicle, omega_max_radps: Option<f64>) -> Mixer {
        Mixer {
            b: vehicle.thrust_coeff,
            b_arm: vehicle.thrust_coeff * vehicle.arm_m,
            p: vehicle.drag_coeff,
            inv_4b: 1.0 / (4.0 * vehicle.thrust_coeff),
            inv_2b_arm: 1.0 / (2.0 * vehicle.thrust_coeff * vehicle.arm_m),
            inv_4p: 1.0 / (4.0 * vehicle.drag_coeff),
            omega_max_sq: omega_max_radps.map_or(f64::INFINITY, |w| w * w),
        }
    }

    /// `u = M w` (paper eq. 4): thrust (N), roll, pitch and yaw torques (N m).
    #[inline]
    pub fn forward(&self, w: &RotorSquares) -> Channels<f64> {
        Channels {
            z: self.b * (w[0] + w[1] + w[2] + w[3]),
            phi: self.b_arm * (w[1] - w[3]),
            theta: self.b_arm * (w[0] - w[2]),
            psi: self.p * (w[1] + w[3] - w[0] - w[2]),
        }
    }

    /// The exact inverse `w = M⁻¹ u` (spec §3.2), not clamped: entries may be negative.
    #[inline]
    pub fn inverse(&self, u: &Channels<f64>) -> RotorSquares {
        let t = u.z * self.inv_4b;
        let r = u.phi * self.inv_2b_arm;
        let q = u.theta * self.inv_2b_arm;
        let y = u.psi * self.inv_4p;
        [t + q - y, t + r + y, t - q - y, t - r + y]
    }

    /// `w_j ← min(max(w_j, 0), Ω_max²)`: a rotor cannot reverse (spec §3.2).
    #[inline]
    pub fn clamp(&self, w: &RotorSquares) -> RotorSquares {
        w.map(|wj| wj.max(0.0).min(self.omega_max_sq))
    }

    /// The clamped inverse of `u`, as rotor speeds Ω_j (rad/s).
    #[inline]
    pub fn rotor_speeds(&self, u: &Channels<f64>) -> [f64; 4] {
        self.clamp(&self.inverse(u)).map(f64::sqrt)
    }
}

/// Residual rotor speed `Ω_r = −Ω1 + Ω2 − Ω3 + Ω4` (rad/s), spec §3.2.
#[inline]
pub fn residual_speed(omega: &[f64; 4]) -> f64 {
    -omega[0] + omega[1] - omega[2] + omega[3]
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn forward_inverts_inverse(z in 0.1f64..40.0, r in -0.5f64..0.5, p in -0.5f64..0.5, y in -0.02f64..0.02) {
            let m = Mixer::new(&Vehicle::PAPER, None);
            let u = Channels { z, phi: r, theta: p, psi: y };
            let w = m.inverse(&u);
            prop_assume!(w.iter().all(|&wj| wj > 0.0));
            let back = m.forward(&w);
            for (a, b) in back.to_array().iter().zip(u.to_array()) {
                prop_assert!((a - b).abs() <= 1e-9 * (1.0 + b.abs()));
            }
        }
    }

    #[test]
    fn hover_gives_equal_speeds_and_zero_residual() {
        let v = Vehicle::PAPER;
        let m = Mixer::new(&v, None);
        let u = Channels { z: v.mass_kg * v.gravity_mps2, phi: 0.0, theta: 0.0, psi: 0.0 };
        let om = m.rotor_speeds(&u);
        for o in om {
            assert!((o - v.hover_rotor_speed_radps()).abs() < 1e-9);
        }
        assert_eq!(residual_speed(&om), 0.0);
    }

    #[test]
    fn clamp_limits_both_ends() {
        let m = Mixer::new(&Vehicle::PAPER, Some(100.0));
        assert_eq!(m.clamp(&[-5.0, 50.0, 1e9, 10_000.0]), [0.0, 50.0, 10_000.0, 10_000.0]);
    }
}
