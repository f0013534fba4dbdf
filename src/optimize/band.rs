//! The uncertainty band and the sensitivity (MODEL.md Section 10.1): one setting re-run with
//! each unknown at each end of its range, the others at their base (the sensitivity, largest
//! swing first, with the DR and the slide margin at each end), then at the corners of the two
//! largest swings together; the band is the lowest and highest DR over those runs and the
//! base. The one place that forms them, used by `optimize` (each top recommendation at its
//! depth) and by `plan` (each recommendation at every depth).

use super::candidate::Candidate;
use super::problem::HotProblem;
use super::slide_margin::{sliding_hook_load_with_hot_n, static_sliding_hook_load_n};
use super::unknown::{UnknownAt, Variant};
use super::unknown_range::{shown_value, UnknownRange};
use crate::dynamics::RunSpec;
use crate::scenario::{HotSetting, Scenario};
use rayon::prelude::*;
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};

/// One unknown's effect on a setting: the ends of its range and the DR and the slide margin
/// at each, the others at their base (for the tortuosity phase, the phases of the lowest and
/// the highest DR).
#[derive(Debug, Clone, PartialEq)]
pub struct UnknownSwing {
    /// The unknown at its range's low end (the phase of the lowest DR for the tortuosity
    /// phase).
    pub low: UnknownAt,
    /// At its range's high end (the phase of the highest DR for the tortuosity phase).
    pub high: UnknownAt,
    /// DR with the unknown at `low` (fraction).
    pub dr_low: f64,
    /// DR with the unknown at `high` (fraction).
    pub dr_high: f64,
    /// The slide margin with the unknown at `low` (N, [`AtBase::slide_margin_n`]).
    pub slide_margin_low_n: f64,
    /// The slide margin with the unknown at `high` (N).
    pub slide_margin_high_n: f64,
}

impl UnknownSwing {
    /// |DR(high) − DR(low)| (fraction); 0 where a run failed.
    pub fn swing(&self) -> f64 {
        let s = (self.dr_high - self.dr_low).abs();
        if s.is_finite() {
            s
        } else {
            0.0
        }
    }

    /// The end of the lower DR and the end of the higher DR.
    fn ends_by_dr(&self) -> [UnknownAt; 2] {
        match self.dr_low <= self.dr_high {
            true => [self.low, self.high],
            false => [self.high, self.low],
        }
    }
}

/// `{name, low, high, unit, dr_low, dr_high, slide_margin_low_N, slide_margin_high_N}`, the
/// ends in the unknown's shown unit (δ0 in mm); a failed run's figures `null`.
impl Serialize for UnknownSwing {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let u = self.low.unknown;
        let dr = |v: f64| v.is_finite().then_some(v);
        let mut s = serializer.serialize_struct("UnknownSwing", 8)?;
        s.serialize_field("name", u.name())?;
        s.serialize_field("low", &shown_value(u, self.low.value))?;
        s.serialize_field("high", &shown_value(u, self.high.value))?;
        s.serialize_field("unit", u.unit())?;
        s.serialize_field("dr_low", &dr(self.dr_low))?;
        s.serialize_field("dr_high", &dr(self.dr_high))?;
        s.serialize_field("slide_margin_low_N", &dr(self.slide_margin_low_n))?;
        s.serialize_field("slide_margin_high_N", &dr(self.slide_margin_high_n))?;
        s.end()
    }
}

/// The spread of one setting's DR over the unknowns.
#[derive(Debug, Clone, Serialize)]
pub struct UncertaintyRange {
    /// Lowest DR over the runs and the base (fraction).
    pub drag_reduction_min: f64,
    /// Highest DR over the runs and the base (fraction).
    pub drag_reduction_max: f64,
    /// Each run and its DR (fraction): the one-at-a-time ends, the corners, the base last.
    pub variants: Vec<(Variant, f64)>,
    /// Each unknown's swing, the largest first (MODEL.md 10.1's tornado).
    pub sensitivity: Vec<UnknownSwing>,
    /// The slide margin with every unknown at its base (N, [`AtBase::slide_margin_n`]).
    #[serde(skip)]
    pub slide_margin_at_base_n: f64,
}

impl UncertaintyRange {
    /// The tortuosity phase's swing, where tortuosity is on: how much the DR moves with it.
    pub fn phase_swing(&self) -> Option<&UnknownSwing> {
        use super::unknown::Unknown;
        let phase = |s: &&UnknownSwing| s.low.unknown == Unknown::TortuosityPhase;
        self.sensitivity.iter().find(phase)
    }
}

/// The unknowns a setting is re-run over, and the `H_min` its slide margins are taken
/// against.
#[derive(Debug, Clone)]
pub struct Band {
    ranges: Vec<UnknownRange>,
    h_min_n: f64,
}

/// A setting's figures with every unknown at its base: what a one-at-a-time value equal to
/// the base takes without a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtBase {
    /// DR (fraction).
    pub drag_reduction: f64,
    /// The slide margin (N): the sliding hook load with the HOT (the static sliding hook load
    /// at the scenario's field factors, plus the run's hook-load change and, with the rock
    /// bit, its WOB gain; MODEL.md 13) less `H_min`, as the plan's `slide_margin_with_hot_N`.
    pub slide_margin_n: f64,
}

/// One run's DR and slide margin.
type Outcome = (f64, f64);

/// Corners of the two largest swings (MODEL.md 10.1): 2 × 2.
const CORNERS: usize = 4;

impl Band {
    /// The band of `scenario`'s unknowns under `spec`'s scheme ([`UnknownRange::of`]), its
    /// slide margins taken against `h_min_n` (N).
    pub fn of(scenario: &Scenario, spec: &RunSpec, h_min_n: f64) -> Band {
        Band {
            ranges: UnknownRange::of(scenario, spec),
            h_min_n,
        }
    }

    /// The figures at base of `candidate`, a run of `problem` as it stands.
    pub fn at_base(&self, problem: &HotProblem, candidate: &Candidate) -> AtBase {
        let static_n = static_sliding_hook_load_n(problem.scenario);
        AtBase {
            drag_reduction: candidate.metrics.drag_reduction,
            slide_margin_n: self.slide_margin_n(problem, static_n, candidate),
        }
    }

    /// `candidate`'s slide margin (N) on a string whose static sliding hook load is
    /// `static_sliding_n`.
    fn slide_margin_n(&self, problem: &HotProblem, static_sliding_n: f64, c: &Candidate) -> f64 {
        let hook_n = sliding_hook_load_with_hot_n(
            static_sliding_n,
            &c.metrics,
            c.wob_gain_n,
            problem.spec.bit,
        );
        hook_n - self.h_min_n
    }

    /// The unknowns and their ranges.
    pub fn ranges(&self) -> &[UnknownRange] {
        &self.ranges
    }

    /// How many runs one setting's band costs: each one-at-a-time value that is not the
    /// base, and the corners.
    pub fn len(&self) -> usize {
        let off_base = |r: &UnknownRange| r.points.iter().filter(|p| **p != r.base).count();
        let corners = if self.ranges.len() >= 2 { CORNERS } else { 0 };
        self.ranges.iter().map(off_base).sum::<usize>() + corners
    }

    /// Whether the band has no run.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// `setting` re-run on `problem` with each unknown at each one-at-a-time value (a value
    /// equal to the base takes `base`, its figures on the problem as it stands), then at the
    /// four corners of the two largest swings; the range of DR over the finite values. Each
    /// run's slide margin has the statics solved again where its unknowns change the scenario.
    pub fn range(
        &self,
        problem: &HotProblem,
        setting: HotSetting,
        base: AtBase,
    ) -> UncertaintyRange {
        let base_static_n = static_sliding_hook_load_n(problem.scenario);
        let run_of = |values: Vec<UnknownAt>| -> (Variant, Outcome) {
            let variant = Variant { values };
            let c = problem.evaluate_variant(variant.setting(setting), &variant);
            let static_n = match variant.apply(problem.scenario, &problem.spec).0 {
                Some(varied) => static_sliding_hook_load_n(&varied),
                None => base_static_n,
            };
            let margin_n = self.slide_margin_n(problem, static_n, &c);
            (variant, (c.metrics.drag_reduction, margin_n))
        };
        let at_base = (base.drag_reduction, base.slide_margin_n);
        // Every one-at-a-time value, then the corners, each batch in parallel (issue 33: one
        // setting's band is one depth's whole band in the fast plan); results in this order.
        let singles: Vec<(usize, UnknownAt)> = (self.ranges.iter().enumerate())
            .flat_map(|(i, range)| range.settings().map(move |at| (i, at)))
            .collect();
        let single_runs: Vec<Option<(Variant, Outcome)>> = singles
            .par_iter()
            .map(|&(i, at)| (at.value != self.ranges[i].base).then(|| run_of(vec![at])))
            .collect();
        let mut runs: Vec<(Variant, f64)> = Vec::new();
        let mut sensitivity = Vec::new();
        for (i, _) in self.ranges.iter().enumerate() {
            let of_range = singles.iter().zip(&single_runs).filter(|(s, _)| s.0 == i);
            let outcomes: Vec<(UnknownAt, Outcome)> = of_range
                .map(|(&(_, at), run)| match run {
                    None => (at, at_base),
                    Some((variant, outcome)) => {
                        runs.push((variant.clone(), outcome.0));
                        (at, *outcome)
                    }
                })
                .collect();
            sensitivity.push(swing_of(&outcomes));
        }
        sensitivity.sort_by(|a, b| b.swing().total_cmp(&a.swing()));
        if let [first, second, ..] = sensitivity.as_slice() {
            let corners: Vec<Vec<UnknownAt>> = (first.ends_by_dr().into_iter())
                .flat_map(|a| second.ends_by_dr().map(|b| vec![a, b]))
                .collect();
            let corner_runs: Vec<(Variant, Outcome)> =
                corners.into_par_iter().map(run_of).collect();
            runs.extend(corner_runs.into_iter().map(|(v, o)| (v, o.0)));
        }
        runs.push((Variant::nominal(), base.drag_reduction));
        let finite = runs.iter().map(|v| v.1).filter(|v| v.is_finite());
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        UncertaintyRange {
            drag_reduction_min: lo,
            drag_reduction_max: hi,
            variants: runs,
            sensitivity,
            slide_margin_at_base_n: base.slide_margin_n,
        }
    }
}

/// The swing of one unknown from the outcome at each of its values (never empty): the two
/// ends of a range, or, over more values (the phases), those of the lowest and the highest
/// finite DR (the first and the last value when no run gave one).
fn swing_of(drs: &[(UnknownAt, Outcome)]) -> UnknownSwing {
    let (mut low, mut high) = (drs[0], drs[drs.len() - 1]);
    if drs.len() > 2 {
        for &x in drs.iter().filter(|x| x.1 .0.is_finite()) {
            if !low.1 .0.is_finite() || x.1 .0 < low.1 .0 {
                low = x;
            }
            if !high.1 .0.is_finite() || x.1 .0 > high.1 .0 {
                high = x;
            }
        }
    }
    UnknownSwing {
        low: low.0,
        high: high.0,
        dr_low: low.1 .0,
        dr_high: high.1 .0,
        slide_margin_low_n: low.1 .1,
        slide_margin_high_n: high.1 .1,
    }
}
