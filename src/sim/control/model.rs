//! The nominal channel model `ë_i = F_i + G_i u_i + D_i − r̈_i` (spec §5.1) and the common
//! cancellation `u_i = (−F_i + r̈_i + v_i) / G_i`.

use crate::sim::channels::Channels;
use crate::sim::state::State;
use crate::sim::vehicle::{EulerDynamics, Vehicle};

/// Lower guard on `cφ cθ` in `G_z` (spec §5.1).
pub const MIN_TILT_COS: f64 = 0.1;

/// The nominal model terms of the four channels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChannelModel {
    g: f64,
    mass: f64,
    euler: EulerDynamics,
    ix: f64,
    iy: f64,
    iz: f64,
}

/// `F_i` and `G_i` of one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelTerms {
    /// Drift terms F_i.
    pub f: Channels<f64>,
    /// Reciprocal input gains 1/G_i (positive): multiplying is cheaper than dividing.
    pub inv_g: Channels<f64>,
}

impl ChannelModel {
    /// The model of the nominal vehicle (hats in spec §5.1).
    pub fn new(v: &Vehicle) -> Self {
        ChannelModel {
            g: v.gravity_mps2,
            mass: v.mass_kg,
            euler: EulerDynamics::of(v),
            ix: v.ix_kgm2,
            iy: v.iy_kgm2,
            iz: v.iz_kgm2,
        }
    }

    /// F and G at state `x` with the controller's residual-speed estimate `omega_r_hat_radps`.
    #[inline]
    pub fn terms(&self, x: &State, cos_phi_cos_theta: f64, omega_r_hat_radps: f64) -> ModelTerms {
        let [phi, theta, psi] = self.euler.drift(&x.euler_rate_radps, omega_r_hat_radps);
        ModelTerms {
            f: Channels { z: -self.g, phi, theta, psi },
            inv_g: Channels {
                z: self.mass / cos_phi_cos_theta.max(MIN_TILT_COS),
                phi: self.ix,
                theta: self.iy,
                psi: self.iz,
            },
        }
    }
}

/// `u_i = (−F_i + r̈_i + v_i) / G_i` for every channel (spec §5.1).
#[inline]
pub fn cancel(terms: &ModelTerms, r_ddot: &Channels<f64>, v: &Channels<f64>) -> Channels<f64> {
    Channels {
        z: (-terms.f.z + r_ddot.z + v.z) * terms.inv_g.z,
        phi: (-terms.f.phi + r_ddot.phi + v.phi) * terms.inv_g.phi,
        theta: (-terms.f.theta + r_ddot.theta + v.theta) * terms.inv_g.theta,
        psi: (-terms.f.psi + r_ddot.psi + v.psi) * terms.inv_g.psi,
    }
}
