//! Number formatting for tables: four significant digits, scientific outside [1e-3, 1e5).

/// `v` with four significant digits, e.g. `9.751`, `0.02043`, `1.704e6`, `0`.
pub fn sig4(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".to_string();
    }
    // Round to four significant digits first, so that a carry (9.9996 → 10.00) is seen.
    let scale = 10f64.powi(3 - v.abs().log10().floor() as i32);
    let r = (v * scale).round() / scale;
    let a = r.abs();
    if !(1e-3..1e5).contains(&a) {
        return format!("{v:.3e}");
    }
    let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
    format!("{r:.decimals$}")
}

/// Writes `v` so that it reads back to the same bits and stays short: plain decimals between
/// 1e-5 and 1e16 (and 0), exponent notation outside (`{}` alone would print 3e-15 as
/// `0.000000000000003` and 1e-300 with 300 digits).
pub fn write_exact(out: &mut String, v: f64) {
    use std::fmt::Write;
    let a = v.abs();
    // Writing to a String cannot fail.
    let _ = if a == 0.0 || (1e-5..1e16).contains(&a) { write!(out, "{v}") } else { write!(out, "{v:e}") };
}

/// [`write_exact`] into a new string.
pub fn exact(v: f64) -> String {
    let mut s = String::new();
    write_exact(&mut s, v);
    s
}

#[cfg(test)]
mod tests {
    use super::{exact, sig4};

    #[test]
    fn exact_numbers_are_short_and_read_back() {
        for v in [0.0, 1.0, -0.5, 1e-4, 3e-15, -2.5e-300, 1e20, 0.1 + 0.2, 123456.789, f64::MIN_POSITIVE] {
            let s = exact(v);
            assert!(s.len() <= 24, "{s}");
            assert_eq!(s.parse::<f64>().ok(), Some(v), "{s}");
        }
        assert_eq!(exact(1e-4), "0.0001");
        assert_eq!(exact(60.0), "60");
    }

    #[test]
    fn four_significant_digits() {
        assert_eq!(sig4(9.7512), "9.751");
        assert_eq!(sig4(0.020431), "0.02043");
        assert_eq!(sig4(1704000.0), "1.704e6");
        assert_eq!(sig4(11040.0), "11040");
        assert_eq!(sig4(0.0), "0");
        assert_eq!(sig4(-1.5), "-1.500");
        assert_eq!(sig4(0.0004), "4.000e-4");
        assert_eq!(sig4(9.9996), "10.00");
        assert_eq!(sig4(99999.6), "1.000e5");
        assert_eq!(sig4(0.00099996), "0.001000");
    }
}
