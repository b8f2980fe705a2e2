//! Additive disturbances of paper Table 2 (spec §4.3, [R-10]), in the acceleration rows of Ẋ.

use super::trig::SinCos;
use nalgebra::Vector3;

/// Table 2 amplitudes (m/s² for x, y, z; rad/s² for φ, θ, ψ).
const AMPLITUDE: [f64; 6] = [10.0, 5.0, 10.0, 10.0, 10.0, 10.0];
/// Table 2 angular frequencies (rad/s); θ's is ten times the others.
const FREQUENCY_RADPS: [f64; 6] = [0.0015, 0.0015, 0.0015, 0.0015, 0.015, 0.0015];

/// The Table 2 disturbance with amplitude and frequency scale factors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disturbance {
    /// Whether the disturbance acts at all.
    pub enabled: bool,
    /// Factor on every amplitude (default 1, ≥ 0).
    pub amplitude_scale: f64,
    /// Factor on every frequency (default 1, ≥ 0).
    pub frequency_scale: f64,
}

impl Default for Disturbance {
    fn default() -> Self {
        Disturbance { enabled: true, amplitude_scale: 1.0, frequency_scale: 1.0 }
    }
}

/// Disturbance accelerations at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct DisturbanceSample {
    /// `(d_x, d_y, d_z)` (m/s²).
    pub linear_mps2: Vector3<f64>,
    /// `(d_φ, d_θ, d_ψ)` (rad/s²).
    pub angular_radps2: Vector3<f64>,
}

impl Disturbance {
    /// The disturbance at the RK4 stage times `t`, `t + h/2`, `t + h`: one libm call per
    /// frequency, the later phases by the addition theorem ([`SinCos::shifted`]).
    #[inline]
    pub fn at_stages(&self, t_s: f64, h_s: f64) -> [DisturbanceSample; 3] {
        if !self.enabled {
            return [DisturbanceSample::default(); 3];
        }
        let ws = FREQUENCY_RADPS[0] * self.frequency_scale;
        let wf = FREQUENCY_RADPS[4] * self.frequency_scale;
        let (ps, pf) = (ws * t_s, wf * t_s);
        let (s0, f0) = (SinCos::of(ps), SinCos::of(pf));
        let sample = |dt: f64| self.of_sines(s0.shifted(ps, ws * dt).sin, f0.shifted(pf, wf * dt).sin);
        [self.of_sines(s0.sin, f0.sin), sample(0.5 * h_s), sample(h_s)]
    }

    fn of_sines(&self, slow: f64, fast: f64) -> DisturbanceSample {
        let k = self.amplitude_scale;
        DisturbanceSample {
            linear_mps2: Vector3::new(AMPLITUDE[0] * k * slow, AMPLITUDE[1] * k * slow, AMPLITUDE[2] * k * slow),
            angular_radps2: Vector3::new(AMPLITUDE[3] * k * slow, AMPLITUDE[4] * k * fast, AMPLITUDE[5] * k * slow),
        }
    }

    /// The disturbance accelerations at time `t_s`.
    #[inline]
    pub fn at(&self, t_s: f64) -> DisturbanceSample {
        if !self.enabled {
            return DisturbanceSample::default();
        }
        let w = self.frequency_scale;
        // Five of the six share one frequency: one sine serves them.
        self.of_sines((FREQUENCY_RADPS[0] * w * t_s).sin(), (FREQUENCY_RADPS[4] * w * t_s).sin())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_2_values() {
        let d = Disturbance::default().at(60.0);
        assert!((d.linear_mps2.x - 10.0 * (0.09f64).sin()).abs() < 1e-12);
        assert!((d.linear_mps2.y - 5.0 * (0.09f64).sin()).abs() < 1e-12);
        assert!((d.angular_radps2.y - 10.0 * (0.9f64).sin()).abs() < 1e-12);
        let [a, m, b] = Disturbance::default().at_stages(60.0, 1e-4);
        let (ea, em, eb) =
            (Disturbance::default().at(60.0), Disturbance::default().at(60.00005), Disturbance::default().at(60.0001));
        assert_eq!(a, ea);
        assert!(
            (m.angular_radps2 - em.angular_radps2).norm() < 1e-14 && (b.linear_mps2 - eb.linear_mps2).norm() < 1e-14
        );
        let off = Disturbance { enabled: false, ..Default::default() }.at(60.0);
        assert_eq!(off, DisturbanceSample::default());
    }
}
