//! The nonsingular fast terminal surface and its equivalent term (paper eq. 17, spec §7.1, §7.2,
//! ), shared by ABFTSMC and FTSMC.

use super::gains::SurfaceGains;
use crate::sim::math::{Exponent, abs_pow};

/// Precomputed constants of one channel's surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FastTerminalSurface {
    b1: f64,
    b2: f64,
    beta: f64,
    alpha: Exponent,
    alpha_b1: f64,
    alpha_minus_1: Exponent,
    two_minus_beta: Exponent,
    inv_beta_b2: f64,
}

/// The surface value and the equivalent virtual acceleration at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceSample {
    /// δ = e + b1 sig^α(e) + b2 sig^β(ė).
    pub delta: f64,
    /// `−(1/(β b2)) (1 + α b1 |e|^(α−1)) sig^(2−β)(ė)`: cancels δ̇ on the nominal model.
    pub v_eq: f64,
}

impl FastTerminalSurface {
    /// The surface of validated gains (`b1, b2 > 0`, `1 < β < 2`, `α > β`).
    pub fn new(g: &SurfaceGains) -> Self {
        FastTerminalSurface {
            b1: g.b1,
            b2: g.b2,
            beta: g.beta,
            alpha: Exponent::new(g.alpha),
            alpha_b1: g.alpha * g.b1,
            alpha_minus_1: Exponent::new(g.alpha - 1.0),
            two_minus_beta: Exponent::new(2.0 - g.beta),
            inv_beta_b2: 1.0 / (g.beta * g.b2),
        }
    }

    /// δ and the equivalent term for error `e` and error rate `e_dot`.
    ///
    /// One `powf` serves both ė terms: `|ė|^β = ė² / |ė|^(2−β)` (exact identity, ė ≠ 0).
    #[inline]
    pub fn sample(&self, e: f64, e_dot: f64) -> SurfaceSample {
        let ad = e_dot.abs();
        let (sig_d_beta, sig_d_2mb) = if ad == 0.0 {
            (0.0, 0.0)
        } else {
            let p = self.two_minus_beta.abs_pow(ad);
            ((ad * ad / p).copysign(e_dot), p.copysign(e_dot))
        };
        let delta = e + self.b1 * self.alpha.sig(e) + self.b2 * sig_d_beta;
        let v_eq = -self.inv_beta_b2 * (1.0 + self.alpha_b1 * self.alpha_minus_1.abs_pow(e)) * sig_d_2mb;
        SurfaceSample { delta, v_eq }
    }

    /// `β b2 |ė|^(β−1)`, the factor multiplying ë in δ̇ (spec §7.2).
    pub fn input_factor(&self, e_dot: f64) -> f64 {
        (1.0 / self.inv_beta_b2) * abs_pow(e_dot, self.beta - 1.0)
    }

    /// `1 + α b1 |e|^(α−1)`, the factor multiplying ė in δ̇ (spec §7.2).
    pub fn rate_factor(&self, e: f64) -> f64 {
        1.0 + self.alpha_b1 * self.alpha_minus_1.abs_pow(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::math::sig;

    #[test]
    fn matches_the_definition() {
        let g = SurfaceGains { b1: 9.0, b2: 9.0, alpha: 2.0, beta: 5.0 / 3.0 };
        let s = FastTerminalSurface::new(&g);
        for &(e, ed) in &[(0.3, -0.7), (-1.2, 0.01), (0.0, 0.0), (1e-9, -3.0), (-0.5, 0.0)] {
            let got = s.sample(e, ed);
            let delta = e + 9.0 * sig(e, 2.0) + 9.0 * sig(ed, 5.0 / 3.0);
            let v_eq = -(1.0 / (g.beta * 9.0)) * (1.0 + 18.0 * e.abs()) * sig(ed, 2.0 - g.beta);
            assert!((got.delta - delta).abs() <= 1e-13 * (1.0 + delta.abs()), "δ at {e},{ed}");
            assert!((got.v_eq - v_eq).abs() <= 1e-13 * (1.0 + v_eq.abs()), "v_eq at {e},{ed}");
        }
    }

    #[test]
    fn equivalent_term_cancels_delta_dot() {
        // With ë = v_eq, δ̇ = rate_factor ė + input_factor ë must vanish.
        let g = SurfaceGains { b1: 5.0, b2: 5.0, alpha: 2.0, beta: 1.4 };
        let s = FastTerminalSurface::new(&g);
        for &(e, ed) in &[(0.3, -0.7), (-1.2, 0.2), (2.0, 1.5)] {
            let v = s.sample(e, ed).v_eq;
            let delta_dot = s.rate_factor(e) * ed + s.input_factor(ed) * v;
            assert!(delta_dot.abs() < 1e-12, "{delta_dot}");
        }
    }
}
