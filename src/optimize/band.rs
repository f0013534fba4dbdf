//! The uncertainty band (MODEL.md Section 10.1): one setting re-run over the variants of the
//! model's unknowns. The one place that forms the variants and the range, used by `optimize`
//! (each top recommendation at its depth) and by `plan` (each recommendation at every depth).

use super::problem::HotProblem;
use super::unknown::{Unknown, UnknownAt, UnknownValue, Variant};
use crate::dynamics::{ExcitationMode, RunSpec};
use crate::scenario::{HotSetting, Scenario};
use serde::Serialize;

/// The spread of one setting's DR over the band's variants.
#[derive(Debug, Clone, Serialize)]
pub struct UncertaintyRange {
    /// Lowest DR over the variants and the nominal (fraction).
    pub drag_reduction_min: f64,
    /// Highest DR over the variants and the nominal (fraction).
    pub drag_reduction_max: f64,
    /// Each variant and its DR (fraction), the nominal last.
    pub variants: Vec<(Variant, f64)>,
}

/// The variants a setting is re-run over.
#[derive(Debug, Clone)]
pub struct Band {
    variants: Vec<Variant>,
}

impl Band {
    /// The band of `scenario`'s `[optimize.uncertainty]` under `spec`'s scheme: every
    /// excitation mode listed, each with every δ0 listed (Dahl-based schemes) or every
    /// empirical reading (dr+empirical); the nominal run too when `external` is not listed.
    pub fn of(scenario: &Scenario, spec: &RunSpec) -> Band {
        let u = &scenario.optimize.uncertainty;
        let scheme = spec.friction.scheme;
        let law: Vec<Option<UnknownAt>> = if Unknown::PreslidingDistance.applies_to(scheme) {
            let at = |&d: &f64| UnknownAt {
                unknown: Unknown::PreslidingDistance,
                value: UnknownValue::Number(d),
            };
            u.presliding_distance_m.iter().map(at).map(Some).collect()
        } else if Unknown::EmpiricalReading.applies_to(scheme) {
            let at = |&r: &_| UnknownAt {
                unknown: Unknown::EmpiricalReading,
                value: UnknownValue::Reading(r),
            };
            u.empirical_reading.iter().map(at).map(Some).collect()
        } else {
            vec![None]
        };
        let mut variants: Vec<Variant> = Vec::new();
        for &mode in &u.excitation {
            let excitation = UnknownAt {
                unknown: Unknown::Excitation,
                value: UnknownValue::Excitation(mode),
            };
            for l in &law {
                variants.push(Variant {
                    values: l.iter().copied().chain([excitation]).collect(),
                });
            }
        }
        if !u.excitation.contains(&ExcitationMode::External) {
            variants.push(Variant::nominal());
        }
        Band { variants }
    }

    /// How many runs one setting's band costs.
    pub fn len(&self) -> usize {
        self.variants.len()
    }

    /// Whether the band has no variant.
    pub fn is_empty(&self) -> bool {
        self.variants.is_empty()
    }

    /// `setting` re-run on `problem` under every variant, then `nominal_dr` (its DR on the
    /// problem as it stands) as the nominal; the range over the finite values.
    pub fn range(
        &self,
        problem: &HotProblem,
        setting: HotSetting,
        nominal_dr: f64,
    ) -> UncertaintyRange {
        let mut values: Vec<(Variant, f64)> = self
            .variants
            .iter()
            .map(|v| {
                let dr = problem.evaluate_variant(setting, v).metrics.drag_reduction;
                (v.clone(), dr)
            })
            .collect();
        values.push((Variant::nominal(), nominal_dr));
        let finite = values.iter().map(|v| v.1).filter(|v| v.is_finite());
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        UncertaintyRange {
            drag_reduction_min: lo,
            drag_reduction_max: hi,
            variants: values,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_band_is_every_excitation_with_every_delta0_under_dr_dahl() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/well-xx1.toml");
        let scenario = Scenario::from_path(&path).expect("well-xx1 loads");
        let spec = RunSpec::reduced(&scenario);
        let u = &scenario.optimize.uncertainty;
        let band = Band::of(&scenario, &spec);
        let mut expected = Vec::new();
        for mode in &u.excitation {
            for d in &u.presliding_distance_m {
                expected.push(format!("δ0 {:.2} mm, {}", d * 1e3, mode.name()));
            }
        }
        if !u.excitation.contains(&ExcitationMode::External) {
            expected.push("nominal".to_string());
        }
        let labels: Vec<String> = band.variants.iter().map(Variant::to_string).collect();
        assert_eq!(labels, expected);
        assert_eq!(band.len(), expected.len());
        assert!(!band.is_empty());
    }
}
