//! Sines and cosines of angles that move by small offsets, without a libm call per offset.
//!
//! RK4 evaluates the plant at three stage states whose Euler angles differ from `X_k` by
//! `O(h ω)`; the same holds for the disturbance phases. `sin(a + δ)` and `cos(a + δ)` follow from
//! the base values by the addition theorem with Taylor series of `sin δ`, `cos δ` truncated where
//! the first omitted term is below one unit in the last place for `|δ| ≤ SMALL_ANGLE_RAD`; larger
//! offsets fall back to `sin_cos`. Deterministic: the same inputs always take the same path.

/// Offsets up to this size (rad) use the series; `δ⁷/5040 < 2e-18` there.
pub const SMALL_ANGLE_RAD: f64 = 1e-2;

/// `(sin a, cos a)` of one angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SinCos {
    /// sin a.
    pub sin: f64,
    /// cos a.
    pub cos: f64,
}

impl SinCos {
    /// The sine and cosine of `a`.
    #[inline]
    pub fn of(a: f64) -> SinCos {
        let (sin, cos) = a.sin_cos();
        SinCos { sin, cos }
    }

    /// The sine and cosine of `2a` (double-angle formulas).
    #[inline]
    pub fn doubled(&self) -> SinCos {
        SinCos { sin: 2.0 * self.sin * self.cos, cos: (self.cos - self.sin) * (self.cos + self.sin) }
    }

    /// The sine and cosine of `a + b`, `other` holding those of `b` (addition theorem).
    #[inline]
    pub fn plus(&self, other: &SinCos) -> SinCos {
        SinCos { sin: self.sin * other.cos + self.cos * other.sin, cos: self.cos * other.cos - self.sin * other.sin }
    }

    /// The sine and cosine of `a + delta`, where `self` holds those of `a`.
    #[inline]
    pub fn shifted(&self, a: f64, delta: f64) -> SinCos {
        if delta.abs() > SMALL_ANGLE_RAD {
            return SinCos::of(a + delta);
        }
        // Horner forms of δ − δ³/6 + δ⁵/120 and 1 − δ²/2 + δ⁴/24 − δ⁶/720, with the
        // reciprocals as constants (a division costs ten multiplications here).
        const S3: f64 = 1.0 / 6.0;
        const S5: f64 = 1.0 / 20.0;
        const C2: f64 = 0.5;
        const C4: f64 = 1.0 / 12.0;
        const C6: f64 = 1.0 / 30.0;
        let d2 = delta * delta;
        let sd = delta * (1.0 - d2 * S3 * (1.0 - d2 * S5));
        let cd = 1.0 - d2 * C2 * (1.0 - d2 * C4 * (1.0 - d2 * C6));
        SinCos { sin: self.sin * cd + self.cos * sd, cos: self.cos * cd - self.sin * sd }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn double_and_sum_angles_match_libm() {
        for i in 0..600 {
            let a = f64::from(i) * 0.01;
            let (x, y) = (SinCos::of(a), SinCos::of(0.5 * a + 0.1));
            let d = x.doubled();
            let p = x.plus(&y);
            assert!((d.sin - (2.0 * a).sin()).abs() < 1e-15 && (d.cos - (2.0 * a).cos()).abs() < 1e-15);
            // The libm reference rounds its argument a + b first (ulp(9) = 1.8e-15).
            let (s, c) = (a + (0.5 * a + 0.1)).sin_cos();
            assert!((p.sin - s).abs() < 3e-15 && (p.cos - c).abs() < 3e-15);
        }
    }

    #[test]
    fn shifted_matches_libm_to_a_few_ulp() {
        for &a in &[0.0, 0.3, -1.2, 2.9, 40.0] {
            let base = SinCos::of(a);
            for &d in &[0.0, 1e-9, -3e-5, 2.5e-3, -9.9e-3, 0.5] {
                let got = base.shifted(a, d);
                // The addition theorem with libm's sin δ, cos δ: `(a + d).sin_cos()` would
                // round the argument first (ulp(40) = 7e-15) and be the less exact reference.
                let (sd, cd) = d.sin_cos();
                let (s, c) = (base.sin * cd + base.cos * sd, base.cos * cd - base.sin * sd);
                assert!((got.sin - s).abs() < 4e-16, "sin({a}+{d})");
                assert!((got.cos - c).abs() < 4e-16, "cos({a}+{d})");
            }
        }
    }
}
