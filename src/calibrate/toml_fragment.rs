//! Formatting of scenario TOML fragments (MODEL.md Section 6 parameters, Section 12 fits).

/// Formats `x` as a TOML float with `digits` significant digits: always with a decimal point
/// or an exponent, so a scenario parser reads a float and never an integer. Non-finite values
/// (which the fits never produce) are written as TOML `nan`/`inf`.
pub(crate) fn toml_float(x: f64, digits: usize) -> String {
    if x.is_nan() {
        return "nan".to_string();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.to_string();
    }
    if x == 0.0 {
        return "0.0".to_string();
    }
    let digits = digits.max(1);
    let magnitude = x.abs().log10().floor() as i32;
    if (-4..15).contains(&magnitude) {
        let decimals = (digits as i32 - 1 - magnitude).max(1) as usize;
        let fixed = format!("{x:.decimals$}");
        let trimmed = fixed.trim_end_matches('0');
        if trimmed.ends_with('.') {
            format!("{trimmed}0")
        } else {
            trimmed.to_string()
        }
    } else {
        format!("{:.*e}", digits - 1, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_keep_significant_digits_and_stay_floats() {
        assert_eq!(toml_float(0.29881234, 6), "0.298812");
        assert_eq!(toml_float(0.3, 6), "0.3");
        assert_eq!(toml_float(12.0, 6), "12.0");
        assert_eq!(toml_float(-0.0621, 6), "-0.0621");
        assert_eq!(toml_float(1.5e-7, 3), "1.50e-7");
        assert_eq!(toml_float(0.0, 6), "0.0");
    }
}
