//! Numerical primitives that cannot produce NaN from finite inputs (spec §5.2).

/// `sign(x)` with `sign(0) = 0` (spec notation).
#[inline]
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `sig^a(x) = |x|^a sign(x)`: odd, continuous for `a > 0`, `sig(0, a) = 0` (spec §5.2).
///
/// Never calls `powf` on a negative base. Exponent 1 and 2 take exact shortcuts.
#[inline]
pub fn sig(x: f64, a: f64) -> f64 {
    if x == 0.0 { 0.0 } else { abs_pow(x, a).copysign(x) }
}

/// `|x|^a` for `a > 0`, with exact shortcuts for `a = 1` and `a = 2`.
#[inline]
pub fn abs_pow(x: f64, a: f64) -> f64 {
    let m = x.abs();
    if a == 1.0 {
        m
    } else if a == 2.0 {
        m * m
    } else if m == 0.0 {
        0.0
    } else {
        m.powf(a)
    }
}

/// A fixed exponent `a > 0` with the fastest kernel that computes `|x|^a` to within a few ulp:
/// `a = 1/3` takes `cbrt` and `a = 1/2` takes `sqrt` (both correctly rounded or nearly so, and
/// several times cheaper than `powf`); others take `powf`. The exponent is fixed per run, so
/// every run takes the same path (determinism).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Exponent {
    /// a = 1.
    One,
    /// a = 2.
    Two,
    /// a = 1/2.
    Half,
    /// a = 1/3 (within 1e-12: `2 − 5/3` is 1/3 minus one ulp in f64).
    Third,
    /// Any other a.
    General(f64),
}

impl Exponent {
    /// The kernel for exponent `a`.
    pub fn new(a: f64) -> Exponent {
        if a == 1.0 {
            Exponent::One
        } else if a == 2.0 {
            Exponent::Two
        } else if a == 0.5 {
            Exponent::Half
        } else if (a - 1.0 / 3.0).abs() < 1e-12 {
            Exponent::Third
        } else {
            Exponent::General(a)
        }
    }

    /// `|x|^a`.
    #[inline]
    pub fn abs_pow(self, x: f64) -> f64 {
        let m = x.abs();
        match self {
            Exponent::One => m,
            Exponent::Two => m * m,
            Exponent::Half => m.sqrt(),
            Exponent::Third => m.cbrt(),
            Exponent::General(a) => {
                if m == 0.0 {
                    0.0
                } else {
                    m.powf(a)
                }
            }
        }
    }

    /// `sig^a(x) = |x|^a sign(x)`, zero at zero.
    #[inline]
    pub fn sig(self, x: f64) -> f64 {
        if x == 0.0 { 0.0 } else { self.abs_pow(x).copysign(x) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sig_is_odd_zero_at_zero_and_finite() {
        for &a in &[0.1, 0.5, 1.0, 1.0 / 3.0, 5.0 / 3.0, 2.0, 3.0] {
            assert_eq!(sig(0.0, a), 0.0);
            for &x in &[1e-300, 1e-9, 0.3, 1.0, 7.5, 1e6] {
                let p = sig(x, a);
                assert!(p.is_finite());
                assert_eq!(sig(-x, a), -p, "odd at x={x}, a={a}");
                assert!((p - x.powf(a)).abs() <= 1e-12 * x.powf(a).max(1.0));
            }
        }
    }

    #[test]
    fn sig_is_continuous_at_zero() {
        for &a in &[0.2, 1.0 / 3.0, 0.6, 5.0 / 3.0] {
            assert!(sig(1e-20, a).abs() < 1e-3);
            assert!(sig(-1e-20, a).abs() < 1e-3);
        }
    }

    #[test]
    fn exponent_kernels_agree_with_powf() {
        for &a in &[1.0, 2.0, 0.5, 2.0 - 5.0 / 3.0, 0.6, 5.0 / 3.0] {
            let k = Exponent::new(a);
            for &x in &[0.0, 1e-12, 3e-4, 0.7, 1.0, 42.0, -0.7, -42.0] {
                let want = sig(x, a);
                // 2 − 5/3 is 1/3 − 7e-17 in f64: at |x| = 1e-12 that exponent error alone moves
                // powf by 2e-15 relative, and cbrt is the closer to the intended 1/3.
                assert!((k.sig(x) - want).abs() <= 1e-14 * want.abs(), "a={a} x={x}");
            }
        }
        assert_eq!(Exponent::new(2.0 - 5.0 / 3.0), Exponent::Third);
        assert_eq!(Exponent::new(0.6), Exponent::General(0.6));
    }

    #[test]
    fn sign_of_zero_is_zero() {
        assert_eq!(sign(0.0), 0.0);
        assert_eq!(sign(-0.0), 0.0);
        assert_eq!(sign(3.0), 1.0);
        assert_eq!(sign(-3.0), -1.0);
    }
}
