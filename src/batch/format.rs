//! Number formatting for tables: four significant digits, scientific outside [1e-3, 1e5).

/// `v` with four significant digits, e.g. `9.751`, `0.02043`, `1.704e6`, `0`.
pub fn sig4(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".to_string();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        return format!("{v:.3e}");
    }
    let digits = 3 - a.log10().floor() as i32;
    let decimals = digits.max(0) as usize;
    format!("{v:.decimals$}")
}

#[cfg(test)]
mod tests {
    use super::sig4;

    #[test]
    fn four_significant_digits() {
        assert_eq!(sig4(9.7512), "9.751");
        assert_eq!(sig4(0.020431), "0.02043");
        assert_eq!(sig4(1704000.0), "1.704e6");
        assert_eq!(sig4(11040.0), "11040");
        assert_eq!(sig4(0.0), "0");
        assert_eq!(sig4(-1.5), "-1.500");
        assert_eq!(sig4(0.0004), "4.000e-4");
    }
}
