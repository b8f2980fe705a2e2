//! The 12-state plant (spec §3.4, [R-1]–[R-5]), the fault-site actuation (spec §3.3, §12.6) and
//! the RK4 integrator.

use super::channels::Channels;
use super::disturbance::{Disturbance, DisturbanceSample};
use super::faults::FaultSite;
use super::mixer::{Mixer, residual_speed};
use super::state::State;
use super::trig::SinCos;
use super::vehicle::{EulerDynamics, Vehicle};
use nalgebra::Vector3;

/// Sines and cosines of `(φ, θ, ψ)`.
pub type EulerTrig = [SinCos; 3];

/// The sines and cosines of `x`'s Euler angles.
#[inline]
pub fn euler_trig(x: &State) -> EulerTrig {
    [SinCos::of(x.euler_rad.x), SinCos::of(x.euler_rad.y), SinCos::of(x.euler_rad.z)]
}

/// What reaches the airframe over one step (held by the zero-order hold).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Actuation {
    /// Applied thrust (N) and torques (N m): `u^a` of spec §3.3.
    pub applied: Channels<f64>,
    /// Applied rotor speeds Ω_j (rad/s), clamped.
    pub rotor_speed_radps: [f64; 4],
    /// Residual rotor speed Ω_r of the applied speeds (rad/s).
    pub residual_speed_radps: f64,
}

/// Turns commanded virtual inputs into applied ones at the fault site (spec §3.3, §12.6).
///
/// Rotor site: the rotors run at the clamped inverse of `u_cmd` and rotor j delivers `l_j` of its
/// thrust and drag torque. Channel site: the mixer receives `l ⊙ u_cmd`, rotors healthy.
#[inline]
pub fn actuate(mixer: &Mixer, site: FaultSite, u_cmd: &Channels<f64>, l: &[f64; 4]) -> Actuation {
    let (w, applied) = match site {
        FaultSite::Rotor => {
            let w = mixer.clamp(&mixer.inverse(u_cmd));
            let lw = [l[0] * w[0], l[1] * w[1], l[2] * w[2], l[3] * w[3]];
            (w, mixer.forward(&lw))
        }
        FaultSite::Channel => {
            let scaled =
                Channels { z: l[0] * u_cmd.z, phi: l[1] * u_cmd.phi, theta: l[2] * u_cmd.theta, psi: l[3] * u_cmd.psi };
            let w = mixer.clamp(&mixer.inverse(&scaled));
            (w, mixer.forward(&w))
        }
    };
    let omega = w.map(f64::sqrt);
    Actuation { applied, rotor_speed_radps: omega, residual_speed_radps: residual_speed(&omega) }
}

/// The plant's true parameters and its equations of motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plant {
    g: f64,
    inv_mass: f64,
    drag_per_mass: f64,
    euler: EulerDynamics,
    inv_ix: f64,
    inv_iy: f64,
    inv_iz: f64,
    disturbance: Disturbance,
}

impl Plant {
    /// A plant with the true vehicle `v`, translational drag `k_t` (N s/m) and a disturbance.
    pub fn new(v: &Vehicle, linear_drag_nspm: f64, disturbance: Disturbance) -> Self {
        Plant {
            g: v.gravity_mps2,
            inv_mass: 1.0 / v.mass_kg,
            drag_per_mass: linear_drag_nspm / v.mass_kg,
            euler: EulerDynamics::of(v),
            inv_ix: 1.0 / v.ix_kgm2,
            inv_iy: 1.0 / v.iy_kgm2,
            inv_iz: 1.0 / v.iz_kgm2,
            disturbance,
        }
    }

    /// Replace the disturbance settings (live edits: on/off and the scales).
    pub fn set_disturbance(&mut self, d: Disturbance) {
        self.disturbance = d;
    }

    /// The disturbance settings in force.
    pub fn disturbance(&self) -> Disturbance {
        self.disturbance
    }

    /// Ẋ at state `x` whose Euler angles have sines and cosines `trig` (spec §3.4).
    #[inline]
    pub fn derivative(&self, x: &State, trig: &EulerTrig, a: &Actuation, d: &DisturbanceSample) -> State {
        let [SinCos { sin: sp, cos: cp }, SinCos { sin: st, cos: ct }, SinCos { sin: ss, cos: cs }] = *trig;
        let u_m = a.applied.z * self.inv_mass;
        let v = &x.velocity_mps;
        let w = &x.euler_rate_radps;
        let [f_phi, f_theta, f_psi] = self.euler.drift(w, a.residual_speed_radps);
        let k = self.drag_per_mass;
        State {
            position_m: *v,
            euler_rad: *w,
            velocity_mps: Vector3::new(
                u_m * (cp * st * cs + sp * ss) - k * v.x + d.linear_mps2.x,
                u_m * (cp * st * ss - sp * cs) - k * v.y + d.linear_mps2.y,
                u_m * cp * ct - self.g - k * v.z + d.linear_mps2.z,
            ),
            euler_rate_radps: Vector3::new(
                f_phi + a.applied.phi * self.inv_ix + d.angular_radps2.x,
                f_theta + a.applied.theta * self.inv_iy + d.angular_radps2.y,
                f_psi + a.applied.psi * self.inv_iz + d.angular_radps2.z,
            ),
        }
    }

    /// One classical RK4 step of `h_s` from `t_s`: inputs held, disturbance at the stage times.
    /// `trig` holds the sines and cosines of `x`'s Euler angles (see [`euler_trig`]).
    #[inline]
    pub fn rk4(&self, x: &State, trig: &EulerTrig, a: &Actuation, t_s: f64, h_s: f64) -> State {
        let [d0, dm, d1] = self.disturbance.at_stages(t_s, h_s);
        let e = &x.euler_rad;
        let stage = |k: &State, c: f64| -> (State, EulerTrig) {
            let o = k.euler_rad * c;
            (x.add_scaled(c, k), [trig[0].shifted(e.x, o.x), trig[1].shifted(e.y, o.y), trig[2].shifted(e.z, o.z)])
        };
        let k1 = self.derivative(x, trig, a, &d0);
        let (x2, t2) = stage(&k1, 0.5 * h_s);
        let k2 = self.derivative(&x2, &t2, a, &dm);
        let (x3, t3) = stage(&k2, 0.5 * h_s);
        let k3 = self.derivative(&x3, &t3, a, &dm);
        let (x4, t4) = stage(&k3, h_s);
        let k4 = self.derivative(&x4, &t4, a, &d1);
        let sixth = h_s / 6.0;
        State {
            position_m: x.position_m + (k1.position_m + (k2.position_m + k3.position_m) * 2.0 + k4.position_m) * sixth,
            euler_rad: x.euler_rad + (k1.euler_rad + (k2.euler_rad + k3.euler_rad) * 2.0 + k4.euler_rad) * sixth,
            velocity_mps: x.velocity_mps
                + (k1.velocity_mps + (k2.velocity_mps + k3.velocity_mps) * 2.0 + k4.velocity_mps) * sixth,
            euler_rate_radps: x.euler_rate_radps
                + (k1.euler_rate_radps + (k2.euler_rate_radps + k3.euler_rate_radps) * 2.0 + k4.euler_rate_radps)
                    * sixth,
        }
    }
}
