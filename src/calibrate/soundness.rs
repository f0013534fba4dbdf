//! Whether a fit is a result (MODEL.md 10.1: "a fit that is not sound (at a bound, R² < 0) is
//! never used as a range and the report says so").

use super::toml_fragment::toml_float;

/// Whether a fit can be used as a value or a range, and if not, why.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Soundness {
    /// True when the fitted value lies inside its search range and the fit explains the data
    /// better than their mean (R² ≥ 0).
    pub sound: bool,
    /// Why it is not sound, one plain sentence each; empty when sound.
    pub reasons: Vec<String>,
}

impl Soundness {
    /// The soundness of a fit whose value ended at a search bound (`at_bound`: the value and
    /// the bound, said in words, e.g. "δ0 ended at 1000 mm, the top of its search range") and
    /// whose coefficient of determination is `r_squared`.
    pub fn of(at_bound: Option<String>, r_squared: f64) -> Soundness {
        let mut reasons: Vec<String> = at_bound.into_iter().collect();
        if r_squared.is_nan() || r_squared < 0.0 {
            reasons.push(format!(
                "R² is {} (below 0: the fit explains the data worse than their mean)",
                toml_float(r_squared, 3)
            ));
        }
        Soundness {
            sound: reasons.is_empty(),
            reasons,
        }
    }

    /// `sound`, or `NOT SOUND: <reasons>; not a value to use, nor a range`.
    pub fn verdict(&self) -> String {
        if self.sound {
            "sound".to_string()
        } else {
            format!(
                "NOT SOUND: {}; not a value to use, nor a range",
                self.reasons.join("; ")
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bound_or_a_negative_r_squared_is_not_sound() {
        assert!(Soundness::of(None, 0.2).sound);
        assert!(Soundness::of(None, 0.0).sound);
        let s = Soundness::of(Some("δ0 ended at the bound".into()), -32.1);
        assert!(!s.sound);
        assert_eq!(s.reasons.len(), 2);
        assert!(s
            .verdict()
            .starts_with("NOT SOUND: δ0 ended at the bound; R² is -32.1"));
        assert!(!Soundness::of(None, f64::NAN).sound);
    }
}
