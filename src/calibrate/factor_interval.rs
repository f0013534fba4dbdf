//! The interval of a fitted field friction factor, as `[optimize.unknowns]` takes it (MODEL.md
//! 10.1: "the field friction factors (the calibration's interval where one was made ...)").
//!
//! **Decisions** (MODEL.md is silent on how wide): the interval is the value ± 2 standard
//! errors from the residual scatter (`(JᵀJ)⁻¹·SSR/(n − p)`, as `calibrate hot` takes its
//! own), widened on a tripping log to take in each direction's own fit of the factor, since
//! the scatter of many binned hook loads alone gives a few thousandths while trips in and out
//! disagree by more; the low end is never below 0. A fit is not sound (never a range) when the factor ended at the fit's clamp
//! (0 or 2), its standard error cannot be formed, or R² of the hook loads is below 0.

use super::hook_load_fit::HookLoadFit;
use super::soundness::Soundness;
use super::toml_fragment::toml_float;
use serde::Serialize;

/// The largest factor the hook-load fit accepts (its clamp, the scenario's accepted range).
const FACTOR_CLAMP: f64 = 2.0;

/// How a fit gives one of its factors.
type FactorOf = fn(&HookLoadFit) -> f64;

/// One fitted factor with its interval.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FactorInterval {
    /// Its `[optimize.unknowns]` name: `friction_factor_cased` or `friction_factor_open_hole`.
    pub name: &'static str,
    /// The fitted value (dimensionless).
    pub value: f64,
    /// The interval's low end (dimensionless, ≥ 0).
    pub low: f64,
    /// The interval's high end (dimensionless).
    pub high: f64,
    /// Its standard error (dimensionless; NaN where it cannot be formed).
    pub standard_error: f64,
    /// Whether it may be used as a range, and if not why.
    pub soundness: Soundness,
}

/// The intervals of the factors `fit` fitted, `r_squared` its R² on the hook loads, each
/// widened to take in `others` (the same parameters fitted on part of the data). A one-factor
/// fit gives the cased and the open-hole entry the same interval (one μ on every element).
pub fn factor_intervals(
    fit: &HookLoadFit,
    r_squared: f64,
    others: &[&HookLoadFit],
) -> Vec<FactorInterval> {
    let se_of = |name: &str| {
        let k = fit.free.iter().position(|f| *f == name);
        k.map_or(f64::NAN, |k| fit.std_errors[k])
    };
    let cased: FactorOf = |f| f.params.mu_cased;
    let open: FactorOf = |f| f.params.mu_open;
    let entries: [(&'static str, &str, FactorOf); 2] = match fit.free.contains(&"friction_factor") {
        true => [
            ("friction_factor_cased", "friction_factor", cased),
            ("friction_factor_open_hole", "friction_factor", cased),
        ],
        false => [
            ("friction_factor_cased", "friction_factor_cased", cased),
            (
                "friction_factor_open_hole",
                "friction_factor_open_hole",
                open,
            ),
        ],
    };
    entries
        .into_iter()
        .map(|(name, free_name, of)| {
            let value = of(fit);
            let se = se_of(free_name);
            let (mut low, mut high) = (value - 2.0 * se, value + 2.0 * se);
            for v in others.iter().map(|f| of(f)).filter(|v| v.is_finite()) {
                (low, high) = (low.min(v), high.max(v));
            }
            let at_bound = (value <= 0.0 || value >= FACTOR_CLAMP).then(|| {
                format!(
                    "the factor ended at {}, the end of the fit's range 0–2",
                    toml_float(value, 3)
                )
            });
            let mut soundness = Soundness::of(at_bound, r_squared);
            if !se.is_finite() {
                soundness.sound = false;
                soundness.reasons.push(
                    "its standard error cannot be formed (the depths do not determine it)".into(),
                );
            }
            FactorInterval {
                name,
                value,
                low: low.max(0.0),
                high,
                standard_error: se,
                soundness,
            }
        })
        .collect()
}

/// The `[optimize.unknowns]` block of `intervals`, each `source` = `calibrate friction-factor
/// (<what>)`: a sound interval as an entry; one that is not sound commented out under its
/// verdict, so a merge never takes it as a range.
pub fn unknowns_fragment(intervals: &[FactorInterval], what: &str) -> String {
    let what = what.replace('\\', "/").replace('"', "'");
    let mut s = String::from(
        "\n# The factors' intervals (± 2 standard errors, on a tripping log widened to each direction's\n# own fit): the band's ranges once merged (MODEL.md 10.1).\n[optimize.unknowns]\n",
    );
    for i in intervals {
        let entry = format!(
            "{} = {{ base = {}, low = {}, high = {}, source = \"calibrate friction-factor ({what})\" }}\n",
            i.name,
            toml_float(i.value, 4),
            toml_float(i.low, 4),
            toml_float(i.high, 4),
        );
        if i.soundness.sound {
            s.push_str(&entry);
        } else {
            s.push_str(&format!(
                "# {}: {}\n# {entry}",
                i.name,
                i.soundness.verdict()
            ));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::calibrate::hook_load_fit::HookLoadParams;

    fn fit(free: Vec<&'static str>, mu: (f64, f64), se: Vec<f64>) -> HookLoadFit {
        HookLoadFit {
            params: HookLoadParams {
                mu_cased: mu.0,
                mu_open: mu.1,
                block_weight_n: 0.0,
                efficiency_out: 1.0,
                efficiency_in: 1.0,
            },
            correlation: vec![vec![1.0; free.len()]; free.len()],
            free,
            std_errors: se,
            rms_n: 1e3,
            points: 40,
            iterations: 3,
        }
    }

    #[test]
    fn two_standard_errors_widened_to_the_other_fits() {
        let one = fit(vec!["friction_factor"], (0.3, 0.3), vec![0.01]);
        let out = fit(vec!["friction_factor"], (0.35, 0.35), vec![0.02]);
        let i = factor_intervals(&one, 0.9, &[&out]);
        assert_eq!(i.len(), 2);
        assert_eq!(i[0].name, "friction_factor_cased");
        assert_eq!(i[1].name, "friction_factor_open_hole");
        for x in &i {
            assert!(x.soundness.sound, "{x:?}");
            assert!(
                (x.low - 0.28).abs() < 1e-12 && (x.high - 0.35).abs() < 1e-12,
                "{x:?}"
            );
        }
        let both = fit(
            vec!["friction_factor_cased", "friction_factor_open_hole"],
            (0.2, 0.03),
            vec![0.005, 0.02],
        );
        let i = factor_intervals(&both, 0.9, &[]);
        assert!((i[0].low - 0.19).abs() < 1e-12 && (i[0].high - 0.21).abs() < 1e-12);
        // Never below 0.
        assert_eq!(i[1].low, 0.0);
        assert!((i[1].high - 0.07).abs() < 1e-12);
    }

    #[test]
    fn a_fit_that_is_not_sound_is_never_a_range() {
        let at_clamp = fit(vec!["friction_factor"], (2.0, 2.0), vec![0.01]);
        let no_error = fit(vec!["friction_factor"], (0.3, 0.3), vec![f64::NAN]);
        let poor = fit(vec!["friction_factor"], (0.3, 0.3), vec![0.01]);
        for (f, r2, why) in [
            (&at_clamp, 0.9, "ended at 2.0"),
            (&no_error, 0.9, "standard error cannot be formed"),
            (&poor, -0.5, "R² is -0.5"),
        ] {
            let i = factor_intervals(f, r2, &[]);
            assert!(i.iter().all(|x| !x.soundness.sound), "{why}");
            let text = unknowns_fragment(&i, "trips 1, 2 of log.xml");
            assert!(text.contains(why), "{text}");
            let parsed: toml::Table = toml::from_str(&text).unwrap();
            let table = parsed["optimize"]["unknowns"].as_table().unwrap();
            assert!(table.is_empty(), "{text}");
        }
        let good = factor_intervals(&poor, 0.9, &[]);
        let text = unknowns_fragment(&good, "trips 1, 2 of C:\\logs\\a\"b.xml");
        let parsed: toml::Table = toml::from_str(&text).unwrap();
        let entry = &parsed["optimize"]["unknowns"]["friction_factor_open_hole"];
        assert_eq!(
            entry["source"].as_str(),
            Some("calibrate friction-factor (trips 1, 2 of C:/logs/a'b.xml)")
        );
        assert_eq!(entry["low"].as_float(), Some(0.28));
        assert_eq!(entry["high"].as_float(), Some(0.32));
    }
}
